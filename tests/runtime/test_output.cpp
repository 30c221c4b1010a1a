// CSV, JSON and atomic-file output.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "json_parse.hpp"
#include "output/atomic_file.hpp"
#include "output/csv.hpp"
#include "output/json.hpp"
#include "output/summary_json.hpp"
#include "simulation/summary.hpp"

namespace {

namespace fs = std::filesystem;
using Eigen::VectorXd;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string text;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  return text;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, sep)) parts.push_back(part);
  return parts;
}

// A fresh, empty folder removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "lawsim-test-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::system_error(errno, std::generic_category(), "mkdtemp");
    path_ = pattern;
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename().string());
    return names;
  }

 private:
  fs::path path_;
};

// --- CSV ----------------------------------------------------------------------------------------

TEST(Csv, TrajectoryColumnsComeInTheDocumentedOrder) {
  EXPECT_EQ(lawsim::trajectory_columns({"x", "vx"}, {"u1"}, {"xi"}, {"s", "V"}),
            (std::vector<std::string>{"t", "x", "vx", "u1", "xi", "s", "V"}));
  EXPECT_EQ(lawsim::trajectory_columns({"p"}, {"u"}, {}, {}), (std::vector<std::string>{"t", "p", "u"}));
}

TEST(Csv, WritesHeaderAndRowsThatReadBackExactly) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    lawsim::CsvWriter csv(f, {"t", "p", "v", "u"});
    csv.row(0.0, {VectorXd::Constant(1, 0.1), VectorXd::Constant(1, 1.0 / 3.0), VectorXd::Constant(1, -2.5e-300)});
    VectorXd x(2);
    x << 1e20, -0.0;
    csv.row(0.01, {x, VectorXd::Constant(1, 7.0)});
  }
  const auto lines = split(read_all(f), '\n');
  std::fclose(f);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t,p,v,u");
  const double expected[2][4] = {{0.0, 0.1, 1.0 / 3.0, -2.5e-300}, {0.01, 1e20, -0.0, 7.0}};
  for (int r = 0; r < 2; ++r) {
    const auto fields = split(lines[static_cast<std::size_t>(r) + 1], ',');
    ASSERT_EQ(fields.size(), 4u);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(std::strtod(fields[static_cast<std::size_t>(c)].c_str(), nullptr), expected[r][c]);
  }
}

TEST(Csv, WritesNonFiniteValuesAsCsvReadersExpect) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    lawsim::CsvWriter csv(f, {"t", "a", "b", "c"});
    VectorXd x(3);
    x << kNaN, kInf, -kInf;
    csv.row(1.0, {x});
  }
  EXPECT_EQ(read_all(f), "t,a,b,c\n1,nan,inf,-inf\n");
  std::fclose(f);
}

TEST(Csv, QuotesNamesThatNeedIt) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  { lawsim::CsvWriter csv(f, {"t", "a,b", "say \"hi\"", "plain"}); }
  EXPECT_EQ(read_all(f), "t,\"a,b\",\"say \"\"hi\"\"\",plain\n");
  std::fclose(f);
}

// --- JSON ---------------------------------------------------------------------------------------

TEST(JsonTestParser, RejectsWhatJsonDoesNotAllow) {
  // The checks below lean on this reader, so it must be able to say no.
  for (const char* bad : {"", "{", "{\"a\": 1,}", "[1, 2,]", "nan", "NaN", "Infinity", "{\"a\": nan}", "01",
                          "1.", ".5", "+1", "\"tab\there\"", "{'a': 1}", "{\"a\": 1} x", "{\"a\": 1, \"a\": 2}",
                          "\"\\x\"", "tru"}) {
    EXPECT_THROW(testjson::parse(bad), std::runtime_error) << bad;
  }
  EXPECT_NO_THROW(testjson::parse(" {\"a\": [1, -0.5e-3, true, null, \"\\u00e9\"]} "));
}

TEST(Json, WritesAValidNestedDocument) {
  lawsim::JsonWriter j;
  j.begin_object();
  j.key("name").string("pvtol.fl");
  j.key("count").integer(-42);
  j.key("ok").boolean(true);
  j.key("none").null();
  j.key("values").begin_array().number(0.1).number(-1e-300).number(1e300).end_array();
  j.key("empty_object").begin_object().end_object();
  j.key("empty_array").begin_array().end_array();
  j.key("nested").begin_object().key("deep").begin_object().key("x").number(2.5).end_object().end_object();
  j.end_object();

  const testjson::Value v = testjson::parse(j.str());
  EXPECT_EQ(v.keys, (std::vector<std::string>{"name", "count", "ok", "none", "values", "empty_object", "empty_array",
                                              "nested"}));
  EXPECT_EQ(v["name"].string, "pvtol.fl");
  EXPECT_EQ(v["count"].number, -42.0);
  EXPECT_TRUE(v["ok"].boolean);
  EXPECT_TRUE(v["none"].is_null());
  ASSERT_EQ(v["values"].items.size(), 3u);
  EXPECT_EQ(v["values"].items[0].number, 0.1);  // shortest round-trip text reads back exactly
  EXPECT_EQ(v["values"].items[1].number, -1e-300);
  EXPECT_EQ(v["values"].items[2].number, 1e300);
  EXPECT_TRUE(v["empty_object"].keys.empty());
  EXPECT_TRUE(v["empty_array"].items.empty());
  EXPECT_EQ(v["nested"]["deep"]["x"].number, 2.5);
}

