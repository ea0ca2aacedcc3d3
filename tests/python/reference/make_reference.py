#!/usr/bin/env python3
"""Independent reference solutions for the `tug` and `deploy` presets.

Shares no code with the Rust crate: it reads the preset TOML files with
`tomllib`, derives every mass, stiffness and damping itself and integrates
the lumped-mass thread model (SPEC section 2-3, paper eq. 1-3) with scipy's
DOP853 and explicit handling of the slack/taut switches.

Model (point masses only, valid for these two scenes):
- segment i-j of nominal length l0, diameter D: A = pi D^2 / 4,
  k = E A / l0, m_s = rho A l0, half of m_s lumped on each end; net
  threads: c = 2 xi sqrt(m_s k) or the scene's damping_n_s_m; the tether
  (n segments) is a Kelvin-Voigt rod: damping_n_s_m is the whole tether's,
  so each segment in series has n times it (damping_ratio: of the rod's
  first axial mode, omega_1 = pi sqrt(E/rho)/L, tau = 2 xi/omega_1,
  c = k tau); the segment_ keys are per segment;
- tension T = max(0, k (|R_ij| - l0) + c (V_ij . u)) while taut
  (|R_ij| > l0), 0 while slack; force +T u on i, -T u on j;
- the switch that matters is |R_ij| = l0: T jumps there from 0 to
  max(0, c V_ij . u). The clamp at k x + c x_dot = 0 keeps T continuous (a
  kink only, left to the error control; locating it would chatter, as the
  thread slides along T = 0 while it relaxes);
- the rigid bodies of these scenes move as point masses: in `tug` the
  thrust axis, both tether points and the centres of mass lie on one line
  (no torque); in `deploy` a bullet holds its knot at its centre of mass.

Integration: within one mode (the set of taut segments) the right-hand
side is continuous; the solver object is stepped manually, g is checked at the
end and at interior points of every step through the dense output, the
first switch is located with `brentq`, and the solver restarts there in
the new mode. The number of switches is printed and written to the header.

Run from anywhere: `python3 tests/python/reference/make_reference.py`
(writes `tug_reference.csv` and `deploy_reference.csv` beside this file).
"""

from __future__ import annotations

import math
import pathlib
import sys
import time
import tomllib

import numpy as np
from scipy.integrate import DOP853
from scipy.optimize import brentq

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[2]
PRESETS = ROOT / "src" / "scene" / "presets"

RTOL = 1e-10
ATOL = 1e-12
# interior points of a step at which the switching functions are sampled too
N_PROBE = 4


class PointSystem:
    """Point masses joined by tension-only Kelvin-Voigt segments."""

    def __init__(self, mass_kg, seg_i, seg_j, l0_m, k_n_m, c_n_s_m, f_ext_n):
        self.m = np.asarray(mass_kg, float)
        self.i = np.asarray(seg_i, int)
        self.j = np.asarray(seg_j, int)
        self.l0 = np.asarray(l0_m, float)
        self.k = np.asarray(k_n_m, float)
        self.c = np.asarray(c_n_s_m, float)
        self.f_ext = np.asarray(f_ext_n, float).reshape(-1, 3)
        self.n = len(self.m)
        self.taut = np.zeros(len(self.l0), bool)
        self.evals = 0

    def split(self, y):
        return y[: 3 * self.n].reshape(-1, 3), y[3 * self.n :].reshape(-1, 3)

    def kinematics(self, y):
        r, v = self.split(y)
        rij = r[self.j] - r[self.i]
        vij = v[self.j] - v[self.i]
        d = np.sqrt(np.einsum("ij,ij->i", rij, rij))
        u = rij / d[:, None]
        xdot = np.einsum("ij,ij->i", vij, u)
        return d, u, xdot

    def switching(self, y):
        """g = |R_ij| - l0 per segment: > 0 taut, <= 0 slack."""
        d, _, _ = self.kinematics(y)
        return d - self.l0

    def tension(self, y):
        d, u, xdot = self.kinematics(y)
        t = np.maximum(0.0, self.k * (d - self.l0) + self.c * xdot)
        return np.where(self.taut, t, 0.0), u

    def rhs(self, _t, y):
        self.evals += 1
        _, v = self.split(y)
        t, u = self.tension(y)
        f = self.f_ext.copy()
        ft = u * t[:, None]
        np.add.at(f, self.i, ft)
        np.subtract.at(f, self.j, ft)
        return np.concatenate([v.ravel(), (f / self.m[:, None]).ravel()])


