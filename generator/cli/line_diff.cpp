#include "cli/line_diff.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace lawgen {

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  for (size_t start = 0; start < text.size();) {
    const size_t end = std::min(text.find('\n', start), text.size());
    std::string line = text.substr(start, end - start);
    for (char& c : line)  // an old file may hold anything: nothing of it reaches the terminal raw
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f) c = '?';
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

}  // namespace

void print_line_diff(std::ostream& out, const std::string& before, const std::string& after) {
  constexpr size_t kShown = 24;
  constexpr size_t kMaxCells = 4'000'000;
  const auto a = lines_of(before), b = lines_of(after);
  size_t head = 0;
  while (head < a.size() && head < b.size() && a[head] == b[head]) ++head;
  size_t tail = 0;
  while (tail < a.size() - head && tail < b.size() - head && a[a.size() - 1 - tail] == b[b.size() - 1 - tail]) ++tail;
  const size_t n = a.size() - head - tail, m = b.size() - head - tail;
  // The edit script: ' ' keep, '-' drop a line of a, '+' add a line of b.
  std::string script;
  if ((n + 1) * (m + 1) <= kMaxCells) {
    std::vector<std::uint32_t> lcs((n + 1) * (m + 1), 0);  // lcs[i][j] of a[head+i..], b[head+j..]
    auto at = [&](size_t i, size_t j) -> std::uint32_t& { return lcs[i * (m + 1) + j]; };
    for (size_t i = n; i-- > 0;)
      for (size_t j = m; j-- > 0;)
        at(i, j) = a[head + i] == b[head + j] ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
    size_t i = 0, j = 0;
    while (i < n || j < m) {
      if (i < n && j < m && a[head + i] == b[head + j]) script += ' ', ++i, ++j;
      else if (i < n && (j == m || at(i + 1, j) >= at(i, j + 1))) script += '-', ++i;
      else script += '+', ++j;
    }
  } else {
    script = std::string(n, '-') + std::string(m, '+');
  }
  size_t i = head, j = head, shown = 0, changed = 0;
  bool in_hunk = false;
  for (const char op : script) {
    if (op == ' ') {
      in_hunk = false;
      ++i, ++j;
      continue;
    }
    if (++changed <= kShown) {
      if (!in_hunk) out << "@@ -" << i + 1 << " +" << j + 1 << " @@\n";
      out << op << (op == '-' ? a[i] : b[j]) << "\n";
      ++shown;
      in_hunk = true;
    }
    (op == '-' ? i : j)++;
  }
  if (changed > shown) out << "... (" << changed - shown << " more changed lines)\n";
}

}  // namespace lawgen
