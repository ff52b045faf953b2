#pragma once
// A phase source's values remembered at a fixed set of times (the replay's pose times, in time
// order). Re-gating for a new trust table asks the phase source for the same times in the same
// order again; the memo answers each from a cursor (a few steps forward, else a binary search)
// instead of interpolating the phase log again, and hands any other time to the source itself,
// so the answers are the source's own, bit for bit.
#include <algorithm>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace gaittrust::gui {

class PhaseMemo {
 public:
  using Source = std::function<std::optional<double>(double)>;

  // Remembers source(t) for each t of times_s; nothing when times_s is not sorted.
  void remember(const std::vector<double>& times_s, const Source& source) {
    clear();
    if (!std::is_sorted(times_s.begin(), times_s.end())) {
      return;
    }
    times_s_ = times_s;
    phases_.reserve(times_s.size());
    for (double t : times_s) {
      phases_.push_back(source(t));
    }
  }
  void clear() {
    times_s_.clear();
    phases_.clear();
  }
  bool empty() const { return times_s_.empty(); }

  // A phase source answering from the memo, and from `source` for times it does not hold. The
  // memo must outlive it and stay unchanged while it is used.
  Source lookup(Source source) const {
    return [this, source = std::move(source),
            next = std::size_t{0}](double t) mutable -> std::optional<double> {
      // Asked in time order: the time is usually the next one or a few further on.
      for (int step = 0; step < 4 && next < times_s_.size() && times_s_[next] <= t; ++step) {
        if (times_s_[next] == t) {
          return phases_[next++];
        }
        ++next;
      }
      const auto it = std::lower_bound(times_s_.begin(), times_s_.end(), t);
      if (it != times_s_.end() && *it == t) {
        next = static_cast<std::size_t>(it - times_s_.begin());
        return phases_[next++];
      }
      return source(t);
    };
  }

 private:
  std::vector<double> times_s_;
  std::vector<std::optional<double>> phases_;
};

}  // namespace gaittrust::gui
