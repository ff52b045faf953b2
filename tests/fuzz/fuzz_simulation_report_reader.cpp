// Any bytes: the simulation report reader returns a value or throws InputError; an accepted one writes and
// reads back to the same text.
#include <cstdint>
#include <gaittrust/error.hpp>
#include <gaittrust/io/simulation_report_file.hpp>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto value = gaittrust::io::parse_simulation_report(text, "fuzz");
    const std::string once = gaittrust::io::format_simulation_report(value);
    if (gaittrust::io::format_simulation_report(gaittrust::io::parse_simulation_report(once, "fuzz")) != once) {
      __builtin_trap();
    }
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
