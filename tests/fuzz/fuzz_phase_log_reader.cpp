// Any bytes: the phase log reader returns a value or throws InputError, never crashes or hangs.
#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/io/phase_log_file.hpp>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto log = gaittrust::io::parse_phase_log(text, "fuzz");
    for (double t : {-1.0, 0.0, 0.5, 1e9}) {
      (void)log.phase_at(t);
    }
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
