#pragma once
/// @file path_tokens.hpp
/// Finding the repository paths a text names, and the forms of a path that stand for several.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace usv::docs {

/// The words of `text` that begin with one of `starts` (each a folder with its `/`, e.g.
/// "engine/", or "../") where no path character precedes it. A word runs over letters, digits
/// and `_-.+~@%/#`, and over placeholders: `<name>`, `*`, `…` and `{a,b}` groups with no space
/// in them; trailing dots (the end of a sentence) are not part of it. So in
/// "`build/bench_env --csv python-free-bench/results/env.csv`" the word is the second path, and
/// in "(see rl/src/ppo/trainer.cpp)." it is `rl/src/ppo/trainer.cpp`.
std::vector<std::string> path_tokens(std::string_view text, const std::vector<std::string>& starts);

/// The paths a `{a,b}` group stands for, each group expanded in turn (`x/{a,b}_test.cpp` gives
/// `x/a_test.cpp` and `x/b_test.cpp`); a word without a group is itself.
std::vector<std::string> expand_braces(const std::string& word);

/// For a word with a placeholder (`<`, `*`, `…`, `...`), the folder before the first one
/// (`tests/fuzz/corpus/` for `tests/fuzz/corpus/<name>/`): the part that must exist. Nothing for
/// a word without one.
std::optional<std::string> placeholder_folder(const std::string& word);

}  // namespace usv::docs
