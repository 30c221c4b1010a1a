#include "symbolic/evaluate.hpp"

#include <functional>
#include <stdexcept>
#include <unordered_map>

#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

using Memo = std::unordered_map<ex, numeric, std::hash<GiNaC::ex>, GiNaC::ex_is_equal>;

numeric evaluate(const ex& e, const GiNaC::exmap& point, bool exact) {
  Memo memo;
  std::function<numeric(const ex&)> walk = [&](const ex& x) -> numeric {
    if (GiNaC::is_a<numeric>(x)) {
      const numeric& v = GiNaC::ex_to<numeric>(x);
      return exact ? v : GiNaC::ex_to<numeric>(v.evalf());
    }
    if (GiNaC::is_a<GiNaC::symbol>(x)) {
      auto it = point.find(x);
      if (it == point.end() || !GiNaC::is_a<numeric>(it->second))
        throw std::invalid_argument("evaluate: no value for symbol '" + GiNaC::ex_to<GiNaC::symbol>(x).get_name() + "'");
      const numeric& v = GiNaC::ex_to<numeric>(it->second);
      return exact ? v : GiNaC::ex_to<numeric>(v.evalf());
    }
    if (GiNaC::is_a<GiNaC::constant>(x)) {
      if (exact) throw std::invalid_argument("evaluate_exact: irrational constant");
      return GiNaC::ex_to<numeric>(x.evalf());
    }
    auto hit = memo.find(x);
    if (hit != memo.end()) return hit->second;
    numeric r;
    if (GiNaC::is_a<GiNaC::add>(x)) {
      r = 0;
      for (size_t i = 0; i < x.nops(); ++i) r += walk(x.op(i));
    } else if (GiNaC::is_a<GiNaC::mul>(x)) {
      r = 1;
      for (size_t i = 0; i < x.nops(); ++i) r *= walk(x.op(i));
    } else if (GiNaC::is_a<GiNaC::power>(x)) {
      // Rational exponents stay exact: a float exponent would send negative bases through log.
      const ex e = x.op(1);
      const numeric b = walk(x.op(0));
      const numeric p = GiNaC::is_a<numeric>(e) && GiNaC::ex_to<numeric>(e).is_rational() ? GiNaC::ex_to<numeric>(e)
                                                                                            : walk(e);
      if (b.is_zero() && !p.is_positive()) throw std::domain_error("evaluate: division by zero");
      if (exact && !p.is_integer()) throw std::invalid_argument("evaluate_exact: non-integer power");
      r = GiNaC::pow(b, p);
    } else if (GiNaC::is_a<GiNaC::function>(x)) {
      if (exact) throw std::invalid_argument("evaluate_exact: function call");
      GiNaC::exvector args;
      for (size_t i = 0; i < x.nops(); ++i) args.push_back(walk(x.op(i)));
      const ex v = rebuild(x, args).evalf();
      if (!GiNaC::is_a<numeric>(v)) throw std::invalid_argument("evaluate: function did not evaluate to a number");
      r = GiNaC::ex_to<numeric>(v);
    } else {
      throw std::invalid_argument("evaluate: unsupported expression");
    }
    if (!exact && !r.is_real()) throw std::domain_error("evaluate: non-real value");
    memo.emplace(x, r);
    return r;
  };
  return walk(e);
}

}  // namespace

numeric evaluate_exact(const ex& e, const GiNaC::exmap& point) { return evaluate(e, point, true); }

numeric evaluate_float(const ex& e, const GiNaC::exmap& point, int digits) {
  const long saved = GiNaC::Digits;
  GiNaC::Digits = digits;
  try {
    numeric r = evaluate(e, point, false);
    GiNaC::Digits = saved;
    return r;
  } catch (...) {
    GiNaC::Digits = saved;
    throw;
  }
}

bool has_functions(const ex& e) {
  bool found = false;
  for_each_node(e, [&](const ex& x) { found = found || GiNaC::is_a<GiNaC::function>(x); });
  return found;
}

}  // namespace lawgen
