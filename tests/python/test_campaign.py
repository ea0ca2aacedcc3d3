"""Campaigns on Dask (examples/campaign.py): the sampling, the same table on
a 2-worker LocalCluster as in-process, failed runs recorded, resume."""

import dataclasses
import os
import shutil
import sys

import numpy as np
import pyarrow.parquet as pq
import pytest
from conftest import ROOT

sys.path.insert(0, str(ROOT / "examples"))  # before the cluster starts: its workers inherit sys.path

import campaign as cli  # noqa: E402
from campaign_lib import spec  # noqa: E402

SMOKE = ROOT / "examples" / "campaigns" / "smoke.toml"
DEMO = ROOT / "examples" / "campaigns" / "iod_envelope.toml"


@pytest.fixture(scope="module")
def client():
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with Client(cluster) as c:
            yield c


def run_campaign(path, out, fmu, client=None, *extra):
    how = [] if client else ["--serial"]
    return cli.campaign([str(path), "--out", str(out), "--fmu", fmu, "--quiet", *how, *extra], client=client)


@pytest.fixture(scope="module")
def serial_out(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    return run_campaign(SMOKE, out, fmu_path), out


@pytest.fixture
def serial_smoke(serial_out):
    return serial_out[0]


def same_runs(a, b):
    """Equal tables but for the wall time (exact floats: the FMU is deterministic)."""
    return a.drop_columns(["wall_s"]).equals(b.drop_columns(["wall_s"]))


# sampling


def test_grids_multiply_and_studies_add(tmp_path):
    c = spec.load(SMOKE)
    assert c.size() == 16 and len(list(c.runs())) == 16
    two = write(
        tmp_path,
        """
        seed = 1
        [vary.tow]
        kind = "host"
        key = "tow_s"
        value = 1.0
        [study.a.vary.x]
        kind = "host"
        key = "close_delay_s"
        grid = [0.1, 0.2, 0.3]
        [study.a.vary.y]
        kind = "host"
        key = "winch_m_s"
        grid = [0.4, 0.8]
        [study.b]
        runs = 3
        [study.b.vary.z]
        kind = "parameter"
        key = "net.damping_ratio"
        grid = [0.1, 0.3]
        [study.b.vary.mu]
        kind = "scene"
        key = "contact.friction_mu"
        normal = [0.1, 0.01]
        """,
    )
    runs = list(spec.load(two).runs())
    assert [r.run_id for r in runs] == list(range(6 + 6))
    assert [r.study for r in runs] == ["a"] * 6 + ["b"] * 6
    # the first grid varies slowest
    assert [(r.host["close_delay_s"], r.host["winch_m_s"]) for r in runs[:6]] == [
        (0.1, 0.4), (0.1, 0.8), (0.2, 0.4), (0.2, 0.8), (0.3, 0.4), (0.3, 0.8)
    ]  # fmt: skip
    assert all(r.host["tow_s"] == 1.0 for r in runs)
    assert [r.parameters["net.damping_ratio"] for r in runs[6:]] == [0.1] * 3 + [0.3] * 3
    assert [r.repeat for r in runs[6:]] == [0, 1, 2] * 2
    assert len({r.scene["contact.friction_mu"] for r in runs[6:]}) == 6


def test_draws_depend_on_the_seed_and_the_run_id_only():
    a, b = list(spec.load(SMOKE).runs()), list(spec.load(SMOKE).runs())
    assert a == b
    lo, hi = 0.05, 0.2
    for r in a:
        assert r.values["friction_mu"] == np.random.default_rng([7, r.run_id]).uniform(lo, hi)
    mus = [r.values["friction_mu"] for r in a]
    assert len(set(mus)) == 16 and all(lo <= m <= hi for m in mus)
    other = dataclasses.replace(spec.load(SMOKE), seed=8)
    assert [r.values["friction_mu"] for r in other.runs()] != mus


def test_a_vector_key_is_the_value_along_a_unit_direction(tmp_path):
    c = spec.load(
        write(
            tmp_path,
            """
            [vary.d]
            kind = "scene"
            key = "target.initial.r_m"
            direction = [0.0, 2.0, 0.0]
            offset = [0.0, 0.8, 0.0]
            grid = [2.5]
            [vary.w]
            kind = "scene"
            key = "target.initial.omega_body_deg_s"
            direction = [1.0, -5.0, 1.0]
            value = 27.0
            """,
        )
    )
    (r,) = c.runs()
    assert r.scene["target.initial.r_m"] == [0.0, 3.3, 0.0]
    assert np.allclose(r.scene["target.initial.omega_body_deg_s"], np.array([1.0, -5.0, 1.0]) * 27.0 / np.sqrt(27.0))
    assert np.isclose(np.linalg.norm(r.scene["target.initial.omega_body_deg_s"]), 27.0)


@pytest.mark.parametrize(
    "body, says",
    [
        ('kind = "host"\nkey = "tow_s"\ngrid = [1.0]\nvalue = 2.0', "exactly one of"),
        ('kind = "host"\nkey = "warp_s"\nvalue = 2.0', "no host setting"),
        ('kind = "fmu"\nkey = "tow_s"\nvalue = 2.0', "kind"),
        ('kind = "scene"\nkey = "contact.friction_mu"\nuniform = [0.2, 0.1]', "lo <= hi"),
    ],
)
def test_a_wrong_variation_is_refused_naming_it(tmp_path, body, says):
    with pytest.raises(ValueError, match=says) as e:
        spec.load(write(tmp_path, "[vary.bad]\n" + body))
    assert "vary.bad" in str(e.value)


def test_the_tow_integrator_settings_are_checked():
    from campaign_lib.law import IMPLICIT_TOW, CaptureLaw

    assert CaptureLaw(**IMPLICIT_TOW).tow_method == 5
    for bad, says in [({"tow_method": 9}, "tow_method"), ({"tow_method": 2.5}, "tow_method"), ({"tow_step_s": -1e-3}, "tow_step_s")]:
        with pytest.raises(ValueError, match=says):
            CaptureLaw(**bad)
    # the smoke campaign's runs switch to it (their table is the same on the cluster)
    assert next(spec.load(SMOKE).runs()).host["tow_method"] == 5


def test_the_demo_campaign_loads_with_two_heat_map_studies():
    c = spec.load(DEMO)
    assert [len(s.grids()) for s in c.studies] == [2, 2]
    assert c.size() == sum(s.size() for s in c.studies) > 16


# execution


def test_the_cluster_gives_the_serial_table(fmu_path, client, serial_smoke, tmp_path):
    t = run_campaign(SMOKE, tmp_path, fmu_path, client)
    assert t.column("run_id").to_pylist() == list(range(16))
    assert all(t.column("ok").to_pylist()), t.column("error").to_pylist()
    assert same_runs(t, serial_smoke)
    # the runs differ: the grid reaches the scene and the host law
    captured = t.column("captured").to_pylist()
    assert 0 < sum(captured) < 16
    assert len(set(t.column("final_h_n_m_s").to_pylist())) == 16
    # and the table on disk is the one returned
    assert same_runs(pq.read_table(tmp_path / "campaign_smoke.parquet").sort_by("run_id"), t)


def test_figures_of_the_stored_results(fmu_path, serial_out, serial_smoke, tmp_path, capsys):
    shutil.copytree(serial_out[1] / "campaign_smoke.parquet", tmp_path / "campaign_smoke.parquet")
    t = cli.campaign([str(SMOKE), "--out", str(tmp_path), "--fmu", fmu_path, "--analyse-only"])
    assert same_runs(t, serial_smoke)
    for name in ("smoke", "peak_net_tension_n", "final_h_n_m_s"):
        assert (tmp_path / f"campaign_smoke_{name}.png").stat().st_size > 10_000
    out = capsys.readouterr().out
    assert "capture success, study smoke" in out and f"{sum(t.column('captured').to_pylist())}" in out


def test_a_failing_run_is_recorded_and_the_others_complete(fmu_path, client, tmp_path):
    c = write(
        tmp_path,
        """
        name = "failing"
        [vary.tow]
        kind = "host"
        key = "tow_s"
        value = 0.5
        [vary.mu]
        kind = "scene"
        key = "contact.friction_mu"
        grid = [0.1, -1.0]
        [vary.winch]
        kind = "host"
        key = "winch_m_s"
        grid = [0.8, -1.0]
        """,
    )
    t = run_campaign(c, tmp_path, fmu_path, client).to_pylist()
    assert [(r["mu"], r["winch"], r["ok"]) for r in t] == [
        (0.1, 0.8, True), (0.1, -1.0, False), (-1.0, 0.8, False), (-1.0, -1.0, False)
    ]  # fmt: skip
    assert t[0]["error"] is None and t[0]["t_impact_s"] > 0 and t[0]["ring_closed"]
    assert "host.winch_m_s must be > 0" in t[1]["error"]
    assert "contact.friction_mu" in t[2]["error"] and ">= 0" in t[2]["error"]  # the FMU's message names the key
    assert all(r["captured"] is None for r in t[1:])


def test_an_interrupted_campaign_resumes_with_the_missing_runs_only(fmu_path, client, serial_smoke, tmp_path):
    first = run_campaign(SMOKE, tmp_path, fmu_path, client, "--limit", "5")
    assert first.column("run_id").to_pylist() == [0, 1, 2, 3, 4]
    final = run_campaign(SMOKE, tmp_path, fmu_path, client)
    assert final.column("run_id").to_pylist() == list(range(16))
    # the first five were not run again: their rows (wall time too) are the stored ones
    assert final.slice(0, 5).equals(first)
    assert same_runs(final, serial_smoke)
    parts = sorted(os.listdir(tmp_path / "campaign_smoke.parquet"))
    assert sum(pq.read_table(tmp_path / "campaign_smoke.parquet" / p).num_rows for p in parts if p.endswith(".parquet")) == 16


def test_results_of_an_edited_campaign_are_not_resumed(fmu_path, tmp_path):
    c = tmp_path / "smoke.toml"
    c.write_text(SMOKE.read_text())
    run_campaign(c, tmp_path, fmu_path, None, "--limit", "1")
    c.write_text(SMOKE.read_text() + "\n# a comment changes no run\n")
    assert run_campaign(c, tmp_path, fmu_path, None, "--limit", "1").num_rows == 2
    c.write_text(SMOKE.read_text().replace("seed = 7", "seed = 8"))
    with pytest.raises(SystemExit, match="another version"):
        run_campaign(c, tmp_path, fmu_path, None, "--limit", "1")
    t = run_campaign(c, tmp_path, fmu_path, None, "--limit", "1", "--fresh")
    assert t.num_rows == 1


def write(folder, text):
    import textwrap

    path = folder / "campaign.toml"
    path.write_text(textwrap.dedent(text))
    return path


def test_scene_assignments_as_the_fmu_reads_them(fmu_path):
    from campaign_lib import scene

    text = scene.set_text({"contact.friction_mu": 0.2, "target.initial.omega_body_deg_s": [1.0, -5.0, 1e-5], "bullet[2].node": 110})
    assert text == "contact.friction_mu=0.2; target.initial.omega_body_deg_s=[1.0, -5.0, 1e-05]; bullet[2].node=110"
    with pytest.raises(ValueError, match="separates items"):
        scene.set_text({"orbit.epoch": "a;b"})
    base = scene.base_text(fmu_path, "iod")
    doc = scene.scene_doc(base, {"bullet[2].speed_m_s": 0.5, "net.closing.winch.max_speed_m_s": 1.0})
    assert doc["bullet"][2]["speed_m_s"] == 0.5 and doc["bullet"][1]["speed_m_s"] == 2.0
    assert doc["net"]["closing"]["winch"] == {"max_speed_m_s": 1.0}