def integrate(sys_, y0, t_grid, record, max_step=np.inf):
    """Integrate with switch handling; `record(y) -> row` at every t_grid point."""
    t0, t_end = float(t_grid[0]), float(t_grid[-1])
    y = np.array(y0, float)
    sys_.taut = sys_.switching(y) > 0.0
    rows = [record(y)]
    next_k = 1
    switches = 0
    t = t0
    while t < t_end:
        solver = DOP853(sys_.rhs, t, y, t_end, rtol=RTOL, atol=ATOL, max_step=max_step)
        restart = False
        while solver.status == "running" and not restart:
            t_old = solver.t
            msg = solver.step()
            if solver.status == "failed":
                raise RuntimeError(f"DOP853 failed at t = {t_old}: {msg}")
            dense = solver.dense_output()
            t_new = solver.t
            # sample g inside the step to catch a double switch
            probes = np.linspace(t_old, t_new, N_PROBE + 2)[1:]
            t_sw, seg_sw = None, None
            t_prev = t_old
            g_prev = sys_.switching(dense(t_old))
            for tp in probes:
                g = sys_.switching(dense(tp))
                wrong = np.where(sys_.taut, g < 0.0, g > 0.0)
                if wrong.any():
                    best = None
                    for s in np.flatnonzero(wrong):
                        fn = lambda tt, s=s: sys_.switching(dense(tt))[s]  # noqa: E731
                        if np.sign(g_prev[s]) != np.sign(g[s]) and g_prev[s] != 0.0:
                            ts = brentq(fn, t_prev, tp, xtol=1e-15, rtol=1e-15)
                        else:
                            # g = 0 at the restart point: a crossing inside, or already past it
                            ta = t_prev + 1e-9 * (tp - t_prev)
                            ga = fn(ta)
                            if (ga < 0.0) if sys_.taut[s] else (ga > 0.0):
                                ts = t_prev
                            else:
                                ts = brentq(fn, ta, tp, xtol=1e-15, rtol=1e-15)
                        if best is None or ts < best:
                            best, seg_sw = ts, s
                    t_sw = best
                    break
                t_prev, g_prev = tp, g
            t_stop = t_new if t_sw is None else t_sw
            while next_k < len(t_grid) and t_grid[next_k] <= t_stop:
                rows.append(record(dense(t_grid[next_k])))
                next_k += 1
            if t_sw is not None:
                t = t_sw
                y = dense(t_sw)
                # other segments on the wrong side are caught at the restart point
                sys_.taut[seg_sw] = not sys_.taut[seg_sw]
                switches += 1
                if switches % 500 == 0:
                    print(f"  t = {t:.6f} s: {switches} switches, {sys_.evals} rhs evals", file=sys.stderr)
                restart = True
            else:
                t, y = t_new, solver.y
    while next_k < len(t_grid):
        rows.append(record(y))
        next_k += 1
    return np.array(rows), switches


def segment_props(material, d_m, l0_m):
    area = math.pi * d_m**2 / 4.0
    k = material["youngs_modulus_pa"] * area / l0_m
    ms = material["density_kg_m3"] * area * l0_m
    if "damping_ratio" in material:
        c = 2.0 * material["damping_ratio"] * math.sqrt(ms * k)
    else:
        c = material.get("damping_n_s_m")
    return k, c, ms


def tether_damping(te, k, ms):
    """Damping coefficient of one of the tether's n segments [N s/m]."""
    n, length = te["segments"], te["length_m"]
    e, rho = te["youngs_modulus_pa"], te["density_kg_m3"]
    if "damping_n_s_m" in te:
        return n * te["damping_n_s_m"]
    if "damping_ratio" in te:
        omega_1 = math.pi * math.sqrt(e / rho) / length
        return k * 2.0 * te["damping_ratio"] / omega_1
    if "segment_damping_ratio" in te:
        return 2.0 * te["segment_damping_ratio"] * math.sqrt(ms * k)
    return te["segment_damping_n_s_m"]


