#include <gaittrust/error.hpp>

namespace gaittrust {

namespace {
std::string compose(const std::string& source, const std::string& where,
                    const std::string& expected) {
  std::string message = source;
  if (!where.empty()) {
    message += ": " + where;
  }
  message += ": " + expected;
  return message;
}
}  // namespace

InputError::InputError(std::string source, std::string where, std::string expected)
    : std::runtime_error(compose(source, where, expected)),
      source_(std::move(source)),
      where_(std::move(where)),
      expected_(std::move(expected)) {}

InputError InputError::with_source(std::string source) const {
  return InputError(std::move(source), where_, expected_);
}

}  // namespace gaittrust
