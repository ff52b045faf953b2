#include "gui/portal_chooser.hpp"

#include <gio/gio.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

namespace gaittrust::gui {

namespace {

constexpr const char* kPortal = "org.freedesktop.portal.Desktop";
constexpr const char* kPortalPath = "/org/freedesktop/portal/desktop";
// Connecting, finding the portal and getting its Request object: longer than this and another
// chooser asks (a D-Bus activated portal starts in well under it). The user's own time in the
// chooser is not limited: the chooser is modal, as zenity's window is.
constexpr auto kSetupTimeout = std::chrono::seconds(15);
constexpr int kCallTimeoutMs = 10000;
constexpr int kCloseTimeoutMs = 1000;

std::string message_of(GError* err) {
  std::string m = err ? err->message : "unknown error";
  g_clear_error(&err);
  return m;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The Request object the portal will create for this connection and token (portal spec), so the
// Response signal is subscribed to before the call and cannot be missed.
std::string request_path(GDBusConnection* c, const std::string& token) {
  std::string sender = g_dbus_connection_get_unique_name(c);
  if (!sender.empty() && sender[0] == ':') sender.erase(0, 1);
  for (char& ch : sender) {
    if (ch == '.') ch = '_';
  }
  return "/org/freedesktop/portal/desktop/request/" + sender + "/" + token;
}

// Whether the portal's name has an owner now (no activation).
bool portal_has_owner(GDBusConnection* c) {
  GVariant* r = g_dbus_connection_call_sync(
      c, "org.freedesktop.DBus", "/org/freedesktop/DBus", "org.freedesktop.DBus", "NameHasOwner",
      g_variant_new("(s)", kPortal), G_VARIANT_TYPE("(b)"), G_DBUS_CALL_FLAGS_NONE, kCallTimeoutMs,
      nullptr, nullptr);
  gboolean owned = FALSE;
  if (r) {
    g_variant_get(r, "(b)", &owned);
    g_variant_unref(r);
  }
  return owned;
}

bool portal_on_bus(GDBusConnection* c, GCancellable* cancel, std::string& why) {
  GError* err = nullptr;
  GVariant* r = g_dbus_connection_call_sync(c, "org.freedesktop.DBus", "/org/freedesktop/DBus",
                                            "org.freedesktop.DBus", "NameHasOwner",
                                            g_variant_new("(s)", kPortal), G_VARIANT_TYPE("(b)"),
                                            G_DBUS_CALL_FLAGS_NONE, kCallTimeoutMs, cancel, &err);
  if (!r) {
    why = "the session bus did not answer: " + message_of(err);
    return false;
  }
  gboolean owned = FALSE;
  g_variant_get(r, "(b)", &owned);
  g_variant_unref(r);
  if (owned) return true;
  // Not running yet but started on the first call (D-Bus activation).
  r = g_dbus_connection_call_sync(c, "org.freedesktop.DBus", "/org/freedesktop/DBus",
                                  "org.freedesktop.DBus", "ListActivatableNames", nullptr,
                                  G_VARIANT_TYPE("(as)"), G_DBUS_CALL_FLAGS_NONE, kCallTimeoutMs,
                                  cancel, &err);
  bool activatable = false;
  if (r) {
    GVariantIter* names = nullptr;
    const gchar* name = nullptr;
    g_variant_get(r, "(as)", &names);
    while (g_variant_iter_loop(names, "&s", &name)) {
      activatable = activatable || std::string_view(name) == kPortal;
    }
    g_variant_iter_free(names);
    g_variant_unref(r);
  } else {
    g_clear_error(&err);
  }
  if (!activatable) why = "no XDG desktop portal on the session bus";
  return activatable;
}

GVariant* file_chooser_arguments(const PortalQuestion& q, const std::string& token) {
  GVariantBuilder opts;
  g_variant_builder_init(&opts, G_VARIANT_TYPE("a{sv}"));
  g_variant_builder_add(&opts, "{sv}", "handle_token", g_variant_new_string(token.c_str()));
  g_variant_builder_add(&opts, "{sv}", "modal", g_variant_new_boolean(TRUE));
  if (q.folder) {
    g_variant_builder_add(&opts, "{sv}", "directory", g_variant_new_boolean(TRUE));
  }
  if (!q.current_folder.empty()) {  // "ay", NUL-terminated (the portal's convention for paths)
    g_variant_builder_add(&opts, "{sv}", "current_folder",
                          g_variant_new_bytestring(q.current_folder.c_str()));
  }
  if (q.save && !q.current_name.empty()) {
    g_variant_builder_add(&opts, "{sv}", "current_name",
                          g_variant_new_string(q.current_name.c_str()));
  }
  return g_variant_new("(ssa{sv})", "", q.title.c_str(), &opts);
}

PortalAnswer answer_of_response(GVariant* params) {
  guint32 code = 2;
  GVariant* results = nullptr;
  g_variant_get(params, "(u@a{sv})", &code, &results);
  PortalAnswer a;
  if (code == 1) {
    a.kind = PortalAnswer::Kind::cancelled;
  } else if (code != 0) {
    a.kind = PortalAnswer::Kind::failed;
    a.reason = "the portal's chooser ended with response " + std::to_string(code);
  } else {
    const gchar** uris = nullptr;
    std::string uri;
    if (g_variant_lookup(results, "uris", "^a&s", &uris) && uris && uris[0]) {
      uri = uris[0];
    }
    g_free(uris);
    a.path = path_of_file_uri(uri);
    a.kind = a.path.empty() ? PortalAnswer::Kind::failed : PortalAnswer::Kind::chosen;
    if (a.path.empty()) {
      a.reason = uri.empty() ? "the portal answered without a file"
                             : "the portal answered with " + uri + ", not a local file";
    }
  }
  if (results) g_variant_unref(results);
  return a;
}

}  // namespace

std::string session_bus_address() {
  if (const char* a = std::getenv("DBUS_SESSION_BUS_ADDRESS"); a && *a) {
    return a;
  }
  if (const char* run = std::getenv("XDG_RUNTIME_DIR"); run && *run) {
    std::error_code ec;
    const auto bus = std::filesystem::path(run) / "bus";
    if (std::filesystem::is_socket(bus, ec)) {
      return "unix:path=" + bus.string();
    }
  }
  return "";
}

std::string path_of_file_uri(std::string_view uri) {
  constexpr std::string_view scheme = "file://";
  if (uri.substr(0, scheme.size()) != scheme) return "";
  uri.remove_prefix(scheme.size());
  if (uri.substr(0, 9) == "localhost") uri.remove_prefix(9);
  if (uri.empty() || uri[0] != '/') return "";  // another host: not a local file
  std::string path;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') {
      path += uri[i];
      continue;
    }
    const int hi = i + 2 < uri.size() ? hex_digit(uri[i + 1]) : -1;
    const int lo = hi >= 0 ? hex_digit(uri[i + 2]) : -1;
    if (lo < 0 || (hi == 0 && lo == 0)) return "";
    path += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return path;
}

struct PortalRequest::State {
  PortalQuestion question;
  GCancellable* cancel = g_cancellable_new();
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::atomic<bool> asked{false};  // the portal created the Request: the user's turn
  mutable std::mutex mutex;
  PortalAnswer answer;  // under mutex
  std::thread thread;
  // On the thread only:
  GMainLoop* loop = nullptr;
  std::optional<PortalAnswer> response;

