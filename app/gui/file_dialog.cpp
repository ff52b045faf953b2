#include "gui/file_dialog.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>
#include <utility>

extern char** environ;

namespace gaittrust::gui {

const char* purpose_title(FilePurpose p) {
  switch (p) {
    case FilePurpose::open:
      return "Open a gait file or a session";
    case FilePurpose::save_as:
      return "Save the gait as";
    case FilePurpose::export_trust:
      return "Export the trust table (.json, .csv, .yaml, .hpp)";
    case FilePurpose::export_figure:
      return "Export the figure (PNG)";
    case FilePurpose::export_curve_csv:
      return "Export the deviation curve (CSV)";
    case FilePurpose::load_overlay:
      return "Overlay a trust table";
    case FilePurpose::load_recorded_curve:
      return "Overlay a recorded curve (CSV of gaittrust curve --recording)";
    case FilePurpose::open_replay:
      return "Open a trajectory (TUM, KITTI) or a g2o graph";
    case FilePurpose::open_replay_folder:
      return "Open a simulation folder";
    case FilePurpose::export_plot_png:
      return "Export the plot's visible range (PNG)";
    case FilePurpose::export_plot_csv:
      return "Export the plot's visible range (curve CSV)";
    case FilePurpose::open_robot:
      return "Open a robot (URDF)";
    case FilePurpose::open_joint_log:
      return "Open a joint log (CSV: joint angles in rad and a time column)";
  }
  return "Choose a file";
}

bool purpose_writes(FilePurpose p) {
  return p == FilePurpose::save_as || p == FilePurpose::export_trust ||
         p == FilePurpose::export_figure || p == FilePurpose::export_curve_csv ||
         p == FilePurpose::export_plot_png || p == FilePurpose::export_plot_csv;
}

bool purpose_wants_folder(FilePurpose p) {
  return p == FilePurpose::open_replay_folder;
}

const char* chooser_name(Chooser c) {
  switch (c) {
    case Chooser::zenity:
      return "zenity";
    case Chooser::kdialog:
      return "kdialog";
    case Chooser::portal:
      return "desktop portal";
    case Chooser::typed:
      break;
  }
  return "typed path";
}

namespace {

bool on_path(const char* program) {
  const char* path = std::getenv("PATH");
  if (!path) {
    return false;
  }
  std::string dirs(path);
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string file = dir + "/" + program;
    if (::access(file.c_str(), X_OK) == 0 && !std::filesystem::is_directory(file)) {
      return true;
    }
    start = end + 1;
  }
  return false;
}

}  // namespace

Chooser detect_chooser() {
  if (const char* forced = std::getenv("GAITTRUST_FILE_CHOOSER"); forced && *forced) {
    const std::string f(forced);
    if (f == "zenity") return Chooser::zenity;
    if (f == "kdialog") return Chooser::kdialog;
    if (f == "portal") return Chooser::portal;
    return Chooser::typed;
  }
  if (!session_bus_address().empty()) return Chooser::portal;
  return detect_program_chooser();
}

Chooser detect_program_chooser() {
  if (on_path("zenity")) return Chooser::zenity;
  if (on_path("kdialog")) return Chooser::kdialog;
  return Chooser::typed;
}

std::vector<std::string> chooser_command(Chooser c, FilePurpose p, const std::string& initial) {
  const std::string title = purpose_title(p);
  if (c == Chooser::zenity) {
    std::vector<std::string> argv{"zenity", "--file-selection", "--title=" + title};
    if (purpose_wants_folder(p)) {
      argv.push_back("--directory");
    }
    if (purpose_writes(p)) {
      argv.push_back("--save");
      argv.push_back("--confirm-overwrite");
    }
    if (!initial.empty()) {
      argv.push_back("--filename=" + initial);
    }
    return argv;
  }
  if (c == Chooser::kdialog) {
    const char* what = purpose_wants_folder(p) ? "--getexistingdirectory"
                       : purpose_writes(p)     ? "--getsavefilename"
                                               : "--getopenfilename";
    return {"kdialog", "--title", title, what, initial.empty() ? "." : initial};
  }
  return {};
}

