#pragma once
// A deviation curve as a text plot for terminals and docs: deviation against phase, with the
// trusted phases marked under the axis.
#include <gaittrust/model/curve.hpp>
#include <gaittrust/trust/trust.hpp>
#include <string>

namespace gaittrust::cli {

std::string ascii_plot(const DeviationCurve& curve, const TrustTable& trust, int width = 72,
                       int height = 14);

}  // namespace gaittrust::cli
