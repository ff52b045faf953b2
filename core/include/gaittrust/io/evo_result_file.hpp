#pragma once
// evo's outputs of an APE or RPE result: the statistics block evo_ape / evo_rpe print, and the
// result zip of `--save_results` (evo's file_interface.save_res_file): info.json, stats.json
// (json.dumps of evo's dicts, in evo's key order), then one .npy per array: error_array,
// seconds_from_start, timestamps, distances_from_start, distances (stamped trajectories only) and
// alignment_transformation_sim3 (when aligned). Like evo's default (save_traj_in_zip off), the
// trajectories are not stored.
#include <gaittrust/slam/evo_metrics.hpp>
#include <string>

namespace gaittrust::io {

// "TITLE\n\n" then "{name:>10}\t{value:.6f}\n" for max, mean, median, min, rmse, sse, std.
std::string format_evo_statistics(const EvoResult& result);

// The zip's bytes. ref_name and est_name come from the options (evo: the file names).
std::string format_evo_result_zip(const EvoResult& result, const EvoOptions& options);

// json.dumps of a str (ensure_ascii: every non-ASCII character as \uXXXX; bytes that are not
// UTF-8 as Python's surrogate escapes \udcXX).
std::string python_json_string(const std::string& text);

}  // namespace gaittrust::io
