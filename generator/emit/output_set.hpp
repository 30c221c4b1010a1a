// The files one generation produces, written all-or-nothing.
//
// Everything is rendered in memory first. write() then builds the complete new folder in a
// sibling staging directory (".<out>.lawgen-stage-XXXXXX", created exclusively): files whose
// content is unchanged are hard-linked from the old folder (so they keep their timestamps and
// builds stay incremental), changed ones are written with the old file's mode, and every entry of
// the old folder that lawgen does not own (not in its MANIFEST: another project's output, a
// user's file) is hard-linked over as it is. After fsync of every file and directory, the staging
// directory is exchanged with the old folder in one renameat2(RENAME_EXCHANGE), the parent is
// fsynced and the old tree removed. A reader, a crash or a kill sees the old folder or the new
// one, never a mix. A MANIFEST lists the files lawgen owns in the folder.
//
// Safety: nothing outside the folder is ever written or deleted. MANIFEST entries must be plain
// relative paths inside the folder (no "..", no absolute path, no symlink on the way): a bad
// entry refuses the whole write (SpecError, nothing changed). Symlinks in the old folder are
// never followed. Concurrent writers are refused: write() takes an exclusive flock on
// "<out>.lawgen-lock" beside the folder and fails with SpecError if another lawgen holds it.
// Stale staging directories of a killed run are removed by the next write().
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace lawgen::emit {

class OutputSet {
 public:
  void add(const std::string& relative_path, std::string content);
  const std::map<std::string, std::string>& files() const { return files_; }

  // Writes into `folder` (created if missing). Returns the number of files whose content changed
  // or that were removed. Every line of `manifest_header` is written as a '#' comment.
  int write(const std::string& folder, const std::string& manifest_header) const;

  // What write() would change in `folder`, without writing anything (`lawgen generate --check`):
  // each file it would add, change or remove (the MANIFEST included), with the old and new text.
  // Reads only the files this set produces and the old MANIFEST, never through a symbolic link.
  struct Difference {
    std::string path;
    std::optional<std::string> before, after;  // no `before`: added; no `after`: removed
  };
  std::vector<Difference> differences(const std::string& folder, const std::string& manifest_header) const;

  // Asked by write() and differences(), before anything is written, with the old MANIFEST's text
  // and the files it lists that this set would remove; it refuses by throwing (a SpecError).
  using RemovalCheck = std::function<void(const std::string& old_manifest, const std::vector<std::string>& removed)>;
  void set_removal_check(RemovalCheck check) { removal_check_ = std::move(check); }

 private:
  std::string manifest_text(const std::string& manifest_header) const;
  void check_removals(const std::string& old_manifest, const std::set<std::string>& old_owned) const;

  std::map<std::string, std::string> files_;
  RemovalCheck removal_check_;
};

// Whether `path` is a plain relative path: not empty, not absolute, no empty, "." or ".."
// component, no backslash and no control character. On false, `why` says what is wrong.
bool is_confined_relative_path(const std::string& path, std::string* why);

}  // namespace lawgen::emit
