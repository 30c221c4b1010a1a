#include "report/derivation_json.hpp"

#include <map>

#include "emit/math_printer.hpp"
#include "output/derivation_format.hpp"  // shared with lawrun, which reads it
#include "output/json.hpp"               // the runtime's writer, shared with lawsim and lawrun
#include "report/derivation_report.hpp"

namespace lawgen::report {

namespace {

void strings(lawsim::JsonWriter& j, const char* key, const std::vector<std::string>& items) {
  j.key(key).begin_array();
  for (const auto& s : items) j.string(s);
  j.end_array();
}

void point(lawsim::JsonWriter& j, const LawCheck& lc) {
  j.key("at").string(lc.at);
  j.key("verdict").string(lc.verdict);
  j.key("decided").boolean(lc.decided);
  j.key("holds").boolean(lc.holds);
  if (lc.roots) {
    j.key("roots").begin_object();
    j.key("left").integer(lc.roots->left);
    j.key("imaginary_axis").integer(lc.roots->imaginary_axis);
    j.key("right").integer(lc.roots->right);
    j.end_object();
  } else {
    j.key("roots").null();
  }
  j.key("detail").string(lc.detail);
}

void check(lawsim::JsonWriter& j, const LawCheck& lc) {
  j.begin_object();
  j.key("law").string(lc.law);
  j.key("model").string(lc.model);
  j.key("what").string(lc.what);
  point(j, lc);
  j.key("range_axes").string(lc.range_axes);
  if (lc.region) {
    j.key("region").begin_object();
    j.key("kind").string(lc.region->kind_name());
    j.key("conditions").begin_array();
    for (const auto& c : lc.region->conditions) {
      j.begin_object();
      j.key("expr").string(emit::to_text(c.expr));
      j.key("relation").string(c.nonzero_only ? "!=" : ">");
      j.end_object();
    }
    j.end_array();
    j.key("reason").string(lc.region->reason);
    j.key("text").string(lc.region->text());
    j.end_object();
  } else {
    j.key("region").null();
  }
  j.key("range").begin_array();
  for (const auto& p : lc.range) {
    j.begin_object();
    point(j, p);
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

void claim(lawsim::JsonWriter& j, const ClaimOutcome& c) {
  j.begin_object();
  j.key("eq").string(c.eq);
  j.key("what").string(c.what);
  j.key("kind").string(c.kind);
  j.key("verdict").string(verdict_name(c.verdict));
  j.key("thesis").string(c.thesis_text);
  j.key("derived").string(c.derived_text);
  j.key("difference").string(c.difference_text);
  j.key("note").string(c.note);
  j.key("final_law").boolean(c.final_law);
  j.key("law").string(c.law);
  j.key("model").string(c.model);
  j.end_object();
}

}  // namespace

std::string derivation_json(const Project& project, const std::string& version) {
  lawsim::JsonWriter j;
  j.begin_object();
  j.key("format").string(lawsim::kDerivationFormat);
  j.key("format_version").integer(lawsim::kDerivationFormatVersion);
  j.key("generator").string("lawgen " + version);
  j.key("spec").string(project.label);
  j.key("spec_fingerprint").string(project.fingerprint);

  std::map<Verdict, long long> totals;
  for (const auto& d : project.designs)
    for (const auto& c : d.claims) ++totals[c.verdict];
  j.key("totals").begin_object();
  j.key("agrees").integer(totals[Verdict::Agrees]);
  j.key("differs").integer(totals[Verdict::Differs]);
  j.key("not_realizable").integer(totals[Verdict::NotRealizable]);
  j.key("does_not_follow").integer(totals[Verdict::DoesNotFollow]);
  j.end_object();

  j.key("summary").begin_array();
  for (const auto& v : design_verdicts(project)) {
    j.begin_object();
    j.key("section").string(v.section);
    j.key("text").string(v.text);
    j.end_object();
  }
  j.end_array();

  j.key("designs").begin_array();
  for (const auto& d : project.designs) {
    j.begin_object();
    j.key("name").string((d.section.empty() ? "" : "§" + d.section + " ") + d.title);
    j.key("section").string(d.section);
    j.key("title").string(d.title);
    j.key("source").string(d.source);
    j.key("summary").string(d.summary);
    strings(j, "laws", d.laws);
    strings(j, "assumptions", d.assumptions);
    strings(j, "findings", d.findings);
    j.key("claims").begin_array();
    for (const auto& c : d.claims) claim(j, c);
    j.end_array();
    j.key("checks").begin_array();
    for (const auto& lc : d.law_checks) check(j, lc);
    j.end_array();
    j.end_object();
  }
  j.end_array();
  j.end_object();
  return j.str() + "\n";
}

}  // namespace lawgen::report
