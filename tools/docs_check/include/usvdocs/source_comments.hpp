#pragma once
/// @file source_comments.hpp
/// The comments of the repository's source files, where paths are named as in the docs.

#include "usvdocs/markdown.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace usv::docs {

enum class CommentStyle {
  kNone,  ///< not a source file (data, pictures, fuzz inputs, Markdown)
  kC,     ///< C and C++ (`.c`, `.h`, `.cpp`, `.hpp`): `//` and `/* */` outside literals
  kHash,  ///< CMake, shell, Python, TOML, pkg-config, `.clang-format`, `#!` scripts: whole-line `#`
};

/// How the comments of the file at `path` are written (a `.in` template as what it generates);
/// `text` is read for a `#!` first line.
CommentStyle comment_style(const std::string& path, std::string_view text);

/// The comments of `text`, one span per line of a comment. C comments are found by lexing
/// around string, character and raw string literals (so `"http://..."` is not a comment, nor is
/// a `//` inside a raw-string test input); for the hash style only lines whose first non-blank
/// character is `#` are comments, since a `#` later on a line may be inside a string or a shell
/// expansion (`$#`).
std::vector<Span> comments_of(std::string_view text, CommentStyle style);

}  // namespace usv::docs
