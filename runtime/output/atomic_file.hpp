// A file that appears complete or not at all (POSIX).
//
// The content is written to a temporary file in the same folder as the target, so that the final
// rename(2) stays on one file system and replaces the target atomically. Until commit() succeeds
// the target is neither created nor truncated: destruction without commit() removes the
// temporary and leaves any existing file at the target untouched. The temporary is hidden
// (".NAME.tmp-PID-N") and created with mode 0666 less the umask, like an ordinary new file.
// A process killed before commit() can leave the temporary behind.
#pragma once

#include <cerrno>
#include <cstdio>
#include <string>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace lawsim {

class AtomicFile {
 public:
  // Creates the temporary beside `path`. Throws std::system_error if `path` is a directory or
  // the temporary cannot be created (no such folder, no permission, ...).
  explicit AtomicFile(std::string path) : path_(std::move(path)) {
    struct stat info {};
    if (::stat(path_.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) {
      throw std::system_error(EISDIR, std::generic_category(), path_);
    }
    const auto slash = path_.rfind('/');
    const std::string folder = slash == std::string::npos ? std::string() : path_.substr(0, slash + 1);
    const std::string name = slash == std::string::npos ? path_ : path_.substr(slash + 1);
    for (int attempt = 0;; ++attempt) {
      temp_path_ = folder + "." + name + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(attempt);
      const int fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd >= 0) {
        stream_ = ::fdopen(fd, "w");
        if (stream_ == nullptr) {
          const int error = errno;
          ::close(fd);
          ::unlink(temp_path_.c_str());
          throw std::system_error(error, std::generic_category(), path_);
        }
        return;
      }
      // Another file of that name (a stale temporary, say) only means trying the next name.
      if (errno != EEXIST || attempt == 99) throw std::system_error(errno, std::generic_category(), path_);
    }
  }

  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  ~AtomicFile() {
    if (stream_ != nullptr) std::fclose(stream_);
    if (!committed_) ::unlink(temp_path_.c_str());
  }

  // Where to write; valid until commit().
  std::FILE* stream() const { return stream_; }
  const std::string& path() const { return path_; }

  // Flushes and closes the temporary and renames it onto the target. Throws std::system_error if
  // any of that fails, in which case the temporary is removed and the target left as it was.
  void commit() {
    // A failed write may have left errno unset; EIO then stands for it.
    const auto failure = [] { return errno != 0 ? errno : EIO; };
    errno = 0;
    int error = 0;
    if (std::fflush(stream_) != 0 || std::ferror(stream_) != 0) error = failure();
    if (std::fclose(stream_) != 0 && error == 0) error = failure();
    stream_ = nullptr;
    if (error != 0) throw std::system_error(error, std::generic_category(), path_);
    if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
      throw std::system_error(errno, std::generic_category(), path_);
    }
    committed_ = true;
  }

 private:
  std::string path_;
  std::string temp_path_;
  std::FILE* stream_ = nullptr;
  bool committed_ = false;
};

}  // namespace lawsim
