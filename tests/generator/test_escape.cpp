// Text from a spec never becomes C++, Markdown or LaTeX syntax: the escaping functions one by one,
// then hostile text through every string field of the quadrotor spec and its recipe into the
// shipped lawgen, whose headers must compile under the strict flags with code identical to the
// benign spec's, and whose report must keep its headings, table rows and balanced math.
#include <gtest/gtest.h>

#include <regex>

#include <algorithm>
#include <sstream>
#include <vector>

#include "emit/escape.hpp"
#include "lawgen_process.hpp"

namespace {

using namespace lawgen_test;
using lawgen::emit::cxx_comment;
using lawgen::emit::cxx_string;
using lawgen::emit::latex_math;
using lawgen::emit::markdown;

TEST(Escape, CxxCommentKeepsEverythingOnOneInertLine) {
  EXPECT_EQ(cxx_comment("plain text, é θ"), "plain text, é θ");
  EXPECT_EQ(cxx_comment("g\nstatic int injected = 1;\n//"), "g\\nstatic int injected = 1;\\n//");
  EXPECT_EQ(cxx_comment("a\rb\tc\x1b"), "a\\rb\\tc\\x1b");
  EXPECT_EQ(cxx_comment("ends in \\"), "ends in \\x5c");
  EXPECT_EQ(cxx_comment("ends in \\  "), "ends in \\x5c");
  EXPECT_EQ(cxx_comment("a\\b */ /* ok"), "a\\b */ /* ok");
  EXPECT_EQ(cxx_comment("trigraph ?\?/"), "trigraph ?\\?/");
}

TEST(Escape, CxxStringHoldsExactlyTheBytes) {
  EXPECT_EQ(cxx_string("pvtol"), "\"pvtol\"");
  EXPECT_EQ(cxx_string("a\"b\\c\nd\re\tf"), "\"a\\\"b\\\\c\\nd\\re\\tf\"");
  EXPECT_EQ(cxx_string(std::string("\x01") + "2"), "\"\\0012\"");  // octal: no digit swallowed
  EXPECT_EQ(cxx_string("?\?/ ?\?="), "\"?\\?/ ?\\?=\"");
  EXPECT_EQ(cxx_string("é"), "\"é\"");
}

TEST(Escape, MarkdownStartsNothing) {
  EXPECT_EQ(markdown("x2' = v1, y2' = v2 (rank 1 < 2)"), "x2' = v1, y2' = v2 (rank 1 &lt; 2)");
  EXPECT_EQ(markdown("# heading"), "\\# heading");
  EXPECT_EQ(markdown("a | b * c _ d [e](f) `g` $h$ ~i~ <b> & \\"),
            "a \\| b \\* c \\_ d \\[e\\](f) \\`g\\` \\$h\\$ \\~i\\~ &lt;b&gt; &amp; \\\\");
  EXPECT_EQ(markdown("line\n# two\r\n- three"), "line \\# two  - three");
  EXPECT_EQ(markdown("- item"), "\\- item");
  EXPECT_EQ(markdown("12. item"), "12\\. item");
  EXPECT_EQ(markdown("{{title}} é"), "{{title}} é");
}

// Unescaped braces of a LaTeX fragment balance.
bool balanced(const std::string& tex) {
  int depth = 0;
  for (size_t i = 0; i < tex.size(); ++i) {
    if (tex[i] == '\\') ++i;
    else if (tex[i] == '{') ++depth;
    else if (tex[i] == '}' && --depth < 0) return false;
  }
  return depth == 0;
}

TEST(Escape, LatexMathCannotLeaveItsSpan) {
  EXPECT_EQ(latex_math("\\frac{m \\dot{y}^{2}}{2}"), "\\frac{m \\dot{y}^{2}}{2}");
  EXPECT_EQ(latex_math("\\left|s\\right| + |x|"), "\\left\\vert s\\right\\vert  + \\vert x\\vert ");
  EXPECT_EQ(latex_math("a$b%c#d&e"), "a\\$b\\%c\\#d\\&e");
  EXPECT_EQ(latex_math("}{x"), "\\}\\{x");
  EXPECT_EQ(latex_math("x\\"), "x\\backslash ");
  EXPECT_EQ(latex_math("a\nb"), "a b");
  for (const std::string s : {"{{", "}}", "\\{ { \\} }}", "\\text{a}}{", "$\\$\\"}) EXPECT_TRUE(balanced(latex_math(s))) << s;
}

// --- Hostile text through the shipped lawgen ---------------------------------------------------

const std::string kHostile =
    "x\"y\\z\n#define injected 1\nstatic int injected = 1; 'q' */ /* $(rm -rf ~) ?\?/ % {{title}} "
    "\\ { } $ & # ^ _ ~ % | * _ [ ] < > é θ\r\n# heading\n- item\n| a | b |\n\\";
const std::string kHostileLatex = "F_1 } { $ % # & \\text{é} | \\";

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else out += c;
  }
  return out + "\"";
}