def tug(thrust_n=800.0, t_end=20.0, dt=0.01):
    sc = tomllib.loads((PRESETS / "tug.toml").read_text())
    ch, tg, te = sc["chaser"], sc["target"], sc["tether"]
    assert sc.get("effects", []) == [], "free space expected"
    n = te["segments"]
    l0 = te["length_m"] / n
    k, _, ms = segment_props(te, te["diameter_m"], l0)
    c = tether_damping(te, k, ms)
    # point 0: chaser tether point, 1..n-1 beads, n: target tether point
    m = np.full(n + 1, ms)
    m[0] = ch["mass_kg"] + 0.5 * ms
    m[n] = tg["mass_kg"] + 0.5 * ms
    p_ch = np.array(ch["tether_point_body_m"])
    r_ch = np.array(ch["initial"]["r_m"])
    r_tg = np.array(tg["initial"].get("r_m", [0.0, 0.0, 0.0]))
    axis = np.array(ch["thrust_axis_body"])
    # point-mass assumption: tether points on the thrust line through the CoMs
    assert np.allclose(np.cross(p_ch, axis), 0.0) and np.allclose(tg["tether_point_body_m"], 0.0)
    assert ch["initial"].get("q_frame_to_body", [0, 0, 0, 1]) == [0, 0, 0, 1]
    a = r_ch + p_ch
    b = r_tg
    r0 = np.array([a + (b - a) * s / n for s in range(n + 1)])
    v0 = np.zeros_like(r0)
    f = np.zeros_like(r0)
    f[0] = thrust_n * axis
    sys_ = PointSystem(m, range(n), range(1, n + 1), [l0] * n, [k] * n, [c] * n, f)

    def record(y):
        r, _ = sys_.split(y)
        t, _ = sys_.tension(y)
        dist = np.linalg.norm(r[n] - (r[0] - p_ch))
        return [t[0], dist]

    grid = np.round(np.arange(0.0, t_end + dt / 2, dt), 10)
    started = time.time()
    rows, switches = integrate(sys_, np.concatenate([r0.ravel(), v0.ravel()]), grid, record)
    wall = time.time() - started
    quasi = thrust_n * tg["mass_kg"] / (m.sum())
    header = (
        f"# produced by tests/python/reference/make_reference.py (numpy {np.__version__}, scipy DOP853 "
        f"rtol={RTOL:g} atol={ATOL:g}, slack/taut switches located by brentq)\n"
        f"# scene src/scene/presets/tug.toml, thrust = {thrust_n} N along the chaser thrust axis, "
        f"{n} segments, k = {k:.6f} N/m, c = {c} N s/m, bead mass = {ms:.9f} kg\n"
        f"# quasi-static tension thrust * m_target / m_total = {quasi:.6f} N; {switches} switches; "
        f"{sys_.evals} rhs evaluations\n"
        "t_s,tether_tension_n,rel_distance_m\n"
    )
    out = HERE / "tug_reference.csv"
    with out.open("w") as fh:
        fh.write(header)
        for tt, row in zip(grid, rows):
            fh.write(f"{tt:.2f},{row[0]:.12g},{row[1]:.15g}\n")
    print(f"tug: {switches} switches, {sys_.evals} rhs evals, {wall:.1f} s wall -> {out}")


def plane_axes(a):
    """In-plane axes for shooting axis `a`, same rule as the scene semantics."""
    ab = np.abs(a)
    if ab[0] <= ab[1] and ab[0] <= ab[2]:
        helper = np.array([1.0, 0.0, 0.0])
    elif ab[1] <= ab[2]:
        helper = np.array([0.0, 1.0, 0.0])
    else:
        helper = np.array([0.0, 0.0, 1.0])
    e1 = helper - a * helper.dot(a)
    e1 /= np.linalg.norm(e1)
    return e1, np.cross(a, e1)


