// lawsim --spec: the shipped lawsim, whose registry is the PVTOL set, simulating the laws of a spec
// it was not built with (runtime/jit/loader.hpp): lawgen generates, the system compiler compiles a
// shared object, lawsim loads it. Checked: a built-in law loaded from its spec gives the built-in
// numbers; the quadrotor, absent from the registry, runs and settles; the cache (second run cached,
// a changed spec or recipe recompiled, its default place, two lawsims at once); bad setup and
// hostile paths (one line, exit 2, nothing written outside the cache, no path ever read as shell
// syntax); untrusted cache entries and plugins of another ABI or layout refused.
//
// The tests that only need the laws share one cache in the build tree (ctest runs each test in a
// process of its own, at the same time as others: they share it as lawsims do); a test about the
// cache has its own.

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "json_parse.hpp"
#include "law_table.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

using testproc::read_file;
using testproc::Result;

const fs::path kLawsim = LAWSIM_EXE;
const fs::path kLawgen = LAWGEN_EXE;
const fs::path kExamples = LAWGEN_EXAMPLES_DIR;
const fs::path kPluginSources = LAWGEN_JIT_SOURCES;
// The PVTOL comparison's start: x, vx, y, vy, theta, omega.
const std::string kPvtolIc = "0.5,0,-0.3,0,0.1,0";
// One of the quadrotor's numeric expectations (tests/plants/test_quadrotor_flat.cpp): from this
// offset the flat backstepping law settles within 40 s and keeps |theta| below pi/2.
const std::vector<std::string> kQuadrotorRun = {"--law", "quadrotor.flat_bs", "--ic", "1,0,0.5,0,0.2,0", "--t-end", "40"};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_file(const fs::path& path, const std::string& text, fs::perms perms = fs::perms::owner_read | fs::perms::owner_write) {
  { std::ofstream(path, std::ios::binary | std::ios::trunc) << text; }
  fs::permissions(path, perms);
}

void replace_once(const fs::path& path, const std::string& from, const std::string& to) {
  std::string text = read_file(path);
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << "'" << from << "' not in " << path;
  text.replace(at, from.size(), to);
  write_file(path, text);
}

// Every path under `folder`, relative to it (the test's own .stdout/.stderr are gone by then).
std::set<std::string> tree(const fs::path& folder) {
  std::set<std::string> paths;
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    paths.insert(fs::relative(entry.path(), folder).generic_string());
  return paths;
}

// The cache entries (folders named by their key) and anything else left in `cache`.
std::vector<std::string> entries_of(const fs::path& cache) {
  std::vector<std::string> names;
  if (!fs::exists(cache)) return names;
  for (const auto& entry : fs::directory_iterator(cache)) names.push_back(entry.path().filename().string());
  return names;
}

std::string fmt_bytes(std::size_t size) { return "PlantInfo " + std::to_string(size) + " bytes"; }

unsigned mode_of(const fs::path& path) {
  struct stat info {};
  EXPECT_EQ(::lstat(path.c_str(), &info), 0) << path;
  return info.st_mode & 07777;
}

