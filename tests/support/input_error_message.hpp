#pragma once
// The message of the InputError a call throws, or "(no error)": tests compare it whole or by
// prefix (file, then line or key), which says more on failure than EXPECT_THROW.
#include <functional>
#include <gaittrust/error.hpp>
#include <string>

namespace test_support {

inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const gaittrust::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace test_support
