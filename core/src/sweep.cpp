#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <gaittrust/curve.hpp>
#include <gaittrust/error.hpp>
#include <gaittrust/io/number_format.hpp>
#include <gaittrust/sweep.hpp>
#include <gaittrust/trust.hpp>
#include <thread>

namespace gaittrust {

namespace {

struct KeyAccess {
  std::string key;
  bool integer;
  double (*get)(const Gait&);
  void (*set)(Gait&, double);
};

#define GT_KEY(path, expr)                                                                   \
  KeyAccess {                                                                                \
    path, false, [](const Gait& g) { return g.expr; }, [](Gait& g, double v) { g.expr = v; } \
  }
#define GT_INT_KEY(path, expr)                                             \
  KeyAccess {                                                              \
    path, true, [](const Gait& g) { return static_cast<double>(g.expr); }, \
        [](Gait& g, double v) { g.expr = static_cast<int>(v); }            \
  }

std::vector<KeyAccess> build_keys() {
  std::vector<KeyAccess> keys = {
      GT_INT_KEY("robot.joints", robot.joints),
      GT_KEY("robot.module_length_m", robot.module_length_m),
      GT_KEY("robot.camera_mount.pitch_deg", robot.camera_mount.pitch_deg),
      GT_KEY("robot.camera_mount.yaw_deg", robot.camera_mount.yaw_deg),
      GT_KEY("dorsal_phase_shift_rad", dorsal_phase_shift_rad),
      GT_KEY("temporal_freq_rad_s", temporal_freq_rad_s),
  };
  const std::vector<KeyAccess> waves = {
      GT_KEY("lateral.offset_rad", lateral.offset_rad),
      GT_KEY("lateral.amplitude_rad", lateral.amplitude_rad),
      GT_KEY("lateral.amplitude_slope_rad", lateral.amplitude_slope_rad),
      GT_KEY("lateral.spatial_freq_rad", lateral.spatial_freq_rad),
      KeyAccess{"lateral.spatial_freq_cycles", false,
                [](const Gait& g) { return g.lateral.spatial_freq_cycles(); },
                [](Gait& g, double v) { g.lateral.spatial_freq_rad = 2.0 * std::numbers::pi * v; }},
      GT_INT_KEY("lateral.temporal_multiplier", lateral.temporal_multiplier),
      GT_KEY("dorsal.offset_rad", dorsal.offset_rad),
      GT_KEY("dorsal.amplitude_rad", dorsal.amplitude_rad),
      GT_KEY("dorsal.amplitude_slope_rad", dorsal.amplitude_slope_rad),
      GT_KEY("dorsal.spatial_freq_rad", dorsal.spatial_freq_rad),
      KeyAccess{"dorsal.spatial_freq_cycles", false,
                [](const Gait& g) { return g.dorsal.spatial_freq_cycles(); },
                [](Gait& g, double v) { g.dorsal.spatial_freq_rad = 2.0 * std::numbers::pi * v; }},
      GT_INT_KEY("dorsal.temporal_multiplier", dorsal.temporal_multiplier),
  };
  keys.insert(keys.end(), waves.begin(), waves.end());
  return keys;
}
#undef GT_KEY
#undef GT_INT_KEY

const std::vector<KeyAccess>& key_table() {
  static const std::vector<KeyAccess> keys = build_keys();
  return keys;
}

const KeyAccess& find_key(const std::string& key_path, const std::string& source) {
  for (const auto& k : key_table()) {
    if (k.key == key_path) {
      return k;
    }
  }
  std::string all;
  for (const auto& k : key_table()) {
    all += (all.empty() ? "" : ", ") + k.key;
  }
  throw InputError(source, "key " + key_path, "expected a numeric gait key: one of " + all);
}

double parse_double(const std::string& text, const std::string& source, const std::string& what) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) {
    throw InputError(source, what, "expected a finite number, got '" + text + "'");
  }
  return v;
}

}  // namespace

const std::vector<std::string>& gait_value_keys() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& k : key_table()) {
      n.push_back(k.key);
    }
    return n;
  }();
  return names;
}

void set_gait_value(Gait& gait, const std::string& key_path, double value,
                    const std::string& source) {
  const KeyAccess& k = find_key(key_path, source);
  if (!std::isfinite(value)) {
    throw InputError(source, "key " + key_path, "expected a finite number");
  }
  if (k.integer) {
    if (value != std::round(value) || std::fabs(value) > 1e6) {
      throw InputError(source, "key " + key_path,
                       "expected an integer, got " + io::format_number(value));
    }
  }
  k.set(gait, value);
}

double get_gait_value(const Gait& gait, const std::string& key_path, const std::string& source) {
  return find_key(key_path, source).get(gait);
}

