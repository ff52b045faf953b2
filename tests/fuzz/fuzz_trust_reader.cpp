// Any bytes: the trust reader (JSON, CSV or YAML by content) returns a valid table or throws
// InputError; an accepted table round-trips through its JSON form.
#include <cstdint>
#include <cstdlib>
#include <gaittrust/error.hpp>
#include <gaittrust/io/trust_file.hpp>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const gaittrust::TrustTable t = gaittrust::io::parse_trust(text, "fuzz");
    const std::string json = gaittrust::io::format_trust(t, gaittrust::io::TrustFileFormat::json);
    if (!(gaittrust::io::parse_trust(json, "fuzz") == t)) std::abort();
    (void)t.evaluate(0.5);
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
