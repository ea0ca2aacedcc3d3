#!/usr/bin/env python3
"""The paper's controlled de-orbit (section 4.1) as a co-simulation of two
FMUs: the tethernet plant (`deorbit` preset) and the tethernet_gnc
controller, coupled by name (every controller output drives the plant
input of the same name, every controller input reads the plant output of
the same name). A plain master over fmpy; `examples/deorbit/` holds the same
system for libcosim (OspSystemStructure.xml).

Each communication step of `h` is a Jacobi step, as libcosim's fixed-step
algorithm takes it: both FMUs read the other's outputs at t (the plant the
commands the controller set from the state at t - h), then both step over
[t, t + h]. The two masters therefore agree to round-off (tested).

  python examples/deorbit_cosim.py [--burn 1300] [--coast 1700] [--h 0.1] [--no-recovery] [--out out/deorbit.csv]
"""

from __future__ import annotations

import argparse
import csv
import pathlib
import shutil
import sys
import tempfile
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[1]
PLANT = ROOT / "target" / "fmu" / "tethernet.fmu"
GNC = ROOT / "target" / "fmu" / "tethernet_gnc.fmu"

# what the run records, plant and controller variables by name
RECORD_PLANT = [
    "tether.tension",
    "rel.distance",
    "chaser.r_eci[1]",
    "chaser.r_eci[2]",
    "chaser.r_eci[3]",
    "chaser.v_eci[1]",
    "chaser.v_eci[2]",
    "chaser.v_eci[3]",
    "chaser.mass",
    "chaser.propellant_used",
    "chaser.altitude",
    "chaser.flight_path_angle",
    "contact.body_distance",
    "contact.body_force",
    "rel.r_lvlh[1]",
    "rel.r_lvlh[2]",
    "rel.r_lvlh[3]",
    "sun.direction_eci[1]",
    "sun.direction_eci[2]",
    "sun.direction_eci[3]",
    "energy.kinetic",
    "energy.elastic",
    "energy.potential",
    "energy.dissipated",
    "energy.external_work",
    "energy.environment_work",
]
RECORD_GNC = ["thrust", "gnc.mode", "gnc.pointing_error", "gnc.thrust_loss", "gnc.rcs_duty", "gnc.sun_incidence", "rcs.force[1]", "rcs.force[2]", "rcs.force[3]"]


class Fmu:
    """One instance with its variables by name."""

    def __init__(self, path: pathlib.Path, name: str, workdir: pathlib.Path):
        self.md = read_model_description(str(path))
        unzipped = extract(str(path), unzipdir=str(workdir / name))
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=unzipped,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.slave.instantiate()

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def set(self, values: dict):
        for name, x in values.items():
            v = self.vars[name]
            if v.type == "String":
                self.slave.setString([v.valueReference], [x])
            elif v.type == "Boolean":
                self.slave.setBoolean([v.valueReference], [bool(x)])
            elif v.type in ("Integer", "Enumeration"):
                self.slave.setInteger([v.valueReference], [int(x)])
            else:
                self.slave.setReal([v.valueReference], [float(x)])

    def get(self, names):
        reals = [n for n in names if self.vars[n].type == "Real"]
        ints = [n for n in names if self.vars[n].type in ("Integer", "Enumeration")]
        out = dict(zip(reals, self.slave.getReal(self.vr(reals)))) if reals else {}
        if ints:
            out.update(zip(ints, self.slave.getInteger(self.vr(ints))))
        return out


def couplings(plant: Fmu, gnc: Fmu):
    """(controller inputs read from the plant, controller outputs driving the plant): equal names."""
    reads = [n for n, v in gnc.vars.items() if v.causality == "input" and plant.vars.get(n) and plant.vars[n].causality == "output"]
    drives = [n for n, v in gnc.vars.items() if v.causality == "output" and plant.vars.get(n) and plant.vars[n].causality == "input"]
    return reads, drives


def run(burn_s: float, coast_s: float, h: float, recovery: bool, start_s: float = 60.0, plant_params=None, until_altitude_m=None, gnc_params=None, host=None, record=()):
    """The scenario; returns (rows as dicts, wall seconds split by plant,
    controller, master). With `until_altitude_m` it stops after the burn as
    soon as the chaser is below that altitude (`coast_s` is then the most
    it coasts). `host(t, plant)`, when given, sets more plant inputs before
    each step (a capture sequence); `record` names more plant outputs."""
    work = pathlib.Path(tempfile.mkdtemp(prefix="deorbit_"))
    try:
        plant = Fmu(PLANT, "plant", work)
        gnc = Fmu(GNC, "gnc", work)
        reads, drives = couplings(plant, gnc)
        plant.set({"scene": "deorbit", **(plant_params or {})})
        gnc.set({"burn.start": start_s, "burn.duration": burn_s, "recovery": recovery, **(gnc_params or {})})
        for s in (plant, gnc):
            s.slave.setupExperiment(startTime=0.0)
            s.slave.enterInitializationMode()
            s.slave.exitInitializationMode()
        rows, wall = [], {"plant": 0.0, "controller": 0.0, "master": 0.0}
        reads_vr, drives_vr_g, drives_vr_p = plant.vr(reads), gnc.vr(drives), plant.vr(drives)
        gnc_in = gnc.vr(reads)
        n = int(round((start_s + burn_s + coast_s) / h))
        t0 = time.perf_counter()
        for k in range(n):
            t = k * h
            a = time.perf_counter()
            sensed, commands = plant.slave.getReal(reads_vr), gnc.slave.getReal(drives_vr_g)
            gnc.slave.setReal(gnc_in, sensed)
            plant.slave.setReal(drives_vr_p, commands)
            if host is not None:
                host(t, plant)
            b = time.perf_counter()
            gnc.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            c = time.perf_counter()
            plant.slave.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            d = time.perf_counter()
            row = {"time": t + h, **plant.get(RECORD_PLANT + list(record)), **gnc.get(RECORD_GNC)}
            rows.append(row)
            wall["controller"] += c - b
            wall["plant"] += d - c
            wall["master"] += (b - a) + (time.perf_counter() - d)
            if until_altitude_m is not None and t > start_s + burn_s and row["chaser.altitude"] < until_altitude_m:
                break
        wall["total"] = time.perf_counter() - t0
        for s in (plant, gnc):
            s.slave.terminate()
            s.slave.freeInstance()
        return rows, wall
    finally:
        shutil.rmtree(work, ignore_errors=True)


