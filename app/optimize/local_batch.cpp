#include "optimize/local_batch.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <gaittrust/error.hpp>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>

namespace gaittrust::optimize {

namespace {

Evaluation evaluate_local_row(const SearchSpec& spec, const std::vector<Objective>& measured,
                              const std::vector<double>& x, TrustEvaluator& evaluator) {
  Evaluation e;
  e.values = x;
  const Gait g = gait_of(spec, e.values);
  try {
    validate(g, "optimize");
    e.score = evaluator.evaluate(g);
    e.motion = score_motion(g, spec.motion, spec.robot, evaluator, measured);
    e.valid = true;
  } catch (const InputError&) {
    // A mix of keys the gait rules refuse (each alone is in range), or an unstable run.
    e.valid = false;
  }
  if (e.valid) {
    for (const auto& c : spec.constraints) {
      e.violation += c.violation(e.value(c.objective));
    }
  }
  return e;
}

}  // namespace

LocalBatchEvaluator::LocalBatchEvaluator(const SearchSpec& spec)
    : spec_(&spec), measured_(measured_objectives(spec)) {
  const bool physics = needs_physics(measured_);
  // The trusted frames on a designed timing need the angular speed too.
  const bool with_speed =
      std::find(measured_.begin(), measured_.end(), Objective::blur) != measured_.end() ||
      (spec.motion.blur_limit_px && physics);
  // Trust-only evaluations take about 0.1 ms: threads would not pay for their start.
  const int threads = physics ? std::max(spec.threads, 1) : 1;
  for (int t = 0; t < threads; ++t) {
    evaluators_.push_back(
        std::make_unique<TrustEvaluator>(spec.rule, spec.robot, with_speed, spec.camera));
  }
}

std::vector<Evaluation> LocalBatchEvaluator::operator()(
    const std::vector<std::vector<double>>& rows) {
  for (const auto& x : rows) {
    if (x.size() != spec_->vary.size()) {
      throw InputError("optimize", "batch",
                       "expected rows of " + std::to_string(spec_->vary.size()) + " values, got " +
                           std::to_string(x.size()));
    }
  }
  std::vector<Evaluation> out(rows.size());
  const std::atomic<bool>* stop = spec_->stop;
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&](TrustEvaluator& evaluator) {
    try {
      for (std::size_t i = next++; i < rows.size() && !(stop && *stop); i = next++) {
        out[i] = evaluate_local_row(*spec_, measured_, rows[i], evaluator);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      failure = failure ? failure : std::current_exception();
      next = rows.size();
    }
  };
  const std::size_t threads = std::min(evaluators_.size(), std::max<std::size_t>(rows.size(), 1));
  std::vector<std::thread> pool;
  try {
    for (std::size_t t = 1; t < threads; ++t) {
      pool.emplace_back(work, std::ref(*evaluators_[t]));
    }
  } catch (const std::system_error&) {
    // No more threads to be had: the ones started and this one share the batch.
  }
  work(*evaluators_[0]);
  for (auto& th : pool) {
    th.join();
  }
  if (failure) {
    std::rethrow_exception(failure);
  }
  return out;
}

BatchEvaluator local_batch_evaluator(const SearchSpec& spec) {
  // std::function copies its target: the evaluator's buffers are shared by the copies.
  return [local = std::make_shared<LocalBatchEvaluator>(spec)](
             const std::vector<std::vector<double>>& rows) { return (*local)(rows); };
}

std::vector<Evaluation> evaluate_batch(const SearchSpec& spec,
                                       const std::vector<std::vector<double>>& rows) {
  return LocalBatchEvaluator(spec)(rows);
}

}  // namespace gaittrust::optimize
