// The lawsim command line, built from lawsim/main.cpp against the fixture registry that the build
// generates with lawgen from fixtures/dblint.toml: exit codes and messages for bad input, the JSON
// and CSV it writes, how a run that ends early is reported, and that no CSV is created or changed
// by a failing invocation.

#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>


#include <gtest/gtest.h>

#include "json_parse.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

using testproc::read_file;
using testproc::Result;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class LawsimCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lawsim-cli-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs the fixture lawsim with `args`, capturing its output through files in the test folder.
  Result run(const std::vector<std::string>& args) {
    std::vector<std::string> argv{LAWSIM_FIXTURE_EXE};
    argv.insert(argv.end(), args.begin(), args.end());
    return testproc::run(argv, dir_);
  }

  // Expects exit status 2 and a single-line error on stderr mentioning every one of `words`.
  void expect_usage_error(const std::vector<std::string>& args, const std::vector<std::string>& words) {
    const Result r = run(args);
    std::string cmd;
    for (const auto& a : args) cmd += " " + a;
    EXPECT_EQ(r.exit_code, 2) << "lawsim" << cmd << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << "lawsim" << cmd << "\n" << r.out;
    const auto lines = lines_of(r.err);
    ASSERT_EQ(lines.size(), 1u) << "lawsim" << cmd << "\n" << r.err;
    EXPECT_EQ(lines[0].rfind("lawsim: error: ", 0), 0u) << lines[0];
    for (const auto& w : words) EXPECT_NE(lines[0].find(w), std::string::npos) << "'" << w << "' not in: " << lines[0];
  }

  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename().string());
    return names;
  }

  // Runs with --json; a run that ends before --t-end exits with 1 (see --help).
  testjson::Value run_json(const std::vector<std::string>& args, int expected_exit = 0) {
    std::vector<std::string> with_json = args;
    with_json.push_back("--json");
    const Result r = run(with_json);
    EXPECT_EQ(r.exit_code, expected_exit) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    return testjson::parse(r.out);
  }

  fs::path dir_;
};

// The fixture's PID law from p(0) = 1, v(0) = xi(0) = 0 (see fixtures/recipes/pd.toml).
double pd_position(double k, double t) { return (1.0 + k * t - k * k * t * t) * std::exp(-k * t); }
double pd_velocity(double k, double t) { return (-3.0 * k * k * t + k * k * k * t * t) * std::exp(-k * t); }

TEST_F(LawsimCli, ListsEveryLawWithPlantDimensionsAndTitle) {
  const Result r = run({"--list-laws"});
  EXPECT_EQ(r.exit_code, 0);
  const auto lines = lines_of(r.out);
  ASSERT_EQ(lines.size(), 2u) << r.out;
  for (const auto& [line, name, dims, title] :
       {std::tuple{lines[0], "dblint.pd", "2 states, 1 inputs, 1 ctrl states", "PID placing a triple pole at -k"},
        std::tuple{lines[1], "dblint.push", "2 states, 1 inputs, 0 ctrl states", "destabilizing push u = m a p"}}) {
    EXPECT_EQ(line.rfind(name, 0), 0u) << line;
    EXPECT_NE(line.find(" dblint "), std::string::npos) << line;
    EXPECT_NE(line.find(dims), std::string::npos) << line;
    EXPECT_NE(line.find(title), std::string::npos) << line;
  }
}

TEST_F(LawsimCli, HelpDocumentsOptionsAndTheParameterConvention) {
  const Result r = run({"--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* word : {"--law", "--ic", "--ctrl-ic", "--set", "--t-end", "--method", "--csv", "--json", "--repeat",
                           "--list-laws", "--h", "--rtol", "--atol", "--output-dt", "plant.NAME=VALUE",
                           "law.NAME=VALUE", "followed by the law's own", "sampled:HZ", "Exit status", "--version",
                           "declares", "positive", "nonzero", "step_size_too_small", "step_limit", "1 it ended early",
                           "100000 rows", "--spec", "--cache-dir", "--lawgen", "Laws from a spec"}) {
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
  }
}

