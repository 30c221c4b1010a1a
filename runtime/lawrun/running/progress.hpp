// Progress of a long job on stderr, so that minutes of simulation are not minutes of silence:
// runs done of the total, the rate and the time left at that rate.
//
// On a terminal the line is rewritten in place (a carriage return, no other control code) at most
// ten times a second; into a file or a pipe (a log, a batch system) a plain line is written at most
// every kLineInterval seconds, never a control code; in both, a last line when the job is done.
// Quiet: nothing at all. Workers call advance() from any thread.
#pragma once

#include <cstddef>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

namespace lawrun {

class Progress {
 public:
  enum class Style { kTerminal, kLines, kQuiet };
  using Clock = std::function<double()>;  // seconds, monotonic

  static constexpr double kTerminalInterval = 0.1;
  static constexpr double kLineInterval = 5.0;

  // kQuiet when `quiet`, else kTerminal when `out` is a terminal, else kLines.
  static Style style_for(bool quiet, std::FILE* out);

  // `what` names the work ("runs"); the clock is std::chrono::steady_clock unless given.
  Progress(std::size_t total, std::string what, Style style, std::FILE* out, Clock clock = {});

  // `count` more runs done.
  void advance(std::size_t count = 1);
  // The last line (on a terminal, ending the rewritten one).
  void finish();

  // "1234/9472 runs (13.0 %), 56.7 runs/s, about 2 min 25 s left"
  std::string line() const;

 private:
  void print(const std::string& text);

  std::size_t total_;
  std::string what_;
  Style style_;
  std::FILE* out_;
  Clock clock_;
  double start_ = 0.0;
  double last_print_ = 0.0;
  std::size_t done_ = 0;
  std::size_t printed_width_ = 0;  // of the line on the terminal, to blank what a shorter one leaves
  mutable std::mutex mutex_;
};

}  // namespace lawrun
