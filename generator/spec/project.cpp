#include "spec/project.hpp"

#include <algorithm>
#include <filesystem>

#include "laws/recipe.hpp"
#include "spec/plant_spec.hpp"
#include "symbolic/names.hpp"
#include "symbolic/parse.hpp"
#include "spec/toml_table.hpp"
#include "util/fnv1a.hpp"

namespace lawgen {

namespace fs = std::filesystem;

namespace {

std::string fingerprint_file(const std::string& path) {
  Fnv1a h;
  h.field(read_input_file(path, Location{path, "", 0, 0}, "file"));
  return h.hex();
}

// `path` made absolute with every symlink of its existing part resolved.
fs::path resolved(const fs::path& path) { return fs::weakly_canonical(fs::absolute(path)); }

bool is_inside(const fs::path& folder, const fs::path& path) {
  return std::mismatch(folder.begin(), folder.end(), path.begin(), path.end()).first == folder.end();
}

}  // namespace

ReadScope::ReadScope(const std::string& spec_path, const std::vector<std::string>& allowed) {
  roots_.push_back(resolved(fs::absolute(spec_path).parent_path()));
  for (const auto& dir : allowed) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw SpecError(Location{"--allow-read", dir, 0, 0}, "not a folder");
    roots_.push_back(resolved(dir));
  }
}

std::string ReadScope::admit(const std::string& from_file, const std::string& name, const Location& where,
                             const std::string& what) const {
  // The system calls would read a name only up to a NUL byte, and check a path other than the one shown.
  if (name.find('\0') != std::string::npos) throw SpecError(where, what + " name contains a NUL byte");
  const fs::path path = fs::path(name).is_absolute() ? fs::path(name) : fs::path(from_file).parent_path() / name;
  const std::string subject = what + " '" + path.string() + "'";
  fs::path real;
  try {
    real = resolved(path);
  } catch (const fs::filesystem_error& e) {
    throw SpecError(where, subject + " cannot be resolved (" + e.code().message() + ")");
  }
  if (std::none_of(roots_.begin(), roots_.end(), [&](const fs::path& root) { return is_inside(root, real); }))
    throw SpecError(where, subject + " leaves the project folder " + roots_.front().string() +
                               (real != fs::absolute(path).lexically_normal() ? " (it is " + real.string() + ")" : std::string()) +
                               "; lawgen reads only inside it and folders given with --allow-read DIR");
  const std::string reason = unreadable_reason(path.string());
  if (!reason.empty()) throw SpecError(where, subject + " " + reason);
  return path.string();
}

std::string source_label(const std::string& spec_path, const std::string& path) {
  const fs::path folder = fs::absolute(spec_path).lexically_normal().parent_path();
  const fs::path rel = fs::absolute(path).lexically_normal().lexically_relative(folder);
  return (folder.filename() / rel).generic_string();
}

Plant* Project::find_plant(const std::string& name) {
  for (auto& p : plants)
    if (p.name == name) return &p;
  return nullptr;
}

std::vector<std::string> Project::parameter_names() const {
  std::vector<std::string> out;
  for (const auto& p : plants)
    for (const auto& prm : p.params) out.push_back(prm.name);
  for (const auto& l : laws)
    for (const auto& prm : l.params)
      if (std::find(out.begin(), out.end(), prm.name) == out.end()) out.push_back(prm.name);
  return out;
}

void register_source(Project& project, const std::string& path) {
  const std::string label = source_label(project.spec_path, path);
  for (const auto& s : project.sources)
    if (s.label == label) return;
  project.sources.push_back({path, label, fingerprint_file(path)});
}

std::string namespace_problem(const std::string& name) {
  std::string why;
  if (!is_valid_symbol_name(name, &why)) return why;
  if (name.find("__") != std::string::npos) return "names with '__' are reserved to the implementation";
  if (name.size() > 64) return "longer than 64 characters";
  return "";
}

std::unique_ptr<Project> load_project(const std::string& spec_path, Overrides overrides,
                                      const std::vector<std::string>& allow_read) {
  if (spec_path.empty()) throw SpecError(Location{}, "the spec file name is empty");
  auto project = std::make_unique<Project>();
  project->spec_path = spec_path;
  project->reads = ReadScope(spec_path, allow_read);
  project->label = source_label(spec_path, spec_path);
  project->sources.push_back({spec_path, project->label, fingerprint_file(spec_path)});

  toml::table doc = TomlTable::parse_file(spec_path);
  TomlTable root(doc, spec_path, "");
  project->scopes.emplace_back();
  project->plants.push_back(read_plant(root, project->label, project->root(), overrides));
  project->plant_scopes[project->plants.front().name] = &project->root();

  std::vector<std::string> recipes;
  Location recipes_where;
  if (auto laws = root.optional_table("laws")) {
    recipes = laws->strings("recipes");
    recipes_where = laws->where("recipes");
    laws->finish();
  }
  if (auto output = root.optional_table("output")) {
    if (auto ns = output->optional_string("namespace")) {
      if (const std::string why = namespace_problem(*ns); !why.empty())
        throw SpecError(output->where("namespace"), "not a valid namespace: " + why);
      project->cxx_namespace = *ns;
    }
    if (auto lang = output->optional_string("lang")) {
      if (*lang != "cxx" && *lang != "c99")
        throw SpecError(output->where("lang"), "expected \"cxx\" or \"c99\", got '" + *lang + "'");
      project->language = *lang;
    }
    output->finish();
  }
  root.finish();

  std::vector<std::string> paths;
  for (const auto& r : recipes) paths.push_back(project->reads.admit(spec_path, r, recipes_where, "recipe file"));
  // The command line against every parameter the recipes declare, before any derivation runs: a
  // misspelled or ambiguous --set fails at once, not after the whole derivation.
  {
    Overrides probe = overrides;
    std::vector<std::string> known = project->parameter_names();
    for (const auto& path : paths)
      for (const auto& p : read_recipe_parameters(path, probe))
        if (std::find(known.begin(), known.end(), p.name) == known.end()) known.push_back(p.name);
    probe.finish(known);
  }
  for (const auto& path : paths) {
    register_source(*project, path);
    load_recipe(*project, path, source_label(spec_path, path), overrides);
  }
  overrides.finish(project->parameter_names());
  project->overrides = overrides.canonical();
  project->folds = overrides.canonical_folds();

  Fnv1a all;
  for (const auto& s : project->sources) {
    all.field(s.label);
    all.field(s.fingerprint);
  }
  for (const auto& a : project->overrides) all.field("--set " + a);
  for (const auto& f : project->folds) all.field("--fold " + f);
  project->fingerprint = all.hex();
  return project;
}

}  // namespace lawgen
