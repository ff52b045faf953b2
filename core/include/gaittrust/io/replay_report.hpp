#pragma once
// The JSON report of `gaittrust replay` (cli.md): the input kind, pose and edge counts before and
// after gating, what was dropped, and with ground truth the ATE and RPE of both sides (the same
// objects `ate` and `rpe` print, io/metrics_json.hpp).
#include <gaittrust/slam/replay.hpp>
#include <string>

namespace gaittrust::io {

// with_groundtruth: the replay was measured against ground truth; a side with too few pairs for
// an alignment then reports null for its ATE and RPE. The text ends with a newline.
std::string format_replay_report(const Replay& replay, bool with_groundtruth);

}  // namespace gaittrust::io
