// The installed package, as a user gets it: this build installed with `cmake --install` into a
// temporary prefix, then
//   - every file the install must hold is there (the runtime headers, templates and examples are
//     listed from the source tree, so a file added there and not installed fails the test);
//   - the tools, run from the prefix and from a copy of the prefix moved elsewhere, name and use
//     that prefix's resources and no path of the source or build tree; a tool without them fails
//     with exit status 2 and writes nothing;
//   - a project outside this tree (outside_project/) finds the package, generates the PVTOL laws
//     from a copy of the installed example with lawgen_add_laws, builds with the system compiler,
//     and its fixed-step RK4 loop around pvtol.flat_bs ends where the installed lawsim does;
//     editing the spec copy, one of its recipes or an installed template and rebuilding
//     regenerates, and the result still matches lawsim told the same change with --set;
//   - a C project outside this tree (outside_c_project/, C only) generates pvtol.flat_bs alone as
//     C99 with lawgen_add_laws(LANG c99 LAWS flat_bs): the law and its plant, the same bytes as
//     the shipped generated/c99, and the installed embed_c loop on them ends where lawsim does.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json_parse.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

using testproc::read_file;
using testproc::Result;

const fs::path kSource = LAWGEN_SOURCE_DIR;
const fs::path kBuild = LAWGEN_BUILD_DIR;

// The initial state and run of the comparison: t_end, rk4's step, x, vx, y, vy, theta, omega.
const std::vector<std::string> kRun = {"5", "0.02", "0.5", "0", "-0.3", "0", "0.1", "0"};
// Both sides perform the same IEEE operations: the same generated expressions, the installed
// rk4.hpp and closed_loop.hpp that lawsim is built from, the same 250 steps to the same end time.
// Only the two compilations differ (optimization level, and on some targets contraction into
// FMA), which moves each operation by at most a rounding (1e-17 on these magnitudes) and the end
// state, through a contracting loop, by far less than 1e-12. (Measured here: identical to the
// last bit.) The step is coarse on purpose: halving it moves the end state by 3e-11, so even a
// loop stepping differently from lawsim's fails.
constexpr double kTolerance = 1e-12;

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

void replace_once(const fs::path& path, const std::string& from, const std::string& to) {
  std::string text = read_file(path);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "'" << from << "' not in " << path;
  text.replace(at, from.size(), to);
  write_file(path, text);
}

// Every regular file under `folder`, relative to it.
std::set<std::string> files_under(const fs::path& folder) {
  std::set<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), folder).generic_string());
  return files;
}

