#pragma once
/// @file files.hpp
/// File helpers shared by everything that writes results that must survive a crash.

#include <string>

namespace usv {

/// Writes `bytes` to `path` atomically: a temporary file in the same folder, flushed and
/// fsync'ed, then renamed over `path`. On any failure the temporary is removed, `path` is left
/// as it was, and InputError names the file. Stale temporaries of `path` ("<path>.tmp.<pid>"
/// whose process is gone, left by a kill inside an earlier write) are removed first.
void write_file_atomic(const std::string& path, const std::string& bytes);

}  // namespace usv
