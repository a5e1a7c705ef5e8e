// ordered_text: GiNaC's text with sums and products in a fixed order. Checked against GiNaC itself: the text parses
// back (GiNaC's own parser) to the same expression, and the same expression built from symbols created in another
// order (other serial numbers, hence other hash values and another internal order) prints the same text.
#include <doctest/doctest.h>

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "symbolic/ordered_text.hpp"

using namespace GiNaC;
using omnigen::ordered_text;

namespace {

// The same set of formulas, over the symbols given (in the order a, b, r, phi).
std::vector<ex> formulas(const symbol& a, const symbol& b, const symbol& r, const symbol& phi) {
  return {a - b,
          -2 * a + b,
          numeric(1, 2) * (a + b) * pow(r, -2),
          pow(a + b, 2),
          sqrt(a),
          pow(a, numeric(-1, 2)),
          -a * b,
          cos(phi) * a - 3,
          pow(2 * a, 3),
          pow(a, b),
          numeric(-3, 4) * a * sin(phi),
          a / b,
          2 * pow(a, numeric(3, 2)) - numeric(1, 2),
          (a * r - b * cos(phi)) / (r * r + a),
          pow(a * b, numeric(-1, 3)) + pow(-a + r, -1),
          atan2(a, b) * 7 + numeric(5, 3) * r * r * phi};
}

}  // namespace

TEST_CASE("ordered_text parses back to the same expression") {
  const symbol a("a"), b("b"), r("r"), phi("phi");
  symtab table;
  table["a"] = a, table["b"] = b, table["r"] = r, table["phi"] = phi;
  parser reader(table);
  for (const ex& e : formulas(a, b, r, phi)) {
    const std::string text = ordered_text(e);
    CAPTURE(text);
    CHECK((reader(text) - e).expand().is_zero());
  }
}

TEST_CASE("ordered_text does not depend on the order the symbols were created in") {
  std::vector<std::string> first, second;
  {
    const symbol a("a"), b("b"), r("r"), phi("phi");
    for (const ex& e : formulas(a, b, r, phi)) first.push_back(ordered_text(e));
  }
  {
    const symbol phi("phi"), r("r"), b("b"), a("a");  // reverse creation order: other serials and hashes
    for (const ex& e : formulas(a, b, r, phi)) second.push_back(ordered_text(e));
  }
  REQUIRE(first.size() == second.size());
  for (size_t k = 0; k < first.size(); ++k) CHECK(first[k] == second[k]);
  // And it is GiNaC's notation: sums without spaces, the constant first, rational coefficients in front.
  const symbol x("x"), y("y");
  CHECK(ordered_text(y + x) == "x+y");
  CHECK(ordered_text(x - 3) == "-3+x");
  CHECK(ordered_text(numeric(1, 2) * y * x) == "1/2*x*y");
  CHECK(ordered_text(pow(x + y, -2)) == "(x+y)^(-2)");
  CHECK(ordered_text(sqrt(y)) == "sqrt(y)");
}
