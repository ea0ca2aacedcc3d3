"""The ParaView time series, read back with meshio: the FMU's
`output.vtk_dir` and the CLI's `--vtk` write what the outputs say."""

import subprocess
import xml.etree.ElementTree as ET

import meshio
import numpy as np
from conftest import ROOT
from test_slave import H, start

CLI = ROOT / "target" / "release" / "tethernet"


def collection(d):
    """(time, part name, file) of each DataSet of the collection in `d`."""
    root = ET.parse(d / "tethernet.pvd").getroot()
    return [(float(e.get("timestep")), e.get("name"), d / e.get("file")) for e in root.iter("DataSet")]


def read(f):
    """meshio's grid of `f`; an empty grid (no contacts yet), which meshio
    cannot read, as an empty mesh."""
    if 'NumberOfPoints="0"' in f.read_text():
        return meshio.Mesh(np.zeros((0, 3)), [])
    return meshio.read(f)


def by_time(entries):
    out = {}
    for t, name, f in entries:
        out.setdefault(t, {})[name] = read(f)
    return out


def test_the_fmu_writes_a_frame_per_interval_that_matches_its_outputs(new_slave, vr, tmp_path):
    s, log = new_slave()
    d = tmp_path / "series"
    start(s, vr, scene="iod", strings={"output.vtk_dir": str(d)}, reals={"output.vtk_interval": 0.5})
    names = ["rel.r_lvlh[1]", "rel.r_lvlh[2]", "rel.r_lvlh[3]", "net.tension_max"]
    outputs = {}
    t = 0.0
    for k in range(int(round(2.6 / H))):
        s.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        t = (k + 1) * H
        outputs[round(t, 9)] = s.getReal([vr[n] for n in names]) + s.getInteger([vr["contact.count"]])
    frames = by_time(collection(d))
    assert sorted(frames) == [0.0, 0.5, 1.0, 1.5, 2.0, 2.5], sorted(frames)
    for t, parts in frames.items():
        assert set(parts) == {"net", "bodies", "contacts"}
        net, bodies, contacts = parts["net"], parts["bodies"], parts["contacts"]
        assert net.cells_dict["line"].shape[1] == 2 and bodies.cells_dict["hexahedron"].shape[1] == 8
        if t == 0.0:
            continue
        rx, ry, rz, tension_max, count = outputs[round(t, 9)]
        # the target is body 1; its box centre is where the outputs put it
        target = bodies.cell_data_dict["body_id"]["hexahedron"].ravel() == 1
        corners = bodies.points[bodies.cells_dict["hexahedron"][target][0]]
        assert np.allclose(corners.mean(axis=0), [rx, ry, rz], atol=1e-12)
        cls = net.cell_data_dict["class"]["line"].ravel()
        tension = net.cell_data_dict["tension_n"]["line"].ravel()
        assert tension[(cls >= 1) & (cls <= 3)].max() == tension_max
        assert len(contacts.points) == count
    assert len(frames[2.5]["contacts"].points) > 0, "the net touches the cube by 2.5 s"


def test_a_series_that_cannot_be_written_warns_and_the_run_goes_on(new_slave, vr, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    s, log = new_slave()
    start(s, vr, scene="tug", strings={"output.vtk_dir": str(blocker / "series")}, reals={"thrust": 100.0})
    assert s.fmi2DoStep(s.component, 0.0, H, 1) == 1  # fmi2Warning
    assert "output.vtk_dir" in log.text() and "series stops" in log.text()
    log.clear()
    for k in range(1, 4):
        assert s.fmi2DoStep(s.component, k * H, H, 1) == 0
    assert "output.vtk_dir" not in log.text(), "warned once"
    assert s.getReal([vr["tether.tension"]])[0] > 0.0, "the tug still pulls"


def test_the_cli_series_reads_back_with_its_cell_data(tmp_path):
    d = tmp_path / "cli"
    csv = tmp_path / "run.csv"
    cmd = [str(CLI), "run", "deploy", "--until", "0.2", "--every", "0.1", "--vtk", str(d), "--out", str(csv), "--columns", "time_s,knot[0],knot[60]"]
    subprocess.run(cmd, check=True, capture_output=True)
    entries = collection(d)
    assert [t for t, n, _ in entries if n == "net"] == [0.0, 0.1, 0.2]
    rows = np.loadtxt(csv, delimiter=",", skiprows=1)
    for (t, name, f), row in zip([e for e in entries if e[1] == "net"], rows):
        net = meshio.read(f)
        assert set(net.point_data) == {"velocity_m_s", "mass_kg"}
        assert set(net.cell_data) == {"tension_n", "strain", "class", "slack"}
        # the CSV's knots are points of the grid, bit for bit
        for knot in (row[1:4], row[4:7]):
            assert (np.abs(net.points - knot).max(axis=1) == 0).any(), knot
        # the four bullets' attachment points carry no lumped mass of their own
        assert (net.point_data["mass_kg"] == 0).sum() == 4
        slack = net.cell_data["slack"][0] == 1
        assert np.all(net.cell_data["tension_n"][0][slack] == 0.0)
