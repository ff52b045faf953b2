#pragma once
// What the Optimise panel runs and shows: `gaittrust optimize`'s search (app/optimize/, the same
// code) on a thread of its own, so the UI thread never waits for it. After each generation the
// search's thread publishes the front so far (a snapshot under a lock); the UI thread takes it in
// poll(), once a frame. Cancel asks the search to stop before its next evaluation and returns at
// once. No ImGui.
#include <atomic>
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/trust/trust.hpp>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "gui/optimize_settings.hpp"
#include "optimize/pareto_search.hpp"

namespace gaittrust::gui {

// The front as it stood after a generation (or, once finished, the search's own front).
struct OptimizeSnapshot {
  int generation = -1;  // the last generation done (0: the first population); -1 none yet
  std::size_t evaluations = 0;
  std::vector<optimize::Evaluation> front;    // best first, as SearchResult::pareto
  std::optional<optimize::Evaluation> start;  // the first evaluation: the starting gait
};

class OptimizeModel {
 public:
  enum class State { idle, running, finished, cancelled, failed };

  OptimizeModel() = default;
  ~OptimizeModel();  // cancels a running search and waits for its current evaluation
  OptimizeModel(const OptimizeModel&) = delete;
  OptimizeModel& operator=(const OptimizeModel&) = delete;

  // The search `optimize` would run for these settings from `base` under `rule` (its samples
  // too) on `robot` (null: the built-in chain): InputError naming the panel's field as the
  // command line names its option (`--vary lateral.amplitude_rad=...`, `--constraint ...`).
  static optimize::SearchSpec spec_of(const OptimizeSettings& settings, const Gait& base,
                                      const TrustRule& rule,
                                      std::shared_ptr<const RobotChain> robot);
  // Starts the search (the spec checked first: InputError, nothing started). InputError while
  // one is running: Cancel first.
  void start(optimize::SearchSpec spec);
  void cancel();
  // UI thread, once a frame: takes the latest snapshot; joins a search that has ended (it has
  // nothing left to do then). Returns true when the search ended in this call.
  bool poll();
  // Blocks until the search has ended (scripted runs, tests); the next poll() takes its end.
  void wait();

  State state() const { return state_; }
  bool running() const { return state_ == State::running; }
  bool has_run() const { return spec_ != nullptr; }
  const optimize::SearchSpec& spec() const { return *spec_; }  // has_run()
  const OptimizeSnapshot& snapshot() const { return snapshot_; }
  // The whole search, once finished (its front is the snapshot's).
  const std::optional<optimize::SearchResult>& result() const { return result_; }
  const std::string& message() const { return message_; }  // why it failed
  double elapsed_s() const;
  std::size_t generations_published() const { return published_; }  // snapshots taken so far

  // The gait of a front point (the run's starting gait with the point's values).
  Gait gait_of(const optimize::Evaluation& e) const;
  // Scores `gait` by the run's rule and camera (the current gait's mark on the front); none when
  // it is no gait of the run (another joint count, a refused mix). Once per `revision` (the
  // document's) and run: about 0.1 ms.
  void score_current(const Gait& gait, long long revision);
  const std::optional<optimize::TrustScore>& current_score() const { return score_; }

 private:
  // What the search's thread writes and the UI thread reads, under `lock`.
  struct Shared {
    std::mutex lock;
    std::atomic<bool> cancel{false};
    OptimizeSnapshot snapshot;
    std::size_t version = 0;  // snapshots published
    bool done = false;
    std::optional<optimize::SearchResult> result;
    bool cancelled = false;
    std::string error;
  };
  static void run(std::shared_ptr<const optimize::SearchSpec> spec, std::shared_ptr<Shared> s);

  std::shared_ptr<const optimize::SearchSpec> spec_;
  std::shared_ptr<Shared> shared_;
  std::thread worker_;
  State state_ = State::idle;
  OptimizeSnapshot snapshot_;
  std::size_t published_ = 0;
  std::optional<optimize::SearchResult> result_;
  std::string message_;
  double started_s_ = 0.0, ended_s_ = 0.0;
  long long scored_revision_ = -1;
  const optimize::SearchSpec* scored_spec_ = nullptr;
  std::optional<optimize::TrustScore> score_;
};

}  // namespace gaittrust::gui
