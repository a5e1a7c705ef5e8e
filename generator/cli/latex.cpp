#include "cli/latex.hpp"

#include <cctype>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli/show.hpp"

namespace omnigen {

using GiNaC::ex;

namespace {

const std::set<std::string> kGreek = {"alpha", "beta",  "gamma", "delta", "epsilon", "zeta", "eta",   "theta",
                                      "iota",  "kappa", "lambda", "mu",   "nu",      "xi",   "pi",    "rho",
                                      "sigma", "tau",   "upsilon", "phi", "chi",     "psi",  "omega", "Gamma",
                                      "Delta", "Theta", "Lambda", "Xi",   "Pi",      "Sigma", "Phi",  "Psi", "Omega"};

// Text for LaTeX's text mode (names and paths from the spec): special characters escaped.
std::string text(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '_': case '%': case '$': case '&': case '#': case '{': case '}': out += std::string("\\") + ch; break;
      case '\\': out += "\\textbackslash{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '~': out += "\\textasciitilde{}"; break;
      default: out += ch;
    }
  }
  return out;
}

// Letters and digits only inside \mathrm; anything else becomes an escaped underscore or is dropped.
std::string roman(const std::string& s) {
  std::string out;
  for (char ch : s) {
    if (std::isalnum(static_cast<unsigned char>(ch))) out += ch;
    else if (ch == '_') out += "\\_";
  }
  return out;
}

std::string letters_tex(const std::string& l) {
  if (kGreek.count(l)) return l == "phi" ? "\\varphi" : "\\" + l;
  if (l.size() == 1) return l;
  return "\\mathit{" + roman(l) + "}";
}

// Every symbol of e replaced by one that prints its TeX name.
ex texed(const ex& e) {
  GiNaC::exmap m;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) {
      const std::string n = GiNaC::ex_to<GiNaC::symbol>(*it).get_name();
      m[*it] = GiNaC::symbol(n, tex_name(n));
    }
  return e.subs(m);
}

std::string math(const ex& e) {
  std::ostringstream s;
  s << GiNaC::latex << texed(tidy(e));
  return s.str();
}

void header(std::ostream& out, const Spec& spec, const std::string& what) {
  out << "\\documentclass{article}\n\\usepackage[margin=2cm]{geometry}\n\\usepackage{amsmath}\n\\allowdisplaybreaks\n"
      << "\\begin{document}\n\\section*{" << text(spec.name) << ": " << what << "}\n"
      << "Derived by omnigen from \\texttt{" << text(spec.file) << "}.\n\n";
}

// One align* of the non-zero entries NAME_{ij} = ... of M (indices from 1; a column vector gets one index).
void matrix_entries(std::ostream& out, const std::string& name, const GiNaC::matrix& M) {
  std::vector<std::string> lines;
  for (unsigned i = 0; i < M.rows(); ++i)
    for (unsigned j = 0; j < M.cols(); ++j) {
      const ex e = tidy(M(i, j));
      if (e.is_zero()) continue;
      const std::string idx = M.cols() == 1 ? std::to_string(i + 1) : std::to_string(i + 1) + (M.rows() > 9 || M.cols() > 9 ? "," : "") + std::to_string(j + 1);
      lines.push_back(name + "_{" + idx + "} &= " + math(e));
    }
  if (lines.empty()) {
    out << "All entries of $" << name << "$ vanish.\n\n";
    return;
  }
  out << "\\begin{align*}\n";
  for (size_t k = 0; k < lines.size(); ++k) out << "  " << lines[k] << (k + 1 < lines.size() ? " \\\\\n" : "\n");
  out << "\\end{align*}\n";
}

}  // namespace

std::string tex_name(const std::string& name) {
  if (name.rfind("rate_", 0) == 0) return "\\dot\\psi_{\\mathrm{" + roman(name.substr(5)) + "}}";
  if (name.rfind("tau_", 0) == 0) return "\\tau_{\\mathrm{" + roman(name.substr(4)) + "}}";
  if (name.rfind("angle_", 0) == 0) return "\\psi_{\\mathrm{" + roman(name.substr(6)) + "}}";
  size_t k = 0;
  while (k < name.size() && std::isalpha(static_cast<unsigned char>(name[k]))) ++k;
  const std::string base = letters_tex(name.substr(0, k));
  std::string rest = name.substr(k);
  if (!rest.empty() && rest[0] == '_') rest = rest.substr(1);
  if (rest.empty()) return base;
  return base + "_{" + (std::isdigit(static_cast<unsigned char>(rest[0])) && rest.find('_') == std::string::npos ? rest : "\\mathrm{" + roman(rest) + "}") + "}";
}

