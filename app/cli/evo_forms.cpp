#include "cli/evo_forms.hpp"

#include <cstdio>
#include <gaittrust/error.hpp>
#include <gaittrust/io/evo_result_file.hpp>
#include <gaittrust/io/trajectory_file.hpp>
#include <gaittrust/render/error_figure.hpp>
#include <gaittrust/slam/evo_metrics.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <memory>

#include "cli/common.hpp"

namespace gaittrust::cli {

namespace {

struct EvoCommandOptions {
  std::string form, ref, est, relation = "trans_part", save_results, save_plot, plot_mode = "xy";
  std::string delta_unit = "f";
  std::vector<std::string> plot;  // --plot [F.png]
  EvoOptions metric;
  bool silent = false, verbose = false, no_warnings = false;
};

std::string plural_stamped(const Trajectory& t) {
  return t.stamped ? "time stamps (TUM or EuRoC)" : "KITTI poses";
}

// The form names what the files are: tum and euroc need time stamps, kitti needs KITTI poses.
void check_form(const std::string& form, const Trajectory& t, const std::string& path) {
  const bool want_stamped = form != "kitti";
  if (t.stamped != want_stamped) {
    throw InputError(path, "",
                     "expected " +
                         std::string(want_stamped ? "time stamps (TUM or EuRoC)"
                                                  : "KITTI poses (12 numbers a line)") +
                         " for the " + form + " form, got " + plural_stamped(t));
  }
}

Trajectory load(const std::string& path) {
  Trajectory t = io::read_trajectory_file(path);
  for (const auto& w : t.warnings) {
    std::fprintf(stderr, "gaittrust: warning: %s\n", w.c_str());
  }
  return t;
}

// The plot plane from evo's --plot_mode (xy, xz, yx, yz, zx, zy; xyz is drawn as xy).
std::pair<int, int> plane_axes(const std::string& mode) {
  static const char* kModes[] = {"xy", "xz", "yx", "yz", "zx", "zy", "xyz"};
  for (const char* m : kModes) {
    if (mode == m) {
      return {mode[0] - 'x', mode == "xyz" ? 1 : mode[1] - 'x'};
    }
  }
  throw InputError("--plot_mode", "", "expected xy, xz, yx, yz, zx, zy or xyz, got '" + mode + "'");
}

std::string figure_png(const EvoResult& r, const std::string& plot_mode) {
  const auto [a, b] = plane_axes(plot_mode);
  render::ErrorFigureInput in;
  in.title = r.title;
  in.error_label = r.label;
  const char* names[] = {"x (m)", "y (m)", "z (m)"};
  in.plane_x_label = names[a];
  in.plane_y_label = names[b];
  for (const auto& p : r.reference.poses) {
    in.reference.push_back({p.position[a], p.position[b]});
  }
  for (const auto& p : r.estimate.poses) {
    in.estimate.push_back({p.position[a], p.position[b]});
  }
  in.error = r.error;
  if (r.stamped) {
    in.error_x = r.seconds_from_start;
  } else {
    in.error_x_label = "index";
    for (std::size_t i = 0; i < r.error.size(); ++i) {
      in.error_x.push_back(static_cast<double>(i));
    }
  }
  in.rmse = r.stats.rmse;
  in.mean = r.stats.mean;
  in.median = r.stats.median;
  in.std = r.stats.std;
  in.min = r.stats.min;
  in.max = r.stats.max;
  const auto png = render::encode_png(render::render_error_figure(in));
  return std::string(reinterpret_cast<const char*>(png.data()), png.size());
}

void run_evo(const EvoCommandOptions& o, EvoMetric metric) {
  EvoOptions m = o.metric;
  if (!parse_pose_relation(o.relation, &m.relation) ||
      (metric == EvoMetric::ape && m.relation == PoseRelation::point_distance_error_ratio)) {
    throw InputError("-r/--pose_relation", "",
                     std::string("expected full, trans_part, rot_part, angle_deg, angle_rad, "
                                 "point_distance") +
                         (metric == EvoMetric::rpe ? " or point_distance_error_ratio" : "") +
                         ", got '" + o.relation + "'");
  }
  if (o.delta_unit == "f") {
    m.delta_unit = DeltaUnit::frames;
  } else if (o.delta_unit == "m") {
    m.delta_unit = DeltaUnit::meters;
  } else if (o.delta_unit == "d") {
    m.delta_unit = DeltaUnit::degrees;
  } else if (o.delta_unit == "r") {
    m.delta_unit = DeltaUnit::radians;
  } else {
    throw InputError("-u/--delta_unit", "", "expected f, m, d or r, got '" + o.delta_unit + "'");
  }
  check_number_option("--t_max_diff", m.t_max_diff_s, 0.0, 1e6);
  check_number_option("--t_offset", m.t_offset_s, -1e12, 1e12);
  check_number_option("--delta_tol", m.delta_tol, 0.0, 1e6);
  check_number_option("--delta", m.delta, 0.0, 1e12);
  if (m.n_to_align != -1) {
    check_int_option("--n_to_align", m.n_to_align, 1, 1000000000);
  }
  if (o.plot.size() > 1) {
    throw InputError("--plot", "", "expected at most one PNG file");
  }
  // --plot F.png and --save_plot F.png both write the figure (evo's --plot shows a window).
  const std::string plot = !o.plot.empty() ? o.plot.front() : "";
  if (!o.plot_mode.empty()) {
    plane_axes(o.plot_mode);
  }
  for (const auto& [option, path] : {std::pair<const char*, const std::string*>{"--plot", &plot},
                                     {"--save_plot", &o.save_plot}}) {
    if (!path->empty()) {
      check_png_output(option, *path);  // figures' one rule (cli.md)
    }
  }
  // "-" is standard output, which holds one of the outputs (the statistics unless --silent).
  if (int(o.save_results == "-") + int(plot == "-") + int(o.save_plot == "-") + int(!o.silent) >
      1) {
    throw InputError(o.save_results == "-" ? "--save_results" : "--plot", "",
                     "expected one output on standard output, got '-' with " +
                         std::string(o.silent ? "another '-'" : "the statistics (add --silent)"));
  }
  // Every output is checked before any work, and all are written together at the end.
  io::check_output_paths(
      {{"--save_results", o.save_results}, {"--plot", plot}, {"--save_plot", o.save_plot}});
  const Trajectory ref = load(o.ref), est = load(o.est);
  check_form(o.form, ref, o.ref);
  check_form(o.form, est, o.est);
  m.ref_name = o.ref;
  m.est_name = o.est;
  const EvoResult r = metric == EvoMetric::ape ? evo_ape(ref, est, m) : evo_rpe(ref, est, m);
  if (o.verbose) {
    std::fprintf(stderr, "gaittrust: found %zu of max. %zu possible matching poses\n", r.matched,
                 r.max_pairs);
  }
  io::OutputBatch outputs;
  std::string to_stdout;
  const std::string png = plot.empty() && o.save_plot.empty() ? "" : figure_png(r, o.plot_mode);
  for (const auto& [path, content] :
       {std::pair<const std::string*, std::string>{
            &o.save_results, o.save_results.empty() ? "" : io::format_evo_result_zip(r, m)},
        {&plot, png},
        {&o.save_plot, png}}) {
    if (*path == "-") {
      to_stdout = content;
    } else if (!path->empty()) {
      outputs.add(*path, content);
    }
  }
  outputs.commit();
  if (!to_stdout.empty()) {
    write_output("-", to_stdout);
  }
  if (!o.silent) {
    write_output("-", io::format_evo_statistics(r) + "\n");
  }
  if (!o.plot.empty() && o.plot.front().empty()) {
    std::fprintf(stderr, "gaittrust: no plot window here; --plot F.png writes the figure\n");
  }
}

void add_form(CLI::App& parent, EvoMetric metric, const std::string& form) {
  auto o = std::make_shared<EvoCommandOptions>();
  o->form = form;
  const bool ape = metric == EvoMetric::ape;
  const char* what = ape ? "Absolute pose error as evo_ape computes and prints it"
                         : "Relative pose error as evo_rpe computes and prints it";
  auto* cmd = parent.add_subcommand(form, std::string(what) + " (" + form + " files)");
  cmd->add_option("ref_file", o->ref,
                  form == "euroc" ? "Reference: EuRoC state_groundtruth_estimate0/data.csv"
                                  : "Reference trajectory (ground truth)")
      ->required();
  cmd->add_option("est_file", o->est, "Estimated trajectory")->required();
  cmd->add_option("-r,--pose_relation", o->relation,
                  "full, trans_part (default), rot_part, angle_deg, angle_rad, point_distance" +
                      std::string(ape ? "" : ", point_distance_error_ratio"));
  auto* a = cmd->add_flag("-a,--align", o->metric.align, "Umeyama alignment (SE(3))");
  cmd->add_flag("-s,--correct_scale", o->metric.correct_scale,
                "Correct the scale (with -a: Sim(3); alone: scale only)");
  cmd->add_flag("--align_origin", o->metric.align_origin,
                "Align the first estimate pose onto the first reference pose")
      ->excludes(a);
  cmd->add_option("--n_to_align", o->metric.n_to_align,
                  "Poses used for the alignment, from the start (default all)");
  if (form != "kitti") {
    cmd->add_option("--t_max_diff", o->metric.t_max_diff_s,
                    "Largest time difference of an associated pair, s (default 0.01)");
    cmd->add_option("--t_offset", o->metric.t_offset_s,
                    "Added to the estimate's time stamps for the association, s (default 0)");
  }
  if (!ape) {
    cmd->add_option("-d,--delta", o->metric.delta, "Delta between relative poses (default 1)");
    cmd->add_option("-u,--delta_unit", o->delta_unit,
                    "f (frames, default), m (metres), d (degrees), r (radians)");
    cmd->add_option("-t,--delta_tol", o->metric.delta_tol,
                    "Relative delta tolerance with --all_pairs (default 0.1)");
    cmd->add_flag("--all_pairs", o->metric.all_pairs, "All pairs instead of consecutive pairs");
    cmd->add_flag("--pairs_from_reference", o->metric.pairs_from_reference,
                  "Pick the pairs on the reference");
  }
  cmd->add_option("--save_results", o->save_results, "Result zip as evo writes it");
  cmd->add_option("-p,--plot", o->plot, "Write the figure to this PNG file")->expected(0, 1);
  cmd->add_option("--save_plot", o->save_plot, "Write the figure to this PNG file (evo's name)");
  cmd->add_option("--plot_mode", o->plot_mode, "Plane of the trajectory plot (default xy)");
  cmd->add_flag("--silent", o->silent, "Print nothing on standard output");
  cmd->add_flag("-v,--verbose", o->verbose, "Say how many poses were associated (stderr)");
  cmd->add_flag("--no_warnings", o->no_warnings,
                "Accepted for evo's scripts (gaittrust asks no questions)");
  cmd->callback([o, metric] { run_evo(*o, metric); });
}

}  // namespace

void add_evo_forms(CLI::App& parent, EvoMetric metric) {
  for (const char* form : {"tum", "kitti", "euroc"}) {
    add_form(parent, metric, form);
  }
}

}  // namespace gaittrust::cli
