#!/usr/bin/env python3
"""Planar versus conical nets (paper section 4.2), on the IOD cube and on
Envisat, nominal and with one bullet that does not fire, through the FMU.

What the paper says (Benvenuto, Lavagna & Salvi 2016, section 4.2, Figs.
15-16): "while the planar net mainly relies on impact and wrapping,
three-dimensional nets, such as the conical one, envelope the target not
necessarily impacting with it", so the conical capture is "safer and more
reliable" but needs a bigger net (the target must be enveloped before
impact) and a closing mechanism; and conical nets "can be deployed by a
number of bullets greater than 4, which may be safer and more reliable in
case of bullets' shooting failures". It shows pictures, no numbers; this
example puts numbers on both claims.

Cases (8): {IOD, Envisat} x {planar, conical} x {nominal, one bullet fails}.
- IOD planar: the `iod` preset (Table 1: 2 x 2 m, 0.2 m mesh, 0.14 kg, 4
  corner bullets of 0.07 kg at 2 m/s, 30 deg divergence; the 0.5 m, 83 kg
  cube tumbling at [1, -5, 1] deg/s, 2.5 m away).
- IOD conical (assumption, by `scene.set` on `iod`): 2 m mouth, 0.2 m along
  the meridians, 8 rings x 32 meridians and an apex (257 knots, 1.6 m
  slant, 1.25 m deep: more than twice the cube), the same 0.14 kg of net
  and 0.28 kg of bullets (8 x 0.035 kg on meridians 0, 4, ..., 28, at 2
  m/s, 30 deg); the meridians 0.5 mm thick (the 2 mm of the planar medians
  on all 32 meridians would weigh more than the net's 0.14 kg), the mouth
  2 mm as the planar perimeter.
- Envisat planar: the `envisat` preset (section 3.2: 55 x 55 m, 1 m mesh,
  4 bullets of 1 kg at 5 m/s, 8.3 kg in all; 8,000 kg body + boom + solar
  array tumbling at 5 deg/s, 75 m away); Envisat conical: `envisat_conical`
  (40 m mouth, 30 rings x 128 meridians, 8 bullets of 0.5 kg at 5 m/s, the
  same 8.3 kg). Thread contact (`contact.threads`) on in both.
- One bullet fails: `bullet[0].speed_m_s = 0`, the bullet stays with the
  folded net and is dragged out by it, 1 of 4 (planar) or 1 of 8 (conical).
  Assumption: its winch still works and is commanded as the others.

The host law (examples/campaign_lib/law.py `CaptureHost`, one communication
step of 0.05 s): shoot at t = 0; when `contact.impact` latches wait
`close_delay_s`; reel every winch (4 planar, 8 conical, one per bullet,
each span from a bullet's knot to the next bullet's) at `winch_m_s` while
`net.closing_tension_max` is below `stall_n`, to `reel_m` per span; then
`thrust` for `tow_s`. On one target both nets close each span by the same
fraction in the same time, so their rings shorten at the same relative
rate:
- IOD (paper, Table 1 / section 4.2): delay 0.8 s; each span closed by
  CLOSE_FRACTION = 80% (the paper's 1.6 m of the 2 m span) in 4 s (planar
  0.4 m/s to 1.6 m; conical 0.157 m/s to 0.628 m of each 0.785 m span),
  stall 2 N, 15 N; the tow is shortened to IOD_TOW_S = 30 s (the paper 400 s).
- Envisat (assumptions; the paper gives no law for it): delay 2 s after the
  first contact (the net arrives at about 1-2 m/s and the body is 4 m deep:
  the time for the net to fold around it); each span closed by
  ENVISAT_CLOSE_FRACTION = 50% (not the IOD's 80%) in ENVISAT_CLOSE_S =
  8 s (planar 3.4 m/s to 27.5 m of each 55 m span, the 220 m mouth to
  110 m; conical 0.98 m/s to 7.9 m of each 15.7 m span, the 126 m mouth to
  63 m), stall 20 N (ten times the IOD's, for a net 26 times heavier; a
  1 mm ring holds about 2 kN), give up closing 15 s after it started;
  tow at 100 N for ENVISAT_TOW_S = 5 s (0.01 m/s^2 on the 9.6 t stack once
  the 100 m tether is taut; in 5 s it stays slack, so the tow only checks
  that the closed net keeps the target, not the towing jerk); no impact by
  60 s is a failed capture. Why so short: the law was chosen when the
  full-scale contact was several times slower than now (the conical case
  then took 60-120 s of CPU per simulated second as its ring closed). With
  the per-box contact caches and the gravity kicks the four Envisat cases
  take 58, 59, 159 and 209 s wall (48.4, 58, 41.5 and 48.5 s simulated;
  measured one after the other, the other core busy): `--only envisat` is
  about 8 minutes, all eight cases 557 s; a longer closing and tow are now
  affordable.

Measures, per case:
- time to the first contact [s] (first step with `contact.count` > 0);
- wrap: the fraction of the target's box surface (faces of the body_id 1
  hexahedra of the ParaView bodies grid, sampled at a quarter mesh, area
  weighted) within one mesh (`net.mesh_m`) of a net point (knots and
  bullets, scipy cKDTree), at the end of the closing and at the end of the
  run;
- enclosure: the fraction of the directions from the target's centre
  (`rel.r_lvlh`; 2,000 on a Fibonacci sphere) whose ray crosses the net's
  surface (the mesh cells as triangles), i.e. the solid angle the net
  covers over 4 pi: an infinite plane gives 0.5, a closed bag 1; at the
  first contact (above 0.5: the net already surrounds the target before it
  touches it), at the end of the closing and at the end of the run;
- peak net thread tension (max of `net.tension_max`) and peak tether
  tension (max of `tether.tension_max`) [N];
- capture success, the campaign's criterion (campaign_lib/run.py `judge`):
  the ring closed (every winch's `reeled_actual` at `reel_m`), the target
  touched the net (`contact.count` > 0) in at least 95% of the tow's
  communication points, and `rel.distance` stayed below the tether's length
  plus the net's size; and the target's final |h| = |I w| [N m s] (and its
  initial value).

Outputs: a table on stdout, out/net_topologies.json (rewritten after
every case, so an interrupted run keeps what it did; a run of some cases,
--only or --case, keeps the others' entries), and plots
out/net_topologies_metrics.png (the figures as bars),
out/net_topologies_wrap.png (wrap and enclosure over time from the first
contact) and out/net_topologies_{iod,envisat}_nets.png (the nets around the
target seen from the side (y-z, from the Earth) at the first contact and at
the end of the closing, and along V-bar at the end of the closing). The
drawn instants stay in out/net_topologies_frames/CASE/ (VTK files ParaView
opens); the whole series go to out/net_topologies_series/CASE/ while a case
runs (deleted after it unless --keep-series). Envisat runs in the presets
`envisat` and `envisat_conical`, or from src/scene/presets/*.toml where the
FMU predates them.

  python examples/net_topologies.py [--only iod|envisat] [--case NAME ...]
      [--keep-series] [--iod-tow S] [--envisat-tow S]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import shutil
import sys
import tempfile
import time
import zipfile
from dataclasses import asdict, dataclass, field, replace

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.spatial import cKDTree  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import animate  # noqa: E402
from campaign_lib.law import CaptureFailed, CaptureHost, CaptureLaw  # noqa: E402
from campaign_lib.run import CONTACT_FRACTION_MIN, judge  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = os.environ.get("TETHERNET_FMU", str(ROOT / "target" / "fmu" / "tethernet.fmu"))
OUT = ROOT / "out"
FRAMES = OUT / "net_topologies_frames"  # the drawn instants of each case (ParaView files)
PRESETS = ROOT / "src" / "scene" / "presets"
H_S = 0.05
CLOSE_FRACTION = 0.8  # of each span (the paper's IOD: 1.6 m of 2 m)
IOD_TOW_S = 30.0
IOD_CLOSE_S = 4.0  # the paper's 1.6 m at 0.4 m/s
ENVISAT_TOW_S = 5.0
ENVISAT_CLOSE_S = 8.0
ENVISAT_CLOSE_FRACTION = 0.5  # assumption: the run slows down as the ring shortens (see the docstring)
FAILED_BULLET = 0  # 0-based, the bullet that does not fire in the failure cases
DIRECTIONS = 2000  # rays for the enclosure
LOG = ["net.tension_max", "tether.tension_max", "net.closing_tension_max", "rel.distance"]
LOG += [f"rel.r_lvlh[{i}]" for i in (1, 2, 3)] + [f"target.h_body[{i}]" for i in (1, 2, 3)]


@dataclass(frozen=True)
class Net:
    """What the measures need of a net: its numbering and mesh."""

    topology: str  # "planar" or "conical"
    size_m: float
    mesh_m: float
    bullets: tuple  # knot of each bullet, in bullet order
    rings: int = 0  # conical
    meridians: int = 0  # conical

    @property
    def knots(self) -> int:
        if self.topology == "planar":
            n = round(self.size_m / self.mesh_m) + 1
            return n * n
        return self.rings * self.meridians + 1

    def spans_m(self) -> float:
        """Length of the mouth between two bullets (the ring's span per winch) [m]."""
        if self.topology == "planar":
            return 4.0 * self.size_m / len(self.bullets)
        return 2.0 * self.size_m / 2.0 * math.sin(math.pi / self.meridians) * self.meridians / len(self.bullets)

    def triangles(self) -> np.ndarray:
        """(T, 3) knot indices of the net's surface, every mesh cell as two triangles."""
        if self.topology == "planar":
            n = round(self.size_m / self.mesh_m) + 1
            r, c = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
            k = (r * n + c).ravel()
            return np.concatenate([np.stack([k, k + 1, k + n + 1], 1), np.stack([k, k + n + 1, k + n], 1)])
        m = self.meridians
        i, j = np.meshgrid(np.arange(self.rings - 1), np.arange(m), indexing="ij")
        a, b = (i * m + j).ravel(), (i * m + (j + 1) % m).ravel()
        quads = [np.stack([a, b, b + m], 1), np.stack([a, b + m, a + m], 1)]
        j = np.arange(m)
        last = (self.rings - 1) * m
        apex = np.full(m, self.rings * m)
        return np.concatenate(quads + [np.stack([last + j, last + (j + 1) % m, apex], 1)])

    def knot_points(self, frame) -> np.ndarray:
        """(knots, 3) knot positions from a series frame: its points are the free
        knots in knot order (the bullets' knots left out), the tether's beads,
        the bullets' attachment points in bullet order, the tether's chaser end."""
        bullets = frame.bullets
        if len(bullets) != len(self.bullets):
            raise ValueError(f"frame at t = {frame.t}: {len(bullets)} bullets, expected {len(self.bullets)}")
        free = np.setdiff1d(np.arange(self.knots), self.bullets)
        pos = np.empty((self.knots, 3))
        pos[free] = frame.points[: len(free)]
        pos[list(self.bullets)] = frame.points[bullets]
        return pos


@dataclass(frozen=True)
class Case:
    target: str  # "iod" or "envisat"
    topology: str  # "planar" or "conical"
    failed: int | None = None  # the bullet that does not fire (0-based)

    @property
    def name(self) -> str:
        return f"{self.target}_{self.topology}" + ("_fail" if self.failed is not None else "")

    @property
    def label(self) -> str:
        return f"{self.target} {self.topology}" + (" 1 fails" if self.failed is not None else "")


def cases(only=None) -> list[Case]:
    targets = ("iod", "envisat") if only is None else (only,)
    return [Case(t, topo, f) for t in targets for topo in ("planar", "conical") for f in (None, FAILED_BULLET)]


def inline(d: dict) -> str:
    """A TOML inline table."""

    def value(v):
        if isinstance(v, (list, tuple)):
            return "[" + ", ".join(value(x) for x in v) + "]"
        if isinstance(v, str):
            return json.dumps(v)
        return repr(v)

    return "{" + ", ".join(f"{k} = {value(v)}" for k, v in d.items()) + "}"


IOD_CONE = Net("conical", 2.0, 0.2, tuple(range(0, 32, 4)), rings=8, meridians=32)


def iod_cone_set() -> list[str]:
    """`scene.set` items that turn the `iod` preset's planar net into the cone (same masses)."""
    bullet = dict(mass_kg=0.07 * 4 / 8, inertia_kg_m2=[1e-5, 1e-5, 5e-6], speed_m_s=2.0, divergence_deg=30.0)
    bullets = ", ".join(inline({**bullet, "node": k}) for k in IOD_CONE.bullets)
    return [
        'net.topology = "conical"',
        f"net.size_m = {IOD_CONE.size_m}",
        f"net.mesh_m = {IOD_CONE.mesh_m}",
        f"net.rings = {IOD_CONE.rings}",
        f"net.meridians = {IOD_CONE.meridians}",
        "net.threads.median_diameter_m = 0.0005",
        f"bullet = [{bullets}]",
    ]


def preset(name: str) -> str:
    """The preset's name if the FMU has it, else its file in src/scene/presets."""
    with zipfile.ZipFile(FMU) as z:
        if f"resources/scenes/{name}.toml" in z.namelist():
            return name
    return str(PRESETS / f"{name}.toml")


@dataclass
class Setup:
    scene: str
    scene_set: list
    net: Net
    law: CaptureLaw
    tether_m: float
    vtk_interval_s: float


def setup(case: Case, iod_tow_s=IOD_TOW_S, envisat_tow_s=ENVISAT_TOW_S) -> Setup:
    """The scene, its assignments, the net and the host law of a case."""
    if case.target == "iod":
        if case.topology == "planar":
            scene, items, net = "iod", [], Net("planar", 2.0, 0.2, (0, 10, 110, 120))
        else:
            scene, items, net = "iod", iod_cone_set(), IOD_CONE
        base = CaptureLaw(h_s=H_S, tow_s=iod_tow_s)  # the paper's delay, stall, thrust
        close_s, tether_m, vtk = IOD_CLOSE_S, 4.0, 0.1
    else:
        if case.topology == "planar":
            scene, net = preset("envisat"), Net("planar", 55.0, 1.0, (0, 55, 3080, 3135))
        else:
            scene, net = preset("envisat_conical"), Net("conical", 40.0, 1.0, tuple(range(0, 128, 16)), rings=30, meridians=128)
        items = []
        base = CaptureLaw(h_s=H_S, close_delay_s=2.0, stall_n=20.0, close_max_s=15.0, thrust_n=100.0, tow_s=envisat_tow_s, impact_timeout_s=60.0)
        close_s, tether_m, vtk = ENVISAT_CLOSE_S, 100.0, 0.5
    reel = (CLOSE_FRACTION if case.target == "iod" else ENVISAT_CLOSE_FRACTION) * net.spans_m()
    law = replace(base, reel_m=reel, winch_m_s=reel / close_s)
    if case.failed is not None:
        items = items + [f"bullet[{case.failed}].speed_m_s = 0.0"]
    return Setup(scene, items, net, law, tether_m, vtk)


# --- geometry of the measures ---------------------------------------------


def fibonacci_sphere(n: int) -> np.ndarray:
    k = np.arange(n) + 0.5
    z = 1.0 - 2.0 * k / n
    phi = math.pi * (1.0 + math.sqrt(5.0)) * k
    r = np.sqrt(1.0 - z * z)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], 1)


