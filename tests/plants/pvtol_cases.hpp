// The PVTOL cases the plant-level tests share: the thesis' initial conditions (ch. 4) on the
// aircraft, and a run of a generated flat-output law from one of them.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "closed_loop_run.hpp"
#include "registry.hpp"

namespace pvtol_cases {

using lawgen_generated::LawInfo;

inline const LawInfo& law_named(const std::string& name) {
  for (const LawInfo* law : lawgen_generated::kLaws)
    if (name == law->name) return *law;
  throw std::invalid_argument("no law " + name);
}

// The thesis' initial conditions (ch. 4). Those of §3.1's figures are the aircraft's state (3.2);
// those of §3.2 and §3.3 are states of the chain (3.27), mapped to the aircraft by the inverse of
// the eps-shift (the generated design map of the backstepping design) at each eps.
struct Ic {
  const char* figure;
  std::vector<double> x;
  bool chain;
};
const std::vector<Ic> kThesisIcs{{"4.1", {0.5, 0, 0.3, 0.1, 0, 0}, false},
                                 {"4.4", {1, 0.5, 0, 1, 0.3, 0.2}, false},
                                 {"4.7", {10.5, 0, 0.3, 0.1, 0, 0}, false},
                                 {"4.10", {1, 0.5, 0, 0.3, 0, 0.5}, true},
                                 {"4.16", {0, 0, 0.18, 0, 0, 0}, true}};

inline std::vector<double> aircraft_state(const Ic& ic, double eps) {
  if (!ic.chain) return ic.x;
  const lawgen_generated::DesignMapInfo* map = nullptr;
  for (const lawgen_generated::DesignMapInfo* candidate : lawgen_generated::kDesignMaps)
    if (std::string(candidate->law->name) == "chain6.thesis_bs_derived") map = candidate;
  if (!map) throw std::logic_error("no design map of the backstepping design");
  std::vector<double> p(map->true_plant->param_defaults, map->true_plant->param_defaults + map->true_plant->num_params);
  for (int i = 0; i < map->true_plant->num_params; ++i)
    if (std::string(map->true_plant->param_names[i]) == "eps") p[static_cast<size_t>(i)] = eps;
  std::vector<double> x(6);
  map->plant_from_design(ic.x.data(), p.data(), x.data());
  return x;
}

// The controller starts from its generated ctrl_init: the extended thrust at the hover value g.
inline lawgen_test::Run<LawInfo> flat_run(const Ic& ic, double eps, double g, const char* law = "pvtol.flat_bs") {
  lawgen_test::Run<LawInfo> r;
  r.law = &law_named(law);
  r.plant_set = {{"eps", eps}, {"g", g}};
  r.law_set = {{"eps", eps}, {"g", g}};
  r.x0 = aircraft_state(ic, eps);
  r.options.t_end = 30;
  return r;
}

constexpr double kHalfPi = 1.5707963267948966;

}  // namespace pvtol_cases