class Install : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string root = (fs::temp_directory_path() / "lawgen-install-XXXXXX").string();
    ASSERT_NE(::mkdtemp(root.data()), nullptr);
    root_ = root;
    prefix_ = root_ / "prefix";
    const Result r = run({CMAKE_EXE, "--install", kBuild.string(), "--prefix", prefix_.string()});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  static Result run(std::vector<std::string> args) { return testproc::run(std::move(args), root_); }

  // Runs and expects exit status 0; the output on failure.
  static Result run_ok(std::vector<std::string> args) {
    const Result r = run(args);
    std::string command;
    for (const auto& a : args) command += a + " ";
    EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.out << r.err;
    return r;
  }

  // No path of this source or build tree in `text` (the installed tools must not know them).
  static void expect_no_tree_paths(const std::string& text, const std::string& what) {
    EXPECT_EQ(text.find(kSource.string()), std::string::npos) << what << " names the source tree:\n" << text;
    EXPECT_EQ(text.find(kBuild.string()), std::string::npos) << what << " names the build tree:\n" << text;
  }

  // The final plant state the installed lawsim reports for pvtol.flat_bs with `args`.
  static std::map<std::string, double> lawsim_final_state(const std::vector<std::string>& args) {
    std::vector<std::string> command = {(prefix_ / "bin" / "lawsim").string(), "--law", "pvtol.flat_bs", "--json"};
    command.insert(command.end(), args.begin(), args.end());
    const Result r = run_ok(command);
    const testjson::Value final_state = testjson::parse(r.out)["summary"]["final_state"];
    std::map<std::string, double> state;
    for (std::size_t i = 0; i < final_state.keys.size(); ++i) state[final_state.keys[i]] = final_state.items[i].number;
    return state;
  }

  // The outside C project configured and built in `build` from a copy of the installed PVTOL
  // example, with `fold` passed as lawgen_add_laws' FOLD when not empty.
  static void build_c_project(const fs::path& build, const std::string& fold = "") {
    const fs::path spec = root_ / "c-spec" / "pvtol";  // the shipped label: pvtol/pvtol.toml
    if (!fs::exists(spec)) {
      fs::create_directories(spec.parent_path());
      fs::copy(prefix_ / "share" / "lawgen" / "examples" / "pvtol", spec, fs::copy_options::recursive);
    }
    std::vector<std::string> configure{CMAKE_EXE, "-S", OUTSIDE_C_PROJECT_DIR, "-B", build.string(),
                                       "-DCMAKE_PREFIX_PATH=" + prefix_.string(), "-DLAWGEN_SPEC=" + (spec / "pvtol.toml").string(),
                                       "-DLAWGEN_EMBED_C=" + (prefix_ / "share" / "lawgen" / "examples" / "embed_c" / "main.c").string()};
    if (!fold.empty()) configure.push_back("-DLAWGEN_FOLD=" + fold);
    run_ok(configure);
    run_ok({CMAKE_EXE, "--build", build.string()});
  }

  // embed_c's final state ("name,..." then "value,...") by name.
  static std::map<std::string, double> embed_c_final_state(const fs::path& build) {
    const Result run = run_ok({(build / "embed_c").string(), "1"});
    std::istringstream csv(run.out);
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    std::map<std::string, double> got;
    std::istringstream names(header), values(row);
    for (std::string name, value; std::getline(names, name, ',') && std::getline(values, value, ',');)
      got[name] = std::stod(value);
    return got;
  }

  static fs::path root_;
  static fs::path prefix_;
};

fs::path Install::root_;
fs::path Install::prefix_;

TEST_F(Install, HoldsEveryFileAUserNeeds) {
  std::set<std::string> expected = {
      "bin/lawgen",
      "bin/lawsim",
      "bin/lawrun",
      "share/doc/lawgen/LICENSE",
      "share/doc/lawgen/COPYING.GPL-2",
      "lib/cmake/lawgen/lawgenConfig.cmake",
      "lib/cmake/lawgen/lawgenConfigVersion.cmake",
      "lib/cmake/lawgen/lawgenTargets.cmake",
      "lib/cmake/lawgen/lawgenAddLaws.cmake",
      "share/lawgen/report/derivation.json",
      "share/lawgen/LICENSE",
  };
  for (const char* folder : {"integrators", "simulation", "output"})
    for (const auto& file : files_under(kSource / "runtime" / folder))
      if (file != "resource_path.hpp")  // the tools' own lookup, no use to a user
        expected.insert("include/lawgen/" + std::string(folder) + "/" + file);
  for (const char* file : {"plugin_entry.cpp", "plugin_abi.hpp"}) expected.insert("share/lawgen/jit/" + std::string(file));
  for (const auto& file : files_under(kSource / "templates")) expected.insert("share/lawgen/templates/" + file);
  for (const auto& file : files_under(kSource / "examples")) expected.insert("share/lawgen/examples/" + file);

  const std::set<std::string> installed = files_under(prefix_);
  for (const auto& file : expected) EXPECT_TRUE(installed.count(file)) << "not installed: " << file;
  for (const char* tool : {"bin/lawgen", "bin/lawsim", "bin/lawrun"}) {
    const auto perms = fs::status(prefix_ / tool).permissions();
    EXPECT_NE(perms & fs::perms::owner_exec, fs::perms::none) << tool << " is not executable";
  }
}