def enclosure(centre, vertices, triangles, n=DIRECTIONS, chunk=250) -> float:
    """Fraction of the directions from `centre` whose ray crosses a triangle
    (Moller-Trumbore): the solid angle the surface covers over 4 pi."""
    d = fibonacci_sphere(n)
    v0, v1, v2 = (vertices[triangles[:, i]] for i in range(3))
    e1, e2, s = v1 - v0, v2 - v0, np.asarray(centre) - v0
    hit = np.zeros(n, dtype=bool)
    q = np.cross(s, e1)  # (T, 3)
    for a in range(0, n, chunk):
        dd = d[a : a + chunk]
        p = np.cross(dd[:, None, :], e2[None, :, :])  # (D, T, 3)
        det = np.einsum("dtk,tk->dt", p, e1)
        ok = np.abs(det) > 1e-14
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
        u = np.einsum("dtk,tk->dt", p, s) * inv
        v = np.einsum("dk,tk->dt", dd, q) * inv
        t = np.einsum("tk,tk->t", e2, q)[None, :] * inv
        hit[a : a + chunk] = (ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)).any(axis=1)
    return float(hit.mean())


def box_samples(boxes, spacing):
    """Points on the faces of hexahedra (B, 8, 3) (VTK order) about `spacing`
    apart, and the area each stands for."""
    pts, wts = [], []
    for hexa in boxes:
        for face in animate.HEX_FACES:
            a, b, _, d = hexa[face]
            ab, ad = b - a, d - a
            nu, nv = (max(1, math.ceil(np.linalg.norm(e) / spacing)) for e in (ab, ad))
            u, v = np.meshgrid((np.arange(nu) + 0.5) / nu, (np.arange(nv) + 0.5) / nv, indexing="ij")
            pts.append(a + u.reshape(-1, 1) * ab + v.reshape(-1, 1) * ad)
            wts.append(np.full(nu * nv, np.linalg.norm(np.cross(ab, ad)) / (nu * nv)))
    return np.concatenate(pts), np.concatenate(wts)


