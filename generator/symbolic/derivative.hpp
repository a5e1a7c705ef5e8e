// d e / d s, equal to GiNaC's e.diff(s) up to GiNaC's canonical form, without its cost on our expressions:
// GiNaC differentiates every factor of a product, and for a function (sin, cos) it throws and catches an exception
// each time (function::derivative tries an explicit derivative first), also for sin(Pi/32) or sin(of a symbol
// other than s); in the 64-wheel ring's jac_p and regressor that was ~10 % of the time. Here a part that does not
// contain s is 0 without a walk through it, and sin and cos are differentiated by the chain rule directly.
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace omnigen {

GiNaC::ex derivative(const GiNaC::ex& e, const GiNaC::symbol& s);

// The partials of e by each of `wrt` in one walk of e: { d e / d wrt[0], d e / d wrt[1], ... }, each the same
// expression derivative(e, wrt[k]) builds; the symbols must be distinct. One walk instead of one per symbol: the 64-wheel ring's jac_p took the
// partials of each right-hand-side row by a few hundred quantities, each a walk of the whole row.
std::vector<GiNaC::ex> gradient(const GiNaC::ex& e, const std::vector<GiNaC::symbol>& wrt);

}  // namespace omnigen
