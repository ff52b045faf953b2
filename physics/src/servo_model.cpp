#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/physics/servo_model.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <gaittrust/text/number_format.hpp>
#include <nlohmann/json.hpp>

namespace gaittrust::physics {

double servo_step(const ServoModel& m, double y, double target, double dt_s) {
  double change = target - y;
  if (m.time_constant_s > 0.0) {
    change *= std::min(1.0, dt_s / m.time_constant_s);
  }
  const double most = m.max_speed_rad_s * dt_s;
  return y + std::clamp(change, -most, most);
}

namespace {

// The commands at time t, linear between rows, held outside them.
void command_at(const JointLog& log, double t, std::span<double> out) {
  const auto upper = std::upper_bound(log.time_s.begin(), log.time_s.end(), t);
  const std::size_t i =
      upper == log.time_s.begin() ? 0 : static_cast<std::size_t>(upper - log.time_s.begin()) - 1;
  const std::size_t k = std::min(i + 1, log.rows() - 1);
  const double w =
      k == i ? 0.0 : std::clamp((t - log.time_s[i]) / (log.time_s[k] - log.time_s[i]), 0.0, 1.0);
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j] = (1.0 - w) * log.row(i)[j] + w * log.row(k)[j];
  }
}

double rms(std::span<const double> a, std::span<const double> b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sum += (a[i] - b[i]) * (a[i] - b[i]);
  }
  return std::sqrt(sum / static_cast<double>(a.size()));
}

}  // namespace

std::vector<double> servo_response(const ServoModel& m, const JointLog& commands,
                                   std::span<const double> time_s, std::span<const double> start) {
  const std::size_t n = start.size();
  std::vector<double> y(start.begin(), start.end()), out, u(n);
  out.reserve(time_s.size() * n);
  out.insert(out.end(), y.begin(), y.end());
  for (std::size_t r = 1; r < time_s.size(); ++r) {
    const double span = time_s[r] - time_s[r - 1];
    const int steps = std::max(1, static_cast<int>(std::ceil(span / 1e-3)));
    const double dt = span / steps;
    for (int s = 1; s <= steps; ++s) {
      command_at(commands, time_s[r - 1] + s * dt - m.delay_s, u);
      for (std::size_t j = 0; j < n; ++j) {
        y[j] = servo_step(m, y[j], u[j], dt);
      }
    }
    out.insert(out.end(), y.begin(), y.end());
  }
  return out;
}

namespace {

double fit_error(const ServoModel& m, const JointLog& commands, const JointLog& states) {
  const std::vector<double> y = servo_response(m, commands, states.time_s, states.row(0));
  return rms(y, states.angles_rad);
}

}  // namespace

ServoFit fit_servo(const JointLog& commands, const JointLog& states) {
  if (commands.joints != states.joints) {
    throw InputError(states.source, "",
                     "expected as many joints as " + commands.source + " (" +
                         std::to_string(commands.joints) + "), got " +
                         std::to_string(states.joints));
  }
  if (states.time_s.back() <= commands.time_s.front() ||
      states.time_s.front() >= commands.time_s.back()) {
    throw InputError(states.source, "", "expected times that overlap " + commands.source + "'s");
  }
  ServoFit fit;
  fit.rows = states.rows();
  fit.joints = states.joints;
  double best = fit_error(fit.model, commands, states);
  fit.ideal_rms_rad = best;
  // A coarse grid of all three together (the error has other valleys: from a lag-free start the
  // rounds below settled on a 0.13 s delay for lab_snake's 0.25 s lag), then each parameter over
  // its fine grid with the others held, three rounds; then halving steps around each.
  for (int d = 0; d <= 10; ++d) {
    for (int t = 0; t <= 15; ++t) {
      for (int w = 0; w <= 15; ++w) {
        const ServoModel trial{0.05 * d, t == 0 ? 0.0 : 0.01 * std::pow(200.0, (t - 1) / 14.0),
                               w == 0 ? kNoLimit : 0.2 * std::pow(150.0, (w - 1) / 14.0)};
        const double e = fit_error(trial, commands, states);
        if (e < best) {
          best = e;
          fit.model = trial;
        }
      }
    }
  }
  // Then a pattern search around it, every neighbour of the 26 at once (the valley runs
  // diagonally: a longer lag trades against a higher speed limit), in log steps for the lag and
  // the limit, the steps halved when no neighbour is better.
  double steps[3] = {0.02, 0.2, 0.2};
  for (int iteration = 0; iteration < 400 && steps[0] > 5e-4; ++iteration) {
    ServoModel best_neighbour = fit.model;
    for (int code = 0; code < 27; ++code) {
      const int move[3] = {code % 3 - 1, code / 3 % 3 - 1, code / 9 - 1};
      ServoModel trial = fit.model;
      trial.delay_s = std::clamp(trial.delay_s + move[0] * steps[0], 0.0, 0.5);
      // No lag and no limit are ends of the grid: a step leaves them for the nearest value.
      if (trial.time_constant_s > 0.0) {
        trial.time_constant_s *= std::exp(move[1] * steps[1]);
      } else if (move[1] > 0) {
        trial.time_constant_s = 0.005;
      }
      if (std::isfinite(trial.max_speed_rad_s)) {
        trial.max_speed_rad_s *= std::exp(move[2] * steps[2]);
      } else if (move[2] < 0) {
        trial.max_speed_rad_s = 50.0;
      }
      const double e = code == 13 ? best + 1.0 : fit_error(trial, commands, states);
      if (e < best) {
        best = e;
        best_neighbour = trial;
      }
    }
    if (best_neighbour.delay_s == fit.model.delay_s &&
        best_neighbour.time_constant_s == fit.model.time_constant_s &&
        best_neighbour.max_speed_rad_s == fit.model.max_speed_rad_s) {
      for (double& step : steps) step *= 0.5;
    }
    fit.model = best_neighbour;
  }
  fit.rms_rad = best;
  return fit;
}

