#pragma once
// Reading a whole text file with a size limit fitting its format: a gait file is kilobytes, a
// trajectory may be gigabytes, and `/dev/zero` or a runaway FIFO must end in a clear error rather
// than in an exhausted memory. Text is text: a NUL byte is an error (naming its line), and a UTF-8
// byte-order mark, which editors on some systems write, is dropped.
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace gaittrust::io {

// Limits per kind of file (docs/cli.md states them).
inline constexpr std::size_t kSmallDocumentMaxBytes = std::size_t{16}
                                                      << 20;           // gait, session, scene
inline constexpr std::size_t kTableMaxBytes = std::size_t{256} << 20;  // trust/timing tables
inline constexpr std::size_t kDataMaxBytes = std::size_t{4} << 30;     // trajectories, graphs, logs

// Every reader opens its input here, without blocking: a FIFO must get a writer within 2 s (a FIFO
// nobody writes to is an error, not a wait forever; one with a writer, `<(cmd)`, reads as a file
// does), a terminal or a folder is refused.
//
// Reads a whole file (a regular file, a FIFO or a device); throws InputError naming the file if
// it cannot be opened or read, is larger than max_bytes, or holds a NUL byte.
std::string read_text_file(const std::string& path, std::size_t max_bytes = kDataMaxBytes);

// The bytes of a file in a binary format (binary PLY): read_text_file's limits and errors, but NUL
// bytes are data and no byte-order mark is dropped. `limit`, called with the bytes read so far,
// may lower max_bytes once the content tells its own size (so /dev/zero stops at once).
std::string read_binary_file(const std::string& path, std::size_t max_bytes,
                             const std::function<std::size_t(std::string_view)>& limit = {});

// At most the first max_bytes of a file (to tell formats apart), opened as above.
std::string read_file_head(const std::string& path, std::size_t max_bytes);

// The text without its leading UTF-8 byte-order marks (all of them, where a file has several).
std::string_view without_byte_order_marks(std::string_view text);

// The checks read_text_file makes, for text that arrives another way; returns the text without
// its leading byte-order marks.
std::string_view checked_text(std::string_view text, const std::string& source);

}  // namespace gaittrust::io
