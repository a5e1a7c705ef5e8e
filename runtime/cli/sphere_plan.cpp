#include "sphere_plan.hpp"

#include <iostream>
#include <string>

#include "omnigen/contact.hpp"
#include "omnigen/sphere_motion.hpp"
#include "output.hpp"

namespace omnisim {

using omnigen::AnyModel;

int plan_on_sphere(const Options& o, const AnyModel& m, const std::vector<double>& c, double t_end, double dt) {
  if (o.at("--trajectory") != "turn")
    throw UserError("--trajectory: a sphere model plans a turn about a body axis, --trajectory turn (--set psi0, e1, e2, e3, "
                   "gamma1, gamma2, gamma3); got '" + o.at("--trajectory") + "'");
  if (o.count("--track")) throw UserError("--track: closed-loop tracking is for plane models; on a sphere plan gives the open-loop inputs");
  if (o.count("--weights")) throw UserError("--weights: not for a sphere model (its inputs are the minimum-norm axle torques)");
  if (o.count("--max-utilisation"))
    throw UserError("--max-utilisation: time scaling is for plane models (docs/contact.md); on a sphere plan reports the "
                   "turn's contact forces, loads and utilisation as timed");
  // Turn by psi0 (default one revolution) about body axis e (default 3), starting with the vertical gamma0.
  const std::vector<std::string> names = {"psi0", "e1", "e2", "e3", "gamma1", "gamma2", "gamma3"};
  std::vector<double> v = {2 * 3.14159265358979323846, 0, 0, 1, 0, 0, 1};
  if (o.count("--set")) assign(o.at("--set"), names, v, "--set");
  if (v[1] == 0 && v[2] == 0 && v[3] == 0) throw UserError("--set e1, e2, e3: the axis of the turn must be non-zero");
  if (v[4] == 0 && v[5] == 0 && v[6] == 0) throw UserError("--set gamma1, gamma2, gamma3: the initial vertical must be non-zero");
  if (!m.inverse_dynamics)
    throw UserError("--model " + m.name + ": its layout is not controllable (derived with --allow-uncontrollable), so its "
                    "header has no inverse_dynamics: no inputs realise an arbitrary turn");
  const auto turn = omnigen::sphere_turn({v[1], v[2], v[3]}, v[0], {v[4], v[5], v[6]});
  const int qi = omnigen::quaternion_index(m);

  std::vector<std::string> columns = {"t", "omega1", "omega2", "omega3", "gamma1", "gamma2", "gamma3", "omega1dot", "omega2dot", "omega3dot"};
  columns.insert(columns.end(), m.input_names.begin(), m.input_names.end());
  for (const auto& w : m.wheel_names) columns.push_back("lambda_" + w);
  const std::vector<std::string> sc = omnigen::sphere_columns(m);
  if (qi >= 0) columns.insert(columns.end(), {"q0", "q1", "q2", "q3"});  // not states of this CSV
  columns.insert(columns.end(), sc.begin(), sc.end());
  // The contact forces, loads and utilisation along the turn (docs/contact.md), last.
  const bool contact = omnigen::has_contact(m);
  omnigen::ContactSummary summary;
  if (contact) {
    const std::vector<std::string> cc = omnigen::contact_columns(m);
    columns.insert(columns.end(), cc.begin(), cc.end());
  }
  CsvOutput sink(o, m.name + ": turn about a body axis");
  sink.header(columns);
  std::ostream& csv = sink.out();
  std::vector<double> x(static_cast<size_t>(m.nx), 0.0), u(static_cast<size_t>(m.nu)), lam(static_cast<size_t>(m.nw));
  for (double t : output_times(t_end, dt)) {
    const omnigen::SphereSample s = turn(t);
    for (int k = 0; k < 3; ++k) x[static_cast<size_t>(k)] = s.omega[k], x[static_cast<size_t>(3 + k)] = s.gamma[k];
    if (qi >= 0) std::copy(s.q.begin(), s.q.end(), x.begin() + qi);
    m.inverse_dynamics(x.data(), s.omegadot, c.data(), u.data());
    m.reactions(x.data(), u.data(), c.data(), lam.data());
    csv << fmt(t);
    for (double a : s.omega) csv << "," << fmt(a);
    for (double a : s.gamma) csv << "," << fmt(a);
    for (double a : s.omegadot) csv << "," << fmt(a);
    for (double a : u) csv << "," << fmt(a);
    for (double a : lam) csv << "," << fmt(a);
    for (double a : s.q) csv << "," << fmt(a);
    for (double a : omnigen::contact_points(m, c, s.q.data())) csv << "," << fmt(a);
    if (contact) {
      const omnigen::ContactSample cs = omnigen::contact_at(m, c, x.data(), u.data());
      summary.add(t, cs);
      for (double a : omnigen::contact_values(m, cs)) csv << "," << fmt(a);
    }
    csv << "\n";
  }
  sink.finish();
  if (contact) std::cerr << omnigen::contact_summary_line(m, summary) << "\n";
  return 0;
}

}  // namespace omnisim
