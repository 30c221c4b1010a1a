#include "lawrun/plots/gnuplot.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "lawrun/plots/plots.hpp"

namespace lawrun {

namespace plotting {

namespace {

// Characters as drawn: UTF-8 continuation bytes take no room of their own.
std::size_t drawn_length(const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xc0) != 0x80; }));
}

}  // namespace

mstch::node range_node(const std::optional<Range>& range) {
  if (!range) return false;
  return mstch::map{{"lo", fmt::format("{:.6g}", range->lo)}, {"hi", fmt::format("{:.6g}", range->hi)}};
}

std::vector<std::string> wrapped_lines(const std::string& text, double max_chars) {
  std::vector<std::string> lines;
  std::string line;
  bool first_word = true;
  std::size_t from = 0;
  while (from <= text.size()) {
    std::size_t to = text.find(' ', from);
    if (to == std::string::npos) to = text.size();
    const std::string word = text.substr(from, to - from);
    if (!first_word && static_cast<double>(drawn_length(line) + 1 + drawn_length(word)) > max_chars) {
      lines.push_back(line);
      line = word;
    } else {
      line += (first_word ? "" : " ") + word;
    }
    first_word = false;
    from = to + 1;
  }
  lines.push_back(line);
  return lines;
}

mstch::array title_lines(const std::vector<std::string>& lines) {
  mstch::array nodes;
  for (const auto& line : lines) nodes.push_back(mstch::map{{"first", nodes.empty()}, {"text", line}});
  return nodes;
}

std::string render_gnuplot(const std::string& template_text, const mstch::map& context) {
  mstch::config::escape = gnuplot_quoted;
  return mstch::render(template_text, context);
}

}  // namespace plotting

std::string gnuplot_quoted(const std::string& text) {
  std::string escaped;
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '\'') {
      // gnuplot 5.4's scanner mis-reads a doubled quote at the start of a string or next to
      // another (print '''a' is '' then 'a'), so a quote is drawn as the typographic one.
      escaped += "\u2019";
    } else if (byte < 0x20 || byte == 0x7f) {
      // A newline or CR would end the command and start another; the other control characters
      // have no business in a label.
      escaped += ' ';
    } else {
      escaped += ch;
    }
  }
  return escaped;
}

void run_gnuplot(const std::string& gnuplot, const std::string& script, const std::string& working_dir) {
  // The child reports a failed chdir or exec through a close-on-exec pipe, which a successful
  // exec closes empty.
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) throw PlotError(fmt::format("{}: pipe: {}", script, std::strerror(errno)));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(report[0]);
    ::close(report[1]);
    throw PlotError(fmt::format("{}: fork: {}", script, std::strerror(error)));
  }
  if (pid == 0) {
    ::close(report[0]);
    int error = 0;
    if (::chdir(working_dir.c_str()) == 0) {
      char* const argv[] = {const_cast<char*>(gnuplot.c_str()), const_cast<char*>(script.c_str()), nullptr};
      ::execvp(gnuplot.c_str(), argv);
    }
    error = errno;
    [[maybe_unused]] const auto written = ::write(report[1], &error, sizeof error);
    ::_exit(127);
  }
  ::close(report[1]);
  int error = 0;
  const auto got = ::read(report[0], &error, sizeof error);
  ::close(report[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (got == static_cast<ssize_t>(sizeof error)) {
    if (error == ENOENT) {
      throw PlotError(fmt::format("cannot run '{}': not found (install gnuplot with the pngcairo terminal, or pass "
                                  "--gnuplot PATH)",
                                  gnuplot));
    }
    throw PlotError(fmt::format("cannot run '{}' in {}: {}", gnuplot, working_dir, std::strerror(error)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw PlotError(fmt::format("gnuplot failed on {} in {} ({})", script, working_dir,
                                WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                                                  : std::string("killed by a signal")));
  }
}

}  // namespace lawrun
