// Interval sets on the phase circle: runs of samples, intersection, union.
#include <algorithm>
#include <cmath>
#include <gaittrust/trust/trust.hpp>
#include <utility>

namespace gaittrust {

bool TrustInterval::contains(double phase) const {
  const double p = wrap_phase(phase);
  return begin <= end ? (p >= begin && p < end) : (p >= begin || p < end);
}

namespace {

using Piece = std::pair<double, double>;  // [first, second) within [0, 1]

// Unwrapped pieces in [0, 1], sorted and merged.
std::vector<Piece> to_pieces(const std::vector<TrustInterval>& set) {
  std::vector<Piece> pieces;
  for (const auto& iv : set) {
    if (iv.begin < iv.end) {
      pieces.emplace_back(iv.begin, iv.end);
    } else if (iv.begin > iv.end) {
      pieces.emplace_back(iv.begin, 1.0);
      if (iv.end > 0.0) {
        pieces.emplace_back(0.0, iv.end);
      }
    }
  }
  std::sort(pieces.begin(), pieces.end());
  std::vector<Piece> merged;
  for (const auto& p : pieces) {
    if (!merged.empty() && p.first <= merged.back().second) {
      merged.back().second = std::max(merged.back().second, p.second);
    } else {
      merged.push_back(p);
    }
  }
  return merged;
}

// Back to intervals, joining a piece ending at 1 with one starting at 0.
std::vector<TrustInterval> from_pieces(std::vector<Piece> pieces) {
  std::vector<TrustInterval> out;
  if (pieces.empty()) {
    return out;
  }
  if (pieces.size() == 1 && pieces[0].first <= 0.0 && pieces[0].second >= 1.0) {
    return {TrustInterval{0.0, 1.0, 1.0}};
  }
  bool wrap = pieces.size() > 1 && pieces.front().first <= 0.0 && pieces.back().second >= 1.0;
  std::size_t first = wrap ? 1 : 0;
  std::size_t last = wrap ? pieces.size() - 1 : pieces.size();
  for (std::size_t i = first; i < last; ++i) {
    out.push_back(
        TrustInterval{pieces[i].first, pieces[i].second >= 1.0 ? 1.0 : pieces[i].second, 1.0});
  }
  if (wrap) {
    // Sorted by begin: the wrapping interval begins last.
    out.push_back(TrustInterval{pieces.back().first, pieces.front().second, 1.0});
  }
  // An interval ending exactly at 1 that does not wrap is written with end 1 only for [0, 1);
  // otherwise end 1 is the same phase as 0.
  for (auto& iv : out) {
    if (iv.end >= 1.0 && !(iv.begin == 0.0)) {
      iv.end = 0.0;
    }
  }
  return out;
}

}  // namespace

std::vector<TrustInterval> unite_intervals(const std::vector<TrustInterval>& a) {
  return from_pieces(to_pieces(a));
}

std::vector<TrustInterval> intersect_intervals(const std::vector<TrustInterval>& a,
                                               const std::vector<TrustInterval>& b) {
  const auto pa = to_pieces(a), pb = to_pieces(b);
  std::vector<Piece> out;
  std::size_t i = 0, j = 0;
  while (i < pa.size() && j < pb.size()) {
    const double lo = std::max(pa[i].first, pb[j].first);
    const double hi = std::min(pa[i].second, pb[j].second);
    if (lo < hi) {
      out.emplace_back(lo, hi);
    }
    if (pa[i].second < pb[j].second) {
      ++i;
    } else {
      ++j;
    }
  }
  return from_pieces(std::move(out));
}

std::vector<TrustInterval> runs_to_intervals(const std::vector<bool>& mask) {
  const auto s = static_cast<double>(mask.size());
  std::vector<TrustInterval> set;
  std::size_t i = 0;
  while (i < mask.size()) {
    if (!mask[i]) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < mask.size() && mask[j]) {
      ++j;
    }
    // Exact i / S and j / S (not accumulated), so 341 / 1000 prints as 0.341.
    set.push_back(TrustInterval{static_cast<double>(i) / s, static_cast<double>(j) / s, 1.0});
    i = j;
  }
  return unite_intervals(set);
}

}  // namespace gaittrust
