// gaittrust-gui: the workbench window. The workbench's logic lives in gui/ (workbench.cpp and one
// file per panel), the scripted runs in gui/scripted_run.cpp, the window itself (GLFW, OpenGL and
// ImGui's backends) in gui/platform/; this file owns the frame loop and the session's place.
#include <imgui.h>
#include <sys/resource.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/replay_inputs.hpp>
#include <gaittrust/render/figure.hpp>
#include <gaittrust/text/atomic_file.hpp>
#include <sstream>
#include <vector>

#include "cli/common.hpp"
#include "gui/platform/window.hpp"
#include "gui/probe.hpp"
#include "gui/scripted_run.hpp"
#include "gui/session.hpp"
#include "gui/ui_theme.hpp"
#include "gui/workbench.hpp"

namespace {

using namespace gaittrust;

struct Options {
  std::string file;
  std::string size = "1280x800";
  bool no_session = false;
  std::string theme, probe, control;
  double ui_scale = 0.0;
  bool ui_scale_set = false;
  gaittrust::gui::ScriptOptions script;
};

// The process's CPU time (every thread) and minor page faults so far.
struct Usage {
  double cpu_ms = 0.0;
  long minor_faults = 0;
};
Usage usage_now() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec * 1e-3; };
  return {ms(u.ru_utime) + ms(u.ru_stime), u.ru_minflt};
}

// What ImGui hands the renderer this frame.
void count_draw_data(const ImDrawData& d, gaittrust::gui::FrameSample& s) {
  s.vertices = d.TotalVtxCount;
  s.indices = d.TotalIdxCount;
  s.draw_cmds = 0;
  double area = 0.0;
  for (int i = 0; i < d.CmdListsCount; ++i) {
    const ImDrawList& list = *d.CmdLists[i];
    s.draw_cmds += list.CmdBuffer.Size;
    // The pixels the triangles cover (before clipping; overlaps counted each time): the fill
    // that llvmpipe's fragment shader and blending pay for.
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      for (unsigned e = 0; !cmd.UserCallback && e + 2 < cmd.ElemCount; e += 3) {
        const ImDrawIdx* idx = list.IdxBuffer.Data + cmd.IdxOffset + e;
        const ImDrawVert* v = list.VtxBuffer.Data + cmd.VtxOffset;
        const ImVec2 a = v[idx[0]].pos, b = v[idx[1]].pos, c = v[idx[2]].pos;
        area += 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
      }
    }
  }
  s.covered_px = static_cast<long>(area);
}

// llvmpipe (software OpenGL) mallocs its 64 KiB scene blocks every frame and frees them; glibc
// then gives the top of the heap back to the kernel and the next frame faults ~3 MB in again
// (~850 minor faults, about half of a frame on these VMs). Keep what the heap has grown to.
void keep_heap_mapped() {
#ifdef __GLIBC__
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  // Blocks up to 32 MiB (glibc's limit) from the heap too, not mapped and unmapped each time.
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
#endif
}

// --control FILE, for tests that drive the real window: between frames, when FILE exists, its
// lines are run and it is removed. `drop PATH...` drops the files on the window exactly as a drop
// from the desktop does (one path a line after the word: `drop` then `+ PATH` lines);
// `screenshot PNG` writes the frame just drawn.
void run_control_file(const std::string& control, gui::platform::Window& window) {
  std::error_code ec;
  if (control.empty() || !std::filesystem::exists(control, ec)) {
    return;
  }
  std::vector<std::string> lines;
  {
    std::istringstream in(
        gaittrust::io::read_text_file(control, gaittrust::io::kSmallDocumentMaxBytes));
    for (std::string line; std::getline(in, line);) {
      lines.push_back(line);
    }
  }
  std::filesystem::remove(control, ec);
  std::vector<std::string> drop;
  bool dropping = false;
  auto flush_drop = [&] {
    if (dropping) {
      window.drop_files(drop);
    }
    drop.clear();
    dropping = false;
  };
  for (const auto& line : lines) {
    if (line.rfind("+ ", 0) == 0 && dropping) {
      drop.push_back(line.substr(2));
      continue;
    }
    flush_drop();
    if (line == "drop") {
      dropping = true;
    } else if (line.rfind("screenshot ", 0) == 0) {
      window.write_screenshot(line.substr(11));
    }
  }
  flush_drop();
}

