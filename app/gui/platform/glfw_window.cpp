// The window with GLFW: its callbacks, the ImGui GLFW and OpenGL 3 backends, the frame's clear,
// fill and draw.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <cmath>
#include <gaittrust/error.hpp>

#include "gui/key_event_log.hpp"
#include "gui/key_event_queue.hpp"
#include "gui/platform/gl_clear_fill.hpp"
#include "gui/platform/screenshot.hpp"
#include "gui/platform/window.hpp"

namespace gaittrust::gui::platform {

struct Window::State {
  GLFWwindow* window = nullptr;
  WindowEvents events;
  unsigned long events_seen = 0;
  KeyEventQueue keys;
  KeyEventLog key_log;  // for the probe
  long frames = 0;      // begun
  bool imgui_started = false;
  int framebuffer_w = 0, framebuffer_h = 0;  // of the last frame drawn
};

namespace {

Window::State& state_of(GLFWwindow* window) {
  return *static_cast<Window::State*>(glfwGetWindowUserPointer(window));
}

void on_close(GLFWwindow* window) {
  // Never lose work silently: the close button is a Quit action, which asks first when the gait
  // has unsaved changes.
  glfwSetWindowShouldClose(window, GLFW_FALSE);
  Window::State& state = state_of(window);
  if (state.events.close_requested) {
    state.events.close_requested();
  }
  // An input event like any other: the frames that follow show the question at once, not after
  // the next key or pointer move (the loop may be asleep in glfwWaitEvents).
  ++state.events_seen;
  glfwPostEmptyEvent();
}

// Files dropped on the window: one action, which tells each by its content.
void on_drop(GLFWwindow* window, int count, const char** paths) {
  Window::State& state = state_of(window);
  if (state.events.files_dropped) {
    state.events.files_dropped(std::vector<std::string>(paths, paths + count));
  }
  ++state.events_seen;  // as on_close: the frames after it show what the drop did
}

// Another monitor or a new desktop scale: the UI is rebuilt at the new scale (unless overridden).
void on_content_scale(GLFWwindow* window, float x_scale, float) {
  if (const auto& f = state_of(window).events.content_scale_changed) {
    f(x_scale);
  }
}

// Input events since start, counted by callbacks that ImGui's backend chains (they are set
// before it installs its own): a frame is drawn after each, and none while nothing happens.
void count(GLFWwindow* window) {
  ++state_of(window).events_seen;
}

void count_events(GLFWwindow* window) {
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int, int, int) { count(w); });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double) { count(w); });
  glfwSetKeyCallback(window, [](GLFWwindow* w, int, int, int, int) { count(w); });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int) { count(w); });
  glfwSetCursorEnterCallback(window, [](GLFWwindow* w, int) { count(w); });
  glfwSetWindowFocusCallback(window, [](GLFWwindow* w, int) { count(w); });
  // Not chained by ImGui 1.86 (it polls the cursor), so these stay ours.
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double, double) { count(w); });
  glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) { count(w); });
  glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) { count(w); });
}

// Quick key taps (gui/key_event_queue.hpp): set after ImGui's backend has installed its
// callbacks, these take its place, and its key and character callbacks are fed from the queue,
// one frame's events before each frame.
void queue_key_events(GLFWwindow* window) {
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
    Window::State& state = state_of(w);
    const KeyEvent e{KeyEvent::Kind::key, key, scancode, action, mods, 0};
    state.keys.push(e);
    state.key_log.received(e, state.frames, glfwGetTime());
    ++state.events_seen;
  });
  glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int c) {
    Window::State& state = state_of(w);
    const KeyEvent e{KeyEvent::Kind::character, 0, 0, 0, 0, c};
    state.keys.push(e);
    state.key_log.received(e, state.frames, glfwGetTime());
    ++state.events_seen;
  });
  // Logged too: ImGui forgets every key held when the window loses the focus.
  glfwSetWindowFocusCallback(window, [](GLFWwindow* w, int focused) {
    Window::State& state = state_of(w);
    state.key_log.focus(focused != 0, state.frames, glfwGetTime());
    ImGui_ImplGlfw_WindowFocusCallback(w, focused);
  });
}

