// The tree a documentation check runs on (docs/reliability.md#documentation).
#include "usvdocs/repository.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace usv::docs {

Repository::Repository(std::filesystem::path root, std::vector<std::string> files)
    : root_(std::move(root)) {
  for (std::string& file : files) files_.insert(std::move(file));
}

Repository Repository::tracked(const std::filesystem::path& root) {
  // -z: names with spaces or non-ASCII bytes come unquoted, NUL-separated
  const std::string command = "git -C '" + root.string() + "' ls-files -z";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run: " + command);
  std::string output;
  std::array<char, 65536> buffer;
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    output.append(buffer.data(), n);
  const int status = pclose(pipe);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || output.empty()) {
    throw std::runtime_error("git ls-files found no tracked files in " + root.string());
  }
  std::vector<std::string> files;
  std::size_t start = 0;
  for (std::size_t end; (end = output.find('\0', start)) != std::string::npos; start = end + 1) {
    files.push_back(output.substr(start, end - start));
  }
  return Repository(root, std::move(files));
}

Repository Repository::walk(const std::filesystem::path& root) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) {
      files.push_back(entry.path().lexically_relative(root).generic_string());
    }
  }
  return Repository(root, std::move(files));
}

bool Repository::exists(const std::string& path) const {
  return path.empty() || files_.count(path) > 0 || is_folder(path);
}

bool Repository::is_folder(const std::string& path) const {
  if (path.empty()) return true;
  const std::string prefix = path + "/";
  const auto next = files_.lower_bound(prefix);
  return next != files_.end() && next->compare(0, prefix.size(), prefix) == 0;
}

std::string Repository::read(const std::string& path, std::size_t max_bytes) const {
  std::ifstream in(root_ / path, std::ios::binary);
  if (max_bytes != std::string::npos) {
    std::string bytes(max_bytes, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(max_bytes));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    return bytes;
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::optional<std::string> normalize(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  for (std::string part; std::getline(in, part, '/');) {
    if (part.empty() || part == ".") continue;
    if (part == "..") {
      if (parts.empty()) return std::nullopt;
      parts.pop_back();
    } else {
      parts.push_back(part);
    }
  }
  std::string out;
  for (const std::string& part : parts) out += (out.empty() ? "" : "/") + part;
  return out;
}

std::string folder_of(const std::string& file) {
  const std::size_t slash = file.rfind('/');
  return slash == std::string::npos ? "" : file.substr(0, slash);
}

}  // namespace usv::docs
