// Any bytes: the g2o reader returns a graph or throws InputError; an accepted graph writes and
// reads back to the same text.
#include <cstdint>
#include <cstdlib>
#include <gaittrust/error.hpp>
#include <gaittrust/io/g2o_file.hpp>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const gaittrust::PoseGraph g = gaittrust::io::parse_g2o(text, "fuzz");
    const std::string once = gaittrust::io::format_g2o(g);
    if (gaittrust::io::format_g2o(gaittrust::io::parse_g2o(once, "fuzz")) != once) std::abort();
    (void)gaittrust::graph_info(g);
  } catch (const gaittrust::InputError&) {
  }
  return 0;
}
