#include "spec/plant_spec.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "model/lagrange.hpp"
#include "spec/parameters.hpp"
#include "symbolic/names.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

namespace {

std::vector<GiNaC::realsymbol> declare_all(TomlTable& t, const std::string& key, Scope& scope,
                                           const std::map<std::string, std::string>& latex) {
  std::vector<GiNaC::realsymbol> out;
  for (const auto& name : t.strings(key)) {
    auto it = latex.find(name);
    out.push_back(declare_symbol(scope, name, t.where(key), it == latex.end() ? "" : it->second));
  }
  return out;
}

std::map<std::string, std::string> read_latex(TomlTable& root) {
  std::map<std::string, std::string> out;
  if (auto t = root.optional_table("latex")) {
    for (const auto& k : t->keys_in_file_order()) out[k] = t->string(k);
    t->finish();
  }
  return out;
}

// One expression per name in `names`, from the keys of table `t`; every name needs one and no
// other key is allowed.
std::vector<GiNaC::ex> read_equations(TomlTable& t, const std::vector<GiNaC::realsymbol>& names, const Scope& scope) {
  std::vector<GiNaC::ex> out;
  for (const auto& s : names) {
    const SourcedText text = t.text(s.get_name());
    out.push_back(parse_expression(text.text, scope, text.where));
  }
  t.finish();
  return out;
}

// [plant] equilibrium: values for some states (the others are 0) and, optionally, the inputs' trim
// values (the others are computed where needed), expressions of the parameters.
void read_equilibrium(TomlTable& head, Plant& p, const Scope& scope) {
  auto eq = head.optional_table("equilibrium");
  if (!eq) return;
  p.equilibrium_where = head.where("equilibrium");
  for (const auto& s : p.state) p.equilibrium[s] = 0;
  auto named = [](const std::vector<GiNaC::realsymbol>& v, const std::string& k) {
    return std::find_if(v.begin(), v.end(), [&](const GiNaC::realsymbol& s) { return s.get_name() == k; });
  };
  // Equilibria of angles are multiples of pi: the constant Pi is known here (these values are
  // analysed, never emitted).
  Scope with_pi(&scope);
  with_pi.define("Pi", GiNaC::Pi);
  for (const auto& k : eq->keys_in_file_order()) {
    const SourcedText text = eq->text(k);
    const GiNaC::ex value = parse_expression(text.text, with_pi, text.where);
    for (const auto& [name, sym] : symbols_in(value))
      if (!std::any_of(p.params.begin(), p.params.end(), [&, s = sym](const Parameter& prm) { return s.is_equal(prm.symbol); }))
        throw SpecError(text.where, "an equilibrium value may depend on parameters only, not on '" + name + "'");
    if (auto s = named(p.state, k); s != p.state.end()) p.equilibrium[*s] = value;
    else if (auto u = named(p.input, k); u != p.input.end()) p.trim[*u] = value;
    else throw SpecError(eq->where(k), "'" + k + "' is neither a state nor an input of the plant");
  }
  eq->finish();
}

// [limits] name = [lo, hi]: an actuator's range, for every input that has one.
void read_limits(TomlTable& root, Plant& p) {
  auto lim = root.optional_table("limits");
  if (!lim) return;
  for (const auto& k : lim->keys_in_file_order()) {
    const auto u = std::find_if(p.input.begin(), p.input.end(), [&](const GiNaC::realsymbol& s) { return s.get_name() == k; });
    if (u == p.input.end()) throw SpecError(lim->where(k), "'" + k + "' is not an input of the plant");
    const std::vector<double> range = lim->numbers(k);
    if (range.size() != 2) throw SpecError(lim->where(k), "expected [lo, hi], two numbers, found " + std::to_string(range.size()));
    if (!(range[0] < range[1])) throw SpecError(lim->where(k), "the lower limit must be below the upper one");
    p.limits.push_back({static_cast<size_t>(u - p.input.begin()), range[0], range[1]});
  }
  lim->finish();
  std::sort(p.limits.begin(), p.limits.end(), [](const auto& a, const auto& b) { return a.input < b.input; });
}

}  // namespace

