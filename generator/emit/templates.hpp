// The target-language text of every generated file lives in templates/ (mustache, rendered with
// mstch); the engine only computes. A TemplateSet loads every template of one folder and of the
// subfolders asked for, named "c99/law.h.mustache" (those whose name has no second extension,
// "banner.mustache", "c99/function.mustache", are also partials, "banner", "c99/function"), and validates each when
// loading: sections balanced and closed with their own name, every partial known, no delimiter
// change; a malformed template is a SpecError naming its file and line. Values are inserted
// verbatim: text from specs reaches templates only as escape.hpp's per-context forms
// ({{title.cxx_comment}}, {{title.markdown}}, ...), chosen by the template.
#pragma once

#include <mstch/mstch.hpp>

#include <map>
#include <string>
#include <vector>

namespace lawgen::emit {

class TemplateSet {
 public:
  explicit TemplateSet(std::string folder, const std::vector<std::string>& subfolders = {});

  // Renders `name` (e.g. "law.hpp.mustache"); `context` gets "template" = name for the banner.
  std::string render(const std::string& name, mstch::map context) const;

  const std::string& folder() const { return folder_; }
  // The path of every template loaded (what a generation depends on besides its sources).
  std::vector<std::string> paths() const;

 private:
  std::string folder_;
  std::map<std::string, std::string> templates_;  // file name -> text
  std::map<std::string, std::string> partials_;   // "banner" -> text
};

}  // namespace lawgen::emit
