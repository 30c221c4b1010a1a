#include "lawrun/running/progress.hpp"

#include <chrono>
#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <unistd.h>

namespace lawrun {

namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string duration_text(double seconds) {
  const long whole = std::lround(seconds);
  if (whole < 60) return fmt::format("{} s", whole);
  if (whole < 3600) return fmt::format("{} min {} s", whole / 60, whole % 60);
  return fmt::format("{} h {} min", whole / 3600, whole % 3600 / 60);
}

}  // namespace

Progress::Style Progress::style_for(bool quiet, std::FILE* out) {
  if (quiet) return Style::kQuiet;
  return ::isatty(::fileno(out)) == 1 ? Style::kTerminal : Style::kLines;
}

Progress::Progress(std::size_t total, std::string what, Style style, std::FILE* out, Clock clock)
    : total_(total), what_(std::move(what)), style_(style), out_(out), clock_(clock ? std::move(clock) : steady_seconds) {
  start_ = clock_();
  last_print_ = start_;
}

std::string Progress::line() const {
  const double elapsed = clock_() - start_;
  const double percent = total_ == 0 ? 100.0 : 100.0 * static_cast<double>(done_) / static_cast<double>(total_);
  std::string text = fmt::format("lawrun: {}/{} {} ({:.1f} %)", done_, total_, what_, percent);
  if (elapsed <= 0.0 || done_ == 0) return text;
  const double rate = static_cast<double>(done_) / elapsed;
  text += fmt::format(", {:.3g} {}/s", rate, what_);
  if (done_ < total_) {
    text += fmt::format(", about {} left", duration_text(static_cast<double>(total_ - done_) / rate));
  } else {
    text += fmt::format(", done in {}", duration_text(elapsed));
  }
  return text;
}

void Progress::print(const std::string& text) {
  if (style_ == Style::kTerminal) {
    const std::size_t blank = printed_width_ > text.size() ? printed_width_ - text.size() : 0;
    fmt::print(out_, "\r{}{}", text, std::string(blank, ' '));
    printed_width_ = text.size();
  } else {
    fmt::print(out_, "{}\n", text);
  }
  std::fflush(out_);
}

void Progress::advance(std::size_t count) {
  if (style_ == Style::kQuiet) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  done_ += count;
  const double now = clock_();
  if (now - last_print_ < (style_ == Style::kTerminal ? kTerminalInterval : kLineInterval) || done_ >= total_) return;
  last_print_ = now;
  print(line());
}

void Progress::finish() {
  if (style_ == Style::kQuiet) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  print(line());
  if (style_ == Style::kTerminal) fmt::print(out_, "\n");
  std::fflush(out_);
}

}  // namespace lawrun
