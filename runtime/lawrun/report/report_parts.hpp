// What the writers of the report share (report.cpp, report_json.cpp, report_robustness.cpp,
// report_region.cpp): number formats, Markdown escaping, and the sections each file writes.
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lawrun/report/report.hpp"
#include "output/json.hpp"
#include "output/markdown.hpp"

namespace lawrun {

// Numbers at the precision of the tables; "—" for none.
inline std::string num(double value) { return fmt::format("{:.3g}", value); }
inline std::string num(const std::optional<double>& value) { return value ? num(*value) : "—"; }

// Text from the scenario file (titles, notes, figures) in Markdown: inert, whatever it holds.
inline std::string md_text(const std::string& text) { return lawsim::markdown_text(text); }

// A Markdown table cell of text lawrun computed: "|" would end it.
inline std::string cell(const std::string& text) {
  std::string escaped;
  for (const char ch : text) {
    if (ch == '|') escaped += '\\';
    escaped += ch;
  }
  return escaped;
}

inline std::string model_of(const Registry& registry, const gen::PlantInfo& plant) {
  return registry.is_design_model(plant) ? "design model" : "true plant";
}

template <class T>
void append_unique(std::vector<T>& items, const T& item) {
  if (std::find(items.begin(), items.end(), item) == items.end()) items.push_back(item);
}

// Whether the run is as designed: no disturbance, no input bias, the law's model exact.
inline bool unperturbed(const PlannedRun& run) {
  return !run.law_model && !run.scenario->disturbance && !run.scenario->input_bias;
}

// The perturbations of a scenario's run with `law_model` in words: the law model, the
// disturbance and the input bias; "nominal" when there is none (report_robustness.cpp).
std::string condition_of(const Scenario& scenario, const std::optional<LawScale>& law_model);

// The "## Robustness" section, when the file has a [robustness] table (report_robustness.cpp).
void write_robustness(std::string& md, const ReportInput& in);
// Its rows as the next JSON value (an object), or null.
void write_robustness_json(lawsim::JsonWriter& json, const ReportInput& in);

// A section per region of attraction (report_region.cpp).
void write_regions(std::string& md, const ReportInput& in);
// The regions' results as the next JSON value (an array).
void write_regions_json(lawsim::JsonWriter& json, const ReportInput& in);

}  // namespace lawrun
