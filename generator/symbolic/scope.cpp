#include "symbolic/scope.hpp"

#include <stdexcept>

#include "symbolic/names.hpp"

namespace lawgen {

GiNaC::realsymbol Scope::declare(const std::string& name, const std::string& latex) {
  if (names_.count(name)) throw std::invalid_argument("symbol '" + name + "' declared twice");
  GiNaC::realsymbol s(name, latex.empty() ? default_latex(name) : latex);
  names_[name] = s;
  if (!latex.empty()) latex_[name] = latex;
  return s;
}

void Scope::define(const std::string& name, const GiNaC::ex& value) {
  if (names_.count(name)) throw std::invalid_argument("name '" + name + "' defined twice");
  names_[name] = value;
}

bool Scope::contains(const std::string& name) const {
  return names_.count(name) || (parent_ && parent_->contains(name));
}

GiNaC::ex Scope::lookup(const std::string& name) const {
  auto it = names_.find(name);
  if (it != names_.end()) return it->second;
  if (parent_) return parent_->lookup(name);
  throw std::out_of_range("unknown name '" + name + "'");
}

GiNaC::realsymbol Scope::symbol(const std::string& name) const {
  const GiNaC::ex e = lookup(name);
  if (!GiNaC::is_a<GiNaC::realsymbol>(e)) throw std::out_of_range("'" + name + "' is not a symbol");
  return GiNaC::ex_to<GiNaC::realsymbol>(e);
}

std::string Scope::latex_of(const std::string& name) const {
  auto it = latex_.find(name);
  if (it != latex_.end()) return it->second;
  if (parent_ && parent_->contains(name)) return parent_->latex_of(name);
  return default_latex(name);
}

GiNaC::symtab Scope::table() const {
  GiNaC::symtab t = parent_ ? parent_->table() : GiNaC::symtab{};
  for (const auto& [name, value] : names_) t[name] = value;
  return t;
}

}  // namespace lawgen
