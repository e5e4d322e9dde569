// Repository paths named in the docs' code and in source comments
// (docs/reliability.md#documentation).
#include "reference.hpp"
#include "usvdocs/path_tokens.hpp"
#include "usvdocs/source_comments.hpp"

#include <set>

namespace usv::docs {
namespace {

// Where a word is read from and what its paths are relative to.
struct Origin {
  std::string file;
  int line = 0;
  std::string base;  // "" for the root
};

bool begins_with_any(const std::string& word, const std::vector<std::string>& starts) {
  for (const std::string& start : starts) {
    if (word.rfind(start, 0) == 0) return true;
  }
  return false;
}

// The folders directly below `folder` ("" for the root), each with its `/`.
std::vector<std::string> subfolders(const Repository& repository, const std::string& folder) {
  const std::string prefix = folder.empty() ? "" : folder + "/";
  std::set<std::string> names;
  for (auto f = repository.files().lower_bound(prefix);
       f != repository.files().end() && f->compare(0, prefix.size(), prefix) == 0; ++f) {
    const std::size_t slash = f->find('/', prefix.size());
    if (slash != std::string::npos)
      names.insert(f->substr(prefix.size(), slash - prefix.size() + 1));
  }
  return {names.begin(), names.end()};
}

void report_missing(const Origin& at, const std::string& path, const std::string& word,
                    Report& report) {
  std::string detail = path;
  if (path != word) detail += " (from " + word + ")";
  report.problems.push_back({at.file, at.line, Kind::kPath, detail});
}

// One word: each path its braces stand for must exist, as a placeholder's folder must.
void check_word(const DocsTree& tree, const Origin& at, const std::string& word, Report& report) {
  for (const std::string& path : expand_braces(word)) {
    ++report.paths;
    const std::size_t hash = path.find('#');
    const std::string file_part = path.substr(0, hash);
    const auto folder = placeholder_folder(file_part);
    const auto resolved = normalize(at.base + "/" + (folder ? *folder : file_part));
    const bool found = resolved && (folder ? tree.repository().is_folder(*resolved)
                                           : tree.repository().exists(*resolved));
    if (!found) {
      report_missing(at, path, word, report);
    } else if (hash != std::string::npos && !folder) {
      detail::check_anchor(tree, *resolved, path.substr(hash + 1), path, at.file, at.line, report);
    }
  }
}

// The words of `text` named from the root, then (Markdown only) those named from `at.base`.
void check_text(const DocsTree& tree, const Origin& at, const std::string& text,
                const std::vector<std::string>& root_starts,
                const std::vector<std::string>& local_starts, Report& report) {
  for (const std::string& word : path_tokens(text, root_starts)) {
    check_word(tree, {at.file, at.line, ""}, word, report);
  }
  for (const std::string& word : path_tokens(text, local_starts)) {
    if (!begins_with_any(word, root_starts)) check_word(tree, at, word, report);
  }
}

}  // namespace

Report check_paths(const DocsTree& tree) {
  const Repository& repository = tree.repository();
  const std::vector<std::string> root_starts = subfolders(repository, "");
  Report report;
  for (const auto& [file, md] : tree.markdown()) {
    const std::string folder = folder_of(file);
    std::vector<std::string> local_starts;
    if (!folder.empty()) {
      local_starts = subfolders(repository, folder);
      local_starts.insert(local_starts.end(), {"./", "../"});
    }
    for (const Span& code : md.code) {
      check_text(tree, {file, code.line, folder}, code.text, root_starts, local_starts, report);
    }
  }
  for (const std::string& file : repository.files()) {
    if (detail::is_markdown(file)) continue;
    // the style by name, or by a `#!` line: data files are not read whole
    const CommentStyle style = comment_style(file, repository.read(file, 2));
    if (style == CommentStyle::kNone) continue;
    const std::string text = repository.read(file);
    for (const Span& comment : comments_of(text, style)) {
      check_text(tree, {file, comment.line, ""}, comment.text, root_starts, {}, report);
    }
  }
  return report;
}

}  // namespace usv::docs
