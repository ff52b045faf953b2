// Any bytes: the vertex stamps reader returns a value or throws InputError, never crashes or hangs.
#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/io/vertex_stamps.hpp>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)gaittrust::io::parse_vertex_stamps(text, "fuzz", {0, 1, 2, 3, 4});
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
