#include "cli/common.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/replay_inputs.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <gaittrust/io/urdf_robot.hpp>
#include <gaittrust/model/presets.hpp>
#include <gaittrust/slam/graph_algebra.hpp>
#include <gaittrust/slam/pair_count.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/text/output_path.hpp>
#include <sstream>
#include <vector>

namespace gaittrust::cli {

namespace {

// The subcommand a failed parse was in: the deepest one CLI11 had selected ("graph optimize").
const CLI::App* innermost_subcommand(const CLI::App& app, std::string* path) {
  const CLI::App* level = &app;
  for (auto subs = level->get_subcommands(); !subs.empty(); subs = level->get_subcommands()) {
    level = subs.back();
    *path += " " + level->get_name();
  }
  return level;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The option of `command` nearest to a mistyped `--word` (or `--word=value`): a unique option it
// begins, else the least edit distance within a third of its length (at least 2); "" for none.
std::string nearest_option(const CLI::App& command, std::string word) {
  word = word.substr(0, word.find('='));
  if (word.rfind("--", 0) != 0 || word.size() < 3) {
    return "";
  }
  const std::string typed = word.substr(2);
  std::vector<std::string> names;
  for (const CLI::Option* o : command.get_options()) {
    for (const std::string& n : o->get_lnames()) {
      names.push_back(n);
    }
  }
  std::vector<std::string> extended;
  for (const auto& n : names) {
    if (n.rfind(typed, 0) == 0) {
      extended.push_back(n);
    }
  }
  if (extended.size() == 1) {
    return "--" + extended.front();
  }
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, typed.size() / 3) + 1;
  for (const auto& n : names) {
    const std::size_t d = edit_distance(typed, n);
    if (d < best_distance) {
      best_distance = d;
      best = "--" + n;
    }
  }
  return best;
}

// CLI11's message, with the nearest real option for each unexpected `--word` and the help of the
// subcommand the mistake is in.
std::string usage_message(const CLI::App& app, const char* program, const CLI::ParseError& e) {
  std::string path = program;
  const CLI::App* command = innermost_subcommand(app, &path);
  std::string message = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    const auto colon = message.find(": ");
    std::vector<std::string> suggestions;
    if (colon != std::string::npos) {
      std::istringstream words(message.substr(colon + 2));
      for (std::string w; words >> w;) {
        const std::string near = nearest_option(*command, w);
        if (!near.empty()) {
          suggestions.push_back(near);
        }
      }
    }
    for (std::size_t i = 0; i < suggestions.size(); ++i) {
      message += (i == 0 ? "; did you mean " : " or ") + suggestions[i];
    }
    if (!suggestions.empty()) {
      message += "?";
    }
  }
  return message + " (see " + path + " --help)";
}

// "gaittrust simulate: simulate: expected ..." says the command twice: an error whose source is
// the command's own name is shown once.
std::string without_program_name(const char* program, const std::string& message) {
  const std::string name = std::string(program).substr(std::string(program).rfind(' ') + 1);
  return message.rfind(name + ": ", 0) == 0 ? message.substr(name.size() + 2) : message;
}

}  // namespace

