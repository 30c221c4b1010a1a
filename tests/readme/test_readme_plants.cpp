// The README's table of the benchmark plants, recomputed from each shipped derivation report
// (generated/<plant>/report/derivation.json, which the regeneration tests tie to lawgen): linear
// controllability (the structure step's exact rank), exact feedback linearizability, and every
// emitted law with the verdict of its closed loop's linearization at the defaults, plus a swing-up
// the report says does not apply. The README must hold the table row for row; on a difference the
// test prints the rows it expects.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "json_parse.hpp"
#include "subprocess.hpp"

namespace {

// The text after `prefix` up to `end` in the first finding that holds `prefix`, or "".
std::string finding_after(const testjson::Value& report, const std::string& prefix, const std::string& end) {
  for (const auto& design : report["designs"].items)
    for (const auto& f : design["findings"].items) {
      const size_t at = f.string.find(prefix);
      if (at == std::string::npos) continue;
      const size_t from = at + prefix.size();
      return f.string.substr(from, f.string.find(end, from) - from);
    }
  return "";
}

bool has_finding(const testjson::Value& report, const std::string& start) {
  for (const auto& design : report["designs"].items)
    for (const auto& f : design["findings"].items)
      if (f.string.rfind(start, 0) == 0) return true;
  return false;
}

// "| cartpole | 4 of 4 | no | lqr: Hurwitz; swing_up: Hurwitz |"
std::string row_of(const std::string& plant) {
  const testjson::Value report = testjson::parse(testproc::read_file(std::string(LAWGEN_GENERATED_DIR) + "/" + plant + "/report/derivation.json"));
  const std::string rank = finding_after(report, "rank [B, AB, ...] = ", " at");
  const std::string linearizable = has_finding(report, "exactly feedback linearizable") ? "yes"
                                   : has_finding(report, "not exactly feedback linearizable") ? "no"
                                                                                               : "?";
  std::string laws;
  for (const auto& design : report["designs"].items)
    for (const auto& law : design["laws"].items)
      for (const auto& check : design["checks"].items)
        if (check["law"].string == "derived") {
          const std::string name = law.string.substr(law.string.find('.') + 1);
          laws += (laws.empty() ? "" : "; ") + name + ": " + check["verdict"].string;
          break;
        }
  if (has_finding(report, "energy swing-up does not apply")) laws += "; energy swing-up: does not apply";
  return "| " + plant + " | " + rank + " | " + linearizable + " | " + laws + " |";
}

TEST(ReadmePlants, TheTableIsWhatTheDerivationReportsSay) {
  const std::string readme = testproc::read_file(README_PATH);
  std::string expected;
  for (const char* plant : {"cartpole", "furuta", "acrobot", "pendubot", "inertia_wheel", "tora", "ball_beam"})
    expected += row_of(plant) + "\n";
  EXPECT_NE(readme.find(expected), std::string::npos) << "README.md should hold these rows, in this order:\n" << expected;
  EXPECT_EQ(expected.find("?"), std::string::npos) << expected;
}

}  // namespace
