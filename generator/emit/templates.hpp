// The target-language text of every generated file lives in templates/ (mustache, rendered with
// mstch); the engine only computes. A TemplateSet loads a template and the partials it uses
// (banner, function, ...) from one folder. Values are inserted verbatim: code is not HTML.
#pragma once

#include <mstch/mstch.hpp>

#include <map>
#include <string>

namespace lawgen::emit {

class TemplateSet {
 public:
  explicit TemplateSet(std::string folder);

  // Renders `name` (e.g. "law.hpp.mustache"); `context` gets "template" = name for the banner.
  std::string render(const std::string& name, mstch::map context) const;

  const std::string& folder() const { return folder_; }

 private:
  std::string load(const std::string& name) const;

  std::string folder_;
  std::map<std::string, std::string> partials_;
};

}  // namespace lawgen::emit
