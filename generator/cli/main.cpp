// lawgen: derive control laws from a plant spec and its recipes, check them, emit C++.
//
//   lawgen generate [SPEC] [--out DIR] [--set name=value]... [--templates DIR]
//   lawgen check    [SPEC] [--set name=value]...
//
// Bad input is reported as "file:line:col: key '...': problem" with exit code 2 and nothing
// written; a failed identity of the generator's own algebra exits with 3.
#include <CLI/CLI.hpp>

#include <iostream>

#include "emit/codegen.hpp"
#include "report/derivation_report.hpp"
#include "spec/errors.hpp"
#include "spec/project.hpp"

#ifndef LAWGEN_VERSION
#error "LAWGEN_VERSION must be defined by the build"
#endif
#ifndef LAWGEN_DEFAULT_SPEC
#error "LAWGEN_DEFAULT_SPEC must be defined by the build"
#endif
#ifndef LAWGEN_DEFAULT_TEMPLATES
#error "LAWGEN_DEFAULT_TEMPLATES must be defined by the build"
#endif

namespace {

struct Options {
  std::string spec = LAWGEN_DEFAULT_SPEC;
  std::string out = "generated";
  std::string templates = LAWGEN_DEFAULT_TEMPLATES;
  std::vector<std::string> set;
};

void add_common(CLI::App* cmd, Options& o) {
  cmd->add_option("spec", o.spec, "plant spec file (TOML)")->capture_default_str();
  cmd->add_option("--set", o.set, "override a parameter's default: name=value (repeatable)");
}

int run_generate(const Options& o) {
  auto project = lawgen::load_project(o.spec, lawgen::Overrides::parse(o.set));
  const lawgen::emit::TemplateSet templates(o.templates);
  const lawgen::emit::OutputSet files = lawgen::emit::generate_code(*project, templates, {LAWGEN_VERSION});
  const int changed = files.write(o.out, "# Files written by lawgen " LAWGEN_VERSION " from " + project->label + "\n");
  std::cout << "lawgen: " << project->plants.size() << " plant(s), " << project->laws.size() << " law(s); "
            << files.files().size() << " file(s) in " << o.out << ", " << changed << " changed\n";
  return 0;
}

int run_check(const Options& o) {
  auto project = lawgen::load_project(o.spec, lawgen::Overrides::parse(o.set));
  for (const auto& law : project->laws) std::cout << "law " << law.qualified_name() << ": " << law.title << "\n";
  std::cout << "\n";
  for (const auto& v : lawgen::report::design_verdicts(*project)) std::cout << v << "\n";
  for (const auto& d : project->designs) {
    std::cout << "\n" << (d.section.empty() ? "" : "§" + d.section + " ") << d.title << " (" << d.source << ")\n";
    for (const auto& a : d.assumptions) std::cout << "  assumes (not realizable): " << a << "\n";
    for (const auto& c : d.claims)
      std::cout << "  (" << c.eq << ") " << lawgen::verdict_name(c.verdict) << ": " << c.what
                << (c.verdict == lawgen::Verdict::Agrees ? "" : "\n      " + c.note) << "\n";
    for (const auto& lc : d.law_checks)
      std::cout << "  " << lc.law << " law on " << lc.model << ": " << (lc.holds ? "ok" : "FAILS") << ": " << lc.detail << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lawgen " LAWGEN_VERSION ": derives nonlinear control laws symbolically, checks every step, and "
               "emits branch-free C++."};
  app.set_version_flag("--version", LAWGEN_VERSION);
  app.require_subcommand(1);
  Options o;
  CLI::App* gen = app.add_subcommand("generate", "derive the laws of SPEC and write generated code to --out");
  add_common(gen, o);
  gen->add_option("--out", o.out, "output folder")->capture_default_str();
  gen->add_option("--templates", o.templates, "templates folder")->capture_default_str();
  CLI::App* check = app.add_subcommand("check", "derive and verify the laws of SPEC, print what was checked");
  add_common(check, o);
  CLI11_PARSE(app, argc, argv);

  try {
    if (gen->parsed()) return run_generate(o);
    return run_check(o);
  } catch (const lawgen::SpecError& e) {
    std::cerr << "lawgen: error: " << e.what() << "\n";
    return 2;
  } catch (const lawgen::DerivationError& e) {
    std::cerr << "lawgen: derivation failed: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "lawgen: internal error: " << e.what() << "\n";
    return 4;
  }
}
