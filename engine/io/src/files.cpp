// Atomic writes (usv/files.hpp): a temporary beside the target, flushed and fsync'ed, then
// renamed over it, so a crash leaves the old file or the new one, never half of either.
#include "usv/files.hpp"

#include "usv/error.hpp"

#include <climits>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace usv {
namespace {

// The writer's pid of `name` when it is `prefix` followed by a pid, else 0.
pid_t temporary_pid(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return 0;
  const std::string digits = name.substr(prefix.size());
  if (digits.size() > 10 || digits.find_first_not_of("0123456789") != std::string::npos) return 0;
  const long long pid = std::stoll(digits);
  return pid > 0 && pid <= INT_MAX ? static_cast<pid_t>(pid) : 0;
}

// A kill inside an earlier write of `path` leaves its `<name>.tmp.<pid>` behind
// (docs/reliability.md#crash-safety); the next write removes those whose writer is gone. Only
// kill(pid, 0) failing with ESRCH proves that: a live writer, or one this process may not
// signal (EPERM), keeps its temporary, and so does this process's own. (A writer in another PID
// namespace sharing the folder would look gone; the tools do not share their output folders
// across containers.)
void remove_stale_temporaries(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = target.filename().string() + ".tmp.";
  std::vector<fs::path> stale;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const pid_t pid = temporary_pid(it->path().filename().string(), prefix);
    if (pid == 0 || pid == ::getpid()) continue;
    if (::kill(pid, 0) != 0 && errno == ESRCH) stale.push_back(it->path());
  }
  // removed after the listing, which a removal would disturb; a failure is left for next time
  for (const fs::path& p : stale) fs::remove(p, error);
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& text) {
  remove_stale_temporaries(path);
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
