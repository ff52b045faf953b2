#include "cli/common.hpp"

#include <unistd.h>

#include <cstdio>
#include <gaittrust/error.hpp>
#include <gaittrust/io/atomic_file.hpp>
#include <gaittrust/io/gait_file.hpp>
#include <gaittrust/io/number_format.hpp>

namespace gaittrust::cli {

int run_with_exit_codes(CLI::App& app, const char* program, const std::function<void()>& body) {
  try {
    body();
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see %s --help)\n", program, e.what(), program);
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", program, e.what());
    return 1;
  }
  return 0;
}

void write_output(const std::string& path, const std::string& content) {
  if (path.empty() || path == "-") {
    if (std::fwrite(content.data(), 1, content.size(), stdout) != content.size() ||
        std::fflush(stdout) != 0) {
      throw OutputError("cannot write to standard output");
    }
    return;
  }
  io::write_file_atomically(path, content);
}

Gait load_gait(const std::string& path) {
  return io::read_gait_file(path);
}

void check_int_option(const std::string& option, long long value, long long lo, long long hi) {
  if (value < lo || value > hi) {
    throw InputError(option, "",
                     "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) +
                         ", got " + std::to_string(value));
  }
}

void check_number_option(const std::string& option, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    throw InputError(option, "",
                     "expected a number in [" + io::format_number(lo) + ", " +
                         io::format_number(hi) + "], got " + io::format_number(value));
  }
}

void parse_size(const std::string& text, int* width, int* height) {
  const auto x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    std::size_t used = 0;
    *width = std::stoi(text.substr(0, x), &used);
    if (used != x) throw std::invalid_argument("width");
    *height = std::stoi(text.substr(x + 1), &used);
    if (used != text.size() - x - 1) throw std::invalid_argument("height");
  } catch (const std::exception&) {
    throw InputError("--size", "", "expected WIDTHxHEIGHT in pixels, got '" + text + "'");
  }
  if (*width < 200 || *height < 150 || *width > 8192 || *height > 8192) {
    throw InputError("--size", "", "expected 200x150 to 8192x8192 pixels, got '" + text + "'");
  }
}

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), enabled_(::isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
  if (enabled_ && last_permille_ >= 0) std::fputc('\n', stderr);
}

void ProgressBar::update(long long done, long long total) {
  if (!enabled_ || total <= 0) return;
  const int permille = static_cast<int>(1000 * done / total);
  if (permille == last_permille_) return;
  last_permille_ = permille;
  constexpr int kWidth = 40;
  const int filled = permille * kWidth / 1000;
  std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f%% %lld/%lld", label_.c_str(), filled,
               "########################################", kWidth - filled, "", permille / 10.0,
               done, total);
  std::fflush(stderr);
}

}  // namespace gaittrust::cli
