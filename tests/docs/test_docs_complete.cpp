// The reference pages in docs/ against what the code accepts: every key that lawgen's TOML readers
// or lawrun's scenario reader can read appears in backticks on docs/spec.md or docs/scenario.md,
// and every option the shipped lawgen, lawsim and lawrun list in --help appears in backticks on
// docs/cli.md. A key or an option added without documentation fails here.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every `code span` of a Markdown page (fenced blocks are not spans and are skipped).
std::set<std::string> code_spans(const std::string& page) {
  std::set<std::string> spans;
  std::istringstream lines(page);
  bool fenced = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("```", 0) == 0 || line.find("  ```") != std::string::npos) {
      fenced = !fenced;
      continue;
    }
    if (fenced) continue;
    for (size_t open = line.find('`'); open != std::string::npos;) {
      const size_t close = line.find('`', open + 1);
      if (close == std::string::npos) break;
      spans.insert(line.substr(open + 1, close - open - 1));
      open = line.find('`', close + 1);
    }
  }
  return spans;
}

// A key is documented by a span that is the key itself or its table header: `key`, `[key]`,
// `[[key]]`, `[parent.key]`.
bool documents_key(const std::set<std::string>& spans, const std::string& key) {
  for (const auto& s : spans) {
    if (s == key || s == "[" + key + "]" || s == "[[" + key + "]]") return true;
    const std::string tail = "." + key + "]";
    if (s.size() > tail.size() + 1 && s.front() == '[' && s.compare(s.size() - tail.size(), tail.size(), tail) == 0)
      return true;
  }
  return false;
}

bool is_identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// The keys a reader asks for: the string literal right after each of `calls` (a method call
// `.string(` or a helper's leading arguments `gain_list(c, t, `), in every .cpp of `folder`, with
// the file each was found in. A plain search rather than std::regex: this runs in a few ms, also
// under the sanitizers.
std::map<std::string, std::string> keys_read(const fs::path& folder, const std::vector<std::string>& calls) {
  std::map<std::string, std::string> keys;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.path().extension() != ".cpp") continue;
    const std::string text = slurp(entry.path());
    for (const auto& call : calls) {
      const std::string opening = call + "\"";
      for (size_t at = text.find(opening); at != std::string::npos; at = text.find(opening, at + 1)) {
        // `read(` must not be the tail of another name (`thread(`); `.x(` and `->x(` are whole.
        if (is_identifier_char(call.front()) && at > 0 && (is_identifier_char(text[at - 1]) || text[at - 1] == ':'))
          continue;
        size_t end = at + opening.size();
        while (end < text.size() && is_identifier_char(text[end])) ++end;
        if (end == at + opening.size() || end >= text.size() || text[end] != '"') continue;  // not a plain key
        keys.emplace(text.substr(at + opening.size(), end - at - opening.size()),
                     fs::relative(entry.path(), LAWGEN_SOURCE_DIR).string());
      }
    }
  }
  return keys;
}

// `.name(` and `->name(` for each accessor name.
std::vector<std::string> accessor_calls(const std::vector<std::string>& names) {
  std::vector<std::string> calls;
  for (const auto& n : names) {
    calls.push_back("." + n + "(");
    calls.push_back("->" + n + "(");
  }
  return calls;
}

void expect_documented(const std::map<std::string, std::string>& keys, const fs::path& page) {
  const auto spans = code_spans(slurp(page));
  for (const auto& [key, file] : keys)
    EXPECT_TRUE(documents_key(spans, key)) << "key '" << key << "' (read in " << file << ") is not in " << page.filename()
                                           << " as `" << key << "`";
}

TEST(DocsComplete, EveryGeneratorKeyIsInSpecMd) {
  // TomlTable's accessors that take a key (generator/spec/toml_table.hpp), and the helpers that
  // read a key they are given (step_support.cpp, document_claims.cpp, thesis_comparison.cpp,
  // steps_lqr.cpp).
  std::vector<std::string> calls = accessor_calls({"string", "optional_string", "text", "number", "optional_number",
                                                   "integer", "boolean", "strings", "numbers", "string_lists",
                                                   "number_lists", "table", "optional_table", "tables", "accept", "has"});
  for (const char* helper : {"symbols_list(c, t, ", "gain_list(c, t, ", "parsed_list(c, ", "read_map(", "read(", "weight(t, "})
    calls.push_back(helper);
  auto keys = keys_read(fs::path(LAWGEN_SOURCE_DIR) / "generator", calls);
  ASSERT_GT(keys.size(), 100u) << "the patterns no longer find the readers' keys";
  // Keys read through a variable, which no pattern sees:
  keys.emplace("q_matrix", "steps_lqr.cpp: weight() reads key + \"_matrix\"");
  keys.emplace("r_matrix", "steps_lqr.cpp: weight() reads key + \"_matrix\"");
  keys.emplace("published", "thesis_comparison.cpp: a claim's printed text under [source]");
  keys.emplace("expression", "document_claims.cpp: check_text's text(check == ... ? \"expression\" : ...)");
  keys.emplace("acceleration", "document_claims.cpp: check_text's text(check == ... ? ... : \"acceleration\")");
  expect_documented(keys, fs::path(LAWGEN_SOURCE_DIR) / "docs" / "spec.md");
}

