#include "emit/cse.hpp"

#include <functional>

namespace omnigen::emit {

namespace {
bool is_leaf(const Node& n) { return n.op == Op::Number || n.op == Op::Symbol || n.op == Op::Constant; }

// A negated leaf costs nothing to recompute; a temporary for it only adds noise.
bool is_trivial(const Dag& dag, const Node& n) {
  if (is_leaf(n)) return true;
  if (n.op == Op::Mul && n.children.size() == 2) {
    const Node& a = dag.node(n.children[0]);
    const Node& b = dag.node(n.children[1]);
    return (a.op == Op::Number && is_leaf(b)) || (b.op == Op::Number && is_leaf(a));
  }
  return false;
}
}  // namespace

CseResult common_subexpressions(const Dag& dag, const std::vector<int>& roots, const std::vector<int>& always) {
  std::vector<int> uses(dag.size(), 0);
  std::vector<char> seen(dag.size(), 0);
  // Count parent edges once per distinct parent, over the part of the Dag the roots reach.
  std::function<void(int)> count = [&](int id) {
    if (seen[static_cast<size_t>(id)]) return;
    seen[static_cast<size_t>(id)] = 1;
    for (int c : dag.node(id).children) {
      ++uses[static_cast<size_t>(c)];
      count(c);
    }
  };
  for (int r : roots) {
    ++uses[static_cast<size_t>(r)];
    count(r);
  }
  // A named intermediate no output uses is not emitted (a fold can zero its only use: an unused variable).
  std::vector<char> forced(dag.size(), 0);
  for (int a : always) forced[static_cast<size_t>(a)] = seen[static_cast<size_t>(a)];

  CseResult result;
  std::vector<char> emitted(dag.size(), 0);
  std::function<void(int)> visit = [&](int id) {
    if (emitted[static_cast<size_t>(id)]) return;
    emitted[static_cast<size_t>(id)] = 1;
    const Node& n = dag.node(id);
    for (int c : n.children) visit(c);
    if (forced[static_cast<size_t>(id)] || (uses[static_cast<size_t>(id)] >= 2 && !is_trivial(dag, n)))
      result.temporaries.push_back(id);
  };
  for (int a : always)
    if (seen[static_cast<size_t>(a)]) visit(a);
  for (int r : roots) visit(r);
  return result;
}

}  // namespace omnigen::emit
