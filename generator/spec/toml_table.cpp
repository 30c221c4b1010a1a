#include "spec/toml_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "model/plant.hpp"

namespace lawgen {

namespace {

Location location_of(const toml::node& node, const std::string& file, const std::string& key) {
  Location w{file, key, 0, 0};
  const auto& src = node.source();
  w.line = static_cast<int>(src.begin.line);
  w.column = static_cast<int>(src.begin.column);
  return w;
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date or time";
  }
}

// The text of an expression node (a string, an integer or a finite float) at `w`.
std::string expression_text(const toml::node& n, const Location& w) {
  if (n.is_string()) return std::string(*n.value<std::string>());
  if (n.is_integer()) return std::to_string(*n.value<int64_t>());
  if (!n.is_floating_point()) throw SpecError(w, "expected an expression (a string or a number), found " + type_name(n));
  if (!std::isfinite(*n.value<double>())) throw SpecError(w, "must be a finite number (NaN and infinity are not allowed)");
  return format_number(*n.value<double>());
}

}  // namespace

TomlTable::TomlTable(const toml::table& table, std::string file, std::string path)
    : table_(&table), file_(std::move(file)), path_(std::move(path)) {}

std::string unreadable_reason(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return errno == ENOENT ? "does not exist" : std::string("cannot be read (") + std::strerror(errno) + ")";
  if (S_ISDIR(st.st_mode)) return "is a directory, not a file";
  if (!S_ISREG(st.st_mode)) return "is not a regular file (a device, FIFO or socket)";
  if (static_cast<std::uintmax_t>(st.st_size) > kMaxInputFileBytes)
    return "is " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(kMaxInputFileBytes >> 20) +
           " MiB lawgen reads";
  return "";
}

std::string read_input_file(const std::string& path, const Location& where, const std::string& subject) {
  const std::string reason = unreadable_reason(path);
  if (!reason.empty()) throw SpecError(where, subject + " " + reason);
  // O_NONBLOCK: should the file have been replaced by a FIFO since, opening it does not wait.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw SpecError(where, subject + " cannot be read (" + std::strerror(errno) + ")");
  struct stat st {};
  std::string content;
  std::string problem;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    problem = "is not a regular file (a device, FIFO or socket)";
  } else {
    char buf[65536];
    for (;;) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        problem = std::string("cannot be read (") + std::strerror(errno) + ")";
        break;
      }
      if (n == 0) break;
      content.append(buf, static_cast<size_t>(n));
      if (content.size() > kMaxInputFileBytes) {  // it grew since stat()
        problem = "is more than the " + std::to_string(kMaxInputFileBytes >> 20) + " MiB lawgen reads";
        break;
      }
    }
  }
  ::close(fd);
  if (!problem.empty()) throw SpecError(where, subject + " " + problem);
  return content;
}

toml::table TomlTable::parse_file(const std::string& file) {
  const std::string content = read_input_file(file, Location{file, "", 0, 0}, "file");
  try {
    return toml::parse(content, file);
  } catch (const toml::parse_error& err) {
    const auto& src = err.source();
    throw SpecError(Location{file, "", static_cast<int>(src.begin.line), static_cast<int>(src.begin.column)},
                    "malformed TOML: " + std::string(err.description()));
  }
}

bool TomlTable::has(const std::string& key) const { return table_->contains(key); }

bool TomlTable::table_node_is_string(const std::string& key) const {
  const toml::node* n = table_->get(key);
  return n && n->is_string();
}

bool TomlTable::table_node_is_table(const std::string& key) const {
  const toml::node* n = table_->get(key);
  return n && n->is_table();
}

void TomlTable::fail(const std::string& key, const std::string& problem) const {
  throw SpecError(where(key), problem);
}

Location TomlTable::where(const std::string& key) const {
  if (const toml::node* n = table_->get(key)) return location_of(*n, file_, path(key));
  Location w = where();
  w.key = path(key);
  return w;
}

Location TomlTable::where() const { return location_of(*table_, file_, path_); }

namespace {

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

const toml::node& TomlTable::require(const std::string& key) {
  seen_.insert(key);
  const toml::node* n = table_->get(key);
  if (!n) {
    // A required key is missing: a misspelling of it is the likelier mistake, so name that.
    for (const auto& [k, v] : *table_) {
      const std::string other(k.str());
      if (!seen_.count(other) && edit_distance(other, key) <= 2)
        throw SpecError(where(other), "unknown key (did you mean '" + key + "'?)");
    }
    Location w = where();
    w.key = path(key);
    throw SpecError(w, "missing required key");
  }
  return *n;
}

std::string TomlTable::string(const std::string& key) {
  const toml::node& n = require(key);
  if (!n.is_string()) fail(key, "expected a string, found " + type_name(n));
  return std::string(*n.value<std::string>());
}

std::optional<std::string> TomlTable::optional_string(const std::string& key) {
  if (!has(key)) {
    seen_.insert(key);
    return std::nullopt;
  }
  return string(key);
}

SourcedText TomlTable::text(const std::string& key) { return SourcedText{string(key), where(key)}; }

SourcedText TomlTable::expression(const std::string& key) {
  const toml::node& n = require(key);
  return SourcedText{expression_text(n, where(key)), where(key)};
}

std::vector<SourcedText> TomlTable::expressions(const std::string& key) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of expressions, found " + type_name(n));
  std::vector<SourcedText> out;
  for (const auto& e : *a) {
    const Location w = location_of(e, file_, path(key) + "[" + std::to_string(out.size()) + "]");
    out.push_back({expression_text(e, w), w});
  }
  return out;
}