std::vector<ServoFit> fit_servo_per_joint(const JointLog& commands, const JointLog& states) {
  if (commands.joints != states.joints) {
    return {fit_servo(commands, states)};  // its error names the counts
  }
  // One column of a log, as a log of one joint.
  auto column = [](const JointLog& log, int j) {
    JointLog one;
    one.source = log.source + " joint " + std::to_string(j);
    one.time_s = log.time_s;
    one.joints = 1;
    one.angles_rad.reserve(log.rows());
    for (std::size_t r = 0; r < log.rows(); ++r) {
      one.angles_rad.push_back(log.row(r)[static_cast<std::size_t>(j)]);
    }
    return one;
  };
  std::vector<ServoFit> fits;
  for (int j = 0; j < states.joints; ++j) {
    fits.push_back(fit_servo(column(commands, j), column(states, j)));
  }
  return fits;
}

namespace {

nlohmann::json model_json(const ServoModel& m) {
  return {{"delay_s", m.delay_s},
          {"time_constant_s", m.time_constant_s},
          {"max_speed_rad_s", std::isfinite(m.max_speed_rad_s) ? nlohmann::json(m.max_speed_rad_s)
                                                               : nlohmann::json()}};
}

}  // namespace

std::string format_servo(const ServoFit& fit, const std::string& commands,
                         const std::string& states, const std::vector<ServoFit>& per_joint) {
  nlohmann::json j = {
      {"format", "gaittrust.servo/1"},
      {"model", per_joint.empty() ? "one for all joints: y' = clamp((u(t - delay_s) - y) / "
                                    "time_constant_s, +-max_speed_rad_s)"
                                  : "one per joint (joints[j]) and one for all (the top-level "
                                    "keys): y' = clamp((u(t - delay_s) - y) / time_constant_s, "
                                    "+-max_speed_rad_s)"}};
  j.update(model_json(fit.model));
  j["fit"] = {{"commands", commands},   {"states", states},
              {"rows", fit.rows},       {"joints", fit.joints},
              {"rms_rad", fit.rms_rad}, {"ideal_rms_rad", fit.ideal_rms_rad}};
  for (const ServoFit& f : per_joint) {
    nlohmann::json one = model_json(f.model);
    one["rms_rad"] = f.rms_rad;
    one["ideal_rms_rad"] = f.ideal_rms_rad;
    j["joints"].push_back(one);
  }
  return j.dump(2) + "\n";
}

namespace {

// One model's keys of a JSON object (the top level, or joints[j]), checked.
ServoModel model_of(const nlohmann::json& j, const std::string& source, const std::string& at) {
  ServoModel m;
  auto number = [&](const char* key, double lo, double hi, bool null_is_none) {
    const std::string where = at + key;
    if (!j.contains(key)) throw InputError(source, where, "expected this key, it is missing");
    if (null_is_none && j[key].is_null()) return kNoLimit;
    if (!j[key].is_number() || !(j[key].get<double>() >= lo && j[key].get<double>() <= hi)) {
      throw InputError(source, where,
                       "expected a number in [" + io::format_number(lo) + ", " +
                           io::format_number(hi) + "]" +
                           (null_is_none ? " or null (no limit)" : ""));
    }
    return j[key].get<double>();
  };
  m.delay_s = number("delay_s", 0.0, 10.0, false);
  m.time_constant_s = number("time_constant_s", 0.0, 100.0, false);
  m.max_speed_rad_s = number("max_speed_rad_s", 1e-6, 1e4, true);
  return m;
}

}  // namespace

ServoModels parse_servo_models(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, "", std::string("expected JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != "gaittrust.servo/1") {
    throw InputError(source, "format", "expected \"gaittrust.servo/1\"");
  }
  ServoModels out;
  out.all = model_of(j, source, "");
  if (j.contains("joints")) {
    if (!j["joints"].is_array() || j["joints"].empty()) {
      throw InputError(source, "joints", "expected an array of one model per joint");
    }
    for (std::size_t k = 0; k < j["joints"].size(); ++k) {
      const std::string at = "joints[" + std::to_string(k) + "].";
      if (!j["joints"][k].is_object()) {
        throw InputError(source, at, "expected an object (delay_s, time_constant_s, ...)");
      }
      out.joints.push_back(model_of(j["joints"][k], source, at));
    }
  }
  return out;
}

ServoModel parse_servo(const std::string& text, const std::string& source) {
  return parse_servo_models(text, source).all;
}

ServoModels read_servo_models(const std::string& path) {
  return parse_servo_models(io::read_text_file(path, 1 << 20), path);
}

ServoModel read_servo_file(const std::string& path) {
  return parse_servo(io::read_text_file(path, 1 << 20), path);
}

}  // namespace gaittrust::physics