void feed_key_events(Window::State& state) {
  ++state.frames;
  for (const KeyEvent& e : state.keys.take_frame()) {
    if (e.kind == KeyEvent::Kind::key) {
      ImGui_ImplGlfw_KeyCallback(state.window, e.key, e.scancode, e.action, e.mods);
    } else {
      ImGui_ImplGlfw_CharCallback(state.window, e.character);
    }
    state.key_log.fed(e, state.frames, glfwGetTime(), ImGui::GetIO().KeyCtrl);
  }
}

}  // namespace

Window::Window(const WindowSettings& settings, WindowEvents events)
    : state_(std::make_unique<State>()) {
  state_->events = std::move(events);
  if (!glfwInit()) {
    throw InputError(
        "gaittrust-gui", "",
        "expected a display (no X server?); `gaittrust render` writes figures without one");
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 0);
  glfwWindowHint(GLFW_SAMPLES, 0);  // MSAA costs ~15 ms a frame on llvmpipe
  GLFWwindow* window =
      glfwCreateWindow(settings.width, settings.height, settings.title.c_str(), nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw InputError("gaittrust-gui", "",
                     "expected an OpenGL 3.0 context; the window could not be created");
  }
  state_->window = window;
  glfwSetWindowUserPointer(window, state_.get());
  glfwMakeContextCurrent(window);
  glfwSwapInterval(settings.vsync ? 1 : 0);
  glfwSetWindowCloseCallback(window, on_close);
  count_events(window);
  glfwSetDropCallback(window, on_drop);
  glfwSetWindowContentScaleCallback(window, on_content_scale);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
}

Window::~Window() {
  if (state_->imgui_started) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
  }
  ImGui::DestroyContext();
  glfwDestroyWindow(state_->window);
  glfwTerminate();
}

float Window::content_scale() const {
  float x_scale = 1.0f, y_scale = 1.0f;
  glfwGetWindowContentScale(state_->window, &x_scale, &y_scale);
  return x_scale > 0.0f ? x_scale : 1.0f;
}

void Window::start_imgui() {
  ImGui_ImplGlfw_InitForOpenGL(state_->window, true);
  queue_key_events(state_->window);
  ImGui_ImplOpenGL3_Init("#version 130");
  install_gl_clear_fill();
  state_->imgui_started = true;
}

void Window::rebuild_font_texture() {
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
}

unsigned long Window::event_count() const {
  return state_->events_seen;
}

std::string Window::key_log_text() const {
  return state_->key_log.text();
}

bool Window::keys_queued() const {
  return !state_->keys.empty();
}

void Window::poll_events() {
  glfwPollEvents();
}

void Window::wait_events(double timeout_s) {
  if (std::isinf(timeout_s)) {
    glfwWaitEvents();
  } else {
    glfwWaitEventsTimeout(timeout_s);
  }
}

void Window::begin_frame() {
  ImGui_ImplOpenGL3_NewFrame();
  feed_key_events(*state_);
  ImGui_ImplGlfw_NewFrame();
}

void Window::clear(ImVec4 background) {
  glfwGetFramebufferSize(state_->window, &state_->framebuffer_w, &state_->framebuffer_h);
  glViewport(0, 0, state_->framebuffer_w, state_->framebuffer_h);
  glClearColor(background.x, background.y, background.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void Window::draw(const ImDrawData& data) {
  gl_clear_fill_before_render(data, state_->framebuffer_h);
  ImGui_ImplOpenGL3_RenderDrawData(const_cast<ImDrawData*>(&data));
  gl_clear_fill_after_render();
}

void Window::finish_drawing() {
  glFinish();
}

void Window::write_screenshot(const std::string& path) const {
  write_framebuffer_png(path, state_->framebuffer_w, state_->framebuffer_h);
}

void Window::swap_buffers() {
  glfwSwapBuffers(state_->window);
}

void Window::drop_files(const std::vector<std::string>& paths) {
  std::vector<const char*> c_paths;
  for (const auto& p : paths) {
    c_paths.push_back(p.c_str());
  }
  on_drop(state_->window, static_cast<int>(c_paths.size()), c_paths.data());
}

}  // namespace gaittrust::gui::platform
