#pragma once
// Every file gaittrust writes goes to a temporary file in the same directory first, is flushed
// to disk, and is then renamed into place: a failed or interrupted write leaves the old file.
#include <string>
#include <string_view>

namespace gaittrust::io {

// Throws OutputError; the target is untouched on failure.
void write_file_atomically(const std::string& path, std::string_view content);

// Reads a whole file; throws InputError (where = "file") if it cannot be opened.
std::string read_text_file(const std::string& path);

}  // namespace gaittrust::io