void latex_plane(std::ostream& out, const Spec& spec, const PlaneEquations& eq) {
  header(out, spec, "vehicle on a plane");
  out << "Quasi-velocity equations (Borisov, Kilin, Mamaev 2015, Eq.~2.3) in the body velocities "
         "$z = (v_1, v_2, \\omega)$ with the axle torques $\\tau$:\n"
         "\\begin{equation*}\n  S\\,\\dot z = X_0(z) + G\\,\\tau, \\qquad \\dot\\psi = B\\,z, \\qquad "
         "\\lambda = L\\,\\dot z - \\tau,\n\\end{equation*}\n"
         "with the kinematics\n\\begin{align*}\n  \\dot x &= " << math(eq.kinematics[0]) << " \\\\\n  \\dot y &= "
      << math(eq.kinematics[1]) << " \\\\\n  \\dot\\varphi &= " << math(eq.kinematics[2]) << "\n\\end{align*}\n";
  out << "\\subsection*{Reduced mass matrix $S$}\n";
  matrix_entries(out, "S", eq.qv.S);
  out << "\\subsection*{Drift $X_0(z)$}\n";
  matrix_entries(out, "X_0", eq.qv.X0);
  out << "\\subsection*{Input matrix $G$ (columns: the wheels in spec order)}\n";
  matrix_entries(out, "G", eq.qv.G);
  out << "\\subsection*{Wheel rates $\\dot\\psi = B z$}\n";
  matrix_entries(out, "B", eq.qv.B);
  out << "\\subsection*{Reactions (Borisov Eq.~2.2) $\\lambda = L \\dot z - \\tau$}\n";
  matrix_entries(out, "L", eq.qv.L);
  out << "\\subsection*{Energy}\n\\begin{equation*}\n  T = " << math(eq.qv.energy) << "\n\\end{equation*}\n";
  out << "\\end{document}\n";
}

void latex_sphere(std::ostream& out, const Spec& spec, const SphereEquations& eq) {
  header(out, spec, std::string("vehicle ") + (eq.vehicle.inside ? "inside" : "outside") + " a sphere");
  out << "Borisov, Kilin, Mamaev 2015, Eq.~5.2, in the angular velocity $\\boldsymbol{\\omega}$ of the vehicle about the "
         "sphere's centre and the upward vertical $\\boldsymbol{\\gamma}$ (body axes):\n"
         "\\begin{equation*}\n  \\widehat{\\mathbf{I}}\\,\\dot{\\boldsymbol{\\omega}} + \\boldsymbol{\\omega} \\times "
         "\\widehat{\\mathbf{J}}\\,\\boldsymbol{\\omega} = G\\,\\tau - m g\\, \\mathbf{r}_0 \\times \\boldsymbol{\\gamma}, \\qquad "
         "\\dot{\\boldsymbol{\\gamma}} = \\boldsymbol{\\gamma} \\times \\boldsymbol{\\omega}, \\qquad \\dot\\psi = B\\,\\boldsymbol{\\omega}, "
         "\\qquad \\lambda = L\\,\\dot{\\boldsymbol{\\omega}} - \\tau.\n\\end{equation*}\n";
  out << "\\subsection*{$\\widehat{\\mathbf{I}}$ (the reduced inertia)}\n";
  matrix_entries(out, "\\widehat{I}", eq.qv.S);
  out << "\\subsection*{$\\widehat{\\mathbf{J}}$ (momentum $\\partial T / \\partial \\boldsymbol{\\omega} = \\widehat{\\mathbf{J}} \\boldsymbol{\\omega}$)}\n";
  matrix_entries(out, "\\widehat{J}", eq.qv.P);
  out << "\\subsection*{Input matrix $G = -(\\boldsymbol{\\rho}_i / (s_i h_i))$}\n";
  matrix_entries(out, "G", eq.qv.G);
  out << "\\subsection*{Wheel rates $\\dot\\psi = B \\boldsymbol{\\omega}$}\n";
  matrix_entries(out, "B", eq.qv.B);
  out << "\\subsection*{Reactions $\\lambda = L \\dot{\\boldsymbol{\\omega}} - \\tau$}\n";
  matrix_entries(out, "L", eq.qv.L);
  out << "\\subsection*{Integrals}\n\\begin{equation*}\n  F_0 = \\boldsymbol{\\gamma}^2 = 1, \\qquad E = \\tfrac12 "
         "(\\widehat{\\mathbf{I}} \\boldsymbol{\\omega}, \\boldsymbol{\\omega}) = "
      << math(eq.qv.energy) << "\n\\end{equation*}\n";
  out << "\\end{document}\n";
}

}  // namespace omnigen
