// A minimal streaming JSON writer, enough for lawsim's summaries: nested objects and arrays,
// strings, numbers, booleans and null, into a std::string.
//
// The output is always valid JSON (RFC 8259) provided every begin_* has its end_* and every
// value inside an object is preceded by key(). Numbers use the shortest text that reads back to
// the same double; NaN and infinities, which JSON cannot express, are written as null. Object
// members go one per line, indented; arrays stay on one line.
#pragma once

#include <cassert>
#include <cmath>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

namespace lawsim {

class JsonWriter {
 public:
  JsonWriter& begin_object() {
    before_value();
    out_ += '{';
    stack_.push_back({true, true});
    return *this;
  }

  JsonWriter& end_object() {
    assert(!stack_.empty() && stack_.back().is_object && !after_key_);
    const bool empty = stack_.back().empty;
    stack_.pop_back();
    if (!empty) newline();
    out_ += '}';
    return *this;
  }

  JsonWriter& begin_array() {
    before_value();
    out_ += '[';
    stack_.push_back({false, true});
    return *this;
  }

  JsonWriter& end_array() {
    assert(!stack_.empty() && !stack_.back().is_object);
    stack_.pop_back();
    out_ += ']';
    return *this;
  }

  // Starts an object member; the next call writes its value.
  JsonWriter& key(std::string_view name) {
    assert(!stack_.empty() && stack_.back().is_object && !after_key_);
    if (!stack_.back().empty) out_ += ',';
    stack_.back().empty = false;
    newline();
    quote(name);
    out_ += ": ";
    after_key_ = true;
    return *this;
  }

  JsonWriter& string(std::string_view text) {
    before_value();
    quote(text);
    return *this;
  }

  // Non-finite values are written as null.
  JsonWriter& number(double value) {
    before_value();
    if (std::isfinite(value)) {
      fmt::format_to(std::back_inserter(out_), "{}", value);
    } else {
      out_ += "null";
    }
    return *this;
  }

  // An empty optional is written as null.
  JsonWriter& number(const std::optional<double>& value) { return value ? number(*value) : null(); }

  JsonWriter& integer(long long value) {
    before_value();
    fmt::format_to(std::back_inserter(out_), "{}", value);
    return *this;
  }

  JsonWriter& boolean(bool value) {
    before_value();
    out_ += value ? "true" : "false";
    return *this;
  }

  JsonWriter& null() {
    before_value();
    out_ += "null";
    return *this;
  }

  // The text written so far; a complete document once every container is closed.
  const std::string& str() const { return out_; }

 private:
  struct Level {
    bool is_object;
    bool empty;
  };

  void before_value() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    assert((stack_.empty() || !stack_.back().is_object) && "a value inside an object needs key() first");
    if (stack_.empty()) return;
    if (!stack_.back().empty) out_ += ", ";
    stack_.back().empty = false;
  }

  void newline() {
    out_ += '\n';
    out_.append(2 * stack_.size(), ' ');
  }

  void quote(std::string_view text) {
    out_ += '"';
    for (const char ch : text) {
      switch (ch) {
        case '"': out_ += "\\\""; break;
        case '\\': out_ += "\\\\"; break;
        case '\n': out_ += "\\n"; break;
        case '\r': out_ += "\\r"; break;
        case '\t': out_ += "\\t"; break;
        default:
          if (static_cast<unsigned char>(ch) < 0x20) {
            fmt::format_to(std::back_inserter(out_), "\\u{:04x}", static_cast<unsigned>(static_cast<unsigned char>(ch)));
          } else {
            out_ += ch;  // UTF-8 passes through unchanged
          }
      }
    }
    out_ += '"';
  }

  std::vector<Level> stack_;
  bool after_key_ = false;
  std::string out_;
};

}  // namespace lawsim
