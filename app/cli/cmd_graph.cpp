// `graph info F` and `graph convert F --out G [--stamps F]`.
#include <Eigen/Geometry>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/vertex_stamps.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/common.hpp"

namespace gaittrust::cli {

void add_graph_command(CLI::App& app) {
  auto* graph = app.add_subcommand("graph", "Pose graphs (g2o): info, convert");
  graph->require_subcommand(1);
  auto file = std::make_shared<std::string>();
  auto* info = graph->add_subcommand(
      "info", "JSON: dimension, vertices, edges, sequential and loop edges, fixed, ignored tags");
  info->add_option("F", *file, "g2o file")->required();
  info->callback([file] {
    const GraphInfo i = graph_info(io::read_g2o_file(*file));
    nlohmann::ordered_json j{{"dimension", i.dimension},
                             {"vertices", i.vertices},
                             {"edges", i.edges},
                             {"sequential_edges", i.sequential_edges},
                             {"loop_edges", i.loop_edges},
                             {"fixed", i.fixed},
                             {"ignored_tags", nlohmann::ordered_json::object()}};
    for (const auto& [tag, n] : i.ignored_tags) {
      j["ignored_tags"][tag] = n;
    }
    write_output("-", j.dump() + "\n");
  });

  struct Convert {
    std::string in, out, stamps;
  };
  auto c = std::make_shared<Convert>();
  auto* convert =
      graph->add_subcommand("convert", "g2o vertices to a TUM trajectory, or a trajectory to g2o");
  convert->add_option("F", c->in, "g2o file or TUM/KITTI trajectory")->required();
  convert->add_option("--out", c->out, "Output file (default: standard output)");
  convert->add_option("--stamps", c->stamps,
                      "Vertex times: 'id timestamp_s' lines (default: the id)");
  convert->callback([c] {
    const std::string text = io::read_text_file(c->in);
    if (io::looks_like_g2o(text)) {
      PoseGraph g = io::parse_g2o(text, c->in);
      initial_guess_from_sequential_edges(g);
      const auto stamps = load_vertex_stamps(c->stamps, g);
      const Trajectory t = vertex_trajectory(g, stamps);
      write_output(c->out, io::format_tum(t));
      return;
    }
    // A trajectory becomes 3D vertices with ids 0, 1, ... and sequential edges of the relative
    // poses, with identity information (the file has no uncertainty to carry).
    const Trajectory t = io::parse_trajectory(text, c->in);
    PoseGraph g;
    g.dimension = 3;
    for (std::size_t i = 0; i < t.poses.size(); ++i) {
      const auto& p = t.poses[i];
      const auto& q = p.orientation;
      g.order.emplace_back('v', g.vertices.size());
      g.vertices.push_back(
          {static_cast<long long>(i),
           {p.position.x(), p.position.y(), p.position.z(), q.x(), q.y(), q.z(), q.w()}});
    }
    for (std::size_t i = 0; i + 1 < t.poses.size(); ++i) {
      const Eigen::Isometry3d d = t.poses[i].isometry().inverse() * t.poses[i + 1].isometry();
      const Eigen::Quaterniond q(d.linear());
      GraphEdge e{static_cast<long long>(i),
                  static_cast<long long>(i + 1),
                  {d.translation().x(), d.translation().y(), d.translation().z(), q.x(), q.y(),
                   q.z(), q.w()},
                  {}};
      for (int r = 0; r < 6; ++r) {
        for (int col = r; col < 6; ++col) {
          e.information.push_back(r == col ? 1.0 : 0.0);
        }
      }
      g.order.emplace_back('e', g.edges.size());
      g.edges.push_back(std::move(e));
    }
    write_output(c->out, io::format_g2o(g));
  });
}

}  // namespace gaittrust::cli
