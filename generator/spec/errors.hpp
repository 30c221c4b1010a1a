// The one error type of bad input. Every message names the file, the key and what is wrong, so
// that `lawgen` and `lawsim` can print it and exit non-zero before any output is written.
#pragma once

#include <stdexcept>
#include <string>

namespace lawgen {

struct Location {
  std::string file;  // the spec or recipe file, as the user named it
  std::string key;   // dotted TOML key path, e.g. "lagrangian.forces.theta"
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;
};

class SpecError : public std::runtime_error {
 public:
  SpecError(Location where, const std::string& problem)
      : std::runtime_error(format(where, problem)), where_(std::move(where)), problem_(problem) {}

  const Location& where() const { return where_; }
  const std::string& problem() const { return problem_; }

 private:
  static std::string format(const Location& w, const std::string& problem) {
    std::string s = w.file.empty() ? std::string("<input>") : w.file;
    if (w.line > 0) s += ":" + std::to_string(w.line) + ":" + std::to_string(w.column);
    s += ": ";
    if (!w.key.empty()) s += "key '" + w.key + "': ";
    return s + problem;
  }

  Location where_;
  std::string problem_;
};

// A failure of the generator's own algebra (an identity that should hold does not). Distinct from
// SpecError: it is a bug or an unsupported case, never the user's input.
class DerivationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lawgen