def osp_structure(burn_s: float, h: float, recovery: bool, start_s: float = 60.0, fmu_dir: str = "../../target/fmu", segments: int = 0) -> str:
    """The same system for libcosim: an OSP system structure connecting
    equal names (`segments` > 0 sets the plant's tether.segments)."""
    plant = read_model_description(str(PLANT))
    gnc = read_model_description(str(GNC))
    p_vars = {v.name: v for v in plant.modelVariables}
    lines = [
        '<?xml version="1.0" encoding="utf-8"?>',
        "<!-- written by examples/deorbit_cosim.py (write-osp): the plant and the GNC coupled by name -->",
        '<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">',
        "  <StartTime>0.0</StartTime>",
        f"  <BaseStepSize>{h}</BaseStepSize>",
        "  <Algorithm>fixedStep</Algorithm>",
        "  <Simulators>",
        f'    <Simulator name="plant" source="{fmu_dir}/tethernet.fmu">',
        "      <InitialValues>",
        '        <InitialValue variable="scene"><String value="deorbit"/></InitialValue>',
        *([f'        <InitialValue variable="tether.segments"><Integer value="{segments}"/></InitialValue>'] if segments else []),
        "      </InitialValues>",
        "    </Simulator>",
        f'    <Simulator name="gnc" source="{fmu_dir}/tethernet_gnc.fmu">',
        "      <InitialValues>",
        f'        <InitialValue variable="burn.start"><Real value="{start_s}"/></InitialValue>',
        f'        <InitialValue variable="burn.duration"><Real value="{burn_s}"/></InitialValue>',
        f'        <InitialValue variable="recovery"><Boolean value="{str(recovery).lower()}"/></InitialValue>',
        "      </InitialValues>",
        "    </Simulator>",
        "  </Simulators>",
        "  <Connections>",
    ]
    for v in gnc.modelVariables:
        other = p_vars.get(v.name)
        if other is None or {v.causality, other.causality} != {"input", "output"}:
            continue
        lines += [
            "    <VariableConnection>",
            f'      <Variable simulator="plant" name="{v.name}"/>',
            f'      <Variable simulator="gnc" name="{v.name}"/>',
            "    </VariableConnection>",
        ]
    lines += ["  </Connections>", "</OspSystemStructure>", ""]
    return "\n".join(lines)


def run_libcosim(osp_path: pathlib.Path, duration_s: float, h: float, every: int = 10, until_altitude_m=None):
    """The OSP system through libcosim; the recorded variables every `every`
    steps, until `duration_s` or, with `until_altitude_m`, the first record
    after t = 100 s with the chaser below that altitude."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)

    ex = CosimExecution.from_osp_config_file(str(osp_path))
    plant = ex.slave_index_from_instance_name("plant")
    gnc = ex.slave_index_from_instance_name("gnc")
    refs = {}
    for s, names in ((plant, RECORD_PLANT), (gnc, RECORD_GNC)):
        by_name = {v.name.decode(): v for v in ex.slave_variables(s)}
        refs[s] = [(n, by_name[n].reference) for n in names if n != "gnc.mode"]
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    rows, n = [], int(round(duration_s / h))
    for k in range(0, n, every):
        ex.step(min(every, n - k))
        row = {"time": ex.status().current_time * 1e-9}
        for s, pairs in refs.items():
            values = observer.last_real_values(s, [r for _, r in pairs])
            row.update({name: x for (name, _), x in zip(pairs, values)})
        rows.append(row)
        if until_altitude_m is not None and row["time"] > 100.0 and row["chaser.altitude"] < until_altitude_m:
            break
    return rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--burn", type=float, default=1300.0, help="burn duration [s] (Table 2: 1300)")
    ap.add_argument("--coast", type=float, default=600.0, help="time after the burn [s]")
    ap.add_argument("--h", type=float, default=0.1, help="communication step [s]")
    ap.add_argument("--no-recovery", action="store_true", help="RCS off after the burn")
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "out" / "deorbit.csv")
    ap.add_argument("--write-osp", action="store_true", help="write examples/deorbit/OspSystemStructure.xml and stop")
    args = ap.parse_args()
    for f in (PLANT, GNC):
        if not f.is_file():
            print(f"deorbit_cosim.py: {f} is missing: run `make fmu`", file=sys.stderr)
            return 1
    if args.write_osp:
        path = ROOT / "examples" / "deorbit" / "OspSystemStructure.xml"
        path.write_text(osp_structure(args.burn, args.h, not args.no_recovery))
        print(f"wrote {path}")
        return 0
    rows, wall = run(args.burn, args.coast, args.h, not args.no_recovery)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    with open(args.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {args.out}; wall {wall['total']:.1f} s (plant {wall['plant']:.1f}, controller {wall['controller']:.2f}, master {wall['master']:.2f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
