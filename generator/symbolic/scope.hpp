// The names visible to a spec's expressions: declared symbols and defined abbreviations, in nested
// scopes (a recipe's own names inside its plant's).
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>

namespace lawgen {

// Names visible to expressions. Symbols are GiNaC realsymbols: every quantity here is real.
class Scope {
 public:
  Scope() = default;
  explicit Scope(const Scope* parent) : parent_(parent) {}

  // Declares a new real symbol; declaring a name twice in one scope is an error.
  GiNaC::realsymbol declare(const std::string& name, const std::string& latex = "");
  // Makes `name` stand for an expression (e.g. a recipe definition z5 = x5 + v).
  void define(const std::string& name, const GiNaC::ex& value);

  bool contains(const std::string& name) const;
  GiNaC::ex lookup(const std::string& name) const;  // throws std::out_of_range
  GiNaC::realsymbol symbol(const std::string& name) const;  // a declared symbol, not a definition

  // LaTeX spelling of a symbol for reports: the declared one, else a default (greek letters,
  // trailing digits as subscripts).
  std::string latex_of(const std::string& name) const;

  GiNaC::symtab table() const;  // everything visible, inner scopes shadowing outer ones

 private:
  const Scope* parent_ = nullptr;
  std::map<std::string, GiNaC::ex> names_;
  std::map<std::string, std::string> latex_;
};

}  // namespace lawgen