// A desktop chooser running as a child process: a thread reads its standard output (the chosen
// path) and waits for its exit, so the frame loop never blocks on it. The child leads a process
// group of its own: a withdrawn question ends the whole group (a wrapper script's own children
// too, which would otherwise hold the pipe open and keep the reader, and the workbench waiting
// for it, blocked).
struct FileDialog::Child {
  pid_t pid = -1;
  std::thread reader;
  std::atomic<bool> done{false};
  std::atomic<bool> cancelled{false};
  std::mutex mutex;
  std::string output;
  int status = -1;

  bool start(const std::vector<std::string>& argv) {
    int fds[2];
    if (::pipe(fds) != 0) {
      return false;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&actions, fds[0]);
    posix_spawn_file_actions_addclose(&actions, fds[1]);
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
    std::vector<char*> args;
    for (const auto& a : argv) {
      args.push_back(const_cast<char*>(a.c_str()));
    }
    args.push_back(nullptr);
    const int rc = ::posix_spawnp(&pid, args[0], &actions, &attr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    ::close(fds[1]);
    if (rc != 0) {
      ::close(fds[0]);
      pid = -1;
      return false;
    }
    reader = std::thread([this, fd = fds[0]] {
      std::string text;
      char buf[4096];
      int st = 0;
      bool exited = false;  // reaped here: the chooser ended while its children kept the pipe
      // Reads what is there now (waiting up to `wait_ms` for it); false at the end of the pipe.
      auto read_some = [&](int wait_ms) {
        pollfd p{fd, POLLIN, 0};
        const int ready = ::poll(&p, 1, wait_ms);
        if (ready < 0) {
          return errno == EINTR;
        }
        if (ready == 0) {
          return true;
        }
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) {
          text.append(buf, static_cast<std::size_t>(n));
          return true;
        }
        return n < 0 && errno == EINTR;
      };
      while (!cancelled) {
        if (!read_some(100)) {  // wakes every 100 ms to see a withdrawal or the chooser's end
          break;
        }
        if (::waitpid(pid, &st, WNOHANG) == pid) {
          exited = true;
          pollfd p{fd, POLLIN, 0};
          while (::poll(&p, 1, 0) > 0 && read_some(0) && (p.revents & POLLIN)) {
          }
          ::kill(-pid, SIGTERM);  // what it left behind
          break;
        }
      }
      ::close(fd);
      if (cancelled && !exited) {
        end_group(st);
      } else if (!exited) {
        while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
        }
      }
      std::lock_guard<std::mutex> lock(mutex);
      output = std::move(text);
      status = st;
      done = true;
    });
    return true;
  }

  // SIGTERM to the group, SIGKILL half a second later if the chooser has not gone; then reaped.
  void end_group(int& st) const {
    ::kill(-pid, SIGTERM);
    for (int i = 0; i < 50; ++i) {
      if (::waitpid(pid, &st, WNOHANG) == pid) {
        ::kill(-pid, SIGKILL);  // whatever of the group is left
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::kill(-pid, SIGKILL);
    while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
    }
  }

  ~Child() {
    if (reader.joinable()) {
      cancelled = true;
      reader.join();
    }
  }
};

namespace {

// The portal starts in the folder of `initial` and, when saving, proposes its file name.
PortalQuestion portal_question(FilePurpose p, const std::string& initial) {
  PortalQuestion q;
  q.title = purpose_title(p);
  q.save = purpose_writes(p);
  q.folder = purpose_wants_folder(p);
  std::filesystem::path path(initial);
  if (q.save) {
    q.current_name = path.filename().string();
    path = path.parent_path();
  } else if (!path.has_filename()) {
    path = path.parent_path();  // "/data/" -> "/data"
  }
  q.current_folder = path.string();
  return q;
}

}  // namespace

FileDialog::FileDialog() = default;
FileDialog::~FileDialog() = default;

bool FileDialog::asking() const {
  return purpose_.has_value();
}
std::optional<FilePurpose> FileDialog::purpose() const {
  return purpose_;
}

