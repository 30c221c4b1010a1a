#include "emit/identifiers.hpp"

#include <cctype>

#include "spec/errors.hpp"

namespace lawgen::emit {

namespace {

// "bsy_e1" -> "BsyE1": the C++ constant's name after its kind (kStateTheta).
std::string camel(const std::string& name) {
  std::string out;
  bool start = true;
  for (const char c : name) {
    if (c == '_') {
      start = true;
      continue;
    }
    out += start ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    start = false;
  }
  return out;
}

}  // namespace

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

void Identifiers::add(const std::string& id, const std::string& what) {
  const auto [it, fresh] = taken_.emplace(id, what);
  if (!fresh)
    throw SpecError(Location{file_, "", 0, 0}, header_ + ": " + what + " and " + it->second +
                                                   " both become the identifier '" + id + "' of the generated code");
}

void reserve_fixed(const std::string& macro, Identifiers& cxx, Identifiers& c) {
  for (const char* id : {"kStateNames", "kInputNames", "kParamNames", "kStateUnits", "kInputUnits", "kParamUnits",
                         "kParamDefaults", "kParamConstraints", "kCtrlStateNames", "kCtrlStateInit", "kMonitorNames"})
    cxx.add(id, std::string("the header's ") + id);
  for (const char* suffix : {"STATE_NAMES", "INPUT_NAMES", "PARAM_NAMES", "STATE_UNITS", "INPUT_UNITS", "PARAM_UNITS",
                             "PARAM_DEFAULTS", "PARAM_CONSTRAINTS",
                             "CTRL_NAMES", "CTRL_INIT", "MONITOR_NAMES", "ANGLE_STATES", "FINGERPRINT", "H"})
    c.add(macro + "_" + suffix, std::string("the header's ") + macro + "_" + suffix);
}

std::pair<std::string, std::string> add_index_constant(const std::string& name, const std::string& kind,
                                                       const std::string& what, const std::string& macro,
                                                       Identifiers& cxx, Identifiers& c) {
  const std::string cxx_id = "k" + camel(kind) + camel(name);
  const std::string c_id = macro + "_" + upper(kind) + "_" + upper(name);
  cxx.add(cxx_id, what + " '" + name + "'");
  c.add(c_id, what + " '" + name + "'");
  return {cxx_id, c_id};
}

}  // namespace lawgen::emit
