#include "emit/output_set.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include "spec/errors.hpp"

namespace lawgen::emit {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStageInfix = ".lawgen-stage-";
constexpr size_t kStageRandomChars = 6;  // mkdtemp's XXXXXX

[[noreturn]] void fail(const std::string& what, const fs::path& p, int err) {
  throw std::runtime_error(what + " '" + p.string() + "': " + std::strerror(err));
}

[[noreturn]] void refuse(const fs::path& where, const std::string& problem, int line = 0) {
  throw SpecError(Location{where.string(), "", line, line > 0 ? 1 : 0}, problem);
}

class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

void fsync_path(const fs::path& p) {
  const Fd fd(::open(p.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) fail("cannot open", p, errno);
  if (::fsync(fd.get()) != 0) fail("cannot fsync", p, errno);
}

bool lexists(const fs::path& p, struct stat* st) { return ::lstat(p.c_str(), st) == 0; }

// Whether no existing component of `rel` below `root` is a symlink, so that following
// `root / rel` never leaves `root`.
bool no_symlink_below(const fs::path& root, const fs::path& rel) {
  fs::path p = root;
  for (const auto& part : rel) {
    p /= part;
    struct stat st {};
    if (!lexists(p, &st)) return true;
    if (S_ISLNK(st.st_mode)) return false;
  }
  return true;
}

// The content and stat of `p` if it is a regular file (never read through a symlink).
std::optional<std::string> read_regular(const fs::path& p, struct stat* st) {
  const Fd fd(::open(p.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW));
  if (fd.get() < 0) return std::nullopt;
  if (::fstat(fd.get(), st) != 0 || !S_ISREG(st->st_mode)) return std::nullopt;
  std::string s;
  char buf[1 << 16];
  ssize_t n;
  while ((n = ::read(fd.get(), buf, sizeof buf)) > 0) s.append(buf, static_cast<size_t>(n));
  if (n < 0) fail("cannot read", p, errno);
  return s;
}

// Creates `p` exclusively (never through an existing file or symlink), writes and fsyncs it.
void write_new_file(const fs::path& p, const std::string& content, std::optional<mode_t> mode) {
  const Fd fd(::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666));
  if (fd.get() < 0) fail("cannot create", p, errno);
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd.get(), content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", p, errno);
    }
    done += static_cast<size_t>(n);
  }
  if (mode && ::fchmod(fd.get(), *mode) != 0) fail("cannot set the mode of", p, errno);
  if (::fsync(fd.get()) != 0) fail("cannot fsync", p, errno);
}

// A staged folder: creates directories below `root` without following anything, remembers
// them for the final fsync.
struct Stage {
  fs::path root;
  std::vector<fs::path> dirs;

  void make_parents(const fs::path& rel) {
    fs::path p = root;
    for (auto it = rel.begin(); std::next(it) != rel.end(); ++it) {
      p /= *it;
      struct stat st {};
      if (lexists(p, &st)) {
        if (!S_ISDIR(st.st_mode)) fail("cannot create directory", p, ENOTDIR);
        continue;
      }
      if (::mkdir(p.c_str(), 0777) != 0) fail("cannot create directory", p, errno);
      dirs.push_back(p);
    }
  }
};

struct OldFolder {
  fs::path root;
  std::set<std::string> owned;  // entries of its MANIFEST
  std::string manifest;         // its MANIFEST's text
};

// The old MANIFEST's entries, each checked to stay inside the folder.
void read_manifest(OldFolder& old) {
  const fs::path path = old.root / "MANIFEST";
  struct stat st {};
  if (!lexists(path, &st)) return;
  const auto text = read_regular(path, &st);
  if (!text) refuse(path, "the MANIFEST is not a regular file; remove it or the folder");
  old.manifest = *text;
  size_t start = 0;
  int line = 0;
  while (start < text->size()) {
    const size_t end = std::min(text->find('\n', start), text->size());
    const std::string entry = text->substr(start, end - start);
    start = end + 1;
    ++line;
    if (entry.empty() || entry[0] == '#') continue;
    std::string why;
    if (!is_confined_relative_path(entry, &why))
      refuse(path, "entry '" + entry + "' is not a path inside the folder (" + why +
                       "); lawgen deletes what its MANIFEST lists, so it refuses to write: fix or remove the entry", line);
    // Its directories must be real ones; the entry itself may be a link: it is replaced, never followed.
    if (!no_symlink_below(old.root, fs::path(entry).parent_path()))
      refuse(path, "entry '" + entry + "' goes through a symbolic link; lawgen never follows one out of the folder: "
                   "fix or remove the entry", line);
    old.owned.insert(entry);
  }
}

