#include "optimize/trust_objectives.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/text/number_format.hpp>
#include <limits>

namespace gaittrust::optimize {

const std::vector<ObjectiveDef>& objective_defs() {
  static const std::vector<ObjectiveDef> defs = {
      {Objective::trusted_share, "trusted-share", "trusted_share", true, false, true,
       "share of the cycle the table trusts (sum of trusted interval widths)"},
      {Objective::max_window, "max-window", "max_window", true, false, true,
       "the longest trusted interval (phase share)"},
      {Objective::blur, "blur", "blur_px", false, false, false,
       "the worst motion blur at a trusted phase (px, the gait's own timing)"},
      {Objective::speed, "speed", "distance_m_per_cycle", true, true, false,
       "distance per cycle on MuJoCo, as locomote reports it (m)"},
      {Objective::cost_of_transport, "cost-of-transport", "cost_of_transport", false, true, false,
       "mechanical work / (weight x distance), as locomote reports it"},
      {Objective::trusted_frames_per_m, "trusted-frames-per-m", "trusted_frames_per_m", true, true,
       false,
       "trusted seconds per cycle x fps / distance per cycle (the designed timing with "
       "--blur-px)"},
      {Objective::joint_speed, "joint-speed", "joint_speed_rad_s", false, false, false,
       "the fastest commanded joint speed (rad/s, the gait's own timing)"},
      {Objective::feasible_rate, "feasible-rate", "feasible_rate_cycles_per_s", true, false, false,
       "the highest average rate the servo-feasible timing designer reaches (cycles/s) under "
       "--max-joint-speed (default: the robot's limit) and --max-phase-accel, as timing reports "
       "it"},
  };
  return defs;
}

const ObjectiveDef& objective_def(Objective id) {
  for (const auto& d : objective_defs()) {
    if (d.id == id) {
      return d;
    }
  }
  return objective_defs().front();
}

std::string objective_name_list() {
  std::string out;
  for (const auto& d : objective_defs()) {
    out += (out.empty() ? "" : ", ") + std::string(d.name);
  }
  return out;
}

std::string objective_help() {
  std::string out;
  for (const auto& d : objective_defs()) {
    out += (out.empty() ? "" : "; ") + std::string(d.name) + ": " + std::string(d.description) +
           (d.maximise ? ", maximised" : ", minimised") + (d.needs_physics ? " (physics)" : "");
  }
  return out;
}

bool parse_finite_number(std::string_view text, double& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return !text.empty() && ec == std::errc() && ptr == end && std::isfinite(out);
}

namespace {

const ObjectiveDef& named_objective(std::string_view name, const std::string& source) {
  for (const auto& d : objective_defs()) {
    if (d.name == name) {
      return d;
    }
  }
  throw InputError(
      source, "",
      "expected an objective (" + objective_name_list() + "), got '" + std::string(name) + "'");
}

}  // namespace

std::vector<Objective> parse_objective_list(const std::string& list, const std::string& source) {
  std::vector<Objective> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = list.find(',', start);
    const std::string name = list.substr(start, comma == std::string::npos ? comma : comma - start);
    const Objective id = named_objective(name, source).id;
    if (std::find(out.begin(), out.end(), id) != out.end()) {
      throw InputError(source, "", "expected each objective once, got '" + name + "' twice");
    }
    out.push_back(id);
    if (comma == std::string::npos) {
      return out;
    }
    start = comma + 1;
  }
}

double Constraint::violation(double value) const {
  return at_least ? std::max(0.0, bound - value) : std::max(0.0, value - bound);
}

Constraint parse_constraint(const std::string& text, const std::string& source) {
  const std::string expected = "expected NAME>=VALUE or NAME<=VALUE (NAME one of " +
                               objective_name_list() + "), got '" + text + "'";
  const auto ge = text.find(">="), le = text.find("<=");
  if ((ge == std::string::npos) == (le == std::string::npos)) {
    throw InputError(source, "", expected);
  }
  const std::size_t at = ge != std::string::npos ? ge : le;
  Constraint c;
  c.objective = named_objective(text.substr(0, at), source).id;
  c.at_least = ge != std::string::npos;
  if (!parse_finite_number(std::string_view(text).substr(at + 2), c.bound)) {
    throw InputError(source, "", expected);
  }
  return c;
}

void check_constraints_satisfiable(const std::vector<Constraint>& constraints,
                                   const std::string& source) {
  for (const auto& d : objective_defs()) {
    // The shares are in [0, 1], the others in [0, inf).
    double lo = 0.0, hi = d.is_share ? 1.0 : HUGE_VAL;
    for (const auto& c : constraints) {
      if (c.objective == d.id) {
        (c.at_least ? lo : hi) = c.at_least ? std::max(lo, c.bound) : std::min(hi, c.bound);
      }
    }
    if (lo > hi) {
      throw InputError(source, "",
                       "expected constraints some value can meet, got " + std::string(d.name) +
                           " >= " + io::format_number(lo) + " and <= " + io::format_number(hi) +
                           " (its values are in [0, " + (d.is_share ? "1" : "inf") + "])");
    }
  }
}

double TrustScore::value(Objective id) const {
  switch (id) {
    case Objective::trusted_share:
      return trusted_share;
    case Objective::max_window:
      return max_window;
    case Objective::blur:
      return blur_px;
    default:
      break;  // not a trust objective
  }
  return std::numeric_limits<double>::quiet_NaN();
}

TrustScore score_trust(const DeviationCurve& curve, const TrustTable& table,
                       const BlurCamera& camera) {
  TrustScore s;
  if (!curve.angular_speed_rad_cycle.empty()) {
    double fastest_deg_s = 0.0;
    for (int i = 0; i < curve.samples; ++i) {
      if (table.evaluate(curve.phase(i)) > 0.0) {
        fastest_deg_s = std::max(fastest_deg_s, curve.angular_speed_deg_s(i));
      }
    }
    s.blur_px = blur_px(fastest_deg_s, camera.exposure_s, camera.focal_px);
  }
  s.trusted_share = table.trusted_fraction();
  std::vector<TrustInterval> runs = table.intervals;
  if (table.kind == TrustKind::sampled) {
    std::vector<bool> mask(table.samples.size());
    for (std::size_t i = 0; i < mask.size(); ++i) {
      mask[i] = table.samples[i] > 0.0;
    }
    runs = runs_to_intervals(mask);
  }
  for (const auto& r : runs) {
    if (r.trust > 0.0) {
      s.max_window = std::max(s.max_window, r.width());
    }
  }
  return s;
}

TrustEvaluator::TrustEvaluator(const TrustRule& rule, std::shared_ptr<const RobotChain> robot,
                               bool with_blur, const BlurCamera& camera)
    : rule_(rule), with_blur_(with_blur), camera_(camera), robot_(std::move(robot)) {}

TrustScore TrustEvaluator::evaluate(const Gait& gait) {
  // The speed only where the rule reads it: the deviation alone is about half the work.
  const CurveParts parts = rule_.max_speed_deg_s || with_blur_ ? CurveParts::deviation_and_speed
                                                               : CurveParts::deviation_only;
  if (robot_) {
    compute_curve(gait, robot_, rule_.samples, curve_, parts);
  } else {
    compute_curve(gait, rule_.samples, workspace_, curve_, parts);
  }
  table_ = make_trust_table(curve_, rule_, gait.name);
  return score_trust(curve_, table_, camera_);
}

}  // namespace gaittrust::optimize
