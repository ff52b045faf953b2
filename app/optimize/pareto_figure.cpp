#include "optimize/pareto_figure.hpp"

#include <cmath>
#include <gaittrust/render/xy_figure.hpp>
#include <string>

namespace gaittrust::optimize {

namespace {

// The figure's axes: the first two objectives, or the first varied key and the one objective.
struct FigureAxes {
  std::string x_label, y_label;
  bool x_is_key = false;
};

FigureAxes figure_axes(const SearchSpec& spec) {
  FigureAxes a;
  const auto label = [](Objective id) {
    const ObjectiveDef& d = objective_def(id);
    return std::string(d.column) + (d.maximise ? " (higher is better)" : " (lower is better)");
  };
  if (spec.objectives.size() >= 2) {
    a.x_label = label(spec.objectives[0]);
    a.y_label = label(spec.objectives[1]);
  } else {
    a.x_is_key = true;
    a.x_label = spec.vary.front().key;
    a.y_label = label(spec.objectives.front());
  }
  return a;
}

// The evaluation's point, or none when a value is not finite (a cost of transport of a body that
// did not move).
bool point_of(const SearchSpec& spec, const FigureAxes& axes, const Evaluation& e,
              render::XyPoint& p) {
  p.x = axes.x_is_key ? e.values.front() : e.value(spec.objectives[0]);
  p.y = e.value(spec.objectives[axes.x_is_key ? 0 : 1]);
  return std::isfinite(p.x) && std::isfinite(p.y);
}

}  // namespace

render::RgbaImage render_pareto_figure(const SearchSpec& spec, const SearchResult& result) {
  const FigureAxes axes = figure_axes(spec);
  render::XyPanel panel;
  panel.series = {
      {"the front (pareto.csv)", {}},
      {"the starting gait" + std::string(result.all.empty() || !result.all.front().feasible()
                                             ? " (not feasible)"
                                             : ""),
       {}}};
  render::XyPoint p;
  for (std::size_t i : result.pareto) {
    if (point_of(spec, axes, result.all[i], p)) {
      panel.series[0].points.push_back(p);
    }
  }
  if (!result.all.empty() && result.all.front().valid &&
      point_of(spec, axes, result.all.front(), p)) {
    panel.series[1].points.push_back(p);
  }
  render::XyFigureInput in;
  in.title = "optimize: " + spec.base.name + ", " + std::to_string(result.pareto.size()) +
             " gaits on the front of " + std::to_string(result.all.size()) + " evaluations" +
             (result.interrupted ? " (interrupted: partial)" : "");
  in.x_label = axes.x_label;
  in.y_label = axes.y_label;
  in.columns = 1;
  in.width = 1000;
  in.height = 700;
  in.panels.push_back(std::move(panel));
  return render::render_xy_figure(in);
}

}  // namespace gaittrust::optimize
