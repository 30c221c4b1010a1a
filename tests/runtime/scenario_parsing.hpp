// Parsing scenario text against the generated registry, and checking the errors it gives: what
// the lawrun scenario tests share.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <string>

#include "lawrun/scenario/scenario.hpp"
#include "lawrun_registry.hpp"

namespace lawrun_test {

inline const lawrun::Registry& registry() {
  static const lawrun::Registry r = generated_registry();
  return r;
}

// `text` parsed as the file "test.toml".
inline lawrun::ScenarioFile parse(const std::string& text) {
  return lawrun::parse_scenario_text(text, "test.toml", registry());
}

// The message of the InputError that parsing `text` throws ("" if it does not throw).
inline std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const lawrun::InputError& e) {
    return e.what();
  }
  return "";
}

// Expects "test.toml:<line>:<column>: ...<part>..." where <line> is that of the first `at` in
// `text`.
inline void expect_error(const std::string& text, const std::string& at, const std::string& part) {
  const std::string error = error_of(text);
  const auto pos = text.find(at);
  ASSERT_NE(pos, std::string::npos) << at;
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n');
  const std::string prefix = "test.toml:" + std::to_string(line) + ":";
  EXPECT_EQ(error.rfind(prefix, 0), 0u) << "error: '" << error << "', expected it to start with '" << prefix << "'";
  EXPECT_NE(error.find(part), std::string::npos) << "error: '" << error << "', expected '" << part << "'";
}

}  // namespace lawrun_test