int run_with_exit_codes(CLI::App& app, const char* program, const std::function<void()>& body) {
  try {
    body();
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\n", program, usage_message(app, program, e).c_str());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", program, without_program_name(program, e.what()).c_str());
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

void write_output(const std::string& path, std::string_view content) {
  if (path.empty() || path == "-") {
    if (std::fwrite(content.data(), 1, content.size(), stdout) != content.size() ||
        std::fflush(stdout) != 0) {
      throw OutputError("cannot write to standard output");
    }
    return;
  }
  io::write_file_atomically(path, content);
}

void check_png_output(const std::string& option, const std::string& path) {
  const std::string name = io::normalize_output_path(path);
  struct stat st {};
  // "-", and a device or FIFO (/dev/null, >(cat)), which is written in place and has no name of
  // its own to mislead.
  if (path == "-") {
    return;
  }
  if (::stat(name.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
    io::check_output_path(path);
    return;
  }
  std::string extension = name.size() >= 4 ? name.substr(name.size() - 4) : "";
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".png") {
    throw InputError(
        option, "",
        "expected a .png file or - for standard output (figures are PNG), got '" + path + "'");
  }
  io::check_output_path(path);
}

void write_png_output(const std::string& path, const std::vector<unsigned char>& png) {
  write_output(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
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

void clip_information_option(PoseGraph& graph, const std::string& source) {
  const ClippedInformation c = clip_negative_information(graph);
  std::fprintf(stderr,
               "gaittrust: %s: --clip-information set %lld negative eigenvalue%s of %lld %s "
               "information to zero\n",
               source.c_str(), c.eigenvalues, c.eigenvalues == 1 ? "" : "s", c.edges,
               c.edges == 1 ? "edge's" : "edges'");
}

void check_enough_pairs(std::size_t pairs, Alignment alignment) {
  gaittrust::check_enough_pairs(pairs, alignment, "--estimate", "--max-dt");
}

Gait load_gait(const std::string& path) {
  return io::read_gait_file(path);
}

bool GaitArgument::given() const {
  return file_option->count() > 0 || preset_option->count() > 0;
}

Gait GaitArgument::load() const {
  if (file_option->count() > 0) {
    Gait g = load_gait(file);
    if (refuse_urdf && !g.robot.source.empty()) {
      throw InputError(file, "key robot.urdf",
                       "expected no URDF robot here: this command evaluates the built-in chain "
                       "only");
    }
    return g;
  }
  if (preset_option->count() == 0) {
    throw InputError("--gait", "", "expected --gait F or --preset NAME");
  }
  if (auto found = find_preset(preset)) {
    return *found;
  }
  std::string names;
  for (const Gait& g : presets()) {
    names += (names.empty() ? "" : ", ") + g.name;
  }
  throw InputError("--preset", "", "expected a preset name (" + names + "), got '" + preset + "'");
}

std::shared_ptr<const RobotChain> GaitArgument::robot(const Gait& gait) const {
  const RobotSource& r = robot_source;
  CameraAxis axis;
  if (!r.camera_axis.empty() && !parse_camera_axis(r.camera_axis, &axis)) {
    throw InputError("--camera-axis", "",
                     "expected +x, -x, +y, -y, +z or -z, got '" + r.camera_axis + "'");
  }
  if (r.urdf.empty() && gait.robot.source.empty()) {
    for (const CLI::Option* o : robot_options) {
      if (o->count() > 0) {
        throw InputError(
            o->get_name(), "",
            "expected --robot FILE.urdf (or a gait file's robot.urdf) with " + o->get_name());
      }
    }
  }
  return io::load_gait_robot(gait, file_option->count() > 0 ? file : std::string(), r);
}

void add_gait_argument(CLI::App* cmd, GaitArgument& gait, const std::string& file_help,
                       RobotOptions robot) {
  gait.file_option = cmd->add_option("--gait", gait.file, file_help);
  gait.preset_option =
      cmd->add_option("--preset", gait.preset, "Or: a shipped gait by name (gaittrust presets)");
  gait.file_option->excludes(gait.preset_option);
  gait.refuse_urdf = robot == RobotOptions::none;
  if (robot == RobotOptions::evaluate) {
    add_robot_options(cmd, gait);
  }
}

void add_robot_options(CLI::App* cmd, GaitArgument& gait) {
  RobotSource& r = gait.robot_source;
  gait.robot_options = {
      cmd->add_option("--robot", r.urdf,
                      "The robot: a URDF file (default: the gait file's robot.urdf, else the "
                      "built-in chain)"),
      cmd->add_option("--head-link", r.head_link,
                      "With a URDF: the head link (default: the first link with geometry)"),
      cmd->add_option("--tip-link", r.tip_link,
                      "With a URDF: the chain's last link (needed where the robot branches)"),
      cmd->add_option("--camera-link", r.camera_link,
                      "With a URDF: the camera's link (default: the head link)"),
      cmd->add_option("--camera-axis", r.camera_axis,
                      "With a URDF: the camera axis in its link, +x -x +y -y +z -z (default: out "
                      "of the head)")};
}

std::map<long long, double> load_vertex_stamps(const std::string& path, const PoseGraph& graph) {
  // A whole run's stamps convert a gated graph too: ids of dropped vertices are no error here.
  return load_graph_vertex_stamps(path, graph, true);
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

void check_out_folder(const std::string& out, const std::vector<std::string>& names) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) {
    throw InputError("--out", "", "expected a folder, got the file " + out);
  }
  if (!fs::exists(out, ec)) {
    io::check_output_path(out);
    return;
  }
  std::vector<io::NamedOutput> outputs;
  for (const std::string& name : names) {
    outputs.push_back({"--out", (fs::path(out) / name).string()});
  }
  io::check_output_paths(outputs);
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