TEST_F(LawsimCli, JsonSummaryMatchesTheClosedForm) {
  const double t_end = 3.0;
  for (const double k : {1.0, 2.0}) {
    const testjson::Value v =
        run_json({"--law", "dblint.pd", "--ic", "1,0", "--t-end", "3", "--set", "k=" + std::to_string(k)});
    EXPECT_EQ(v.keys, (std::vector<std::string>{"law", "plant", "method", "rtol", "atol", "t_end", "parameters",
                                                "parameter_units", "columns", "initial_state", "initial_ctrl_state",
                                                "verdict", "summary"}));
    EXPECT_EQ(v["verdict"]["class"].string, "bounded");  // not at rest by t = 3
    EXPECT_EQ(v["law"].string, "dblint.pd");
    EXPECT_EQ(v["plant"].string, "dblint");
    EXPECT_EQ(v["method"].string, "dopri5");
    EXPECT_EQ(v["rtol"].number, 1e-8);
    EXPECT_EQ(v["atol"].number, 1e-10);
    EXPECT_EQ(v["t_end"].number, t_end);
    EXPECT_EQ(v["parameters"]["plant"]["m"].number, 1.0);
    EXPECT_EQ(v["parameters"]["law"]["m"].number, 1.0);
    EXPECT_EQ(v["parameters"]["law"]["k"].number, k);
    EXPECT_EQ(v["initial_state"]["p"].number, 1.0);
    EXPECT_EQ(v["initial_state"]["v"].number, 0.0);
    EXPECT_EQ(v["initial_ctrl_state"]["xi"].number, 0.0);
    const testjson::Value& s = v["summary"];
    EXPECT_EQ(s["termination"].string, "completed");
    EXPECT_EQ(s["final_time"].number, t_end);
    EXPECT_NEAR(s["final_state"]["p"].number, pd_position(k, t_end), 1e-7);
    EXPECT_NEAR(s["final_state"]["v"].number, pd_velocity(k, t_end), 1e-7);
    EXPECT_FALSE(s["diverged"].boolean);
    EXPECT_TRUE(s["divergence_time"].is_null());
    EXPECT_EQ(s["max_abs_state"]["p"].number, 1.0);
    EXPECT_EQ(s["peak_abs_input"]["u"].number, 3.0 * k * k);  // |u(0)| = 3 k^2 p(0), the largest
    EXPECT_EQ(s["rhs_evals"].number, s["law_evals"].number);
  }
}

TEST_F(LawsimCli, ScopedSetsChangeOnlyOneSide) {
  // The plant twice as heavy as the law believes: the loop becomes
  // xi''' + 1.5 xi'' + 1.5 xi' + 0.5 xi = 0 and no longer follows the matched closed form.
  const testjson::Value v = run_json({"--law", "dblint.pd", "--ic", "1,0", "--t-end", "3", "--set", "plant.m=2"});
  EXPECT_EQ(v["parameters"]["plant"]["m"].number, 2.0);
  EXPECT_EQ(v["parameters"]["law"]["m"].number, 1.0);
  EXPECT_GT(std::abs(v["summary"]["final_state"]["p"].number - pd_position(1.0, 3.0)), 1e-3);

  const testjson::Value w = run_json({"--law", "dblint.pd", "--set", "law.m=3", "--set", "m=5", "--set", "law.k=0.5"});
  EXPECT_EQ(w["parameters"]["plant"]["m"].number, 5.0);  // later --set wins
  EXPECT_EQ(w["parameters"]["law"]["m"].number, 5.0);
  EXPECT_EQ(w["parameters"]["law"]["k"].number, 0.5);

  // Matched masses scale out of the loop: the same trajectory as m = 1.
  const testjson::Value x = run_json({"--law", "dblint.pd", "--ic", "1,0", "--t-end", "3", "--set", "m=4"});
  EXPECT_NEAR(x["summary"]["final_state"]["p"].number, pd_position(1.0, 3.0), 1e-7);
}

