// lawsim's command line: what was given (CommandLine), and the request it checks into (Request),
// every value validated before anything runs or any file is touched.
#pragma once

#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "registry.hpp"
#include "simulation/simulate.hpp"

namespace lawsim_cli {

namespace gen = lawgen_generated;

// Bad input: one line on stderr and exit status 2. Any other exception (a failed write) is
// reported the same way with exit status 4.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class... Args>
[[noreturn]] void usage_error(fmt::format_string<Args...> format, Args&&... args) {
  throw UsageError(fmt::format(format, std::forward<Args>(args)...));
}

// The command line as given, before checking.
struct CommandLine {
  std::string law;
  std::string spec;       // --spec: the laws come from this spec (loaded at run time), not the built-in registry
  std::string cache_dir;  // --cache-dir and --lawgen: for --spec; empty: the defaults
  std::string lawgen;
  bool list_laws = false;
  std::string ic;        // the lists and paths count only if given (see *_given)
  std::string ctrl_ic;
  std::vector<std::string> sets;
  std::string t_end = "10";
  std::string method = "dopri5";
  std::string h = "1e-3";
  std::string rtol = "1e-8";
  std::string atol = "1e-10";
  std::string output_dt = "0.01";
  std::string max_steps = "10000000";
  std::string divergence_bound = "1e6";
  std::string repeat;
  std::string csv;
  bool json = false;
  bool ic_given = false;
  bool ctrl_ic_given = false;
  bool repeat_given = false;
  bool csv_given = false;
};

// A checked request.
struct Request {
  const gen::LawInfo* law = nullptr;
  Eigen::VectorXd plant_params;
  Eigen::VectorXd law_params;
  Eigen::VectorXd x0;
  Eigen::VectorXd c0;
  lawsim::SimOptions sim;
  std::optional<int> repeat;
  std::optional<std::string> csv;
  bool json = false;
};

// The laws lawsim can run: the built-in registry's, or those of --spec.
using LawList = std::vector<const gen::LawInfo*>;

// Checks every option of `cl` against `laws`; a UsageError names the first that is wrong.
Request check(const CommandLine& cl, const LawList& laws);

// The generated names of an array of `count` entries.
std::vector<std::string> names_of(const char* const* names, int count);
std::string join(const std::vector<std::string>& items);
// "dopri5", "rk4 h = 0.001", "sampled 1000 Hz": the method as the summaries name it.
std::string method_name(const lawsim::SimOptions& sim);

}  // namespace lawsim_cli
