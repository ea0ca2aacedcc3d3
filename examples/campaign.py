#!/usr/bin/env python3
"""Campaigns of IOD captures through the FMU on Dask: many runs of the host
law of examples/iod_capture.py (campaign_lib/law.py) over scene keys, FMU
parameters and host settings, then heat maps of the capture success.

    python examples/campaign.py CAMPAIGN.toml [--scheduler tcp://host:8786]
        [--workers N] [--out DIR] [--serial] [--limit K] [--fresh] [--analyse-only]

The campaign file's format is in campaign_lib/spec.py (examples/campaigns/).
Runs go to a LocalCluster of N worker processes (default 2, one thread
each), or to the cluster at --scheduler (its workers must read the FMU at
the same path; the client uploads campaign_lib), or, with --serial, run in
this process. Each run is fixed by the campaign's seed and its run id, so
all three give the same table.

Results stream to DIR/campaign_<name>.parquet/ (a folder of part files); a
rerun skips the run ids already there, so an interrupted campaign resumes
(--limit K stops after K more runs; --fresh starts over). Then the figures:
DIR/campaign_<name>_<study>.png (capture success per grid cell of every
study that varies two grids) and histograms of the peak net thread tension
and of the final |h| of the target.

Capture success (campaign_lib/run.py): the ring closed (every winch reeled
to the law's reel_m), the target touched the net (contact.count > 0) in at
least 95% of the tow's communication points, and rel.distance stayed below
the tether's length plus the net's size.
"""

import argparse
import os
import pathlib
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # campaign_lib, also for the workers

from campaign_lib import analyse, execute, run, scene, spec, store  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = os.environ.get("TETHERNET_FMU", str(ROOT / "target" / "fmu" / "tethernet.fmu"))


def arguments(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("campaign", help="campaign TOML file")
    p.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://host:8786")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    p.add_argument("--out", default=str(ROOT / "out"), help="folder of the results and figures (default out/)")
    p.add_argument("--serial", action="store_true", help="run in this process, without Dask")
    p.add_argument("--limit", type=int, help="run at most this many of the missing runs")
    p.add_argument("--fresh", action="store_true", help="discard stored results of this campaign")
    p.add_argument("--analyse-only", action="store_true", help="no runs: figures of the stored results")
    p.add_argument("--quiet", action="store_true", help="no progress bar, no table")
    p.add_argument("--fmu", default=FMU, help="the plant FMU (default target/fmu/tethernet.fmu or $TETHERNET_FMU)")
    return p.parse_args(argv)


def context(c, fmu_path):
    """What all runs share; scene keys go through the FMU's `scene.set`."""
    from fmpy import read_model_description

    fmu_path = os.path.abspath(fmu_path)
    md = read_model_description(fmu_path)
    params = {v.name for v in md.modelVariables if v.causality == "parameter"}
    unknown = sorted({v.key for s in c.studies for v in s.variations if v.kind == "parameter"} - params)
    if unknown:
        raise SystemExit(f"{c.path.name}: the FMU has no parameters {unknown} (it has {sorted(params)})")
    text = scene.base_text(fmu_path, c.base_scene)
    return run.Context(fmu_path, os.path.getmtime(fmu_path), c.base_scene, text, c.outputs)


def results_dir(c, out):
    return os.path.join(out, f"campaign_{c.name}.parquet")


def campaign(argv=None, client=None):
    """The CLI; `client` (tests) reuses a Dask client. Returns the result table."""
    a = arguments(argv)
    c = spec.load(a.campaign)
    os.makedirs(a.out, exist_ok=True)
    results = store.ResultStore(results_dir(c, a.out), c, fresh=a.fresh)
    if not a.analyse_only:
        run_missing(a, c, results, client)
    table = results.table()
    if not a.quiet:
        analyse.analyse(c, table, a.out)
    return table


def run_missing(a, c, results, client):
    ctx = context(c, a.fmu)
    todo = execute.pending(c, results, a.limit)
    t0 = time.perf_counter()
    if a.serial or not todo:
        done, failed = execute.execute(ctx, results, todo, quiet=a.quiet)
    elif client is not None:
        done, failed = execute.execute(ctx, results, todo, client, quiet=a.quiet)
    else:
        with execute.dask_client(a.scheduler, a.workers) as cl:
            done, failed = execute.execute(ctx, results, todo, cl, quiet=a.quiet)
    if not a.quiet:
        how = "serial" if a.serial else (a.scheduler or f"LocalCluster of {a.workers}")
        print(f"{c.name}: {done} runs ({failed} failed) of {c.size()} in {time.perf_counter() - t0:.1f} s wall ({how})")


if __name__ == "__main__":
    try:
        campaign()
    except KeyboardInterrupt:
        sys.exit("interrupted: the completed runs are stored; run the same command again to resume")