// Hard-links every entry of the old folder that lawgen does not own into the stage, keeping
// directory modes; entries at paths the new generation produces are replaced by the new files.
// Returns whether the directory `rel` held anything.
bool carry_over(const OldFolder& old, Stage& stage, const fs::path& rel) {
  bool any = false;
  for (const auto& entry : fs::directory_iterator(old.root / rel)) {
    const fs::path name = entry.path().filename();
    const fs::path sub = rel / name;
    any = true;
    if (rel.empty() && name == "MANIFEST") continue;
    if (name.extension() == ".lawgen-tmp") continue;  // the temporary files of lawgen before 0.2
    struct stat st {}, staged {};
    if (!lexists(entry.path(), &st)) continue;
    const fs::path target = stage.root / sub;
    const bool exists = lexists(target, &staged);
    if (S_ISDIR(st.st_mode)) {
      if (exists && !S_ISDIR(staged.st_mode)) continue;
      if (!exists) {
        if (::mkdir(target.c_str(), 0777) != 0) fail("cannot create directory", target, errno);
        stage.dirs.push_back(target);
      }
      const bool nonempty = carry_over(old, stage, sub);
      // A directory that held only files lawgen no longer produces goes with them.
      if (!exists && nonempty && fs::is_empty(target)) {
        fs::remove(target);
        stage.dirs.pop_back();
        continue;
      }
      if (::chmod(target.c_str(), st.st_mode & 07777) != 0) fail("cannot set the mode of", target, errno);
      continue;
    }
    if (old.owned.count(sub.generic_string()) || exists) continue;
    if (::linkat(AT_FDCWD, entry.path().c_str(), AT_FDCWD, target.c_str(), 0) != 0) fail("cannot link", target, errno);
  }
  return any;
}

mode_t process_umask() {
  const mode_t m = ::umask(0);
  ::umask(m);
  return m;
}

// Removes staging directories left by a killed run: only names of the exact staging pattern.
void remove_stale_stages(const fs::path& parent, const std::string& prefix) {
  for (const auto& entry : fs::directory_iterator(parent)) {
    const std::string name = entry.path().filename().string();
    if (name.size() != prefix.size() + kStageRandomChars || name.compare(0, prefix.size(), prefix) != 0) continue;
    bool pattern = true;
    for (size_t i = prefix.size(); i < name.size(); ++i)
      pattern = pattern && std::isalnum(static_cast<unsigned char>(name[i]));
    if (pattern && entry.is_directory() && !entry.is_symlink()) fs::remove_all(entry.path());
  }
}

std::string comment_lines(const std::string& header) {
  std::string out;
  size_t start = 0;
  while (start < header.size()) {
    const size_t end = std::min(header.find_first_of("\r\n", start), header.size());
    const std::string line = header.substr(start, end - start);
    if (!line.empty()) out += (line[0] == '#' ? "" : "# ") + line + "\n";
    start = end + 1;
  }
  return out;
}

}  // namespace

bool is_confined_relative_path(const std::string& path, std::string* why) {
  auto no = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (path.empty()) return no("empty");
  if (path[0] == '/') return no("absolute");
  for (char c : path) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return no("a control character");
    if (c == '\\') return no("a backslash");
  }
  size_t start = 0;
  while (start <= path.size()) {
    const size_t end = std::min(path.find('/', start), path.size());
    const std::string part = path.substr(start, end - start);
    if (part.empty()) return no("an empty component");
    if (part == "." || part == "..") return no("a '" + part + "' component");
    start = end + 1;
  }
  return true;
}

void OutputSet::add(const std::string& relative_path, std::string content) {
  if (relative_path == "MANIFEST") throw std::invalid_argument("MANIFEST is reserved");
  std::string why;
  if (!is_confined_relative_path(relative_path, &why))
    throw std::invalid_argument("generated file '" + relative_path + "' is not a path inside the folder: " + why);
  if (!files_.emplace(relative_path, std::move(content)).second)
    throw std::invalid_argument("two generated files named '" + relative_path + "'");
}

std::string OutputSet::manifest_text(const std::string& manifest_header) const {
  std::string manifest = comment_lines(manifest_header);
  for (const auto& [path, content] : files_) manifest += path + "\n";
  return manifest;
}

void OutputSet::check_removals(const std::string& old_manifest, const std::set<std::string>& old_owned) const {
  if (!removal_check_) return;
  std::vector<std::string> removed;
  for (const auto& path : old_owned)
    if (!files_.count(path)) removed.push_back(path);
  removal_check_(old_manifest, removed);
}

std::vector<OutputSet::Difference> OutputSet::differences(const std::string& folder,
                                                          const std::string& manifest_header) const {
  fs::path root = fs::path(folder).lexically_normal();
  if (fs::is_symlink(root)) root = fs::canonical(root);  // as write(): where the named link points
  struct stat root_st {};
  const bool root_exists = lexists(root, &root_st);
  if (root_exists && !S_ISDIR(root_st.st_mode)) refuse(root, "the output folder exists and is not a directory");
  OldFolder old{root, {}, {}};
  if (root_exists) read_manifest(old);
  check_removals(old.manifest, old.owned);

  std::vector<Difference> out;
  auto previous = [&](const std::string& path) -> std::optional<std::string> {
    struct stat st {};
    if (!root_exists || !no_symlink_below(old.root, fs::path(path).parent_path())) return std::nullopt;
    return read_regular(old.root / path, &st);
  };
  for (const auto& [path, content] : files_) {
    auto before = previous(path);
    if (!before || *before != content) out.push_back({path, std::move(before), content});
  }
  for (const auto& path : old.owned)
    if (!files_.count(path)) out.push_back({path, previous(path), std::nullopt});
  const std::string manifest = manifest_text(manifest_header);
  if (!root_exists || old.manifest != manifest)
    out.push_back({"MANIFEST", root_exists ? std::optional<std::string>(old.manifest) : std::nullopt, manifest});
  return out;
}

