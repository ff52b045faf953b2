#pragma once
// The batch evaluator that scores a search's rows in this process: with physics on up to
// spec.threads threads at once (std::thread, each with its own trust buffers), else on one. It is
// what run_search uses without a batch evaluator of its own (the command line's --threads), and
// what a Dask worker runs on its part of a population (the Python call's client=).
#include <memory>
#include <vector>

#include "optimize/pareto_search.hpp"

namespace gaittrust::optimize {

class LocalBatchEvaluator {
 public:
  explicit LocalBatchEvaluator(const SearchSpec& spec);
  // One evaluation per row (the varied keys' values in spec.vary's order), in order; InputError
  // for a row of the wrong length. Once spec.stop is set the rest of the batch is left
  // unevaluated (run_search drops a stopped batch). The first exception of a thread is rethrown
  // after all threads stopped.
  std::vector<Evaluation> operator()(const std::vector<std::vector<double>>& rows);

 private:
  const SearchSpec* spec_;
  std::vector<Objective> measured_;
  std::vector<std::unique_ptr<TrustEvaluator>> evaluators_;  // one per thread
};

// run_search's own batch evaluator: a LocalBatchEvaluator on `spec`, which must outlive it.
BatchEvaluator local_batch_evaluator(const SearchSpec& spec);
// LocalBatchEvaluator(spec)(rows): what run_search measures for each row.
std::vector<Evaluation> evaluate_batch(const SearchSpec& spec,
                                       const std::vector<std::vector<double>>& rows);

}  // namespace gaittrust::optimize