void FileDialog::ask(FilePurpose p, const std::string& initial_path) {
  child_.reset();
  portal_.reset();
  purpose_ = p;
  typed_path = initial_path;
  initial_path_ = initial_path;
  typed_ = false;
  fallback_reason_.clear();
  if (!chooser) {
    chooser = detect_chooser();
  }
  start(*chooser);
}

void FileDialog::start(Chooser c) {
  running_ = c;
  if (c == Chooser::typed) {
    typed_ = true;
    focus_field_ = true;
    return;
  }
  if (c == Chooser::portal) {
    portal_ = std::make_unique<PortalRequest>(portal_question(*purpose_, initial_path_));
    return;
  }
  child_ = std::make_unique<Child>();
  if (!child_->start(chooser_command(c, *purpose_, initial_path_))) {
    fall_back(std::string(chooser_name(c)) + " could not be started");
  }
}

void FileDialog::fall_back(const std::string& why) {
  child_.reset();
  portal_.reset();
  typed_ = true;
  focus_field_ = true;
  fallback_reason_ = why;
}

std::optional<FileChoice> FileDialog::frame() {
  if (!purpose_) {
    return std::nullopt;
  }
  if (portal_) {
    const PortalAnswer a = portal_->answer();
    switch (a.kind) {
      case PortalAnswer::Kind::waiting:
        return std::nullopt;
      case PortalAnswer::Kind::chosen:
        portal_.reset();
        return FileChoice{*std::exchange(purpose_, std::nullopt), a.path};
      case PortalAnswer::Kind::cancelled:
        portal_.reset();
        purpose_.reset();
        return std::nullopt;
      case PortalAnswer::Kind::unavailable:
        // No portal in this session: zenity, kdialog or the typed path from now on.
        chooser = detect_program_chooser();
        [[fallthrough]];
      case PortalAnswer::Kind::failed:
        portal_.reset();
        fallback_reason_ = a.reason;
        start(a.kind == PortalAnswer::Kind::failed ? detect_program_chooser() : *chooser);
        break;
    }
  }
  if (child_) {
    if (!child_->done) {
      return std::nullopt;
    }
    std::string out;
    int st = 0;
    {
      std::lock_guard<std::mutex> lock(child_->mutex);
      out = child_->output;
      st = child_->status;
    }
    const int code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) {
      out.pop_back();
    }
    if (code == 0 && !out.empty()) {
      child_.reset();
      const FilePurpose p = *std::exchange(purpose_, std::nullopt);
      return FileChoice{p, out};
    }
    if (code == 1) {  // zenity and kdialog: cancelled
      child_.reset();
      purpose_.reset();
      return std::nullopt;
    }
    // Not there after all (exec failed: 127), no display, a crash: the typed path takes over.
    fall_back(std::string(chooser_name(running_)) + " failed (exit " + std::to_string(code) + ")");
  }
  return typed_frame();
}

std::optional<FileChoice> FileDialog::typed_frame() {
  const char* id = "Choose a file###file_dialog";
  if (!ImGui::IsPopupOpen(id)) {
    ImGui::OpenPopup(id);
  }
  std::optional<FileChoice> chosen;
  const ImVec2 centre(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.4f);
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(id, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    return chosen;
  }
  ImGui::TextUnformatted(purpose_title(*purpose_));
  if (!fallback_reason_.empty()) {
    ImGui::TextDisabled("%s; type the path instead.", fallback_reason_.c_str());
  }
  if (focus_field_) {
    ImGui::SetKeyboardFocusHere();
    focus_field_ = false;
  }
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 36.0f);
  const bool enter = ImGui::InputTextWithHint(
      "##path", purpose_wants_folder(*purpose_) ? "folder path" : "file path", &typed_path,
      ImGuiInputTextFlags_EnterReturnsTrue);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Relative paths are relative to the folder the workbench was started in");
  }
  const bool ok = ImGui::Button(purpose_writes(*purpose_) ? "Save" : "Open") || enter;
  ImGui::SameLine();
  const bool cancel =
      ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
  if ((ok && !typed_path.empty()) || cancel) {
    if (ok && !cancel) {
      chosen = FileChoice{*purpose_, typed_path};
    }
    purpose_.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return chosen;
}

}  // namespace gaittrust::gui
