// Correct but too big: every generated function's operation count (the "/// Total ops: N" line of
// its doc block, which the emitter computes) against the ceiling in op_budgets.txt, for all the
// shipped projects in generated/ (the regeneration tests make sure generated/ is what lawgen
// writes today). In the spirit of GiNaC's check that a result is not only right but small.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <cstdio>
#include <regex>
#include <sstream>
#include <string>

#include "folded_text.hpp"

namespace {

namespace fs = std::filesystem;

// "<path under generated/> <function>" -> ops, from every header's doc blocks.
std::map<std::string, long> shipped_op_counts() {
  const std::regex total(R"(^/// Total ops: (\d+))"), function(R"(\bvoid ([A-Za-z_][A-Za-z0-9_]*)\()");
  std::map<std::string, long> counts;
  for (const auto& e : fs::recursive_directory_iterator(LAWGEN_GENERATED_DIR)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".hpp" && ext != ".h")) continue;
    std::ifstream in(e.path());
    const std::string path = fs::relative(e.path(), LAWGEN_GENERATED_DIR).generic_string();
    long pending = -1;  // the count of the doc block just read, until its function's signature
    for (std::string line; std::getline(in, line);) {
      std::smatch m;
      if (std::regex_search(line, m, total)) {
        pending = std::stol(m[1]);
      } else if (pending >= 0 && std::regex_search(line, m, function)) {
        counts[path + " " + m[1].str()] = pending;
        pending = -1;
      }
    }
  }
  return counts;
}

std::map<std::string, long> budgets() {
  std::ifstream in(LAWGEN_OP_BUDGETS);
  std::map<std::string, long> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string path, name;
    long ops = -1;
    words >> path >> name >> ops;
    out[path + " " + name] = ops;
  }
  return out;
}

TEST(OpBudget, NoGeneratedFunctionIsBiggerThanItsCeiling) {
  const auto counts = shipped_op_counts();
  const auto ceiling = budgets();
  ASSERT_GT(counts.size(), 100u) << "the generated headers' \"Total ops\" lines were not found";
  std::string table;  // what op_budgets.txt would hold today
  for (const auto& [key, ops] : counts) table += key + " " + std::to_string(ops) + "\n";
  for (const auto& [key, ops] : counts) {
    const auto it = ceiling.find(key);
    if (it == ceiling.end()) {
      ADD_FAILURE() << key << ": " << ops << " ops, no line in op_budgets.txt";
      continue;
    }
    EXPECT_LE(ops, it->second) << key << ": correct, but " << ops << " ops against a ceiling of " << it->second;
  }
  for (const auto& [key, ops] : ceiling)
    EXPECT_TRUE(counts.count(key)) << "op_budgets.txt names " << key << ", which generated/ does not have";
  if (HasFailure()) std::printf("The generated functions' counts today:\n%s", table.c_str());
}

// Taking the parameter-only part out of eval never costs a call more: for every C++ law header,
// eval_prepared has at most eval's operations. The README and docs/embedding.md quote flat_bs's
// three counts.
TEST(OpBudget, EvalPreparedIsNeverBiggerThanEvalAndTheDocsQuoteFlatBs) {
  const auto counts = shipped_op_counts();
  int laws = 0;
  for (const auto& [key, ops] : counts) {
    const std::string suffix = " eval_prepared";
    if (key.size() < suffix.size() || key.compare(key.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string header = key.substr(0, key.size() - suffix.size());
    ASSERT_TRUE(counts.count(header + " eval")) << header;
    EXPECT_LE(ops, counts.at(header + " eval")) << header;
    ++laws;
  }
  EXPECT_GT(laws, 20);
  const long eval = counts.at("pvtol/laws/flat_bs.hpp eval"), prepare = counts.at("pvtol/laws/flat_bs.hpp prepare"),
             prepared = counts.at("pvtol/laws/flat_bs.hpp eval_prepared");
  const std::string claim = "`eval_prepared` has " + std::to_string(prepared) + " operations per call instead of `eval`'s " +
                            std::to_string(eval) + " (`prepare`, " + std::to_string(prepare) + " operations, runs once per parameter change)";
  for (const char* doc : {LAWGEN_README_PATH, LAWGEN_EMBEDDING_PATH}) {
    const std::string flat = testtext::folded_text(doc);
    EXPECT_NE(flat.find(claim), std::string::npos) << doc << " should say: " << claim;
  }
}

}  // namespace
