// Tooltips, the themes' own colours and the UI scale, headless: the pointer on a replay or export
// control shows that control's tooltip window (and off it, none); every colour the panels draw
// themselves reads on its theme's plot and window backgrounds by a minimum contrast ratio; the
// Gait timing panel's widths follow the font size.
#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "../support/shared_helpers.hpp"
#include "gui/item_tooltip.hpp"
#include "gui/ui_theme.hpp"
#include "gui/workbench.hpp"
#include "headless_imgui.hpp"

using namespace gaittrust;
using gaittrust::headless::HeadlessImGui;

using test_support::kTestData;

namespace {

// The item whose tooltip starts with `prefix`, in the frame just drawn.
std::optional<gui::TooltipItem> item_with(const std::string& prefix) {
  for (const auto& it : gui::tooltip_items()) {
    if (it.text.rfind(prefix, 0) == 0) {
      return it;
    }
  }
  return std::nullopt;
}

// Whether ImGui drew a tooltip window in the frame just rendered.
bool tooltip_window_drawn() {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  return std::any_of(g.Windows.begin(), g.Windows.end(), [](const ImGuiWindow* w) {
    return (w->Flags & ImGuiWindowFlags_Tooltip) && w->Active;
  });
}

// Hovers the item with the tooltip starting with `prefix` and returns the tooltip shown.
std::string hover(HeadlessImGui& imgui, gui::Workbench& wb, const std::string& prefix, double& t) {
  const auto it = item_with(prefix);
  if (!it) {
    ADD_FAILURE() << "no item with a tooltip starting '" << prefix << "'";
    return "";
  }
  EXPECT_LT(it->rect[3], ImGui::GetIO().DisplaySize.y) << prefix << ": not on screen";
  ImGui::GetIO().MousePos =
      ImVec2(0.5f * (it->rect[0] + it->rect[2]), 0.5f * (it->rect[1] + it->rect[3]));
  for (int i = 0; i < 2; ++i) imgui.frame(wb, t += 1.0);
  EXPECT_TRUE(tooltip_window_drawn()) << prefix;
  return gui::shown_tooltip();
}

ImVec4 over(const ImVec4& top, const ImVec4& below) {
  const float a = top.w;
  return ImVec4(top.x * a + below.x * (1 - a), top.y * a + below.y * (1 - a),
                top.z * a + below.z * (1 - a), 1.0f);
}
ImVec4 over(ImU32 top, const ImVec4& below) {
  return over(ImGui::ColorConvertU32ToFloat4(top), below);
}

}  // namespace

TEST(Tooltips, ReplayAndExportControlsShowTheirTooltipWhenHovered) {
  HeadlessImGui imgui;
  gui::Workbench wb;
  double t = 0.0;
  imgui.frame(wb, t);
  // The Trust panel's export: its tooltip under the pointer, none elsewhere.
  const std::string trust_export = "Write the trust table as `gaittrust trust` writes it";
  EXPECT_EQ(hover(imgui, wb, trust_export, t).rfind(trust_export, 0), 0u);
  ImGui::GetIO().MousePos = ImVec2(-1000, -1000);
  for (int i = 0; i < 2; ++i) imgui.frame(wb, t += 1.0);
  EXPECT_FALSE(tooltip_window_drawn());
  EXPECT_EQ(gui::shown_tooltip(), "");

  // The replay panel on a TUM run: its Load and Export buttons and the timeline.
  wb.actions.push(gui::action::DropFiles{
      {kTestData + "freiburg1_xyz-rgbdslam.txt", kTestData + "freiburg1_xyz-phase.csv"}});
  for (int i = 0; i < 3; ++i) imgui.frame(wb, t += 1.0);
  ASSERT_TRUE(wb.replay.loaded()) << wb.message;
  for (const std::string prefix :
       {"Write the filtered run", "Read the files above", "Draw the runs up to this time"}) {
    EXPECT_EQ(hover(imgui, wb, prefix, t).rfind(prefix, 0), 0u) << prefix;
  }
  // A parameter slider's tooltip is the registry's description, key and range with its unit.
  EXPECT_EQ(hover(imgui, wb, "Lateral wave: amplitude A", t),
            "Lateral wave: amplitude A at the wave's first joint\n"
            "lateral.amplitude_rad: a number in [-1000, 1000] rad (Ctrl+click to type a value)");
}