def wrap(frame, net: Net) -> float:
    """Area fraction of the target's box faces within one mesh of a net point."""
    pts, w = box_samples(frame.boxes[frame.box_body == 1], net.mesh_m / 4.0)
    knots = net.knot_points(frame)
    dist, _ = cKDTree(knots).query(pts)
    return float(w[dist <= net.mesh_m].sum() / w.sum())


# --- the runs ---------------------------------------------------------------


def fmu_unpacked():
    from fmpy import extract, read_model_description

    d = tempfile.mkdtemp(prefix="net-topologies-")
    extract(FMU, d)
    return d, read_model_description(FMU)


def simulate(case: Case, s: Setup, unzip, md, series_dir: pathlib.Path) -> dict:
    """One capture through the FMU; the logged outputs and the host's events."""
    from fmpy.fmi2 import FMU2Slave

    vr = {v.name: v.valueReference for v in md.modelVariables}
    if series_dir.exists():
        shutil.rmtree(series_dir)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=case.name)
    fmu.instantiate()
    n_w = len(s.net.bullets)
    try:
        fmu.setString([vr["scene"]], [s.scene])
        if s.scene_set:
            fmu.setString([vr["scene.set"]], ["; ".join(s.scene_set)])
        fmu.setString([vr["output.vtk_dir"]], [str(series_dir)])
        fmu.setReal([vr["output.vtk_interval"]], [s.vtk_interval_s])
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        host = CaptureHost(fmu, vr, s.law, name=case.name, n_winches=n_w)
        refs = [vr[n] for n in LOG]
        h0 = fmu.getReal([vr[f"target.h_body[{i}]"] for i in (1, 2, 3)])
        rows, contact, towing = [], [], []
        t, error = 0.0, None
        t0 = time.perf_counter()
        while True:
            try:
                if not host.command(t):
                    break
            except CaptureFailed as e:
                error = str(e)
                break
            towing.append(host.towing())
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=s.law.h_s)
            t += s.law.h_s
            rows.append([t] + list(fmu.getReal(refs)))
            contact.append(fmu.getInteger([vr["contact.count"]])[0])
        reeled = fmu.getReal([vr[f"winch[{k}].reeled_actual"] for k in range(1, n_w + 1)])
        wall = time.perf_counter() - t0
        fmu.terminate()
    finally:
        fmu.freeInstance()
    a = np.array(rows)
    log = {"time": a[:, 0], **{n: a[:, i + 1] for i, n in enumerate(LOG)}, "contact.count": np.array(contact)}
    return dict(log=log, towing=np.array(towing), h0=float(np.linalg.norm(h0)), reeled=list(reeled), host=host, error=error, wall_s=wall)


