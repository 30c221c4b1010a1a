// Data never becomes gnuplot: every string a scenario file gives (titles, figures, notes,
// designs, descriptions) reaches the gnuplot scripts or the report, and one made of line breaks,
// quotes, backquotes, $(...), `system`, `!`, macros and control characters must neither run a
// command nor stop the plots. Run on the real lawrun with plots on, and on gnuplot itself for
// the quoting lawrun applies (plots.hpp's gnuplot_quoted).

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "lawrun/plots/plots.hpp"
#include "derivation_fixture.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

using testproc::read_file;

// Each would run `touch CANARY` (in gnuplot's working folder, lawrun's output folder) if it
// broke out of a single-quoted gnuplot string, or were substituted inside one.
const std::vector<std::string> kHostile = {
    "x\nsystem \"touch CANARY\"\n#",
    "x\rsystem \"touch CANARY\"\r#",
    "x\r\n!touch CANARY\n",
    "'; system('touch CANARY'); print '",
    "\\'\nsystem \"touch CANARY\" # \\",
    "`touch CANARY`",
    "$(touch CANARY) ${IFS} ; touch CANARY",
    "\" . system(\"touch CANARY\") . \"",
    "@CANARY {^_&~} %s %d */ /* \\n \\\\",
    "non-ASCII: \xce\x94 \xce\xb8 \xe2\x86\x92 \xc3\xbc \xe6\x97\xa5\xe6\x9c\xac",
    std::string("controls: \x01\x07\x1b[31m\t\x7f end") + '\0' + "after NUL",
    "trailing backslash \\",
};

std::string all_hostile() {
  std::string text;
  for (const auto& s : kHostile) text += s + " | ";
  return text;
}

// `text` as a TOML basic string.
std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (byte < 0x20 || byte == 0x7f) {
      out += fmt::format("\\u{:04x}", byte);
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// Whether a file named CANARY exists anywhere under `folder`.
bool canary_under(const fs::path& folder) {
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.path().filename() == "CANARY") return true;
  }
  return false;
}

bool have_gnuplot() { return std::system("gnuplot --version > /dev/null 2>&1") == 0; }

class LawrunHostileStrings : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(have_gnuplot()) << "gnuplot (scripts/install-deps.sh installs gnuplot-nox) is needed";
    std::string pattern = (fs::temp_directory_path() / "lawrun-hostile-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  fs::path dir_;
};

// A design key: it names a summary sentence of derivation.json and a section of the report.
const std::string kDesign = "3.3'`touch${IFS}CANARY`$(touch${IFS}CANARY)\";system(\"touch${IFS}CANARY\")";