TEST(Theme, PanelColoursContrastWithTheirBackgroundsInBothThemes) {
  HeadlessImGui imgui;
  for (const gui::Theme theme : {gui::Theme::dark, gui::Theme::light}) {
    SCOPED_TRACE(theme == gui::Theme::light ? "light" : "dark");
    gui::apply_style(theme, 1.0);
    const ImVec4* col = ImGui::GetStyle().Colors;
    const ImVec4 window = over(col[ImGuiCol_WindowBg], ImVec4(0, 0, 0, 1));
    const ImVec4 plot = over(col[ImGuiCol_FrameBg], window);  // as render::Plot fills its frame
    const gui::ThemeColors& c = gui::theme_colors(theme);
    // Text: WCAG 2's 4.5 for normal text. Lines: 3, WCAG 2.1's for graphics.
    EXPECT_GE(gui::contrast_ratio(over(c.plot_label, plot), plot), 4.5);
    EXPECT_GE(gui::contrast_ratio(c.warning_text, window), 4.5);
    EXPECT_GE(gui::contrast_ratio(over(c.plot_limit, plot), plot), 3.0);
    EXPECT_GE(gui::contrast_ratio(over(c.plot_cursor, plot), plot), 3.0);
    EXPECT_GE(gui::contrast_ratio(over(c.plot_main, plot), plot), 3.0);
    EXPECT_GE(gui::contrast_ratio(over(c.plot_second, plot), plot), 2.0);
    if (theme == gui::Theme::light) {
      // The light theme needs colours of its own: the dark theme's yellow label and white cursor
      // do not read on it (what the light theme drew before).
      const gui::ThemeColors& dark = gui::theme_colors(gui::Theme::dark);
      EXPECT_LT(gui::contrast_ratio(over(dark.plot_label, plot), plot), 2.0);
      EXPECT_LT(gui::contrast_ratio(over(dark.plot_cursor, plot), plot), 1.5);
      EXPECT_GE(gui::contrast_ratio(over(c.plot_limit, plot), plot), 4.5);
    }
  }
  // The ratio itself, on WCAG's end points.
  EXPECT_NEAR(gui::contrast_ratio(ImVec4(0, 0, 0, 1), ImVec4(1, 1, 1, 1)), 21.0, 1e-9);
  EXPECT_NEAR(gui::contrast_ratio(ImVec4(0.5f, 0.5f, 0.5f, 1), ImVec4(0.5f, 0.5f, 0.5f, 1)), 1.0,
              1e-12);
}

TEST(UiScale, TimingPanelWidthsFollowTheFontSize) {
  // The format combo's width and where the radio buttons start, at scale 1 and 2 (fonts scaled
  // as View > UI scale does, here by ImGui's global font scale: the headless atlas is fixed).
  auto measure = [](float scale) {
    HeadlessImGui imgui;
    ImGui::GetIO().DisplaySize = ImVec2(1280 * scale, 800 * scale);
    gui::apply_style(gui::Theme::dark, scale);
    ImGui::GetIO().FontGlobalScale = scale;
    gui::Workbench wb;
    wb.layout_scale = scale;
    wb.view.show_timing_tab = true;
    for (int i = 0; i < 3; ++i) imgui.frame(wb, i);
    const auto combo = item_with("The timing table's format");
    const auto dwell = item_with("The phase runs a constant factor slower");
    EXPECT_TRUE(combo && dwell);
    return std::pair{combo ? combo->rect[2] - combo->rect[0] : 0.0f,
                     combo && dwell ? dwell->rect[0] - combo->rect[0] : 0.0f};
  };
  const auto [combo1, column1] = measure(1.0f);
  const auto [combo2, column2] = measure(2.0f);
  ASSERT_GT(combo1, 0.0f);
  ASSERT_GT(column1, 0.0f);
  EXPECT_NEAR(combo2 / combo1, 2.0f, 0.05f);
  EXPECT_NEAR(column2 / column1, 2.0f, 0.1f);
}

