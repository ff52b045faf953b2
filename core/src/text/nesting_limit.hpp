#pragma once
// Bounds on how deep a document may nest, checked on the text before a parser sees it: nlohmann
// and yaml-cpp build, copy, print and destroy trees recursively, so a file of 100 000 nested
// arrays would exhaust the stack.
#include <cstddef>
#include <string>
#include <string_view>

namespace gaittrust::io::detail {

// Our files need fewer than ten levels; a user's x- keys get the rest.
inline constexpr std::size_t kMaxNestingDepth = 100;

// Throws InputError naming the line where [ or { nest deeper than max_depth (quoted strings
// skipped; serves JSON and YAML flow collections alike).
void check_nesting(std::string_view text, const std::string& source,
                   std::size_t max_depth = kMaxNestingDepth);

// YAML block nesting: each level indents by at least one column and each compact "- " adds two,
// so bounding the column where a line's content starts bounds the depth. Also checks flow
// collections as check_nesting does.
void check_yaml_nesting(std::string_view text, const std::string& source,
                        std::size_t max_depth = kMaxNestingDepth);

}  // namespace gaittrust::io::detail
