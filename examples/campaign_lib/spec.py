"""A campaign file (TOML) and the runs it stands for.

    name = "iod_envelope"
    base_scene = "iod"          # a preset, or a .toml path relative to this file
    seed = 14
    outputs = ["captured", "peak_net_tension_n", ...]   # default: all of OUTPUTS

    [vary.tow]                  # outside any study: applies to every run
    kind = "host"               # host | scene | parameter
    key = "tow_s"
    value = 20.0                # a constant

    [study.envelope]            # runs = grid points x `runs` repeats
    runs = 1
    [study.envelope.vary.tumble_deg_s]
    kind = "scene"
    key = "target.initial.omega_body_deg_s"
    direction = [1.0, -5.0, 1.0]   # vector keys: value * unit(direction) + offset
    grid = [0.0, 5.0, 10.0]        # or uniform = [lo, hi], normal = [mu, sigma], choice = [...], value = x

Grids of a study combine as a cartesian product (declared order, the first
slowest); each grid point is repeated `runs` times with fresh random draws.
A campaign without [study.*] is one study named "main" of the top-level
[vary.*] and `runs`. Run ids count from 0 through the studies in file order;
run i draws its random values from numpy's default_rng([seed, i]) in the
declared order, so a run is the same whoever executes it and whenever.
"""

import itertools
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .law import CaptureLaw

KINDS = ("host", "scene", "parameter")
DISTRIBUTIONS = ("value", "grid", "uniform", "normal", "choice")
# what a run can report (campaign_lib/run.py computes them)
OUTPUTS = (
    "captured",
    "ring_closed",
    "contact_fraction",
    "max_distance_m",
    "distance_bound_m",
    "peak_net_tension_n",
    "peak_tether_tension_n",
    "final_h_n_m_s",
    "t_impact_s",
    "t_closed_s",
    "t_end_s",
    "wall_s",
)
FIXED_COLUMNS = ("run_id", "study", "repeat", "ok", "error", "scene_set")


@dataclass(frozen=True)
class Variation:
    name: str
    kind: str
    key: str
    dist: str
    arg: object
    direction: tuple = ()
    offset: tuple = ()

    def is_grid(self):
        return self.dist == "grid"

    def draw(self, rng):
        """A random (or constant) value; grids are not drawn."""
        if self.dist == "value":
            return self.arg
        if self.dist == "uniform":
            return float(rng.uniform(*self.arg))
        if self.dist == "normal":
            return float(rng.normal(*self.arg))
        if self.dist == "choice":
            return self.arg[int(rng.integers(len(self.arg)))]
        raise ValueError(f"vary.{self.name}: a grid has no draw")

    def setting(self, value):
        """The value this variation gives its key: the scalar, or the vector it maps to."""
        if not self.direction:
            return value
        norm = math.sqrt(sum(d * d for d in self.direction))
        off = self.offset or (0.0,) * len(self.direction)
        return [o + value * d / norm for d, o in zip(self.direction, off)]


@dataclass(frozen=True)
class Study:
    name: str
    runs: int
    variations: tuple  # the study's own, after the campaign-wide ones

    def grids(self):
        return [v for v in self.variations if v.is_grid()]

    def size(self):
        return math.prod(len(v.arg) for v in self.grids()) * self.runs


@dataclass(frozen=True)
class RunSpec:
    """What one run does: host settings, FMU parameters, scene assignments."""

    run_id: int
    study: str
    repeat: int
    values: dict  # variation name -> its drawn scalar
    host: dict = field(default_factory=dict)
    parameters: dict = field(default_factory=dict)
    scene: dict = field(default_factory=dict)  # key path -> value


@dataclass(frozen=True)
class Campaign:
    name: str
    path: Path
    base_scene: str  # a preset name or an absolute .toml path
    seed: int
    outputs: tuple
    studies: tuple
    text: str  # the file as read (a resumed campaign must be the same)

    def size(self):
        return sum(s.size() for s in self.studies)

    def variation_names(self):
        return list(dict.fromkeys(v.name for s in self.studies for v in s.variations))

    def runs(self):
        """Every RunSpec, in run id order."""
        first = 0
        for s in self.studies:
            yield from study_runs(self, s, first)
            first += s.size()


