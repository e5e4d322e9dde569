#pragma once
/// @file files.hpp
/// File helpers shared by everything that writes results that must survive a crash.

#include <string>

namespace usv {

/// Writes `bytes` to `path` atomically: a temporary file in the same folder, flushed and
/// fsync'ed, then renamed over `path`. On any failure the temporary is removed, `path` is left
/// as it was, and InputError names the file.
void write_file_atomic(const std::string& path, const std::string& bytes);

}  // namespace usv