def entry_at(entries, t):
    """The series instant (time, files) at or just after t (the last one if none)."""
    times = np.array([e[0] for e in entries])
    return entries[min(int(np.searchsorted(times, t - 1e-9)), len(entries) - 1)]


def frame_at(entries, t):
    return animate.load_frame(*entry_at(entries, t))


def centre_at(log, t):
    i = min(int(np.searchsorted(log["time"], t - 1e-9)), len(log["time"]) - 1)
    return np.array([log[f"rel.r_lvlh[{k}]"][i] for k in (1, 2, 3)])


def measure(case: Case, s: Setup, run: dict, series_dir: pathlib.Path) -> dict:
    """The figures of one case (with its wrap/enclosure history) and the
    series instants to draw: {"contact" | "closed" | "end": (t, files)}."""
    log, host, law = run["log"], run["host"], s.law
    t = log["time"]
    entries = animate.collection(series_dir)
    touched = np.flatnonzero(log["contact.count"] > 0)
    t_contact = float(t[touched[0]]) if touched.size else None
    t_end = float(t[-1])
    t_closed = host.t_tow  # end of the closing: the tow starts (ring closed, or close_max_s)
    tris = s.net.triangles()

    def at(tt):
        f = frame_at(entries, tt)
        return f, wrap(f, s.net), enclosure(centre_at(log, f.t), s.net.knot_points(f), tris)

    shots = {}
    out = {"t_first_contact_s": t_contact, "t_impact_s": host.t_impact, "t_closed_s": t_closed, "t_end_s": t_end}
    for key, tt in (("contact", t_contact), ("closed", t_closed), ("end", t_end)):
        if tt is None:
            out[f"wrap_{key}"] = out[f"enclosure_{key}"] = out[f"frame_{key}_s"] = None
            continue
        f, w, e = at(tt)
        shots[key] = entry_at(entries, tt)
        out.update({f"wrap_{key}": w, f"enclosure_{key}": e, f"frame_{key}_s": f.t})
    # the history: a frame per 0.5 s (IOD) / 1 s (Envisat) from 2 s before the first contact
    hist = []
    if t_contact is not None:
        every = 0.5 if case.target == "iod" else 1.0
        for tt in np.arange(max(0.0, t_contact - 2.0), t_end + 1e-9, every):
            f = frame_at(entries, tt)
            if hist and f.t <= hist[-1][0]:
                continue
            hist.append((f.t, wrap(f, s.net), enclosure(centre_at(log, f.t), s.net.knot_points(f), tris, n=500)))
    towing = run["towing"]
    drove = dict(
        peak_net_tension_n=float(log["net.tension_max"].max()),
        t_peak_net_tension_s=float(t[np.argmax(log["net.tension_max"])]),
        t_peak_tether_tension_s=float(t[np.argmax(log["tether.tension_max"])]),
        peak_tether_tension_n=float(log["tether.tension_max"].max()),
        max_distance_m=float(log["rel.distance"].max()),
        final_h_n_m_s=float(np.linalg.norm([log[f"target.h_body[{i}]"][-1] for i in (1, 2, 3)])),
        contact_fraction=float((log["contact.count"][towing] > 0).mean()) if towing.any() else 0.0,
        ring_closed=bool(all(r >= law.reel_m - 1e-9 for r in run["reeled"])),
    )
    if run["error"] is not None or t_closed is None:
        law_for_judge = replace(law, tow_s=0.0)  # no tow: not a capture
    else:
        law_for_judge = law
    judged = judge(drove, s.tether_m + s.net.size_m, law_for_judge)
    out.update(judged)
    out.update(
        initial_h_n_m_s=run["h0"],
        reeled_m=run["reeled"],
        error=run["error"],
        wall_s=run["wall_s"],
        bullets=len(s.net.bullets),
        failed_bullet=case.failed,
        scene=s.scene,
        scene_set="; ".join(s.scene_set),
        law=asdict(law),
        history=[{"t_s": a, "wrap": b, "enclosure": c} for a, b, c in hist],
    )
    return out, shots


