// CSV output of a trajectory: a header row of column names, then one row of numbers per output
// sample (RFC 4180, "," separators, "\n" line ends).
//
// A trajectory's columns are, in this order: t, the plant's states, its inputs, the law's
// controller states, the law's monitors (trajectory_columns()). Numbers use the shortest text that
// reads back to the same double; NaN and infinities are written as nan, inf and -inf, which
// common CSV readers (numpy, pandas, MATLAB) understand.
#pragma once

#include <cassert>
#include <cerrno>
#include <cstdio>
#include <initializer_list>
#include <iterator>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <fmt/format.h>

namespace lawsim {

// The most output intervals (duration / output_dt) a trajectory CSV may span: about 100 000 rows,
// some tens of megabytes, so that a mistyped output step is refused instead of filling the disk.
inline constexpr long kMaxTrajectoryRows = 100'000;

inline bool exceeds_row_cap(double duration, double output_dt) {
  return !(duration / output_dt <= static_cast<double>(kMaxTrajectoryRows));
}

// {"t", states..., inputs..., ctrl_states..., monitors...}.
inline std::vector<std::string> trajectory_columns(const std::vector<std::string>& states,
                                                   const std::vector<std::string>& inputs,
                                                   const std::vector<std::string>& ctrl_states,
                                                   const std::vector<std::string>& monitors) {
  std::vector<std::string> columns{"t"};
  for (const auto* names : {&states, &inputs, &ctrl_states, &monitors}) {
    columns.insert(columns.end(), names->begin(), names->end());
  }
  return columns;
}

// The unit of each of trajectory_columns(): "s" for t, then the states' and inputs' units as the
// spec gives them ("" where it gives none), and "" for the controller states and monitors, which
// have none in the spec. Column names stay bare in the CSV header (readers select by name); the
// units travel beside it (lawsim --json, lawrun's plot axes).
inline std::vector<std::string> trajectory_units(const std::vector<std::string>& state_units,
                                                 const std::vector<std::string>& input_units, std::size_t num_ctrl_states,
                                                 std::size_t num_monitors) {
  std::vector<std::string> units{"s"};
  units.insert(units.end(), state_units.begin(), state_units.end());
  units.insert(units.end(), input_units.begin(), input_units.end());
  units.insert(units.end(), num_ctrl_states + num_monitors, std::string());
  return units;
}

namespace detail {
inline std::vector<std::string> strings(const char* const* texts, int count) {
  return count > 0 ? std::vector<std::string>(texts, texts + count) : std::vector<std::string>();
}
}  // namespace detail

// The columns and their units of a generated law's trajectory (a LawInfo of law_table.hpp: a
// template, so that this header needs no generated registry).
template <class LawInfo>
std::vector<std::string> law_trajectory_columns(const LawInfo& law) {
  const auto& plant = *law.plant;
  return trajectory_columns(detail::strings(plant.state_names, plant.num_states),
                            detail::strings(plant.input_names, plant.num_inputs),
                            detail::strings(law.ctrl_state_names, law.num_ctrl_states),
                            detail::strings(law.monitor_names, law.num_monitors));
}

template <class LawInfo>
std::vector<std::string> law_trajectory_units(const LawInfo& law) {
  const auto& plant = *law.plant;
  return trajectory_units(detail::strings(plant.state_units, plant.num_states),
                          detail::strings(plant.input_units, plant.num_inputs),
                          static_cast<std::size_t>(law.num_ctrl_states), static_cast<std::size_t>(law.num_monitors));
}

class CsvWriter {
 public:
  // Writes the header row to `out`, which must stay open while the writer is used. A name
  // containing a comma, a quote or a line break is quoted, with quotes doubled.
  // Throws std::system_error if the write fails.
  CsvWriter(std::FILE* out, std::vector<std::string> columns) : out_(out), columns_(std::move(columns)) {
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      if (i > 0) line_.push_back(',');
      append_field(columns_[i]);
    }
    end_line();
  }

  // Writes the row t, blocks[0]..., blocks[1]..., ...; the blocks' sizes must add up to
  // columns().size() - 1. Throws std::system_error if the write fails.
  void row(double t, std::initializer_list<Eigen::Ref<const Eigen::VectorXd>> blocks) {
    fmt::format_to(std::back_inserter(line_), "{}", t);
    std::size_t count = 1;
    for (const auto& block : blocks) {
      for (Eigen::Index i = 0; i < block.size(); ++i) fmt::format_to(std::back_inserter(line_), ",{}", block[i]);
      count += static_cast<std::size_t>(block.size());
    }
    assert(count == columns_.size());
    (void)count;
    end_line();
  }

  const std::vector<std::string>& columns() const { return columns_; }

 private:
  void append_field(std::string_view name) {
    if (name.find_first_of(",\"\r\n") == std::string_view::npos) {
      line_.append(name.begin(), name.end());
      return;
    }
    line_.push_back('"');
    for (const char ch : name) {
      if (ch == '"') line_.push_back('"');
      line_.push_back(ch);
    }
    line_.push_back('"');
  }

  void end_line() {
    line_.push_back('\n');
    if (std::fwrite(line_.data(), 1, line_.size(), out_) != line_.size()) {
      throw std::system_error(errno, std::generic_category(), "writing CSV");
    }
    line_.clear();
  }

  std::FILE* out_;
  std::vector<std::string> columns_;
  fmt::memory_buffer line_;  // the row being built, reused
};

}  // namespace lawsim
