// A prose file (README.md, docs/*.md) as one line: every run of blanks and line breaks is one
// space, so that a test finds a quoted sentence wherever the prose wraps it.
#pragma once

#include <fstream>
#include <string>

namespace testtext {

inline std::string folded_text(const std::string& path) {
  std::ifstream in(path);
  std::string out;
  bool blank = false;
  for (char c; in.get(c);) {
    if (c == ' ' || c == '\n' || c == '\t') {
      blank = true;
      continue;
    }
    if (blank && !out.empty()) out += ' ';
    blank = false;
    out += c;
  }
  return out;
}

}  // namespace testtext
