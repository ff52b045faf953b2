#pragma once
// The conventions every subcommand shares: how options are checked, where output goes, the
// progress bar. Errors are thrown as gaittrust::InputError and turned into exit code 2 in main.
#include <CLI/CLI.hpp>
#include <functional>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/slam/metrics.hpp>
#include <gaittrust/slam/pose_graph.hpp>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust::cli {

// An output folder (--out DIR) checked before any work: a folder that exists, its files `names`
// (io::check_output_paths); else the folder's place (io::check_output_path). A file there is an
// InputError naming --out.
void check_out_folder(const std::string& out, const std::vector<std::string>& names);

// "-" or empty: standard output; else written atomically (only when the command succeeded).
void write_output(const std::string& path, std::string_view content);

// One rule for every figure (render, plot, ape --plot, the workbench's --screenshot): figures are
// PNG, so the path is "-" (standard output) or ends in .png (any case); then checked as every
// output is (io::check_output_path), before any work. InputError naming the option otherwise.
void check_png_output(const std::string& option, const std::string& path);
// Writes PNG bytes by write_output's rule.
void write_png_output(const std::string& path, const std::vector<unsigned char>& png);

Gait load_gait(const std::string& path);

// `--gait FILE` or `--preset NAME` (a shipped gait, `gaittrust presets`): every command that takes
// a gait file takes a preset name in its place, never both. Commands that evaluate the gait also
// take the robot: `--robot FILE.urdf [--head-link L] [--tip-link L] [--camera-link L]
// [--camera-axis A]` (conventions.md 18), over the gait file's robot.urdf.
struct GaitArgument {
  std::string file, preset;
  RobotSource robot_source;  // --robot and its options
  CLI::Option* file_option = nullptr;
  CLI::Option* preset_option = nullptr;
  std::vector<CLI::Option*> robot_options;  // empty: the command takes no robot
  bool refuse_urdf = false;
  bool given() const;
  // The gait; InputError naming --preset for an unknown name, or naming --gait when neither was
  // given ("expected --gait F or --preset NAME"). A command without robot options refuses a gait
  // file that names a URDF (it would evaluate the built-in chain instead).
  Gait load() const;
  // The robot the gait is evaluated on; null: the built-in chain. InputError naming the option
  // (a bad --camera-axis, a link option without a robot), the URDF (its rules) or the counts.
  std::shared_ptr<const RobotChain> robot(const Gait& gait) const;
};
// evaluate: the robot options; phase_only: none, the gait gives only its phase (replay); none:
// none, and a gait file naming a URDF is refused (the command would use the built-in chain).
enum class RobotOptions { none, phase_only, evaluate };
void add_gait_argument(CLI::App* cmd, GaitArgument& gait,
                       const std::string& file_help = "Gait file (*.gait.json)",
                       RobotOptions robot = RobotOptions::evaluate);
// Only the robot options (--robot, --head-link, --tip-link, --camera-link, --camera-axis), for a
// command whose gait comes by another option (gait fit --like).
void add_robot_options(CLI::App* cmd, GaitArgument& gait);

// Throws InputError naming the option when value is outside [lo, hi].
void check_int_option(const std::string& option, long long value, long long lo, long long hi);
// --ros2-node: a valid ROS 2 node name (io::valid_ros2_node_name), else InputError.
void check_ros2_node_option(const std::string& name);
void check_number_option(const std::string& option, double value, double lo, double hi);

// A progress bar on stderr, only when stderr is a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  bool enabled() const { return enabled_; }
  void update(long long done, long long total);

 private:
  std::string label_;
  bool enabled_;
  int last_permille_ = -1;
};

// Runs a program body under the exit-code convention of cli.md: 0 success, 2 bad usage or input
// (one line on stderr, prefixed by the program's name), 1 an internal failure.
int run_with_exit_codes(CLI::App& app, const char* program, const std::function<void()>& body);

// "se3", "sim3" or "none" (throws InputError naming --align).
Alignment parse_alignment(const std::string& name);
// Reads both files; two files must both be TUM or both KITTI. Warnings go to stderr.
std::pair<Trajectory, Trajectory> load_trajectory_pair(const std::string& estimate,
                                                       const std::string& groundtruth);
// Vertex times for a graph from `--stamps` (empty path: none, the id is the time); every vertex
// must have one (InputError naming the file and the vertex).
std::map<long long, double> load_vertex_stamps(const std::string& path, const PoseGraph& graph);
// CLI11's "--name is required" for an option that is required only in some forms of a command.
void require_option(const std::string& name, const std::string& value);
// --clip-information (graph optimize, replay): sets the negative eigenvalues of indefinite
// information blocks to zero and says on stderr how many, of how many edges.
void clip_information_option(PoseGraph& graph, const std::string& source);
// Alignment needs at least 3 associated pairs, any metric at least 1.
void check_enough_pairs(std::size_t pairs, Alignment alignment);

// Each subcommand adds itself to the app.
void add_presets_commands(CLI::App& app);
void add_curve_command(CLI::App& app);
void add_trust_command(CLI::App& app);
void add_timing_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_summary_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_ate_command(CLI::App& app);
void add_ape_command(CLI::App& app);
void add_rpe_command(CLI::App& app);
void add_graph_command(CLI::App& app);
void add_replay_command(CLI::App& app);
void add_locomote_command(CLI::App& app);
void add_servo_command(CLI::App& app);
void add_gait_optimize_command(CLI::App& app);

void add_robot_command(CLI::App& app);
void add_gait_command(CLI::App& app);
// "WxH" with sane limits; throws InputError naming --size.
void parse_size(const std::string& text, int* width, int* height);

}  // namespace gaittrust::cli
