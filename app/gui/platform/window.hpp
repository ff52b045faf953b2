#pragma once
// The workbench's window: a desktop window with an OpenGL 3 context, its events, and the Dear
// ImGui backends that feed it and draw into it. The one place that names the window toolkit
// (GLFW, in glfw_window.cpp): the frame loop and the panels see only this class and ImGui.
#include <imgui.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace gaittrust::gui::platform {

struct WindowSettings {
  int width = 1280, height = 800;
  std::string title;
  bool vsync = true;  // off for scripted runs: frames as fast as they are drawn
};

// What the window tells its owner, from inside event polling or waiting.
struct WindowEvents {
  std::function<void()> close_requested;  // the close button: the window stays open
  std::function<void(std::vector<std::string>)> files_dropped;
  std::function<void(float)> content_scale_changed;  // another monitor or desktop scale (x)
};

class Window {
 public:
  // Opens the window and creates the ImGui context (InputError without a display or without an
  // OpenGL 3.0 context).
  Window(const WindowSettings& settings, WindowEvents events);
  // Shuts the ImGui backends down, destroys the ImGui context, then the window.
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // The desktop's scale for this window (1 when it does not say).
  float content_scale() const;
  // The ImGui backends, once the context's style and fonts are set.
  void start_imgui();
  // Rebuilds the font atlas texture after the fonts changed.
  void rebuild_font_texture();

  // Input events (keys, pointer, focus, resize, drops, ...) since the window opened: a frame is
  // drawn after each.
  unsigned long event_count() const;
  // Key and character events not yet handed to ImGui (a quick tap is split over two frames).
  bool keys_queued() const;
  // The last key and focus events received and fed to ImGui (gui/key_event_log.hpp), for --probe.
  std::string key_log_text() const;
  void poll_events();
  // Sleeps until an event, or at most timeout_s (infinite: until an event).
  void wait_events(double timeout_s);

  // Before ImGui::NewFrame: the backends' frame (this frame's queued keys, display size, time).
  void begin_frame();
  // The framebuffer cleared to the background colour, then the frame ImGui rendered drawn.
  void clear(ImVec4 background);
  void draw(const ImDrawData& data);
  // Waits until the GPU has drawn (frame timing only).
  void finish_drawing();
  // The frame just drawn, as a PNG (atomically).
  void write_screenshot(const std::string& path) const;
  void swap_buffers();

  // Raises files_dropped exactly as a drop from the desktop does (tests drive the window so).
  void drop_files(const std::vector<std::string>& paths);

  struct State;

 private:
  std::unique_ptr<State> state_;
};

}  // namespace gaittrust::gui::platform