  ~State() { g_object_unref(cancel); }

  void finish(PortalAnswer a) {
    std::lock_guard<std::mutex> lock(mutex);
    answer = std::move(a);
  }

  static void on_response(GDBusConnection*, const gchar*, const gchar*, const gchar*, const gchar*,
                          GVariant* params, gpointer self) {
    auto* s = static_cast<State*>(self);
    s->response = answer_of_response(params);
    g_main_loop_quit(s->loop);
  }
  static void on_owner_changed(GDBusConnection*, const gchar*, const gchar*, const gchar*,
                               const gchar*, GVariant* params, gpointer self) {
    const gchar *name = nullptr, *old_owner = nullptr, *new_owner = nullptr;
    g_variant_get(params, "(&s&s&s)", &name, &old_owner, &new_owner);
    auto* s = static_cast<State*>(self);
    if (std::string_view(name) == kPortal && *new_owner == '\0' && !s->response) {
      // The portal left the bus: no answer will come.
      s->response = PortalAnswer{PortalAnswer::Kind::failed, "", "the portal left the bus"};
      g_main_loop_quit(s->loop);
    }
  }
  static gboolean on_cancelled(GCancellable*, gpointer self) {
    g_main_loop_quit(static_cast<State*>(self)->loop);
    return G_SOURCE_REMOVE;
  }

  PortalAnswer ask(GMainContext* ctx) {
    const std::string address = session_bus_address();
    if (address.empty()) {
      return {PortalAnswer::Kind::unavailable, "", "no session bus"};
    }
    GError* err = nullptr;
    GDBusConnection* c = g_dbus_connection_new_for_address_sync(
        address.c_str(),
        static_cast<GDBusConnectionFlags>(G_DBUS_CONNECTION_FLAGS_AUTHENTICATION_CLIENT |
                                          G_DBUS_CONNECTION_FLAGS_MESSAGE_BUS_CONNECTION),
        nullptr, cancel, &err);
    if (!c) {
      return {PortalAnswer::Kind::unavailable, "", "no session bus (" + message_of(err) + ")"};
    }
    g_dbus_connection_set_exit_on_close(c, FALSE);
    PortalAnswer a = ask_on(c, ctx);
    g_dbus_connection_close_sync(c, nullptr, nullptr);
    g_object_unref(c);
    return a;
  }

