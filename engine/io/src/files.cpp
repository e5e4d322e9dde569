// Atomic writes (usv/files.hpp): a temporary beside the target, flushed and fsync'ed, then
// renamed over it, so a crash leaves the old file or the new one, never half of either.
#include "usv/files.hpp"

#include "usv/error.hpp"

#include <cstdio>
#include <unistd.h>

namespace usv {

void write_file_atomic(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  {
    std::FILE* file = std::fopen(temporary.c_str(), "wb");
    if (file == nullptr) throw InputError(path + ": cannot open for writing");
    const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
    const bool flushed = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
    const bool closed = std::fclose(file) == 0;
    if (!written || !flushed || !closed) {
      std::remove(temporary.c_str());
      throw InputError(path + ": write failed");
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw InputError(path + ": cannot rename temporary file into place");
  }
}

}  // namespace usv
