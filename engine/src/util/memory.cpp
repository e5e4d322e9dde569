// Sizing requests against the memory the process can still get (usv/memory.hpp,
// docs/reliability.md#sizes-the-machine-cannot-hold).
#include "usv/memory.hpp"

#include "usv/error.hpp"

#include <cstdio>
#include <fstream>
#include <new>
#include <sstream>
#include <string>
#include <sys/resource.h>

namespace usv {
namespace {

// The value [B] of a "Key:   123 kB" line of a /proc file (proc(5)), 0 when it is not there.
std::uint64_t proc_kilobytes(const char* path, const std::string& key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) != 0 || line.size() <= key.size() ||
        line[key.size()] != ':') {
      continue;
    }
    std::istringstream fields(line.substr(key.size() + 1));
    std::uint64_t kilobytes = 0;
    fields >> kilobytes;
    return kilobytes * 1024;
  }
  return 0;
}

}  // namespace

AvailableMemory available_memory() {
  AvailableMemory a;
  const std::uint64_t free = proc_kilobytes("/proc/meminfo", "MemAvailable");
  if (free > 0) a = AvailableMemory{free, "MemAvailable in /proc/meminfo"};
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    // the limit counts every mapping of the process, its code and thread stacks included
    const std::uint64_t mapped = proc_kilobytes("/proc/self/status", "VmSize");
    const std::uint64_t cap = static_cast<std::uint64_t>(limit.rlim_cur);
    const std::uint64_t left = cap > mapped ? cap - mapped : 0;
    if (left < a.bytes) {
      a = AvailableMemory{left, "the address-space limit RLIMIT_AS (ulimit -v) of " +
                                    format_bytes(cap) + ", " + format_bytes(mapped) +
                                    " of it already mapped"};
    }
  }
  return a;
}

std::string format_bytes(std::uint64_t bytes) {
  static const char* const kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  double value = static_cast<double>(bytes);
  int unit = 0;
  while (value >= 1024 && unit < 6) value /= 1024, ++unit;
  char text[32];
  const char* format = unit == 0 || value >= 100 ? "%.0f %s" : value >= 10 ? "%.1f %s" : "%.2f %s";
  std::snprintf(text, sizeof text, format, value, kUnits[unit]);
  return text;
}

std::uint64_t memory_product(std::uint64_t count, std::uint64_t each, std::uint64_t fixed) {
  std::uint64_t product = 0, total = 0;
  if (__builtin_mul_overflow(count, each, &product) ||
      __builtin_add_overflow(product, fixed, &total)) {
    return UINT64_MAX;
  }
  return total;
}

std::uint64_t require_memory(const MemoryRequest& r) {
  const std::uint64_t total = memory_product(r.count, r.each, r.fixed);
  const AvailableMemory available = available_memory();
  if (total <= available.bytes) return total;
  const std::uint64_t room = available.bytes > r.fixed ? available.bytes - r.fixed : 0;
  const std::uint64_t fit = r.each > 0 ? room / r.each : 0;
  throw InputError(r.what + ": " + std::to_string(r.count) + " " + r.items + " need about " +
                   format_bytes(total) + " (" + format_bytes(r.each) + " each), more than the " +
                   format_bytes(available.bytes) + " this process can still allocate (" +
                   available.limit + "); at most " + std::to_string(fit) + " fit");
}

std::string out_of_memory_message() {
  const AvailableMemory available = available_memory();
  const std::string left = available.limit.empty()
                               ? std::string("no limit known")
                               : format_bytes(available.bytes) + " left, " + available.limit;
  return "out of memory (std::bad_alloc): an allocation failed (" + left +
         "); ask for fewer worlds, episodes or obstacles";
}

void report_out_of_memory(const char* program) {
  // the failed request was usually one large block, so the message's few small strings can
  // still be had; if not, the plain line
  try {
    std::fprintf(stderr, "%s: error: %s\n", program, out_of_memory_message().c_str());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: error: out of memory (std::bad_alloc)\n", program);
  }
}

}  // namespace usv
