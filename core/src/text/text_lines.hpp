#pragma once
// Line-by-line reading with line numbers (internal), shared by the text readers.
#include <cstddef>
#include <string_view>

namespace gaittrust::io::detail {

class TextLines {
 public:
  explicit TextLines(std::string_view text) : text_(text) {}
  // The next line (without its '\n') and its 1-based number; false after the last line.
  bool next(std::string_view& line, std::size_t& line_no) {
    if (pos_ > text_.size()) {
      return false;
    }
    const auto end = text_.find('\n', pos_);
    line = text_.substr(pos_, end == std::string_view::npos ? std::string_view::npos : end - pos_);
    pos_ = end == std::string_view::npos ? text_.size() + 1 : end + 1;
    line_no = ++count_;
    return true;
  }
  // Where the next line starts, in bytes from the start of the text.
  std::size_t offset() const { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t count_ = 0;
};

}  // namespace gaittrust::io::detail
