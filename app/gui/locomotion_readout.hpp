#pragma once
// The workbench's Locomotion readout (issue 23 section 7): the locomotion run of the current
// gait, robot and timing, off the UI thread. Each request starts a run in a thread of its own and
// cancels the one before it (its flag set: the physics loop stops within a step); a cancelled
// run's result is never taken, so the readout never shows an older run for a newer request, only
// the last finished one marked stale until the newest is done. Nothing here waits on a run but
// finish_now and the destructor. No ImGui.
#include <atomic>
#include <future>
#include <memory>
#include <optional>
#include <vector>

#include "gui/locomotion_simulation.hpp"

namespace gaittrust::gui {

class LocomotionReadout {
 public:
  LocomotionReadout() = default;
  LocomotionReadout(const LocomotionReadout&) = delete;
  LocomotionReadout& operator=(const LocomotionReadout&) = delete;
  // Cancels every run and waits for them (each stops at its next step).
  ~LocomotionReadout();

  // Starts the request's run (its id: the next); the running one is cancelled.
  void request(LocomotionRequest request);
  // Cancels the running run (a newer edit came): its result will not be taken.
  void cancel();
  // Takes the newest run's result once it is done and forgets the cancelled runs that stopped.
  // Never waits.
  void poll();
  // Waits for the newest run and takes its result (scripted runs, tests).
  void finish_now();

  bool running() const { return current_.has_value(); }
  // The result shown belongs to an older request (or a run is on its way).
  bool stale() const { return running() || (result_ && result_->id != last_id_); }
  const std::optional<LocomotionResult>& result() const { return result_; }
  long long last_request_id() const { return last_id_; }
  // Runs that stopped on their cancel flag, and the ones still winding down (tests).
  int cancelled_runs() const { return cancelled_; }
  std::size_t winding_down() const { return retired_.size(); }

 private:
  struct Job {
    long long id = 0;
    std::shared_ptr<std::atomic<bool>> cancel;
    std::future<LocomotionResult> result;
  };
  void retire(Job job);
  void take(LocomotionResult result);

  std::optional<Job> current_;
  std::vector<Job> retired_;  // cancelled, still stopping
  std::optional<LocomotionResult> result_;
  long long last_id_ = 0;
  int cancelled_ = 0;
};

}  // namespace gaittrust::gui