TEST_F(LawrunHostileStrings, NoStringOfTheScenarioFileRunsACommandAndThePlotsAreDrawn) {
  const std::string hostile = toml_string(all_hostile());
  std::ofstream(dir_ / "derivation.json")
      << testderivation::derivation_json({{kDesign, "§" + kDesign + " Backstepping: " + all_hostile()}});
  std::ofstream(dir_ / "scenarios.toml") << fmt::format(R"([run]
duration = 2.0

[plants.chain6]
horizontal = ["x1", "x2"]
vertical = ["x3", "x4"]
roll = ["x5", "x6"]

[[scenario]]
name = "bs"
title = {0}
figures = {0}
design = {1}
notes = {0}
ic_coordinates = "chain6"
ic = [0.0, 0.0, 0.18, 0.0, 0.0, 0.0]
laws = ["chain6.thesis_bs_derived"]
disturbance = {{ state = "x4", amplitude = 0.1, frequency = 1.0, description = {0} }}

[[scenario]]
name = "bs_bias"
title = {0}
figures = {0}
design = {1}
ic_coordinates = "chain6"
ic = [0.0, 0.0, 0.18, 0.0, 0.0, 0.0]
laws = ["chain6.thesis_bs_derived"]
input_bias = {{ input = "u2", value = 0.1, description = {0} }}

[[region]]
name = "roa"
title = {0}
notes = {0}
ic_coordinates = "chain6"
duration = 2.0
grid = {{ x1 = {{ from = -1.0, to = 1.0, count = 2 }}, x3 = {{ from = -1.0, to = 1.0, count = 2 }}, x5 = {{ from = 0.0, to = 0.1, count = 2 }} }}
laws = ["chain6.thesis_bs_derived"]

[robustness]
scenarios = ["bs", "bs_bias"]
)",
                                                        hostile, toml_string(kDesign));
  const fs::path out = dir_ / "out";
  const testproc::Result r = testproc::run({LAWRUN_EXE, (dir_ / "scenarios.toml").string(), "--out", out.string(),
                                            "--derivation", (dir_ / "derivation.json").string(), "--jobs", "1"},
                                           dir_);
  EXPECT_FALSE(canary_under(dir_)) << "a scenario string ran a command";
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* png : {"bs_nominal_states.png", "bs_nominal_inputs.png", "bs_bias_nominal_states.png",
                          "region_roa_nominal_chain6.thesis_bs_derived.png"}) {
    EXPECT_GT(fs::file_size(out / "plots" / png), 1000u) << png;
  }
  // The title is in the script as quoted strings, one per line of the wrapped title (joined by
  // the template's ."\n".): its quotes typographic, its own line breaks spaces.
  std::string script = read_file(out / "plots" / "bs_nominal.gp");
  const std::string join = "'.\"\\n\".'";
  for (std::size_t at = script.find(join); at != std::string::npos; at = script.find(join, at)) script.replace(at, join.size(), " ");
  EXPECT_NE(script.find(lawrun::gnuplot_quoted(all_hostile())), std::string::npos);
  EXPECT_NE(script.find("x system \"touch CANARY\" #"), std::string::npos);
  EXPECT_EQ(script.find("\nsystem"), std::string::npos);
  EXPECT_EQ(script.find('\r'), std::string::npos);
  // In report.md the strings are inert Markdown: no line of theirs, no heading, no code span.
  std::istringstream report(read_file(out / "report.md"));
  int lines = 0;
  for (std::string line; std::getline(report, line); ++lines) {
    EXPECT_NE(line.rfind("system", 0), 0u) << line;
    EXPECT_NE(line.rfind("!touch", 0), 0u) << line;
    EXPECT_EQ(line.find('\r'), std::string::npos) << line;
    if (line.rfind("#", 0) == 0) {
      EXPECT_TRUE(line.rfind("# ", 0) == 0 || line.rfind("## ", 0) == 0 || line.rfind("### `", 0) == 0) << line;
    }
  }
  EXPECT_GT(lines, 10);
  EXPECT_NE(read_file(out / "report.md").find("\\`touch CANARY\\`"), std::string::npos) << "the backquotes are escaped";
}

// What gnuplot makes of each quoted string is the string itself, control characters as spaces
// and quotes as ’: nothing is substituted inside single quotes.
TEST_F(LawrunHostileStrings, GnuplotPrintsEveryQuotedStringAsWritten) {
  std::string script = "set print '-'\n";
  std::string expected;
  for (const auto& s : kHostile) {
    script += "print '" + lawrun::gnuplot_quoted(s) + "'\n";
    std::string plain;
    for (const char ch : s) {
      const auto byte = static_cast<unsigned char>(ch);
      plain += ch == '\'' ? std::string("\u2019") : byte < 0x20 || byte == 0x7f ? std::string(" ") : std::string(1, ch);
    }
    expected += plain + "\n";
  }
  std::ofstream(dir_ / "print.gp") << script;
  const testproc::Result r = testproc::run({"/usr/bin/gnuplot", (dir_ / "print.gp").string()}, dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, expected) << r.err;
  EXPECT_FALSE(canary_under(dir_));
}

}  // namespace
