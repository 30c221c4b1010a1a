#include "emit/templates.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lawgen::emit {

namespace fs = std::filesystem;

TemplateSet::TemplateSet(std::string folder) : folder_(std::move(folder)) {
  mstch::config::escape = [](const std::string& s) { return s; };
  if (!fs::is_directory(folder_)) throw std::runtime_error("templates folder '" + folder_ + "' does not exist");
  // Partials: every template whose name has no second extension ("banner.mustache").
  for (const auto& entry : fs::directory_iterator(folder_)) {
    const fs::path p = entry.path();
    if (p.extension() == ".mustache" && p.stem().extension().empty()) partials_[p.stem().string()] = load(p.filename().string());
  }
}

std::string TemplateSet::load(const std::string& name) const {
  std::ifstream in(fs::path(folder_) / name, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read template '" + (fs::path(folder_) / name).string() + "'");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string TemplateSet::render(const std::string& name, mstch::map context) const {
  context["template"] = name;
  return mstch::render(load(name), context, partials_);
}

}  // namespace lawgen::emit
