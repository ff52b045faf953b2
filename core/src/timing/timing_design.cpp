#include <algorithm>
#include <cmath>
#include <gaittrust/error.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/timing/timing_design.hpp>
#include <numbers>
#include <optional>

namespace gaittrust {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
// The lead-in before a trusted sample, as a share of a sample step.
constexpr double kLeadInSteps = 0.01;
// The limit is kept with this relative margin, so that another implementation of the curve,
// rounding differently, still finds the speed within the limit.
constexpr double kLimitMargin = 1e-6;
// The fine speed model has at least this many sub-steps per cycle (a multiple of the samples).
constexpr int kFineSpeedSamples = 4096;
constexpr double kFlipDeg = 90.0;

// Every phase in [0, 1) where the trust table's G may change.
std::vector<double> trust_boundaries(const TrustTable& trust) {
  std::vector<double> out;
  if (trust.kind == TrustKind::step) {
    for (const auto& iv : trust.intervals) {
      out.push_back(wrap_phase(iv.begin));
      out.push_back(wrap_phase(iv.end));
    }
  } else {
    const auto n = static_cast<double>(trust.samples.size());
    for (std::size_t k = 0; k < trust.samples.size(); ++k) {
      out.push_back(static_cast<double>(k) / n);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

double rate_at(const TimingPiece& p, double base) {
  return std::min(base, p.max_rate_cycles_per_s);
}

void check_base(double base) {
  if (!(std::isfinite(base) && base > 0.0)) {
    throw InputError("timing", "base rate",
                     "expected a finite number of cycles/s > 0, got " + io::format_number(base));
  }
}

// The fastest phase rate (cycles/s) that keeps a head turning speed_deg_cycle per cycle within
// limit_deg_s.
double allowed_rate(double limit_deg_s, double speed_deg_cycle) {
  return speed_deg_cycle > 0.0 ? limit_deg_s / speed_deg_cycle : kInf;
}

// The fine speed model: k sub-steps per sample step, from the curve's gait when it has one (else
// the sample steps themselves). A trusted sub-step runs no faster than the limit of the fastest
// of it and its two neighbours, so a reader sampling the speed anywhere near a trusted phase, at
// any resolution, finds the limit met. Without sub-steps (k = 1) the curve's own steps are the
// model, each at its own limit, as a curve CSV's reader sees it.
struct FineSpeedModel {
  int k = 1;
  std::vector<double> speed_deg_cycle;  // per sub-step
  std::vector<double> allowed;          // the fastest phase rate per sub-step
};

FineSpeedModel fine_speed_model(const DeviationCurve& curve,
                                const std::vector<double>& speed_deg_cycle, double limit_deg_s) {
  const int s = curve.samples;
  FineSpeedModel m;
  m.speed_deg_cycle = speed_deg_cycle;
  if (curve.gait && s < kFineSpeedSamples) {
    m.k = (kFineSpeedSamples + s - 1) / s;
    const DeviationCurve fine = compute_curve(*curve.gait, curve.robot, s * m.k);
    m.speed_deg_cycle.resize(fine.angular_speed_rad_cycle.size());
    for (std::size_t j = 0; j < m.speed_deg_cycle.size(); ++j) {
      m.speed_deg_cycle[j] = fine.angular_speed_rad_cycle[j] * kDegPerRad;
    }
  }
  const int nf = s * m.k;
  m.allowed.resize(nf);
  for (int j = 0; j < nf; ++j) {
    // A neighbour that turns more than 90 deg within its sub-step is the virtual chassis's
    // frame flipping (conventions.md 5), not a speed that changes across the neighbourhood: it
    // is limited on itself only (it costs its angle / V there at any resolution).
    auto neighbour = [&](int n) {
      const double u = m.speed_deg_cycle[(n + nf) % nf];
      return u > kFlipDeg * nf ? 0.0 : u;
    };
    m.allowed[j] = allowed_rate(
        limit_deg_s, m.k == 1
                         ? m.speed_deg_cycle[j]
                         : std::max({neighbour(j - 1), m.speed_deg_cycle[j], neighbour(j + 1)}));
  }
  return m;
}

// The cuts of sample step [x0, x1) into pieces: the trust table's boundaries inside it (from
// next_bound on, which moves past them), the fine model's sub-steps, the lead-in's start; sorted,
// without near-duplicates (two intervals may share an end), then the step's end.
std::vector<double> step_cuts(int i, int k, int nf, double x0, double x1, double tiny,
                              const std::vector<double>& bounds, std::size_t& next_bound,
                              std::optional<double> lead_in_start) {
  std::vector<double> cuts{x0};
  while (next_bound < bounds.size() && bounds[next_bound] < x1 - tiny) {
    if (bounds[next_bound] > x0 + tiny) {
      cuts.push_back(bounds[next_bound]);
    }
    ++next_bound;
  }
  for (int m = 1; m < k; ++m) {
    cuts.push_back(static_cast<double>(i * k + m) / nf);
  }
  if (lead_in_start) {
    cuts.push_back(*lead_in_start);
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<double> distinct{x0};
  for (double c : cuts) {
    if (c > distinct.back() + tiny) {
      distinct.push_back(c);
    }
  }
  distinct.push_back(x1);
  return distinct;
}

}  // namespace

double blur_limit_deg_s(double blur_px, double exposure_s, double focal_px) {
  return blur_px / (focal_px * exposure_s) * kDegPerRad;
}

double blur_px(double speed_deg_s, double exposure_s, double focal_px) {
  return speed_deg_s / kDegPerRad * exposure_s * focal_px;
}

TimingDesigner::TimingDesigner(const DeviationCurve& curve, const TrustTable& trust,
                               double max_speed_deg_s)
    : max_speed_deg_s_(max_speed_deg_s) {
  if (!(std::isfinite(max_speed_deg_s) && max_speed_deg_s > 0.0)) {
    throw InputError(
        "timing", "speed limit",
        "expected a finite speed > 0 deg/s, got " + io::format_number(max_speed_deg_s));
  }
  const int s = curve.samples;
  if (s < 1 || curve.angular_speed_rad_cycle.size() != static_cast<std::size_t>(s)) {
    throw InputError("timing", "curve", "expected a curve with its angular speeds");
  }
  const double limit = max_speed_deg_s * (1.0 - kLimitMargin);
  speed_deg_cycle_.resize(s);
  trusted_sample_.resize(s);
  std::vector<double> allowed(s);  // V / w_i: the fastest phase rate at sample i
  for (int i = 0; i < s; ++i) {
    speed_deg_cycle_[i] = curve.angular_speed_rad_cycle[i] * kDegPerRad;
    // A frame flip (more than 90 deg within a step) is left to the fine rule's sub-step.
    allowed[i] =
        speed_deg_cycle_[i] > kFlipDeg * s ? kInf : allowed_rate(limit, speed_deg_cycle_[i]);
    trusted_sample_[i] = trust.evaluate(curve.phase(i)) > 0.0;
  }
  const FineSpeedModel fine = fine_speed_model(curve, speed_deg_cycle_, limit);
  const int k = fine.k;
  const int nf = s * k;
  const std::vector<double> bounds = trust_boundaries(trust);
  const double step = 1.0 / s;
  const double tiny = 1e-9 * step;  // boundaries closer than this to a sample are at the sample
  std::size_t next_bound = 0;
  bool any = false;
  cell_first_piece_.reserve(s + 1);
  for (int i = 0; i < s; ++i) {
    const int j = (i + 1) % s;
    const double x0 = curve.phase(i);
    const double x1 = i + 1 == s ? 1.0 : curve.phase(i + 1);
    const double cell_limit = trusted_sample_[i] ? allowed[i] : kInf;
    const bool lead_in = trusted_sample_[j] && allowed[j] < kInf;
    const double lead_in_start = x1 - kLeadInSteps * step;
    const std::vector<double> cuts =
        step_cuts(i, k, nf, x0, x1, tiny, bounds, next_bound,
                  lead_in ? std::optional<double>(lead_in_start) : std::nullopt);
    cell_first_piece_.push_back(pieces_.size());
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      TimingPiece p;
      p.begin = cuts[c];
      p.end = cuts[c + 1];
      const double mid = 0.5 * (p.begin + p.end);
      p.trusted = trust.evaluate(mid) > 0.0;
      const int sub = std::clamp(static_cast<int>(std::floor(mid * nf)), i * k, i * k + k - 1);
      p.speed_deg_cycle = fine.speed_deg_cycle[sub];
      // The sample rule: the lead-in before a trusted sample, and the step's first piece after
      // one (where the rate at the sample is read from the right) at the sample's limit, even
      // where G = 0 there. The rest of the step is slowed only where G > 0 (a whole step at the
      // sample's limit would cost a whole step's slowdown for an interval narrower than one).
      const bool in_lead_in = lead_in && p.begin >= lead_in_start - tiny;
      p.max_rate_cycles_per_s = in_lead_in ? allowed[j] : c == 0 ? cell_limit : kInf;
      if (p.trusted) {
        // Where G > 0 both models hold: the curve's own step speed (what a reader of the curve
        // sees anywhere in the step, e.g. the workbench's speed plot) and the fine one.
        p.max_rate_cycles_per_s =
            std::min({p.max_rate_cycles_per_s, allowed[i], fine.allowed[sub]});
      }
      any = any || p.trusted;
      pieces_.push_back(p);
    }
  }
  cell_first_piece_.push_back(pieces_.size());
  if (!any &&
      std::none_of(trusted_sample_.begin(), trusted_sample_.end(), [](bool b) { return b; })) {
    throw InputError("timing", "trust",
                     "expected a trusted interval (G > 0 somewhere in the cycle), got none");
  }
}

double TimingDesigner::cycle_time_s(double base) const {
  check_base(base);
  double t = 0.0;
  for (const auto& p : pieces_) {
    t += (p.end - p.begin) / rate_at(p, base);
  }
  return t;
}

double TimingDesigner::trusted_time_s(double base) const {
  check_base(base);
  double t = 0.0;
  for (const auto& p : pieces_) {
    if (p.trusted) {
      t += (p.end - p.begin) / rate_at(p, base);
    }
  }
  return t;
}

bool TimingDesigner::is_identity(double base) const {
  check_base(base);
  return std::all_of(pieces_.begin(), pieces_.end(),
                     [&](const TimingPiece& p) { return p.max_rate_cycles_per_s >= base; });
}

double TimingDesigner::min_cycle_time_s() const {
  double t = 0.0;
  for (const auto& p : pieces_) {
    if (std::isfinite(p.max_rate_cycles_per_s)) {
      t += (p.end - p.begin) / p.max_rate_cycles_per_s;
    }
  }
  return t;
}

std::optional<double> TimingDesigner::base_rate_for_cycle_time(double target_s) const {
  if (!(std::isfinite(target_s) && target_s > 0.0)) {
    return std::nullopt;
  }
  // With the limited pieces sorted by their limit R_1 <= R_2 <= ..., for C in [R_k, R_{k+1}]
  // the pieces up to k run at their limits and the rest at C: T(C) = P_k + Q_k / C, with P_k
  // their time and Q_k the phase left. T falls as C grows, so one bracket holds the answer.
  std::vector<std::pair<double, double>> limited;  // (R, width)
  double rest = 0.0;
  for (const auto& p : pieces_) {
    if (std::isfinite(p.max_rate_cycles_per_s)) {
      limited.emplace_back(p.max_rate_cycles_per_s, p.end - p.begin);
    } else {
      rest += p.end - p.begin;
    }
  }
  // Below the C -> infinity limit nothing reaches (decided here, not by the sums' rounding).
  const double least_s = min_cycle_time_s();
  if (rest > 0.0 ? target_s <= least_s : target_s < least_s) {
    return std::nullopt;
  }
  std::sort(limited.begin(), limited.end());
  std::vector<double> suffix_phase(limited.size() + 1, rest);  // Q_k
  for (std::size_t k = limited.size(); k-- > 0;) {
    suffix_phase[k] = suffix_phase[k + 1] + limited[k].second;
  }
  double fixed_s = 0.0;  // P_k
  for (std::size_t k = 0; k <= limited.size(); ++k) {
    const double lo = k == 0 ? 0.0 : limited[k - 1].first;
    const double hi = k < limited.size() ? limited[k].first : kInf;
    const double free_phase = suffix_phase[k];
    if (free_phase > 0.0 && target_s > fixed_s) {
      const double c = free_phase / (target_s - fixed_s);
      if (c <= hi) {
        return std::max(c, lo);
      }
    } else if (free_phase <= 0.0 && lo > 0.0) {
      return lo;  // every piece limited: any C >= the largest limit gives the least cycle
    }
    if (k < limited.size()) {
      fixed_s += limited[k].second / limited[k].first;
    }
  }
  return std::nullopt;
}

TimingTable TimingDesigner::design(double base, const std::string& gait,
                                   const std::string& sensor) const {
  check_base(base);
  TimingTable t;
  t.gait = gait;
  t.sensor = sensor;
  t.base_cycles_per_s = base;
  t.max_speed_deg_s = max_speed_deg_s_;
  t.knot_phase = {0.0};
  t.knot_time_s = {0.0};
  double trusted_s = 0.0;
  std::size_t k = 0;
  while (k < pieces_.size()) {
    // One knot segment per run of pieces at the same rate.
    const double rate = rate_at(pieces_[k], base);
    const double begin = pieces_[k].begin;
    std::size_t e = k;
    while (e < pieces_.size() && rate_at(pieces_[e], base) == rate) {
      if (pieces_[e].trusted) {
        trusted_s += (pieces_[e].end - pieces_[e].begin) / rate;
      }
      ++e;
    }
    const double end = pieces_[e - 1].end;
    t.knot_time_s.push_back(t.knot_time_s.back() + (end - begin) / rate);
    t.knot_phase.push_back(end);
    k = e;
  }
  t.cycle_time_s = t.knot_time_s.back();
  t.trusted_time_share = std::clamp(trusted_s / t.cycle_time_s, 0.0, 1.0);
  return t;
}

double TimingDesigner::peak_trusted_speed_deg_s(double base, bool warped) const {
  check_base(base);
  double peak = 0.0;
  const std::size_t s = trusted_sample_.size();
  for (std::size_t i = 0; i < s; ++i) {
    if (!trusted_sample_[i] || speed_deg_cycle_[i] > kFlipDeg * static_cast<double>(s)) {
      continue;  // a frame flip is not a speed (the fine rule's sub-step holds it)
    }
    double rate = base;
    if (warped) {
      const TimingPiece& right = pieces_[cell_first_piece_[i]];
      const TimingPiece& left = pieces_[(i == 0 ? pieces_.size() : cell_first_piece_[i]) - 1];
      rate = std::max(rate_at(right, base), rate_at(left, base));
    }
    peak = std::max(peak, speed_deg_cycle_[i] * rate);
  }
  // Between the samples too, on the fine speed model.
  for (const TimingPiece& p : pieces_) {
    if (p.trusted) {
      peak = std::max(peak, p.speed_deg_cycle * (warped ? rate_at(p, base) : base));
    }
  }
  return peak;
}

}  // namespace gaittrust
