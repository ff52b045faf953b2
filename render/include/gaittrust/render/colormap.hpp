#pragma once
// Colour maps for data: a cyclic one for the gait phase (phase 0 and 1 meet), a sequential,
// perceptually ordered one (viridis) for errors, and one from grey to green for trust.
#include <imgui.h>

namespace gaittrust::render {

ImU32 cyclic_color(double phase, float alpha = 1.0f);  // phase in [0, 1)
ImU32 viridis(double t, float alpha = 1.0f);           // t in [0, 1], clamped
ImU32 trust_color(double g, float alpha = 1.0f);       // G = 0 grey .. G = 1 green

}  // namespace gaittrust::render
