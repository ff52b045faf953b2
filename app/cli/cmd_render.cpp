// `render --gait F --out F.png [--phase P] [--view snake|curve|both] [--size WxH]
//  [--threshold-deg T | --window W]`: the workbench's figure, without a display.
#include <gaittrust/error.hpp>
#include <gaittrust/render/figure.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <memory>

#include "cli/common.hpp"

namespace gaittrust::cli {

void add_render_command(CLI::App& app) {
  struct Options {
    GaitArgument gait;
    std::string out, view = "both", size = "1200x800";
    double phase = 0.0, threshold_deg = 0.0, window = 0.01;
  };
  auto opt = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "render", "Write the 3D view and deviation plot as a PNG, without a display");
  add_gait_argument(cmd, opt->gait);
  cmd->add_option("--out", opt->out, "PNG file to write (-: standard output)")->required();
  cmd->add_option("--phase", opt->phase, "Gait phase of the 3D view, in [0, 1) (default 0)");
  cmd->add_option("--view", opt->view, "snake, curve or both (default)");
  cmd->add_option("--size", opt->size, "WIDTHxHEIGHT (default 1200x800)");
  auto* t =
      cmd->add_option("--threshold-deg", opt->threshold_deg, "Shade phases with deviation <= T");
  auto* w = cmd->add_option("--window", opt->window,
                            "Shade a window of this width around each minimum (default 0.01)");
  t->excludes(w);
  cmd->callback([opt, t] {
    check_png_output("--out", opt->out);
    render::FigureOptions fo;
    parse_size(opt->size, &fo.width, &fo.height);
    check_number_option("--phase", opt->phase, 0.0, 1.0);
    fo.phase = opt->phase >= 1.0 ? 0.0 : opt->phase;
    if (opt->view == "snake") {
      fo.view = render::FigureView::snake;
    } else if (opt->view == "curve") {
      fo.view = render::FigureView::curve;
    } else if (opt->view == "both") {
      fo.view = render::FigureView::both;
    } else {
      throw InputError("--view", "", "expected snake, curve or both, got '" + opt->view + "'");
    }
    TrustRule rule;
    if (t->count()) {
      rule.kind = TrustRuleKind::threshold;
      rule.threshold_deg = opt->threshold_deg;
      validate(rule, "--threshold-deg");
    } else {
      rule.kind = TrustRuleKind::window;
      rule.window = opt->window;
      validate(rule, "--window");
    }
    const Gait gait = opt->gait.load();
    fo.robot = opt->gait.robot(gait);
    write_png_output(opt->out, render::encode_png(render::render_figure(gait, rule, fo)));
  });
}

}  // namespace gaittrust::cli
