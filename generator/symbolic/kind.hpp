// The exact class of a GiNaC expression in one virtual call: GiNaC::is_a<T> is a dynamic_cast, and a walk over a
// large expression that asks is_a five times per node spent a tenth of its time in __dynamic_cast. A realsymbol or
// possymbol is a Symbol (they share symbol's class info); classes not listed are Other.
#pragma once

#include <ginac/ginac.h>

namespace omnigen {

enum class Kind { Numeric, Symbol, Constant, Add, Mul, Power, Function, Other };

inline Kind kind_of(const GiNaC::ex& e) {
  const GiNaC::registered_class_info* c = &GiNaC::ex_to<GiNaC::basic>(e).get_class_info();
  if (c == &GiNaC::numeric::get_class_info_static()) return Kind::Numeric;
  if (c == &GiNaC::symbol::get_class_info_static()) return Kind::Symbol;
  if (c == &GiNaC::mul::get_class_info_static()) return Kind::Mul;
  if (c == &GiNaC::add::get_class_info_static()) return Kind::Add;
  if (c == &GiNaC::power::get_class_info_static()) return Kind::Power;
  if (c == &GiNaC::function::get_class_info_static()) return Kind::Function;
  if (c == &GiNaC::constant::get_class_info_static()) return Kind::Constant;
  return Kind::Other;
}

}  // namespace omnigen
