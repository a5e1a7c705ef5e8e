"""The benchmark's SymPy peer: the planar omniwheel / Mecanum vehicle with N wheels, derived with
sympy.physics.mechanics.KanesMethod, every geometric and inertial quantity a free symbol.

This is the baseline omnigen is measured against (tests/bench/run, run_sim). It is written for this repository
and derives the equations on its own (Kane's method), independently of omnigen (GiNaC, quasi-velocities with
multipliers): the benchmark's cross-check compares the two on random inputs.

Conventions (chosen to be omnigen's, so that no state reordering or sign flip is needed when comparing):
  state   (x, y, phi, v1, v2, omega): position of the reference point O in the world, heading, velocity of O in
          the body frame, yaw rate;
  input   tau_1..tau_N: axle torque on wheel i about its axle n_i = J t_i (J = rotation by +90 deg), the
          reaction -tau_i acting on the platform;
  params  m0, I0 (yaw inertia about the platform's own centre of mass), cx, cy (that centre in the body frame),
          then per wheel rx, ry (centre), tx, ty (drive direction t_i, unit), ax, ay (roller axis a_i, unit),
          h (radius), m (mass), Ia (axial inertia), Id (diametral inertia): 4 + 10 N values.
Rolling: the contact point Q_i = C_i - h_i e_z has no velocity along the roller axis, v_Q . a_i = 0; with
v_Q = v_C - h_i psi_i' t_i that fixes the wheel rate psi_i' = (v_C . a_i) / (h_i (t_i . a_i)). The constraint is
embedded (Kane and Levinson's way for nonholonomic systems): the generalized speeds are the three independent
ones (v1, v2, omega), each wheel's spin is written in terms of them, so KanesMethod gives the 3 x 3 system
M zdot = F directly, with M a function of the parameters only. The wheel angles psi_i are coordinates
(psi_i' = that rate) on which nothing depends.
"""
import time

import sympy as sp
from sympy.physics.mechanics import KanesMethod, Point, ReferenceFrame, RigidBody, dynamicsymbols, inertia

WHEEL_FIELDS = ('rx', 'ry', 'tx', 'ty', 'ax', 'ay', 'h', 'm', 'Ia', 'Id')


