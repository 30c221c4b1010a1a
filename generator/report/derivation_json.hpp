// The derivation report as data: every design, claim, law check (at the defaults and at each
// point of the declared parameter range) and the summary sentence per design, in one JSON
// document next to derivation.md. Tools read this, never the Markdown (lawrun quotes the
// summary from it).
//
// Format "lawgen-derivation", version 1:
//   { "format", "format_version", "generator", "spec", "spec_fingerprint",
//     "totals": { "agrees", "differs", "not_realizable", "does_not_follow" },
//     "summary": [ { "section", "text" } ],           // as in derivation.md's Summary
//     "designs": [ { "name", "section", "title", "source", "summary", "laws": [...],
//                    "assumptions": [...], "findings": [...],
//                    "claims": [ { "eq", "what", "kind", "verdict", "thesis", "derived",
//                                  "difference", "note", "final_law", "law", "model" } ],
//                    "checks": [ { "law", "model", "what", "at", "verdict", "decided", "holds",
//                                  "roots", "detail", "range_axes",
//                                  "range": [ { "at", "verdict", "decided", "holds", "roots",
//                                               "detail" } ],
//                                  "region": { "kind", "conditions": [ { "expr", "relation" } ],
//                                              "reason", "text" } } ]
//                  } ] }
// Claim expressions are in lawgen's plain-text syntax (the one specs are written in); "verdict"
// words are those of derivation.md (check/claims.hpp defines them). Claim "kind"s and their
// verdicts besides agrees: expression, equation (differs); realizable (not realizable); negative,
// converges, stable (does not follow); label (mislabelled: the line is a different derived
// quantity than its label names, "note" says which); definition (misdefined: the right side is a
// different variable of the recursion); structure (structure slip: two displayed equations the
// same where the text says they differ, or the reverse; "thesis" and "derived" hold the two);
// notation (inconsistent notation: "thesis" lists each place's reading); text (does not follow: a
// sentence the computation in "note" contradicts). "totals" counts the four verdicts it names. "roots" is { "left", "imaginary_axis", "right" }: the exact
// root counts of the linearization at that point, with multiplicity (null where none was
// computed: not linearizable, not an equilibrium). "region" (null when the law is not
// differentiable at the origin) is where the linearization is Hurwitz with every parameter
// symbolic: "kind" "always" (every value in the declared domain), "conditions" (exactly where
// every "expr" "relation" 0 holds, relation ">" or "!="), "never" or "not_computed" ("reason"
// says why: too large, or the origin an equilibrium only at some values).
#pragma once

#include <string>

#include "spec/project.hpp"

namespace lawgen::report {

std::string derivation_json(const Project& project, const std::string& version);

}  // namespace lawgen::report
