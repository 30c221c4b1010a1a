// A malformed template is refused when loading, naming its file and line (exit 2, nothing
// written): mstch itself renders an unclosed section as nothing and an unknown partial as "".
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "lawgen_process.hpp"

namespace {

using namespace lawgen_test;

// `line` and `problem` may say {L}, the line of the edit, and {E}, the line where `end` first
// follows it: the expectations follow the shipped templates as they change.
struct Broken {
  std::string file, from, to, line, problem, end;
};

int line_of(const std::string& text, size_t at) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

int column_of(const std::string& text, size_t at) {
  const size_t newline = text.rfind('\n', at == 0 ? 0 : at - 1);
  return static_cast<int>(newline == std::string::npos || at == 0 ? at + 1 : at - newline);
}

// {L}: the edited line, {E} and {C}: the line and column of the section's end.
std::string with_lines(std::string s, int edit, int end, int end_column = 1) {
  for (const auto& [key, value] : {std::pair<std::string, int>{"{L}", edit}, {"{E}", end}, {"{C}", end_column}})
    for (size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), std::to_string(value));
  return s;
}

TEST(Templates, MalformedTemplateIsRefusedWithFileAndLine) {
  const fs::path dir = fresh_dir("templates");
  const std::vector<Broken> cases = {
      {"law.hpp.mustache", "{{#has_ctrl}}", "{{#has_ctrl}}{{#x}}", ":{E}:{C}:", "closes section 'x' opened at line {L}",
       "{{/has_ctrl}}"},
      {"law.hpp.mustache", "}  // namespace {{namespace}}", "{{#x}}}  // namespace {{namespace}}", ":",
       "section 'x' is never closed", ""},
      {"plant.hpp.mustache", "#pragma once", "{{/x}}#pragma once", ":{L}:1:", "'{{/x}}' closes no open section", ""},
      {"registry.hpp.mustache", "{{> banner}}", "{{> banner_typo}}", ":{L}:1:", "unknown partial 'banner_typo'", ""},
      {"banner.mustache", "{{version}}", "{{=<% %>=}}", ":{L}:", "delimiter changes", ""},
      {"report.md.mustache", "{{agrees}}", "{{agrees", ":", "never closed", ""},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file + ": " + c.to);
    const fs::path templates = dir / "templates", out = dir / "out";
    fs::remove_all(templates);
    fs::copy(LAWGEN_TEMPLATES_DIR, templates, fs::copy_options::recursive);
    std::string text = read_file(templates / c.file);
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos);
    const size_t end = c.end.empty() ? at : text.find(c.end, at + c.from.size());
    ASSERT_NE(end, std::string::npos);
    const std::string line = with_lines(c.line, line_of(text, at), line_of(text, end), column_of(text, end));
    const std::string problem = with_lines(c.problem, line_of(text, at), line_of(text, end));
    text.replace(at, c.from.size(), c.to);
    std::ofstream(templates / c.file, std::ios::binary) << text;
    const Result r = run_lawgen("generate " LAWGEN_EXAMPLES_DIR "/quadrotor/quadrotor.toml --templates " + templates.string() +
                                " --out " + out.string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(c.file + line), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(problem), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