// The tools find their resources relative to themselves: run from a copy of the prefix in another
// folder, they name and read that copy's templates and default spec, nothing of this tree's.
TEST_F(Install, ToolsUseTheirOwnPrefixWhereverItIs) {
  const fs::path moved = root_ / "moved" / "elsewhere";
  fs::create_directories(moved.parent_path());
  fs::copy(prefix_, moved, fs::copy_options::recursive);

  for (const fs::path& p : {prefix_, moved}) {
    const fs::path share = p / "share" / "lawgen";
    const Result help = run_ok({(p / "bin" / "lawgen").string(), "generate", "--help"});
    expect_no_tree_paths(help.out, "lawgen generate --help");
    EXPECT_NE(help.out.find((share / "templates").string()), std::string::npos) << help.out;
    EXPECT_NE(help.out.find((share / "examples" / "pvtol" / "pvtol.toml").string()), std::string::npos) << help.out;
    const Result check_help = run_ok({(p / "bin" / "lawgen").string(), "check", "--help"});
    expect_no_tree_paths(check_help.out, "lawgen check --help");
    const Result lawrun_help = run_ok({(p / "bin" / "lawrun").string(), "--help"});
    expect_no_tree_paths(lawrun_help.out, "lawrun --help");
    EXPECT_NE(lawrun_help.out.find((share / "templates" / "plots").string()), std::string::npos) << lawrun_help.out;
    EXPECT_NE(lawrun_help.out.find((share / "report" / "derivation.json").string()), std::string::npos) << lawrun_help.out;
    const Result lawsim_help = run_ok({(p / "bin" / "lawsim").string(), "--help"});
    expect_no_tree_paths(lawsim_help.out, "lawsim --help");
  }

  // Nor do the binaries' data carry a resource path of this tree. Only the sections a program
  // reads its strings from are looked at: debug information names the source and include folders
  // (generated/ among them), which is no resource path.
  for (const char* tool : {"lawgen", "lawsim", "lawrun"}) {
    const fs::path data = root_ / (std::string(tool) + ".rodata");
    run_ok({"/usr/bin/objcopy", "-O", "binary", "--only-section=.rodata", "--only-section=.data",
            "--only-section=.data.rel.ro", (prefix_ / "bin" / tool).string(), data.string()});
    const std::string binary = read_file(data);
    ASSERT_GT(binary.size(), 1000u) << tool;
    for (const char* resource : {"templates", "examples", "generated"})
      EXPECT_EQ(binary.find((kSource / resource).string()), std::string::npos) << tool << " holds " << kSource / resource;
  }

  // A marker in the moved copy's banner template reaches the generated code: lawgen read the
  // templates of the prefix it runs from.
  const std::string marker = "// lawgen install test: the moved prefix's banner";
  const fs::path banner = moved / "share" / "lawgen" / "templates" / "banner.mustache";
  write_file(banner, read_file(banner) + marker + "\n");
  const fs::path out = root_ / "moved-out";
  run_ok({(moved / "bin" / "lawgen").string(), "generate",
          (moved / "share" / "lawgen" / "examples" / "quadrotor" / "quadrotor.toml").string(), "--out", out.string()});
  EXPECT_NE(read_file(out / "quadrotor" / "laws" / "flat_bs.hpp").find(marker), std::string::npos);
  EXPECT_EQ(read_file(prefix_ / "share" / "lawgen" / "templates" / "banner.mustache").find(marker), std::string::npos);
}

// The installed lawsim, its prefix moved elsewhere, simulates a law its registry lacks straight
// from the installed example spec: it runs the prefix's lawgen and compiles the prefix's plugin
// sources (lawsim --spec), naming nothing of this tree.
TEST_F(Install, TheInstalledLawsimSimulatesALawFromASpec) {
  const fs::path moved = root_ / "moved-for-spec";
  fs::copy(prefix_, moved, fs::copy_options::recursive);
  const Result r = run_ok({(moved / "bin" / "lawsim").string(), "--spec",
                           (moved / "share" / "lawgen" / "examples" / "quadrotor" / "quadrotor.toml").string(), "--law",
                           "quadrotor.flat_bs", "--ic", "1,0,0.5,0,0.2,0", "--t-end", "40", "--json", "--cache-dir",
                           (root_ / "spec-cache").string()});
  EXPECT_EQ(r.err.rfind("lawsim: compiled " + (moved / "share").string(), 0), 0u) << r.err;
  expect_no_tree_paths(r.err, "lawsim --spec");
  const testjson::Value doc = testjson::parse(r.out);
  EXPECT_EQ(doc["verdict"]["class"].string, "converged") << r.out;
  EXPECT_TRUE(doc["summary"]["settled"].boolean) << r.out;
}

