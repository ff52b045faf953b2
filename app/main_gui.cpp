// gaittrust-gui: the workbench window (GLFW + OpenGL 3 + Dear ImGui). All logic lives in
// gui/workbench.cpp; this file owns the window, the frame loop, the screenshot and the session.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/render/figure.hpp>
#include <gaittrust/sweep.hpp>

#include "cli/common.hpp"
#include "gui/screenshot.hpp"
#include "gui/session.hpp"
#include "gui/workbench.hpp"

namespace {

struct Options {
  std::string file, screenshot, export_trust, frame_stats, drag;
  long long frames = 3;
  std::string size = "1280x800";
  std::vector<std::string> set;
  bool no_session = false;
  // The replay panel, opened at start (tests, measurements, scripted figures).
  std::string replay, replay_stamps, replay_phase_log, replay_groundtruth, replay_trust;
  std::string replay_layout = "overlay", replay_color = "phase", replay_view = "top";
  double replay_t0 = 0.0, replay_timeline = 1.0;
  bool replay_t0_set = false, replay_no_axes = false;
};

gaittrust::gui::Workbench* g_workbench = nullptr;

void on_close(GLFWwindow* window) {
  // Never lose work silently: the workbench asks first when the gait has unsaved changes.
  glfwSetWindowShouldClose(window, GLFW_FALSE);
  if (g_workbench) {
    g_workbench->request_quit();
  }
}

void open_replay(const Options& opt, gaittrust::gui::Workbench& wb) {
  using gaittrust::InputError;
  auto& r = wb.replay;
  r.open = true;
  r.files.input = opt.replay;
  r.files.stamps = opt.replay_stamps;
  r.files.phase_log = opt.replay_phase_log;
  r.files.use_phase_log = !opt.replay_t0_set;
  if (!std::filesystem::is_directory(opt.replay) &&
      opt.replay_t0_set == !opt.replay_phase_log.empty()) {
    throw InputError("--replay", "", "expected one of --replay-phase-log F or --replay-t0 S");
  }
  r.files.t0_s = opt.replay_t0;
  r.files.groundtruth = opt.replay_groundtruth;
  r.files.trust_file = opt.replay_trust;
  r.files.use_workbench_trust = opt.replay_trust.empty();
  if (opt.replay_layout == "overlay" || opt.replay_layout == "side-by-side") {
    r.layout = opt.replay_layout == "overlay" ? gaittrust::gui::ReplayLayout::overlay
                                              : gaittrust::gui::ReplayLayout::side_by_side;
  } else {
    throw InputError("--replay-layout", "", "expected overlay or side-by-side");
  }
  const std::vector<std::string> colors{"phase", "trust", "error"};
  const auto c = std::find(colors.begin(), colors.end(), opt.replay_color);
  if (c == colors.end()) {
    throw InputError("--replay-color", "", "expected phase, trust or error");
  }
  r.coloring = static_cast<gaittrust::gui::ReplayColoring>(c - colors.begin());
  if (opt.replay_view == "top") {
    r.camera.top();
  } else if (opt.replay_view == "front") {
    r.camera.front();
  } else if (opt.replay_view == "3d") {
    r.camera = gaittrust::render::OrbitCamera{};
  } else {
    throw InputError("--replay-view", "", "expected 3d, top or front");
  }
  gaittrust::cli::check_number_option("--replay-timeline", opt.replay_timeline, 0.0, 1.0);
  r.timeline = opt.replay_timeline;
  r.axes = !opt.replay_no_axes;
  wb.recompute();
  r.load(wb.table, wb.doc.gait().temporal_freq_rad_s);
}

int run(const Options& opt) {
  using namespace gaittrust;
  int width = 1280, height = 800;
  cli::parse_size(opt.size, &width, &height);
  cli::check_int_option("--frames", opt.frames, 1, 1000000);
  const bool scripted =
      !opt.screenshot.empty() || !opt.export_trust.empty() || !opt.frame_stats.empty();
  const bool use_session = !opt.no_session && !scripted;

  gui::Workbench wb;
  g_workbench = &wb;
  const std::string config = gui::config_dir();
  const std::string session_path = config.empty() ? "" : config + "/last.session.json";
  if (!opt.file.empty()) {
    if (opt.file.size() > 13 && opt.file.substr(opt.file.size() - 13) == ".session.json") {
      gui::apply_session(io::read_text_file(opt.file), opt.file, wb);
    } else {
      wb.open_now(opt.file);
    }
  } else if (use_session && !session_path.empty() && std::filesystem::exists(session_path)) {
    try {
      gui::apply_session(io::read_text_file(session_path), session_path, wb);
      wb.status = "restored the last session";
    } catch (const InputError& e) {
      wb.status = std::string("last session not restored: ") + e.what();
    }
  }
  // --set goes through the same Document::set_value as the sliders.
  for (const auto& s : opt.set) {
    const auto eq = s.find('=');
    if (eq == std::string::npos) {
      throw InputError("--set", "", "expected KEY=VALUE, got '" + s + "'");
    }
    char* end = nullptr;
    const std::string value = s.substr(eq + 1);
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0') {
      throw InputError("--set " + s, "", "expected a number after '='");
    }
    wb.doc.set_value(s.substr(0, eq), v, -1e9);
  }
  // --drag KEY=A:B moves a value every frame (a scripted slider drag, for frame-time measurement).
  std::string drag_key;
  double drag_a = 0, drag_b = 0;
  if (!opt.drag.empty()) {
    const auto axis = parse_sweep_axis(opt.drag + ":2", "--drag");
    drag_key = axis.key;
    drag_a = axis.start;
    drag_b = axis.stop;
  }

