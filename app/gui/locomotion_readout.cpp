#include "gui/locomotion_readout.hpp"

#include <chrono>
#include <utility>

namespace gaittrust::gui {

namespace {

bool is_done(const std::future<LocomotionResult>& f) {
  return f.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

}  // namespace

LocomotionReadout::~LocomotionReadout() {
  if (current_) {
    current_->cancel->store(true);
  }
  for (Job& job : retired_) {
    job.cancel->store(true);
  }
  // The futures of std::async wait for their threads as they are destroyed.
}

void LocomotionReadout::cancel() {
  if (current_) {
    current_->cancel->store(true);
    retired_.push_back(std::move(*current_));
    current_.reset();
  }
}

void LocomotionReadout::request(LocomotionRequest request) {
  cancel();
  request.id = ++last_id_;
  Job job;
  job.id = request.id;
  job.cancel = std::make_shared<std::atomic<bool>>(false);
  // The request and the flag are the thread's own copies: the document may change meanwhile.
  job.result = std::async(std::launch::async, [request = std::move(request), flag = job.cancel] {
    return simulate_locomotion(request, *flag);
  });
  current_ = std::move(job);
}

void LocomotionReadout::retire(Job job) {
  if (job.result.get().cancelled) {
    ++cancelled_;
  }
}

void LocomotionReadout::take(LocomotionResult result) {
  if (result.cancelled) {
    ++cancelled_;
    return;
  }
  result_ = std::move(result);
}

void LocomotionReadout::poll() {
  for (auto it = retired_.begin(); it != retired_.end();) {
    if (is_done(it->result)) {
      retire(std::move(*it));
      it = retired_.erase(it);
    } else {
      ++it;
    }
  }
  if (current_ && is_done(current_->result)) {
    LocomotionResult result = current_->result.get();
    current_.reset();
    take(std::move(result));
  }
}

void LocomotionReadout::finish_now() {
  if (current_) {
    LocomotionResult result = current_->result.get();
    current_.reset();
    take(std::move(result));
  }
  poll();
}

}  // namespace gaittrust::gui
