// Reading parameter declarations, shared by plant specs and recipes:
//   name = 0.1
//   name = { value = 0.1, description = "...", unit = "m", positive = true, nonzero = true, latex = "\\epsilon" }
//            (optional: check_at = [0.01, 0.1, 1], the range stability verdicts are computed over)
// A `--set name=value` override replaces the value; the result is validated.
#pragma once

#include <map>
#include <vector>

#include "model/plant.hpp"
#include "spec/overrides.hpp"
#include "spec/toml_table.hpp"
#include "symbolic/parse.hpp"

namespace lawgen {

// Declares the parameter in `scope`. `latex` gives spellings for parameters whose table has none.
// `law`: the law whose parameter it is (its overrides may be scoped, `--set law.name=value`),
// empty for a plant's.
Parameter read_parameter(TomlTable& table, const std::string& name, Scope& scope, Overrides& overrides,
                         const std::map<std::string, std::string>& latex = {}, const std::string& law = "");

// Every key of `table`, in file order.
std::vector<Parameter> read_parameters(TomlTable& table, Scope& scope, Overrides& overrides,
                                       const std::map<std::string, std::string>& latex = {},
                                       const std::string& law = "");

// A unit as a spec writes it ("m", "rad/s", "kg m^2"), checked: printable ASCII, 1 to 32
// characters, no backslash and no "*/" (it lands in comments of generated code, which it must
// neither end nor continue). Throws SpecError at `where`.
std::string validated_unit(const std::string& text, const Location& where);

// Declares a symbol for a name from a spec, with the naming rules and a SpecError at `where`.
GiNaC::realsymbol declare_symbol(Scope& scope, const std::string& name, const Location& where,
                                 const std::string& latex = "");

}  // namespace lawgen
