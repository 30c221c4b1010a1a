#include "report/derivation_report.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "emit/escape.hpp"

namespace lawgen::report {

namespace {

// A LaTeX math cell: false when there is none, so that the template writes no empty $$.
mstch::node math(const std::string& tex) { return tex.empty() ? mstch::node(false) : mstch::node(emit::text_node(tex)); }

std::string eq_label(const std::string& eq) {
  return (!eq.empty() && (std::isdigit(static_cast<unsigned char>(eq[0])))) ? "(" + eq + ")" : eq;
}

std::string join(const std::vector<std::string>& v, const std::string& sep, const std::string& last) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i == 0 ? "" : (i + 1 == v.size() ? last : sep)) + v[i];
  return s;
}

std::string design_name(const DesignRecord& d) {
  return (d.section.empty() ? "" : "§" + d.section + " ") + d.title + (d.cite.empty() ? "" : " (" + d.cite + ")");
}

std::vector<std::string> unique_eqs(const DesignRecord& d, Verdict v, bool only_final = false) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& c : d.claims)
    if (c.verdict == v && (!only_final || c.final_law) && c.kind != "stable" && seen.insert(c.eq).second)
      out.push_back(eq_label(c.eq));
  return out;
}

// The points of a law's parameter range grouped by verdict, in first-seen order.
std::vector<std::pair<std::string, std::vector<const LawCheck*>>> range_groups(const LawCheck& lc) {
  std::vector<std::pair<std::string, std::vector<const LawCheck*>>> groups;
  for (const auto& p : lc.range) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == p.verdict; });
    if (it == groups.end()) groups.push_back({p.verdict, {&p}});
    else it->second.push_back(&p);
  }
  return groups;
}

std::string points_text(const std::vector<const LawCheck*>& points) {
  std::vector<std::string> at;
  for (const auto* p : points) at.push_back(p->at);
  return join(at, "; ", "; ");
}

// What the linearization at the origin (or the law's operating point) says of `lc`'s law on its model, at the defaults and over
// the declared parameter range, e.g. "stabilizes pvtol (linearization at the origin, eps = 0.1,
// g = 1; over the 8 points of the declared range: Hurwitz at 4 (...), unstable: ... at 4 (...))".
std::string stability_phrase(const LawCheck& lc) {
  const std::string head = lc.detail.substr(0, lc.detail.find(';'));
  const std::string at = lc.at.empty() ? "" : " at " + lc.at;
  // "linearization at the origin", "linearization at the equilibrium q1 = pi/2, ...".
  const std::string where = lc.what.substr(lc.what.find("linearization"));
  std::string s = !lc.decided ? "is not decided by its " + where + " on " + lc.model + at + " (" + head +
                                    "): the simulations decide"
                  : lc.holds  ? "stabilizes " + lc.model + " (" + where + at + ")"
                              : "does not stabilize " + lc.model + " (" + where + at + ": " + head + ")";
  if (!lc.range.empty()) {
    const auto groups = range_groups(lc);
    std::vector<std::string> parts;
    for (const auto& [verdict, points] : groups)
      parts.push_back(groups.size() == 1 ? verdict + " at every one"
                                         : verdict + " at " + std::to_string(points.size()) + " (" + points_text(points) + ")");
    s += "; over the " + std::to_string(lc.range.size()) + " points of the declared range " + lc.range_axes + ": " +
         join(parts, ", ", " and ");
  }
  if (lc.region && lc.region->kind != HurwitzRegion::Kind::kNotComputed)
    s += "; over every value of the parameters: " +
         (lc.region->kind == HurwitzRegion::Kind::kConditions ? lc.region->brief() : lc.region->text());
  return s;
}

const LawCheck* find_check(const DesignRecord& d, const std::string& law, const std::string& model) {
  for (const auto& lc : d.law_checks)
    if (lc.law == law && lc.model == model) return &lc;
  return nullptr;
}

// The slips of the document rather than of its algebra (labels, definitions, structure,
// notation), one phrase per verdict: "mislabelled: (3.53), (3.60) and (3.70)".
std::vector<std::string> document_slips(const DesignRecord& d) {
  std::vector<std::string> out;
  for (const Verdict v : {Verdict::Mislabelled, Verdict::Misdefined, Verdict::StructureSlip, Verdict::InconsistentNotation}) {
    const auto eqs = unique_eqs(d, v);
    if (!eqs.empty()) out.push_back(verdict_name(v) + ": " + join(eqs, ", ", " and "));
  }
  return out;
}

