#include <gaittrust/model/presets.hpp>
#include <numbers>

namespace gaittrust {

namespace {

constexpr double kPi = std::numbers::pi;

Gait make(std::string name, std::string description, Wave lateral, Wave dorsal, double delta) {
  Gait g;
  g.name = std::move(name);
  g.description = std::move(description);
  g.lateral = lateral;
  g.dorsal = dorsal;
  g.dorsal_phase_shift_rad = delta;
  return g;
}

std::vector<Gait> build_presets() {
  std::vector<Gait> all;
  // conventions.md section 8; the paper's section IV-A. Its table gives the lateral wave k = 2.
  const double a_slither = 0.15 * kPi / 2.0;
  const double slope_slither = 0.4 * (kPi / 2.0) / 15.0;
  all.push_back(make("slither",
                     "Slithering (paper sec. IV-A; conventions.md sec. 8): tapered lateral wave "
                     "1/8 cycle/module at twice the dorsal wave's rate, dorsal 1/14 cycle/module.",
                     Wave{0.0, a_slither, slope_slither, 2.0 * kPi / 8.0, 2},
                     Wave{0.0, a_slither, slope_slither, 2.0 * kPi / 14.0, 1}, 0.0));
  // The paper's section IV-B: amplitude 0.6 rad, 0.0465 cycles/module, delta = 3 pi / 4.
  all.push_back(make("sidewind",
                     "Sidewinding (paper sec. IV-B; conventions.md sec. 8): equal waves, A = 0.6 "
                     "rad, 0.0465 cycle/module, dorsal shifted by 3 pi/4.",
                     Wave{0.0, 0.6, 0.0, 2.0 * kPi * 0.0465, 1},
                     Wave{0.0, 0.6, 0.0, 2.0 * kPi * 0.0465, 1}, 3.0 * kPi / 4.0));
  // The remaining four follow the parameterised-gait forms of Tesch et al., "Parameterized and
  // Scripted Gaits for Modular Snake Robots", Advanced Robotics 23(9), 2009; the amplitudes and
  // frequencies are typical values in the ranges reported there, not fitted to a robot.
  all.push_back(make("rolling",
                     "Rolling (Tesch et al. 2009): equal lateral and dorsal amplitude 0.35 rad, "
                     "zero spatial frequency (an arc), waves a quarter cycle apart.",
                     Wave{0.0, 0.35, 0.0, 0.0, 1}, Wave{0.0, 0.35, 0.0, 0.0, 1}, kPi / 2.0));
  all.push_back(make("lateral_undulation",
                     "Lateral undulation (Tesch et al. 2009; Hirose's serpenoid): lateral wave "
                     "only, A = 0.7 rad, 1/8 cycle/module; dorsal joints straight.",
                     Wave{0.0, 0.7, 0.0, 2.0 * kPi / 8.0, 1}, Wave{0.0, 0.0, 0.0, 0.0, 1}, 0.0));
  all.push_back(make("linear_progression",
                     "Linear progression (Tesch et al. 2009): dorsal travelling wave only, A = 0.4 "
                     "rad, 1/8 cycle/module; lateral joints straight.",
                     Wave{0.0, 0.0, 0.0, 0.0, 1}, Wave{0.0, 0.4, 0.0, 2.0 * kPi / 8.0, 1}, 0.0));
  all.push_back(make("rolling_helix",
                     "Rolling helix (Tesch et al. 2009, pole climbing): equal amplitudes 0.5 rad, "
                     "0.05 cycle/module, quarter-cycle shift: a helix that rolls.",
                     Wave{0.0, 0.5, 0.0, 2.0 * kPi * 0.05, 1},
                     Wave{0.0, 0.5, 0.0, 2.0 * kPi * 0.05, 1}, kPi / 2.0));
  return all;
}

}  // namespace

const std::vector<Gait>& presets() {
  static const std::vector<Gait> all = build_presets();
  return all;
}

std::optional<Gait> find_preset(std::string_view name) {
  for (const Gait& g : presets()) {
    if (g.name == name) {
      return g;
    }
  }
  return std::nullopt;
}

}  // namespace gaittrust
