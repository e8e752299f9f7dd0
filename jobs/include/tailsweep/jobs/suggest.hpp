// "Did you mean" for mistyped keys, options and commands.
#pragma once

#include <string>
#include <vector>

namespace tailsweep::jobs {

/// The candidate nearest to `word` by edit distance, if at most 2 edits
/// away; "" otherwise.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace tailsweep::jobs