TEST(DocsComplete, EveryScenarioKeyIsInScenarioMd) {
  // lawrun::Table's accessors that take a key (runtime/lawrun/scenario/scenario_parse.hpp), and
  // parse_run's positive(key, default), parse_roles' pair(key), parse_points(table, key, file).
  std::vector<std::string> calls = accessor_calls({"string", "optional_string", "number", "number_or", "integer",
                                                   "integer_or", "numbers", "strings", "table", "optional_table",
                                                   "tables", "has"});
  for (const char* helper : {"positive(", "pair(", "parse_points(t, ", "parse_points(*plots, "}) calls.push_back(helper);
  const auto keys = keys_read(fs::path(LAWGEN_SOURCE_DIR) / "runtime" / "lawrun" / "scenario", calls);
  ASSERT_GT(keys.size(), 40u) << "the patterns no longer find the scenario reader's keys";
  expect_documented(keys, fs::path(LAWGEN_SOURCE_DIR) / "docs" / "scenario.md");
}

// The options an executable's --help lists: the words "--name" that begin an option line.
std::set<std::string> options_listed(const std::vector<std::string>& command) {
  const testproc::Result r = testproc::run(command);
  EXPECT_EQ(r.exit_code, 0) << command.front() << " --help: " << r.err;
  std::set<std::string> options;
  const std::regex line(R"re(^ +(?:-[a-zA-Z],)?(--[a-z][a-z0-9-]*))re");
  std::istringstream lines(r.out);
  for (std::string l; std::getline(lines, l);)
    if (std::smatch m; std::regex_search(l, m, line)) options.insert(m[1]);
  return options;
}

// An option is documented by a span that begins with it: `--out`, `--out DIR`, `--set name=value`.
bool documents_option(const std::set<std::string>& spans, const std::string& option) {
  return std::any_of(spans.begin(), spans.end(), [&](const std::string& s) {
    return s.rfind(option, 0) == 0 && (s.size() == option.size() || s[option.size()] == ' ' || s[option.size()] == '=');
  });
}

TEST(DocsComplete, EveryOptionOfTheShippedToolsIsInCliMd) {
  const auto spans = code_spans(slurp(fs::path(LAWGEN_SOURCE_DIR) / "docs" / "cli.md"));
  const std::vector<std::vector<std::string>> helps{
      {LAWGEN_EXE, "--help"},          {LAWGEN_EXE, "generate", "--help"}, {LAWGEN_EXE, "check", "--help"},
      {LAWSIM_EXE, "--help"},          {LAWRUN_EXE, "--help"},             {LAWRUN_EXE, "merge", "--help"}};
  size_t total = 0;
  for (const auto& command : helps) {
    const auto options = options_listed(command);
    total += options.size();
    for (const auto& option : options)
      EXPECT_TRUE(documents_option(spans, option)) << "option " << option << " of '" << fs::path(command[0]).filename().string()
                                                   << (command.size() > 2 ? " " + command[1] : "") << "' is not in cli.md";
  }
  EXPECT_GT(total, 40u) << "the --help pages no longer parse as option lists";
}

// The README's benchmark figures (the "0.97x" and "166x" of its Benchmarks section) are the
// measured run's: each must be in docs/benchmarks.md, which bench/run.sh's table fills.
TEST(DocsComplete, TheReadmesBenchmarkRatiosAreTheMeasuredRunsTable) {
  const std::string readme = slurp(fs::path(LAWGEN_SOURCE_DIR) / "README.md");
  const std::string benchmarks = slurp(fs::path(LAWGEN_SOURCE_DIR) / "docs" / "benchmarks.md");
  const size_t from = readme.find("## Benchmarks"), to = readme.find("\n## ", from + 1);
  ASSERT_NE(from, std::string::npos);
  const std::string section = readme.substr(from, to - from);
  const std::regex ratio(R"(\b\d+(\.\d+)?x\b)");
  int found = 0;
  for (auto it = std::sregex_iterator(section.begin(), section.end(), ratio); it != std::sregex_iterator(); ++it, ++found)
    EXPECT_NE(benchmarks.find(it->str()), std::string::npos) << it->str() << " is not in docs/benchmarks.md";
  EXPECT_GE(found, 5) << "the README quotes the headline ratios";
}

}  // namespace
