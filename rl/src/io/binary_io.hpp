#pragma once
// Little-endian binary records shared by the learner's file formats (demo sets, checkpoints,
// policies): append-only writing, a bounds-checked reader that names the file and the field on
// any shortfall, and the FNV-1a 64 checksum each format ends with.

#include "usv/error.hpp"
#include "usv/fnv.hpp"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace usv::rl::binary {

/// The whole file; InputError "<path>: cannot open file for reading" if it cannot be opened.
inline std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file for reading");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

/// The checksum of the first `length` bytes (usv/fnv.hpp).
inline std::uint64_t fnv1a(const std::string& bytes, std::size_t length) {
  return usv::fnv1a(bytes.data(), length);
}

template <class T>
void put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <class T>
void put_array(std::string& out, const T* values, std::size_t count) {
  out.append(reinterpret_cast<const char*>(values), count * sizeof(T));
}

template <class T>
void put_array(std::string& out, const std::vector<T>& values) {
  put_array(out, values.data(), values.size());
}

inline void put_string(std::string& out, const std::string& s) {
  put(out, static_cast<std::uint32_t>(s.size()));
  out += s;
}

/// u32 length, the bytes, zero padding to a multiple of 4, so the floats after it stay aligned.
inline void put_padded_string(std::string& out, const std::string& s) {
  put_string(out, s);
  out.append((4 - s.size() % 4) % 4, '\0');
}

/// Appends the checksum of everything before it.
inline void seal(std::string& out) { put(out, fnv1a(out, out.size())); }

/// Checks the trailing checksum; returns the length of the body before it.
inline std::size_t unseal(const std::string& bytes, std::size_t header, const std::string& source) {
  if (bytes.size() < header + 8) throw InputError(source + ": file truncated (no header)");
  const std::size_t body = bytes.size() - 8;
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body, 8);
  if (stored != fnv1a(bytes, body)) {
    throw InputError(source + ": checksum mismatch (the file is truncated or corrupted)");
  }
  return body;
}

class Reader {
 public:
  Reader(const std::string& bytes, std::size_t end, const std::string& source)
      : bytes_(bytes), end_(end), source_(source) {}
  template <class T>
  T get(const std::string& field) {
    T value;
    take(&value, sizeof(T), field);
    return value;
  }
  template <class T>
  void get_array(T* values, std::size_t count, const std::string& field) {
    check(count, sizeof(T), field);
    take(values, count * sizeof(T), field);
  }
  template <class T>
  void get_array(std::vector<T>& values, std::size_t count, const std::string& field) {
    check(count, sizeof(T), field);
    values.resize(count);
    take(values.data(), count * sizeof(T), field);
  }
  std::string get_string(const std::string& field) {
    std::vector<char> chars;
    get_array(chars, get<std::uint32_t>(field + " length"), field);
    return std::string(chars.begin(), chars.end());
  }
  /// The put_padded_string form; refuses a length over `max_length`.
  std::string get_padded_string(const std::string& field, std::uint32_t max_length) {
    const auto length = get<std::uint32_t>(field + " length");
    if (length > max_length) {
      throw InputError(source_ + ": " + field + ": length " + std::to_string(length) + " exceeds " +
                       std::to_string(max_length));
    }
    std::vector<char> chars;
    get_array(chars, length + (4 - length % 4) % 4, field);
    return std::string(chars.begin(), chars.begin() + length);
  }
  std::size_t offset() const { return at_; }
  std::size_t remaining() const { return end_ - at_; }
  const std::string& source() const { return source_; }
  /// Refuses, before anything is allocated, `count` items of `size` bytes that are not there.
  void check(std::size_t count, std::size_t size, const std::string& field) const {
    if (count > (end_ - at_) / size) {
      throw InputError(source_ + ": " + field + ": file truncated (needs " +
                       std::to_string(count * size) + " more bytes at offset " +
                       std::to_string(at_) + ")");
    }
  }

 private:
  void take(void* data, std::size_t size, const std::string& field) {
    // an empty field (a zero-length string or array) may come with a null `data`, which memcpy
    // must not be given even for 0 bytes (found by the checkpoint fuzz harness)
    if (size == 0) return;
    if (size > end_ - at_) {
      throw InputError(source_ + ": " + field + ": file truncated at offset " +
                       std::to_string(at_));
    }
    std::memcpy(data, bytes_.data() + at_, size);
    at_ += size;
  }
  const std::string& bytes_;
  std::size_t end_, at_ = 0;
  const std::string& source_;
};

}  // namespace usv::rl::binary
