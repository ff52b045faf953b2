#include "cli/common.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/number_format.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/slam/pair_count.hpp>
#include <gaittrust/slam/replay_inputs.hpp>

namespace gaittrust::cli {

int run_with_exit_codes(CLI::App& app, const char* program, const std::function<void()>& body) {
  try {
    body();
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see %s --help)\n", program, e.what(), program);
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return 1;
  }
  return 0;
}

void write_output(const std::string& path, const std::string& content) {
  if (path.empty() || path == "-") {
    if (std::fwrite(content.data(), 1, content.size(), stdout) != content.size() ||
        std::fflush(stdout) != 0) {
      throw OutputError("cannot write to standard output");
    }
    return;
  }
  io::write_file_atomically(path, content);
}

Alignment parse_alignment(const std::string& name) {
  if (name == "se3") {
    return Alignment::se3;
  }
  if (name == "sim3") {
    return Alignment::sim3;
  }
  if (name == "none") {
    return Alignment::none;
  }
  throw InputError("--align", "", "expected se3, sim3 or none, got '" + name + "'");
}

std::pair<Trajectory, Trajectory> load_trajectory_pair(const std::string& estimate,
                                                       const std::string& groundtruth) {
  Trajectory est = io::read_trajectory_file(estimate);
  Trajectory gt = io::read_trajectory_file(groundtruth);
  for (const auto* t : {&est, &gt}) {
    for (const auto& w : t->warnings) {
      std::fprintf(stderr, "gaittrust: warning: %s\n", w.c_str());
    }
  }
  if (est.stamped != gt.stamped) {
    throw InputError(
        est.stamped ? groundtruth : estimate, "",
        "expected both files in TUM format or both KITTI (KITTI files are associated by index)");
  }
  return {std::move(est), std::move(gt)};
}

void require_option(const std::string& name, const std::string& value) {
  if (value.empty()) {
    throw CLI::RequiredError(name);
  }
}

void check_enough_pairs(std::size_t pairs, Alignment alignment) {
  gaittrust::check_enough_pairs(pairs, alignment, "--estimate", "--max-dt");
}

Gait load_gait(const std::string& path) {
  return io::read_gait_file(path);
}

std::map<long long, double> load_vertex_stamps(const std::string& path, const PoseGraph& graph) {
  return load_graph_vertex_stamps(path, graph);
}

void check_ros2_node_option(const std::string& name) {
  if (!io::valid_ros2_node_name(name)) {
    throw InputError("--ros2-node", "",
                     "expected a ROS 2 node name ([/namespace/]name of letters, digits and '_', "
                     "not starting with a digit, or /**), got '" +
                         name + "'");
  }
}

void check_int_option(const std::string& option, long long value, long long lo, long long hi) {
  if (value < lo || value > hi) {
    throw InputError(option, "",
                     "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
                         ", got " + std::to_string(value));
  }
}

void check_number_option(const std::string& option, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    throw InputError(option, "",
                     "expected a number in [" + io::format_number(lo) + ", " +
                         io::format_number(hi) + "], got " + io::format_number(value));
  }
}

void parse_size(const std::string& text, int* width, int* height) {
  const auto x = text.find('x');
  try {
    if (x == std::string::npos) {
      throw std::invalid_argument("no x");
    }
    std::size_t used = 0;
    *width = std::stoi(text.substr(0, x), &used);
    if (used != x) {
      throw std::invalid_argument("width");
    }
    *height = std::stoi(text.substr(x + 1), &used);
    if (used != text.size() - x - 1) {
      throw std::invalid_argument("height");
    }
  } catch (const std::exception&) {
    throw InputError("--size", "", "expected WIDTHxHEIGHT in pixels, got '" + text + "'");
  }
  if (*width < 200 || *height < 150 || *width > 8192 || *height > 8192) {
    throw InputError("--size", "", "expected 200x150 to 8192x8192 pixels, got '" + text + "'");
  }
}

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
  if (enabled_ && last_permille_ >= 0) {
    std::fputc('\n', stderr);
  }
}

void ProgressBar::update(long long done, long long total) {
  if (!enabled_ || total <= 0) {
    return;
  }
  const int permille = static_cast<int>(1000 * done / total);
  if (permille == last_permille_) {
    return;
  }
  last_permille_ = permille;
  constexpr int kWidth = 40;
  const int filled = permille * kWidth / 1000;
  std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f%% %lld/%lld", label_.c_str(), filled,
               "########################################", kWidth - filled, "", permille / 10.0,
               done, total);
  std::fflush(stderr);
}

}  // namespace gaittrust::cli
