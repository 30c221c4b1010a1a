#include "spec/parameters.hpp"

#include "symbolic/names.hpp"

namespace lawgen {

GiNaC::realsymbol declare_symbol(Scope& scope, const std::string& name, const Location& where,
                                 const std::string& latex) {
  std::string why;
  if (!is_valid_symbol_name(name, &why)) throw SpecError(where, "'" + name + "' is not a valid name: " + why);
  if (scope.contains(name)) throw SpecError(where, "'" + name + "' is declared twice");
  return scope.declare(name, latex);
}

std::string validated_unit(const std::string& text, const Location& where) {
  if (text.empty() || text.size() > 32) throw SpecError(where, "a unit has 1 to 32 characters");
  for (const char c : text)
    if (c < 0x20 || c > 0x7e || c == '\\')
      throw SpecError(where, "a unit is printable ASCII without backslashes (it goes into comments of generated code)");
  if (text.find("*/") != std::string::npos) throw SpecError(where, "a unit must not contain '*/'");
  return text;
}

Parameter read_parameter(TomlTable& table, const std::string& name, Scope& scope, Overrides& overrides,
                         const std::map<std::string, std::string>& fallback_latex, const std::string& law) {
  Parameter p;
  p.name = name;
  p.where = table.where(name);
  std::string latex;
  if (table.has(name) && table.table_node_is_table(name)) {
    TomlTable t = table.table(name);
    p.value = t.number("value");
    p.description = t.optional_string("description").value_or("");
    if (auto unit = t.optional_string("unit")) p.unit = validated_unit(*unit, t.where("unit"));
    p.positive = t.boolean("positive", false);
    p.nonzero = t.boolean("nonzero", false);
    latex = t.optional_string("latex").value_or("");
    if (t.has("check_at")) {
      p.check_at = t.numbers("check_at");
      for (double v : p.check_at) {
        Parameter at = p;
        at.value = v;
        at.where = t.where("check_at");
        validate_parameter(at);
      }
    }
    t.finish();
  } else {
    p.value = table.number(name);
  }
  if (latex.empty())
    if (auto it = fallback_latex.find(name); it != fallback_latex.end()) latex = it->second;
  if (auto v = law.empty() ? overrides.take(name) : overrides.take(law, name)) {
    p.value = v->value;
    p.where = Location{"--set", v->key, 0, 0};
  }
  p.folded = law.empty() ? overrides.folds(name) : overrides.folds(law, name);
  validate_parameter(p);
  p.symbol = declare_symbol(scope, name, table.where(name), latex);
  return p;
}

std::vector<Parameter> read_parameters(TomlTable& table, Scope& scope, Overrides& overrides,
                                       const std::map<std::string, std::string>& latex, const std::string& law) {
  std::vector<Parameter> out;
  for (const auto& k : table.keys_in_file_order()) out.push_back(read_parameter(table, k, scope, overrides, latex, law));
  return out;
}

}  // namespace lawgen
