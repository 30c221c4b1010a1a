// The README's region-of-attraction figures for flat backstepping, recomputed: the shipped lawrun
// runs the shipped scenario file's flat_roa region (its grid, method, duration and four sweep
// points, read from examples/pvtol/scenarios.toml) for pvtol.flat_bs alone, and the README must
// quote the counts of its summary.json. Release only: 3388 runs of 40 s (about 20 s on two cores).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "folded_text.hpp"
#include "json_parse.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

// The tables of a TOML file by header line ("[run]", "[[region]]"), each with its lines.
std::vector<std::pair<std::string, std::string>> tables_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::pair<std::string, std::string>> tables{{"", ""}};
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] == '[') tables.emplace_back(line, "");
    tables.back().second += line + "\n";
  }
  return tables;
}

TEST(ReadmeRegionsSlow, FlatBacksteppingsCountsAreLawrunsOnTheShippedGrid) {
  std::string scenario;
  for (const auto& [header, text] : tables_of(LAWGEN_SCENARIOS))
    if (header == "[run]" || header == "[sweep]" || header == "[plants.pvtol]") scenario += text;
    else if (header == "[[region]]") {
      const size_t at = text.find("\nlaws = ");
      ASSERT_NE(at, std::string::npos);
      scenario += text.substr(0, at + 1) + "laws = [\"pvtol.flat_bs\"]" + text.substr(text.find('\n', at + 1));
    }
  scenario += "\n[[scenario]]\nname = \"hover\"\ntitle = \"one run, as lawrun needs\"\nic_coordinates = \"pvtol\"\n"
              "ic = [1.0, 0.0, 1.0, 0.0, 0.0, 0.0]\nlaws = [\"pvtol.flat_bs\"]\n";
  std::string dir = (fs::temp_directory_path() / "lawgen-readme-regions-XXXXXX").string();
  ASSERT_NE(::mkdtemp(dir.data()), nullptr);
  std::ofstream(fs::path(dir) / "scenarios.toml") << scenario;
  const testproc::Result r = testproc::run({LAWRUN_EXE, (fs::path(dir) / "scenarios.toml").string(), "--out",
                                            (fs::path(dir) / "out").string(), "--no-plots", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const testjson::Value summary = testjson::parse(testproc::read_file(fs::path(dir) / "out" / "summary.json"));
  std::map<std::string, const testjson::Value*> at;  // "0.1/9.81" -> the region's entry
  for (const auto& region : summary["regions"].items) {
    std::ostringstream key;
    key << region["sweep"]["eps"].number << "/" << region["sweep"]["g"].number;
    at[key.str()] = &region;
  }
  ASSERT_EQ(at.size(), 4u) << "the shipped region's four sweep points";
  const auto n = [&](const std::string& point, const char* field) {
    return std::to_string(static_cast<long>((*at.at(point))[field].number));
  };
  const auto not_converging = [&](const std::string& point) {
    return std::to_string(static_cast<long>((*at.at(point))["bounded"].number + (*at.at(point))["tumbling"].number +
                                            (*at.at(point))["diverged"].number + (*at.at(point))["stalled"].number));
  };
  for (const char* g981 : {"0.1/9.81", "1/9.81"}) {
    EXPECT_EQ(n(g981, "converged"), n("0.1/9.81", "converged")) << "the README gives one count for both eps at g = 9.81";
    EXPECT_EQ(n(g981, "roll_left_band"), n("0.1/9.81", "roll_left_band"));
  }
  const std::vector<std::string> claims{
      "backstepping converges from " + n("0.1/9.81", "converged") + " and *converges after a full roll* from " +
          n("0.1/9.81", "converged_after_roll"),
      "from the " + n("0.1/9.81", "roll_left_band") + " lowest starts",
      "backstepping converges from " + n("0.1/1", "converged") + " of 847 starts at ε = 0.1 and " + n("1/1", "converged") +
          " at ε = 1, after a full roll from " + n("0.1/1", "converged_after_roll") + " and " + n("1/1", "converged_after_roll") +
          " more, and is bounded without converging, tumbling or diverging from " + not_converging("0.1/1") + " and " +
          not_converging("1/1") + "; " + n("0.1/1", "roll_left_band") + " and " + n("1/1", "roll_left_band") +
          " starts pass |θ| = π/2",
      "backstepping does not from " + n("0.1/9.81", "roll_left_band") + " starts"};
  const std::string readme = testtext::folded_text(README_PATH);
  for (const auto& claim : claims) EXPECT_NE(readme.find(claim), std::string::npos) << "README.md should say: " << claim;
  fs::remove_all(dir);
}

}  // namespace