  if (!opt.replay.empty()) {
    open_replay(opt, wb);
  }

  if (!glfwInit()) {
    throw InputError(
        "gaittrust-gui", "",
        "expected a display (no X server?); `gaittrust render` writes figures without one");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  glfwWindowHint(GLFW_SAMPLES, 0);  // MSAA costs ~15 ms a frame on llvmpipe (shared/notes)
  GLFWwindow* window = glfwCreateWindow(width, height, "gaittrust workbench", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw InputError("gaittrust-gui", "",
                     "expected an OpenGL 3.0 context; the window could not be created");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(scripted ? 0 : 1);
  glfwSetWindowCloseCallback(window, on_close);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  // The window layout persists in the user's config directory; scripted runs use the defaults.
  static std::string ini;
  ini = (use_session && !config.empty()) ? config + "/imgui.ini" : "";
  io.IniFilename = ini.empty() ? nullptr : ini.c_str();
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 3.0f;
  const std::string font = render::load_ui_font(io, 16.0f);
  if (font.empty()) {
    wb.status = "DejaVu Sans not found (fonts-dejavu-core); using the built-in font";
  }
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 130");

  std::vector<double> frame_ms, cpu_ms;  // whole frame (with glFinish) and its CPU part
  auto last = std::chrono::steady_clock::now();
  const auto start = last;
  long long frame = 0;
  auto last_session_save = start;
  long long saved_revision = -1;
  while (true) {
    glfwPollEvents();
    if (wb.quit_confirmed()) {
      break;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const double now_s = std::chrono::duration<double>(t0 - start).count();
    const double dt = std::chrono::duration<double>(t0 - last).count();
    last = t0;
    if (!drag_key.empty()) {
      const double f = 0.5 - 0.5 * std::cos(frame * 0.05);
      wb.doc.set_value(drag_key, drag_a + (drag_b - drag_a) * f, now_s);
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    wb.frame(now_s, scripted ? 1.0 / 60.0 : dt);
    ImGui::Render();
    cpu_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    glViewport(0, 0, fb_w, fb_h);
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ++frame;
    if (!opt.frame_stats.empty()) {
      glFinish();
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    wb.last_frame_ms = ms;
    frame_ms.push_back(ms);
    if (scripted && frame == opt.frames) {
      if (!opt.screenshot.empty()) {
        gui::write_framebuffer_png(opt.screenshot, fb_w, fb_h);
      }
      if (!opt.export_trust.empty()) {
        wb.export_trust(opt.export_trust, io::trust_file_format_for_path(opt.export_trust));
      }
      break;
    }
    glfwSwapBuffers(window);
    // The session is saved on change (at most once a second) and on exit: nothing is lost.
    if (use_session && !session_path.empty() && wb.doc.revision() != saved_revision &&
        t0 - last_session_save > std::chrono::seconds(1)) {
      try {
        io::write_file_atomically(session_path, gui::format_session(wb, config));
      } catch (const std::exception& e) {
        wb.status = e.what();
      }
      saved_revision = wb.doc.revision();
      last_session_save = t0;
    }
  }
  if (use_session && !session_path.empty()) {
    try {
      io::write_file_atomically(session_path, gui::format_session(wb, config));
    } catch (const std::exception&) {
    }
  }
  if (!opt.frame_stats.empty()) {
    // Median and 95th percentile, skipping the first frames (font upload, first-time setup).
    const std::size_t skip = std::min<std::size_t>(10, frame_ms.size() / 2);
    std::vector<double> v(frame_ms.begin() + static_cast<long>(skip), frame_ms.end());
    std::vector<double> c(cpu_ms.begin() + static_cast<long>(skip), cpu_ms.end());
    std::sort(v.begin(), v.end());
    std::sort(c.begin(), c.end());
    char buf[320];
    std::snprintf(
        buf, sizeof buf,
        "{\"frames\": %zu, \"median_ms\": %.3f, \"p95_ms\": %.3f, \"cpu_median_ms\": %.3f, "
        "\"curve_ms\": %.4f, \"width\": %d, \"height\": %d}\n",
        v.size(), v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 95 / 100)], c[c.size() / 2],
        wb.curve_compute_ms, width, height);
    io::write_file_atomically(opt.frame_stats, buf);
  }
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
  app.add_option("--screenshot", opt.screenshot,
                 "Render --frames frames, write the window as PNG, exit");
  app.add_option("--frames", opt.frames, "Frames to render before the screenshot (default 3)");
  app.add_option("--size", opt.size, "Window size WIDTHxHEIGHT (default 1280x800)");
  app.add_option("--set", opt.set,
                 "KEY=VALUE: set a gait or rule value as a slider would; repeatable");
  app.add_option("--export-trust", opt.export_trust,
                 "After --frames frames, export the trust table (format by extension)");
  app.add_option("--frame-stats", opt.frame_stats,
                 "After --frames frames, write frame-time statistics (JSON)");
  app.add_option("--drag", opt.drag,
                 "KEY=FROM:TO: move a value every frame, as a slider drag would");
  app.add_flag("--no-session", opt.no_session, "Neither restore nor save the last session");
  app.add_option("--replay", opt.replay, "Open the replay panel on this trajectory or g2o graph");
  app.add_option("--replay-stamps", opt.replay_stamps, "Vertex times of the graph");
  app.add_option("--replay-phase-log", opt.replay_phase_log, "Phase log of the replay");
  app.add_option("--replay-t0", opt.replay_t0, "Time of phase 0 (phase from the gait's rate)")
      ->each([&opt](const std::string&) { opt.replay_t0_set = true; });
  app.add_option("--replay-groundtruth", opt.replay_groundtruth, "Ground truth of the replay");
  app.add_option("--replay-trust", opt.replay_trust,
                 "Trust table file (default: the workbench's live rule)");
  app.add_option("--replay-layout", opt.replay_layout, "overlay (default) or side-by-side");
  app.add_option("--replay-color", opt.replay_color, "phase (default), trust or error");
  app.add_option("--replay-view", opt.replay_view, "top (default), front or 3d");
  app.add_flag("--replay-no-axes", opt.replay_no_axes, "Draw the poses without their axes");
  app.add_option("--replay-timeline", opt.replay_timeline,
                 "Fraction of the time span shown (0..1)");
  int code = 0;
  const int status = gaittrust::cli::run_with_exit_codes(app, "gaittrust-gui", [&] {
    app.parse(argc, argv);
    code = run(opt);
  });
  return status != 0 ? status : code;
}