double TomlTable::number(const std::string& key) {
  const toml::node& n = require(key);
  double v;
  if (n.is_integer()) v = static_cast<double>(*n.value<int64_t>());
  else if (n.is_floating_point()) v = *n.value<double>();
  else fail(key, "expected a number, found " + type_name(n));
  if (!std::isfinite(v)) fail(key, "must be a finite number (NaN and infinity are not allowed)");
  return v;
}

std::optional<double> TomlTable::optional_number(const std::string& key) {
  if (!has(key)) {
    seen_.insert(key);
    return std::nullopt;
  }
  return number(key);
}

long TomlTable::integer(const std::string& key) {
  const toml::node& n = require(key);
  if (!n.is_integer()) fail(key, "expected an integer, found " + type_name(n));
  return static_cast<long>(*n.value<int64_t>());
}

bool TomlTable::boolean(const std::string& key, bool fallback) {
  seen_.insert(key);
  const toml::node* n = table_->get(key);
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, "expected true or false, found " + type_name(*n));
  return *n->value<bool>();
}

std::vector<std::string> TomlTable::strings(const std::string& key) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of strings, found " + type_name(n));
  std::vector<std::string> out;
  for (const auto& e : *a) {
    if (!e.is_string()) fail(key, "expected an array of strings, found an element that is " + type_name(e));
    out.emplace_back(*e.value<std::string>());
  }
  return out;
}

std::vector<double> TomlTable::numbers(const std::string& key) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of numbers, found " + type_name(n));
  std::vector<double> out;
  for (const auto& e : *a) {
    double v;
    if (e.is_integer()) v = static_cast<double>(*e.value<int64_t>());
    else if (e.is_floating_point()) v = *e.value<double>();
    else fail(key, "expected an array of numbers, found an element that is " + type_name(e));
    if (!std::isfinite(v)) fail(key, "must hold finite numbers (NaN and infinity are not allowed)");
    out.push_back(v);
  }
  return out;
}

std::vector<std::vector<double>> TomlTable::number_lists(const std::string& key) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of arrays of numbers, found " + type_name(n));
  std::vector<std::vector<double>> out;
  for (const auto& row : *a) {
    const toml::array* r = row.as_array();
    if (!r) fail(key, "expected an array of arrays of numbers, found an element that is " + type_name(row));
    out.emplace_back();
    for (const auto& e : *r) {
      double v;
      if (e.is_integer()) v = static_cast<double>(*e.value<int64_t>());
      else if (e.is_floating_point()) v = *e.value<double>();
      else fail(key, "expected numbers in the inner arrays, found " + type_name(e));
      if (!std::isfinite(v)) fail(key, "must hold finite numbers (NaN and infinity are not allowed)");
      out.back().push_back(v);
    }
  }
  return out;
}

std::vector<std::vector<std::string>> TomlTable::string_lists(const std::string& key) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of arrays of strings, found " + type_name(n));
  std::vector<std::vector<std::string>> out;
  for (const auto& row : *a) {
    const toml::array* r = row.as_array();
    if (!r) fail(key, "expected an array of arrays of strings, found an element that is " + type_name(row));
    out.emplace_back();
    for (const auto& e : *r) {
      if (!e.is_string()) fail(key, "expected strings in the inner arrays, found " + type_name(e));
      out.back().emplace_back(*e.value<std::string>());
    }
  }
  return out;
}

TomlTable TomlTable::table(const std::string& key) {
  const toml::node& n = require(key);
  if (!n.is_table()) fail(key, "expected a table, found " + type_name(n));
  return TomlTable(*n.as_table(), file_, path(key));
}

std::optional<TomlTable> TomlTable::optional_table(const std::string& key) {
  if (!has(key)) {
    seen_.insert(key);
    return std::nullopt;
  }
  return table(key);
}

std::vector<TomlTable> TomlTable::tables(const std::string& key) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of tables, found " + type_name(n));
  std::vector<TomlTable> out;
  size_t i = 0;
  for (const auto& e : *a) {
    if (!e.is_table()) fail(key, "expected an array of tables, found an element that is " + type_name(e));
    out.emplace_back(*e.as_table(), file_, path(key) + "[" + std::to_string(i++) + "]");
  }
  return out;
}

std::vector<std::string> TomlTable::keys_in_file_order() const {
  std::vector<std::pair<std::pair<int, int>, std::string>> keyed;
  for (const auto& [k, v] : *table_)
    keyed.push_back({{static_cast<int>(v.source().begin.line), static_cast<int>(v.source().begin.column)},
                     std::string(k.str())});
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::string> out;
  for (auto& e : keyed) out.push_back(e.second);
  return out;
}

void TomlTable::accept(const std::string& key) { seen_.insert(key); }

void TomlTable::finish() const {
  for (const std::string& k : keys_in_file_order())
    if (!seen_.count(k)) {
      std::ostringstream allowed;
      bool first = true;
      for (const auto& s : seen_) {
        allowed << (first ? "" : ", ") << s;
        first = false;
      }
      throw SpecError(where(k), "unknown key (expected one of: " + allowed.str() + ")");
    }
}

}  // namespace lawgen
