// Links and anchors of the Markdown files (docs/reliability.md#documentation).
#include "reference.hpp"

#include <cctype>
#include <regex>

namespace usv::docs {
namespace detail {

std::string percent_decoded(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size() &&
        std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
      out += static_cast<char>(std::stoi(std::string(text.substr(i + 1, 2)), nullptr, 16));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

bool is_markdown(const std::string& path) {
  return path.size() > 3 && path.compare(path.size() - 3, 3, ".md") == 0;
}

void check_anchor(const DocsTree& tree, const std::string& target, const std::string& anchor,
                  const std::string& written, const std::string& file, int line, Report& report) {
  if (anchor.empty() || !is_markdown(target)) return;
  ++report.anchors;
  if (!tree.has_anchor(target, percent_decoded(anchor))) {
    report.problems.push_back(
        {file, line, Kind::kAnchor, written + " (no heading of " + target + " has this anchor)"});
  }
}

}  // namespace detail

namespace {

// A URL (`https:`, `mailto:`) or a protocol-relative `//host` leaves the repository.
bool external(const std::string& destination) {
  static const std::regex scheme("^[A-Za-z][A-Za-z0-9+.-]*:");
  return std::regex_search(destination, scheme) || destination.rfind("//", 0) == 0;
}

void check_link(const DocsTree& tree, const std::string& file, const Span& link, Report& report) {
  const std::string& destination = link.text;
  if (destination.empty() || external(destination)) return;
  const std::size_t hash = destination.find('#');
  std::string path = destination.substr(0, hash);
  const std::string anchor = hash == std::string::npos ? "" : destination.substr(hash + 1);
  path = detail::percent_decoded(path.substr(0, path.find('?')));
  std::string target = file;
  if (!path.empty()) {
    ++report.links;
    const auto resolved = normalize(path[0] == '/' ? path : folder_of(file) + "/" + path);
    if (!resolved) {
      report.problems.push_back(
          {file, link.line, Kind::kLink, destination + " (outside the repository)"});
      return;
    }
    if (!tree.repository().exists(*resolved)) {
      report.problems.push_back({file, link.line, Kind::kLink, destination + " (no such file)"});
      return;
    }
    target = *resolved;
  }
  detail::check_anchor(tree, target, anchor, destination, file, link.line, report);
}

}  // namespace

Report check_links(const DocsTree& tree) {
  Report report;
  for (const auto& [file, md] : tree.markdown()) {
    for (const Span& link : md.links) check_link(tree, file, link, report);
  }
  return report;
}

}  // namespace usv::docs
