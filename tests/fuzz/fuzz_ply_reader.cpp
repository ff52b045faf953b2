// Any bytes, ASCII or binary PLY: the PLY reader returns a value or throws InputError, never crashes or hangs.
#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/io/point_cloud_file.hpp>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)gaittrust::io::parse_ply(text, "fuzz");
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
