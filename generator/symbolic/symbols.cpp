#include "symbolic/symbols.hpp"

#include <map>
#include <mutex>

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

}  // namespace omnigen
