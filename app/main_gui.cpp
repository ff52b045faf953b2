// gaittrust-gui: the workbench window (GLFW + OpenGL 3 + Dear ImGui). The workbench's logic lives
// in gui/ (workbench.cpp and one file per panel), the scripted runs in gui/scripted_run.cpp; this
// file owns the window, the frame loop and the session's place.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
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
#include <fstream>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/session_file.hpp>
#include <gaittrust/render/figure.hpp>
#include <vector>

#include "cli/common.hpp"
#include "gui/gl_clear_fill.hpp"
#include "gui/key_event_queue.hpp"
#include "gui/probe.hpp"
#include "gui/screenshot.hpp"
#include "gui/scripted_run.hpp"
#include "gui/session.hpp"
#include "gui/ui_theme.hpp"
#include "gui/workbench.hpp"

namespace {

struct Options {
  std::string file;
  std::string size = "1280x800";
  bool no_session = false;
  std::string theme, probe, control;
  double ui_scale = -1.0;
  gaittrust::gui::ScriptOptions script;
};

gaittrust::gui::Workbench* g_workbench = nullptr;
// Input events since start, counted by GLFW callbacks that ImGui's backend chains (they are set
// before it installs its own): a frame is drawn after each, and none while nothing happens.
unsigned long g_events = 0;

void on_close(GLFWwindow* window) {
  // Never lose work silently: the close button is a Quit action, which asks first when the gait
  // has unsaved changes.
  glfwSetWindowShouldClose(window, GLFW_FALSE);
  if (g_workbench) {
    g_workbench->request_quit();
  }
  // An input event like any other: the frames that follow show the question at once, not after
  // the next key or pointer move (the loop may be asleep in glfwWaitEvents).
  ++g_events;
  glfwPostEmptyEvent();
}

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

void count_events(GLFWwindow* window) {
  glfwSetMouseButtonCallback(window, [](GLFWwindow*, int, int, int) { ++g_events; });
  glfwSetScrollCallback(window, [](GLFWwindow*, double, double) { ++g_events; });
  glfwSetKeyCallback(window, [](GLFWwindow*, int, int, int, int) { ++g_events; });
  glfwSetCharCallback(window, [](GLFWwindow*, unsigned int) { ++g_events; });
  glfwSetCursorEnterCallback(window, [](GLFWwindow*, int) { ++g_events; });
  glfwSetWindowFocusCallback(window, [](GLFWwindow*, int) { ++g_events; });
  // Not chained by ImGui 1.86 (it polls the cursor), so these stay ours.
  glfwSetCursorPosCallback(window, [](GLFWwindow*, double, double) { ++g_events; });
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow*, int, int) { ++g_events; });
  glfwSetWindowRefreshCallback(window, [](GLFWwindow*) { ++g_events; });
}

// Quick key taps (gui/key_event_queue.hpp): set after ImGui's backend has installed its
// callbacks, these take its place, and its key and character callbacks are fed from the queue,
// one frame's events before each frame.
gaittrust::gui::KeyEventQueue g_keys;

void queue_key_events(GLFWwindow* window) {
  using gaittrust::gui::KeyEvent;
  glfwSetKeyCallback(window, [](GLFWwindow*, int key, int scancode, int action, int mods) {
    g_keys.push({KeyEvent::Kind::key, key, scancode, action, mods, 0});
    ++g_events;
  });
  glfwSetCharCallback(window, [](GLFWwindow*, unsigned int c) {
    g_keys.push({KeyEvent::Kind::character, 0, 0, 0, 0, c});
    ++g_events;
  });
}

void feed_key_events(GLFWwindow* window) {
  for (const gaittrust::gui::KeyEvent& e : g_keys.take_frame()) {
    if (e.kind == gaittrust::gui::KeyEvent::Kind::key) {
      ImGui_ImplGlfw_KeyCallback(window, e.key, e.scancode, e.action, e.mods);
    } else {
      ImGui_ImplGlfw_CharCallback(window, e.character);
    }
  }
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

// Files dropped on the window: one action, which tells each by its content.
void on_drop(GLFWwindow*, int count, const char** paths) {
  if (g_workbench) {
    g_workbench->actions.push(
        gaittrust::gui::action::DropFiles{std::vector<std::string>(paths, paths + count)});
  }
  ++g_events;  // as on_close: the frames after it show what the drop did
}

// Another monitor or a new desktop scale: the UI is rebuilt at the new scale (unless overridden).
void on_content_scale(GLFWwindow*, float x_scale, float) {
  if (g_workbench) {
    g_workbench->actions.push(gaittrust::gui::action::MonitorScaleChanged{x_scale});
  }
}

// --control FILE, for tests that drive the real window: between frames, when FILE exists, its
// lines are run and it is removed. `drop PATH...` calls the drop callback exactly as a drop from
// the desktop does (one path a line after the word: `drop` then `+ PATH` lines); `screenshot PNG`
// writes the frame just drawn.
void run_control_file(const std::string& control, GLFWwindow* window, int fb_w, int fb_h) {
  std::error_code ec;
  if (control.empty() || !std::filesystem::exists(control, ec)) {
    return;
  }
  std::ifstream in(control);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    lines.push_back(line);
  }
  in.close();
  std::filesystem::remove(control, ec);
  std::vector<std::string> drop;
  bool dropping = false;
  auto flush_drop = [&] {
    if (dropping) {
      std::vector<const char*> paths;
      for (const auto& p : drop) {
        paths.push_back(p.c_str());
      }
      on_drop(window, static_cast<int>(paths.size()), paths.data());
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
      gaittrust::gui::write_framebuffer_png(line.substr(11), fb_w, fb_h);
    }
  }
  flush_drop();
}

