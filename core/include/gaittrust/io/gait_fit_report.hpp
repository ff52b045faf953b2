#pragma once
// The report of `gait fit --report` (formats.md "Gait fit report", docs/schemas/
// gait-fit-report.schema.json): the window, phase 0, residuals and each joint's sinusoid, with
// the amplitude ratio and lag against a command log.
#include <gaittrust/slam/gait_fit.hpp>
#include <string>

namespace gaittrust::io {

// `joint_log` and `against` are the file names as given (against empty: no command log).
std::string format_gait_fit_report(const GaitFit& fit, const std::string& joint_log,
                                   const std::string& against);

}  // namespace gaittrust::io
