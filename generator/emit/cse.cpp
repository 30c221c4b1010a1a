#include "emit/cse.hpp"

#include <functional>

namespace lawgen::emit {

namespace {

bool needs_single_token(const ExprGraph& g, int parent, int child) {
  const Node& p = g.node(parent);
  if (g.is_leaf(child)) return false;
  if (p.kind == NodeKind::Pow && p.value.is_integer()) {
    const GiNaC::numeric n = GiNaC::abs(p.value);
    return n >= 2 && n <= 4;
  }
  return p.kind == NodeKind::Call && (p.function == "sign" || p.function == "sign_nz");
}

bool trivial(const ExprGraph& g, int id) {
  if (g.is_leaf(id)) return true;
  const Node& n = g.node(id);
  return n.kind == NodeKind::Mul && n.args.size() == 1 && g.is_leaf(n.args[0]);
}

}  // namespace

Schedule schedule_temporaries(const ExprGraph& g, const std::vector<int>& roots) {
  std::vector<int> uses(g.size(), 0);
  std::vector<char> forced(g.size(), 0), visited(g.size(), 0);

  std::function<void(int)> count = [&](int id) {
    if (visited[static_cast<size_t>(id)]) return;
    visited[static_cast<size_t>(id)] = 1;
    for (int c : g.node(id).args) {
      ++uses[static_cast<size_t>(c)];
      if (needs_single_token(g, id, c)) forced[static_cast<size_t>(c)] = 1;
      count(c);
    }
  };
  for (int r : roots) {
    ++uses[static_cast<size_t>(r)];
    count(r);
  }

  Schedule s;
  std::vector<char> done(g.size(), 0);
  std::function<void(int)> order = [&](int id) {
    if (done[static_cast<size_t>(id)]) return;
    done[static_cast<size_t>(id)] = 1;
    for (int c : g.node(id).args) order(c);
    const bool temp = forced[static_cast<size_t>(id)] || (uses[static_cast<size_t>(id)] >= 2 && !trivial(g, id));
    if (temp && !g.is_leaf(id)) {
      s.temp_number.emplace(id, static_cast<int>(s.temporaries.size()));
      s.temporaries.push_back(id);
    }
  };
  for (int r : roots) order(r);
  return s;
}

}  // namespace lawgen::emit