class LawsimSpec : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string root = (fs::temp_directory_path() / "lawsim-spec-XXXXXX").string();
    ASSERT_NE(::mkdtemp(root.data()), nullptr);
    root_ = root;
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  void SetUp() override {
    std::string dir = (root_ / "test-XXXXXX").string();
    ASSERT_NE(::mkdtemp(dir.data()), nullptr);
    dir_ = dir;
  }

  // lawsim with `args`; the compiler is the build's unless `options` sets CXX.
  Result lawsim(const std::vector<std::string>& args, testproc::Options options = {}) const {
    return run(kLawsim, args, std::move(options));
  }
  Result run(const fs::path& exe, const std::vector<std::string>& args, testproc::Options options = {}) const {
    std::vector<std::string> argv{exe.string()};
    argv.insert(argv.end(), args.begin(), args.end());
    bool sets_cxx = false;
    for (const auto& change : options.environment) sets_cxx = sets_cxx || change.rfind("CXX", 0) == 0;
    if (!sets_cxx) options.environment.push_back("CXX");
    return testproc::run(argv, dir_, options);
  }

  // The quadrotor's spec and recipe, copied into `folder` (created) so that a test may change them.
  static fs::path copy_quadrotor(const fs::path& folder, const std::string& spec_name = "quadrotor.toml") {
    fs::create_directories(folder);
    fs::copy(kExamples / "quadrotor" / "recipes", folder / "recipes", fs::copy_options::recursive);
    fs::copy_file(kExamples / "quadrotor" / "quadrotor.toml", folder / spec_name);
    return folder / spec_name;
  }

  static std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
  }

  // Expects exit status 2, nothing on stdout and one line on stderr holding every one of `words`.
  static void expect_refused(const Result& r, const std::vector<std::string>& words) {
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    const auto lines = lines_of(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_EQ(lines[0].rfind("lawsim: error: ", 0), 0u) << lines[0];
    for (const auto& word : words) EXPECT_NE(lines[0].find(word), std::string::npos) << "'" << word << "' not in: " << lines[0];
  }

  // Expects the quadrotor's run to have settled (the numeric expectation of kQuadrotorRun).
  static void expect_quadrotor_settled(const Result& r) {
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const testjson::Value doc = testjson::parse(r.out);
    EXPECT_EQ(doc["law"].string, "quadrotor.flat_bs");
    EXPECT_EQ(doc["verdict"]["class"].string, "converged");
    const testjson::Value& s = doc["summary"];
    EXPECT_TRUE(s["settled"].boolean);
    EXPECT_LT(s["final_state_norm"].number, 1e-3);
    EXPECT_LT(s["max_abs_state"]["theta"].number, 1.5707963267948966);
    EXPECT_GT(s["accepted_steps"].number, 10);
  }

  static fs::path root_;
  const fs::path shared_cache_ = LAWSIM_SPEC_CACHE;
  fs::path dir_;
};

fs::path LawsimSpec::root_;

