// Running a command-line tool from a test: its exit status and what it printed, captured through
// files in a folder of the test's (posix_spawn, no shell).
#pragma once

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>

extern char** environ;

namespace testproc {

struct Result {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// How to run a child other than with this process's folder and environment.
struct Options {
  std::filesystem::path cwd;             // empty: this process's
  std::vector<std::string> environment;  // "NAME=VALUE" sets NAME, "NAME" removes it
};

// Runs args[0] (a path) with the rest as arguments; stdout and stderr go through `scratch`.
inline Result run(std::vector<std::string> args, const std::filesystem::path& scratch, const Options& options = {}) {
  const std::filesystem::path out = std::filesystem::absolute(scratch / ".stdout");
  const std::filesystem::path err = std::filesystem::absolute(scratch / ".stderr");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (!options.cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, options.cwd.c_str());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_words;
  const auto name_of = [](const std::string& word) { return word.substr(0, word.find('=')); };
  for (char** e = environ; *e != nullptr; ++e) {
    bool changed = false;
    for (const auto& change : options.environment) changed = changed || name_of(change) == name_of(*e);
    if (!changed) env_words.emplace_back(*e);
  }
  for (const auto& change : options.environment)
    if (change.find('=') != std::string::npos) env_words.push_back(change);
  std::vector<char*> envp;
  for (auto& word : env_words) envp.push_back(word.data());
  envp.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::system_error(spawned, std::generic_category(), "posix_spawn");
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) throw std::system_error(errno, std::generic_category(), "waitpid");
  Result r{WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), read_file(out), read_file(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

// run() through a scratch folder of this call's own, removed after: for tests that ctest runs in
// parallel processes and that have no folder of their own.
inline Result run(std::vector<std::string> args) {
  std::string scratch = (std::filesystem::temp_directory_path() / "testproc-XXXXXX").string();
  if (::mkdtemp(scratch.data()) == nullptr) throw std::system_error(errno, std::generic_category(), "mkdtemp");
  Result r = run(std::move(args), scratch);
  std::filesystem::remove_all(scratch);
  return r;
}

}  // namespace testproc