TEST(Json, WritesNonFiniteNumbersAndEmptyOptionalsAsNull) {
  lawsim::JsonWriter j;
  j.begin_array().number(kNaN).number(kInf).number(-kInf).number(std::optional<double>()).number(std::optional(3.0));
  j.end_array();
  const testjson::Value v = testjson::parse(j.str());
  ASSERT_EQ(v.items.size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(v.items[static_cast<std::size_t>(i)].is_null());
  EXPECT_EQ(v.items[4].number, 3.0);
}

TEST(Json, EscapesStrings) {
  const std::string nasty = "quote\" backslash\\ newline\n tab\t cr\r bell\x07 nul-free theta \xCE\xB8";
  lawsim::JsonWriter j;
  j.begin_object().key(nasty).string(nasty).end_object();
  const testjson::Value v = testjson::parse(j.str());
  ASSERT_EQ(v.keys.size(), 1u);
  EXPECT_EQ(v.keys[0], nasty);
  EXPECT_EQ(v.items[0].string, nasty);
}

TEST(SummaryJson, HasEveryMemberWithNullsWhereUndefined) {
  lawsim::Summary s;
  s.termination = lawsim::Termination::kDiverged;
  s.final_time = 13.9;
  s.final_state = (VectorXd(2) << kNaN, 2e6).finished();
  s.final_state_norm = kNaN;
  s.settled = false;
  s.divergence_time = 13.9;
  s.peak_abs_input = VectorXd::Constant(1, 4.5);
  s.saturated_fraction = VectorXd::Constant(1, 0.25);
  s.max_abs_state = (VectorXd(2) << 1.0, 2e6).finished();
  s.accepted_steps = 139;
  s.rejected_steps = 2;
  s.rhs_evals = 847;
  s.law_evals = 846;
  {
    // A summary whose vectors do not match the names is a programming error, refused, never read
    // out of bounds.
    lawsim::Summary short_one = s;
    short_one.saturated_fraction.resize(0);
    lawsim::JsonWriter w;
    EXPECT_THROW(lawsim::write_summary(w, short_one, {"p", "v"}, {"u"}), std::logic_error);
  }
  lawsim::JsonWriter j;
  lawsim::write_summary(j, s, {"p", "v"}, {"u"});
  const testjson::Value v = testjson::parse(j.str());
  EXPECT_EQ(v.keys, (std::vector<std::string>{"termination", "final_time", "final_state", "final_state_norm", "settled",
                                              "settling_time", "settled_modulo_turns", "settling_time_modulo_turns",
                                              "diverged", "divergence_time", "attitudes", "stall_mean_step",
                                              "peak_abs_input", "saturated_fraction", "max_abs_state", "accepted_steps",
                                              "rejected_steps", "rhs_evals", "law_evals"}));
  EXPECT_TRUE(v["settling_time_modulo_turns"].is_null());
  EXPECT_TRUE(v["stall_mean_step"].is_null());
  EXPECT_TRUE(v["attitudes"].items.empty());
  EXPECT_EQ(v["termination"].string, "diverged");
  EXPECT_TRUE(v["final_state"]["p"].is_null());
  EXPECT_EQ(v["final_state"]["v"].number, 2e6);
  EXPECT_TRUE(v["final_state_norm"].is_null());
  EXPECT_FALSE(v["settled"].boolean);
  EXPECT_TRUE(v["settling_time"].is_null());
  EXPECT_TRUE(v["diverged"].boolean);
  EXPECT_EQ(v["divergence_time"].number, 13.9);
  EXPECT_EQ(v["peak_abs_input"]["u"].number, 4.5);
  EXPECT_EQ(v["saturated_fraction"]["u"].number, 0.25);
  EXPECT_EQ(v["max_abs_state"]["v"].number, 2e6);
  EXPECT_EQ(v["accepted_steps"].number, 139);
  EXPECT_EQ(v["rejected_steps"].number, 2);
  EXPECT_EQ(v["rhs_evals"].number, 847);
  EXPECT_EQ(v["law_evals"].number, 846);
}

// --- AtomicFile ---------------------------------------------------------------------------------

TEST(AtomicFile, AppearsOnlyOnCommit) {
  TempDir dir;
  const fs::path target = dir.path() / "out.csv";
  {
    lawsim::AtomicFile file(target.string());
    std::fputs("hello\n", file.stream());
    EXPECT_FALSE(fs::exists(target));
    file.commit();
  }
  EXPECT_EQ(read_file(target), "hello\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.csv"});
}

TEST(AtomicFile, WithoutCommitLeavesTheOldFileAndNoTemporary) {
  TempDir dir;
  const fs::path target = dir.path() / "out.csv";
  std::ofstream(target) << "old\n";
  {
    lawsim::AtomicFile file(target.string());
    std::fputs("new\n", file.stream());
  }
  EXPECT_EQ(read_file(target), "old\n");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.csv"});
}

TEST(AtomicFile, ReplacesAnExistingFileOnCommit) {
  TempDir dir;
  const fs::path target = dir.path() / "out.csv";
  std::ofstream(target) << "old\n";
  {
    lawsim::AtomicFile file(target.string());
    std::fputs("new\n", file.stream());
    file.commit();
  }
  EXPECT_EQ(read_file(target), "new\n");
}

TEST(AtomicFile, RefusesUnwritableTargets) {
  TempDir dir;
  EXPECT_THROW(lawsim::AtomicFile((dir.path() / "missing" / "out.csv").string()), std::system_error);
  EXPECT_THROW(lawsim::AtomicFile(dir.path().string()), std::system_error);  // a folder
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
