// A stand-in for the XDG desktop portal on a private session bus (GIO's GDBus): it owns
// org.freedesktop.portal.Desktop, answers FileChooser.OpenFile and SaveFile with a Request object
// and then that Request's Response signal, and records what it was asked.
//   fake_portal RECORD (uri URI | cancel | error | silent | vanish)
// RECORD gets one line a call: "METHOD title=T handle_token=H current_folder=F current_name=N
// directory=0|1"; "ready" is printed on stdout once the name is owned.
#include <gio/gio.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace {

constexpr const char* kIntrospection = R"(<node>
  <interface name="org.freedesktop.portal.FileChooser">
    <method name="OpenFile">
      <arg type="s" name="parent_window" direction="in"/>
      <arg type="s" name="title" direction="in"/>
      <arg type="a{sv}" name="options" direction="in"/>
      <arg type="o" name="handle" direction="out"/>
    </method>
    <method name="SaveFile">
      <arg type="s" name="parent_window" direction="in"/>
      <arg type="s" name="title" direction="in"/>
      <arg type="a{sv}" name="options" direction="in"/>
      <arg type="o" name="handle" direction="out"/>
    </method>
  </interface>
</node>)";

std::string record_path, mode, uri;

struct Pending {
  GDBusConnection* connection;
  std::string handle;
};

std::string option_string(GVariant* options, const char* key) {
  const gchar* s = nullptr;
  return g_variant_lookup(options, key, "&s", &s) ? s : "";
}

gboolean respond(gpointer data) {
  auto* p = static_cast<Pending*>(data);
  GVariantBuilder results;
  g_variant_builder_init(&results, G_VARIANT_TYPE("a{sv}"));
  guint32 code = mode == "cancel" ? 1 : mode == "error" ? 2 : 0;
  if (code == 0) {
    const gchar* uris[] = {uri.c_str(), nullptr};
    g_variant_builder_add(&results, "{sv}", "uris", g_variant_new_strv(uris, 1));
  }
  g_dbus_connection_emit_signal(p->connection, nullptr, p->handle.c_str(),
                                "org.freedesktop.portal.Request", "Response",
                                g_variant_new("(ua{sv})", code, &results), nullptr);
  g_dbus_connection_flush_sync(p->connection, nullptr, nullptr);
  delete p;
  return G_SOURCE_REMOVE;
}

void on_call(GDBusConnection* connection, const gchar* sender, const gchar*, const gchar*,
             const gchar* method, GVariant* params, GDBusMethodInvocation* invocation, gpointer) {
  const gchar *parent = nullptr, *title = nullptr;
  GVariant* options = nullptr;
  g_variant_get(params, "(&s&s@a{sv})", &parent, &title, &options);
  const std::string token = option_string(options, "handle_token");
  std::string folder;
  if (GVariant* f = g_variant_lookup_value(options, "current_folder", G_VARIANT_TYPE("ay"))) {
    folder = g_variant_get_bytestring(f);
    g_variant_unref(f);
  }
  gboolean directory = FALSE;
  g_variant_lookup(options, "directory", "b", &directory);
  std::ofstream(record_path, std::ios::app)
      << method << " title=" << title << " handle_token=" << token << " current_folder=" << folder
      << " current_name=" << option_string(options, "current_name")
      << " directory=" << (directory ? 1 : 0) << "\n";
  g_variant_unref(options);
  if (mode == "vanish") {  // a portal that crashes with the call unanswered
    std::_Exit(0);
  }
  std::string s = sender + 1;  // the portal's rule: ":1.42" -> "1_42"
  for (char& c : s) {
    if (c == '.') c = '_';
  }
  auto* p = new Pending{connection, "/org/freedesktop/portal/desktop/request/" + s + "/" + token};
  g_dbus_method_invocation_return_value(invocation, g_variant_new("(o)", p->handle.c_str()));
  if (mode == "silent") {  // a user who never answers
    delete p;
    return;
  }
  g_timeout_add(50, respond, p);  // the user's answer, a little later
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fake_portal RECORD (uri URI | cancel | error | silent | vanish)\n");
    return 2;
  }
  record_path = argv[1];
  mode = argv[2];
  uri = argc > 3 ? argv[3] : "";
  GError* err = nullptr;
  GDBusConnection* c = g_bus_get_sync(G_BUS_TYPE_SESSION, nullptr, &err);
  if (!c) {
    std::fprintf(stderr, "fake_portal: %s\n", err->message);
    return 1;
  }
  GDBusNodeInfo* node = g_dbus_node_info_new_for_xml(kIntrospection, nullptr);
  static const GDBusInterfaceVTable vtable = {on_call, nullptr, nullptr, {nullptr}};
  g_dbus_connection_register_object(c, "/org/freedesktop/portal/desktop", node->interfaces[0],
                                    &vtable, nullptr, nullptr, nullptr);
  GVariant* r = g_dbus_connection_call_sync(
      c, "org.freedesktop.DBus", "/org/freedesktop/DBus", "org.freedesktop.DBus", "RequestName",
      g_variant_new("(su)", "org.freedesktop.portal.Desktop", 4u), G_VARIANT_TYPE("(u)"),
      G_DBUS_CALL_FLAGS_NONE, 5000, nullptr, &err);
  if (!r) {
    std::fprintf(stderr, "fake_portal: %s\n", err->message);
    return 1;
  }
  g_variant_unref(r);
  std::printf("ready\n");
  std::fflush(stdout);
  GMainLoop* loop = g_main_loop_new(nullptr, FALSE);
  g_main_loop_run(loop);  // until the test ends it (SIGTERM)
  return 0;
}
