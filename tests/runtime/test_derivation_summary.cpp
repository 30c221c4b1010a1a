// lawrun's reader of lawgen's derivation.json: the shipped report's sentences are those its
// Markdown rendering shows, and anything that is not a lawgen derivation report of the version
// lawrun knows is refused with the file and the reason.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "derivation_fixture.hpp"
#include "lawrun/report/derivation_summary.hpp"
#include "lawrun/scenario/scenario.hpp"
#include "output/markdown.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;
using lawrun::DerivationSummary;

TEST(DerivationSummary, TheShippedJsonHasTheSentencesTheShippedMarkdownShows) {
  const auto summary = DerivationSummary::read(LAWRUN_DERIVATION);
  const std::string md = testproc::read_file(fs::path(LAWRUN_DERIVATION).replace_extension(".md"));
  int bullets = 0;
  for (const char* section : {"2.4.1", "3.1", "3.2", "3.3", "flat"}) {
    const std::string* sentence = summary.find(section);
    ASSERT_NE(sentence, nullptr) << section;
    // The Markdown bullet is the same sentence, escaped for Markdown.
    EXPECT_NE(md.find("\n- " + lawsim::markdown_text(*sentence) + "\n"), std::string::npos) << *sentence;
    ++bullets;
  }
  EXPECT_EQ(bullets, 5);
  EXPECT_EQ(summary.find("9.9"), nullptr);
}

TEST(DerivationSummary, TheFixtureReadsBack) {
  const auto s = DerivationSummary::parse(testderivation::derivation_json({{"3.3", "§3.3 B: \"q\" \\ ok"}}), "d.json");
  ASSERT_NE(s.find("3.3"), nullptr);
  EXPECT_EQ(*s.find("3.3"), "§3.3 B: \"q\" \\ ok");
}

void expect_refused(const std::string& text, const std::string& part) {
  try {
    DerivationSummary::parse(text, "d.json");
    ADD_FAILURE() << "accepted: " << text.substr(0, 200);
  } catch (const lawrun::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("d.json", 0), 0u) << e.what();
  }
}

constexpr const char* kHead = R"({"format": "lawgen-derivation", "format_version": 1, )";

TEST(DerivationSummary, MarkdownIsNotJsonAndSaysWhere) {
  expect_refused("# Derivation report\n\n## Summary\n", "d.json:1:1: not JSON");
  expect_refused("{\n  \"format\": \"lawgen-derivation\",\n  \"format_version\": 1,\n  \"summary\": [,]\n}",
                 "d.json:4:");
}

TEST(DerivationSummary, AnotherFormatOrVersionIsRefused) {
  expect_refused(R"({"format": "other", "format_version": 1, "summary": []})", "\"format\" is not \"lawgen-derivation\"");
  expect_refused(R"([1, 2])", "\"format\" is not");
  expect_refused(R"({"format": "lawgen-derivation", "format_version": 2, "summary": []})", "\"format_version\" is not 1");
  expect_refused(R"({"format": "lawgen-derivation", "format_version": "1", "summary": []})", "\"format_version\" is not 1");
}

TEST(DerivationSummary, AMalformedSummaryIsRefused) {
  expect_refused(std::string(kHead) + R"("designs": []})", "no \"summary\" array");
  expect_refused(std::string(kHead) + R"("summary": {}})", "no \"summary\" array");
  expect_refused(std::string(kHead) + R"("summary": [{"section": "3.1", "text": 3}]})", "summary[0] is not");
  expect_refused(std::string(kHead) + R"("summary": [{"section": "3.1", "text": "a"}, {"section": "3.1", "text": "b"}]})",
                 "summary[1]: section \"3.1\" appears twice");
}

TEST(DerivationSummary, HostileNestingAndInvalidUtf8AreRefused) {
  expect_refused(std::string(kHead) + R"("summary": [], "x": )" + std::string(10000, '[') + std::string(10000, ']') + "}",
                 "nested deeper than 16 levels");
  expect_refused(std::string(kHead) + "\"summary\": [{\"section\": \"3.1\", \"text\": \"\xff\xfe\"}]}", "not JSON");
}

TEST(DerivationSummary, AFileThatCannotBeReadIsNamed) {
  try {
    DerivationSummary::read("/nonexistent/derivation.json");
    ADD_FAILURE();
  } catch (const lawrun::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/derivation.json: cannot read the derivation report"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