// The file on the command line over the last session (its unsaved changes offered back first),
// as File > Open would; else the last session.
void open_start_file(const Options& opt, const std::string& session_path, gui::Workbench& wb) {
  if (!opt.file.empty()) {
    gui::open_at_start(session_path, opt.file, wb);
  } else {
    gui::restore_session(session_path, wb);
  }
}

// --theme and --ui-scale go through the View menu's actions (a bad value is exit 2).
void push_look_options(const Options& opt, gui::Workbench& wb) {
  if (!opt.theme.empty()) {
    if (opt.theme != "dark" && opt.theme != "light") {
      throw InputError("--theme", "", "expected dark or light, got '" + opt.theme + "'");
    }
    wb.actions.push(
        gui::action::SetTheme{opt.theme == "light" ? gui::Theme::light : gui::Theme::dark});
  }
  if (opt.ui_scale_set) {
    wb.actions.push(gui::action::SetUiScale{opt.ui_scale});
  }
}

// The window's events as the workbench's actions.
gui::platform::WindowEvents window_events(gui::Workbench& wb) {
  gui::platform::WindowEvents events;
  events.close_requested = [&wb] { wb.request_quit(); };
  events.files_dropped = [&wb](std::vector<std::string> paths) {
    wb.actions.push(gui::action::DropFiles{std::move(paths)});
  };
  events.content_scale_changed = [&wb](float x_scale) {
    wb.actions.push(gui::action::MonitorScaleChanged{x_scale});
  };
  return events;
}

// The theme and the scale (the monitor's, or View > UI scale): style and font atlas, rebuilt
// between frames whenever either changes; the first time before the GL texture exists.
class Look {
 public:
  explicit Look(const gui::Workbench& wb) : theme_(wb.ui.theme), scale_(wb.ui_scale()) {}
  // The font file used (empty: ImGui's own).
  std::string apply_first(gui::Workbench& wb) const {
    wb.layout_scale = static_cast<float>(scale_);
    return gui::apply_look(theme_, scale_);
  }
  void follow(gui::Workbench& wb, gui::platform::Window& window) {
    if (wb.ui.theme != theme_ || wb.ui_scale() != scale_) {
      theme_ = wb.ui.theme;
      scale_ = wb.ui_scale();
      wb.data_paths.font_file = gui::apply_look(theme_, scale_);
      wb.layout_scale = static_cast<float>(scale_);
      window.rebuild_font_texture();
    }
  }

 private:
  gui::Theme theme_;
  double scale_;
};

// ImGui's settings file, the look and the data paths, then its backends.
void start_imgui(gui::platform::Window& window, gui::Workbench& wb, const Look& look,
                 bool use_session, const std::string& config, const std::string& session_path) {
  ImGuiIO& io = ImGui::GetIO();
  // The window layout persists in the user's config directory; scripted runs use the defaults.
  static std::string ini;
  ini = (use_session && !config.empty()) ? config + "/imgui.ini" : "";
  io.IniFilename = ini.empty() ? nullptr : ini.c_str();
  wb.data_paths = {config, session_path, ini, look.apply_first(wb)};
  if (wb.data_paths.font_file.empty()) {
    wb.status = "DejaVu Sans not found (fonts-dejavu-core); using the built-in font";
  }
  window.start_imgui();
}

// The frame loop: a frame after each input event (and a few more while ImGui settles hover,
// focus and layout), every frame while anything plays, is held or waits to be applied, and none
// while nothing happens.
class FrameLoop {
 public:
  using Clock = std::chrono::steady_clock;

