// What lawrun's scenario-file parsers share (scenario.cpp for the file, its scenarios and
// perturbations, scenario_region.cpp for [[region]]): a checked view of one TOML table, whose
// every failure is an InputError "<file>:<line>: <dotted key>: <problem>", and the keys that
// scenarios and regions have in common (scenario_parse.cpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "lawrun/scenario/limits.hpp"
#include "lawrun/scenario/scenario.hpp"

namespace lawrun {

// Every accessor marks its key as understood, and finish() rejects any other key, so that a
// misspelt key is an error rather than silently ignored.
class Table {
 public:
  Table(const toml::table& table, const std::string& file, std::string path)
      : table_(&table), file_(&file), path_(std::move(path)) {}

  bool has(const std::string& key) const { return table_->contains(key); }

  std::string string(const std::string& key) {
    const auto value = require(key).value<std::string>();
    if (!value) fail(key, "expected a string");
    return *value;
  }

  std::optional<std::string> optional_string(const std::string& key) {
    return has(key) ? std::optional<std::string>(string(key)) : std::nullopt;
  }

  double number(const std::string& key) { return finite_number(require(key), path(key)); }

  double number_or(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }

  long integer(const std::string& key) {
    const toml::node& node = require(key);
    if (!node.is_integer()) fail(key, "expected an integer");
    return static_cast<long>(*node.value<int64_t>());
  }

  long integer_or(const std::string& key, long fallback) { return has(key) ? integer(key) : fallback; }

  std::vector<double> numbers(const std::string& key) {
    std::vector<double> values;
    const toml::array& items = array(key);
    for (std::size_t i = 0; i < items.size(); ++i) {
      values.push_back(finite_number(*items.get(i), fmt::format("{}[{}]", path(key), i)));
    }
    return values;
  }

  std::vector<std::string> strings(const std::string& key) {
    std::vector<std::string> values;
    const toml::array& items = array(key);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const auto value = items.get(i)->value<std::string>();
      if (!value) fail_at(*items.get(i), fmt::format("{}[{}]", path(key), i), "expected a string");
      values.push_back(*value);
    }
    return values;
  }

  Table table(const std::string& key) {
    const toml::node& node = require(key);
    if (!node.is_table()) fail(key, "expected a table");
    return Table(*node.as_table(), *file_, path(key));
  }

  std::optional<Table> optional_table(const std::string& key) {
    return has(key) ? std::optional<Table>(table(key)) : std::nullopt;
  }

  // An array of tables, [[key]] or [{...}, ...].
  std::vector<Table> tables(const std::string& key) {
    std::vector<Table> result;
    const toml::array& items = array(key);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string item_path = fmt::format("{}[{}]", path(key), i);
      if (!items.get(i)->is_table()) fail_at(*items.get(i), item_path, "expected a table");
      result.emplace_back(*items.get(i)->as_table(), *file_, item_path);
    }
    return result;
  }

  // The keys in the order they appear in the file (toml++ keeps them sorted by name); all are
  // marked as understood.
  std::vector<std::string> keys() {
    std::vector<std::pair<toml::source_position, std::string>> keyed;
    for (const auto& [key, node] : *table_) keyed.emplace_back(key.source().begin, std::string(key.str()));
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::string> names;
    for (auto& entry : keyed) {
      seen_.insert(entry.second);
      names.push_back(std::move(entry.second));
    }
    return names;
  }

  void finish() const {
    for (const auto& [key, node] : *table_) {
      if (seen_.count(std::string(key.str())) == 0) fail_at(node, path(std::string(key.str())), "unknown key");
    }
  }

  // At the key's value, or at the table when the key is absent.
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    const toml::node* node = table_->get(key);
    fail_at(node != nullptr ? *node : *table_, path(key), problem);
  }

  [[noreturn]] void fail(const std::string& problem) const { fail_at(*table_, path_, problem); }

  std::string path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  const toml::node& require(const std::string& key) {
    const toml::node* node = table_->get(key);
    if (node == nullptr) fail_at(*table_, path(key), "missing (required)");
    seen_.insert(key);
    return *node;
  }

  const toml::array& array(const std::string& key) {
    const toml::node& node = require(key);
    if (!node.is_array()) fail(key, "expected an array");
    return *node.as_array();
  }

  double finite_number(const toml::node& node, const std::string& where) const {
    const auto value = node.is_number() ? node.value<double>() : std::nullopt;
    if (!value) fail_at(node, where, "expected a number");
    if (!std::isfinite(*value)) fail_at(node, where, fmt::format("expected a finite number, got {}", *value));
    if (std::abs(*value) > limits::kMaxMagnitude) {
      fail_at(node, where, fmt::format("{} is out of range: numbers are at most {:g} in magnitude", *value,
                                       limits::kMaxMagnitude));
    }
    return *value;
  }

  [[noreturn]] void fail_at(const toml::node& node, const std::string& where, const std::string& problem) const {
    const auto& begin = node.source().begin;
    const std::string at = begin.line > 0 ? fmt::format("{}:{}:{}", *file_, begin.line, begin.column) : *file_;
    throw InputError(where.empty() ? fmt::format("{}: {}", at, problem)
                                   : fmt::format("{}: key '{}': {}", at, where, problem));
  }

  const toml::table* table_;
  const std::string* file_;
  std::string path_;
  std::set<std::string> seen_;
};

// A method as the file spells it, "dopri5" or "sampled:HZ", at `key`.
MethodSpec parse_method(Table& t, const std::string& key, const std::string& text);

// Key "name": a folder name ([A-Za-z0-9_-]+, at most limits::kMaxNameLength characters) that is
// not in `taken`; `what` ("scenario") is for the message.
std::string parse_name(Table& t, const std::vector<std::string>& taken, const std::string& what);

// Key "ic_coordinates": a plant of the registry.
const gen::PlantInfo& parse_ic_plant(Table& t, const Registry& registry);

// Key "ic": one value per state of `plant`.
std::vector<double> parse_ic(Table& t, const gen::PlantInfo& plant);

struct LawList {
  std::vector<const gen::LawInfo*> laws;
  std::vector<std::string> absent;  // optional laws the registry does not have
};

// Keys "laws" and "optional_laws": laws on `ic_plant` or on a plant a design map connects to it,
// each plant with a [plants] table of `file`.
LawList parse_laws(Table& t, const ScenarioFile& file, const Registry& registry, const gen::PlantInfo& ic_plant);

// Key `key`: an array of tables, each giving a value to every sweep axis of `file`, each a
// point of the sweep, none twice.
std::vector<SweepPoint> parse_points(Table& t, const std::string& key, const ScenarioFile& file);

// Key "duration", positive, by default the [run] table's.
double parse_duration(Table& t, const RunSettings& run);

// One [[region]] table (scenario_region.cpp); `file` has its [run], [sweep] and [plants] parsed.
Region parse_region(Table& t, const ScenarioFile& file, const Registry& registry);

}  // namespace lawrun
