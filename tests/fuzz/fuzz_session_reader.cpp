// Any bytes: the session reader returns a value or throws InputError; an accepted one writes and
// reads back to the same text.
#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/io/session_file.hpp>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto value = gaittrust::io::parse_session(text, "fuzz");
    const std::string once = gaittrust::io::format_session(value);
    if (gaittrust::io::format_session(gaittrust::io::parse_session(once, "fuzz")) != once) {
      __builtin_trap();
    }
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
