// A malformed template is refused when loading, naming its file and line (exit 2, nothing
// written): mstch itself renders an unclosed section as nothing and an unknown partial as "".
#include <gtest/gtest.h>

#include "lawgen_process.hpp"

namespace {

using namespace lawgen_test;

struct Broken {
  std::string file, from, to, line, problem;
};

TEST(Templates, MalformedTemplateIsRefusedWithFileAndLine) {
  const fs::path dir = fresh_dir("templates");
  const std::vector<Broken> cases = {
      {"law.hpp.mustache", "{{#has_ctrl}}", "{{#has_ctrl}}{{#x}}", ":27:1:", "closes section 'x' opened at line 24"},
      {"law.hpp.mustache", "}  // namespace {{namespace}}", "{{#x}}}  // namespace {{namespace}}", ":", "section 'x' is never closed"},
      {"plant.hpp.mustache", "#pragma once", "{{/x}}#pragma once", ":11:1:", "'{{/x}}' closes no open section"},
      {"registry.hpp.mustache", "{{> banner}}", "{{> banner_typo}}", ":1:1:", "unknown partial 'banner_typo'"},
      {"banner.mustache", "{{version}}", "{{=<% %>=}}", ":1:", "delimiter changes"},
      {"report.md.mustache", "{{agrees}}", "{{agrees", ":", "never closed"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file + ": " + c.to);
    const fs::path templates = dir / "templates", out = dir / "out";
    fs::remove_all(templates);
    fs::copy(LAWGEN_TEMPLATES_DIR, templates, fs::copy_options::recursive);
    std::string text = read_file(templates / c.file);
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, c.from.size(), c.to);
    std::ofstream(templates / c.file, std::ios::binary) << text;
    const Result r = run_lawgen("generate " LAWGEN_EXAMPLES_DIR "/quadrotor/quadrotor.toml --templates " + templates.string() +
                                " --out " + out.string());
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(c.file + c.line), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.problem), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
