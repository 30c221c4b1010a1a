// lawrun's output folder, all or nothing: everything is written into a fresh staging folder
// beside it, which then takes its place in one rename (renameat2 RENAME_EXCHANGE when the folder
// exists, so that there is no moment without one). A process killed at any point leaves the old
// output or the new one, never a mixture; at worst a hidden staging folder ".NAME.lawrun-XXXXXX"
// is left beside it.
//
// Replacing a folder removes what was in it, so an existing --out folder is only replaced when it
// is empty or lawrun wrote it (it holds the marker file kMarker; or, from lawrun versions before
// the marker, both report.md and summary.json).
#pragma once

#include <filesystem>
#include <string>

namespace lawrun {

class OutputFolder {
 public:
  // The file in every output folder that says lawrun wrote it.
  static constexpr const char* kMarker = ".lawrun-output";

  // Checks `out` without writing anything: it must name a folder that is absent, empty or lawrun's,
  // under a path of folders. Throws InputError saying what is wrong.
  static std::filesystem::path check(const std::string& out);

  // Creates the staging folder beside `target` (a path check() returned), and the folders above
  // it. Throws std::system_error or std::filesystem::filesystem_error.
  explicit OutputFolder(std::filesystem::path target);
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  // Removes the staging folder unless commit() switched it in.
  ~OutputFolder();

  // Where to write.
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& target() const { return target_; }

  // Writes the marker and puts the staging folder in the target's place; the old output is
  // removed. Throws std::system_error if the switch fails, leaving the old output as it was.
  void commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

}  // namespace lawrun
