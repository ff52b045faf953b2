// Any bytes: the gait reader either returns a valid gait or throws InputError, and a gait it
// accepts writes and reads back the same.
#include <cstdint>
#include <cstdlib>
#include <gaittrust/error.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const gaittrust::Gait g = gaittrust::io::parse_gait(text, "fuzz");
    if (!(gaittrust::io::parse_gait(gaittrust::io::format_gait(g), "fuzz") == g)) std::abort();
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
