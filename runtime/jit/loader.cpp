#include "jit/loader.hpp"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <dlfcn.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include "jit/spawn.hpp"
#include "util/fnv1a.hpp"

#ifndef LAWGEN_JIT_BUILD_CXX
#error "LAWGEN_JIT_BUILD_CXX (the compiler the tools are built with) must be defined by the build"
#endif

namespace lawgen_jit {

namespace fs = std::filesystem;

namespace {

#define LAWGEN_JIT_STRING2(x) #x
#define LAWGEN_JIT_STRING(x) LAWGEN_JIT_STRING2(x)
constexpr const char* kNamespace = LAWGEN_JIT_STRING(LAWGEN_JIT_NAMESPACE);
constexpr const char* kPluginSource = "plugin_entry.cpp";
constexpr const char* kPluginHeader = "plugin_abi.hpp";
constexpr const char* kPluginFile = "registry.so";
constexpr const char* kGeneratedFolder = "generated";

template <class... Args>
[[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
  throw JitError(fmt::format(format, std::forward<Args>(args)...));
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot read '{}'", path.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

// Why `info` (of `path`) is not to be trusted, or "": it must be the user's and writable by no one
// else, since whoever can write it chooses the code the tool runs.
std::string untrusted(const struct stat& info) {
  if (info.st_uid != ::geteuid()) return fmt::format("is owned by user {}, not by you ({})", info.st_uid, ::geteuid());
  if ((info.st_mode & (S_IWGRP | S_IWOTH)) != 0)
    return fmt::format("is writable by {} (mode {:04o})", (info.st_mode & S_IWOTH) != 0 ? "others" : "its group",
                       info.st_mode & 07777);
  return "";
}

// The cache folder, created 0700 (with any missing parent) and checked.
fs::path prepare_cache(const fs::path& dir) {
  fs::path path;
  for (const auto& part : dir) {
    path /= part;
    if (::mkdir(path.c_str(), 0700) != 0 && errno != EEXIST)
      fail("--cache-dir: cannot create '{}': {}", path.string(), std::strerror(errno));
  }
  struct stat info {};
  if (::stat(dir.c_str(), &info) != 0) fail("--cache-dir: '{}': {}", dir.string(), std::strerror(errno));
  if (!S_ISDIR(info.st_mode)) fail("--cache-dir: '{}' is not a folder", dir.string());
  if (const std::string why = untrusted(info); !why.empty())
    fail("--cache-dir: refusing the cache folder '{}': it {}", dir.string(), why);
  return dir;
}

constexpr const char* kScratchPrefix = ".build-";
// A scratch folder older than this was left by a process that was killed: no compile takes a day.
constexpr auto kStaleScratchAge = std::chrono::hours(24);

// A folder of this process's own inside the cache (mkdtemp, 0700), removed unless kept.
class Scratch {
 public:
  explicit Scratch(const fs::path& cache) {
    std::string pattern = (cache / (std::string(kScratchPrefix) + "XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr)
      fail("--cache-dir: cannot create a folder in '{}': {}", cache.string(), std::strerror(errno));
    path_ = pattern;
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  ~Scratch() {
    std::error_code ec;
    if (!path_.empty()) fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  void release() { path_.clear(); }

 private:
  fs::path path_;
};

// Removes the scratch folders of killed processes from `cache`: the user's own folders named as
// Scratch names them and older than kStaleScratchAge.
void remove_stale_scratch(const fs::path& cache) {
  std::error_code ec;
  const auto now = fs::file_time_type::clock::now();
  for (const auto& entry : fs::directory_iterator(cache, ec)) {
    struct stat info {};
    const std::string name = entry.path().filename().string();
    if (name.rfind(kScratchPrefix, 0) != 0 || ::lstat(entry.path().c_str(), &info) != 0 || !S_ISDIR(info.st_mode) ||
        info.st_uid != ::geteuid())
      continue;
    const auto modified = fs::last_write_time(entry.path(), ec);
    if (!ec && now - modified > kStaleScratchAge) fs::remove_all(entry.path(), ec);
  }
}

// Runs `program` with its output in `scratch`; returns its exit status and stderr.
std::pair<int, std::string> run_captured(const fs::path& program, const std::vector<std::string>& args,
                                         const fs::path& scratch, const std::string& what) {
  const fs::path out = scratch / ".stdout";
  const fs::path err = scratch / ".stderr";
  int status = 0;
  try {
    status = run_program(program, args, out, err);
  } catch (const std::system_error& e) {
    fail("cannot run {} '{}': {}", what, program.string(), e.code().message());
  }
  std::string errors = read_text(err);
  fs::remove(out);
  fs::remove(err);
  return {status, errors};
}

void generate(const fs::path& lawgen, const fs::path& spec, const fs::path& out, const fs::path& scratch) {
  const auto [status, errors] =
      // C++ whatever the spec's [output] lang says: the plugin compiles the registry.
      run_captured(lawgen, {"lawgen", "generate", spec.string(), "--out", out.string(), "--namespace", kNamespace,
                            "--lang", "cxx"},
                   scratch, "lawgen");
  if (status == 0) return;
  // lawgen's own one-line message (file:line:col: ...), passed through as the tool's.
  constexpr std::string_view kPrefix = "lawgen: error: ";
  std::vector<std::string> messages;
  for (const auto& line : lines_of(errors)) {
    if (line.rfind(kPrefix, 0) == 0) messages.push_back(line.substr(kPrefix.size()));
  }
  if (messages.empty()) messages = lines_of(errors);
  if (status == 2 && !messages.empty()) fail("{}", fmt::join(messages, " "));
  fail("--spec: lawgen '{}' failed on '{}' (exit status {}){}{}", lawgen.string(), spec.string(), status,
       messages.empty() ? "" : ": ", fmt::join(messages, " "));
}

struct Compiler {
  fs::path path;
  std::string origin;  // for messages: where the choice came from
};

Compiler find_compiler() {
  if (const char* cxx = std::getenv("CXX"); cxx != nullptr && *cxx != '\0') {
    const fs::path found = find_program(cxx);
    if (found.empty()) fail("the C++ compiler '{}' (from $CXX) is not an executable file or not in $PATH", cxx);
    return {found, "$CXX"};
  }
  if (is_executable_file(LAWGEN_JIT_BUILD_CXX)) return {LAWGEN_JIT_BUILD_CXX, "the build's compiler"};
  const fs::path found = find_program("c++");
  if (found.empty())
    fail("no C++ compiler: set CXX, install '{}' (the one this tool was built with) or put c++ in $PATH",
         LAWGEN_JIT_BUILD_CXX);
  return {found, "c++ in $PATH"};
}

const std::vector<std::string>& compile_flags() {
  // -fvisibility=hidden: see plugin_entry.cpp.
  static const std::vector<std::string> flags = {"-O2", "-fPIC", "-shared", "-std=c++17", "-fvisibility=hidden"};
  return flags;
}

// The cache key: everything that decides the plugin's bytes.
std::string fingerprint(const fs::path& generated, const fs::path& plugin_source, const Compiler& cxx) {
  lawgen::Fnv1a h;
  h.u64(kAbiVersion);
  const std::string manifest = read_text(generated / "MANIFEST");
  h.field(manifest);
  for (const auto& entry : lines_of(manifest)) {
    if (entry[0] == '#') continue;
    const fs::path relative(entry);
    bool confined = relative.is_relative();
    for (const auto& part : relative) confined = confined && part != "..";
    if (!confined) fail("--spec: lawgen wrote a MANIFEST entry outside its folder: '{}'", entry);
    h.field(entry);
    h.field(read_text(generated / relative));
  }
  h.field(read_text(plugin_source / kPluginSource));
  h.field(read_text(plugin_source / kPluginHeader));
  struct stat info {};
  if (::stat(cxx.path.c_str(), &info) != 0) fail("the C++ compiler '{}': {}", cxx.path.string(), std::strerror(errno));
  h.field(cxx.path.string());
  h.u64(static_cast<std::uint64_t>(info.st_size));
  h.u64(static_cast<std::uint64_t>(info.st_mtim.tv_sec));
  h.u64(static_cast<std::uint64_t>(info.st_mtim.tv_nsec));
  for (const auto& flag : compile_flags()) h.field(flag);
  return h.hex();
}

void compile(const Compiler& cxx, const fs::path& plugin_source, const fs::path& generated, const std::string& key,
             const fs::path& output, const fs::path& scratch) {
  std::vector<std::string> args = {cxx.path.filename().string()};
  args.insert(args.end(), compile_flags().begin(), compile_flags().end());
  args.push_back(fmt::format("-DLAWGEN_PLUGIN_FINGERPRINT=\"{}\"", key));
  args.push_back("-I" + generated.string());
  args.push_back("-o");
  args.push_back(output.string());
  args.push_back((plugin_source / kPluginSource).string());
  const auto [status, errors] = run_captured(cxx.path, args, scratch, "the C++ compiler");
  if (status == 0 && fs::is_regular_file(output)) return;
  std::string first_error;
  for (const auto& line : lines_of(errors)) {
    if (line.find("error") != std::string::npos) {
      first_error = line;
      break;
    }
  }
  if (first_error.empty() && !lines_of(errors).empty()) first_error = lines_of(errors).front();
  fail("compiling the generated laws with '{}' ({}) failed (exit status {}){}{}", cxx.path.string(), cxx.origin,
       status, first_error.empty() ? "" : ": ", first_error);
}

// An fd, closed on scope exit.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

// Opens `name` (relative to the folder `dir_fd`; `path` in messages) without following a symbolic
// link, and checks that it is a folder (want_dir) or a regular file, and trusted.
int open_trusted(int dir_fd, const fs::path& name, const fs::path& path, int flags, bool want_dir) {
  const int fd = ::openat(dir_fd, name.c_str(), flags | O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0 && errno == ELOOP) fail("refusing the cache entry '{}': it is a symbolic link", path.string());
  if (fd < 0) fail("cannot open the cache entry '{}': {}", path.string(), std::strerror(errno));
  struct stat info {};
  if (::fstat(fd, &info) != 0 || (want_dir ? !S_ISDIR(info.st_mode) : !S_ISREG(info.st_mode))) {
    ::close(fd);
    fail("refusing the cache entry '{}': not a {}", path.string(), want_dir ? "folder" : "regular file");
  }
  if (const std::string why = untrusted(info); !why.empty()) {
    ::close(fd);
    fail("refusing the cache entry '{}': it {}", path.string(), why);
  }
  return fd;
}

// Loads the plugin of `entry` (a cache entry, or the scratch folder it is built in) into `loaded`.
void open_plugin(const fs::path& entry, const std::string& key, LoadedRegistry& loaded) {
  const Fd dir{open_trusted(AT_FDCWD, entry, entry, O_DIRECTORY, true)};
  const fs::path file = entry / kPluginFile;
  const Fd plugin{open_trusted(dir.fd, kPluginFile, file, 0, false)};
  // Loaded through the descriptor just checked, so that the file checked is the file loaded. Never
  // closed: the laws' function pointers are used until the process ends.
  void* handle = ::dlopen(fmt::format("/proc/self/fd/{}", plugin.fd).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) fail("cannot load '{}': {}", file.string(), ::dlerror());
  const auto entry_point = reinterpret_cast<PluginEntryFn>(::dlsym(handle, kEntrySymbol));
  if (entry_point == nullptr)
    fail("'{}' is not a lawgen plugin: it exports no {} (remove the entry to rebuild it)", file.string(), kEntrySymbol);
  const PluginRecord& record = *entry_point();
  if (record.abi_version != kAbiVersion)
    fail("'{}' has plugin ABI version {}, this tool reads version {}: its plugin sources come from another lawgen "
         "build",
         file.string(), record.abi_version, kAbiVersion);
  if (record.layout != kTableLayout)
    fail("'{}' was compiled against another law_table.hpp (PlantInfo {} bytes, LawInfo {} bytes, or fields elsewhere; "
         "this tool's: {} and {}): use the lawgen of the same build as this tool",
         file.string(), record.layout[0], record.layout[kLawLayoutAt], kTableLayout[0], kTableLayout[kLawLayoutAt]);
  if (record.fingerprint == nullptr || key != record.fingerprint)
    fail("'{}' was compiled for another cache key than its folder's: remove the entry to rebuild it", file.string());
  loaded.plants.assign(record.plants, record.plants + record.num_plants);
  loaded.laws.assign(record.laws, record.laws + record.num_laws);
  loaded.design_maps.assign(record.design_maps, record.design_maps + record.num_design_maps);
}

}  // namespace

JitResources find_jit_resources(const fs::path& exe, const fs::path& lawgen_from_build,
                                const fs::path& plugin_source_from_build) {
  JitResources found;
  found.plugin_source = lawsim::find_resource(exe, "jit", plugin_source_from_build, kPluginSource);
  const fs::path dir = exe.parent_path();
  found.lawgen.tried = {dir / "lawgen", (dir / lawgen_from_build).lexically_normal()};
  for (const auto& candidate : found.lawgen.tried) {
    if (is_executable_file(candidate)) {
      found.lawgen.found = candidate;
      break;
    }
  }
  return found;
}

fs::path default_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && fs::path(xdg).is_absolute())
    return fs::path(xdg) / "lawgen";
  const char* home = std::getenv("HOME");
  if (home == nullptr || !fs::path(home).is_absolute())
    fail("--cache-dir: neither XDG_CACHE_HOME nor HOME is an absolute path: give --cache-dir");
  return fs::path(home) / ".cache" / "lawgen";
}

const char* build_compiler() { return LAWGEN_JIT_BUILD_CXX; }

fs::path LoadedRegistry::derivation_report() const { return entry / kGeneratedFolder / "report" / "derivation.json"; }

std::string LoadedRegistry::describe(const fs::path& spec) const {
  return fmt::format("{} {} ({} laws, {:.1f} s): {}", compiled ? "compiled" : "cached", spec.string(), laws.size(),
                     seconds, entry.string());
}

LoadedRegistry load_spec(const LoadOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const fs::path spec = fs::absolute(options.spec);
  fs::path lawgen = options.lawgen;
  if (lawgen.empty()) {
    if (!options.resources.lawgen.ok())
      fail("--spec: lawgen {}: pass --lawgen FILE", options.resources.lawgen.describe());
    lawgen = options.resources.lawgen.found;
  } else if (!is_executable_file(lawgen)) {
    fail("--lawgen: '{}' is not an executable file", lawgen.string());
  }
  lawgen = fs::absolute(lawgen);
  if (!options.resources.plugin_source.ok())
    fail("--spec: the plugin sources ({}) {}", kPluginSource, options.resources.plugin_source.describe());
  const fs::path plugin_source = fs::absolute(options.resources.plugin_source.found);
  const Compiler cxx = find_compiler();
  const fs::path cache = prepare_cache(fs::absolute(options.cache_dir.empty() ? default_cache_dir() : options.cache_dir));

  remove_stale_scratch(cache);
  Scratch scratch(cache);
  const fs::path generated = scratch.path() / kGeneratedFolder;
  generate(lawgen, spec, generated, scratch.path());
  LoadedRegistry loaded;
  const std::string key = fingerprint(generated, plugin_source, cxx);
  loaded.entry = cache / key;
  struct stat info {};
  if (::lstat(loaded.entry.c_str(), &info) == 0) {
    open_plugin(loaded.entry, key, loaded);
    loaded.seconds = elapsed();
    return loaded;
  }
  compile(cxx, plugin_source, generated, key, scratch.path() / kPluginFile, scratch.path());
  fs::remove(fs::path(generated.string() + ".lawgen-lock"));
  // Loaded before it is cached, so that a plugin that does not load never becomes an entry.
  open_plugin(scratch.path(), key, loaded);
  loaded.compiled = true;
  // The whole entry appears at once. Another process that renamed its own first wins: its entry
  // holds the same plugin.
  if (::rename(scratch.path().c_str(), loaded.entry.c_str()) == 0) {
    scratch.release();
  } else if (errno != EEXIST && errno != ENOTEMPTY) {
    fail("--cache-dir: cannot create '{}': {}", loaded.entry.string(), std::strerror(errno));
  }
  loaded.seconds = elapsed();
  return loaded;
}

}  // namespace lawgen_jit
