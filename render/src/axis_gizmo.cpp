#include <algorithm>
#include <gaittrust/render/axis_gizmo.hpp>

namespace gaittrust::render {

std::array<GizmoAxis, 3> gizmo_axes(const OrbitProjection& view) {
  std::array<GizmoAxis, 3> axes;
  for (int k = 0; k < 3; ++k) {
    // The projection of unit axis k: its components along the screen's right and up vectors.
    axes[k].axis = k;
    axes[k].dx = static_cast<float>(view.right(k));
    axes[k].dy = static_cast<float>(-view.up(k));
    axes[k].depth = view.toward(k);
  }
  std::sort(axes.begin(), axes.end(),
            [](const GizmoAxis& a, const GizmoAxis& b) { return a.depth < b.depth; });
  return axes;
}

void draw_axis_gizmo(ImDrawList* dl, const OrbitProjection& view, ImVec2 max, float length_px) {
  const float font = ImGui::GetFontSize();
  if (length_px <= 0.0f) {
    length_px = 1.6f * font;  // follows the UI scale
  }
  static constexpr ImU32 kColors[3] = {IM_COL32(230, 60, 60, 255), IM_COL32(70, 200, 80, 255),
                                       IM_COL32(80, 130, 240, 255)};
  static constexpr const char* kNames[3] = {"x", "y", "z"};
  const float margin = 0.9f * font;
  const ImVec2 o(max.x - margin - length_px, max.y - margin - length_px);
  for (const GizmoAxis& a : gizmo_axes(view)) {
    // Away from the viewer: half strength (an axis along the view still shows its label).
    const ImU32 c = a.depth < -0.05
                        ? (kColors[a.axis] & ~IM_COL32_A_MASK) | (150u << IM_COL32_A_SHIFT)
                        : kColors[a.axis];
    const ImVec2 e(o.x + a.dx * length_px, o.y + a.dy * length_px);
    dl->AddLine(o, e, c, 2.0f);
    // The letter just beyond the tip, centred on the axis' line; an axis along the view (a dot
    // on the screen) has it beside the centre.
    const bool along_view = a.dx * a.dx + a.dy * a.dy < 0.04f;
    const ImVec2 at = along_view ? ImVec2(o.x - 0.9f * font, o.y - 0.1f * font)
                                 : ImVec2(e.x + 0.45f * font * a.dx - 0.28f * font,
                                          e.y + 0.45f * font * a.dy - 0.5f * font);
    if (along_view) {
      dl->AddCircle(o, 0.2f * font, c, 8, 1.0f);
    }
    dl->AddText(at, c, kNames[a.axis]);
  }
}

}  // namespace gaittrust::render
