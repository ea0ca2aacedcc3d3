"""Running a campaign's missing runs: in-process (serial) or on a Dask
cluster, streaming rows to the ResultStore in batches as they complete."""

import contextlib
import os
import sys
import tempfile
import time
import zipfile

from .run import run_one

HERE = os.path.dirname(os.path.abspath(__file__))


def pending(campaign, store, limit=None):
    """The runs not yet stored, by run id; at most `limit` of them."""
    done = store.done_ids()
    todo = [s for s in campaign.runs() if s.run_id not in done]
    return todo if limit is None else todo[:limit]


def execute(ctx, store, todo, client=None, flush_every=8, flush_s=10.0, quiet=False):
    """Run `todo`, storing each row; returns (done, failed) counts."""
    batch = Batch(store, flush_every, flush_s)
    bar = progress(len(todo), quiet)
    failed = 0
    try:
        rows = run_serial(ctx, todo) if client is None else run_dask(client, ctx, todo)
        for row in rows:
            batch.add(row)
            failed += not row["ok"]
            bar.set_postfix(failed=failed, refresh=False)
            bar.update()
    finally:
        batch.flush()
        bar.close()
    return len(todo), failed


def run_serial(ctx, todo):
    for spec in todo:
        yield run_one(ctx, spec)


def run_dask(client, ctx, todo):
    """Rows as the runs complete; a run whose worker died is a failed row too."""
    from distributed import as_completed

    shared = client.scatter(ctx, broadcast=True)
    futures = {client.submit(run_one, shared, s, pure=False, key=f"run-{s.run_id}"): s for s in todo}
    try:
        for fut in as_completed(futures):
            if fut.status == "finished":
                yield fut.result()
            else:
                yield lost_row(futures[fut], fut.exception())
            fut.release()
    finally:
        client.cancel(list(futures))


def lost_row(spec, exc):
    return {"run_id": spec.run_id, "study": spec.study, "repeat": spec.repeat, **spec.values, "ok": False, "error": f"{type(exc).__name__}: {exc}"}


class Batch:
    """Rows flushed as one part file every `every` rows or `seconds`."""

    def __init__(self, store, every, seconds):
        self.store, self.every, self.seconds = store, every, seconds
        self.rows, self.since = [], time.monotonic()

    def add(self, row):
        self.rows.append(row)
        if len(self.rows) >= self.every or time.monotonic() - self.since >= self.seconds:
            self.flush()

    def flush(self):
        self.store.write(self.rows)
        self.rows, self.since = [], time.monotonic()


def progress(total, quiet):
    from tqdm import tqdm

    # disable=None: off when stderr is not a terminal
    return tqdm(total=total, unit="run", disable=True if quiet else None, file=sys.stderr, smoothing=0.1)


@contextlib.contextmanager
def dask_client(scheduler=None, workers=2):
    """A client of the cluster at `scheduler`, or of a LocalCluster of `workers` processes (1 thread each)."""
    from distributed import Client, LocalCluster

    if scheduler:
        with Client(scheduler) as client:
            upload_code(client)
            yield client
        return
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            yield client


def upload_code(client):
    """Workers of a remote cluster import campaign_lib from a zip the client sends."""
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "campaign_lib.zip")
        with zipfile.ZipFile(path, "w") as z:
            for name in sorted(os.listdir(HERE)):
                if name.endswith(".py"):
                    z.write(os.path.join(HERE, name), f"campaign_lib/{name}")
        client.upload_file(path)
