// Text from a spec, recipe or scenario (titles, descriptions, names, file labels) must never
// become syntax of the file it lands in. One function per target context turns a text into what
// stands for it there; templates choose the context where they insert the text:
//
//   {{title.cxx_comment}}  inside a // comment line     {{title.cxx_string}}  a C++ string literal
//   {{title.markdown}}     inline Markdown text          {{tex.latex}}          LaTeX math in Markdown
//
// (text_node() gives a template all four forms of one text). Code the engine itself computes
// (expressions, statements, identifiers already validated as such) is inserted as it is.
#pragma once

#include <mstch/mstch.hpp>

#include <string>
#include <vector>

namespace lawgen::emit {

// Inside a C++ `//` comment: control characters are spelt as C escapes (\n, \r, \t, \x1b), so no
// text starts a line of code; trailing blanks are dropped and a backslash that would end the
// line is spelt \x5c, so no text continues the comment over the next line (nor does "??/").
std::string cxx_comment(const std::string& text);

// A complete C++ string literal, quotes included, that holds exactly the bytes of `text`.
std::string cxx_string(const std::string& text);

// Inline Markdown text (paragraph, heading, list item, table cell): no character of `text` starts
// a heading, list, quote, table cell, emphasis, link, code span, HTML tag or $ math; line breaks
// become spaces.
std::string markdown(const std::string& text);

// A LaTeX math fragment inside a Markdown $...$ or $$...$$ (table cells included): the math is
// kept, but nothing can leave it: line breaks become spaces, $ % # & are escaped, braces are
// balanced (an unmatched one is escaped), a trailing backslash is \backslash, '|' is \vert (a
// Markdown table splits cells at '|'), '<' before a letter is \lt.
std::string latex_math(const std::string& text);

// The forms above of one text, for a template: {{x.cxx_comment}}, {{x.cxx_string}},
// {{x.markdown}}, {{x.latex}}; inside {{#x}}...{{/x}} also {{markdown}} etc.
mstch::map text_node(const std::string& text);
mstch::array text_nodes(const std::vector<std::string>& texts);

}  // namespace lawgen::emit