Plant read_plant(TomlTable& root, const std::string& label, Scope& scope, Overrides& overrides) {
  Plant p;
  p.source = label;
  const auto latex = read_latex(root);

  TomlTable head = root.table("plant");
  p.name = head.string("name");
  {
    std::string why;
    if (!is_valid_symbol_name(p.name, &why)) throw SpecError(head.where("name"), "not a valid plant name: " + why);
  }
  p.title = head.optional_string("title").value_or(p.name);

  if (auto params = root.optional_table("parameters")) {
    p.params = read_parameters(*params, scope, overrides, latex);
    params->finish();
  }

  const bool lagrangian = root.has("lagrangian");
  const bool dynamics = root.has("dynamics");
  if (lagrangian == dynamics)
    throw SpecError(root.where(), "a plant needs exactly one of [lagrangian] and [dynamics]");

  if (lagrangian) {
    const auto q = declare_all(head, "coordinates", scope, latex);
    const auto v = declare_all(head, "velocities", scope, latex);
    if (q.size() != v.size())
      throw SpecError(head.where("velocities"), "needs one velocity per coordinate (" + std::to_string(q.size()) +
                                                    " coordinates, " + std::to_string(v.size()) + " velocities)");
    p.input = declare_all(head, "inputs", scope, latex);

    TomlTable lag = root.table("lagrangian");
    LagrangeInput in;
    in.q = q;
    in.v = v;
    const SourcedText kin = lag.text("kinetic"), pot = lag.text("potential");
    in.kinetic = parse_expression(kin.text, scope, kin.where);
    in.potential = parse_expression(pot.text, scope, pot.where);
    in.kinetic_where = kin.where;
    TomlTable forces = lag.table("forces");
    in.forces = read_equations(forces, q, scope);
    lag.finish();
    for (const auto& prm : p.params) in.defaults[prm.symbol] = exact_value(prm.value);

    auto d = std::make_shared<LagrangeDerivation>(derive_euler_lagrange(in));

    // State order: interleaved (q1, v1, q2, v2, ...) unless given.
    std::vector<GiNaC::realsymbol> order;
    if (head.has("state_order")) {
      std::map<std::string, GiNaC::realsymbol> by_name;
      for (const auto& s : q) by_name.emplace(s.get_name(), s);
      for (const auto& s : v) by_name.emplace(s.get_name(), s);
      for (const auto& n : head.strings("state_order")) {
        auto it = by_name.find(n);
        if (it == by_name.end())
          throw SpecError(head.where("state_order"), "'" + n + "' is neither a coordinate nor a velocity");
        order.push_back(it->second);
        by_name.erase(it);
      }
      if (!by_name.empty())
        throw SpecError(head.where("state_order"), "must list every coordinate and velocity once ('" +
                                                       by_name.begin()->first + "' is missing)");
    } else {
      head.accept("state_order");
      for (size_t i = 0; i < q.size(); ++i) {
        order.push_back(q[i]);
        order.push_back(v[i]);
      }
    }
    for (const auto& s : order) {
      p.state.push_back(s);
      auto qi = std::find_if(q.begin(), q.end(), [&](const GiNaC::realsymbol& c) { return c.is_equal(s); });
      if (qi != q.end()) p.rhs.push_back(v[static_cast<size_t>(qi - q.begin())]);
      else {
        auto vi = std::find_if(v.begin(), v.end(), [&](const GiNaC::realsymbol& c) { return c.is_equal(s); });
        p.rhs.push_back(d->acceleration[static_cast<size_t>(vi - v.begin())]);
      }
    }
    p.lagrange = d;
  } else {
    head.accept("coordinates");
    head.accept("velocities");
    head.accept("state_order");
    TomlTable dyn = root.table("dynamics");
    p.state = declare_all(dyn, "states", scope, latex);
    p.input = declare_all(head, "inputs", scope, latex);
    TomlTable rhs = dyn.table("rhs");
    p.rhs = read_equations(rhs, p.state, scope);
    dyn.finish();
  }
  read_equilibrium(head, p, scope);
  head.finish();
  if (auto units = root.optional_table("units")) {
    auto named = [&](const std::vector<GiNaC::realsymbol>& v, const std::string& k) {
      return std::any_of(v.begin(), v.end(), [&](const GiNaC::realsymbol& s) { return s.get_name() == k; });
    };
    for (const auto& k : units->keys_in_file_order()) {
      if (!named(p.state, k) && !named(p.input, k))
        throw SpecError(units->where(k), "not a coordinate, velocity, state or input of the plant");
      p.units[k] = validated_unit(units->string(k), units->where(k));
    }
    units->finish();
  }
  read_limits(root, p);

  for (const auto& s : p.state) p.state_latex.push_back(scope.latex_of(s.get_name()));
  for (const auto& s : p.input) p.input_latex.push_back(scope.latex_of(s.get_name()));
  return p;
}

}  // namespace lawgen