  PortalAnswer ask_on(GDBusConnection* c, GMainContext* ctx) {
    std::string why;
    if (!portal_on_bus(c, cancel, why)) {
      return {PortalAnswer::Kind::unavailable, "", why};
    }
    static std::atomic<unsigned> counter{0};
    const std::string token =
        "gaittrust" + std::to_string(::getpid()) + "_" + std::to_string(++counter);
    std::string handle = request_path(c, token);
    // The sender is not matched: the path holds this connection's own name and token.
    auto subscribe = [&](const std::string& path) {
      return g_dbus_connection_signal_subscribe(
          c, nullptr, "org.freedesktop.portal.Request", "Response", path.c_str(), nullptr,
          G_DBUS_SIGNAL_FLAGS_NONE, &State::on_response, this, nullptr);
    };
    guint response_sub = subscribe(handle);
    const guint owner_sub = g_dbus_connection_signal_subscribe(
        c, "org.freedesktop.DBus", "org.freedesktop.DBus", "NameOwnerChanged",
        "/org/freedesktop/DBus", kPortal, G_DBUS_SIGNAL_FLAGS_NONE, &State::on_owner_changed, this,
        nullptr);
    GError* err = nullptr;
    GVariant* r = g_dbus_connection_call_sync(
        c, kPortal, kPortalPath, "org.freedesktop.portal.FileChooser",
        question.save ? "SaveFile" : "OpenFile", file_chooser_arguments(question, token),
        G_VARIANT_TYPE("(o)"), G_DBUS_CALL_FLAGS_NONE, kCallTimeoutMs, cancel, &err);
    PortalAnswer a;
    if (!r) {
      // A portal that leaves the bus while the call is on its way fails the call (NoReply): the
      // same event as leaving after it, so the same reason.
      const std::string why = message_of(err);
      a = {PortalAnswer::Kind::failed, "",
           portal_has_owner(c) ? "the portal's file chooser failed: " + why
                               : "the portal left the bus"};
    } else {
      const gchar* got = nullptr;
      g_variant_get(r, "(&o)", &got);
      if (handle != got) {  // a portal older than handle_token: its own path
        g_dbus_connection_signal_unsubscribe(c, response_sub);
        handle = got;
        response_sub = subscribe(handle);
      }
      g_variant_unref(r);
      asked = true;
      GSource* cancelled = g_cancellable_source_new(cancel);
      // A cancellable source calls back with the cancellable first (GCancellableSourceFunc).
      g_source_set_callback(cancelled, G_SOURCE_FUNC(&State::on_cancelled), this, nullptr);
      g_source_attach(cancelled, ctx);
      loop = g_main_loop_new(ctx, FALSE);
      if (!g_cancellable_is_cancelled(cancel) && !response) {
        g_main_loop_run(loop);
      }
      g_source_destroy(cancelled);
      g_source_unref(cancelled);
      g_main_loop_unref(loop);
      loop = nullptr;
      if (response) {
        a = *response;
      } else {
        // Withdrawn (a new question, the workbench closing): the portal closes its window.
        GVariant* closed = g_dbus_connection_call_sync(
            c, kPortal, handle.c_str(), "org.freedesktop.portal.Request", "Close", nullptr, nullptr,
            G_DBUS_CALL_FLAGS_NONE, kCloseTimeoutMs, nullptr, nullptr);
        if (closed) g_variant_unref(closed);
        a = {PortalAnswer::Kind::cancelled, "", ""};
      }
    }
    g_dbus_connection_signal_unsubscribe(c, response_sub);
    g_dbus_connection_signal_unsubscribe(c, owner_sub);
    return a;
  }
};

PortalRequest::PortalRequest(PortalQuestion q) : state_(std::make_shared<State>()) {
  state_->question = std::move(q);
  state_->thread = std::thread([s = state_.get()] {
    GMainContext* ctx = g_main_context_new();
    g_main_context_push_thread_default(ctx);
    PortalAnswer a = s->ask(ctx);
    g_main_context_pop_thread_default(ctx);
    g_main_context_unref(ctx);
    s->finish(std::move(a));
  });
}

PortalRequest::~PortalRequest() {
  g_cancellable_cancel(state_->cancel);
  state_->thread.join();
}

PortalAnswer PortalRequest::answer() const {
  {
    std::lock_guard<std::mutex> lock(state_->mutex);
    if (state_->answer.kind != PortalAnswer::Kind::waiting) {
      return state_->answer;
    }
  }
  if (!state_->asked && std::chrono::steady_clock::now() - state_->started > kSetupTimeout) {
    return {PortalAnswer::Kind::failed, "",
            "the portal did not answer within " + std::to_string(kSetupTimeout.count()) + " s"};
  }
  return {};
}

}  // namespace gaittrust::gui
