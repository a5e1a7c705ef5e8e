#include "symbolic/symbols.hpp"

#include <map>
#include <mutex>

#include "symbolic/kind.hpp"

namespace omnigen {

namespace {
struct Registry {
  std::mutex mutex;
  std::map<std::string, GiNaC::realsymbol> table;  // std::map: references stay valid on insert
};
Registry& registry() {
  static Registry r;
  return r;
}
}  // namespace

const GiNaC::realsymbol& sym(const std::string& name) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  auto it = r.table.find(name);
  if (it == r.table.end()) it = r.table.emplace(name, GiNaC::realsymbol(name)).first;
  return it->second;
}

void collect_symbol_names(const GiNaC::ex& e, std::set<std::string>& out) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (kind_of(*it) == Kind::Symbol) out.insert(GiNaC::ex_to<GiNaC::symbol>(*it).get_name());  // is_a: a dynamic_cast
}

std::set<std::string> symbol_names(const GiNaC::ex& e) {
  std::set<std::string> names;
  collect_symbol_names(e, names);
  return names;
}

}  // namespace omnigen