void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// The quadrotor example copied to `dir`, with `text` in every string field that reaches output.
void write_spec(const fs::path& dir, const std::string& text, const std::string& latex) {
  fs::create_directories(dir / "recipes");
  std::string spec = read_file(LAWGEN_EXAMPLES_DIR "/quadrotor/quadrotor.toml");
  std::string recipe = read_file(LAWGEN_EXAMPLES_DIR "/quadrotor/recipes/flat_backstepping.toml");
  const std::string t = toml_string(text);
  replace_once(spec, "title = \"Planar quadrotor with two rotor thrusts\"", "title = " + t);
  replace_once(spec, "description = \"mass\"", "description = " + t);
  replace_once(spec, "F1 = \"F_1\"", "F1 = " + toml_string(latex));
  replace_once(recipe, "title = \"Backstepping on the flat outputs (x, y), thrust extended twice\"",
               "title = " + t + "\nreport = " + t + "\nreport_title = " + t);
  replace_once(recipe, "description = \"shift of the thrust away from its singular value 0\"", "description = " + t);
  replace_once(recipe, "title = \"Two integrators in front of the thrust\"", "title = " + t);
  replace_once(recipe, "title = \"Backstepping on the vertical chain\"", "title = " + t);
  std::ofstream(dir / "quadrotor.toml", std::ios::binary) << spec;
  std::ofstream(dir / "recipes" / "flat_backstepping.toml", std::ios::binary) << recipe;
}

// What the compiler sees of a header, with the text of string literals taken out: lines spliced
// at backslash-newline (as translation phase 2 does), comments removed, literals emptied.
std::string code_part(const std::string& source) {
  std::string spliced;
  for (size_t i = 0; i < source.size(); ++i) {
    if (source[i] == '\\') {
      size_t j = i + 1;
      while (j < source.size() && (source[j] == ' ' || source[j] == '\t')) ++j;
      if (j < source.size() && source[j] == '\n') {
        i = j;
        continue;
      }
    }
    spliced += source[i];
  }
  std::string out;
  for (size_t i = 0; i < spliced.size(); ++i) {
    if (spliced.compare(i, 2, "//") == 0) {
      i = spliced.find('\n', i);
      if (i == std::string::npos) break;
      out += '\n';
    } else if (spliced.compare(i, 2, "/*") == 0) {
      const size_t end = spliced.find("*/", i + 2);
      if (end == std::string::npos) return out + "/* never closed";
      i = end + 1;
    } else if (spliced[i] == '"' || spliced[i] == '\'') {
      const char quote = spliced[i];
      out += quote;
      for (++i; i < spliced.size() && spliced[i] != quote; ++i)
        if (spliced[i] == '\\') ++i;
      out += quote;
    } else {
      out += spliced[i];
    }
  }
  return out;
}

int count_lines_starting(const std::string& text, char c) {
  int n = 0;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) n += !line.empty() && line[0] == c;
  return n;
}

// The cells of every table row: unescaped '|' per line.
std::vector<int> table_shape(const std::string& markdown_text) {
  std::vector<int> shape;
  std::istringstream in(markdown_text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] != '|') continue;
    int bars = 0;
    for (size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '\\') ++i;
      else bars += line[i] == '|';
    }
    shape.push_back(bars);
  }
  return shape;
}

// The code with the fingerprint macro's value masked: it is a hash of the spec's bytes, so it
// differs with any text, and is data (a number), not code the text could shape.
std::string without_fingerprint(const std::string& code) {
  static const std::regex value("(_FINGERPRINT) 0x[0-9a-f]{16}ULL");
  return std::regex_replace(code, value, "$1 0x_ULL");
}

