#include "lawrun/output/output_folder.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "lawrun/scenario/scenario.hpp"

namespace lawrun {

namespace fs = std::filesystem;

namespace {

// The staging folder's name is the target's with this around it; mkdtemp fills the Xs.
std::string staging_name(const fs::path& target) { return "." + target.filename().string() + ".lawrun-XXXXXX"; }

// Whether replacing `folder` (an existing folder) loses nothing lawrun did not write.
bool replaceable(const fs::path& folder) {
  std::error_code ec;
  if (fs::is_empty(folder, ec) && !ec) return true;
  if (fs::exists(folder / OutputFolder::kMarker, ec)) return true;
  return fs::is_regular_file(folder / "report.md", ec) && fs::is_regular_file(folder / "summary.json", ec);
}

[[noreturn]] void fail_errno(const std::string& what) {
  throw std::system_error(errno, std::generic_category(), what);
}

}  // namespace

fs::path OutputFolder::check(const std::string& out) {
  const auto bad = [&](const std::string& problem) { throw InputError(fmt::format("--out {}: {}", out, problem)); };
  if (out.empty()) bad("an empty path");
  std::error_code ec;
  fs::path target = fs::absolute(out, ec).lexically_normal();
  if (ec) bad(ec.message());
  if (!target.has_filename()) target = target.parent_path();  // "out/" is "out"
  // Through symbolic links to the folder the switch actually replaces.
  target = fs::weakly_canonical(target, ec);
  if (ec) bad(ec.message());
  if (target == target.root_path() || !target.has_filename()) bad("names no folder that could be replaced");
  if (staging_name(target).size() > 255) bad("the folder's name is too long");

  const fs::file_status status = fs::status(target, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) bad("exists and is not a folder");
    if (!replaceable(target)) {
      bad(fmt::format("a folder lawrun did not write (it has no {}); lawrun replaces its output folder whole, so "
                      "name a new or empty folder",
                      kMarker));
    }
    return target;
  }
  // The nearest existing folder above: a file there ("file/sub") would fail only at mkdir.
  for (fs::path above = target.parent_path();; above = above.parent_path()) {
    const fs::file_status s = fs::status(above, ec);
    if (fs::exists(s)) {
      if (!fs::is_directory(s)) bad(fmt::format("{} is not a folder", above.string()));
      if (::access(above.c_str(), W_OK | X_OK) != 0) bad(fmt::format("cannot write in {}", above.string()));
      break;
    }
    if (above == above.root_path()) break;
  }
  return target;
}

OutputFolder::OutputFolder(fs::path target) : target_(std::move(target)) {
  fs::create_directories(target_.parent_path());
  // mkdtemp creates it exclusively, with a name no other run has.
  std::string pattern = (target_.parent_path() / staging_name(target_)).string();
  if (::mkdtemp(pattern.data()) == nullptr) fail_errno(pattern);
  staging_ = pattern;
}

OutputFolder::~OutputFolder() {
  std::error_code ignored;
  // After commit() the staging name holds the old output, already removed, or nothing.
  if (!committed_) fs::remove_all(staging_, ignored);
}

void OutputFolder::commit() {
  {
    std::ofstream marker(staging_ / kMarker);
    marker << "This folder was written by lawrun, which replaces it whole on its next run into it.\n";
    if (!marker.flush()) throw std::system_error(EIO, std::generic_category(), (staging_ / kMarker).string());
  }
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_NOREPLACE) != 0) {
    if (errno != EEXIST && errno != ENOTEMPTY) fail_errno(target_.string());
    // The folder was checked before the runs; whatever came since is not replaced either.
    if (!fs::is_directory(target_) || !replaceable(target_)) {
      throw std::system_error(ENOTEMPTY, std::generic_category(),
                              target_.string() + " changed while lawrun ran; the new output is not switched in");
    }
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
      fail_errno(target_.string());
    }
  }
  committed_ = true;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);  // the old output, if there was one
}

}  // namespace lawrun
