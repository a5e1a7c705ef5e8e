#!/usr/bin/python3
"""Simulation benchmark, scipy side (driven by tests/bench/run_sim).

The same 10 s zeidis2019 run as sim_driver.cpp (Zeidis Fig. 4: torques (102), from rest), driven by
scipy.integrate.solve_ivp (RK45 = Dormand-Prince 5(4), the method of our DOPRI5, and DOP853) at
rtol = atol = 1e-10 with t_eval every 1 ms, on the SymPy peer's lambdified right-hand side
(tests/bench/peers/sympy/kane_model.py: KanesMethod, 4 wheels, lambdify(cse=True)); then steps per second of a
plain Python RK4 loop on the same function.

zeidis2019 in the peer's parameters (kane_model.py): m0, I0 (about the centre of mass), cx = cy = 0; per wheel
the centre r_i, drive direction t_i = (1, 0), roller axis a_i = (cos gamma_i, sin gamma_i), radius, mass, axial and
diametral inertia. The peer has our state order (x, y, phi, v1, v2, omega) and torque sign.
Prints "key value" lines.

    sim_scipy.py [repetitions]
"""
import math
import os
import sys
import time

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

reps = int(sys.argv[1]) if len(sys.argv) > 1 else 3
sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), 'peers', 'sympy'))
import kane_model  # noqa: E402

t0 = time.perf_counter()
model = kane_model.derive(4)
f = sp.lambdify([model['state'], model['inputs'], model['params']], list(model['rhs']), 'numpy', cse=True)
print('sympy_derive_lambdify_s %.3f' % (time.perf_counter() - t0))

# zeidis2019 (Eq. 101): wheels fl, fr, rl, rr at (+-rho, +-l), drive +x, roller angles -45, +45, +45, -45 deg.
m0, J0, m1, J1, J2, R, rho, l = 3.1, 0.032, 0.35, 6.25e-4, 3.13e-4, 0.05, 0.15, 0.15
P = [m0, J0, 0.0, 0.0]
for (x, y, gamma) in [(rho, l, -45), (rho, -l, 45), (-rho, l, 45), (-rho, -l, -45)]:
    g = math.radians(gamma)
    P += [x, y, 1.0, 0.0, math.cos(g), math.sin(g), R, m1, J1, J2]
tau = [0.05, 0.25, -0.05, 0.2]  # Eq. (102)


def fun(t, s):
    return f(s, tau, P)


print('sympy_rhs_at_rest ' + ' '.join('%.17g' % v for v in fun(0, [0.0] * 6)))
t_eval = np.arange(10001) * 1e-3
for method in ('RK45', 'DOP853'):
    walls = []
    for r in range(reps):
        t0 = time.perf_counter()
        sol = solve_ivp(fun, (0.0, 10.0), [0.0] * 6, method=method, t_eval=t_eval, rtol=1e-10, atol=1e-10)
        walls.append(time.perf_counter() - t0)
    if not sol.success:
        sys.exit('solve_ivp %s failed: %s' % (method, sol.message))
    walls.sort()
    # Accepted steps are not reported by solve_ivp; nfev is.
    print('scipy_%s_wall_min_s %.6g' % (method, walls[0]))
    print('scipy_%s_wall_median_s %.6g' % (method, walls[len(walls) // 2]))
    print('scipy_%s_nfev %d' % (method, sol.nfev))
    print('scipy_%s_outputs %d' % (method, sol.t.size))
    x, y, phi, v1, v2, om = sol.y[:, -1]
    print('scipy_%s_final %.17g %.17g %.17g %.17g %.17g %.17g' % (method, x, y, phi, v1, v2, om))

# Plain Python RK4 on the lambdified rhs (numpy arrays), h = 1e-5.
steps = 20000
h = 1e-5
s = np.zeros(6)
t0 = time.perf_counter()
for k in range(steps):
    k1 = np.asarray(fun(0, s))
    k2 = np.asarray(fun(0, s + h / 2 * k1))
    k3 = np.asarray(fun(0, s + h / 2 * k2))
    k4 = np.asarray(fun(0, s + h * k3))
    s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
print('python_rk4_steps_per_s %.6g' % (steps / (time.perf_counter() - t0)))
