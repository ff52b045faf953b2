// `graph info F`, `graph convert F --out G [--stamps F]` and `graph optimize IN [--out OUT]
// [--iterations N] [--robust K] [--robust-width W] [--fix ID ...] [--report F]`.
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <gaittrust/io/g2o_line_numbers.hpp>
#include <gaittrust/io/optimization_json.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/vertex_stamps.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/graph_optimizer.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/common.hpp"

namespace gaittrust::cli {

namespace {

RobustKernel parse_robust_kernel(const std::string& name) {
  if (name == "none") {
    return RobustKernel::none;
  }
  if (name == "huber") {
    return RobustKernel::huber;
  }
  if (name == "cauchy") {
    return RobustKernel::cauchy;
  }
  throw InputError("--robust", "", "expected none, huber or cauchy, got '" + name + "'");
}

// An output path can be written: its folder exists and is writable, and it is not a folder. Checked
// before any work, so that a long optimisation does not end in a failed write.
void check_output_path(const std::string& option, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || path == "-") {
    return;
  }
  const fs::path p(path);
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError(option, "", "expected a file in an existing folder, got '" + path + "'");
  }
  if (fs::is_directory(p, ec)) {
    throw InputError(option, "", "expected a file, got the folder '" + path + "'");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError(option, "", "expected a writable folder for '" + path + "'");
  }
}

struct Optimize {
  std::string in, out = "-", report, robust = "none";
  int iterations = GraphOptimizerOptions{}.max_iterations;
  double robust_width = 1.0;
  std::vector<long long> fix;
  bool clip_information = false;
};

void add_optimize_command(CLI::App& graph) {
  auto o = std::make_shared<Optimize>();
  auto* cmd = graph.add_subcommand(
      "optimize",
      "Levenberg-Marquardt on the graph's vertices (g2o's chi2); writes the optimised graph and "
      "a JSON report");
  cmd->add_option("IN", o->in,
                  "g2o file (a graph without vertices starts from its composed "
                  "sequential edges)")
      ->required();
  cmd->add_option("--out", o->out, "Optimised g2o file (default: standard output)");
  cmd->add_option("--iterations", o->iterations,
                  "At most N solver steps (default " + std::to_string(o->iterations) + ")");
  cmd->add_option("--robust", o->robust, "Robust kernel on each edge's chi2: none, huber, cauchy");
  cmd->add_option("--robust-width", o->robust_width,
                  "Kernel width, in units of sqrt(chi2) of one edge (default 1)");
  cmd->add_option("--fix", o->fix,
                  "Vertex ids held fixed when the file has no FIX line (default: the first "
                  "vertex)");
  cmd->add_option("--report", o->report,
                  "JSON report file ('-': standard output; default: standard output when --out "
                  "is a file)");
  cmd->add_flag("--clip-information", o->clip_information,
                "Set negative eigenvalues of indefinite information blocks to zero (says how "
                "many on stderr; the written graph has the clipped information)");
  cmd->callback([o] {
    check_int_option("--iterations", o->iterations, 0, 1000000);
    GraphOptimizerOptions opt;
    opt.max_iterations = o->iterations;
    opt.robust = parse_robust_kernel(o->robust);
    if (!(o->robust_width > 0.0 && std::isfinite(o->robust_width))) {
      throw InputError("--robust-width", "",
                       "expected a number > 0, got " + std::to_string(o->robust_width));
    }
    opt.robust_width = o->robust_width;
    const bool out_is_stdout = o->out.empty() || o->out == "-";
    const std::string report = !o->report.empty() ? o->report : (out_is_stdout ? "" : "-");
    if (out_is_stdout && report == "-") {
      throw InputError("--report", "",
                       "expected a file when the graph goes to standard output (give --out)");
    }
    check_output_path("--out", o->out);
    check_output_path("--report", report);
    io::check_output_paths({{"--out", o->out}, {"--report", report}});
    const std::string text = io::read_text_file(o->in);
    PoseGraph g = io::parse_g2o(text, o->in);
    const io::G2oLineNumbers lines = io::g2o_line_numbers(text);
    if (o->clip_information) {
      clip_information_option(g, o->in);
    }
    if (!g.fixed.empty() && !o->fix.empty()) {
      std::fprintf(stderr,
                   "gaittrust: warning: %s has FIX lines, which hold the gauge; --fix is "
                   "ignored\n",
                   o->in.c_str());
    }
    opt.fix = o->fix;
    opt.source = o->in;
    opt.lines = &lines;
    const GraphOptimizationResult r = optimize_graph(g, opt);
    const std::string graph_text = io::format_g2o(g);
    const std::string report_text = io::format_optimization_json(r) + "\n";
    // Both files together (the paths were checked above): a failed write leaves both as they were.
    io::OutputBatch files;
    if (!out_is_stdout) {
      files.add(o->out, graph_text);
    }
    if (!report.empty() && report != "-") {
      files.add(report, report_text);
    }
    files.commit();
    if (out_is_stdout) {
      write_output("-", graph_text);
    }
    if (report == "-") {
      write_output("-", report_text);
    }
  });
}

}  // namespace

void add_graph_command(CLI::App& app) {
  auto* graph = app.add_subcommand("graph", "Pose graphs (g2o): info, convert, optimize");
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
  add_optimize_command(*graph);
}

}  // namespace gaittrust::cli
