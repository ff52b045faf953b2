#include <gaittrust/io/metrics_json.hpp>

#include "metrics_json_tree.hpp"

namespace gaittrust::io {

namespace detail {

nlohmann::ordered_json ate_json(const AteResult& r) {
  return {{"pairs", r.pairs},       {"rmse_m", r.rmse_m}, {"mean_m", r.mean_m},
          {"median_m", r.median_m}, {"max_m", r.max_m},   {"scale", r.scale}};
}

nlohmann::ordered_json rpe_json(const RpeResult& r) {
  return {{"pairs", r.pairs},
          {"trans_rmse_m", r.trans_rmse_m},
          {"trans_mean_m", r.trans_mean_m},
          {"trans_max_m", r.trans_max_m},
          {"rot_rmse_deg", r.rot_rmse_deg}};
}

namespace {

std::size_t count(ObjectReader& o, const std::string& key) {
  const long long n = o.integer(key);
  if (n < 0) {
    o.fail(key, "expected a count (an integer >= 0), got " + std::to_string(n));
  }
  return static_cast<std::size_t>(n);
}

}  // namespace

AteResult read_ate_json(ObjectReader& o) {
  AteResult r;
  r.pairs = count(o, "pairs");
  r.rmse_m = o.number("rmse_m");
  r.mean_m = o.number("mean_m");
  r.median_m = o.number("median_m");
  r.max_m = o.number("max_m");
  r.scale = o.number("scale");
  o.finish(nullptr);
  return r;
}

RpeResult read_rpe_json(ObjectReader& o) {
  RpeResult r;
  r.pairs = count(o, "pairs");
  r.trans_rmse_m = o.number("trans_rmse_m");
  r.trans_mean_m = o.number("trans_mean_m");
  r.trans_max_m = o.number("trans_max_m");
  r.rot_rmse_deg = o.number("rot_rmse_deg");
  o.finish(nullptr);
  return r;
}

}  // namespace detail

std::string format_ate_json(const AteResult& r) {
  return detail::ate_json(r).dump();
}

std::string format_rpe_json(const RpeResult& r) {
  return detail::rpe_json(r).dump();
}

}  // namespace gaittrust::io
