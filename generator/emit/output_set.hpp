// The files one generation produces, written all-or-nothing.
//
// Everything is rendered in memory first; only then are files written, each to a temporary file
// beside its target and renamed over it, and only when its content changed (so unchanged files
// keep their timestamps and builds stay incremental). A MANIFEST lists the files lawgen owns in
// the folder; files named in the previous manifest but no longer produced are removed.
#pragma once

#include <map>
#include <string>

namespace lawgen::emit {

class OutputSet {
 public:
  void add(const std::string& relative_path, std::string content);
  const std::map<std::string, std::string>& files() const { return files_; }

  // Writes into `folder` (created if missing). Returns the number of files whose content changed.
  int write(const std::string& folder, const std::string& manifest_header) const;

 private:
  std::map<std::string, std::string> files_;
};

}  // namespace lawgen::emit
