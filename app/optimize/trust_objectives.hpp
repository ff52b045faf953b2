#pragma once
// The objectives `gaittrust optimize` scores a gait by (docs/optimise.md): their names, which way
// is better, the CSV column, whether they need the physics library, and the trust-only ones
// measured from a gait's trust table (motion_objectives.hpp has the others). A constraint
// (`trusted-share>=0.2`, `joint-speed<=3`) bounds one of them.
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <gaittrust/trust/trust.hpp>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace gaittrust::optimize {

enum class Objective {
  trusted_share,
  max_window,
  blur,
  speed,
  cost_of_transport,
  trusted_frames_per_m,
  joint_speed,
  feasible_rate
};

struct ObjectiveDef {
  Objective id;
  std::string_view name;    // as --objectives and --constraint spell it
  std::string_view column;  // the CSV column: the name with '-' as '_', and its unit
  bool maximise;
  bool needs_physics;  // a locomotion run on MuJoCo per gait
  bool is_share;       // a phase share, in [0, 1] (else in [0, inf))
  std::string_view description;
};

// Every objective, in the order of all.csv's columns.
const std::vector<ObjectiveDef>& objective_defs();
const ObjectiveDef& objective_def(Objective id);
// "trusted-share, max-window" for help texts and messages.
std::string objective_name_list();
// "trusted-share: ..., minimised; ..." for --help.
std::string objective_help();
// The whole of `text` as a finite number (the options' numbers: LO, HI, a bound).
bool parse_finite_number(std::string_view text, double& out);
// A comma-separated list of names, each once; else InputError naming `source`.
std::vector<Objective> parse_objective_list(const std::string& list, const std::string& source);

struct Constraint {
  Objective objective;
  bool at_least;  // >= (else <=)
  double bound;
  // How far a value is outside the bound (0 inside).
  double violation(double value) const;
};
// "NAME>=V" or "NAME<=V"; else InputError naming `source`.
Constraint parse_constraint(const std::string& text, const std::string& source);
// InputError naming `source` when the constraints on one objective leave no value (a lower bound
// above an upper one), or a bound no value of the objective can meet.
void check_constraints_satisfiable(const std::vector<Constraint>& constraints,
                                   const std::string& source);

// The camera of the blur objective (timing's defaults: the simulated Kinect).
struct BlurCamera {
  double exposure_s = kDefaultExposureS;
  double focal_px = kDefaultFocalPx;
};

// The trust-only objectives of one gait.
struct TrustScore {
  double trusted_share = 0.0;  // the table's trusted fraction: the sum of its interval widths
  double max_window = 0.0;     // the widest trusted interval (phase share)
  double blur_px = 0.0;        // the worst blur at a trusted sample (0 when none is trusted)
  double value(Objective id) const;
};
// The blur is measured only when `curve` has the angular speed.
TrustScore score_trust(const DeviationCurve& curve, const TrustTable& table,
                       const BlurCamera& camera);

// Scores gaits the way `gaittrust trust` builds their tables (the same curve, the same rule),
// reusing one curve buffer: not shared between threads. The angular speed (twice the work) only
// when `with_blur` or the rule reads it.
class TrustEvaluator {
 public:
  TrustEvaluator(const TrustRule& rule, std::shared_ptr<const RobotChain> robot, bool with_blur,
                 const BlurCamera& camera);
  // The gait must be valid (validate()).
  TrustScore evaluate(const Gait& gait);
  // The last evaluated gait's curve and table (the timing designer's input).
  const DeviationCurve& curve() const { return curve_; }
  const TrustTable& table() const { return table_; }

 private:
  TrustRule rule_;
  bool with_blur_;
  BlurCamera camera_;
  std::shared_ptr<const RobotChain> robot_;
  CurveWorkspace workspace_;  // the built-in chain's kernel buffers
  DeviationCurve curve_;
  TrustTable table_;
};

}  // namespace gaittrust::optimize
