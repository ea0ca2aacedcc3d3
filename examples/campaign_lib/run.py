"""One campaign run through the FMU (fmpy's FMU2Slave), in whatever process
executes it: a Dask worker or the client itself (--serial).

Capture success: the run finished, the ring closed (every winch's
`winch[k].reeled_actual` at the law's `reel_m`), the target touched the net
(`contact.count` > 0) in at least 95% of the tow's communication points,
and `rel.distance` (chaser to target centre) stayed below the tether's
length plus the net's size all run long.
"""

import atexit
import math
import os
import shutil
import tempfile
import time
import traceback
from ctypes import byref
from dataclasses import dataclass, replace

from .law import CaptureHost, CaptureLaw
from .scene import scene_doc, set_text

CONTACT_FRACTION_MIN = 0.95
WINCHES = (1, 2, 3, 4)
_FMUS = {}  # (path, mtime) -> (unzip dir, model description), one extraction per process


@dataclass(frozen=True)
class Context:
    """What every run of a campaign shares (sent to the workers with each run)."""

    fmu_path: str
    fmu_mtime: float
    base_scene: str
    base_text: str
    outputs: tuple


def unpacked(ctx):
    key = (ctx.fmu_path, ctx.fmu_mtime)
    if key not in _FMUS:
        from fmpy import extract, read_model_description

        d = tempfile.mkdtemp(prefix="tethernet-fmu-")
        atexit.register(shutil.rmtree, d, True)
        extract(ctx.fmu_path, d)
        _FMUS[key] = (d, read_model_description(ctx.fmu_path))
    return _FMUS[key]


def run_one(ctx, spec):
    """A result row; a run that raises is a row with ok = False and its error."""
    t0 = time.perf_counter()
    row = {"run_id": spec.run_id, "study": spec.study, "repeat": spec.repeat, **spec.values}
    row["scene_set"] = set_text(spec.scene)
    messages = []
    try:
        row.update(simulate(ctx, spec, messages))
        row.update(ok=True, error=None)
    except Exception as e:  # noqa: BLE001 - a failed run is a result, not a crash
        row.update(ok=False, error=error_text(e, messages))
    row["wall_s"] = time.perf_counter() - t0
    keep = set(ctx.outputs) | {"run_id", "study", "repeat", "ok", "error", "scene_set", *spec.values}
    return {k: v for k, v in row.items() if k in keep}


def error_text(e, messages):
    """The exception and what the FMU logged as errors or warnings (it names the key)."""
    where = traceback.extract_tb(e.__traceback__)[-1]
    text = f"{type(e).__name__}: {e} (at {os.path.basename(where.filename)}:{where.lineno})"
    logged = [m for m in messages if m]
    return text + ("; FMU: " + " | ".join(logged[-5:]) if logged else "")


def simulate(ctx, spec, messages):
    law = replace(CaptureLaw(), **spec.host)
    unzip, md = unpacked(ctx)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = start(ctx, spec, md, vr, unzip, messages)
    try:
        out = drive(fmu, vr, law)
    finally:
        fmu.freeInstance()
    return judge(out, distance_bound(ctx, spec), law)


def start(ctx, spec, md, vr, unzip, messages):
    """An initialised FMU2Slave with the run's scene (`scene`, `scene.set`) and parameters."""
    from fmpy.fmi2 import FMU2Slave

    fmu = FMU2Slave(
        guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=f"run{spec.run_id}"
    )
    cb = callbacks(messages)
    fmu.instantiate(callbacks=cb, loggingOn=False)
    fmu._campaign_callbacks = cb  # keep the ctypes callbacks alive
    try:
        fmu.setString([vr["scene"]], [ctx.base_scene])
        if spec.scene:
            fmu.setString([vr["scene.set"]], [set_text(spec.scene)])
        set_parameters(fmu, md, spec.parameters)
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
    except BaseException:
        fmu.freeInstance()
        raise
    return fmu


def set_parameters(fmu, md, parameters):
    by_name = {v.name: v for v in md.modelVariables}
    for name, value in parameters.items():
        v = by_name.get(name)
        if v is None or v.causality != "parameter":
            raise KeyError(f"parameter {name!r}: the FMU has no such parameter")
        if v.type == "Real":
            fmu.setReal([v.valueReference], [float(value)])
        elif v.type in ("Integer", "Enumeration"):
            fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            fmu.setString([v.valueReference], [str(value)])


def callbacks(messages):
    from fmpy.fmi2 import (
        calloc,
        fmi2CallbackAllocateMemoryTYPE,
        fmi2CallbackFreeMemoryTYPE,
        fmi2CallbackFunctions,
        fmi2CallbackLoggerTYPE,
        free,
    )
    from fmpy.logging import addLoggerProxy

    def log(_env, _instance, _status, _category, message):
        messages.append((message or b"").decode(errors="replace"))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(log)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(cb))  # formats the variadic message before Python sees it
    return cb


def drive(fmu, vr, law):
    """Run the capture law to the end of the tow; the running extremes."""
    host = CaptureHost(fmu, vr, law)
    reals = [vr[n] for n in ("net.tension_max", "tether.tension_max", "rel.distance")]
    count = vr["contact.count"]
    peak_net = peak_tether = dist_max = 0.0
    tow_points = tow_contact = 0
    t = 0.0
    while host.command(t):
        towing = host.towing()
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=law.h_s)
        t += law.h_s
        net, tether, dist = fmu.getReal(reals)
        peak_net, peak_tether, dist_max = max(peak_net, net), max(peak_tether, tether), max(dist_max, dist)
        if towing:
            tow_points += 1
            tow_contact += fmu.getInteger([count])[0] > 0
    h = fmu.getReal([vr[f"target.h_body[{i}]"] for i in (1, 2, 3)])
    reeled = fmu.getReal([vr[f"winch[{k}].reeled_actual"] for k in WINCHES])
    fmu.terminate()
    return dict(
        peak_net_tension_n=peak_net,
        peak_tether_tension_n=peak_tether,
        max_distance_m=dist_max,
        final_h_n_m_s=math.sqrt(sum(x * x for x in h)),
        t_impact_s=host.t_impact,
        t_closed_s=host.t_tow if host.reeled >= law.reel_m else None,
        t_end_s=t,
        contact_fraction=tow_contact / tow_points if tow_points else 0.0,
        ring_closed=all(r >= law.reel_m - 1e-9 for r in reeled),
    )


def distance_bound(ctx, spec):
    """Tether length + net size of the run's scene: farther, the target has left the net."""
    doc = scene_doc(ctx.base_text, spec.scene)
    return doc["tether"]["length_m"] + doc["net"]["size_m"]


def judge(out, bound, law):
    captured = out["ring_closed"] and out["contact_fraction"] >= CONTACT_FRACTION_MIN and out["max_distance_m"] < bound
    return {**out, "distance_bound_m": bound, "captured": bool(captured and law.tow_s > 0)}
