// A control law as lawgen emits it: a dynamic output feedback on one plant,
//
//     u = h(x, xc; p),      xc' = k(x, xc; p),
//
// where x is the plant's state, xc the law's own state (dynamic extension, adaptive estimates,
// integrators; often empty) and p the plant's parameters followed by the law's own (gains).
// Monitors are extra outputs worth plotting (error coordinates, sliding surfaces, V).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "model/plant.hpp"

namespace lawgen {

struct NamedExpr {
  std::string name;
  GiNaC::ex value;
};

struct Law {
  std::string name;    // identifier, unique per plant, e.g. "bs"
  std::string title;   // one line
  std::string source;  // recipe file label
  std::vector<std::string> also_from;  // labels of files the recipe included
  const Plant* plant = nullptr;
  std::vector<GiNaC::realsymbol> ctrl_state;
  std::vector<double> ctrl_init;         // at the default parameters
  std::vector<GiNaC::ex> ctrl_init_expr; // in the parameters (empty: all 0)
  std::vector<Parameter> params;  // the law's own; the plant's come first at run time
  std::vector<GiNaC::ex> output;  // one per plant input, in the plant's input order
  std::vector<GiNaC::ex> ctrl_rhs;
  std::vector<NamedExpr> monitors;
  std::vector<std::string> definition;  // plain-text lines restating the symbolic definition
  // The plant state the law holds, when it is not the origin: state -> value in the parameters.
  GiNaC::exmap operating_point;

  // For a law on a design model: the model's state from the true plant's and back (the
  // recipe's coordinate changes), so that a scenario can start both from one initial condition.
  const Plant* true_plant = nullptr;
  std::vector<GiNaC::ex> design_from_plant;  // in the true plant's states and parameters
  std::vector<GiNaC::ex> plant_from_design;  // in the design model's states and the parameters

  std::string qualified_name() const { return plant->name + "." + name; }
  std::string identifier() const { return plant->name + "_" + name; }
};

}  // namespace lawgen
