// The bad-input corpus, bad_inputs/cases.txt, run on the real lawgen binary: every case ends
// within its time and memory limits with its exit code and a message naming file, key and
// problem, and a `generate` leaves the pre-populated output folder byte-identical.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "limited_process.hpp"

namespace {

namespace fs = std::filesystem;

struct Case {
  std::string name;
  std::string command;  // after "lawgen", with {placeholders}
  int exit_code = 2;
  std::vector<std::string> expected;  // texts the output must contain
};

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<Case> load_cases() {
  std::ifstream in(LAWGEN_BAD_INPUTS_DIR "/cases.txt");
  if (!in) throw std::runtime_error("cannot read " LAWGEN_BAD_INPUTS_DIR "/cases.txt");
  std::vector<Case> cases;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::string> fields;
    std::istringstream parts(line);
    for (std::string f; std::getline(parts, f, '|');) fields.push_back(trim(f));
    if (fields.size() < 4)
      throw std::runtime_error("cases.txt:" + std::to_string(number) + ": expected name | command | exit | text...");
    cases.push_back({fields[0], fields[1], std::stoi(fields[2]), {fields.begin() + 3, fields.end()}});
  }
  return cases;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void write(const fs::path& p, const std::string& content) { std::ofstream(p, std::ios::binary) << content; }

const fs::path kGenerated = fs::temp_directory_path() / ("lawgen_bad_inputs_" + std::to_string(::getpid()));

// Removes the generated inputs after the last test of the process.
class RemoveGeneratedInputs : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(kGenerated); }
};
::testing::Environment* const kCleanUp = ::testing::AddGlobalTestEnvironment(new RemoveGeneratedInputs);

// Inputs made at test time: too large, or not regular files, to be checked in.
const fs::path& generated_inputs() {
  static const fs::path dir = [] {
    const fs::path& d = kGenerated;
    fs::remove_all(d);
    fs::create_directories(d);
    const std::string base = read(LAWGEN_TEST_SPECS_DIR "/base.toml");  // its line 17: q = "u"
    const auto with_force = [&](const std::string& expr) {
      std::string s = base;
      const std::string force = "q = \"u\"";
      return s.replace(s.find(force), force.size(), "q = \"" + expr + "\"");
    };
    write(d / "deep_nesting.toml", with_force(std::string(10000, '(') + "u" + std::string(10000, ')')));
    std::string sum = "u";
    for (int i = 0; i < 500001; ++i) sum += "+u";  // 1 000 003 characters
    write(d / "long_expression.toml", with_force(sum));
    const size_t size = size_t{5} << 20;
    write(d / "big_file.toml", base + "#" + std::string(size - base.size() - 2, 'x') + "\n");
    std::string bad = base;
    bad.insert(bad.find("coordinates"), "title = \"m\xff\"\n");  // line 4
    write(d / "non_utf8.toml", bad);
    if (::mkfifo((d / "fifo.toml").c_str(), 0644) != 0) throw std::runtime_error("mkfifo failed");
    fs::create_symlink("/etc/passwd", d / "link.toml");
    write(d / "symlink_out.toml", base + "\n[laws]\nrecipes = [\"link.toml\"]\n");  // line 20
    write(d / "a_file", "not a folder\n");
    return d;
  }();
  return dir;
}

std::string substitute(std::string s, const std::string& key, const std::string& value) {
  for (size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
  return s;
}

// Every entry under `root` with its content ("" for a folder), to see any change at all.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> entries;
  for (const auto& e : fs::recursive_directory_iterator(root))
    entries[fs::relative(e.path(), root).generic_string()] = e.is_regular_file() ? read(e.path()) : "";
  return entries;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class BadInputCorpus : public ::testing::TestWithParam<Case> {};

TEST_P(BadInputCorpus, FailsCleanlyInTimeAndChangesNothing) {
  const Case& c = GetParam();
  const fs::path scratch = fs::temp_directory_path() / ("lawgen_bad_input_" + c.name + "_" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  const fs::path out = scratch / "out";
  fs::create_directories(out / "pvtol");
  write(out / "MANIFEST", "# Files written by lawgen\npvtol/plant.hpp\n");
  write(out / "pvtol" / "plant.hpp", "// a generated file from an earlier run\n");
  write(out / "notes.txt", "a file of the user's\n");
  const auto before = snapshot(out);

  std::string command = c.command;
  command = substitute(command, "{cases}", LAWGEN_BAD_INPUTS_DIR);
  if (command.find("{gen}") != std::string::npos) command = substitute(command, "{gen}", generated_inputs().string());
  command = substitute(command, "{pvtol}", LAWGEN_EXAMPLES_DIR "/pvtol/pvtol.toml");
  if (command.rfind("generate", 0) == 0 && command.find("--out") == std::string::npos) command += " --out {out}";
  command = substitute(command, "{out}", out.string());
  std::vector<std::string> args{LAWGEN_BINARY};
  std::istringstream words(command);
  for (std::string w; words >> w;) args.push_back(w == "\"\"" ? "" : w);  // "" is an empty argument

  const testproc::LimitedResult run = testproc::run_limited(args, scratch, {});
  const testproc::Result& r = run.result;
  const std::string output = r.out + r.err;
  ASSERT_FALSE(run.timed_out) << "lawgen " << command << ": still running after 20 s, killed";
  EXPECT_EQ(r.exit_code, c.exit_code) << "lawgen " << command << "\n" << output.substr(0, 2000);
  for (const auto& text : c.expected) EXPECT_NE(output.find(text), std::string::npos) << "missing '" << text << "' in:\n" << output.substr(0, 2000);
  if (c.exit_code == 2) {
    EXPECT_EQ(r.err.rfind("lawgen: error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.out, "") << "bad input printed results";
  }
  const auto after = snapshot(out);
  std::string changed;
  for (const auto& [path, content] : after)
    if (!before.count(path) || before.at(path) != content) changed += " " + path;
  for (const auto& [path, content] : before)
    if (!after.count(path)) changed += " " + path + " (removed)";
  EXPECT_EQ(changed, "") << "the output folder changed";
  fs::remove_all(scratch);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputCorpus, ::testing::ValuesIn(load_cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

TEST(BadInputCorpusTable, HasAtLeast45Cases) { EXPECT_GE(load_cases().size(), 45u); }

}  // namespace
