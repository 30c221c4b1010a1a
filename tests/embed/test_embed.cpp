// The embedding examples as a user gets them: examples/embed_c (C99) and examples/embed_cpp
// (C++17), each configured with its own CMakeLists.txt and the system's GCC or clang, built,
// run for 5 s of the 1 kHz loop, and compared with the shipped lawsim on the same loop:
//   lawsim --law pvtol.flat_bs --method sampled:1000 --ic 1,0,1,0,0,0 --t-end 5 --rtol 1e-12 --atol 1e-14
//
// Tolerance. Both evaluate the same generated law at the same 5000 sample instants and hold its
// outputs in between, so the only difference is the plant's integration over each 1 ms segment:
// the example takes 4 RK4 steps (h = 0.25 ms; local error ~ h^5 |x^(5)|/120, below 1e-17 for
// PVTOL's slow motion), lawsim Dopri5 at rtol 1e-12, atol 1e-14. The loop converges, so segment
// errors do not grow; they add up to about 5000 * 1e-16 relative, and the observed difference is
// 5.2e-15 (in u2; the states differ by 3e-15 or less). The bound 1e-10 (absolute, on values of
// order 0.01 to 1) leaves room for another libm or compiler and still catches any real slip: a
// wrong index constant (the mutated copy below) moves the final state by 0.1 or more.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

constexpr double kTolerance = 1e-10;
constexpr int kCompared = 11;  // t, the 6 states, the 2 inputs and the 2 controller states

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("lawgen_embed_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) out.push_back(f);
  return out;
}

// The header and the last row of a CSV text, the first kCompared columns.
struct Row {
  std::vector<std::string> names;
  std::vector<double> values;
};
Row last_row(const std::string& csv) {
  const auto l = lines(csv);
  Row r;
  if (l.size() < 2) return r;
  const auto names = fields(l.front()), values = fields(l.back());
  for (int i = 0; i < kCompared && i < static_cast<int>(names.size()) && i < static_cast<int>(values.size()); ++i) {
    r.names.push_back(names[static_cast<size_t>(i)]);
    r.values.push_back(std::stod(values[static_cast<size_t>(i)]));
  }
  return r;
}

const Row& lawsim_row() {
  static const Row row = [] {
    const fs::path dir = scratch("lawsim");
    const auto r = testproc::run({LAWSIM_BINARY, "--law", "pvtol.flat_bs", "--method", "sampled:1000", "--ic",
                                  "1,0,1,0,0,0", "--t-end", "5", "--rtol", "1e-12", "--atol", "1e-14", "--csv",
                                  (dir / "run.csv").string()},
                                 dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    Row out = last_row(testproc::read_file(dir / "run.csv"));
    fs::remove_all(dir);
    return out;
  }();
  return row;
}

// Configures and builds the example in `source` with `compiler` (CMAKE_C_COMPILER or
// CMAKE_CXX_COMPILER, as `lang`), runs it, and returns what it printed.
std::string build_and_run(const fs::path& source, const std::string& lang, const std::string& compiler,
                          const std::string& generated_var, const std::string& generated_dir, const fs::path& build,
                          const std::string& exe) {
  const auto configure = testproc::run({CMAKE_EXE, "-S", source.string(), "-B", build.string(), "-G", "Unix Makefiles",
                                        "-DCMAKE_" + lang + "_COMPILER=" + compiler, "-D" + generated_var + "=" + generated_dir},
                                       build.parent_path());
  EXPECT_EQ(configure.exit_code, 0) << configure.out << configure.err;
  const auto make = testproc::run({CMAKE_EXE, "--build", build.string()}, build.parent_path());
  EXPECT_EQ(make.exit_code, 0) << make.out << make.err;
  const auto run = testproc::run({(build / exe).string(), "5"}, build.parent_path());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return run.out;
}

double max_difference(const Row& a, const Row& b) {
  double worst = 0;
  for (size_t i = 0; i < a.values.size() && i < b.values.size(); ++i)
    worst = std::fmax(worst, std::fabs(a.values[i] - b.values[i]));
  return worst;
}

struct Variant {
  std::string name, source, lang, compiler, generated_var, generated_dir, exe;
};

class Embed : public ::testing::TestWithParam<Variant> {};

TEST_P(Embed, BuildsRunsAndAgreesWithLawsim) {
  const Variant& v = GetParam();
  if (v.compiler.empty()) GTEST_SKIP() << "no " << v.name << " compiler found at configure time";
  const fs::path dir = scratch(v.name);
  const Row got = last_row(build_and_run(v.source, v.lang, v.compiler, v.generated_var, v.generated_dir, dir / "build", v.exe));
  const Row& want = lawsim_row();
  ASSERT_EQ(want.values.size(), static_cast<size_t>(kCompared));
  EXPECT_EQ(got.names, want.names);  // the same states, inputs and controller states, in the same order
  ASSERT_EQ(got.values.size(), want.values.size());
  EXPECT_LE(max_difference(got, want), kTolerance);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Examples, Embed,
    ::testing::Values(Variant{"c_gcc", EMBED_C_DIR, "C", GCC, "LAWGEN_C99_DIR", LAWGEN_GENERATED_DIR "/c99", "embed_c"},
                      Variant{"c_clang", EMBED_C_DIR, "C", CLANG, "LAWGEN_C99_DIR", LAWGEN_GENERATED_DIR "/c99", "embed_c"},
                      Variant{"cpp_gcc", EMBED_CPP_DIR, "CXX", GXX, "LAWGEN_GENERATED_DIR", LAWGEN_GENERATED_DIR, "embed_cpp"},
                      Variant{"cpp_clang", EMBED_CPP_DIR, "CXX", CLANGXX, "LAWGEN_GENERATED_DIR", LAWGEN_GENERATED_DIR,
                              "embed_cpp"}),
    [](const ::testing::TestParamInfo<Variant>& i) { return i.param.name; });

// The comparison is not blind: embed_c with the initial y written into vy instead (one index
// constant wrong) builds and runs, and lands far outside the tolerance.
TEST(Embed, AWrongIndexConstantIsCaught) {
  const fs::path dir = scratch("mutant");
  const fs::path source = dir / "src";
  fs::create_directories(source);
  fs::copy_file(fs::path(EMBED_C_DIR) / "CMakeLists.txt", source / "CMakeLists.txt");
  std::string text = testproc::read_file(fs::path(EMBED_C_DIR) / "main.c");
  const std::string right = "x[LAWGEN_GENERATED_PVTOL_STATE_Y] = 1.0;";
  const size_t at = text.find(right);
  ASSERT_NE(at, std::string::npos) << "main.c no longer sets the initial y by its index constant";
  text.replace(at, right.size(), "x[LAWGEN_GENERATED_PVTOL_STATE_VY] = 1.0;");
  std::ofstream(source / "main.c") << text;
  const Row got = last_row(build_and_run(source, "C", GCC, "LAWGEN_C99_DIR", LAWGEN_GENERATED_DIR "/c99", dir / "build",
                                         "embed_c"));
  ASSERT_EQ(got.values.size(), static_cast<size_t>(kCompared));
  EXPECT_GT(max_difference(got, lawsim_row()), 1e-3);
  fs::remove_all(dir);
}

}  // namespace