TEST_F(LawsimCli, EveryMethodRunsTheLoop) {
  const auto final_p = [&](const char* method) {
    const testjson::Value v = run_json({"--law", "dblint.pd", "--ic", "1,0", "--t-end", "3", "--method", method});
    EXPECT_EQ(v["method"].string, method);
    return v["summary"]["final_state"]["p"].number;
  };
  EXPECT_NEAR(final_p("rk4"), pd_position(1.0, 3.0), 1e-7);
  EXPECT_NEAR(final_p("dopri5"), pd_position(1.0, 3.0), 1e-7);
  // The zero-order hold perturbs the loop by O(T): halving the period halves the deviation.
  const double e1 = std::abs(final_p("sampled:500") - pd_position(1.0, 3.0));
  const double e2 = std::abs(final_p("sampled:1000") - pd_position(1.0, 3.0));
  EXPECT_GT(e2, 1e-6);
  EXPECT_NEAR(e1 / e2, 2.0, 0.1);
  const testjson::Value rk4 = run_json({"--law", "dblint.pd", "--method", "rk4", "--h", "0.01", "--t-end", "1"});
  EXPECT_EQ(rk4["h"].number, 0.01);
  EXPECT_FALSE(rk4.has("rtol"));
  EXPECT_EQ(rk4["summary"]["accepted_steps"].number, 100);
  const testjson::Value sampled = run_json({"--law", "dblint.pd", "--method", "sampled:50", "--t-end", "2"});
  EXPECT_EQ(sampled["summary"]["law_evals"].number, 100);  // once per sample period
}

