#include "emit/templates.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "spec/errors.hpp"

namespace lawgen::emit {

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw SpecError(Location{p.string(), "", 0, 0}, "cannot read the template");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

// mstch renders a malformed template without complaint (an unclosed section swallows the rest of
// the file, an unknown partial renders as nothing): check the structure before using it.
void validate(const fs::path& file, const std::string& text, const std::map<std::string, std::string>& partials) {
  struct Open {
    std::string name;
    int line, column;
  };
  std::vector<Open> open;
  int line = 1;
  size_t line_start = 0;
  auto error = [&](size_t at, const std::string& problem) {
    throw SpecError(Location{file.string(), "", line, static_cast<int>(at - line_start) + 1}, problem);
  };
  size_t i = 0, counted = 0;
  auto count_lines_to = [&](size_t to) {
    for (; counted < std::min(to, text.size()); ++counted)
      if (text[counted] == '\n') {
        ++line;
        line_start = counted + 1;
      }
  };
  while (true) {
    const size_t tag = text.find("{{", i);
    count_lines_to(tag);
    if (tag == std::string::npos) break;
    const bool triple = text.compare(tag, 3, "{{{") == 0;
    const std::string close = triple ? "}}}" : "}}";
    const size_t end = text.find(close, tag);
    const std::string inner = text.substr(tag + (triple ? 3 : 2), end - tag - (triple ? 3 : 2));
    if (end == std::string::npos || inner.find("{{") != std::string::npos)
      error(tag, "tag '{{' is never closed with '" + close + "'");
    const char sigil = inner.empty() ? '\0' : inner[0];
    const bool has_sigil = sigil != '\0' && std::string("#^/>&=!").find(sigil) != std::string::npos;
    const std::string name = trimmed(has_sigil ? inner.substr(1) : inner);
    if (sigil != '!' && inner.find('\n') != std::string::npos) error(tag, "a tag spans lines");
    if (sigil == '=') error(tag, "delimiter changes ({{=...=}}) are not allowed");
    if (sigil != '!' && name.empty()) error(tag, "empty tag");
    if (sigil == '#' || sigil == '^') open.push_back({name, line, static_cast<int>(tag - line_start) + 1});
    if (sigil == '/') {
      if (open.empty()) error(tag, "'{{/" + name + "}}' closes no open section");
      if (open.back().name != name)
        error(tag, "'{{/" + name + "}}' closes section '" + open.back().name + "' opened at line " +
                       std::to_string(open.back().line));
      open.pop_back();
    }
    if (sigil == '>' && !partials.count(name)) error(tag, "unknown partial '" + name + "'");
    i = end + close.size();
  }
  if (!open.empty())
    throw SpecError(Location{file.string(), "", open.back().line, open.back().column},
                    "section '" + open.back().name + "' is never closed");
}

}  // namespace

TemplateSet::TemplateSet(std::string folder, const std::vector<std::string>& subfolders) : folder_(std::move(folder)) {
  mstch::config::escape = [](const std::string& s) { return s; };
  if (!fs::is_directory(folder_))
    throw SpecError(Location{folder_, "", 0, 0}, "the templates folder does not exist");
  std::vector<std::string> prefixes = {""};
  for (const auto& sub : subfolders) {
    if (!fs::is_directory(fs::path(folder_) / sub))
      throw SpecError(Location{(fs::path(folder_) / sub).string(), "", 0, 0}, "the templates folder does not exist");
    prefixes.push_back(sub + "/");
  }
  for (const auto& prefix : prefixes)
    for (const auto& entry : fs::directory_iterator(fs::path(folder_) / prefix)) {
      const fs::path p = entry.path();
      if (p.extension() != ".mustache" || !entry.is_regular_file()) continue;
      const std::string name = prefix + p.filename().string();
      templates_[name] = read_file(p);
      // Partials: every template whose name has no second extension ("banner.mustache").
      if (p.stem().extension().empty()) partials_[prefix + p.stem().string()] = templates_[name];
    }
  for (const auto& [name, text] : templates_) validate(fs::path(folder_) / name, text, partials_);
}

std::vector<std::string> TemplateSet::paths() const {
  std::vector<std::string> out;
  for (const auto& entry : templates_) out.push_back((fs::path(folder_) / entry.first).string());
  return out;
}

std::string TemplateSet::render(const std::string& name, mstch::map context) const {
  const auto it = templates_.find(name);
  if (it == templates_.end()) throw SpecError(Location{(fs::path(folder_) / name).string(), "", 0, 0}, "no such template");
  context["template"] = name;
  return mstch::render(it->second, context, partials_);
}

}  // namespace lawgen::emit
