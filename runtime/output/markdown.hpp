// Text inside Markdown (a paragraph, a heading, a table cell, an image's alt text), made inert:
// it cannot start a heading, list, quote or table cell, nor open emphasis, a link, a code span,
// an HTML tag or $ math. Control characters (line breaks among them) become spaces. Header-only
// and MIT like the rest of the runtime, so lawgen's report and lawrun's share one function.
#pragma once

#include <string>

namespace lawsim {

inline std::string markdown_text(const std::string& text) {
  auto is_control = [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; };
  std::string out;
  // A line of Markdown that starts like a list item or a setext underline is one: escape its mark.
  size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  const bool ordered = digits > 0 && digits < text.size() && (text[digits] == '.' || text[digits] == ')');
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (is_control(c)) out += ' ';
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (std::string("\\`*_[]|#$~").find(c) != std::string::npos) out += std::string("\\") + c;
    else if (i == 0 && (c == '-' || c == '+' || c == '=')) out += std::string("\\") + c;
    else if (ordered && i == digits) out += std::string("\\") + c;
    else out += c;
  }
  return out;
}

}  // namespace lawsim
