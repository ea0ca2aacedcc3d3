"""Shared fixtures of the host-side tests: the FMU path, variable lookup,
an FMU2Slave factory with a logger callback that records every message."""

from __future__ import annotations

import os
import pathlib
import shutil
from ctypes import byref

import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    calloc,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    free,
)
from fmpy.logging import addLoggerProxy

ROOT = pathlib.Path(__file__).resolve().parents[2]
REFERENCE = ROOT / "tests" / "python" / "reference"
PRESETS = ["deploy", "tug", "iod", "deorbit", "envisat", "envisat_conical"]


def fmu_file() -> pathlib.Path:
    """`target/fmu/tethernet.fmu` of this repo, or `$TETHERNET_FMU`."""
    return pathlib.Path(os.environ.get("TETHERNET_FMU", ROOT / "target" / "fmu" / "tethernet.fmu"))


@pytest.fixture(scope="session")
def fmu_path() -> str:
    path = fmu_file()
    if not path.is_file():
        pytest.fail(f"no FMU at {path}: run `make fmu` (or set TETHERNET_FMU)")
    return str(path)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return read_model_description(fmu_path)


@pytest.fixture(scope="session")
def vr(model_description):
    """Variable name -> value reference."""
    return {v.name: v.valueReference for v in model_description.modelVariables}


@pytest.fixture(scope="session")
def unzipped(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu")
    extract(fmu_path, str(d))
    yield str(d)
    shutil.rmtree(d, ignore_errors=True)


class Log:
    """Messages the FMU sent to the logger callback: (instance, status, category, message)."""

    def __init__(self):
        self.records: list[tuple[str, int, str, str]] = []

    def __call__(self, _env, instance, status, category, message):
        self.records.append(
            (
                (instance or b"").decode(errors="replace"),
                status,
                (category or b"").decode(errors="replace"),
                (message or b"").decode(errors="replace"),
            )
        )

    def text(self) -> str:
        return "\n".join(r[3] for r in self.records)

    def clear(self):
        self.records.clear()


def make_callbacks(log: Log) -> fmi2CallbackFunctions:
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(log)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    # the proxy formats the variadic message before Python sees it
    addLoggerProxy(byref(cb))
    return cb


@pytest.fixture
def new_slave(unzipped, model_description):
    """Factory: `new_slave(name) -> (slave, log)`, instantiated with logging on (unless `logging_on=False`); freed after the test."""
    made = []

    def make(name="tn", guid=None, log=None, logging_on=True):
        log = Log() if log is None else log
        cb = make_callbacks(log)
        s = FMU2Slave(
            guid=guid or model_description.guid,
            unzipDirectory=unzipped,
            modelIdentifier=model_description.coSimulation.modelIdentifier,
            instanceName=name,
        )
        s.instantiate(callbacks=cb, loggingOn=logging_on)
        s._test_callbacks = cb  # keep the ctypes callback alive
        made.append(s)
        return s, log

    yield make
    for s in made:
        if not getattr(s, "freed", False):
            s.freeInstance()


def free(slave):
    """Free an instance made by `new_slave` before the test ends."""
    slave.freeInstance()
    slave.freed = True


def load_csv(path):
    """A CSV with `#` header comments, then a names row, as a structured array."""
    import io

    import numpy as np

    lines = [ln for ln in pathlib.Path(path).read_text().splitlines() if not ln.startswith("#")]
    return np.genfromtxt(io.StringIO("\n".join(lines)), delimiter=",", names=True)
