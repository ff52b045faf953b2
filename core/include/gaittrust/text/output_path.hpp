#pragma once
// How an output path names its file or folder, the same for every output (atomic_file.hpp,
// simulation folders): without trailing slashes, so "sim/" is "sim" and "/" stays "/". A path
// typed with a slash then names the same target everywhere, and its parent is the folder it is in,
// not itself (the staged temporary goes beside the target, never inside it).
#include <string>

namespace gaittrust::io {

std::string normalize_output_path(const std::string& path);

}  // namespace gaittrust::io
