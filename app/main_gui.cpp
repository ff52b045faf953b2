// gaittrust-gui: the workbench window (GLFW + OpenGL 3 + Dear ImGui). The workbench's logic lives
// in gui/ (workbench.cpp and one file per panel), the scripted runs in gui/scripted_run.cpp; this
// file owns the window, the frame loop and the session's place.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <gaittrust/error.hpp>
#include <gaittrust/io/session_file.hpp>
#include <gaittrust/render/figure.hpp>

#include "cli/common.hpp"
#include "gui/screenshot.hpp"
#include "gui/scripted_run.hpp"
#include "gui/session.hpp"
#include "gui/workbench.hpp"

namespace {

struct Options {
  std::string file;
  std::string size = "1280x800";
  bool no_session = false;
  gaittrust::gui::ScriptOptions script;
};

gaittrust::gui::Workbench* g_workbench = nullptr;

void on_close(GLFWwindow* window) {
  // Never lose work silently: the close button is a Quit action, which asks first when the gait
  // has unsaved changes.
  glfwSetWindowShouldClose(window, GLFW_FALSE);
  if (g_workbench) {
    g_workbench->request_quit();
  }
}

bool is_session_file(const std::string& path) {
  const std::string tail = ".session.json";
  return path.size() > tail.size() &&
         path.compare(path.size() - tail.size(), tail.size(), tail) == 0;
}

int run(const Options& opt) {
  using namespace gaittrust;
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
    if (is_session_file(opt.file)) {
      gui::apply_session(io::read_session_file(opt.file), opt.file, wb);
    } else {
      wb.open_now(opt.file);
    }
  } else {
    gui::restore_session(session_path, wb);
  }
  gui::ScriptedRun script(opt.script, wb);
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

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  // The window layout persists in the user's config directory; scripted runs use the defaults.
  static std::string ini;
  ini = (use_session && !config.empty()) ? config + "/imgui.ini" : "";
  io.IniFilename = ini.empty() ? nullptr : ini.c_str();
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 3.0f;
  if (render::load_ui_font(io, 16.0f).empty()) {
    wb.status = "DejaVu Sans not found (fonts-dejavu-core); using the built-in font";
  }
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 130");

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = start;
  auto ms_since = [](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
  };
  int fb_w = 0, fb_h = 0;
  while (!wb.quit_confirmed()) {
    glfwPollEvents();
    const auto t0 = Clock::now();
    const double now_s = std::chrono::duration<double>(t0 - start).count();
    const double dt = std::chrono::duration<double>(t0 - last).count();
    last = t0;
    script.before_frame(now_s);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    wb.frame(now_s, scripted ? 1.0 / 60.0 : dt);
    ImGui::Render();
    const double cpu_ms = ms_since(t0);
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    glViewport(0, 0, fb_w, fb_h);
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (!opt.script.frame_stats.empty()) {
      glFinish();
    }
    wb.last_frame_ms = ms_since(t0);
    if (script.after_frame(wb.last_frame_ms, cpu_ms, [&](const std::string& path) {
          gui::write_framebuffer_png(path, fb_w, fb_h);
        })) {
      break;
    }
    glfwSwapBuffers(window);
    autosave.after_frame(wb, now_s);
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
  gaittrust::gui::add_script_options(app, opt.script);
  int code = 0;
  const int status = gaittrust::cli::run_with_exit_codes(app, "gaittrust-gui", [&] {
    app.parse(argc, argv);
    code = run(opt);
  });
  return status != 0 ? status : code;
}
