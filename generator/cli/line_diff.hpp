// The differing lines of two versions of a file, printed as `diff` marks them ('-' old, '+' new,
// each hunk headed by its first line numbers): lawgen generate --check shows what a generation
// would change. An exact longest-common-subsequence diff of the lines between the common head and
// tail when that fits in kMaxCells, else one hunk over all of them; at most kShown changed lines
// per file. Control characters of the old file are printed as '?': nothing of it reaches the
// terminal raw.
#pragma once

#include <ostream>
#include <string>

namespace lawgen {

void print_line_diff(std::ostream& out, const std::string& before, const std::string& after);

}  // namespace lawgen