TEST(UiScale, ReplayPanelWidthsFollowTheFontSizeAndNothingIsClipped) {
  // The replay panel's controls column, its inputs and the export rows' buttons at scale 1 and 2
  // (fonts scaled as in the test above), on a TUM run and on a g2o graph (its optimised-export
  // row): every control ends inside the column, and the column and its inputs grow with the font.
  // Before, the column was 390 px and the rooms right of the inputs 90 and 150 px at any scale.
  struct Widths {
    float column = 0, input = 0, export_path = 0;
  };
  auto measure = [](float scale) {
    HeadlessImGui imgui;
    ImGui::GetIO().DisplaySize = ImVec2(1280 * scale, 800 * scale);
    gui::apply_style(gui::Theme::dark, scale);
    ImGui::GetIO().FontGlobalScale = scale;
    Widths w;
    // Each run's controls that must be there (by their tooltips' starts); every control that
    // starts in the column is checked. The optimised-export buttons' tooltips say either
    // "Waits ..." or "Write the optimised ...", so they are counted apart.
    const std::pair<std::vector<std::string>, std::vector<std::string>> runs[] = {
        {{kTestData + "freiburg1_xyz-rgbdslam.txt", kTestData + "freiburg1_xyz-phase.csv"},
         {"A TUM or KITTI trajectory", "A graph's vertex times", "The phase log file",
          "A ground-truth TUM", "Read the files above", "The file Export writes the filtered",
          "Write the filtered run", "Draw the runs up to this time"}},
        {{kTestData + "tinyGrid3D.g2o"}, {"The file the optimised graph buttons write"}}};
    double t = 0.0;
    for (const auto& [files, tips] : runs) {
      gui::Workbench wb;  // each run on its own workbench, as a first drop
      wb.layout_scale = scale;
      wb.actions.push(gui::action::DropFiles{files});
      for (int i = 0; i < 3; ++i) imgui.frame(wb, t += 1.0);
      EXPECT_TRUE(wb.replay.loaded()) << wb.message;
      const ImGuiContext& g = *ImGui::GetCurrentContext();
      const auto column = std::find_if(g.Windows.begin(), g.Windows.end(), [](ImGuiWindow* win) {
        return win->Active && std::string(win->Name).find("##replay_controls") != std::string::npos;
      });
      if (column == g.Windows.end()) {
        ADD_FAILURE() << "no replay controls column";
        return w;
      }
      const float left = (*column)->Pos.x, right = (*column)->InnerRect.Max.x;
      w.column = (*column)->Size.x;
      int checked = 0, opt_buttons = 0;
      for (const auto& it : gui::tooltip_items()) {
        if (it.rect[0] < left || it.rect[0] >= right) {
          continue;  // another panel's
        }
        ++checked;
        opt_buttons += it.text.rfind("Waits for the background", 0) == 0 ||
                       it.text.rfind("Write the optimised", 0) == 0;
        EXPECT_LE(it.rect[2], right + 0.5f)
            << "scale " << scale << ": '" << it.text << "' clipped by the column's edge";
      }
      for (const std::string& tip : tips) {
        EXPECT_TRUE(item_with(tip)) << "scale " << scale << ": no '" << tip << "'";
      }
      EXPECT_GE(checked, static_cast<int>(tips.size()));
      EXPECT_EQ(opt_buttons, files.size() == 1 ? 2 : 0) << "scale " << scale;
      if (const auto input = item_with("A TUM or KITTI trajectory")) {
        w.input = input->rect[2] - input->rect[0];
      }
      if (const auto path = item_with("The file Export writes the filtered")) {
        w.export_path = path->rect[2] - path->rect[0];
      }
    }
    return w;
  };
  const Widths one = measure(1.0f), two = measure(2.0f);
  ASSERT_GT(one.column, 0.0f);
  ASSERT_GT(one.input, 0.0f);
  ASSERT_GT(one.export_path, 0.0f);
  EXPECT_NEAR(two.column / one.column, 2.0f, 0.05f);
  EXPECT_NEAR(two.input / one.input, 2.0f, 0.1f);
  EXPECT_NEAR(two.export_path / one.export_path, 2.0f, 0.1f);
}

TEST(Theme, DeviationPlotDrawsItsMarksInTheThemesColours) {
  // Before, the deviation plot drew its minima labels yellow and its cursor white in both themes,
  // unreadable on the light one: count the vertices of each colour in the drawn frame.
  auto count = [](ImU32 colour) {
    int n = 0;
    const ImDrawData* d = ImGui::GetDrawData();
    for (int l = 0; d && l < d->CmdListsCount; ++l) {
      for (const ImDrawVert& v : d->CmdLists[l]->VtxBuffer) {
        n += v.col == colour;
      }
    }
    return n;
  };
  HeadlessImGui imgui;
  gui::Workbench wb;
  wb.actions.push(gui::action::SetTheme{gui::Theme::light});
  for (int i = 0; i < 3; ++i) imgui.frame(wb, i);
  ASSERT_FALSE(wb.minima.empty());
  const gui::ThemeColors& light = gui::theme_colors(gui::Theme::light);
  const gui::ThemeColors& dark = gui::theme_colors(gui::Theme::dark);
  EXPECT_GT(count(light.plot_label), 0);
  EXPECT_EQ(count(dark.plot_label), 0);
  EXPECT_GT(count(light.plot_cursor), 0);
  EXPECT_EQ(count(dark.plot_cursor), 0);
  wb.actions.push(gui::action::SetTheme{gui::Theme::dark});
  for (int i = 3; i < 6; ++i) imgui.frame(wb, i);
  EXPECT_GT(count(dark.plot_label), 0);
  EXPECT_EQ(count(light.plot_label), 0);
}
