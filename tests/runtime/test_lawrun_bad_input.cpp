// lawrun on bad input, as a user runs it: the real binary on every case of the corpus in
// bad_scenarios/ (expected.tsv lists each with a part of its error line) and on bad files and
// folders made here (a device, a FIFO, an oversized file, --out a file). Each must end within a
// wall-clock limit and an address-space limit, with exit status 2, one error line naming the
// file, line and key, and an existing output folder left exactly as it was.

#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

using testproc::read_file;

const fs::path kCorpus = LAWRUN_BAD_SCENARIOS;

struct Case {
  std::string file;
  std::string expected;  // a part of the error line
};

// For gtest's messages: the case's file rather than its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << c.file; }

std::vector<Case> corpus() {
  std::vector<Case> cases;
  std::ifstream in(kCorpus / "expected.tsv");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    cases.push_back({line.substr(0, tab), tab == std::string::npos ? "" : line.substr(tab + 1)});
  }
  return cases;
}

// Every path under `folder` with its type and content, in order: equal snapshots are equal trees.
std::string snapshot(const fs::path& folder) {
  std::map<std::string, std::string> entries;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    const std::string name = fs::relative(entry.path(), folder).string();
    entries[name] = entry.is_regular_file() ? "file:" + read_file(entry.path()) : "other";
  }
  std::string text;
  for (const auto& [name, content] : entries) text += name + "\n" + content + "\n";
  return text;
}

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

class LawrunBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lawrun-bad-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    // The output of an earlier run, which lawrun would replace.
    fs::create_directories(out() / "runs" / "old");
    write_file(out() / ".lawrun-output", "written by lawrun\n");
    write_file(out() / "report.md", "# the previous report\n");
    write_file(out() / "runs" / "old" / "law__dopri5.csv", "t,x\n0,1\n");
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  fs::path out() const { return dir_ / "out"; }

  // lawrun with `args`, killed after a minute, with 2 GiB of address space (a file that made it
  // allocate without bound fails rather than swap). AddressSanitizer reserves terabytes of
  // address space, so its builds go without the memory limit.
  testproc::Result run(const std::vector<std::string>& args, bool plots = false) {
    std::vector<std::string> command;
#if !defined(__SANITIZE_ADDRESS__)
    command = {"/usr/bin/prlimit", "--as=2147483648", "--"};
#endif
    command.insert(command.end(), {"/usr/bin/timeout", "--signal=KILL", "60", LAWRUN_EXE, "--derivation",
                                   LAWRUN_DERIVATION, "--jobs", "1"});
    if (!plots) command.emplace_back("--no-plots");
    command.insert(command.end(), args.begin(), args.end());
    return testproc::run(command, dir_);
  }

  // Expects lawrun `args` to be rejected with one error line containing `part`, and nothing in
  // the test's folder to change (`out()` nor anything beside it).
  void expect_rejected(const std::vector<std::string>& args, const std::string& part, bool plots = false) {
    const std::string before = snapshot(dir_);
    const testproc::Result r = run(args, plots);
    EXPECT_EQ(r.exit_code, 2) << "(137: killed by the time limit) " << r.err;
    EXPECT_EQ(r.err.rfind("lawrun: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' not in: " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(snapshot(dir_), before) << "bad input must not write anything";
  }

  fs::path dir_;
};

class LawrunBadScenario : public LawrunBadInput, public ::testing::WithParamInterface<Case> {};

TEST_P(LawrunBadScenario, IsRejectedWithItsErrorAndNothingWritten) {
  expect_rejected({(kCorpus / GetParam().file).string(), "--out", out().string()}, GetParam().expected);
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  std::string name = info.param.file.substr(0, info.param.file.find('.'));
  std::replace_if(name.begin(), name.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, LawrunBadScenario, ::testing::ValuesIn(corpus()), case_name);

TEST(LawrunBadScenarioCorpus, ListsEveryCaseAndHasEnoughOfThem) {
  std::vector<std::string> listed;
  for (const auto& c : corpus()) listed.push_back(c.file);
  std::vector<std::string> present;
  for (const auto& entry : fs::directory_iterator(kCorpus)) {
    if (entry.path().filename() != "expected.tsv") present.push_back(entry.path().filename().string());
  }
  std::sort(listed.begin(), listed.end());
  std::sort(present.begin(), present.end());
  EXPECT_EQ(listed, present);
  EXPECT_GE(listed.size(), 25u);
  for (const auto& c : corpus()) {
    // file:line:column, or the file alone where there is no line (a folder).
    EXPECT_EQ(c.expected.rfind(c.file + ":", 0), 0u) << c.file << ": " << c.expected;
  }
}

const std::string kGood = (kCorpus / "unknown_key.toml").string();  // fails only at its parse

TEST_F(LawrunBadInput, ADeviceIsNoScenarioFile) {
  expect_rejected({"/dev/zero", "--out", out().string()}, "/dev/zero: cannot read the scenario file: not a regular file");
}

TEST_F(LawrunBadInput, AFifoIsNoScenarioFileAndOpeningItDoesNotWait) {
  const fs::path fifo = dir_ / "scenarios.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_rejected({fifo.string(), "--out", out().string()}, "scenarios.fifo: cannot read the scenario file: not a regular file");
}

TEST_F(LawrunBadInput, AFileOfMoreThan4MiBIsRejected) {
  const fs::path big = dir_ / "big.toml";
  write_file(big, "# padding\n");
  fs::resize_file(big, (4u << 20) + 1);
  expect_rejected({big.string(), "--out", out().string()}, "big.toml: cannot read the scenario file: 4194305 bytes");
}

TEST_F(LawrunBadInput, AMissingScenarioFileIsRejected) {
  expect_rejected({(dir_ / "none.toml").string(), "--out", out().string()},
                  "none.toml: cannot read the scenario file: No such file or directory");
}

TEST_F(LawrunBadInput, OutAsAFileIsRejected) {
  write_file(dir_ / "a-file", "not a folder\n");
  expect_rejected({kGood, "--out", (dir_ / "a-file").string()}, "a-file: exists and is not a folder");
}

TEST_F(LawrunBadInput, OutUnderAFileIsRejected) {
  write_file(dir_ / "a-file", "not a folder\n");
  expect_rejected({kGood, "--out", (dir_ / "a-file" / "sub").string()}, "a-file is not a folder");
}

TEST_F(LawrunBadInput, OutAsAFolderLawrunDidNotWriteIsNotReplaced) {
  fs::create_directories(dir_ / "mine");
  write_file(dir_ / "mine" / "thesis.tex", "\\documentclass{book}\n");
  expect_rejected({kGood, "--out", (dir_ / "mine").string()}, "a folder lawrun did not write");
}

TEST_F(LawrunBadInput, AMissingTemplatesFolderIsRejected) {
  const fs::path good = dir_ / "good.toml";
  std::string text = read_file(kCorpus / "unknown_key.toml");
  text.erase(text.find("colour = \"red\"\n"), std::string("colour = \"red\"\n").size());
  write_file(good, text);
  expect_rejected({good.string(), "--out", out().string(), "--templates", (dir_ / "none").string()},
                  "none/figures.gp.mustache: cannot read the plot template: No such file or directory", true);
}

TEST_F(LawrunBadInput, CommandLineErrorsAreOneLineAndStatus2) {
  expect_rejected({kGood, "--out", out().string(), "--frobnicate"}, "The following argument was not expected: --frobnicate");
  expect_rejected({kGood, "--out", out().string(), "--jobs", "0"}, "--jobs: Value 0 not in range 1 to 256");
  expect_rejected({kGood, "--out", out().string(), "--jobs", "100000"}, "--jobs");
  expect_rejected({kGood}, "--out is required");
}

}  // namespace

// The output folder is switched in whole: a good run replaces the old output entirely, and a run
// killed half-way leaves the old output exactly as it was.
class LawrunOutputFolder : public LawrunBadInput {
 protected:
  // The corpus' smallest good file with `extra` appended.
  fs::path good_scenario(const std::string& extra = "") {
    std::string text = read_file(kCorpus / "unknown_key.toml");
    text.erase(text.find("colour = \"red\"\n"), std::string("colour = \"red\"\n").size());
    const fs::path path = dir_ / "good.toml";
    write_file(path, text + extra);
    return path;
  }
  // Everything in the test's folder but the output folder.
  std::vector<std::string> beside_out() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) {
      if (entry.path() != out()) names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }
};

