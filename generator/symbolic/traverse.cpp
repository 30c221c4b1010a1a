#include "symbolic/traverse.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace lawgen {

void for_each_node(const GiNaC::ex& e, const std::function<void(const GiNaC::ex&)>& visit) {
  std::unordered_set<GiNaC::ex, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> seen;
  std::function<void(const GiNaC::ex&)> walk = [&](const GiNaC::ex& x) {
    if (!seen.insert(x).second) return;
    for (size_t i = 0; i < x.nops(); ++i) walk(x.op(i));
    visit(x);
  };
  walk(e);
}

std::map<std::string, GiNaC::ex> symbols_in(const GiNaC::ex& e) {
  std::map<std::string, GiNaC::ex> out;
  for_each_node(e, [&](const GiNaC::ex& x) {
    if (GiNaC::is_a<GiNaC::symbol>(x)) out.emplace(GiNaC::ex_to<GiNaC::symbol>(x).get_name(), x);
  });
  return out;
}

bool contains_symbol(const GiNaC::ex& e, const GiNaC::ex& symbol) {
  bool found = false;
  for_each_node(e, [&](const GiNaC::ex& x) { found = found || x.is_equal(symbol); });
  return found;
}

size_t graph_size(const GiNaC::ex& e) {
  size_t n = 0;
  for_each_node(e, [&](const GiNaC::ex&) { ++n; });
  return n;
}

}  // namespace lawgen

namespace lawgen {

GiNaC::ex rebuild(const GiNaC::ex& e, const GiNaC::exvector& ops) {
  if (GiNaC::is_exactly_a<GiNaC::add>(e)) return GiNaC::add(ops);
  if (GiNaC::is_exactly_a<GiNaC::mul>(e)) return GiNaC::mul(ops);
  if (GiNaC::is_exactly_a<GiNaC::power>(e)) return GiNaC::pow(ops.at(0), ops.at(1));
  if (GiNaC::is_a<GiNaC::function>(e)) return GiNaC::function(GiNaC::ex_to<GiNaC::function>(e).get_serial(), ops);
  if (GiNaC::is_a<GiNaC::lst>(e)) return GiNaC::lst(ops.begin(), ops.end());
  throw std::invalid_argument("rebuild: unsupported expression class " +
                              std::string(GiNaC::ex_to<GiNaC::basic>(e).class_name()));
}

GiNaC::ex substitute(const GiNaC::ex& e, const GiNaC::exmap& rules) {
  std::unordered_map<GiNaC::ex, GiNaC::ex, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> memo;
  std::function<GiNaC::ex(const GiNaC::ex&)> walk = [&](const GiNaC::ex& x) -> GiNaC::ex {
    if (auto r = rules.find(x); r != rules.end()) return r->second;
    if (x.nops() == 0) return x;
    auto hit = memo.find(x);
    if (hit != memo.end()) return hit->second;
    GiNaC::exvector ops;
    ops.reserve(x.nops());
    bool changed = false;
    for (size_t i = 0; i < x.nops(); ++i) {
      ops.push_back(walk(x.op(i)));
      changed = changed || !ops.back().is_equal(x.op(i));
    }
    GiNaC::ex out = changed ? rebuild(x, ops) : x;
    memo.emplace(x, out);
    return out;
  };
  return walk(e);
}

}  // namespace lawgen

namespace lawgen {

double expanded_terms_bound(const GiNaC::ex& e, double cap) {
  std::unordered_map<GiNaC::ex, double, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> memo;
  std::function<double(const GiNaC::ex&)> walk = [&](const GiNaC::ex& x) -> double {
    if (x.nops() == 0 || GiNaC::is_a<GiNaC::function>(x)) return 1;
    auto hit = memo.find(x);
    if (hit != memo.end()) return hit->second;
    double r;
    if (GiNaC::is_a<GiNaC::add>(x)) {
      r = 0;
      for (size_t i = 0; i < x.nops(); ++i) r += walk(x.op(i));
    } else if (GiNaC::is_a<GiNaC::mul>(x)) {
      r = 1;
      for (size_t i = 0; i < x.nops(); ++i) r *= walk(x.op(i));
    } else if (GiNaC::is_a<GiNaC::power>(x) && GiNaC::is_a<GiNaC::numeric>(x.op(1)) &&
               GiNaC::ex_to<GiNaC::numeric>(x.op(1)).is_pos_integer()) {
      r = std::pow(walk(x.op(0)), GiNaC::ex_to<GiNaC::numeric>(x.op(1)).to_double());
    } else {
      r = walk(x.op(0));
    }
    r = std::min(r, cap);
    memo.emplace(x, r);
    return r;
  };
  return walk(e);
}

}  // namespace lawgen