TEST_F(LawsimCli, VersionIsTheProjectVersion) {
  const Result r = run({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, LAWGEN_VERSION "\n");
}

TEST_F(LawsimCli, DivergingRunReportsWhereAndExitsWith1) {
  // dblint.push: p'' = p from (1, 0): |x|^2 = cosh^2 t + sinh^2 t = cosh 2t, past 1e12 at
  // t = acosh(1e12) / 2.
  const testjson::Value v =
      run_json({"--law", "dblint.push", "--ic", "1,0", "--t-end", "30", "--method", "rk4", "--h", "1e-3"}, 1);
  const testjson::Value& s = v["summary"];
  EXPECT_EQ(s["termination"].string, "diverged");
  EXPECT_TRUE(s["diverged"].boolean);
  const double t_cross = std::acosh(1e12) / 2.0;
  EXPECT_GE(s["divergence_time"].number, t_cross);
  EXPECT_LE(s["divergence_time"].number, t_cross + 1e-3);
  EXPECT_FALSE(s["settled"].boolean);
  EXPECT_TRUE(s["settling_time"].is_null());
  EXPECT_TRUE(v["initial_ctrl_state"].keys.empty());
}

TEST_F(LawsimCli, RepeatAddsWallTime) {
  const testjson::Value v = run_json({"--law", "dblint.pd", "--t-end", "1", "--repeat", "3"});
  ASSERT_TRUE(v.has("wall_time"));
  EXPECT_EQ(v["wall_time"]["runs"].number, 3);
  EXPECT_GT(v["wall_time"]["min_s"].number, 0.0);
  EXPECT_LE(v["wall_time"]["min_s"].number, v["wall_time"]["mean_s"].number);
  EXPECT_FALSE(run_json({"--law", "dblint.pd", "--t-end", "1"}).has("wall_time"));
}

TEST_F(LawsimCli, TextSummaryWithoutJson) {
  const Result r = run({"--law", "dblint.pd", "--ic", "1,0"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("dblint.pd on dblint, dopri5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("completed"), std::string::npos) << r.out;
}

TEST_F(LawsimCli, CsvHasHeaderAndOneRowPerSample) {
  const fs::path csv = dir_ / "run.csv";
  const Result r = run({"--law", "dblint.pd", "--ic", "1,0", "--t-end", "2", "--output-dt", "0.1", "--csv",
                        csv.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(entries(), std::vector<std::string>{"run.csv"});  // and no temporary left behind
  const auto lines = lines_of(read_file(csv));
  ASSERT_EQ(lines.size(), 1u + 21u);
  EXPECT_EQ(lines[0], "t,p,v,u,xi,s");
  for (std::size_t j = 1; j < lines.size(); ++j) {
    std::vector<double> values;
    std::istringstream in(lines[j]);
    for (std::string field; std::getline(in, field, ',');) values.push_back(std::stod(field));
    ASSERT_EQ(values.size(), 6u) << lines[j];
    const double t = values[0];
    EXPECT_NEAR(t, 0.1 * static_cast<double>(j - 1), 1e-12);
    EXPECT_NEAR(values[1], pd_position(1.0, t), 1e-7);
    EXPECT_NEAR(values[2], pd_velocity(1.0, t), 1e-7);
    EXPECT_NEAR(values[3], -(values[4] + 3.0 * values[1] + 3.0 * values[2]), 1e-12);  // u = -(xi + 3p + 3v)
    EXPECT_NEAR(values[5], values[2] + values[1], 1e-12);                              // s = v + k p
  }
}

// The spec's units reach lawsim: --json names the CSV's columns in order, each with its unit ("s"
// for t, "" for the controller state and the monitor, which have none), and every parameter's.
TEST_F(LawsimCli, JsonGivesTheUnitOfEveryCsvColumnAndParameter) {
  const fs::path csv = dir_ / "run.csv";
  const testjson::Value v = run_json({"--law", "dblint.pd", "--t-end", "1", "--csv", csv.string()});
  const std::vector<std::pair<std::string, std::string>> expected{{"t", "s"},   {"p", "m"},  {"v", "m/s"},
                                                                  {"u", "N"},   {"xi", ""},  {"s", ""}};
  ASSERT_EQ(v["columns"].items.size(), expected.size());
  std::string header;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(v["columns"].items[i]["name"].string, expected[i].first);
    EXPECT_EQ(v["columns"].items[i]["unit"].string, expected[i].second) << expected[i].first;
    header += (i ? "," : "") + expected[i].first;
  }
  EXPECT_EQ(lines_of(read_file(csv))[0], header);  // the header row names the columns bare
  EXPECT_EQ(v["parameter_units"]["plant"]["m"].string, "kg");
  EXPECT_EQ(v["parameter_units"]["law"]["m"].string, "kg");
  EXPECT_EQ(v["parameter_units"]["law"]["k"].string, "1/s");
  const testjson::Value push = run_json({"--law", "dblint.push", "--t-end", "0.1"});
  ASSERT_TRUE(push["parameter_units"]["law"].has("a"));
  EXPECT_EQ(push["parameter_units"]["law"]["a"].kind, testjson::Value::Kind::kString);
  EXPECT_EQ(push["parameter_units"]["law"]["a"].string, "");
}

TEST_F(LawsimCli, CsvOfALawWithoutControllerStateOrMonitors) {
  const fs::path csv = dir_ / "push.csv";
  const Result r = run({"--law", "dblint.push", "--t-end", "0.5", "--csv", csv.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(read_file(csv));
  ASSERT_EQ(lines.size(), 1u + 51u);
  EXPECT_EQ(lines[0], "t,p,v,u");
  EXPECT_EQ(lines[1], "0,0,0,0");
}

TEST_F(LawsimCli, RejectsBadInputWithOneLineNamingTheOption) {
  const std::vector<std::string> pd{"--law", "dblint.pd"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = pd;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  expect_usage_error({"--law", "dblint.nope"}, {"--law", "dblint.nope"});
  expect_usage_error({}, {"--law"});
  expect_usage_error(with({"--ic", "1,2,3"}), {"--ic", "expected 2", "got 3"});
  expect_usage_error(with({"--ic", "1"}), {"--ic", "expected 2", "got 1"});
  expect_usage_error(with({"--ic", "1,x"}), {"--ic", "'x' is not a number"});
  expect_usage_error(with({"--ic", "nan,0"}), {"--ic", "nan"});
  expect_usage_error(with({"--ic", "1,"}), {"--ic"});
  expect_usage_error(with({"--ctrl-ic", "0,0"}), {"--ctrl-ic", "expected 1"});
  expect_usage_error(with({"--set", "zeta=1"}), {"--set", "zeta"});
  expect_usage_error(with({"--set", "plant.k=1"}), {"--set", "plant", "k"});
  expect_usage_error(with({"--set", "law.mass=1"}), {"--set", "mass"});
  expect_usage_error(with({"--set", "k"}), {"--set", "NAME=VALUE"});
  expect_usage_error(with({"--set", "k=fast"}), {"--set", "fast"});
  expect_usage_error(with({"--set", "k=inf"}), {"--set", "inf"});
  expect_usage_error(with({"--t-end", "0"}), {"--t-end", "positive"});
  expect_usage_error(with({"--t-end", "-1"}), {"--t-end", "positive"});
  expect_usage_error(with({"--t-end", "ten"}), {"--t-end", "ten"});
  expect_usage_error(with({"--method", "rk5"}), {"--method", "rk5"});
  expect_usage_error(with({"--method", "sampled:"}), {"--method"});
  expect_usage_error(with({"--method", "sampled:fast"}), {"--method", "fast"});
  expect_usage_error(with({"--method", "sampled:0"}), {"--method", "positive"});
  expect_usage_error(with({"--method", "sampled:-100"}), {"--method", "positive"});
  expect_usage_error(with({"--h", "0"}), {"--h", "positive"});
  expect_usage_error(with({"--rtol", "-1e-6"}), {"--rtol", "positive"});
  expect_usage_error(with({"--atol", "NaN"}), {"--atol"});
  expect_usage_error(with({"--output-dt", "0"}), {"--output-dt", "positive"});
  expect_usage_error(with({"--repeat", "0"}), {"--repeat"});
  expect_usage_error(with({"--repeat", "2.5"}), {"--repeat"});
  expect_usage_error(with({"--no-such-option"}), {"--no-such-option"});
  expect_usage_error(with({"--csv", (dir_ / "missing" / "out.csv").string()}), {"--csv", "missing"});
  expect_usage_error(with({"--csv", dir_.string()}), {"--csv"});
  EXPECT_TRUE(entries().empty());
}

TEST_F(LawsimCli, AFailingRunNeitherCreatesNorChangesTheCsv) {
  const fs::path csv = dir_ / "run.csv";
  expect_usage_error({"--law", "dblint.pd", "--csv", csv.string(), "--ic", "1,2,3"}, {"--ic"});
  EXPECT_TRUE(entries().empty());

  std::ofstream(csv) << "keep me\n";
  expect_usage_error({"--law", "dblint.pd", "--csv", csv.string(), "--set", "nope=1"}, {"--set"});
  expect_usage_error({"--csv", csv.string(), "--law", "dblint.pd", "--method", "sampled:0"}, {"--method"});
  EXPECT_EQ(read_file(csv), "keep me\n");
  EXPECT_EQ(entries(), std::vector<std::string>{"run.csv"});
}

TEST_F(LawsimCli, ParameterConstraintsOfTheSpecAndRecipeAreEnforced) {
  // m is declared positive in fixtures/dblint.toml, k in recipes/pd.toml; a in recipes/push.toml
  // is unconstrained.
  const std::string csv = (dir_ / "run.csv").string();
  expect_usage_error({"--law", "dblint.pd", "--csv", csv, "--set", "m=0"},
                     {"--set", "parameter 'm' of plant 'dblint' must be positive, got 0"});
  expect_usage_error({"--law", "dblint.pd", "--csv", csv, "--set", "law.m=-2"},
                     {"--set", "parameter 'm' of law 'dblint.pd' must be positive, got -2"});
  expect_usage_error({"--law", "dblint.pd", "--csv", csv, "--set", "k=-1"},
                     {"--set", "parameter 'k' of law 'dblint.pd' must be positive, got -1"});
  EXPECT_TRUE(entries().empty());
  const testjson::Value v = run_json({"--law", "dblint.push", "--set", "a=-1", "--t-end", "1"});
  EXPECT_EQ(v["parameters"]["law"]["a"].number, -1.0);
}

TEST_F(LawsimCli, ACsvOverTheRowCapIsRefusedBeforeAnythingRuns) {
  const fs::path csv = dir_ / "run.csv";
  expect_usage_error({"--law", "dblint.pd", "--output-dt", "1e-9", "--csv", csv.string()},
                     {"--output-dt", "100000 CSV rows"});
  expect_usage_error({"--law", "dblint.pd", "--t-end", "1e6", "--output-dt", "1", "--csv", csv.string()},
                     {"--output-dt", "100000 CSV rows"});
  EXPECT_TRUE(entries().empty());
  // Without --csv there are no rows, so the spacing does not matter.
  EXPECT_EQ(run_json({"--law", "dblint.pd", "--output-dt", "1e-9", "--t-end", "1"})["summary"]["termination"].string,
            "completed");
}

// The CSV's rows as numbers (the header dropped), each checked to have `columns` fields.
std::vector<std::vector<double>> csv_rows(const fs::path& path, std::size_t columns) {
  std::vector<std::vector<double>> rows;
  const auto lines = lines_of(read_file(path));
  for (std::size_t j = 1; j < lines.size(); ++j) {
    std::vector<double> values;
    std::istringstream in(lines[j]);
    for (std::string field; std::getline(in, field, ',');) values.push_back(std::stod(field));
    EXPECT_EQ(values.size(), columns) << lines[j];
    rows.push_back(values);
  }
  return rows;
}

TEST_F(LawsimCli, ARunThatEndsEarlyReportsItsStatusAndWritesTheCsvUpToThere) {
  struct Case {
    const char* why;
    std::vector<std::string> args;
    const char* termination;
    bool at_start;  // the run cannot take a single step
  };
  const std::vector<Case> cases{
      {"|x| passes the divergence bound", {"--law", "dblint.push", "--ic", "1,0", "--t-end", "30"}, "diverged", false},
      {"an initial state past the bound", {"--law", "dblint.pd", "--ic", "1e300,0"}, "diverged", true},
      {"an infinite input (k^2 overflows)", {"--law", "dblint.pd", "--ic", "1,0", "--set", "k=1e200"}, "diverged", true},
      {"a right-hand side that overflows the step control",
       {"--law", "dblint.push", "--ic", "1,0", "--set", "a=1e300"},
       "step_size_too_small",
       true},
      {"the step limit", {"--law", "dblint.pd", "--ic", "1,0", "--max-steps", "10"}, "step_limit", false},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.why);
    const fs::path csv = dir_ / "run.csv";
    std::vector<std::string> args = c.args;
    args.insert(args.end(), {"--output-dt", "0.1", "--csv", csv.string()});
    const testjson::Value v = run_json(args, 1);
    const testjson::Value& s = v["summary"];
    EXPECT_EQ(s["termination"].string, c.termination);
    const double stop = s["final_time"].number;
    EXPECT_LT(stop, v["t_end"].number);
    if (c.at_start) {
      EXPECT_EQ(stop, 0.0);
    } else {
      EXPECT_GT(stop, 0.0);
    }
    EXPECT_EQ(s["diverged"].boolean, std::string(c.termination) == "diverged");

    // Every output time before the stop, then a last row at the stop.
    const bool pd = args[1] == "dblint.pd";
    const auto rows = csv_rows(csv, pd ? 6u : 4u);
    ASSERT_FALSE(rows.empty());
    for (std::size_t j = 0; j + 1 < rows.size(); ++j) EXPECT_NEAR(rows[j][0], 0.1 * static_cast<double>(j), 1e-12);
    EXPECT_EQ(rows.back()[0], stop);
    EXPECT_EQ(rows.size(), static_cast<std::size_t>(std::ceil(stop / 0.1 - 1e-9)) + 1u);
    fs::remove(csv);
  }
}

TEST_F(LawsimCli, TheTextSummaryOfARunThatEndsEarlySaysHow) {
  const Result r = run({"--law", "dblint.push", "--ic", "1,0", "--t-end", "30"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("dblint.push on dblint, dopri5, t = 0 .. 30: diverged"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("diverged at t = "), std::string::npos) << r.out;
}

TEST_F(LawsimCli, AFarEndTimeDoesNotStopTheRunAtItsStart) {
  // With k = 1e6 the loop's poles at -1e6 need steps below 3.3e-6; a step floor of 16 eps t_end
  // (3.6e-6 at t_end = 1e9) used to stop the run at t = 0 with step_size_too_small.
  const testjson::Value v =
      run_json({"--law", "dblint.pd", "--ic", "1,0", "--set", "k=1e6", "--t-end", "1e9", "--max-steps", "1000"}, 1);
  EXPECT_EQ(v["summary"]["termination"].string, "step_limit");
  EXPECT_EQ(v["summary"]["accepted_steps"].number, 1000);
  EXPECT_GT(v["summary"]["final_time"].number, 0.0);
}

}  // namespace
