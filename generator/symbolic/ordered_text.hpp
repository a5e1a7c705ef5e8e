// GiNaC's default text of an expression, with the terms of every sum and the factors of every product in one fixed
// order (sorted by their own text). GiNaC orders them by hash values that depend on where the library was loaded,
// so plain `std::cout << e` can print x+y in one run and y+x in the next; omnigen show and check print through this
// instead, so that the same spec gives the same text. (The headers never depended on it: emit/ has its own order.)
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace omnigen {

std::string ordered_text(const GiNaC::ex& e);

}  // namespace omnigen
