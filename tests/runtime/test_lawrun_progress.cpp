// lawrun's progress line (running/progress.hpp) on a clock of the test's: how often it is
// written, in which form on a terminal and off one, and its numbers.

#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "lawrun/running/progress.hpp"

namespace {

using lawrun::Progress;

// What was written to a temporary file.
std::string contents(std::FILE* file) {
  std::fflush(file);
  std::string text(static_cast<std::size_t>(std::ftell(file)), '\0');
  std::rewind(file);
  text.resize(std::fread(text.data(), 1, text.size(), file));
  std::fseek(file, 0, SEEK_END);
  return text;
}

class ProgressTest : public ::testing::Test {
 protected:
  void SetUp() override { file_ = std::tmpfile(); }
  void TearDown() override { std::fclose(file_); }

  Progress make(Progress::Style style, std::size_t total) {
    return Progress(total, "runs", style, file_, [this] { return now_; });
  }

  std::FILE* file_ = nullptr;
  double now_ = 100.0;
};

TEST_F(ProgressTest, OffATerminalALineAtMostEveryFiveSeconds) {
  Progress p = make(Progress::Style::kLines, 100);
  now_ += 1.0;
  p.advance(10);
  EXPECT_EQ(contents(file_), "") << "not before 5 s";
  now_ += 4.5;  // 5.5 s in, 20 done
  p.advance(10);
  EXPECT_EQ(contents(file_), "lawrun: 20/100 runs (20.0 %), 3.64 runs/s, about 22 s left\n");
  now_ += 1.0;
  p.advance(10);
  const std::string so_far = contents(file_);
  EXPECT_EQ(std::count(so_far.begin(), so_far.end(), '\n'), 1) << "not again within 5 s";
  now_ += 100.0;
  p.advance(70);  // all done: the last line is finish()'s
  p.finish();
  const std::string text = contents(file_);
  EXPECT_EQ(text.substr(text.find('\n') + 1), "lawrun: 100/100 runs (100.0 %), 0.939 runs/s, done in 1 min 47 s\n");
  EXPECT_EQ(text.find_first_of("\r\x1b"), std::string::npos);
}

TEST_F(ProgressTest, OnATerminalTheLineIsRewrittenInPlace) {
  Progress p = make(Progress::Style::kTerminal, 4000);
  now_ += 0.05;
  p.advance();
  EXPECT_EQ(contents(file_), "") << "at most ten times a second";
  now_ += 3600.0;
  p.advance();
  now_ += 1.0;
  p.advance(999);
  p.finish();
  const std::string text = contents(file_);
  EXPECT_EQ(text.front(), '\r');
  EXPECT_EQ(std::count(text.begin(), text.end(), '\r'), 3);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << "a line break only at the end";
  EXPECT_NE(text.find("lawrun: 2/4000 runs (0.1 %), 0.000556 runs/s, about 1999 h 1 min left"), std::string::npos)
      << text;
  // The shorter last line blanks what is left of the longer one.
  const auto last = text.rfind('\r');
  EXPECT_EQ(text.substr(last + 1, 33), "lawrun: 1001/4000 runs (25.0 %), ");
  EXPECT_EQ(text.back(), '\n');
}

TEST_F(ProgressTest, QuietWritesNothing) {
  Progress p = make(Progress::Style::kQuiet, 10);
  now_ += 60.0;
  p.advance(10);
  p.finish();
  EXPECT_EQ(contents(file_), "");
  EXPECT_EQ(Progress::style_for(true, file_), Progress::Style::kQuiet);
  EXPECT_EQ(Progress::style_for(false, file_), Progress::Style::kLines) << "a file is not a terminal";
}

}  // namespace