  FrameLoop(const Options& opt, gui::Workbench& wb, gui::platform::Window& window,
            gui::ScriptedRun& script, gui::SessionAutosave& autosave, Look& look)
      : opt_(opt),
        wb_(wb),
        window_(window),
        script_(script),
        autosave_(autosave),
        look_(look),
        scripted_(opt.script.scripted()),
        frame_stats_(!opt.script.frame_stats.empty()),
        start_(Clock::now()),
        last_(start_),
        seen_events_(window.event_count()) {}

  void run() {
    while (!wb_.quit_confirmed()) {
      if (wait_for_work() && draw_frame()) {
        break;
      }
    }
  }

 private:
  static constexpr int kSettleFrames = 3;

  static double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  }

  // Polls while busy, else sleeps until an event or until the autosave is due. False when woken
  // for the autosave alone: no frame to draw.
  bool wait_for_work() {
    const ImGuiIO& io = ImGui::GetIO();
    const bool mouse_held = std::any_of(std::begin(io.MouseDown), std::end(io.MouseDown),
                                        [](bool down) { return down; });
    // The frame after an animation ends shows its end (the optimisation's result, say).
    const bool animating = wb_.animating();
    if (was_animating_ && !animating) {
      settle_ = kSettleFrames;
    }
    was_animating_ = animating;
    // A --control file is polled every frame (tests drive the window through it), so it never
    // sleeps.
    const bool busy = scripted_ || !opt_.control.empty() || settle_ > 0 || animating ||
                      mouse_held || !wb_.actions.empty() || window_.keys_queued();
    if (busy) {
      window_.poll_events();
    } else {
      const double due_s = autosave_.due_in_s(ms_since(start_) / 1e3);
      window_.wait_events(std::isinf(due_s) ? due_s : std::max(due_s, 1e-3));
    }
    if (window_.event_count() != seen_events_) {
      seen_events_ = window_.event_count();
      settle_ = kSettleFrames;
    } else if (!busy && !wb_.quit_confirmed()) {
      autosave_.after_frame(wb_, ms_since(start_) / 1e3);
      return false;
    }
    settle_ = std::max(0, settle_ - 1);
    return true;
  }

  // One frame: the workbench's, drawn and timed, then the control file and the scripted run.
  // True when the scripted run is done.
  bool draw_frame() {
    const Usage u0 = frame_stats_ ? usage_now() : Usage{};
    const auto t0 = Clock::now();
    const double now_s = std::chrono::duration<double>(t0 - start_).count();
    const double dt = std::chrono::duration<double>(t0 - last_).count();
    last_ = t0;
    script_.before_frame(now_s);
    look_.follow(wb_, window_);
    window_.begin_frame();
    ImGui::NewFrame();
    // After a sleep the first dt is the sleep: playback starts from where it was.
    wb_.frame(now_s, scripted_ ? 1.0 / 60.0 : std::min(dt, 0.1));
    ImGui::Render();
    gui::FrameSample sample;
    sample.cpu_ms = ms_since(t0);
    window_.clear(ImGui::GetStyle().Colors[ImGuiCol_WindowBg]);
    const auto t_render = Clock::now();
    window_.draw(*ImGui::GetDrawData());
    if (frame_stats_) {
      measure_drawing(t_render, u0, sample);
    }
    wb_.last_frame_ms = sample.frame_ms = ms_since(t0);
    run_control_file(opt_.control, window_);
    if (script_.after_frame(sample,
                            [&](const std::string& path) { window_.write_screenshot(path); })) {
      return true;
    }
    window_.swap_buffers();
    autosave_.after_frame(wb_, now_s);
    write_probe();
    return false;
  }

  // --frame-stats: the drawing's time, the GPU's, the process's CPU time and page faults.
  void measure_drawing(Clock::time_point t_render, const Usage& u0, gui::FrameSample& sample) {
    sample.render_ms = ms_since(t_render);
    const auto t_finish = Clock::now();
    window_.finish_drawing();
    sample.finish_ms = ms_since(t_finish);
    const Usage u1 = usage_now();
    sample.process_cpu_ms = u1.cpu_ms - u0.cpu_ms;
    sample.minor_faults = u1.minor_faults - u0.minor_faults;
    count_draw_data(*ImGui::GetDrawData(), sample);
  }

  void write_probe() {
    if (!opt_.probe.empty()) {
      if (std::string text = gui::probe_text(wb_) + window_.key_log_text();
          text != probe_written_) {
        io::write_file_atomically(opt_.probe, text);
        probe_written_ = std::move(text);
      }
    }
  }

  const Options& opt_;
  gui::Workbench& wb_;
  gui::platform::Window& window_;
  gui::ScriptedRun& script_;
  gui::SessionAutosave& autosave_;
  Look& look_;
  const bool scripted_, frame_stats_;
  const Clock::time_point start_;
  Clock::time_point last_;
  int settle_ = kSettleFrames;
  unsigned long seen_events_;
  bool was_animating_ = false;
  std::string probe_written_;
};