// The cart-pole's swing-up as a user runs it: the shipped lawsim compiles the shipped spec's law
// (exp, cos, sin of the blend and the energy) and swings the pole up from 0.1 rad off hanging,
// sampled at 1 kHz with the spec's force limit on: converged, some of the time saturated.
TEST_F(LawsimSpec, TheCartpoleSwingsUpFromTheSpecSampledWithItsLimit) {
  const fs::path spec = kExamples / "cartpole" / "cartpole.toml";
  const Result r = lawsim({"--spec", spec.string(), "--cache-dir", shared_cache_.string(), "--law", "cartpole.swing_up", "--ic",
                           "0,0,3.04,0", "--method", "sampled:1000", "--t-end", "20", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const testjson::Value doc = testjson::parse(r.out);
  EXPECT_EQ(doc["verdict"]["class"].string, "converged") << r.out;
  EXPECT_LT(doc["summary"]["settling_time"].number, 15.0) << r.out;
  EXPECT_GT(doc["summary"]["max_abs_state"]["theta"].number, 3.0) << "it started near the bottom";
  EXPECT_GT(doc["summary"]["saturated_fraction"]["F"].number, 0.0) << "the +-10 N limit was on";
}

// The same law from the same generated code, compiled with the same compiler at -O2 (the build's
// RelWithDebInfo level) and driven by the same lawsim code: the same IEEE operations in the same
// order, so every number of the JSON is identical, not merely close (measured: byte-identical).
TEST_F(LawsimSpec, ABuiltInLawLoadedFromItsSpecGivesTheBuiltInNumbers) {
  const fs::path spec = kExamples / "pvtol" / "pvtol.toml";
  const auto args = std::vector<std::string>{"--law", "pvtol.flat_bs", "--ic", kPvtolIc, "--t-end", "40", "--json"};
  const Result loaded = lawsim(with({"--spec", spec.string(), "--cache-dir", shared_cache_.string()}, args));
  const Result built_in = lawsim(args);
  ASSERT_EQ(loaded.exit_code, 0) << loaded.err;
  ASSERT_EQ(built_in.exit_code, 0) << built_in.err;
  EXPECT_EQ(loaded.out, built_in.out);
  const testjson::Value doc = testjson::parse(loaded.out);
  EXPECT_TRUE(doc["summary"]["settled"].boolean) << loaded.out;
  EXPECT_GT(doc["summary"]["max_abs_state"]["x"].number, 0.4) << "the run did not start off the equilibrium";
}

TEST_F(LawsimSpec, TheQuadrotorRunsOnALawsimWithoutItInItsRegistry) {
  expect_refused(lawsim(with(kQuadrotorRun, {"--json"})), {"--law", "unknown law 'quadrotor.flat_bs'"});
  const fs::path spec = kExamples / "quadrotor" / "quadrotor.toml";
  const Result r = lawsim(with({"--spec", spec.string(), "--cache-dir", shared_cache_.string(), "--json"}, kQuadrotorRun));
  expect_quadrotor_settled(r);
  EXPECT_EQ(lines_of(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find(spec.string()), std::string::npos) << r.err;

  // --list-laws lists the spec's laws, and only those.
  const Result listed = lawsim({"--spec", spec.string(), "--cache-dir", shared_cache_.string(), "--list-laws"});
  EXPECT_EQ(listed.exit_code, 0) << listed.err;
  const auto lines = lines_of(listed.out);
  ASSERT_EQ(lines.size(), 1u) << listed.out;
  EXPECT_EQ(lines[0].rfind("quadrotor.flat_bs  quadrotor  6 states, 2 inputs, ", 0), 0u) << lines[0];
  EXPECT_NE(listed.err.find("lawsim: cached"), std::string::npos) << listed.err;
}

// A second run with the same inputs loads the cached plugin; a changed spec or recipe is compiled
// into a new entry, whose laws have the change; what killed lawsims left behind is cleaned up.
TEST_F(LawsimSpec, ASecondRunIsCachedAndAChangedSpecOrRecipeRecompiles) {
  const fs::path spec = copy_quadrotor(dir_ / "quadrotor");
  const fs::path cache = dir_ / "cache";
  const auto args = with({"--spec", spec.string(), "--cache-dir", cache.string(), "--json"}, kQuadrotorRun);

  const Result first = lawsim(args);
  expect_quadrotor_settled(first);
  EXPECT_EQ(first.err.rfind("lawsim: compiled " + spec.string(), 0), 0u) << first.err;
  const auto entries = entries_of(cache);
  ASSERT_EQ(entries.size(), 1u);
  const fs::path plugin = cache / entries[0] / "registry.so";
  const auto compiled_at = fs::last_write_time(plugin);

  const Result second = lawsim(args);
  EXPECT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(second.err.rfind("lawsim: cached " + spec.string(), 0), 0u) << second.err;
  EXPECT_EQ(second.out, first.out);
  EXPECT_EQ(entries_of(cache), entries);
  EXPECT_EQ(fs::last_write_time(plugin), compiled_at);

  replace_once(spec, "g = { value = 9.81", "g = { value = 9.7");
  const Result respecified = lawsim(args);
  EXPECT_EQ(respecified.exit_code, 0) << respecified.err;
  EXPECT_EQ(respecified.err.rfind("lawsim: compiled", 0), 0u) << respecified.err;
  EXPECT_EQ(testjson::parse(respecified.out)["parameters"]["plant"]["g"].number, 9.7);
  EXPECT_EQ(entries_of(cache).size(), 2u);

  const fs::path recipe = dir_ / "quadrotor" / "recipes" / "flat_backstepping.toml";
  const std::string text = read_file(recipe);
  const auto at = text.find("0.5");
  ASSERT_NE(at, std::string::npos) << text;
  write_file(recipe, text.substr(0, at) + "0.75" + text.substr(at + 3));
  const Result rerecipe = lawsim(args);
  EXPECT_EQ(rerecipe.err.rfind("lawsim: compiled", 0), 0u) << rerecipe.err;
  EXPECT_NE(rerecipe.out, respecified.out);
  EXPECT_EQ(entries_of(cache).size(), 3u);

  // The scratch folder of a lawsim killed a day ago goes; a running one's stays.
  fs::create_directory(cache / ".build-killed");
  fs::last_write_time(cache / ".build-killed", fs::file_time_type::clock::now() - std::chrono::hours(25));
  fs::create_directory(cache / ".build-running");
  EXPECT_EQ(lawsim(args).exit_code, 0);
  EXPECT_FALSE(fs::exists(cache / ".build-killed"));
  EXPECT_TRUE(fs::exists(cache / ".build-running"));
}

// Without --cache-dir: $XDG_CACHE_HOME/lawgen when that is absolute, else ~/.cache/lawgen, each
// folder created 0700.
TEST_F(LawsimSpec, TheDefaultCacheIsUnderXdgCacheHomeElseHome) {
  const fs::path spec = kExamples / "quadrotor" / "quadrotor.toml";
  const auto args = with({"--spec", spec.string(), "--json"}, kQuadrotorRun);
  const Result xdg = lawsim(args, {{}, {"XDG_CACHE_HOME=" + (dir_ / "xdg").string(), "HOME=" + (dir_ / "home").string()}});
  expect_quadrotor_settled(xdg);
  EXPECT_EQ(entries_of(dir_ / "xdg" / "lawgen").size(), 1u);
  EXPECT_EQ(mode_of(dir_ / "xdg" / "lawgen"), 0700u);
  EXPECT_EQ(mode_of(dir_ / "xdg"), 0700u);
  EXPECT_FALSE(fs::exists(dir_ / "home"));

  const Result home = lawsim(args, {{}, {"XDG_CACHE_HOME=relative/ignored", "HOME=" + (dir_ / "home").string()}});
  expect_quadrotor_settled(home);
  EXPECT_EQ(entries_of(dir_ / "home" / ".cache" / "lawgen").size(), 1u);
  EXPECT_EQ(mode_of(dir_ / "home" / ".cache" / "lawgen"), 0700u);
  EXPECT_EQ(mode_of(dir_ / "home" / ".cache"), 0700u);
  EXPECT_EQ(mode_of(dir_ / "home"), 0700u);
}

// Two lawsims compiling the same entry at once: the first is held by its compiler with a
// truncated plugin on disk while the second compiles and caches; both load a complete plugin,
// one entry is left and no temporary.
TEST_F(LawsimSpec, TwoLawsimsAtOnceNeverLoadAHalfWrittenPlugin) {
  const fs::path compiler = dir_ / "slow-c++";
  const fs::path hold = dir_ / "hold";
  const fs::path holding = dir_ / "holding";
  write_file(compiler,
             "#!/bin/sh\n"
             "out=; prev=\n"
             "for a in \"$@\"; do [ \"$prev\" = -o ] && out=$a; prev=$a; done\n"
             "\"$REAL_CXX\" \"$@\" || exit 1\n"
             "if [ -e \"$HOLD\" ] && rm \"$HOLD\" 2>/dev/null; then\n"
             "  mv \"$out\" \"$out.full\"; head -c 100 \"$out.full\" > \"$out\"; touch \"$HOLDING\"; sleep 2\n"
             "  mv \"$out.full\" \"$out\"\n"
             "fi\n",
             fs::perms::owner_all);
  write_file(hold, "");
  const fs::path cache = dir_ / "cache";
  const testproc::Options options{{}, {"CXX=" + compiler.string(), std::string("REAL_CXX=") + LAWGEN_BUILD_CXX,
                                       "HOLD=" + hold.string(), "HOLDING=" + holding.string()}};
  const auto args =
      with({"--spec", (kExamples / "quadrotor" / "quadrotor.toml").string(), "--cache-dir", cache.string(), "--json"},
           kQuadrotorRun);
  const fs::path first_dir = dir_ / "first";
  fs::create_directory(first_dir);
  Result first;
  std::thread held([&] {
    std::vector<std::string> argv{kLawsim.string()};
    argv.insert(argv.end(), args.begin(), args.end());
    first = testproc::run(argv, first_dir, options);
  });
  for (int i = 0; i < 600 && !fs::exists(holding); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_TRUE(fs::exists(holding)) << "the first compiler never held";
  const Result second = lawsim(args, options);
  held.join();
  expect_quadrotor_settled(first);
  expect_quadrotor_settled(second);
  EXPECT_EQ(first.out, second.out);
  EXPECT_EQ(entries_of(cache).size(), 1u);
}

// Each failure of the setup or the spec: one line, exit 2, nothing written but the cache folder,
// no entry in it.
TEST_F(LawsimSpec, BadSetupOrSpecIsOneLineAndExitStatus2) {
  const fs::path spec = copy_quadrotor(dir_ / "quadrotor");
  const fs::path cache = dir_ / "cache";
  const auto args = with({"--spec", spec.string(), "--cache-dir", cache.string(), "--json"}, kQuadrotorRun);
  const fs::path garbage_compiler = dir_ / "garbage-c++";
  write_file(garbage_compiler,
             "#!/bin/sh\nprev=\nfor a in \"$@\"; do [ \"$prev\" = -o ] && printf 'not a plugin' > \"$a\"; prev=$a; done\n"
             "exit ${STATUS:-1}\n",
             fs::perms::owner_all);
  write_file(dir_ / "bad.toml", "[plant]\nname = \"x\"\nstates = [\n");
  const std::set<std::string> before = tree(dir_);

  const auto refused = [&](const std::vector<std::string>& a, testproc::Options options, const std::vector<std::string>& words) {
    SCOPED_TRACE(words.front());
    expect_refused(lawsim(a, std::move(options)), words);
    std::set<std::string> after = tree(dir_);
    after.erase("cache");
    EXPECT_EQ(after, before);
    EXPECT_TRUE(entries_of(cache).empty()) << entries_of(cache).front();
  };
  refused(args, {{}, {"CXX=" + (dir_ / "no-such-c++").string()}}, {"no-such-c++", "$CXX", "not an executable file"});
  refused(args, {{}, {"CXX=no-such-compiler-in-path"}}, {"no-such-compiler-in-path", "$PATH"});
  refused(args, {{}, {"CXX=" + garbage_compiler.string()}}, {"compiling the generated laws", "exit status 1"});
  // A compiler that claims success but leaves no loadable plugin: refused, and nothing cached.
  refused(args, {{}, {"CXX=" + garbage_compiler.string(), "STATUS=0"}}, {"cannot load", "registry.so"});
  refused(with(args, {"--lawgen", (dir_ / "no-lawgen").string()}), {}, {"--lawgen", "no-lawgen", "not an executable file"});
  refused(with({"--spec", (dir_ / "bad.toml").string(), "--cache-dir", cache.string()}, kQuadrotorRun), {},
          {(dir_ / "bad.toml").string() + ":3:12", "malformed TOML"});
  refused(with({"--spec", (dir_ / "missing.toml").string(), "--cache-dir", cache.string()}, kQuadrotorRun), {},
          {"missing.toml", "does not exist"});
  // The laws are compiled and cached by now: a law the spec does not have is refused after.
  expect_refused(lawsim({"--spec", spec.string(), "--cache-dir", cache.string(), "--law", "pvtol.flat_bs"}),
                 {"--law", "'pvtol.flat_bs' is not a law of --spec", "quadrotor.flat_bs"});
  expect_refused(lawsim(with({"--cache-dir", cache.string()}, kQuadrotorRun)), {"--cache-dir", "--spec"});
  write_file(dir_ / "a-file", "");
  expect_refused(lawsim(with({"--spec", spec.string(), "--cache-dir", (dir_ / "a-file").string()}, kQuadrotorRun)),
                 {"--cache-dir", "a-file", "not a folder"});
}

// Paths with blanks, quotes, $(...), ; and a leading '-' reach lawgen and the compiler as data:
// the run works and no command in them ever ran.
TEST_F(LawsimSpec, HostilePathsAreData) {
  const std::string hostile = "-x 'q\" $(touch PWNED) `touch PWNED`;touch PWNED";
  const fs::path folder = dir_ / hostile;
  copy_quadrotor(folder, "-spec $(touch PWNED).toml");
  fs::create_directories(dir_ / ("-lawgen " + hostile));
  fs::create_symlink(kLawgen, dir_ / ("-lawgen " + hostile) / "lawgen");
  fs::create_directories(dir_ / ("-cxx " + hostile));
  fs::create_symlink(LAWGEN_BUILD_CXX, dir_ / ("-cxx " + hostile) / "c++");
  const Result r = lawsim(with({"--spec=-spec $(touch PWNED).toml", "--cache-dir=-cache " + hostile,
                                "--lawgen=" + (dir_ / ("-lawgen " + hostile) / "lawgen").string(), "--json"},
                               kQuadrotorRun),
                          {folder, {"CXX=" + (dir_ / ("-cxx " + hostile) / "c++").string()}});
  expect_quadrotor_settled(r);
  EXPECT_EQ(entries_of(folder / ("-cache " + hostile)).size(), 1u);
  // A shell would have run `touch` in lawsim's folder or in this test's.
  for (const auto& entry : fs::recursive_directory_iterator(dir_))
    EXPECT_NE(entry.path().filename(), "PWNED") << "a path ran as a command: " << entry.path();
  EXPECT_FALSE(fs::exists("PWNED")) << "a path ran as a command in " << fs::current_path();
}

// Whoever else can write the cache chooses the code lawsim runs: a cache folder or entry that is
// not the user's, or is writable by group or others, or a plugin that is a symbolic link, is
// refused, and so is a plugin compiled against another law_table.hpp.
TEST_F(LawsimSpec, AnUntrustedCacheOrAForeignPluginIsRefused) {
  const fs::path cache = dir_ / "cache";
  const auto args =
      with({"--spec", (kExamples / "quadrotor" / "quadrotor.toml").string(), "--cache-dir", cache.string(), "--json"},
           kQuadrotorRun);
  expect_quadrotor_settled(lawsim(args));
  const fs::path entry = cache / entries_of(cache).at(0);
  const fs::path plugin = entry / "registry.so";

  const auto with_mode = [&](const fs::path& path, fs::perms perms, const std::vector<std::string>& words) {
    const fs::perms old = fs::status(path).permissions();
    fs::permissions(path, perms, fs::perm_options::add);
    expect_refused(lawsim(args), words);
    fs::permissions(path, old);
  };
  with_mode(cache, fs::perms::group_write, {"--cache-dir", "refusing", "writable by its group"});
  with_mode(cache, fs::perms::others_write, {"--cache-dir", "refusing", "writable by others"});
  with_mode(entry, fs::perms::group_write, {"refusing the cache entry", entry.string(), "writable by its group"});
  with_mode(plugin, fs::perms::others_write, {"refusing the cache entry", plugin.string(), "writable by others"});
  if (::geteuid() == 0) {
    ASSERT_EQ(::lchown(plugin.c_str(), 65534, static_cast<gid_t>(-1)), 0);
    expect_refused(lawsim(args), {"refusing the cache entry", "owned by user 65534"});
    ASSERT_EQ(::lchown(plugin.c_str(), 0, static_cast<gid_t>(-1)), 0);
  }
  fs::rename(plugin, entry / "real.so");
  fs::create_symlink(entry / "real.so", plugin);
  expect_refused(lawsim(args), {"refusing the cache entry", "symbolic link"});
  fs::remove(plugin);
  fs::rename(entry / "real.so", plugin);
  EXPECT_EQ(lawsim(args).exit_code, 0);

  // A lawgen whose law_table.hpp has one more PlantInfo field than lawsim's (another build's),
  // appended after the last one so that the registry still compiles against it.
  const fs::path other_lawgen = dir_ / "other-lawgen";
  write_file(other_lawgen,
             "#!/bin/sh\nout=; prev=\nfor a in \"$@\"; do [ \"$prev\" = --out ] && out=$a; prev=$a; done\n\"" +
                 kLawgen.string() +
                 "\" \"$@\" || exit $?\n"
                 "sed -i '/^struct PlantInfo/,/^};/ s/^  const char\\* const\\* param_units;.*$/&\\n  const double* input_extra;/' "
                 "\"$out/law_table.hpp\"\n",
             fs::perms::owner_all);
  const fs::path other_cache = dir_ / "other-cache";
  expect_refused(lawsim(with({"--spec", (kExamples / "quadrotor" / "quadrotor.toml").string(), "--cache-dir",
                              other_cache.string(), "--lawgen", other_lawgen.string()},
                             kQuadrotorRun)),
                 {"another law_table.hpp", fmt_bytes(sizeof(lawgen_generated::PlantInfo) + sizeof(double*)),
                  "this tool's: " + std::to_string(sizeof(lawgen_generated::PlantInfo))});
  EXPECT_TRUE(entries_of(other_cache).empty());
}

// lawsim in an installed layout finds lawgen beside it and the plugin sources in
// ../share/lawgen/jit; sources of another plugin ABI version are refused, and a lawsim with
// neither says where it looked.
TEST_F(LawsimSpec, AnInstalledLawsimUsesItsPrefixAndRefusesAnotherAbiVersion) {
  const fs::path prefix = dir_ / "prefix";
  fs::create_directories(prefix / "bin");
  fs::create_directories(prefix / "share" / "lawgen" / "jit");
  fs::copy_file(kLawsim, prefix / "bin" / "lawsim");
  const fs::path cache = dir_ / "cache";
  const auto args = with({"--spec", (kExamples / "quadrotor" / "quadrotor.toml").string(), "--cache-dir", cache.string()},
                         kQuadrotorRun);
  expect_refused(run(prefix / "bin" / "lawsim", args), {"lawgen not found", (prefix / "bin" / "lawgen").string()});

  fs::create_symlink(kLawgen, prefix / "bin" / "lawgen");
  expect_refused(run(prefix / "bin" / "lawsim", args), {"plugin sources", (prefix / "share" / "lawgen" / "jit").string()});
  const fs::path jit = prefix / "share" / "lawgen" / "jit";
  for (const char* file : {"plugin_entry.cpp", "plugin_abi.hpp"}) fs::copy_file(kPluginSources / file, jit / file);
  expect_quadrotor_settled(run(prefix / "bin" / "lawsim", with(args, {"--json"})));

  replace_once(jit / "plugin_abi.hpp", "kAbiVersion = 1;", "kAbiVersion = 2;");
  expect_refused(run(prefix / "bin" / "lawsim", args), {"plugin ABI version 2", "reads version 1"});
}

}  // namespace
