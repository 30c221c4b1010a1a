// Running a command-line tool under limits: a wall-clock timeout (the child is killed, the run
// reported as timed out) and a cap on its address space, so that a hang or an allocation storm
// fails one test quickly instead of taking the machine. Output goes through files, as in
// testproc::run (tests/runtime/subprocess.hpp), whose Result it returns.
#pragma once

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "../runtime/subprocess.hpp"

namespace testproc {

struct Limits {
  std::chrono::milliseconds timeout{20000};
  rlim_t address_space = rlim_t{2} << 30;  // bytes
};

struct LimitedResult {
  Result result;
  bool timed_out = false;
  std::chrono::milliseconds elapsed{0};
};

inline LimitedResult run_limited(std::vector<std::string> args, const std::filesystem::path& scratch, Limits limits) {
  const std::string out = (scratch / ".stdout").string(), err = (scratch / ".stderr").string();
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::system_error(errno, std::generic_category(), "fork");
  if (pid == 0) {  // the child: async-signal-safe calls only
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    if (o < 0 || e < 0 || in < 0 || ::dup2(o, 1) < 0 || ::dup2(e, 2) < 0 || ::dup2(in, 0) < 0) ::_exit(126);
#if !defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer reserves terabytes of address space: its builds go without the limit (the
    // timeout still ends an allocation storm).
    const rlimit as{limits.address_space, limits.address_space};
    if (::setrlimit(RLIMIT_AS, &as) != 0) ::_exit(126);
#endif
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  LimitedResult r;
  int status = 0;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) throw std::system_error(errno, std::generic_category(), "waitpid");
    if (std::chrono::steady_clock::now() - start > limits.timeout) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.elapsed = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - start);
  r.result = {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), read_file(out), read_file(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

}  // namespace testproc
