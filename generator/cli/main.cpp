// lawgen: derive control laws from a plant spec and its recipes, check them, emit C++.
//
//   lawgen generate [SPEC] [--out DIR] [--law NAME]... [--lang cxx|c99] [--check] [--set name=value]...
//                   [--fold NAME]... [--namespace NS] [--templates DIR] [--allow-read DIR]... [--depfile FILE]
//   lawgen check    [SPEC] [--strict] [--json] [--set name=value]... [--allow-read DIR]...
//
// generate --law NAME (repeatable; pvtol.flat_bs, or flat_bs when only one plant has a law of that
// name) writes those laws only: their headers, the headers of the plants they need (each law's
// plant and the true plant it maps to) and, for C++, the law table and a registry of just those
// laws; no derivation report. Every recipe is still derived: a law's name is known only once its
// recipe has run, and a recipe may start from a model an earlier one declared. The MANIFEST's
// first line names the laws; a generation replaces the folder's previous one as always, except
// that --law refuses to remove the files of a generation made without --law (exit 2), so that
// it never thins out a full generation such as generated/.
//
// Exit codes (kExitCodes below, printed by --help): 0 ok, 1 a derived law fails a check (check --strict:
// or is not shown Hurwitz everywhere), 2 bad input (nothing written), 3 the generator's own
// algebra failed, 4 internal error.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <system_error>

#include <unistd.h>

#include "cli/line_diff.hpp"
#include "emit/codegen.hpp"
#include "output/atomic_file.hpp"
#include "output/resource_path.hpp"
#include "report/derivation_json.hpp"
#include "report/derivation_report.hpp"
#include "spec/errors.hpp"
#include "spec/project.hpp"

#ifndef LAWGEN_VERSION
#error "LAWGEN_VERSION must be defined by the build"
#endif
#if !defined(LAWGEN_EXAMPLES_FROM_BUILD) || !defined(LAWGEN_TEMPLATES_FROM_BUILD)
#error "LAWGEN_EXAMPLES_FROM_BUILD and LAWGEN_TEMPLATES_FROM_BUILD must be defined by the build"
#endif

namespace {

namespace fs = std::filesystem;

constexpr int kExitCheckFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitDerivationFailed = 3;
constexpr int kExitInternal = 4;

const char* const kFooter =
    "Exit codes:\n"
    "  0  success\n"
    "  1  generate --check: --out is not what a generation would write (the diff is printed);\n"
    "     check: a law lawgen derived fails a decided check (its linearized closed loop is not\n"
    "     Hurwitz) on a model its design can realize; designs resting on an unrealizable step\n"
    "     (printed 'assumes' or 'not realizable') and the thesis' printed laws are findings, not\n"
    "     failures; with --strict, also a derived law not decided at every point, or on such a design\n"
    "  2  bad input: a spec, recipe or command-line error; nothing written (a --law that names no\n"
    "     law of SPEC is found once the derivation has named the laws)\n"
    "  3  the generator's own algebra failed an identity (internal derivation failure)\n"
    "  4  internal error\n"
    "Files read: SPEC, and recipes and included files inside SPEC's folder (symlinks resolved) or a\n"
    "folder given with --allow-read; only regular files of at most 4 MiB.\n"
    "Default SPEC and --templates: found relative to the lawgen executable, in\n"
    "<bin>/../share/lawgen/{examples/pvtol/pvtol.toml,templates} (installed) or else in the source\n"
    "tree the build tree was made from.";

// The default SPEC (the PVTOL example) and templates, found next to the executable.
struct Resources {
  lawsim::ResourceSearch spec;
  lawsim::ResourceSearch templates;

