#!/usr/bin/env python3
# Writes tests/data/sphere_random{3,4}.yaml (run from tests/data). Random sphere layouts for the determinism test: every number a parameter (positions, axles as vectors of
# parameters whose values satisfy the geometry; roller angles; inertias; masses; R, h, g).
import random, math
def f(x): return repr(round(x, 15))
def sphere(name, n, side, seed):
    rnd = random.Random(seed)
    P = []
    def p(k, v): P.append((k, v)); return k
    R = rnd.uniform(0.3, 1.0); h = rnd.uniform(0.05, 0.12)
    R = round(R, 4); h = round(h, 4)
    p('R', R); p('h', h)
    Rw = R - h if side == 'inside' else R + h
    for k in ['I11', 'I22', 'I33']: p(k, round(rnd.uniform(0.05, 0.1), 5))
    for k in ['I12', 'I13', 'I23']: p(k, round(rnd.uniform(-0.005, 0.005), 6))
    p('m', round(rnd.uniform(1, 5), 4)); p('cx', round(rnd.uniform(-0.03, 0.03), 5)); p('cy', round(rnd.uniform(-0.03, 0.03), 5))
    p('cz', round(rnd.uniform(-0.05, 0.05), 5)); p('g', 9.81)
    ws = []
    for i in range(n):
        lon = math.radians(360 * i / n + rnd.uniform(-20, 20))
        lat = math.radians(rnd.uniform(-50, -20) if side == 'inside' else rnd.uniform(20, 50))
        psi = math.radians(rnd.uniform(-30, 30))
        r = [Rw * math.cos(lat) * math.cos(lon), Rw * math.cos(lat) * math.sin(lon), Rw * math.sin(lat)]
        elon = [-math.sin(lon), math.cos(lon), 0]; elat = [-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon), math.cos(lat)]
        ax = [math.cos(psi) * a + math.sin(psi) * b for a, b in zip(elon, elat)]
        for k, v in zip('xyz', r): p(f'{k}{i}', f(v))
        for k, v in zip('xyz', ax): p(f'a{k}{i}', f(v))
        p(f'gam{i}', f"{round(rnd.uniform(-45, 45), 4)}deg")
        p(f'mw{i}', round(rnd.uniform(0.1, 0.5), 4)); p(f'Ia{i}', round(rnd.uniform(5e-4, 2e-3), 7)); p(f'Id{i}', round(rnd.uniform(2e-4, 1e-3), 7))
        ws.append(f"  - {{name: w{i}, position: [x{i}, y{i}, z{i}], axle: [ax{i}, ay{i}, az{i}], roller_angle: gam{i}, radius: h, "
                  f"mass: mw{i}, inertia_axial: Ia{i}, inertia_diametral: Id{i}}}")
    out = [f"# Random layout on a sphere ({side}), {n} wheels, for the determinism test (fixed seed {seed}). Every number",
           "# is a parameter; positions and axles are parameter vectors whose values satisfy the geometry.",
           f"name: {name}", f"surface: {{sphere: {{radius: R, side: {side}, gravity: g}}}}", "parameters:"]
    out += [f"  {k}: {v}" for k, v in P]
    out += ["platform: {mass: m, inertia: [[I11, I12, I13], [I12, I22, I23], [I13, I23, I33]], com: [cx, cy, cz]}", "wheels:"] + ws
    return "\n".join(out) + "\n"
for name, n, side, seed in [('sphere_random3', 3, 'inside', 3), ('sphere_random4', 4, 'outside', 4)]:
    open(name + '.yaml', 'w').write(sphere(name, n, side, seed))