# --- output -----------------------------------------------------------------


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def table(results: dict) -> str:
    head = f"{'case':<24} {'contact s':>9} {'wrap cl':>7} {'wrap end':>8} {'encl ct':>7} {'encl cl':>7} {'encl end':>8} {'net N':>8} {'tether N':>9} {'captured':>8} {'|h| N m s':>16}"
    lines = [head, "-" * len(head)]
    for name, r in results.items():
        h = f"{r['initial_h_n_m_s']:.3g} -> {r['final_h_n_m_s']:.3g}"
        lines.append(
            f"{name:<24} {fmt(r['t_first_contact_s'], '9.2f')} {fmt(r['wrap_closed'], '7.2f')} {fmt(r['wrap_end'], '8.2f')} "
            f"{fmt(r['enclosure_contact'], '7.2f')} {fmt(r['enclosure_closed'], '7.2f')} {fmt(r['enclosure_end'], '8.2f')} "
            f"{r['peak_net_tension_n']:8.3g} {r['peak_tether_tension_n']:9.3g} {('yes' if r['captured'] else 'no'):>8} {h:>16}"
        )
    return "\n".join(lines)


def plot_metrics(results: dict, path):
    names = list(results)
    x = np.arange(len(names))
    colours = ["tab:blue" if "planar" in n else "tab:orange" for n in names]
    hatches = ["//" if n.endswith("_fail") else "" for n in names]
    fig, axs = plt.subplots(2, 3, figsize=(15, 8))

    def bars(ax, key, title, log=False, offset=0.0, width=0.8, alpha=1.0, label=None):
        vals = [results[n][key] if results[n][key] is not None else np.nan for n in names]
        b = ax.bar(x + offset, vals, width=width, color=colours, alpha=alpha, edgecolor="k", label=label)
        for bb, h in zip(b, hatches):
            bb.set_hatch(h)
        ax.set_title(title)
        if log:
            ax.set_yscale("log")
        return b

    bars(axs[0, 0], "t_first_contact_s", "time to first contact [s]")
    for k, (key, lab, a) in enumerate((("wrap_closed", "closing end", 1.0), ("wrap_end", "run end", 0.5))):
        bars(axs[0, 1], key, "surface within one mesh of the net", offset=(k - 0.5) * 0.4, width=0.4, alpha=a, label=lab)
    axs[0, 1].set_ylim(0, 1.05)
    axs[0, 1].legend(fontsize=8)
    for k, (key, lab, a) in enumerate((("enclosure_contact", "first contact", 1.0), ("enclosure_closed", "closing end", 0.65), ("enclosure_end", "run end", 0.35))):
        bars(axs[0, 2], key, "enclosure (solid angle / 4 pi)", offset=(k - 1) * 0.27, width=0.27, alpha=a, label=lab)
    axs[0, 2].axhline(0.5, color="k", lw=0.8, ls=":")
    axs[0, 2].set_ylim(0, 1.05)
    axs[0, 2].legend(fontsize=8)
    bars(axs[1, 0], "peak_net_tension_n", "peak net thread tension [N]", log=True)
    bars(axs[1, 1], "peak_tether_tension_n", "peak tether tension [N]", log=True)
    ratio = {n: {"r": results[n]["final_h_n_m_s"] / results[n]["initial_h_n_m_s"]} for n in names}
    b = axs[1, 2].bar(x, [ratio[n]["r"] for n in names], color=colours, edgecolor="k")
    for bb, h in zip(b, hatches):
        bb.set_hatch(h)
    axs[1, 2].set_title("final |h| / initial |h|")
    for i, n in enumerate(names):
        axs[1, 2].text(i, ratio[n]["r"], "captured" if results[n]["captured"] else "not captured", rotation=90, ha="center", va="bottom", fontsize=8)
    axs[1, 2].set_ylim(0, max(r["r"] for r in ratio.values()) * 1.6)
    for ax in axs.ravel():
        ax.set_xticks(x)
        ax.set_xticklabels([n.replace("_", "\n") for n in names], fontsize=7)
        ax.grid(True, axis="y", alpha=0.3)
    fig.suptitle("planar vs conical nets (paper 4.2): blue planar, orange conical, hatched one bullet fails")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_history(results: dict, path):
    targets = sorted({n.split("_")[0] for n in results}, key=["iod", "envisat"].index)
    fig, axs = plt.subplots(len(targets), 2, figsize=(13, 4 * len(targets)), squeeze=False)
    for row, target in enumerate(targets):
        for name, r in results.items():
            if not name.startswith(target + "_") or not r["history"]:
                continue
            h = r["history"]
            tt = np.array([p["t_s"] for p in h]) - r["t_first_contact_s"]
            style = dict(color="tab:blue" if "planar" in name else "tab:orange", ls="--" if name.endswith("_fail") else "-")
            axs[row, 0].plot(tt, [p["wrap"] for p in h], label=name, **style)
            axs[row, 1].plot(tt, [p["enclosure"] for p in h], label=name, **style)
            for ax in axs[row]:
                if r["t_closed_s"] is not None:
                    ax.axvline(r["t_closed_s"] - r["t_first_contact_s"], lw=0.6, **style)
        axs[row, 0].set_ylabel(f"{target}: surface within one mesh")
        axs[row, 1].set_ylabel(f"{target}: enclosure (solid angle / 4 pi)")
        axs[row, 1].axhline(0.5, color="k", lw=0.8, ls=":")
        for ax in axs[row]:
            ax.set_ylim(0, 1.05)
            ax.grid(True, alpha=0.3)
            ax.legend(fontsize=8)
            ax.set_xlabel("time from the first contact [s] (thin lines: end of closing)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def draw_view(ax, f, axes, norm, centre, half):
    """One 2D projection of a frame on the LVLH axes `axes` (e.g. (1, 2): y-z)."""
    from matplotlib.collections import LineCollection

    i, j = axes
    net = f.cls != 0
    segs = f.points[f.lines][:, :, [i, j]]
    cols = animate.tension_colours(f.tension, norm)
    teth = ~net
    ax.add_collection(LineCollection(segs[teth], colors="0.5", linewidths=0.6))
    ring = f.cls == animate.RING
    ax.add_collection(LineCollection(segs[net & ~ring], colors=cols[net & ~ring], linewidths=0.5))
    ax.add_collection(LineCollection(segs[ring], colors="tab:red", linewidths=1.4))
    for hexa, body in zip(f.boxes, f.box_body):
        if body != 1:
            continue
        e = hexa[animate.HEX_EDGES][:, :, [i, j]]
        ax.add_collection(LineCollection(e, colors="k", linewidths=1.0))
    b = f.points[f.bullets]
    ax.plot(b[:, i], b[:, j], "k^", ms=4)
    if len(f.contacts):
        ax.plot(f.contacts[:, i], f.contacts[:, j], ".", color="lime", ms=3)
    ax.set_xlim(centre[i] - half, centre[i] + half)
    ax.set_ylim(centre[j] - half, centre[j] + half)
    ax.set_aspect("equal")
    ax.tick_params(labelsize=7)


def keep_frames(name, shots):
    """Copy a case's drawn instants to FRAMES/CASE/ (KEY_net.vtu, ... and times.json)."""
    d = FRAMES / name
    if d.exists():
        shutil.rmtree(d)
    d.mkdir(parents=True)
    for key, (_, files) in shots.items():
        for part, f in files.items():
            shutil.copyfile(f, d / f"{key}_{part}.vtu")
    (d / "times.json").write_text(json.dumps({k: t for k, (t, _) in shots.items()}))


def kept_frames(name) -> dict:
    """{key: Frame} of the instants keep_frames saved for a case."""
    d = FRAMES / name
    if not (d / "times.json").exists():
        return {}
    times = json.loads((d / "times.json").read_text())
    return {k: animate.load_frame(t, {p: d / f"{k}_{p}.vtu" for p in ("net", "bodies", "contacts")}) for k, t in times.items()}


def plot_nets(target, results, path):
    names = [n for n in results if n.startswith(target + "_")]
    shots = {n: kept_frames(n) for n in names}
    rows = [("contact", (1, 2), "side (y-z) at first contact"), ("closed", (1, 2), "side (y-z) at end of closing"), ("closed", (0, 2), "along V-bar (x-z) at end of closing")]
    frames = [f for n in names for f in shots[n].values()]
    norm = animate.tension_norm(frames) if frames else None
    half = 1.4 if target == "iod" else 32.0
    fig, axs = plt.subplots(len(rows), len(names), figsize=(3.4 * len(names) + 1.5, 3.5 * len(rows) + 0.6), squeeze=False, layout="constrained")
    for c, name in enumerate(names):
        for r, (key, axes, title) in enumerate(rows):
            ax = axs[r, c]
            f = shots[name].get(key)
            if f is None:
                ax.set_axis_off()
                ax.set_title(f"{name}\n{title}: none", fontsize=8)
                continue
            tgt = f.boxes[f.box_body == 1].reshape(-1, 3)
            centre = 0.5 * (tgt.min(0) + tgt.max(0))
            draw_view(ax, f, axes, norm, centre, half)
            ax.set_title(f"{name}, t = {f.t:.1f} s\n{title}", fontsize=8)
            ax.set_xlabel("xyz"[axes[0]] + " [m]", fontsize=7)
            ax.set_ylabel("xyz"[axes[1]] + " [m]", fontsize=7)
    if norm is not None:
        sm = plt.cm.ScalarMappable(norm=norm, cmap=animate.colour_map())
        fig.colorbar(sm, ax=axs, shrink=0.6, label="thread tension [N] (grey slack, red closing ring)")
    fig.suptitle(f"{target}: the nets around the target (black; bullets black triangles, contacts green; relative to the chaser, LVLH)", fontsize=10)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", choices=("iod", "envisat"), help="one target's four cases")
    ap.add_argument("--case", action="append", help="a case by name (repeatable), e.g. envisat_conical_fail")
    ap.add_argument("--keep-series", action="store_true", help="keep the ParaView series in out/net_topologies_series/")
    ap.add_argument("--iod-tow", type=float, default=IOD_TOW_S)
    ap.add_argument("--envisat-tow", type=float, default=ENVISAT_TOW_S)
    args = ap.parse_args(argv)
    todo = cases(args.only)
    if args.case:
        known = {c.name: c for c in cases()}
        unknown = [n for n in args.case if n not in known]
        if unknown:
            ap.error(f"no case {unknown}; the cases: {', '.join(known)}")
        todo = [known[n] for n in args.case]
    OUT.mkdir(exist_ok=True)
    series_root = OUT / "net_topologies_series"
    path = OUT / "net_topologies.json"
    criterion = f"ring closed (every winch at reel_m), contact.count > 0 in >= {CONTACT_FRACTION_MIN:.0%} of the tow's points, rel.distance < tether length + net size"
    doc = {"criterion": criterion, "fmu": FMU, "cases": {}}
    if len(todo) < len(cases()) and path.exists():  # a subset: the other cases stay as they were
        doc["cases"] = json.loads(path.read_text()).get("cases", {})
    unzip, md = fmu_unpacked()
    results = {}
    t_all = time.perf_counter()
    try:
        for case in todo:
            s = setup(case, args.iod_tow, args.envisat_tow)
            sdir = series_root / case.name
            run = simulate(case, s, unzip, md, sdir)
            t0 = time.perf_counter()
            results[case.name], shots = measure(case, s, run, sdir)
            keep_frames(case.name, shots)
            print(f"{case.name}: {run['wall_s']:.0f} s wall to t = {run['log']['time'][-1]:.2f} s, measures {time.perf_counter() - t0:.0f} s" + (f"; {run['error']}" if run["error"] else ""), flush=True)
            if not args.keep_series:
                shutil.rmtree(sdir, ignore_errors=True)
            doc["cases"][case.name] = results[case.name]
            order = [c.name for c in cases() if c.name in doc["cases"]]
            doc["cases"] = {n: doc["cases"][n] for n in order}
            doc["wall_s"] = time.perf_counter() - t_all
            path.write_text(json.dumps(doc, indent=1))  # after every case: an interrupted run keeps what it did
    finally:
        shutil.rmtree(unzip, ignore_errors=True)
        if not args.keep_series:
            shutil.rmtree(series_root, ignore_errors=True)
    wall = time.perf_counter() - t_all
    print(table(doc["cases"]))
    plot_metrics(doc["cases"], OUT / "net_topologies_metrics.png")
    plot_history(doc["cases"], OUT / "net_topologies_wrap.png")
    pics = []
    for target in ("iod", "envisat"):
        if any(n.startswith(target + "_") for n in doc["cases"]):
            p = OUT / f"net_topologies_{target}_nets.png"
            plot_nets(target, doc["cases"], p)
            pics.append(p.name)
    print(f"wall {wall:.0f} s; {path}, plots in {OUT}: net_topologies_metrics.png net_topologies_wrap.png " + " ".join(pics))


if __name__ == "__main__":
    main()
