#include "cli/metrics_json.hpp"

namespace gaittrust::cli {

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

}  // namespace gaittrust::cli
