// A canonical expression DAG for emission. GiNaC orders the operands of sums and products by hashes that change
// from run to run, so nothing printed straight from an `ex` is reproducible. We convert each expression into
// this DAG, whose n-ary operands are sorted by a structural, name-based hash, and whose equal subtrees are one
// node (hash-consing). CSE and printing walk this DAG only, so the output is byte-identical between runs.
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace omnigen::emit {

enum class Op { Number, Symbol, Constant, Add, Mul, Pow, Function };

struct Node {
  Op op;
  std::string name;           // Symbol: symbol name; Constant: "Pi"; Function: "sin", "cos", ...
  GiNaC::numeric value;       // Number: the value; Pow: the exponent (rational)
  std::vector<int> children;  // Add, Mul: sorted operands; Pow, Function: the argument
  std::uint64_t hash = 0;     // structural, from names and values only
};

// The node store. Nodes are created only through intern(), so equal structure means equal id.
class Dag {
 public:
  // Converts a GiNaC expression; returns the node id. Throws std::invalid_argument for unsupported objects.
  int from_ex(const GiNaC::ex& e);

  int number(const GiNaC::numeric& v);
  int symbol(const std::string& name);
  int add(std::vector<int> terms);
  int mul(std::vector<int> factors);
  int power(int base, const GiNaC::numeric& exponent);
  int function(const std::string& name, int arg);

  // From now on, the symbol `name` converts to node `id` (a named intermediate standing for its expression).
  void alias(const std::string& name, int id) { aliases_[name] = id; }

  const Node& node(int id) const { return nodes_[static_cast<size_t>(id)]; }
  size_t size() const { return nodes_.size(); }

 private:
  int intern(Node n);
  static bool is_sum_power(const GiNaC::ex& e);  // (sum)^integer
  int sum_power(const GiNaC::ex& e, bool& flip);
  bool leading_negative(int sum) const;  // the first operand of a sorted Add has a negative coefficient
  bool same(const Node& a, const Node& b) const;
  std::uint64_t product_hash(const std::vector<int>& factors) const;
  bool terms_distinct(const std::vector<int>& terms) const;
  bool factors_distinct(const std::vector<int>& factors) const;
  std::vector<Node> nodes_;
  std::unordered_multimap<std::uint64_t, int> by_hash_;
  std::map<std::string, int> aliases_;
  // GiNaC subexpressions already converted in this Dag. GiNaC's hash differs between runs, but the memo is only
  // looked up, never iterated: what it returns is the same node in every run.
  std::unordered_map<GiNaC::ex, int, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> memo_;
  // The structural hash of a number's text (printing a CLN number is slow), for the small rationals that recur.
  std::map<std::pair<long, long>, std::uint64_t> number_hash_;
  std::uint64_t number_hash(const GiNaC::numeric& v);
};

}  // namespace omnigen::emit