def load(path):
    path = Path(path).resolve()
    text = path.read_text()
    doc = tomllib.loads(text)
    known = {"name", "base_scene", "seed", "runs", "outputs", "vary", "study", "description"}
    unknown = set(doc) - known
    if unknown:
        raise ValueError(f"{path.name}: unknown keys {sorted(unknown)} (known: {sorted(known)})")
    common = parse_variations(doc.get("vary", {}), "vary")
    studies = tuple(
        Study(name, int(s.get("runs", 1)), common + parse_variations(s.get("vary", {}), f"study.{name}.vary"))
        for name, s in doc.get("study", {}).items()
    ) or (Study("main", int(doc.get("runs", 1)), common),)
    outputs = tuple(doc.get("outputs", OUTPUTS))
    bad = [o for o in outputs if o not in OUTPUTS]
    if bad:
        raise ValueError(f"{path.name}: unknown outputs {bad} (known: {list(OUTPUTS)})")
    c = Campaign(
        name=doc.get("name", path.stem),
        path=path,
        base_scene=resolve_scene(doc.get("base_scene", "iod"), path.parent),
        seed=int(doc.get("seed", 0)),
        outputs=outputs,
        studies=studies,
        text=text,
    )
    check_names(c)
    return c


def resolve_scene(base, folder):
    """A preset name stays a name; a .toml path becomes absolute (relative to the campaign file)."""
    return str((folder / base).resolve()) if base.endswith(".toml") else base


def parse_variations(table, where):
    return tuple(parse_variation(name, t, f"{where}.{name}") for name, t in table.items())


def parse_variation(name, t, where):
    kind = t.get("kind")
    if kind not in KINDS:
        raise ValueError(f"{where}.kind: expected one of {KINDS}, got {kind!r}")
    if "key" not in t:
        raise ValueError(f"{where}: no key")
    dists = [d for d in DISTRIBUTIONS if d in t]
    if len(dists) != 1:
        raise ValueError(f"{where}: give exactly one of {DISTRIBUTIONS}, got {dists}")
    dist = dists[0]
    arg = t[dist]
    check_distribution(dist, arg, where)
    if kind == "host" and t["key"] not in CaptureLaw.names():
        raise ValueError(f"{where}.key: {t['key']!r} is no host setting ({CaptureLaw.names()})")
    direction = tuple(float(x) for x in t.get("direction", ()))
    offset = tuple(float(x) for x in t.get("offset", ()))
    if offset and len(offset) != len(direction):
        raise ValueError(f"{where}: offset and direction differ in length")
    if direction and not any(direction):
        raise ValueError(f"{where}.direction: a zero vector")
    return Variation(name, kind, t["key"], dist, tuple(arg) if isinstance(arg, list) else arg, direction, offset)


def check_distribution(dist, arg, where):
    if dist in ("grid", "choice") and not (isinstance(arg, list) and arg):
        raise ValueError(f"{where}.{dist}: expected a non-empty list")
    if dist in ("uniform", "normal") and not (isinstance(arg, list) and len(arg) == 2):
        raise ValueError(f"{where}.{dist}: expected [a, b]")
    if dist == "uniform" and not arg[0] <= arg[1]:
        raise ValueError(f"{where}.uniform: expected lo <= hi, got {arg}")
    if dist == "normal" and not arg[1] >= 0:
        raise ValueError(f"{where}.normal: expected sigma >= 0, got {arg[1]}")


def check_names(c):
    for name in c.variation_names():
        if name in OUTPUTS or name in FIXED_COLUMNS:
            raise ValueError(f"vary.{name}: the name of an output column")
    for s in c.studies:
        keys = [(v.kind, v.key) for v in s.variations]
        dup = {k for k in keys if keys.count(k) > 1}
        if dup:
            raise ValueError(f"study {s.name}: {sorted(dup)} varied twice")


def study_runs(c, s, first):
    import numpy as np

    grids = s.grids()
    points = itertools.product(*(v.arg for v in grids))
    for n, (point, repeat) in enumerate(itertools.product(points, range(s.runs))):
        run_id = first + n
        rng = np.random.default_rng([c.seed, run_id])
        given = dict(zip((v.name for v in grids), point))
        values = {v.name: given[v.name] if v.is_grid() else v.draw(rng) for v in s.variations}
        yield make_run(run_id, s, repeat, values)


def make_run(run_id, s, repeat, values):
    by_kind = {k: {} for k in KINDS}
    for v in s.variations:
        by_kind[v.kind][v.key] = v.setting(values[v.name])
    return RunSpec(run_id, s.name, repeat, values, by_kind["host"], by_kind["parameter"], by_kind["scene"])
