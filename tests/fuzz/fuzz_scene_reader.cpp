// Any bytes: the scene reader returns a value or throws InputError, never crashes or hangs.
#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/io/scene_file.hpp>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto scene = gaittrust::io::parse_scene(text, "fuzz");
    // An accepted scene writes and reads back to the same text.
    const std::string once = gaittrust::io::format_scene(scene);
    if (gaittrust::io::format_scene(gaittrust::io::parse_scene(once, "fuzz")) != once) {
      __builtin_trap();
    }
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
