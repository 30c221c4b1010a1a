#include "emit/prepare.hpp"

#include <algorithm>
#include <map>
#include <string>

#include "emit/math_printer.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen::emit {

using GiNaC::ex;

namespace {

class Splitter {
 public:
  explicit Splitter(const std::vector<ex>& per_call) : per_call_(per_call) {}

  ex split(const ex& e) {
    if (!varies(e)) return coefficient(e);
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
      const bool sum = GiNaC::is_a<GiNaC::add>(e);
      ex fixed = sum ? ex(0) : ex(1), varying = sum ? ex(0) : ex(1);
      for (size_t i = 0; i < e.nops(); ++i) {
        const ex& op = e.op(i);
        if (varies(op)) varying = sum ? varying + split(op) : varying * split(op);
        else fixed = sum ? fixed + op : fixed * op;
      }
      return sum ? coefficient(fixed) + varying : coefficient(fixed) * varying;
    }
    if (e.nops() == 0) return e;
    if (GiNaC::is_a<GiNaC::power>(e)) return GiNaC::pow(split(e.op(0)), e.op(1));  // a rational exponent stays
    GiNaC::exvector ops;
    for (size_t i = 0; i < e.nops(); ++i) ops.push_back(split(e.op(i)));
    return rebuild(e, ops);
  }

  std::vector<std::pair<ex, ex>> coefficients() const { return {found_.begin(), found_.end()}; }

 private:
  bool varies(const ex& e) const {
    for (const auto& s : per_call_)
      if (e.has(s)) return true;
    return false;
  }

  // A parameter-only expression: itself when it costs nothing to read, else its coefficient.
  ex coefficient(const ex& value) {
    if (GiNaC::is_a<GiNaC::numeric>(value) || GiNaC::is_a<GiNaC::symbol>(value)) return value;
    // -p costs a negation at most, which the printer folds into the enclosing sum.
    if (GiNaC::is_a<GiNaC::mul>(value) && value.nops() == 2 && value.op(1).is_equal(-1) && GiNaC::is_a<GiNaC::symbol>(value.op(0)))
      return value;
    // GiNaC puts a sign inside a sum or outside its product depending on its run-dependent term
    // order, so one coefficient can reach here as v or -v: keep the one whose canonical text does
    // not start with a minus (else the smaller text) and use it with its sign.
    const std::string plus = to_text(value), minus = to_text(-value);
    const bool negate = (plus[0] == '-') != (minus[0] == '-') ? plus[0] == '-' : minus < plus;
    const ex key = negate ? ex(-value) : value;
    auto it = found_.find(key);
    if (it == found_.end()) it = found_.emplace(key, GiNaC::symbol("_k" + std::to_string(found_.size()))).first;
    return negate ? ex(-it->second) : it->second;
  }

  const std::vector<ex>& per_call_;
  std::map<ex, ex, GiNaC::ex_is_less> found_;
};

}  // namespace

PreparedSplit split_prepared(const std::vector<ex>& outputs, const std::vector<ex>& per_call) {
  Splitter splitter(per_call);
  std::vector<ex> split;
  for (const auto& o : outputs) split.push_back(splitter.split(o));

  // Canonical numbering: by the printed text of each value (GiNaC's own order varies by run).
  auto found = splitter.coefficients();
  std::vector<std::pair<std::string, size_t>> order;
  for (size_t i = 0; i < found.size(); ++i) order.emplace_back(to_text(found[i].first), i);
  std::sort(order.begin(), order.end());
  PreparedSplit out;
  GiNaC::exmap rename;
  for (size_t k = 0; k < order.size(); ++k) {
    const auto& [value, placeholder] = found[order[k].second];
    const ex symbol = GiNaC::realsymbol("_k" + std::to_string(k));
    rename[placeholder] = symbol;
    out.coefficients.push_back(symbol);
    out.values.push_back(value);
  }
  for (const auto& s : split) out.outputs.push_back(substitute(s, rename));
  return out;
}

}  // namespace lawgen::emit
