#include "lawrun/report/derivation_summary.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lawrun/scenario/scenario.hpp"
#include "output/derivation_format.hpp"

namespace lawrun {

namespace {

using lawsim::kDerivationFormat;
using lawsim::kDerivationFormatVersion;
// Deeper than any report lawgen writes (5 levels), shallow enough that hostile nesting costs nothing.
constexpr int kMaxDepth = 16;

// "L:C" of the byte nlohmann stopped at (its `byte` counts from 1).
std::string position(const std::string& text, std::size_t byte) {
  const std::size_t pos = std::min(byte == 0 ? 0 : byte - 1, text.size());
  const auto before = text.begin() + static_cast<std::ptrdiff_t>(pos);
  const auto line = 1 + std::count(text.begin(), before, '\n');
  const auto last_nl = text.rfind('\n', pos == 0 ? std::string::npos : pos - 1);
  const std::size_t column = pos == 0 || last_nl == std::string::npos ? pos : pos - last_nl - 1;
  return fmt::format("{}:{}", line, column + 1);
}

// nlohmann's reason without its "[json.exception...] parse error at line L, column C: " prefix,
// and with the input bytes it quotes ("last read: '...'") made printable.
std::string reason(const char* what) {
  std::string m = what;
  if (const auto k = m.find(": "); k != std::string::npos) m = m.substr(k + 2);
  for (char& ch : m)
    if (static_cast<unsigned char>(ch) < 0x20 || static_cast<unsigned char>(ch) >= 0x7f) ch = '?';
  return m;
}

}  // namespace

DerivationSummary DerivationSummary::read(const std::string& path) {
  return parse(read_input_file(path, "the derivation report (--derivation)"), path);
}

DerivationSummary DerivationSummary::parse(const std::string& text, const std::string& path) {
  using nlohmann::json;
  bool too_deep = false;
  const json::parser_callback_t limit_depth = [&](int depth, json::parse_event_t, json&) {
    if (depth > kMaxDepth) too_deep = true;
    return !too_deep;
  };
  json doc;
  try {
    doc = json::parse(text, limit_depth, /*allow_exceptions=*/true, /*ignore_comments=*/false);
  } catch (const json::parse_error& e) {
    throw InputError(fmt::format("{}:{}: not JSON: {}", path, position(text, e.byte), reason(e.what())));
  }
  if (too_deep) throw InputError(fmt::format("{}: nested deeper than {} levels", path, kMaxDepth));

  auto fail = [&](const std::string& what) {
    return InputError(fmt::format("{}: not a lawgen derivation report (derivation.json): {}", path, what));
  };
  if (!doc.is_object() || !doc.contains("format") || doc["format"] != kDerivationFormat)
    throw fail(fmt::format("\"format\" is not \"{}\"", kDerivationFormat));
  if (!doc.contains("format_version") || !doc["format_version"].is_number_integer() ||
      doc["format_version"].get<long long>() != kDerivationFormatVersion)
    throw fail(fmt::format("\"format_version\" is not {} (regenerate it with this lawgen)", kDerivationFormatVersion));
  if (!doc.contains("summary") || !doc["summary"].is_array()) throw fail("no \"summary\" array");

  DerivationSummary summary;
  summary.path_ = path;
  std::size_t i = 0;
  for (const auto& item : doc["summary"]) {
    const std::string where = fmt::format("summary[{}]", i++);
    if (!item.is_object() || !item.contains("section") || !item["section"].is_string() || !item.contains("text") ||
        !item["text"].is_string())
      throw fail(where + " is not { \"section\": string, \"text\": string }");
    const auto section = item["section"].get<std::string>();
    if (!summary.sentences_.emplace(section, item["text"].get<std::string>()).second)
      throw fail(fmt::format("{}: section \"{}\" appears twice", where, section));
  }
  return summary;
}

const std::string* DerivationSummary::find(const std::string& section) const {
  const auto it = sentences_.find(section);
  return it == sentences_.end() ? nullptr : &it->second;
}

}  // namespace lawrun
