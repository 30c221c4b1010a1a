// From a derived project to the files of generated/: one header per plant (its state equations),
// one per law (the law and its monitors), the law table and a registry for lawsim and tests.
// Everything is rendered from templates/; nothing here is C++ text beyond expressions.
#pragma once

#include <string>
#include <vector>

#include "emit/output_set.hpp"
#include "emit/templates.hpp"
#include "spec/project.hpp"

namespace lawgen::emit {

// What the generated code is: C++ headers (function templates on Scalar, the law table and the
// registry, the derivation report) or C99 headers (functions for double and float).
enum class Language { kCxx, kC99 };

struct CodegenOptions {
  std::string version;  // lawgen's, for banners
  // The outer namespace of everything generated (and the prefix of its macros, upper-cased), so
  // that two generations link into one program: the spec's [output] namespace, or
  // `lawgen generate --namespace`.
  std::string cxx_namespace = "lawgen_generated";
  // C99: every function and constant is prefixed with the namespace and the plant or law instead.
  Language language = Language::kCxx;
  // The laws to generate, by qualified name (`lawgen generate --law`); empty: every law. A
  // selection generates those laws, the plants they need and, for C++, the law table and a
  // registry of just those, but no derivation report (it covers the whole spec).
  std::vector<std::string> laws;
};

// The laws a generation holds and the plants they need (each law's plant and the true plant it
// maps to), in the project's order. `laws` as CodegenOptions::laws: each must name a law.
struct LawSelection {
  std::vector<const Plant*> plants;
  std::vector<const Law*> laws;
};
LawSelection select_laws(const Project& project, const std::vector<std::string>& laws);

OutputSet generate_code(const Project& project, const TemplateSet& templates, const CodegenOptions& options);

// Relative paths of the generated headers.
std::string plant_header(const Plant& p, Language language = Language::kCxx);  // "<plant>/plant.hpp" or .h
std::string law_header(const Law& l, Language language = Language::kCxx);      // "<plant>/laws/<law>.hpp" or .h

}  // namespace lawgen::emit