// A lawgen copied away from any resources says where it looked and writes nothing.
TEST_F(Install, AToolWithoutItsResourcesFailsClearly) {
  const fs::path lonely = root_ / "lonely" / "bin";
  fs::create_directories(lonely);
  fs::copy_file(prefix_ / "bin" / "lawgen", lonely / "lawgen");
  const fs::path out = root_ / "lonely-out";
  const Result r = run({(lonely / "lawgen").string(), "generate",
                        (prefix_ / "share" / "lawgen" / "examples" / "quadrotor" / "quadrotor.toml").string(),
                        "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--templates: none given"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((root_ / "lonely" / "share" / "lawgen" / "templates").string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const Result no_spec = run({(lonely / "lawgen").string(), "check"});
  EXPECT_EQ(no_spec.exit_code, 2) << no_spec.out << no_spec.err;
  EXPECT_NE(no_spec.err.find("SPEC: none given, and the default spec is not found"), std::string::npos) << no_spec.err;
}

class OutsideProject : public Install {
 protected:
  // The final plant state of the outside project's loop: "name value" lines.
  std::map<std::string, double> fixed_step() {
    std::vector<std::string> args = {(build_ / "fixed_step").string()};
    args.insert(args.end(), kRun.begin(), kRun.end());
    const Result r = run_ok(args);
    std::map<std::string, double> state;
    std::istringstream in(r.out);
    std::string name;
    for (double value = 0; in >> name >> value;) state[name] = value;
    return state;
  }

  // The installed lawsim on the same run, with `set` (--set NAME=VALUE...).
  std::map<std::string, double> lawsim(const std::vector<std::string>& set) {
    std::string ic;
    for (std::size_t i = 2; i < kRun.size(); ++i) ic += (i > 2 ? "," : "") + kRun[i];
    std::vector<std::string> args = {"--method", "rk4", "--t-end", kRun[0], "--h", kRun[1], "--ic", ic};
    for (const auto& s : set) {
      args.push_back("--set");
      args.push_back(s);
    }
    return lawsim_final_state(args);
  }

  void expect_same_run(const std::vector<std::string>& set) {
    const auto outside = fixed_step();
    const auto reference = lawsim(set);
    ASSERT_EQ(reference.size(), 6u);
    for (const auto& [name, value] : reference) {
      ASSERT_TRUE(outside.count(name)) << "the outside project printed no " << name;
      EXPECT_NEAR(outside.at(name), value, kTolerance) << name;
    }
  }

  // Builds the outside project; returns what the build printed.
  std::string build() {
    const Result r = run_ok({CMAKE_EXE, "--build", build_.string()});
    return r.out + r.err;
  }

  fs::path build_ = root_ / "outside-build";
};

TEST_F(OutsideProject, BuildsRunsAsLawsimAndRegeneratesWhenTheSpecChanges) {
  const fs::path spec = root_ / "spec";
  fs::copy(prefix_ / "share" / "lawgen" / "examples" / "pvtol", spec, fs::copy_options::recursive);
  const Result configure = run_ok({CMAKE_EXE, "-S", OUTSIDE_PROJECT_DIR, "-B", build_.string(),
                                   "-DCMAKE_PREFIX_PATH=" + prefix_.string(),
                                   "-DLAWGEN_SPEC=" + (spec / "pvtol.toml").string()});
  ASSERT_EQ(configure.exit_code, 0);
  build();
  const fs::path law = build_ / "laws" / "pvtol" / "laws" / "flat_bs.hpp";
  ASSERT_TRUE(fs::exists(law));
  expect_same_run({});
  const auto before = fixed_step();

  // Nothing changed: nothing regenerated.
  EXPECT_EQ(build().find("lawgen: generating"), std::string::npos);

  // A recipe the spec names (known to the build only through lawgen's depfile).
  replace_once(spec / "recipes" / "flat_backstepping.toml", "d1 = { value = 0.3,", "d1 = { value = 0.6,");
  EXPECT_NE(build().find("lawgen: generating"), std::string::npos);
  EXPECT_NE(read_file(law).find("0.5, 0.6, 0.3, 0.3, 0.3, 0.001 }"), std::string::npos) << read_file(law);
  EXPECT_NE(fixed_step().at("x"), before.at("x"));
  expect_same_run({"d1=0.6"});

  // The spec itself.
  replace_once(spec / "pvtol.toml", "eps = { value = 0.1,", "eps = { value = 0.2,");
  EXPECT_NE(build().find("lawgen: generating"), std::string::npos);
  expect_same_run({"d1=0.6", "eps=0.2"});

  // A template of the installed package.
  const std::string marker = "// lawgen install test: an edited template";
  const fs::path banner = prefix_ / "share" / "lawgen" / "templates" / "banner.mustache";
  write_file(banner, read_file(banner) + marker + "\n");
  EXPECT_NE(build().find("lawgen: generating"), std::string::npos);
  EXPECT_NE(read_file(law).find(marker), std::string::npos);
}

// The embed_c loop from 1 m off the hover in x and y, 1 s at 1 kHz, against lawsim on the same
// sampled loop; the tolerance is test_embed.cpp's (its header says why 1e-10 is ample).
TEST_F(Install, ACProjectGeneratesOneLawAsC99AndRunsIt) {
  const fs::path build = root_ / "outside-c-build";
  build_c_project(build);

  // Only the law and its plant, as the full C99 generation shipped in generated/c99 has them.
  const fs::path laws = build / "laws";
  std::set<std::string> entries;
  std::istringstream manifest(read_file(laws / "MANIFEST"));
  for (std::string line; std::getline(manifest, line);)
    if (!line.empty() && line[0] != '#') entries.insert(line);
  EXPECT_EQ(entries, (std::set<std::string>{"pvtol/laws/flat_bs.h", "pvtol/plant.h"}));
  for (const auto& file : entries)
    EXPECT_EQ(read_file(laws / file), read_file(kSource / "generated" / "c99" / file)) << file;

  const auto got = embed_c_final_state(build);
  const auto want = lawsim_final_state(
      {"--method", "sampled:1000", "--ic", "1,0,1,0,0,0", "--t-end", "1", "--rtol", "1e-12", "--atol", "1e-14"});
  ASSERT_EQ(want.size(), 6u);
  for (const auto& [name, value] : want) {
    ASSERT_TRUE(got.count(name)) << "embed_c printed no " << name;
    EXPECT_NEAR(got.at(name), value, 1e-10) << name;
  }
}

// lawgen_add_laws(... FOLD flat_bs.*) reaches lawgen as --fold: the header's banner says so, the
// folded parameters are marked fixed, the code has fewer operations, and the run (at the
// defaults, which folding keeps) still ends where lawsim's does.
TEST_F(Install, FoldInLawgenAddLawsFoldsTheLawsParameters) {
  const fs::path build = root_ / "outside-c-fold-build";
  build_c_project(build, "flat_bs.*");
  const std::string law = read_file(build / "laws" / "pvtol" / "laws" / "flat_bs.h");
  EXPECT_NE(law.find("--fold flat_bs.*"), std::string::npos) << law.substr(0, 2000);
  EXPECT_NE(law.find("_PARAM_FIXED"), std::string::npos);
  const auto ops = [](const std::string& header) {
    const size_t at = header.find("/// Total ops: ");
    return at == std::string::npos ? -1 : std::stoi(header.substr(at + 15));
  };
  EXPECT_LT(ops(law), ops(read_file(kSource / "generated" / "c99" / "pvtol" / "laws" / "flat_bs.h")));
  const auto got = embed_c_final_state(build);
  const auto want = lawsim_final_state(
      {"--method", "sampled:1000", "--ic", "1,0,1,0,0,0", "--t-end", "1", "--rtol", "1e-12", "--atol", "1e-14"});
  ASSERT_EQ(want.size(), 6u);
  for (const auto& [name, value] : want) {
    ASSERT_TRUE(got.count(name)) << "embed_c printed no " << name;
    EXPECT_NEAR(got.at(name), value, 1e-10) << name;
  }
}

}  // namespace
