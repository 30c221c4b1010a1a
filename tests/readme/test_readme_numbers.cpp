// The README's numbers come from results: every row of numbers.tsv reruns the shipped lawsim and
// checks that README.md quotes the number it gives, in the row's phrase.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "json_parse.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

struct Row {
  int line = 0;
  std::string phrase, format, field;
  std::vector<std::string> args;
};

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep))
    if (!item.empty() || sep == '\t') out.push_back(item);
  return out;
}

std::vector<Row> rows() {
  std::ifstream in(fs::path(README_NUMBERS));
  std::vector<Row> out;
  int n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    const auto cols = split(line, '\t');
    if (cols.size() != 4) throw std::runtime_error(fmt::format("numbers.tsv:{}: expected 4 tab-separated columns", n));
    out.push_back({n, cols[0], cols[1], cols[2], split(cols[3], ' ')});
  }
  return out;
}

// "7·10⁻⁴": one significant digit and a superscript exponent, as the README writes small numbers.
std::string scientific(double v) {
  static const char* kSuper[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  const std::string e = fmt::format("{:.0e}", v);  // "7e-04"
  const auto k = e.find('e');
  const int exponent = std::stoi(e.substr(k + 1));
  std::string sup = exponent < 0 ? "⁻" : "";
  for (const char c : std::to_string(std::abs(exponent))) sup += kSuper[c - '0'];
  return e.substr(0, k) + "·10" + sup;
}

std::string formatted(double v, const std::string& format) {
  if (format == "sci") return scientific(v);
  return fmt::format(fmt::runtime("{:" + format + "}"), v);
}

// README.md with every run of whitespace (line breaks included) as one space.
std::string readme_text() {
  std::ifstream in(fs::path(README_PATH));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string out;
  for (const char c : ss.str()) {
    const bool space = c == ' ' || c == '\n' || c == '\t';
    if (space && (out.empty() || out.back() == ' ')) continue;
    out += space ? ' ' : c;
  }
  return out;
}

const testjson::Value& at(const testjson::Value& v, const std::string& dotted) {
  const testjson::Value* p = &v;
  for (const auto& key : split(dotted, '.')) p = &(*p)[key];
  return *p;
}

TEST(ReadmeNumbers, EveryQuotedNumberIsWhatTheShippedLawsimGives) {
  const auto table = rows();
  ASSERT_GE(table.size(), 10u);
  const std::string readme = readme_text();
  for (const auto& row : table) {
    std::vector<std::string> command{LAWSIM_EXE};
    command.insert(command.end(), row.args.begin(), row.args.end());
    command.push_back("--json");
    const testproc::Result r = testproc::run(command);
    ASSERT_LE(r.exit_code, 1) << "numbers.tsv:" << row.line << ": " << r.err;
    const testjson::Value doc = testjson::parse(r.out);
    const testjson::Value& v = at(doc, row.field);
    ASSERT_EQ(v.kind, testjson::Value::Kind::kNumber) << "numbers.tsv:" << row.line << ": " << row.field;
    const std::string quoted = fmt::format(fmt::runtime(row.phrase), formatted(v.number, row.format));
    EXPECT_NE(readme.find(quoted), std::string::npos)
        << "numbers.tsv:" << row.line << ": README.md does not say \"" << quoted << "\" (lawsim gives " << v.number << ")";
  }
}

// The entries of a corpus table: its lines that are neither empty nor comments.
size_t entries(const char* table) {
  std::ifstream in(table);
  size_t n = 0;
  for (std::string line; std::getline(in, line);) n += !line.empty() && line[0] != '#';
  return n;
}

TEST(ReadmeNumbers, TheHostileInputCorporaHaveTheSizesTheReadmeSays) {
  const std::string readme = readme_text();
  const std::string lawgen = std::to_string(entries(LAWGEN_BAD_INPUTS)) + " bad specs, recipes and command lines";
  const std::string lawrun = "and " + std::to_string(entries(LAWRUN_BAD_SCENARIOS)) + " for lawrun";  // whitespace folded
  EXPECT_NE(readme.find(lawgen), std::string::npos) << "README.md does not say \"" << lawgen << "\"";
  EXPECT_NE(readme.find(lawrun), std::string::npos) << "README.md does not say \"" << lawrun << "\"";
}

TEST(ReadmeNumbers, TheSmallNumberFormatIsTheReadmes) {
  EXPECT_EQ(scientific(7.2024e-4), "7·10⁻⁴");
  EXPECT_EQ(scientific(7.6987e-8), "8·10⁻⁸");
  EXPECT_EQ(scientific(3.2e12), "3·10¹²");
}

}  // namespace