def deploy(t_end=0.6, dt=0.01):
    sc = tomllib.loads((PRESETS / "deploy.toml").read_text())
    net, bullets = sc["net"], sc["bullet"]
    assert sc.get("effects", []) == [] and "orbit" not in sc, "free space expected"
    assert net["topology"] == "planar"
    mesh = net["mesh_m"]
    side = int(round(net["size_m"] / mesh)) + 1
    mid = side // 2
    half = (side - 1) / 2.0
    th = net["threads"]

    def diameter(line):
        if line in (0, side - 1):
            return th["perimeter_diameter_m"]
        if line == mid:
            return th["median_diameter_m"]
        return th["other_diameter_m"]

    segs = []  # (i, j, diameter)
    for r in range(side):
        for c in range(side - 1):
            segs.append((r * side + c, r * side + c + 1, diameter(r)))
    for r in range(side - 1):
        for c in range(side):
            segs.append((r * side + c, (r + 1) * side + c, diameter(c)))
    n = side * side
    m = np.zeros(n)
    ks, cs = [], []
    for i, j, d in segs:
        k, c, ms = segment_props(net, d, mesh)
        ks.append(k)
        cs.append(c)
        m[i] += 0.5 * ms
        m[j] += 0.5 * ms
    m += (net["mass_kg"] - m.sum()) / n

    ini = net["initial"]
    axis = np.array(ini["shoot_axis"], float)
    axis /= np.linalg.norm(axis)
    e1, e2 = plane_axes(axis)
    centre = np.array(ini["center_m"], float)
    fold = ini["fold_scale"]
    local = np.array([((k % side) - half) * mesh for k in range(n)]), np.array(
        [((k // side) - half) * mesh for k in range(n)]
    )
    r0 = centre + fold * (local[0][:, None] * e1 + local[1][:, None] * e2)
    v0 = np.tile(np.array(ini.get("velocity_m_s", [0.0, 0.0, 0.0]), float), (n, 1))
    corners = []
    for b in bullets:
        p = b["node"]
        corners.append(p)
        m[p] += b["mass_kg"]  # bullet + knot: one point mass
        out = local[0][p] * e1 + local[1][p] * e2
        out /= np.linalg.norm(out)
        div = math.radians(b["divergence_deg"])
        v0[p] += b["speed_m_s"] * (math.cos(div) * axis + math.sin(div) * out)
    sys_ = PointSystem(m, [s[0] for s in segs], [s[1] for s in segs], [mesh] * len(segs), ks, cs, np.zeros((n, 3)))

    def record(y):
        r, _ = sys_.split(y)
        return np.concatenate([r[p] for p in corners])

    grid = np.round(np.arange(0.0, t_end + dt / 2, dt), 10)
    started = time.time()
    rows, switches = integrate(sys_, np.concatenate([r0.ravel(), v0.ravel()]), grid, record)
    wall = time.time() - started
    header = (
        f"# produced by tests/python/reference/make_reference.py (numpy {np.__version__}, scipy DOP853 "
        f"rtol={RTOL:g} atol={ATOL:g}, slack/taut switches located by brentq)\n"
        f"# scene src/scene/presets/deploy.toml: {n} knots, {len(segs)} threads, total mass {m.sum():.9f} kg; "
        f"bullet k holds knot {corners}; positions relative to the scene origin [m]\n"
        f"# {switches} switches; {sys_.evals} rhs evaluations\n"
    )
    cols = ["t_s"] + [f"bullet{k + 1}_{a}_m" for k in range(len(corners)) for a in "xyz"]
    out = HERE / "deploy_reference.csv"
    with out.open("w") as fh:
        fh.write(header + ",".join(cols) + "\n")
        for tt, row in zip(grid, rows):
            fh.write(f"{tt:.2f}," + ",".join(f"{x:.15g}" for x in row) + "\n")
    print(f"deploy: {switches} switches, {sys_.evals} rhs evals, {wall:.1f} s wall -> {out}")


if __name__ == "__main__":
    which = sys.argv[1:] or ["tug", "deploy"]
    if "tug" in which:
        tug()
    if "deploy" in which:
        deploy()