TEST_F(LawrunOutputFolder, AGoodRunReplacesTheOldOutputWhole) {
  const fs::path scenario = good_scenario();
  const testproc::Result r = run({scenario.string(), "--out", out().string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out() / "runs" / "old")) << "the old output is gone, not mixed in";
  EXPECT_TRUE(fs::exists(out() / ".lawrun-output"));
  EXPECT_TRUE(fs::exists(out() / "runs" / "bs" / "nominal" / "chain6.thesis_bs_derived__dopri5.csv"));
  EXPECT_NE(read_file(out() / "report.md").find("`bs`"), std::string::npos);
  EXPECT_EQ(beside_out(), std::vector<std::string>{"good.toml"}) << "no staging folder is left behind";
  // Again, into the folder it wrote.
  const testproc::Result again = run({scenario.string(), "--out", out().string()});
  EXPECT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(beside_out(), std::vector<std::string>{"good.toml"});
}

TEST_F(LawrunOutputFolder, ARunKilledHalfWayLeavesTheOldOutput) {
  // 20 x 20 x 12 starts near the origin (none ends early), each 60 s sampled at 1 kHz, on one
  // thread: minutes of work (dopri5 runs that roll over end within a second), killed after one.
  const fs::path scenario = good_scenario(R"(
[[region]]
name = "roa"
title = "a large grid"
ic_coordinates = "chain6"
duration = 60.0
method = "sampled:1000"
grid = { x1 = { from = -0.1, to = 0.1, count = 20 }, x3 = { from = -0.1, to = 0.1, count = 20 }, x5 = { from = 0.0, to = 0.1, count = 12 } }
laws = ["chain6.thesis_bs_derived"]
)");
  const std::string before = snapshot(out());
  const testproc::Result r = testproc::run({"/usr/bin/timeout", "--signal=KILL", "1", LAWRUN_EXE, scenario.string(),
                                            "--out", out().string(), "--derivation", LAWRUN_DERIVATION, "--jobs", "1",
                                            "--no-plots"},
                                           dir_);
  ASSERT_EQ(r.exit_code, 137) << "expected lawrun to be killed while running; " << r.err;
  EXPECT_EQ(snapshot(out()), before);
  // What the kill leaves: at most the hidden staging folder beside the output.
  for (const auto& name : beside_out()) {
    EXPECT_TRUE(name == "good.toml" || name.rfind(".out.lawrun-", 0) == 0) << name;
  }
}