double SweepAxis::value(int i) const {
  if (count == 1) {
    return start;
  }
  // Both ends exact: the last value is STOP itself, not an accumulated sum.
  if (i == count - 1) {
    return stop;
  }
  return start + (stop - start) * static_cast<double>(i) / (count - 1);
}

SweepAxis parse_sweep_axis(const std::string& text, const std::string& source) {
  const auto eq = text.find('=');
  const std::string expected = "expected KEY=START:STOP:COUNT, got '" + text + "'";
  if (eq == std::string::npos) {
    throw InputError(source, "", expected);
  }
  SweepAxis axis;
  axis.key = text.substr(0, eq);
  find_key(axis.key, source);
  const std::string rest = text.substr(eq + 1);
  const auto c1 = rest.find(':');
  const auto c2 = c1 == std::string::npos ? std::string::npos : rest.find(':', c1 + 1);
  if (c2 == std::string::npos || rest.find(':', c2 + 1) != std::string::npos) {
    throw InputError(source, "", expected);
  }
  axis.start = parse_double(rest.substr(0, c1), source, "START");
  axis.stop = parse_double(rest.substr(c1 + 1, c2 - c1 - 1), source, "STOP");
  const std::string count = rest.substr(c2 + 1);
  long long n = 0;
  auto [ptr, ec] = std::from_chars(count.data(), count.data() + count.size(), n);
  if (ec != std::errc() || ptr != count.data() + count.size() || n < 1 ||
      n > kMaxSweepCombinations) {
    throw InputError(source, "COUNT",
                     "expected a whole number from 1 to 100000000, got '" + count + "'");
  }
  axis.count = static_cast<int>(n);
  return axis;
}

std::vector<SweepRow> run_sweep(const Gait& base, const std::vector<SweepAxis>& axes,
                                const SweepOptions& options) {
  long long total = 1;
  for (const auto& a : axes) {
    total *= a.count;
    if (total > kMaxSweepCombinations) {
      throw InputError("--vary", "", "expected at most 100000000 combinations in all");
    }
  }
  // Key lookups once, not per row.
  std::vector<const KeyAccess*> access;
  for (const auto& a : axes) {
    access.push_back(&find_key(a.key, "--vary"));
  }
  // Row r's value index along each axis: first axis slowest. Every axis is set on every row, so
  // a worker's gait starts as the base once and needs no reset.
  auto make_gait = [&](long long r, Gait& g, std::vector<double>& values) {
    values.resize(axes.size());
    for (std::size_t k = axes.size(); k-- > 0;) {
      const int idx = static_cast<int>(r % axes[k].count);
      r /= axes[k].count;
      values[k] = axes[k].value(idx);
    }
    for (std::size_t k = 0; k < axes.size(); ++k) {
      access[k]->set(g, values[k]);
    }
  };
  // Check every axis value before starting: each axis alone, over the base gait.
  for (const auto& a : axes) {
    for (int i = 0; i < a.count; ++i) {
      Gait g = base;
      set_gait_value(g, a.key, a.value(i), "--vary " + a.key);
      validate(g, "--vary " + a.key + "=" + io::format_number(a.value(i)));
    }
  }
  std::vector<SweepRow> rows(static_cast<std::size_t>(total));
  std::atomic<long long> next{0}, done{0};
  const int threads = options.threads > 0
                          ? options.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  auto worker = [&] {
    CurveWorkspace ws;
    DeviationCurve curve;
    Gait g = base;
    constexpr long long kChunk = 16;
    while (true) {
      const long long begin = next.fetch_add(kChunk);
      if (begin >= total) {
        break;
      }
      const long long end = std::min(total, begin + kChunk);
      for (long long r = begin; r < end; ++r) {
        SweepRow& row = rows[static_cast<std::size_t>(r)];
        make_gait(r, g, row.values);
        compute_curve(g, options.samples, ws, curve, CurveParts::deviation_only);
        row.max_deviation_deg = curve.max_deviation_deg();
        row.min_deviation_deg = curve.min_deviation_deg();
        int trusted = 0;
        for (double d : curve.deviation_deg) {
          trusted += d <= options.threshold_deg ? 1 : 0;
        }
        row.trusted_fraction = static_cast<double>(trusted) / options.samples;
      }
      done.fetch_add(end - begin);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    pool.emplace_back(worker);
  }
  if (options.progress) {
    // The calling thread reports while the pool works, then joins in.
    std::thread reporter;
    std::atomic<bool> finished{false};
    reporter = std::thread([&] {
      while (!finished.load()) {
        options.progress(done.load(), total);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    });
    worker();
    for (auto& t : pool) {
      t.join();
    }
    finished = true;
    reporter.join();
    options.progress(total, total);
  } else {
    worker();
    for (auto& t : pool) {
      t.join();
    }
  }
  return rows;
}

}  // namespace gaittrust