int OutputSet::write(const std::string& folder, const std::string& manifest_header) const {
  fs::path root = fs::path(folder).lexically_normal();
  if (root.filename().empty()) root = root.parent_path();  // "out/"
  if (fs::is_symlink(root)) root = fs::canonical(root);  // the user named the link: write where it points
  const std::string name = root.filename().string();
  if (name.empty() || name == "." || name == ".." || root == root.root_path())
    refuse(folder, "the output folder must be named by its own name (not '.', '..' or '/'), so that it can be replaced");
  const fs::path parent = root.parent_path().empty() ? fs::path(".") : root.parent_path();
  fs::create_directories(parent);

  // One writer at a time; the lock file stays (removing it would let two writers lock two files).
  const fs::path lock_path = parent / (name + ".lawgen-lock");
  const Fd lock(::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0666));
  if (lock.get() < 0) fail("cannot open the lock file", lock_path, errno);
  if (::flock(lock.get(), LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK)
      refuse(root, "another lawgen is writing this folder (it holds " + lock_path.string() + "); try again when it is done");
    fail("cannot lock", lock_path, errno);
  }
  struct stat root_st {};
  const bool root_exists = lexists(root, &root_st);
  if (root_exists && !S_ISDIR(root_st.st_mode)) refuse(root, "the output folder exists and is not a directory");
  if (root_exists) {
    const fs::path here = fs::current_path(), there = fs::canonical(root);
    if (std::mismatch(there.begin(), there.end(), here.begin(), here.end()).first == there.end())
      refuse(root, "the output folder contains the current directory; lawgen replaces the whole folder: run it from elsewhere");
  }
  const std::string stage_prefix = "." + name + kStageInfix;
  remove_stale_stages(parent, stage_prefix);

  OldFolder old{root, {}, {}};
  if (root_exists) read_manifest(old);
  check_removals(old.manifest, old.owned);

  const std::string manifest = manifest_text(manifest_header);

  std::string stage_template = (parent / (stage_prefix + std::string(kStageRandomChars, 'X'))).string();
  if (!::mkdtemp(stage_template.data())) fail("cannot create a staging directory", stage_template, errno);
  Stage stage{stage_template, {}};
  int changed = 0;
  try {
    for (const auto& [path, content] : files_) {
      const fs::path old_path = root / path;
      const fs::path target = stage.root / path;
      stage.make_parents(path);
      struct stat st {};
      const auto previous = root_exists && no_symlink_below(root, path) ? read_regular(old_path, &st) : std::nullopt;
      if (previous && *previous == content) {
        if (::link(old_path.c_str(), target.c_str()) != 0) fail("cannot link", target, errno);
        continue;
      }
      write_new_file(target, content, previous ? std::optional<mode_t>(st.st_mode & 07777) : std::nullopt);
      ++changed;
    }
    for (const auto& path : old.owned)
      if (!files_.count(path)) ++changed;
    struct stat manifest_st {};
    const bool manifest_existed = lexists(root / "MANIFEST", &manifest_st);
    write_new_file(stage.root / "MANIFEST", manifest,
                   manifest_existed ? std::optional<mode_t>(manifest_st.st_mode & 07777) : std::nullopt);
    if (root_exists && changed == 0 && manifest == old.manifest) {
      fs::remove_all(stage.root);  // nothing to change: the folder stays as it is, inode and all
      return 0;
    }
    if (root_exists) carry_over(old, stage, {});
    const mode_t mode = root_exists ? (root_st.st_mode & 07777) : (0777 & ~process_umask());
    if (::chmod(stage.root.c_str(), mode) != 0) fail("cannot set the mode of", stage.root, errno);
    for (const auto& d : stage.dirs) fsync_path(d);
    fsync_path(stage.root);

    const unsigned flags = root_exists ? RENAME_EXCHANGE : RENAME_NOREPLACE;
    if (::renameat2(AT_FDCWD, stage.root.c_str(), AT_FDCWD, root.c_str(), flags) != 0)
      fail(root_exists ? "cannot exchange the new folder with" : "cannot move the new folder to", root, errno);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(stage.root, ignored);
    throw;
  }
  fsync_path(parent);
  // After the exchange the staging name holds the old tree; a kill here leaves it for the next run.
  if (root_exists) fs::remove_all(stage.root);
  return changed;
}

}  // namespace lawgen::emit