int run(const Options& opt) {
  keep_heap_mapped();
  int width = 1280, height = 800;
  cli::parse_size(opt.size, &width, &height);
  cli::check_int_option("--frames", opt.script.frames, 1, 1000000);
  cli::check_number_option("--replay-timeline", opt.script.replay_timeline, 0.0, 1.0);
  // Every number on the command line is checked before it is used or saved: NaN is in no range.
  if (opt.script.replay_t0_set) {
    cli::check_number_option("--replay-t0", opt.script.replay_t0, -kMaxAbsReplayT0_s,
                             kMaxAbsReplayT0_s);
  }
  if (opt.ui_scale_set && opt.ui_scale != 0.0) {
    cli::check_number_option("--ui-scale", opt.ui_scale, gui::UiSettings::kMinScale,
                             gui::UiSettings::kMaxScale);
  }
  const bool scripted = opt.script.scripted();
  const bool use_session = !opt.no_session && !scripted;

  gui::Workbench wb;
  const std::string config = gui::config_dir();
  const std::string session_path =
      use_session && !config.empty() ? config + "/last.session.json" : "";
  open_start_file(opt, session_path, wb);
  gui::ScriptedRun script(opt.script, wb);
  push_look_options(opt, wb);
  wb.apply_actions(gui::Workbench::OnError::rethrow);
  if (!opt.probe.empty()) {
    std::vector<io::NamedOutput> outputs = opt.script.outputs();
    outputs.push_back({"--probe", opt.probe});
    io::check_output_paths(outputs);
  }
  // The session is saved whenever it changes (at most once a second) and on exit, so a crash or
  // a killed process loses at most the last second of view, timing and replay state.
  gui::SessionAutosave autosave(session_path);

  gui::platform::Window window({width, height, "gaittrust workbench", !scripted},
                               window_events(wb));
  wb.monitor_scale = window.content_scale();
  Look look(wb);
  start_imgui(window, wb, look, use_session, config, session_path);
  FrameLoop(opt, wb, window, script, autosave, look).run();
  autosave.flush(wb);
  script.write_frame_stats(width, height);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app{"gaittrust-gui: the gait design workbench"};
  app.add_option("FILE", opt.file, "A gait file (*.gait.json) or a session (*.session.json)");
  app.add_option("--size", opt.size, "Window size WIDTHxHEIGHT (default 1280x800)");
  app.add_flag("--no-session", opt.no_session, "Neither restore nor save the last session");
  app.add_option("--theme", opt.theme, "dark or light (View > Theme; saved in the session)");
  app.add_option("--ui-scale", opt.ui_scale,
                 "UI scale factor in [0.5, 4], 0 for the monitor's (View > UI scale)")
      ->each([&opt](const std::string&) { opt.ui_scale_set = true; });
  app.add_option("--probe", opt.probe,
                 "For tests: keep the workbench's state and widget places in this file");
  app.add_option("--control", opt.control,
                 "For tests: run the commands in this file when it appears (drop, screenshot)");
  gui::add_script_options(app, opt.script);
  int code = 0;
  const int status = cli::run_with_exit_codes(app, "gaittrust-gui", [&] {
    app.parse(argc, argv);
    code = run(opt);
  });
  return status != 0 ? status : code;
}
