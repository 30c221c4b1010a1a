// A checked view of one TOML table. Every accessor records the key as understood; finish()
// rejects any key that no accessor asked for, so a misspelt key is an error, never ignored.
// Errors are SpecErrors naming the file, the dotted key and the line.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "spec/errors.hpp"

namespace lawgen {

// The largest file lawgen reads as a spec, recipe or included step list.
constexpr std::uintmax_t kMaxInputFileBytes = std::uintmax_t{4} << 20;

// Why `path` is not a file lawgen reads, or "" when it is one: it does not exist, is a directory,
// is not a regular file (a device, FIFO or socket: reading one could block or never end), or is
// larger than kMaxInputFileBytes. Looks at the file's status only, never opens it.
std::string unreadable_reason(const std::string& path);

// The content of the file at `path`, checked as unreadable_reason() says and read without blocking;
// a SpecError at `where` otherwise, its message `subject` followed by the reason.
std::string read_input_file(const std::string& path, const Location& where, const std::string& subject);

// A string from a spec together with where it came from, for later error messages.
struct SourcedText {
  std::string text;
  Location where;
};

class TomlTable {
 public:
  TomlTable(const toml::table& table, std::string file, std::string path);

  // Reads (read_input_file) and parses a whole file; malformed TOML, including bytes that are
  // not UTF-8, is a SpecError at the parser's line and column.
  static toml::table parse_file(const std::string& file);

  bool has(const std::string& key) const;
  bool table_node_is_table(const std::string& key) const;   // the key holds a (sub)table
  bool table_node_is_string(const std::string& key) const;  // the key holds a string
  std::string string(const std::string& key);
  std::optional<std::string> optional_string(const std::string& key);
  SourcedText text(const std::string& key);  // a string with its location
  // An expression: a string, or a number written back as its shortest round-trip decimal (which
  // the expression reader takes exactly, as if it had been quoted).
  SourcedText expression(const std::string& key);
  // An array of expressions, each located at its own element, key `key[i]`.
  std::vector<SourcedText> expressions(const std::string& key);
  double number(const std::string& key);     // finite integer or float
  std::optional<double> optional_number(const std::string& key);
  long integer(const std::string& key);
  bool boolean(const std::string& key, bool fallback);
  std::vector<std::string> strings(const std::string& key);
  std::vector<double> numbers(const std::string& key);
  std::vector<std::vector<std::string>> string_lists(const std::string& key);  // [["a", "b"], ["c"]]
  std::vector<std::vector<double>> number_lists(const std::string& key);       // [[1, 0], [0, 2.5]]
  TomlTable table(const std::string& key);
  std::optional<TomlTable> optional_table(const std::string& key);
  std::vector<TomlTable> tables(const std::string& key);  // an array of tables

  // Keys in the order they appear in the file (toml++ keeps them sorted by name).
  std::vector<std::string> keys_in_file_order() const;
  // Marks `key` as understood without reading it through an accessor.
  void accept(const std::string& key);

  // Fails on the first key nobody asked for.
  void finish() const;

  Location where(const std::string& key) const;  // the key's own location
  Location where() const;                        // the table's location
  const std::string& file() const { return file_; }
  std::string path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  const toml::node& require(const std::string& key);
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

  const toml::table* table_;
  std::string file_;
  std::string path_;
  std::set<std::string> seen_;
};

}  // namespace lawgen