std::string verdict_sentence(const DesignRecord& d) {
  std::vector<std::string> parts;
  bool has_final = false;
  for (const auto& c : d.claims) has_final = has_final || c.final_law;
  const auto wrong_final = unique_eqs(d, Verdict::Differs, true);
  if (has_final)
    parts.push_back(wrong_final.empty() ? "its final control law, as printed, agrees with the derivation"
                                        : "its final control law, as printed, is wrong (" + join(wrong_final, ", ", " and ") +
                                              " differs from the derivation)");
  const auto differs = unique_eqs(d, Verdict::Differs);
  if (!differs.empty())
    parts.push_back(std::to_string(differs.size()) + " displayed equation(s) differ from the derivation (" +
                    join(differs, ", ", " and ") + ")");
  const auto unreal = unique_eqs(d, Verdict::NotRealizable);
  if (!unreal.empty())
    parts.push_back("it rests on " + std::string(unreal.size() == 1 ? "a step" : "steps") + " that cannot be realized (" +
                    join(unreal, ", ", " and ") + ")");
  const auto dnf = unique_eqs(d, Verdict::DoesNotFollow);
  if (!dnf.empty()) parts.push_back("claims that do not follow: " + join(dnf, ", ", " and "));
  for (const auto& slip : document_slips(d)) parts.push_back(slip);
  for (const auto& c : d.claims)
    if (c.kind == "stable")
      if (const LawCheck* lc = find_check(d, c.law, c.model))
        parts.push_back(std::string("the ") + (c.law == "thesis" ? "printed" : "derived") + " law " + stability_phrase(*lc));
  if (parts.empty()) parts.push_back("every displayed equation agrees with the derivation");
  return design_name(d) + ": " + join(parts, "; ", "; ") + ".";
}

}  // namespace

// A design outside the thesis: what its laws' linearizations show, per model.
std::string checks_sentence(const DesignRecord& d) {
  std::vector<std::string> parts;
  for (const auto& lc : d.law_checks) {
    parts.push_back(std::string("the ") + (lc.law == "thesis" ? "printed" : "derived") + " law " + stability_phrase(lc));
  }
  parts.insert(parts.end(), d.findings.begin(), d.findings.end());
  return d.title + ": " + join(parts, "; ", "; ");
}

std::vector<DesignVerdict> design_verdicts(const Project& project) {
  std::vector<DesignVerdict> out;
  for (const auto& d : project.designs)
    if (!d.claims.empty()) out.push_back({d.section, verdict_sentence(d)});
  // Designs outside the thesis that name a report group: one sentence per group.
  std::vector<std::string> groups;
  for (const auto& d : project.designs)
    if (d.claims.empty() && !d.section.empty() && std::find(groups.begin(), groups.end(), d.section) == groups.end())
      groups.push_back(d.section);
  for (const auto& g : groups) {
    std::vector<std::string> parts;
    std::string title;
    for (const auto& d : project.designs)
      if (d.claims.empty() && d.section == g) {
        parts.push_back(checks_sentence(d));
        if (title.empty()) title = d.group_title;
      }
    out.push_back({g, "§" + g + " " + (title.empty() ? g : title) + ": " + join(parts, "; ", "; ") + "."});
  }
  return out;
}