def derive(n):
    """Returns dict(state, inputs, params: lists of Symbols; rhs: 6 x 1, jac: 6 x 6 = d rhs / d state;
    seconds, cpu_seconds: wall and process CPU time of each stage)."""
    seconds, cpu_seconds = {}, {}
    clock = (time.perf_counter(), time.process_time())

    def stage(name):
        nonlocal clock
        now = (time.perf_counter(), time.process_time())
        seconds[name], cpu_seconds[name] = now[0] - clock[0], now[1] - clock[1]
        clock = now

    x, y, phi = dynamicsymbols('x y phi')
    v1, v2, omega = dynamicsymbols('v1 v2 omega')
    psi = dynamicsymbols('psi1:%d' % (n + 1))
    tau = sp.symbols('tau1:%d' % (n + 1))
    m0, I0, cx, cy = sp.symbols('m0 I0 cx cy')
    wheel = [dict(zip(WHEEL_FIELDS, sp.symbols(' '.join('%s%d' % (f, i + 1) for f in WHEEL_FIELDS))))
             for i in range(n)]

    world = ReferenceFrame('N')
    body = world.orientnew('B', 'Axis', [phi, world.z])
    body.set_ang_vel(world, omega * body.z)
    origin = Point('origin')
    origin.set_vel(world, 0)
    O = origin.locatenew('O', x * world.x + y * world.y)
    O.set_vel(world, v1 * body.x + v2 * body.y)
    G = O.locatenew('G', cx * body.x + cy * body.y)
    G.v2pt_theory(O, world, body)
    bodies = [RigidBody('platform', G, body, m0, (inertia(body, 0, 0, I0), G))]
    loads = []
    kinematics = [x.diff() - (v1 * sp.cos(phi) - v2 * sp.sin(phi)),
                  y.diff() - (v1 * sp.sin(phi) + v2 * sp.cos(phi)),
                  phi.diff() - omega]
    for i, w in enumerate(wheel):
        t = w['tx'] * body.x + w['ty'] * body.y
        a = w['ax'] * body.x + w['ay'] * body.y
        # Axle frame, fixed in the body: X = the axle n = J t, Y = -t, Z = e_z (right-handed: n x (-t) = e_z).
        # orientnew('DCM') takes the new frame's axes as the columns (body components).
        axle = body.orientnew('A%d' % (i + 1), 'DCM', sp.Matrix([[-w['ty'], -w['tx'], 0],
                                                                    [w['tx'], -w['ty'], 0],
                                                                    [0, 0, 1]]))
        spin = axle.orientnew('W%d' % (i + 1), 'Axis', [psi[i], axle.x])
        C = O.locatenew('C%d' % (i + 1), w['rx'] * body.x + w['ry'] * body.y)
        C.v2pt_theory(O, world, body)
        rate = (C.vel(world) & a) / (w['h'] * (t & a))  # the rolling constraint, solved for psi_i'
        kinematics.append(psi[i].diff() - rate)
        bodies.append(RigidBody('wheel%d' % (i + 1), C, spin, w['m'],
                                (inertia(axle, w['Ia'], w['Id'], w['Id']), C)))
        loads += [(spin, tau[i] * axle.x), (body, -tau[i] * axle.x)]
    stage('setup')

    kane = KanesMethod(world, q_ind=[x, y, phi] + list(psi), u_ind=[v1, v2, omega], kd_eqs=kinematics)
    kane.kanes_equations(bodies, loads)
    stage('kanes_equations')

    plain = dict(zip([x, y, phi, v1, v2, omega], sp.symbols('x y phi v1 v2 omega')))
    mass = kane.mass_matrix.xreplace(plain)
    forcing = kane.forcing.xreplace(plain)
    left = set().union(*(e.atoms(sp.Function, sp.Derivative) for e in list(mass) + list(forcing)))
    left = {f for f in left if f.has(dynamicsymbols._t)}
    if left:
        raise RuntimeError('time functions left in the equations: %s' % sorted(map(str, left)))
    zdot = mass.LUsolve(forcing)  # symbolic 3 x 3 solve, not expanded (cse shares its subtrees)
    qdot = kane.kindiffdict()
    state = [plain[s] for s in (x, y, phi, v1, v2, omega)]
    rhs = sp.Matrix([qdot[s.diff()].xreplace(plain) for s in (x, y, phi)] + list(zdot))
    stage('solve')

    jac = rhs.jacobian(state)
    stage('jacobian')
    params = [m0, I0, cx, cy] + [w[f] for w in wheel for f in WHEEL_FIELDS]
    return dict(n=n, state=state, inputs=list(tau), params=params, rhs=rhs, jac=jac, seconds=seconds,
                cpu_seconds=cpu_seconds)


def ring_params(n):
    """The numbers of `omnigen ring --wheels N` in this peer's parameter order: wheels evenly spaced on a ring of
    radius 0.3 m, drive directions tangent, rollers alternating +45 / -45 deg, h = 0.05 m, m = 0.6 kg,
    Ia = m h^2 / 2, Id = m h^2 / 4; platform 12 kg, centre of mass (0.02, -0.015), 0.8925 kg m^2 about it."""
    import math
    p = [12.0, 0.8925, 0.02, -0.015]
    for i in range(n):
        beta = 2 * math.pi * i / n
        drive = beta + math.pi / 2
        gamma = math.radians(45.0 if i % 2 == 0 else -45.0)
        t = (math.cos(drive), math.sin(drive))
        Jt = (-t[1], t[0])
        a = [math.cos(gamma) * t[k] + math.sin(gamma) * Jt[k] for k in range(2)]
        p += [0.3 * math.cos(beta), 0.3 * math.sin(beta), t[0], t[1], a[0], a[1],
              0.05, 0.6, 0.6 * 0.05 ** 2 / 2, 0.6 * 0.05 ** 2 / 4]
    return p
