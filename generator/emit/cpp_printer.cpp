#include "emit/cpp_printer.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "emit/cse.hpp"
#include "emit/expr_dag.hpp"

namespace omnigen::emit {

std::string double_literal(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

namespace {

class Printer {
 public:
  Printer(const Dag& dag, std::map<int, std::string> names, std::map<std::string, std::string> symbols)
      : dag_(dag), names_(std::move(names)), symbols_(std::move(symbols)) {}

  // Prints node `id`; a node with a temporary name prints as that name unless `expand` is set.
  std::string print(int id, bool expand = false) {
    if (!expand) {
      auto it = names_.find(id);
      if (it != names_.end()) return it->second;
    }
    const Node& n = dag_.node(id);
    switch (n.op) {
      case Op::Number: return number(n.value);
      case Op::Symbol: {
        auto it = symbols_.find(n.name);
        if (it == symbols_.end()) throw std::logic_error("symbol " + n.name + " is not an input of the routine");
        used_symbols_.insert(n.name);
        return it->second;
      }
      case Op::Constant: return "T(" + n.name + ")";
      case Op::Add: return sum(n);
      case Op::Mul: return product(n);
      case Op::Pow: return power(n);
      case Op::Function:
        functions_.insert(n.name);
        ++ops_;
        return n.name + "(" + print(n.children[0]) + ")";
    }
    return {};
  }

  const std::set<std::string>& functions() const { return functions_; }
  const std::set<std::string>& used_symbols() const { return used_symbols_; }
  int operations() const { return ops_; }

 private:
  const Dag& dag_;
  std::map<int, std::string> names_;
  std::map<std::string, std::string> symbols_;
  std::set<std::string> functions_;
  std::set<std::string> used_symbols_;
  int ops_ = 0;

  // Integers print exactly while a double holds them exactly (|v| < 2^53); larger ones, which exact decimals such
  // as 0.8682431421244592 squared produce, would overflow an integer literal: they print as doubles.
  static std::string number(const GiNaC::numeric& v) {
    if (v.is_integer() && abs(v) < GiNaC::numeric(9007199254740992))  // to_long: a stream per number is slow
      return "T(" + std::to_string(v.to_long()) + ")";
    return "T(" + double_literal(v.to_double()) + ")";
  }

  bool is_add(int id) const { return !names_.count(id) && dag_.node(id).op == Op::Add; }

  // A factor that needs parentheses inside a product.
  std::string factor(int id) {
    const std::string s = print(id);
    return is_add(id) ? "(" + s + ")" : s;
  }

  // Splits a product into its numeric coefficient and the rest.
  static void split(const Dag& dag, const Node& n, GiNaC::numeric& coeff, std::vector<int>& rest) {
    coeff = 1;
    for (int c : n.children) {
      const Node& f = dag.node(c);
      if (f.op == Op::Number) coeff *= f.value;
      else rest.push_back(c);
    }
  }

  // Term of a sum: returns (negative?, text of its magnitude).
  std::pair<bool, std::string> term(int id) {
    const Node& n = dag_.node(id);
    if (!names_.count(id) && n.op == Op::Number && n.value.is_negative()) return {true, number(-n.value)};
    if (!names_.count(id) && n.op == Op::Mul) {
      GiNaC::numeric k;
      std::vector<int> rest;
      split(dag_, n, k, rest);
      if (k.is_negative()) return {true, product_of(-k, rest)};
    }
    return {false, print(id)};
  }

  std::string sum(const Node& n) { return sum_of(n.children, 0, n.children.size()); }

  // Terms [begin, end) of a sum. Without -ffast-math the compiler adds them in the order written, one after the
  // other: a 35-term row of a 32-wheel rhs is a chain of 35 dependent multiply-adds. Above 8 terms the sum is
  // written as up to 4 parenthesised parts, each again so, which bounds the chain by about 8 log4(n) additions.
  std::string sum_of(const std::vector<int>& terms, size_t begin, size_t end) {
    constexpr size_t kLinear = 8, kParts = 4;
    std::string s;
    if (end - begin > kLinear) {
      const size_t n = end - begin;
      for (size_t k = 0; k < kParts; ++k) {
        const size_t b = begin + n * k / kParts, e = begin + n * (k + 1) / kParts;
        s += (k ? " + (" : "(") + sum_of(terms, b, e) + ")";
        if (k) ++ops_;
      }
      return s;
    }
    std::vector<std::pair<bool, std::string>> parts;
    for (size_t i = begin; i < end; ++i) parts.push_back(term(terms[i]));
    // A positive term first where there is one: "b - a", not "-a + b", which costs a negation.
    size_t first = 0;
    while (first < parts.size() && parts[first].first) ++first;
    if (first == parts.size()) first = 0;
    s = (parts[first].first ? "-" : "") + parts[first].second;
    for (size_t i = 0; i < parts.size(); ++i)
      if (i != first) s += (parts[i].first ? " - " : " + ") + parts[i].second, ++ops_;
    return s;
  }

  std::string product(const Node& n) {
    GiNaC::numeric k;
    std::vector<int> rest;
    split(dag_, n, k, rest);
    if (k.is_negative()) return "-" + product_of(-k, rest);
    return product_of(k, rest);
  }

  // k * prod(rest) with factors of negative exponent moved into one denominator.
  std::string product_of(const GiNaC::numeric& k, const std::vector<int>& rest) {
    std::vector<std::string> num, den;
    if (!k.is_equal(1) || rest.empty()) num.push_back(number(k));
    for (int c : rest) {
      const Node& f = dag_.node(c);
      if (!names_.count(c) && f.op == Op::Pow && f.value.is_negative()) den.push_back(power_text(f.children[0], -f.value));
      else num.push_back(factor(c));
    }
    std::string s;
    for (size_t i = 0; i < num.size(); ++i) s += (i ? "*" : "") + num[i];
    ops_ += static_cast<int>(num.size() + den.size()) - 1;
    if (s.empty()) s = "T(1)";
    if (den.empty()) return s;
    std::string d;
    for (size_t i = 0; i < den.size(); ++i) d += (i ? "*" : "") + den[i];
    return s + "/" + (den.size() > 1 ? "(" + d + ")" : d);
  }

  std::string power(const Node& n) {
    if (n.value.is_negative()) {
      ++ops_;
      return "T(1)/" + power_text(n.children[0], -n.value);
    }
    return power_text(n.children[0], n.value);
  }

  // base^e for e > 0: products up to the 4th power, sqrt for halves, pow() otherwise.
  std::string power_text(int base, const GiNaC::numeric& e) {
    const std::string b = factor(base);
    if (e.is_integer() && e <= 4) {
      const int k = e.to_int();
      std::string s = b;
      for (int i = 1; i < k; ++i) s += "*" + b;
      ops_ += k - 1;
      if (k == 1) return s;
      std::string wrapped = "(";
      wrapped.append(s).append(")");
      return wrapped;
    }
    if (e.is_equal(GiNaC::numeric(1, 2))) {
      functions_.insert("sqrt");
      ++ops_;
      return "sqrt(" + print(base) + ")";
    }
    if ((2 * e).is_integer() && e < 4) {
      functions_.insert("sqrt");
      ops_ += 2;
      return "(" + power_text(base, e - GiNaC::numeric(1, 2)) + "*sqrt(" + print(base) + "))";
    }
    functions_.insert("pow");
    ++ops_;
    return "pow(" + print(base) + ", " + number(e) + ")";
  }
};

}  // namespace

PrintedRoutine print_routine(const Routine& r) {
  // Expanded sums of products are canonical up to operand order, which the Dag fixes; forms such as normal()'s
  // -(a - b) c versus (b - a) c depend on GiNaC's run-dependent term order and would change the output.
  Dag dag;
  // Symbols readable in the body are the inputs, by their local names. A named intermediate is an alias for
  // its expression's node, so the Dag sees every dependency and CSE order is a valid order of definition.
  std::map<std::string, std::string> symbols;
  for (const auto& in : r.inputs)
    for (const auto& n : in.names) symbols[n] = in.prefix + n;
  std::vector<int> local_roots;
  for (const auto& [name, value] : r.locals) {
    const int id = dag.from_ex(GiNaC::expand(value));
    local_roots.push_back(id);
    dag.alias(name, id);
  }
  std::vector<int> roots;
  for (const auto& o : r.outputs) roots.push_back(dag.from_ex(GiNaC::expand(o.value)));
  std::vector<int> forced;
  for (int id : local_roots)
    if (dag.node(id).op != Op::Number && dag.node(id).op != Op::Symbol) forced.push_back(id);
  const CseResult cse = common_subexpressions(dag, roots, forced);

  // Named intermediates keep their names (the first, if two are equal); others are t0, t1, ... in order.
  std::map<int, std::string> names;
  for (size_t i = 0; i < r.locals.size(); ++i) {
    const Op op = dag.node(local_roots[i]).op;
    if (op != Op::Number && op != Op::Symbol) names.emplace(local_roots[i], r.locals[i].first);
  }
  int t = 0;
  for (int id : cse.temporaries)
    if (!names.count(id)) names[id] = "t" + std::to_string(t++);
  Printer printer(dag, names, symbols);
  std::vector<std::string> lines;
  for (int id : cse.temporaries) lines.push_back("  const T " + names[id] + " = " + printer.print(id, true) + ";\n");
  // Every output is computed into a local before the first store: an output may alias an input, so the compiler
  // must load every input before the first store it sees, and with the stores in between it keeps them all live
  // (a 32-wheel rhs spilled ~80 of them to the stack). An output that is a name or a number is stored as it is.
  std::set<std::string> taken;
  for (const auto& [name, local] : symbols) taken.insert(local);
  for (const auto& [id, name] : names) taken.insert(name);
  std::vector<std::string> stores;
  for (size_t i = 0; i < r.outputs.size(); ++i) {
    const std::string target = r.outputs[i].argument + "[" + std::to_string(r.outputs[i].index) + "]";
    const Node& n = dag.node(roots[i]);
    const bool plain = names.count(roots[i]) || n.op == Op::Number || n.op == Op::Symbol;
    if (plain) {
      stores.push_back("  " + target + " = " + printer.print(roots[i]) + ";\n");
      continue;
    }
    const std::string local = r.outputs[i].argument + "_" + std::to_string(r.outputs[i].index);
    if (!taken.insert(local).second) throw std::logic_error("output local " + local + " of " + r.name + " is taken");
    lines.push_back("  const T " + local + " = " + printer.print(roots[i]) + ";\n");
    stores.push_back("  " + target + " = " + local + ";\n");
  }

  std::ostringstream out;
  out << "template <class T>\n";
  out << "void " << r.name << "(";
  for (size_t i = 0; i < r.arguments.size(); ++i)
    out << (i ? ", " : "") << (r.arguments[i].output ? "T* " : "const T* ") << r.arguments[i].name;
  out << ") {\n";
  for (const auto& f : printer.functions()) out << "  using std::" << f << ";\n";
  std::set<std::string> read_arguments;
  for (const auto& in : r.inputs)
    for (size_t i = 0; i < in.names.size(); ++i)
      if (printer.used_symbols().count(in.names[i])) {
        out << "  const T " << in.prefix << in.names[i] << " = " << in.argument << "[" << i << "];\n";
        read_arguments.insert(in.argument);
      }
  for (const auto& a : r.arguments) {
    bool written = false;
    for (const auto& o : r.outputs) written = written || o.argument == a.name;
    if (a.output ? !written : !read_arguments.count(a.name)) out << "  (void)" << a.name << ";\n";
  }
  for (const auto& l : lines) out << l;
  for (const auto& z : r.zero_fill)
    out << "  for (int k = 0; k < " << z.substr(z.find(':') + 1) << "; ++k) " << z.substr(0, z.find(':')) << "[k] = T(0);\n";
  for (const auto& l : stores) out << l;
  out << "}\n";
  return {out.str(), printer.functions(), printer.operations()};
}

}  // namespace omnigen::emit
