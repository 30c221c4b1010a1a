#include "spec/project.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "laws/recipe.hpp"
#include "spec/plant_spec.hpp"
#include "spec/toml_table.hpp"
#include "util/fnv1a.hpp"

namespace lawgen {

namespace fs = std::filesystem;

namespace {

std::string fingerprint_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SpecError(Location{path, "", 0, 0}, "cannot open file");
  std::ostringstream os;
  os << in.rdbuf();
  Fnv1a h;
  h.field(os.str());
  return h.hex();
}

}  // namespace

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

std::unique_ptr<Project> load_project(const std::string& spec_path, Overrides overrides) {
  auto project = std::make_unique<Project>();
  project->spec_path = spec_path;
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
  root.finish();

  const fs::path folder = fs::path(spec_path).parent_path();
  for (const auto& r : recipes) {
    const std::string path = (folder / r).string();
    if (!fs::is_regular_file(path)) throw SpecError(recipes_where, "recipe file '" + path + "' does not exist");
    const std::string label = source_label(spec_path, path);
    register_source(*project, path);
    load_recipe(*project, path, label, overrides);
  }
  overrides.finish(project->parameter_names());

  Fnv1a all;
  for (const auto& s : project->sources) {
    all.field(s.label);
    all.field(s.fingerprint);
  }
  project->fingerprint = all.hex();
  return project;
}

}  // namespace lawgen
