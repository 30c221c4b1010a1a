// Running a program from a tool without a shell: posix_spawn with an argv, so that no path or
// argument is ever parsed as shell syntax (spaces, quotes, $(...), a leading '-' stay data).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace lawgen_jit {

// Runs `program` (a path; no PATH search) with `args` as argv (args[0] is the program's name), the
// caller's environment, stdin from /dev/null and stdout and stderr into the files `out` and `err`
// (created 0600). Returns its exit status, or 128 + the signal that killed it. Throws
// std::system_error when it cannot be started.
int run_program(const std::filesystem::path& program, const std::vector<std::string>& args,
                const std::filesystem::path& out, const std::filesystem::path& err);

// `name` as execvp would run it: itself when it holds a '/', else the first executable regular
// file of that name in $PATH. Empty when there is none.
std::filesystem::path find_program(const std::string& name);

bool is_executable_file(const std::filesystem::path& path);

}  // namespace lawgen_jit