// Every text reaches the template as a text_node (escape.hpp): the template writes it as
// Markdown ({{x.markdown}}) or as LaTeX math ({{latex}} inside {{#x}}$...${{/x}}). Law names are
// identifiers, validated at spec load, and stand as they are in code spans.
std::string derivation_report(const Project& project, const emit::TemplateSet& templates, const std::string& version) {
  using emit::text_node;
  std::vector<std::string> sentences;
  for (const auto& v : design_verdicts(project)) sentences.push_back(v.text);
  const mstch::array summary = emit::text_nodes(sentences);
  mstch::array errata, designs;

  std::map<Verdict, int> totals;
  for (const auto& d : project.designs) {
    for (const auto& c : d.claims) {
      ++totals[c.verdict];
      if (c.verdict == Verdict::Agrees) continue;
      errata.push_back(mstch::map{{"design", text_node(design_name(d))},
                                  {"eq", text_node(eq_label(c.eq))},
                                  {"what", text_node(c.what)},
                                  {"thesis", math(c.thesis_tex)},
                                  {"correct", math(c.derived_tex)},
                                  {"verdict", text_node(verdict_name(c.verdict))}});
    }

    mstch::array steps, claims, checks, laws;
    for (const auto& s : d.steps)
      steps.push_back(mstch::map{{"title", text_node(s.title)}, {"math", emit::text_nodes(s.math)}, {"notes", emit::text_nodes(s.notes)}});
    for (const auto& c : d.claims)
      claims.push_back(mstch::map{{"eq", text_node(eq_label(c.eq))},
                                  {"what", text_node(c.what)},
                                  {"thesis", math(c.thesis_tex)},
                                  {"derived_same", c.verdict == Verdict::Agrees && c.kind == "expression"},
                                  {"derived", math(c.derived_tex)},
                                  {"verdict", text_node(verdict_name(c.verdict))},
                                  {"note", text_node(c.note)}});
    for (const auto& lc : d.law_checks) {
      const std::string law = lc.law == "thesis" ? "as printed" : "as derived";
      checks.push_back(mstch::map{{"law", text_node(law)},
                                  {"model", text_node(lc.model)},
                                  {"at", text_node(lc.at.empty() ? "defaults" : "defaults: " + lc.at)},
                                  {"result", text_node(lc.verdict)},
                                  {"detail", text_node(lc.detail)}});
      for (const auto& [verdict, points] : range_groups(lc))
        checks.push_back(mstch::map{{"law", text_node(law)},
                                    {"model", text_node(lc.model)},
                                    {"at", text_node(points_text(points))},
                                    {"result", text_node(verdict)},
                                    {"detail", text_node("at " + points.front()->at + ": " + points.front()->detail)}});
      if (lc.region)
        checks.push_back(mstch::map{{"law", text_node(law)},
                                    {"model", text_node(lc.model)},
                                    {"at", text_node("every value, symbolically")},
                                    {"result", text_node(lc.region->brief())},
                                    {"detail", text_node(lc.region->text())}});
    }
    for (const auto& l : d.laws) laws.push_back(l);
    designs.push_back(mstch::map{{"name", text_node(design_name(d))},
                                 {"source", text_node(d.source)},
                                 {"summary", text_node(d.summary)},
                                 {"has_claims", !d.claims.empty()},
                                 {"claims_heading", text_node(d.cite.empty() ? "The thesis' equations against the derivation"
                                                                             : "The published equations against the derivation")},
                                 {"printed_column", text_node(d.cite.empty() ? "Thesis" : "Published")},
                                 {"steps", steps},
                                 {"claims", claims},
                                 {"checks", checks},
                                 {"has_checks", !d.law_checks.empty()},
                                 {"assumptions", emit::text_nodes(d.assumptions)},
                                 {"has_assumptions", !d.assumptions.empty()},
                                 {"laws", laws},
                                 {"has_laws", !d.laws.empty()}});
  }
  // A project that does not compare with the thesis is introduced as its plant's report, citing
  // the publications its [source] recipes compare with, if any.
  bool cited = false, thesis = false;
  for (const auto& d : project.designs)
    if (!d.claims.empty()) (d.cite.empty() ? thesis : cited) = true;
  mstch::map ctx{{"version", version},
                 {"published", !thesis},
                 {"cited", cited},
                 {"plant_title", text_node(project.plants.empty() ? "" : project.plants.front().title)},
                 {"spec", text_node(project.label)},
                 {"spec_hash", project.fingerprint},
                 {"summary", summary},
                 {"errata", errata},
                 {"designs", designs},
                 {"agrees", std::to_string(totals[Verdict::Agrees])},
                 {"differs", std::to_string(totals[Verdict::Differs])},
                 {"not_realizable", std::to_string(totals[Verdict::NotRealizable])},
                 {"does_not_follow", std::to_string(totals[Verdict::DoesNotFollow])}};
  return templates.render("report.md.mustache", ctx);
}

}  // namespace lawgen::report