  explicit Resources(const fs::path& exe)
      : spec(lawsim::find_resource(exe, "examples/pvtol/pvtol.toml", LAWGEN_EXAMPLES_FROM_BUILD "/pvtol/pvtol.toml", "")),
        templates(lawsim::find_resource(exe, "templates", LAWGEN_TEMPLATES_FROM_BUILD, "law.hpp.mustache")) {}
};

struct Options {
  std::string spec;  // empty: none given and no default found
  std::string out = "generated";
  std::string templates;
  std::vector<std::string> set;
  std::vector<std::string> fold;  // generate: parameters written into the laws' code as constants
  std::vector<std::string> allow_read;
  std::string depfile;         // generate: also write a Make-style depfile here
  std::string depfile_target;  // the file the depfile's rule is for; empty: OUT/MANIFEST
  std::string cxx_namespace;   // generate: overrides the spec's [output] namespace
  std::string lang;            // generate: the language of the generated code; empty: the spec's, else cxx
  std::vector<std::string> laws;  // generate --law: only these laws; empty: every law
  bool check_only = false;     // generate --check: write nothing, exit 1 if anything would change
  bool strict = false;         // check --strict: every derived law not shown Hurwitz fails
  bool json = false;           // check --json: derivation.json on stdout instead of the text
};

// Returns the SPEC option, to tell "none given" from "given empty".
CLI::Option* add_common(CLI::App* cmd, Options& o, const Resources& found) {
  CLI::Option* spec = cmd->add_option("spec", o.spec, "plant spec file (TOML)")->default_str(found.spec.describe());
  cmd->add_option("--set", o.set, "override a parameter's default (repeatable): name=value for a plant parameter or the one law "
                  "that has it, law.name=value for law `law`'s (its recipe's [law] name); a decimal number. The "
                  "laws stay symbolic in every parameter: this moves kParamDefaults, listed in the banners")
      ->allow_extra_args(false);  // one value per occurrence, as --law: a SPEC after it stays the spec
  cmd->add_option("--allow-read", o.allow_read,
                  "also read recipes and included files from this folder (repeatable); by default only "
                  "SPEC's folder is read")
      ->allow_extra_args(false);
  cmd->set_version_flag("--version", LAWGEN_VERSION);
  return spec;
}

std::unique_ptr<lawgen::Project> load(const Options& o) {
  return lawgen::load_project(o.spec, lawgen::Overrides::parse(o.set, o.fold), o.allow_read);
}

// Why the output could not be written into `out`, or "": the nearest existing folder on the way
// must take a new entry (probed with a temporary folder, removed at once). Checked before the
// derivation, so that a bad --out is bad input rather than a failure after the work is done.
std::string output_folder_problem(const fs::path& out) {
  if (out.empty()) return "is empty: name a folder";
  std::error_code ec;
  fs::path existing = fs::absolute(out, ec);
  while (!fs::exists(fs::symlink_status(existing, ec)) && existing.has_relative_path()) existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    return existing == fs::absolute(out, ec) ? "is a file, not a folder"
                                             : "cannot be created: '" + existing.string() + "' is a file, not a folder";
  std::string probe = (existing / ".lawgen-probe-XXXXXX").string();
  if (::mkdtemp(probe.data()) == nullptr)
    return "cannot be written: creating an entry in '" + existing.string() + "' fails (" + std::strerror(errno) + ")";
  fs::remove(probe, ec);
  return "";
}

// `path` as a word of a Make rule (the depfile syntax of make, ninja and CMake). A line break
// would start a second rule and make and ninja read backslashes before a blank differently, so
// names holding either are refused rather than misread.
std::string make_word(const std::string& option, const fs::path& path) {
  const std::string text = fs::absolute(path).lexically_normal().string();
  std::string word;
  for (const char ch : text) {
    if (ch == '\n' || ch == '\r' || ch == '\\')
      throw lawgen::SpecError(lawgen::Location{option, "", 0, 0},
                              "'" + text + "' has a line break or a backslash, which a depfile cannot hold");
    if (ch == '$') word += '$';
    else if (ch == ' ' || ch == '#' || ch == '\t') word += '\\';
    word += ch;
  }
  return word;
}

// The temporary a depfile is written through; creating it is also how a depfile that cannot be
// written is refused before the derivation (the probe's temporary is removed at once).
void create_depfile(std::optional<lawsim::AtomicFile>& file, const std::string& path) {
  try {
    file.emplace(path);
  } catch (const std::system_error& e) {
    throw lawgen::SpecError(lawgen::Location{"--depfile", "", 0, 0}, "'" + path + "' cannot be written (" +
                                                                         e.code().message() + ")");
  }
}

// A depfile stating that `target` depends on the spec, every recipe and included file, and every
// template: what a build system needs to regenerate when any of them changes. Written to a
// temporary first and committed only after the generation, so a failed run leaves no depfile
// claiming outputs it did not write.
void open_depfile(std::optional<lawsim::AtomicFile>& file, const std::string& path, const fs::path& target,
                  const lawgen::Project& project, const lawgen::emit::TemplateSet& templates) {
  std::string rule = make_word("--depfile-target", target) + ":";
  for (const auto& source : project.sources) rule += " \\\n  " + make_word(source.path, source.path);
  for (const auto& file : templates.paths()) rule += " \\\n  " + make_word("--templates", file);
  rule += "\n";
  create_depfile(file, path);
  std::fputs(rule.c_str(), file->stream());
}

// "a, b, c"
std::string join(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

// generate --check: what a generation would change in --out, printed as a diff; nothing written.
int report_differences(const lawgen::emit::OutputSet& files, const Options& o, const std::string& header) {
  const auto differences = files.differences(o.out, header);
  for (const auto& d : differences) {
    const std::string what = !d.before ? "would add" : !d.after ? "would remove" : "would change";
    std::cout << "lawgen: " << what << " " << (fs::path(o.out) / d.path).string() << "\n";
    if (d.before && d.after) lawgen::print_line_diff(std::cout, *d.before, *d.after);
  }
  std::cout << "lawgen: " << o.out << (differences.empty() ? " is up to date" : " is out of date: " +
                                                                                   std::to_string(differences.size()) +
                                                                                   " file(s) differ")
            << "\n";
  return differences.empty() ? 0 : 1;
}

// The MANIFEST of a generation with --law begins with this, followed by the laws' names.
constexpr const char* kLawSelectionLine = "# Laws (generate --law): ";

// The qualified names --law selects, in the project's order: each NAME is a law's qualified name
// (pvtol.flat_bs) or, when only one plant has a law of that name, its own (flat_bs).
std::vector<std::string> resolve_laws(const lawgen::Project& project, const Options& o) {
  const lawgen::Location where{"--law", "", 0, 0};
  std::vector<std::string> chosen;
  for (const auto& name : o.laws) {
    std::vector<std::string> matches;
    for (const auto& l : project.laws)
      if (l.qualified_name() == name) matches = {name};
    if (matches.empty())
      for (const auto& l : project.laws)
        if (l.name == name) matches.push_back(l.qualified_name());
    if (matches.size() > 1)
      throw lawgen::SpecError(where, "law '" + name + "' is ambiguous in " + o.spec + ": " + join(matches) +
                                         "; name one with its plant");
    if (matches.empty()) {
      std::vector<std::string> all;
      for (const auto& l : project.laws) all.push_back(l.qualified_name());
      throw lawgen::SpecError(where, "no law '" + name + "' in " + o.spec + " (laws: " + join(all) + ")");
    }
    if (std::find(chosen.begin(), chosen.end(), matches.front()) == chosen.end()) chosen.push_back(matches.front());
  }
  std::vector<std::string> ordered;
  for (const auto& l : project.laws)
    if (std::find(chosen.begin(), chosen.end(), l.qualified_name()) != chosen.end()) ordered.push_back(l.qualified_name());
  return ordered;
}

// With --law, the files of a generation made without it (its MANIFEST lacks kLawSelectionLine)
// are never removed: such a folder is refused, by generate and by --check alike.
void refuse_thinning_a_full_generation(const std::string& out, const std::string& old_manifest,
                                       const std::vector<std::string>& removed) {
  if (removed.empty() || old_manifest.rfind(kLawSelectionLine, 0) == 0) return;
  throw lawgen::SpecError(lawgen::Location{"--out", "", 0, 0},
                          "'" + out + "' holds a generation made without --law; writing only the laws named would remove " +
                              std::to_string(removed.size()) + " of its files (" + removed.front() +
                              (removed.size() > 1 ? ", ..." : "") + "): give --law another --out, or remove the folder");
}

int run_generate(const Options& o, const Resources& found) {
  if (const std::string problem = o.check_only ? "" : output_folder_problem(o.out); !problem.empty())
    throw lawgen::SpecError(lawgen::Location{"--out", "", 0, 0}, "'" + o.out + "' " + problem);
  if (o.templates.empty())
    throw lawgen::SpecError(lawgen::Location{"--templates", "", 0, 0},
                            "none given, and the default templates folder is " + found.templates.describe());
  if (std::error_code ec; !fs::is_directory(o.templates, ec))
    throw lawgen::SpecError(lawgen::Location{"--templates", "", 0, 0}, "'" + o.templates + "' is not a folder");
  if (!o.cxx_namespace.empty())
    if (const std::string why = lawgen::namespace_problem(o.cxx_namespace); !why.empty())
      throw lawgen::SpecError(lawgen::Location{"--namespace", "", 0, 0}, "'" + o.cxx_namespace + "': " + why);
  if (!o.depfile.empty() && !o.check_only) {
    std::optional<lawsim::AtomicFile> probe;
    create_depfile(probe, o.depfile);
  }
  auto project = load(o);
  const std::string lang = !o.lang.empty() ? o.lang : !project->language.empty() ? project->language : "cxx";
  const auto language = lang == "c99" ? lawgen::emit::Language::kC99 : lawgen::emit::Language::kCxx;
  const std::vector<std::string> laws = resolve_laws(*project, o);
  // The C99 templates are in a subfolder of the templates, beside the shared banner.
  const lawgen::emit::TemplateSet templates(o.templates, language == lawgen::emit::Language::kC99
                                                             ? std::vector<std::string>{"c99"}
                                                             : std::vector<std::string>{});
  lawgen::emit::OutputSet files = lawgen::emit::generate_code(
      *project, templates,
      {LAWGEN_VERSION, o.cxx_namespace.empty() ? project->cxx_namespace : o.cxx_namespace, language, laws});
  std::string header = "# Files written by lawgen " LAWGEN_VERSION " from " + project->label + "\n";
  if (!laws.empty()) {
    header = kLawSelectionLine + join(laws) + "\n" + header;
    files.set_removal_check([&o](const std::string& old_manifest, const std::vector<std::string>& removed) {
      refuse_thinning_a_full_generation(o.out, old_manifest, removed);
    });
  }
  if (o.check_only) return report_differences(files, o, header);
  std::optional<lawsim::AtomicFile> depfile;
  if (!o.depfile.empty())
    open_depfile(depfile, o.depfile, o.depfile_target.empty() ? fs::path(o.out) / "MANIFEST" : fs::path(o.depfile_target),
                 *project, templates);
  const int changed = files.write(o.out, header);
  if (depfile) depfile->commit();
  const auto selected = lawgen::emit::select_laws(*project, laws);
  std::cout << "lawgen: " << selected.plants.size() << " plant(s), " << selected.laws.size() << " law(s)"
            << (laws.empty() ? "" : " of " + std::to_string(project->laws.size()) + " (--law)") << "; "
            << files.files().size() << " file(s) in " << o.out << ", " << changed << " changed\n";
  return 0;
}

// A design that rests on a step its plant cannot realize (an assumed equation, a claim found not
// realizable) is expected to fail on that plant: the failure is a finding about the design.
bool rests_on_unrealizable(const lawgen::DesignRecord& d) {
  if (!d.assumptions.empty()) return true;
  for (const auto& c : d.claims)
    if (c.verdict == lawgen::Verdict::NotRealizable) return true;
  return false;
}

// Why a derived law's check fails under `lawgen check`: by default only a decided check that is
// not Hurwitz on a model its design can realize; with --strict also an undecided one, one on a
// design resting on an unrealizable step, and a failure at any point of the range. "" passes.
std::string check_failure(const lawgen::LawCheck& lc, bool unrealizable, bool strict) {
  if (lc.law != "derived") return "";
  auto not_hurwitz = [](const lawgen::LawCheck& at) { return at.decided && !at.holds; };
  const bool fails = not_hurwitz(lc) || std::any_of(lc.range.begin(), lc.range.end(), not_hurwitz);
  if (fails && !unrealizable) return "FAILS";
  if (!strict) return "";
  if (unrealizable) return "FAILS (--strict: its design rests on a step the plant cannot realize)";
  auto undecided = [](const lawgen::LawCheck& at) { return !at.decided; };
  if (undecided(lc) || std::any_of(lc.range.begin(), lc.range.end(), undecided))
    return "FAILS (--strict: not decided at every point)";
  return "";
}

int run_check(const Options& o) {
  auto project = load(o);
  int failed = 0;
  for (const auto& d : project->designs)
    for (const auto& lc : d.law_checks) failed += !check_failure(lc, rests_on_unrealizable(d), o.strict).empty();
  const std::string verdict = std::to_string(failed) + " derived law check(s) FAIL" + (o.strict ? " (--strict)" : "");
  if (o.json) {
    std::cout << lawgen::report::derivation_json(*project, LAWGEN_VERSION);
    if (failed > 0) std::cerr << "lawgen: " << verdict << "\n";
    return failed > 0 ? kExitCheckFailed : 0;
  }
  for (const auto& law : project->laws) std::cout << "law " << law.qualified_name() << ": " << law.title << "\n";
  std::cout << "\n";
  for (const auto& v : lawgen::report::design_verdicts(*project)) std::cout << v.text << "\n";
  for (const auto& d : project->designs) {
    std::cout << "\n" << (d.section.empty() ? "" : "§" + d.section + " ") << d.title << " (" << d.source << ")\n";
    for (const auto& a : d.assumptions) std::cout << "  assumes (not realizable): " << a << "\n";
    for (const auto& c : d.claims)
      std::cout << "  (" << c.eq << ") " << lawgen::verdict_name(c.verdict) << ": " << c.what
                << (c.verdict == lawgen::Verdict::Agrees ? "" : "\n      " + c.note) << "\n";
    const bool unrealizable = rests_on_unrealizable(d);
    for (const auto& lc : d.law_checks) {
      const std::string failure = check_failure(lc, unrealizable, o.strict);
      // A point of the range fails when the law fails there in the sense of the whole check.
      auto fails_at = [&](const lawgen::LawCheck& at) { return !failure.empty() && at.decided && !at.holds; };
      const std::string result = !failure.empty() ? failure
                                 : !lc.decided   ? "undecided"
                                 : lc.holds      ? "ok"
                                                 : "fails (a finding)";
      std::cout << "  " << lc.law << " law on " << lc.model << ": " << result << ": " << lc.detail
                << (lc.at.empty() ? "" : " [at " + lc.at + "]") << "\n";
      if (lc.region) std::cout << "    over the parameters: " << lc.region->text() << "\n";
      for (const auto& p : lc.range)
        std::cout << "    at " << p.at << ": " << p.verdict << (fails_at(p) ? " (FAILS)" : "") << "\n";
    }
  }
  if (failed > 0) std::cout << "\nlawgen: " << verdict << "\n";
  return failed > 0 ? kExitCheckFailed : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lawgen " LAWGEN_VERSION ": derives nonlinear control laws symbolically, checks every step, and "
               "emits branch-free C++."};
  app.footer(kFooter);  // before the subcommands, which inherit it
  app.set_version_flag("--version", LAWGEN_VERSION);
  app.require_subcommand(1);
  const Resources found(lawsim::executable_path(argv[0]));
  Options o;
  o.spec = found.spec.found.string();
  o.templates = found.templates.found.string();
  CLI::App* gen = app.add_subcommand("generate", "derive the laws of SPEC and write generated code to --out");
  CLI::Option* gen_spec = add_common(gen, o, found);
  gen->add_option("--out", o.out, "output folder")->capture_default_str();
  gen->add_option("--fold", o.fold,
                  "write a parameter's value (its default, after --set) into the laws' code as a constant "
                  "(repeatable): fixed-gain firmware, fewer operations. Named as for --set: a plant parameter "
                  "(a constant in every law; the plant's code stays parametric), the one law's that has it, "
                  "law.name, or law.* for all of law `law`'s own. The header keeps params[i] but does not "
                  "read it, and marks it ParamConstraint::kFixed; lawsim and lawrun refuse another value")
      ->allow_extra_args(false);
  gen->add_option("--templates", o.templates, "templates folder")->default_str(found.templates.describe());
  gen->add_option("--depfile", o.depfile,
                  "also write a Make-style depfile: OUT/MANIFEST depends on SPEC, its recipes and included files, "
                  "and the templates (for build systems)");
  gen->add_option("--depfile-target", o.depfile_target,
                  "the file the depfile's rule is for, as gcc's -MT (default OUT/MANIFEST, which keeps its time "
                  "when unchanged: a build system wants a stamp file it touches after lawgen)");
  gen->add_flag("--check", o.check_only,
                "write nothing: print what a generation would add, change or remove in --out, as a diff, and "
                "exit 1 if anything (a CI gate: generated code checked in must match its spec)")
      ->excludes(gen->get_option("--depfile"));
  gen->add_option("--namespace", o.cxx_namespace,
                  "outer namespace of the generated code and prefix of its macros (default: the spec's "
                  "[output] namespace, else lawgen_generated); generations with different namespaces link "
                  "into one program");
  gen->add_option("--lang", o.lang,
                  "language of the generated code: cxx (header-only C++17 templates on Scalar, with the law "
                  "table, registry and derivation report) or c99 (plain C headers with functions for double "
                  "and float, prefixed with the namespace and the plant or law)")
      ->check(CLI::IsMember({"cxx", "c99"}))
      ->default_str("the spec's [output] lang, else cxx");
  gen->add_option("--law", o.laws,
                  "generate only this law (repeatable): its name as `lawgen check` lists it (pvtol.flat_bs), or "
                  "without the plant (flat_bs) when that is unambiguous. --out then holds the laws named, the "
                  "plants they need and, for cxx, the law table and a registry of just those laws (no report); "
                  "the MANIFEST's first line names them. Every recipe is still derived. --law never removes the "
                  "files of a generation made without it: such an --out is refused (exit 2)")
      ->allow_extra_args(false);  // one name per --law: `--law flat_bs SPEC` leaves SPEC the spec
  CLI::App* check = app.add_subcommand("check", "derive and verify the laws of SPEC, print what was checked");
  CLI::Option* check_spec = add_common(check, o, found);
  check->add_flag("--strict", o.strict,
                  "exit 1 unless every law lawgen derived is shown Hurwitz at the defaults and at every point of "
                  "the declared range, on a design its plant can realize (a CI gate for your own designs)");
  check->add_flag("--json", o.json,
                  "print the derivation report as JSON (derivation.json's format) instead of the text; the exit "
                  "code is the same");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // CLI11 calls a misspelt command only "A subcommand is required".
    const std::string first = argc > 1 ? argv[1] : "";
    const bool unknown_command = !first.empty() && first[0] != '-' && first != "generate" && first != "check";
    std::cerr << "lawgen: error: "
              << (unknown_command ? "unknown command '" + first + "' (expected generate or check)" : std::string(e.what()))
              << " (see lawgen --help)\n";
    return kExitBadInput;
  }

  try {
    if (gen_spec->count() + check_spec->count() == 0 && !found.spec.ok())
      throw lawgen::SpecError(lawgen::Location{"SPEC", "", 0, 0},
                              "none given, and the default spec is " + found.spec.describe());
    if (gen->parsed()) return run_generate(o, found);
    return run_check(o);
  } catch (const lawgen::SpecError& e) {
    std::cerr << "lawgen: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const lawgen::DerivationError& e) {
    std::cerr << "lawgen: derivation failed: " << e.what() << "\n";
    return kExitDerivationFailed;
  } catch (const std::exception& e) {
    std::cerr << "lawgen: internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}
