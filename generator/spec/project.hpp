// A project: the plant spec a user names on the command line, the recipes it lists, and
// everything lawgen derives from them — plants (the spec's and the design models recipes
// declare), laws, and the record of each derivation for the report.
//
// Spec file layout (TOML; see examples/pvtol/pvtol.toml):
//   [plant]        name, title, coordinates, velocities, inputs, optional state_order
//   [parameters]   name = value  or  name = { value, description, positive, nonzero, latex }
//   [lagrangian]   kinetic, potential, [lagrangian.forces] one generalized force per coordinate
//     or [dynamics]  states = [...], [dynamics.rhs] one equation per state (then no velocities)
//   [latex]        optional spellings, name = "\\theta"
//   [laws]         recipes = ["recipes/....toml", ...], relative to the spec file and inside its
//                  folder (or a folder allowed with --allow-read)
//   [output]       optional namespace (of the generated code) and lang ("cxx" or "c99"); the
//                  command line's --namespace and --lang override them
#pragma once

#include <deque>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "laws/law.hpp"
#include "model/plant.hpp"
#include "report/design_record.hpp"
#include "spec/overrides.hpp"
#include "symbolic/parse.hpp"

namespace lawgen {

struct SourceFile {
  std::string path;         // as opened
  std::string label;        // stable name for banners: "<spec folder>/<relative path>"
  std::string fingerprint;  // fnv1a64 of the content
};

// The folders lawgen reads from: the project folder (the one holding the spec) and those the user
// names with --allow-read. A recipe or included file must resolve inside one of them, symlinks
// followed, so that a spec cannot make lawgen read (and print parts of) any file of the machine.
class ReadScope {
 public:
  ReadScope() = default;
  // `allowed` folders must exist; a SpecError ("--allow-read") otherwise.
  ReadScope(const std::string& spec_path, const std::vector<std::string>& allowed);

  // The path of the file `name` written in `from_file` (relative to that file's folder, or
  // absolute); a SpecError at `where`, naming it as `what` ("recipe file"), when it leaves the
  // allowed folders or is not a file lawgen reads (unreadable_reason).
  std::string admit(const std::string& from_file, const std::string& name, const Location& where,
                    const std::string& what) const;

 private:
  std::vector<std::filesystem::path> roots_;  // canonical
};

struct Project {
  std::string spec_path;    // as opened
  std::string label;        // of the spec file
  std::string fingerprint;  // of the spec and every recipe, in order
  std::string cxx_namespace = "lawgen_generated";  // the spec's [output] namespace
  std::string language;  // the spec's [output] lang: "cxx", "c99", or "" when it names none
  std::vector<std::string> overrides;  // the command line's --set, canonical (Overrides::canonical)
  std::vector<std::string> folds;      // the command line's --fold names, sorted
  std::vector<SourceFile> sources;
  ReadScope reads;

  std::deque<Scope> scopes;  // root scope first; stable addresses (children point to parents)
  std::deque<Plant> plants;  // the spec's plant first
  std::deque<Law> laws;
  std::map<std::string, Scope*> plant_scopes;  // where each plant's symbols are declared
  std::vector<DesignRecord> designs;           // one per recipe with a derivation record

  Scope& root() { return scopes.front(); }
  Plant* find_plant(const std::string& name);
  const Plant& main_plant() const { return plants.front(); }
  std::vector<std::string> parameter_names() const;
};

// Loads and derives everything; throws SpecError for bad input, DerivationError when an identity
// the generator relies on fails. Recipes and includes are read from the spec's folder and from
// `allow_read` only.
std::unique_ptr<Project> load_project(const std::string& spec_path, Overrides overrides,
                                      const std::vector<std::string>& allow_read = {});

// Adds a file a recipe read (an included step list) to the project's sources, once.
void register_source(Project& project, const std::string& path);

// Label of `path` relative to the folder holding the spec: "<folder name>/<relative path>".
std::string source_label(const std::string& spec_path, const std::string& path);

// Why `name` cannot be the outer namespace of generated code ("" if it can): an identifier that
// is no C++ keyword or reserved name ("std" among them), and not reserved to the implementation
// (no "__").
std::string namespace_problem(const std::string& name);

}  // namespace lawgen
