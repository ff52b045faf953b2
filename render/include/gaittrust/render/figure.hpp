#pragma once
// Headless figures for papers and docs: the workbench's 3D snake view and/or deviation plot,
// drawn with the same code as the GUI and rasterised on the CPU (no display, no OpenGL).
#include <gaittrust/model/gait.hpp>
#include <gaittrust/model/robot_chain.hpp>
#include <gaittrust/render/deviation_plot.hpp>
#include <gaittrust/render/plot_widget.hpp>
#include <gaittrust/render/software_rasterizer.hpp>
#include <gaittrust/trust/trust.hpp>
#include <memory>
#include <string>

namespace gaittrust::render {

enum class FigureView { snake, curve, both };

struct FigureOptions {
  int width = 1200;
  int height = 800;
  double phase = 0.0;
  FigureView view = FigureView::both;
  bool ghosts = true;
  // The deviation plot as the workbench shows it: the part in view, the angular speed, a second
  // trust table drawn over it (not owned; null for none).
  PlotView plot_view;
  bool show_speed = true;
  const TrustTable* overlay = nullptr;
  unsigned plot_hidden = 0;  // series_bit()s hidden from the plot's legend: not drawn
  // The look: the ImGui style whose colours the figure uses (the workbench's theme; not owned)
  // and the plot's marks in colours that read on it. Null: ImGui's dark style on the figures'
  // dark background, as the CLI draws them.
  const ImGuiStyle* style = nullptr;
  DeviationPlotColors plot_colors;
  // The robot (a URDF's chain); null: the built-in chain.
  std::shared_ptr<const RobotChain> robot;
};

RgbaImage render_figure(const Gait& gait, const TrustRule& rule, const FigureOptions& options);

// A UI font: DejaVu Sans (Debian's fonts-dejavu-core) if installed, else ImGui's built-in font.
// Returns the font path used, or "" for the built-in one.
std::string load_ui_font(ImGuiIO& io, float size_px);

}  // namespace gaittrust::render