int run(const Options& opt) {
  using namespace gaittrust;
  keep_heap_mapped();
  int width = 1280, height = 800;
  cli::parse_size(opt.size, &width, &height);
  cli::check_int_option("--frames", opt.script.frames, 1, 1000000);
  cli::check_number_option("--replay-timeline", opt.script.replay_timeline, 0.0, 1.0);
  const bool scripted = opt.script.scripted();
  const bool use_session = !opt.no_session && !scripted;

  gui::Workbench wb;
  g_workbench = &wb;
  const std::string config = gui::config_dir();
  const std::string session_path =
      use_session && !config.empty() ? config + "/last.session.json" : "";
  if (!opt.file.empty()) {
    // Over the last session (its unsaved changes offered back first), as File > Open would.
    gui::open_at_start(session_path, opt.file, wb);
  } else {
    gui::restore_session(session_path, wb);
  }
  gui::ScriptedRun script(opt.script, wb);
  // --theme and --ui-scale go through the View menu's actions (a bad value is exit 2).
  if (!opt.theme.empty()) {
    if (opt.theme != "dark" && opt.theme != "light") {
      throw InputError("--theme", "", "expected dark or light, got '" + opt.theme + "'");
    }
    wb.actions.push(
        gui::action::SetTheme{opt.theme == "light" ? gui::Theme::light : gui::Theme::dark});
  }
  if (opt.ui_scale >= 0.0) {
    wb.actions.push(gui::action::SetUiScale{opt.ui_scale});
  }
  wb.apply_actions(gui::Workbench::OnError::rethrow);
  if (!opt.probe.empty()) {
    io::check_output_path(opt.probe);
  }
  // The session is saved whenever it changes (at most once a second) and on exit, so a crash or
  // a killed process loses at most the last second of view, timing and replay state.
  gui::SessionAutosave autosave(session_path);

  if (!glfwInit()) {
    throw InputError(
        "gaittrust-gui", "",
        "expected a display (no X server?); `gaittrust render` writes figures without one");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  glfwWindowHint(GLFW_SAMPLES, 0);  // MSAA costs ~15 ms a frame on llvmpipe
  GLFWwindow* window = glfwCreateWindow(width, height, "gaittrust workbench", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw InputError("gaittrust-gui", "",
                     "expected an OpenGL 3.0 context; the window could not be created");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(scripted ? 0 : 1);
  glfwSetWindowCloseCallback(window, on_close);
  count_events(window);
  glfwSetDropCallback(window, on_drop);
  glfwSetWindowContentScaleCallback(window, on_content_scale);
  float x_scale = 1.0f, y_scale = 1.0f;
  glfwGetWindowContentScale(window, &x_scale, &y_scale);
  wb.monitor_scale = x_scale > 0.0f ? x_scale : 1.0f;

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  // The window layout persists in the user's config directory; scripted runs use the defaults.
  static std::string ini;
  ini = (use_session && !config.empty()) ? config + "/imgui.ini" : "";
  io.IniFilename = ini.empty() ? nullptr : ini.c_str();
  // The theme and the scale (the monitor's, or View > UI scale): style and font atlas, rebuilt
  // between frames whenever either changes; the first time before the GL texture exists.
  gui::Theme look_theme = wb.ui.theme;
  double look_scale = wb.ui_scale();
  wb.data_paths = {config, session_path, ini, gui::apply_look(look_theme, look_scale)};
  wb.layout_scale = static_cast<float>(look_scale);
  if (wb.data_paths.font_file.empty()) {
    wb.status = "DejaVu Sans not found (fonts-dejavu-core); using the built-in font";
  }
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  queue_key_events(window);
  ImGui_ImplOpenGL3_Init("#version 130");
  gui::install_gl_clear_fill();
  std::string probe_written;

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start;
  auto ms_since = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  int fb_w = 0, fb_h = 0;
  const bool frame_stats = !opt.script.frame_stats.empty();
  // Frames drawn after an input event before the window sleeps again (ImGui settles hover,
  // focus and layout over a couple of frames).
  constexpr int kSettleFrames = 3;
  int settle = kSettleFrames;
  unsigned long seen_events = g_events;
  bool was_animating = false;
  while (!wb.quit_confirmed()) {
    const ImGuiIO& io = ImGui::GetIO();
    const bool mouse_held = std::any_of(std::begin(io.MouseDown), std::end(io.MouseDown),
                                        [](bool down) { return down; });
    // The frame after an animation ends shows its end (the optimisation's result, say).
    const bool animating = wb.animating();
    if (was_animating && !animating) {
      settle = kSettleFrames;
    }
    was_animating = animating;
    // A --control file is polled every frame (tests drive the window through it), so it never
    // sleeps.
    const bool busy = scripted || !opt.control.empty() || settle > 0 || animating || mouse_held ||
                      !wb.actions.empty() || !g_keys.empty();
    if (busy) {
      glfwPollEvents();
    } else {
      // Nothing plays and nothing changed: sleep until an event, or until the autosave is due.
      const double due_s = autosave.due_in_s(ms_since(start) / 1e3);
      if (std::isinf(due_s)) {
        glfwWaitEvents();
      } else {
        glfwWaitEventsTimeout(std::max(due_s, 1e-3));
      }
    }
    if (g_events != seen_events) {
      seen_events = g_events;
      settle = kSettleFrames;
    } else if (!busy && !wb.quit_confirmed()) {
      autosave.after_frame(wb, ms_since(start) / 1e3);  // woken for the autosave alone
      continue;
    }
    settle = std::max(0, settle - 1);
    const Usage u0 = frame_stats ? usage_now() : Usage{};
    const auto t0 = Clock::now();
    const double now_s = std::chrono::duration<double>(t0 - start).count();
    const double dt = std::chrono::duration<double>(t0 - last).count();
    last = t0;
    script.before_frame(now_s);
    if (wb.ui.theme != look_theme || wb.ui_scale() != look_scale) {
      look_theme = wb.ui.theme;
      look_scale = wb.ui_scale();
      wb.data_paths.font_file = gui::apply_look(look_theme, look_scale);
      wb.layout_scale = static_cast<float>(look_scale);
      ImGui_ImplOpenGL3_DestroyFontsTexture();
      ImGui_ImplOpenGL3_CreateFontsTexture();
    }
    ImGui_ImplOpenGL3_NewFrame();
    feed_key_events(window);
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    // After a sleep the first dt is the sleep: playback starts from where it was.
    wb.frame(now_s, scripted ? 1.0 / 60.0 : std::min(dt, 0.1));
    ImGui::Render();
    gui::FrameSample sample;
    sample.cpu_ms = ms_since(t0);
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    glViewport(0, 0, fb_w, fb_h);
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const auto t_render = Clock::now();
    gui::gl_clear_fill_before_render(*ImGui::GetDrawData(), fb_h);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    gui::gl_clear_fill_after_render();
    if (frame_stats) {
      sample.render_ms = ms_since(t_render);
      const auto t_finish = Clock::now();
      glFinish();
      sample.finish_ms = ms_since(t_finish);
      const Usage u1 = usage_now();
      sample.process_cpu_ms = u1.cpu_ms - u0.cpu_ms;
      sample.minor_faults = u1.minor_faults - u0.minor_faults;
      count_draw_data(*ImGui::GetDrawData(), sample);
    }
    wb.last_frame_ms = sample.frame_ms = ms_since(t0);
    run_control_file(opt.control, window, fb_w, fb_h);
    if (script.after_frame(sample, [&](const std::string& path) {
          gui::write_framebuffer_png(path, fb_w, fb_h);
        })) {
      break;
    }
    glfwSwapBuffers(window);
    autosave.after_frame(wb, now_s);
    if (!opt.probe.empty()) {
      if (std::string text = gui::probe_text(wb); text != probe_written) {
        io::write_file_atomically(opt.probe, text);
        probe_written = std::move(text);
      }
    }
  }
  autosave.flush(wb);
  script.write_frame_stats(width, height);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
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
                 "UI scale factor in [0.5, 4], 0 for the monitor's (View > UI scale)");
  app.add_option("--probe", opt.probe,
                 "For tests: keep the workbench's state and widget places in this file");
  app.add_option("--control", opt.control,
                 "For tests: run the commands in this file when it appears (drop, screenshot)");
  gaittrust::gui::add_script_options(app, opt.script);
  int code = 0;
  const int status = gaittrust::cli::run_with_exit_codes(app, "gaittrust-gui", [&] {
    app.parse(argc, argv);
    code = run(opt);
  });
  return status != 0 ? status : code;
}
