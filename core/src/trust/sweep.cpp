#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <gaittrust/error.hpp>
#include <gaittrust/model/chain_curve.hpp>
#include <gaittrust/model/curve.hpp>
#include <gaittrust/model/parameter_registry.hpp>
#include <gaittrust/text/number_format.hpp>
#include <gaittrust/trust/sweep.hpp>
#include <gaittrust/trust/trust.hpp>
#include <mutex>
#include <system_error>
#include <thread>

#include "text/tokens.hpp"

namespace gaittrust {

namespace {

double parse_double(const std::string& text, const std::string& source, const std::string& what) {
  double v = 0.0;
  if (!io::detail::parse_finite(text, v)) {
    throw InputError(source, what, "expected a finite number, got '" + text + "'");
  }
  return v;
}

}  // namespace

double SweepAxis::value(int i) const {
  if (!values.empty()) {
    return values[static_cast<std::size_t>(i)];
  }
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
  gait_parameter(axis.key, source);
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
  if (!io::detail::parse_integer(count, n) || n < 1 || n > kMaxSweepCombinations) {
    throw InputError(source, "COUNT",
                     "expected a whole number from 1 to " + std::to_string(kMaxSweepCombinations) +
                         ", got '" + count + "'");
  }
  axis.count = static_cast<int>(n);
  return axis;
}

namespace {

// Each key once, every axis with values, and the rows they make together (at most
// kMaxSweepCombinations).
long long checked_combinations(const std::vector<SweepAxis>& axes) {
  // One field once: two units of one field (spatial_freq_rad and _cycles) would overwrite each
  // other, the row's first value silently lost.
  auto field_of = [](const std::string& key) {
    const ParameterDef& d = gait_parameter(key, "--vary");
    return d.same_field_as.empty() ? d.key : d.same_field_as;
  };
  for (std::size_t i = 0; i < axes.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (axes[j].key == axes[i].key) {
        throw InputError("--vary " + axes[i].key, "",
                         "expected each key once, got it twice (one --vary per key)");
      }
      if (field_of(axes[j].key) == field_of(axes[i].key)) {
        throw InputError("--vary " + axes[i].key, "",
                         "expected each value once, got " + axes[j].key + " and " + axes[i].key +
                             ", one value in two units (vary one of them)");
      }
    }
  }
  long long total = 1;
  for (const auto& a : axes) {
    if (a.count < 1 ||
        (!a.values.empty() && a.values.size() != static_cast<std::size_t>(a.count))) {
      throw InputError("--vary " + a.key, "", "expected at least one value");
    }
    total *= a.count;
    if (total > kMaxSweepCombinations) {
      throw InputError("--vary", "",
                       "expected at most " + std::to_string(kMaxSweepCombinations) +
                           " combinations in all (the rows are held in memory, about 250 bytes "
                           "each)");
    }
  }
  return total;
}

// Every axis value checked before starting: each axis alone, over the base gait.
void check_axis_values(const Gait& base, const std::vector<SweepAxis>& axes) {
  for (const auto& a : axes) {
    for (int i = 0; i < a.count; ++i) {
      Gait g = base;
      const ParameterDef& def = gait_parameter(a.key, "--vary");
      check_parameter_type(def, a.value(i), "--vary " + a.key);
      def.set(g, a.value(i));
      validate(g, "--vary " + a.key + "=" + io::format_number(a.value(i)));
    }
  }
}

// A row's results from its gait's curve.
void measure_row(const DeviationCurve& curve, const SweepOptions& options, SweepRow& row) {
  row.max_deviation_deg = curve.max_deviation_deg();
  row.min_deviation_deg = curve.min_deviation_deg();
  int trusted = 0;
  for (double d : curve.deviation_deg) {
    trusted += d <= options.threshold_deg ? 1 : 0;
  }
  row.trusted_fraction = static_cast<double>(trusted) / options.samples;
}

}  // namespace

std::vector<SweepRow> run_sweep(const Gait& base, const std::vector<SweepAxis>& axes,
                                const SweepOptions& options) {
  const long long total = checked_combinations(axes);
  // Key lookups once, not per row.
  std::vector<const ParameterDef*> access;
  for (const auto& a : axes) {
    access.push_back(&gait_parameter(a.key, "--vary"));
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
  check_axis_values(base, axes);
  if (options.robot) {
    check_joint_count(base, *options.robot, "sweep");
    for (const auto& a : axes) {
      if (a.key == "robot.joints") {
        throw InputError("--vary robot.joints", "",
                         "expected no joint count to vary with a robot (it has " +
                             std::to_string(options.robot->joint_count()) + " movable joints)");
      }
    }
  }
  std::vector<SweepRow> rows(static_cast<std::size_t>(total));
  std::atomic<long long> next{0}, done{0};
  check_sweep_threads(options.threads, "sweep: threads");
  const int threads = options.threads > 0
                          ? options.threads
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // A worker's exception (bad_alloc) ends every worker and is rethrown by the caller's thread:
  // escaping a std::thread it would terminate the process.
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto fail = [&](std::exception_ptr e) {
    const std::lock_guard<std::mutex> lock(failure_mutex);
    if (!failure) {
      failure = std::move(e);
    }
    next.store(total);
  };
  auto worker = [&] {
    try {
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
          if (options.robot) {
            compute_curve(g, options.robot, options.samples, curve, CurveParts::deviation_only);
          } else {
            compute_curve(g, options.samples, ws, curve, CurveParts::deviation_only);
          }
          measure_row(curve, options, row);
        }
        done.fetch_add(end - begin);
      }
    } catch (...) {
      fail(std::current_exception());
    }
  };
  std::vector<std::thread> pool;
  std::thread reporter;
  std::atomic<bool> finished{false};
  auto join_all = [&] {
    for (auto& t : pool) {
      t.join();
    }
    finished = true;
    if (reporter.joinable()) {
      reporter.join();
    }
  };
  try {
    for (int t = 1; t < threads; ++t) {
      pool.emplace_back(worker);
    }
    if (options.progress) {
      // A thread of its own reports while the pool and the calling thread work.
      reporter = std::thread([&] {
        while (!finished.load()) {
          options.progress(done.load(), total);
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
      });
    }
  } catch (const std::system_error& e) {
    next.store(total);  // the started workers stop after their chunk
    join_all();
    throw InputError("sweep", "",
                     "could not start worker thread " + std::to_string(pool.size() + 1) + " of " +
                         std::to_string(threads) + " (" + e.code().message() +
                         "); ask for fewer threads");
  }
  worker();
  join_all();
  if (failure) {
    std::rethrow_exception(failure);
  }
  if (options.progress) {
    options.progress(total, total);
  }
  return rows;
}

int max_sweep_threads() {
  return 4 * std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void check_sweep_threads(long long threads, const std::string& source) {
  const int most = max_sweep_threads();
  if (threads < 0 || threads > most) {
    throw InputError(source, "",
                     "expected 0 (all cores) or 1.." + std::to_string(most) + " (4 x the " +
                         std::to_string(most / 4) + " hardware threads), got " +
                         std::to_string(threads));
  }
}

}  // namespace gaittrust