TEST(EscapeThroughLawgen, HostileSpecTextIsInertInHeadersAndReport) {
  const fs::path dir = fresh_dir("escape");
  write_spec(dir / "benign", "benign", "F_1");
  write_spec(dir / "hostile", kHostile, kHostileLatex);
  for (const std::string which : {"benign", "hostile"}) {
    const Result r = run_lawgen("generate " + (dir / which / "quadrotor.toml").string() + " --out " + (dir / which / "out").string());
    ASSERT_EQ(r.code, 0) << which << ": " << r.output;
  }
  const auto benign = read_tree(dir / "benign" / "out"), hostile = read_tree(dir / "hostile" / "out");
  ASSERT_EQ(benign.size(), hostile.size());
  for (const auto& [path, text] : hostile) {
    SCOPED_TRACE(path);
    if (path.size() > 4 && path.compare(path.size() - 4, 4, ".hpp") == 0) {
      EXPECT_EQ(without_fingerprint(code_part(text)), without_fingerprint(code_part(benign.at(path))))
          << "spec text changed the code of " << path;
      EXPECT_EQ(code_part(text).find("injected"), std::string::npos);
    }
  }
  EXPECT_NE(hostile.at("quadrotor/laws/flat_bs.hpp").find("rm -rf"), std::string::npos) << "the text must still be there";

  // The headers compile under the strict flags of the generated_headers_compile_strict tests.
  const Result compiled = run_command(std::string(LAWGEN_TEST_CXX) +
                                      " -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion"
                                      " -Wshadow -Wdouble-promotion -Wold-style-cast -Wuseless-cast -Wcast-qual -Wundef"
                                      " -Werror -DLAWGEN_TEST_SCALAR=double -I" +
                                      (dir / "hostile" / "out").string() + " " + LAWGEN_INSTANTIATE_SOURCE);
  EXPECT_EQ(compiled.code, 0) << compiled.output;

  const std::string& report = hostile.at("report/derivation.md");
  const std::string& plain = benign.at("report/derivation.md");
  EXPECT_EQ(count_lines_starting(report, '#'), count_lines_starting(plain, '#')) << "an extra heading";
  EXPECT_EQ(count_lines_starting(report, '-'), count_lines_starting(plain, '-')) << "an extra list item";
  EXPECT_EQ(table_shape(report), table_shape(plain)) << "an extra table row or cell";
  EXPECT_EQ(std::count(report.begin(), report.end(), '\n'), std::count(plain.begin(), plain.end(), '\n'));
  EXPECT_EQ(report.find("<b"), std::string::npos);
  EXPECT_EQ(report.find("\r"), std::string::npos);
  // Every $$ ... $$ line, where the hostile LaTeX spelling of F1 lands, is balanced and closed.
  std::istringstream in(report);
  int math_lines = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, 3, "$$ ") != 0) continue;
    ++math_lines;
    ASSERT_GE(line.size(), 6u);
    EXPECT_EQ(line.substr(line.size() - 3), " $$") << line;
    const std::string inner = line.substr(3, line.size() - 6);
    EXPECT_TRUE(balanced(inner)) << line;
    for (size_t i = 0; i < inner.size(); ++i) {
      if (inner[i] == '\\') ++i;
      else EXPECT_TRUE(inner[i] != '$' && inner[i] != '%' && inner[i] != '|') << line;
    }
  }
  EXPECT_GT(math_lines, 0);
  EXPECT_NE(report.find("F_1 \\} \\{ \\$"), std::string::npos) << "the hostile spelling did not reach the math";
}

TEST(EscapeThroughLawgen, NamesThatAreNotIdentifiersAreRejected) {
  const fs::path dir = fresh_dir("names");
  const std::string base = read_file(LAWGEN_TEST_SPECS_DIR "/base.toml");
  for (const std::string bad : {"a;b", "a b", "é", "a\"b", "a-b"}) {
    for (const std::string key : {"plant", "parameter"}) {
      SCOPED_TRACE(key + " " + bad);
      std::string spec = base;
      if (key == "plant") replace_once(spec, "name = \"mass\"", "name = " + toml_string(bad));
      else replace_once(spec, "k = 0.5", toml_string(bad) + " = 0.5");
      std::ofstream(dir / "spec.toml", std::ios::binary) << spec;
      const fs::path out = dir / "out";
      const Result r = run_lawgen("generate " + (dir / "spec.toml").string() + " --out " + out.string());
      EXPECT_EQ(r.code, 2) << r.output;
      EXPECT_NE(r.output.find("spec.toml:"), std::string::npos) << r.output;
      EXPECT_FALSE(fs::exists(out));
    }
  }
  // A law name, in a copy of the quadrotor's recipe.
  write_spec(dir / "law", "t", "F_1");
  std::string recipe = read_file(dir / "law" / "recipes" / "flat_backstepping.toml");
  replace_once(recipe, "name = \"flat_bs\"", "name = \"a;b\"");
  std::ofstream(dir / "law" / "recipes" / "flat_backstepping.toml", std::ios::binary) << recipe;
  const Result r = run_lawgen("generate " + (dir / "law" / "quadrotor.toml").string() + " --out " + (dir / "law" / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("not a valid law name"), std::string::npos) << r.output;
}

}  // namespace
