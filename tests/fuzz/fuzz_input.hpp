#pragma once
// Shared by the fuzz harnesses (docs/reliability.md#fuzzing): most loaders take a path, as the
// tools call them, so each input goes through a scratch file; binary formats are also tried
// resealed, so mutations reach the parser behind the checksum.

#include "usv/error.hpp"
#include "usv/fnv.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace usv::fuzz {

/// The input as a string.
inline std::string bytes(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Writes `text` to this process's scratch file ending in `suffix` (the loaders pick a format by
/// the name where they do) and returns its path.
inline std::string write_scratch(const std::string& text, const std::string& suffix) {
  const char* dir = std::getenv("TMPDIR");
  const std::string path = std::string(dir != nullptr ? dir : "/tmp") + "/usv-fuzz-" +
                           std::to_string(::getpid()) + suffix;
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr || std::fwrite(text.data(), 1, text.size(), file) != text.size())
    std::abort();
  std::fclose(file);
  return path;
}

/// The same bytes with the last 8 replaced by the FNV-1a 64 checksum of the rest: the trailer
/// of the binary demo, checkpoint and policy formats (docs/policy-format.md).
inline std::string resealed(std::string text) {
  if (text.size() < 8) return text;
  const std::size_t body = text.size() - 8;
  const std::uint64_t h = fnv1a(text.data(), body);
  for (int b = 0; b < 8; ++b) text[body + b] = static_cast<char>((h >> (8 * b)) & 0xff);
  return text;
}

/// The folder named by USV_FUZZ_WRITE_SEEDS, where a harness writes its seed inputs (files the
/// loader accepts, made by the code that normally writes them) instead of fuzzing; empty when
/// unset. The committed seeds of the binary formats were made this way (docs/reliability.md).
inline std::string seed_folder() {
  const char* dir = std::getenv("USV_FUZZ_WRITE_SEEDS");
  return dir != nullptr ? std::string(dir) : std::string();
}

/// Runs `load`: an InputError is the expected answer to bad input; any other exception escapes
/// and is a finding (libFuzzer reports it as a crash). Returns whether the input was accepted.
template <class Load>
bool accepts(Load&& load) {
  try {
    load();
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace usv::fuzz
