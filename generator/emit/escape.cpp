#include "emit/escape.hpp"

#include <cstdio>

#include "output/markdown.hpp"  // the runtime's, shared with lawrun's report

namespace lawgen::emit {

namespace {

bool is_control(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

std::string hex_escape(char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
  return buf;
}

bool is_ascii_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

}  // namespace

std::string cxx_comment(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (is_control(c)) out += hex_escape(c);
    else if (c == '?' && text.compare(i, 3, "?\?/") == 0) out += "?\\";  // "?\?/" is a backslash under -trigraphs
    else out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  if (!out.empty() && out.back() == '\\') out.replace(out.size() - 1, 1, "\\x5c");
  return out;
}

std::string cxx_string(const std::string& text) {
  std::string out = "\"";
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"' || c == '\\') out += std::string("\\") + c;
    else if (c == '\n') out += "\\n";
    else if (c == '\r') out += "\\r";
    else if (c == '\t') out += "\\t";
    else if (is_control(c)) {
      // Octal, not \x: a hex escape would swallow the hex digits that follow it.
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\%03o", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else if (c == '?' && i > 0 && text[i - 1] == '?') out += "\\?";  // no trigraph
    else out += c;
  }
  return out + "\"";
}

std::string markdown(const std::string& text) { return lawsim::markdown_text(text); }

std::string latex_math(const std::string& text) {
  // Braces that match are kept; an unmatched one is escaped, so the fragment is balanced.
  std::vector<bool> unmatched(text.size(), false);
  std::vector<size_t> open;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\') {
      ++i;  // \{ \} \\ and every control sequence's first character are not braces
      continue;
    }
    if (text[i] == '{') open.push_back(i);
    if (text[i] == '}') {
      if (open.empty()) unmatched[i] = true;
      else open.pop_back();
    }
  }
  for (size_t i : open) unmatched[i] = true;

  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\\') {
      if (i + 1 == text.size() || is_control(text[i + 1])) {
        out += "\\backslash ";
        continue;
      }
      const char next = text[i + 1];
      if (text.compare(i, 6, "\\left|") == 0) {
        out += "\\left\\vert ";
        i += 5;
      } else if (text.compare(i, 7, "\\right|") == 0) {
        out += "\\right\\vert ";
        i += 6;
      } else if (next == '|') {
        out += "\\Vert ";
        ++i;
      } else if (next == '`') {
        out += "\\backslash ";
      } else {
        out += c;
        out += next;
        ++i;
      }
      continue;
    }
    if (is_control(c)) out += ' ';
    else if (c == '{' || c == '}') out += unmatched[i] ? std::string("\\") + c : std::string(1, c);
    else if (c == '$' || c == '%' || c == '#' || c == '&') out += std::string("\\") + c;
    else if (c == '|') out += "\\vert ";
    else if (c == '`') out += "'";  // a backtick would open a Markdown code span across the math
    else if (c == '<' && i + 1 < text.size() && (is_ascii_letter(text[i + 1]) || text[i + 1] == '/' || text[i + 1] == '!' || text[i + 1] == '?'))
      out += "\\lt ";
    else out += c;
  }
  return out;
}

mstch::map text_node(const std::string& text) {
  return mstch::map{{"cxx_comment", cxx_comment(text)},
                    {"cxx_string", cxx_string(text)},
                    {"markdown", markdown(text)},
                    {"latex", latex_math(text)}};
}

mstch::array text_nodes(const std::vector<std::string>& texts) {
  mstch::array a;
  for (const auto& t : texts) a.push_back(text_node(t));
  return a;
}

}  // namespace lawgen::emit
