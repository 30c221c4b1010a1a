#include "emit/output_set.hpp"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace lawgen::emit {

namespace fs = std::filesystem;

namespace {

bool same_content(const fs::path& p, const std::string& content) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::ostringstream os;
  os << in.rdbuf();
  return os.str() == content;
}

void write_atomically(const fs::path& p, const std::string& content) {
  fs::create_directories(p.parent_path());
  const fs::path tmp = p.string() + ".lawgen-tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + tmp.string() + "'");
    out << content;
    out.close();
    if (!out) throw std::runtime_error("cannot write '" + tmp.string() + "'");
  }
  fs::rename(tmp, p);
}

}  // namespace

void OutputSet::add(const std::string& relative_path, std::string content) {
  if (relative_path == "MANIFEST") throw std::invalid_argument("MANIFEST is reserved");
  if (!files_.emplace(relative_path, std::move(content)).second)
    throw std::invalid_argument("two generated files named '" + relative_path + "'");
}

int OutputSet::write(const std::string& folder, const std::string& manifest_header) const {
  const fs::path root(folder);
  std::set<std::string> previous;
  if (std::ifstream in(root / "MANIFEST"); in) {
    std::string line;
    while (std::getline(in, line))
      if (!line.empty() && line[0] != '#') previous.insert(line);
  }

  std::string manifest = manifest_header;
  for (const auto& [path, content] : files_) manifest += path + "\n";

  int changed = 0;
  for (const auto& [path, content] : files_) {
    const fs::path p = root / path;
    if (same_content(p, content)) continue;
    write_atomically(p, content);
    ++changed;
  }
  for (const auto& old : previous)
    if (!files_.count(old)) {
      fs::remove(root / old);
      ++changed;
    }
  if (!same_content(root / "MANIFEST", manifest)) write_atomically(root / "MANIFEST", manifest);
  return changed;
}

}  // namespace lawgen::emit
