"""The capture animation (examples/animate.py) from a short series the FMU
writes: its loader agrees with meshio's reading of the files, the GIF has a
frame per instant and the net moves in it, the colours follow the tension."""

import sys
import xml.etree.ElementTree as ET

import meshio
import numpy as np
import pytest
from conftest import ROOT
from fmpy.fmi2 import FMU2Slave
from PIL import Image

sys.path.insert(0, str(ROOT / "examples"))
import animate  # noqa: E402

H = 0.05
T_END = 2.6  # the net touches the cube at about 2.25 s
INTERVAL = 0.2


def read(f):
    """meshio's grid of `f`; an empty grid (no contacts yet) as an empty mesh."""
    if 'NumberOfPoints="0"' in f.read_text():
        return meshio.Mesh(np.zeros((0, 3)), [])
    return meshio.read(f)


@pytest.fixture(scope="module")
def series(unzipped, model_description, tmp_path_factory):
    """The `iod` shot to T_END through the FMU, a frame per INTERVAL."""
    d = tmp_path_factory.mktemp("anim") / "series"
    md = model_description
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="anim")
    s.instantiate()
    s.setString([vr["scene"], vr["output.vtk_dir"]], ["iod", str(d)])
    s.setReal([vr["output.vtk_interval"]], [INTERVAL])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    for k in range(int(round(T_END / H))):
        s.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
    s.terminate()
    s.freeInstance()
    return d


def test_the_loader_agrees_with_meshio(series):
    frames = animate.load_series(series)
    entries = [(float(e.get("timestep")), e.get("name"), series / e.get("file")) for e in ET.parse(series / "tethernet.pvd").getroot().iter("DataSet")]
    times = sorted({t for t, _, _ in entries})
    assert len(times) == 14 and [f.t for f in frames] == times
    for f in frames:
        files = {n: p for t, n, p in entries if t == f.t}
        net, bodies, contacts = (read(files[n]) for n in ("net", "bodies", "contacts"))
        assert f.points.shape == net.points.shape and np.array_equal(f.points, net.points)
        assert np.array_equal(f.lines, net.cells_dict["line"])
        cls = net.cell_data_dict["class"]["line"].ravel()
        tension = net.cell_data_dict["tension_n"]["line"].ravel()
        assert np.array_equal(f.cls, cls) and np.array_equal(f.tension, tension)
        assert f.net_tension_max == tension[(cls >= 1) & (cls <= 3)].max()
        assert np.array_equal(f.mass, net.point_data["mass_kg"].ravel())
        hexes = bodies.cells_dict["hexahedron"]
        assert np.array_equal(f.boxes, bodies.points[hexes])
        assert list(f.box_body) == [0, 1]  # chaser, target; bullets have no box
        assert np.array_equal(f.contacts, contacts.points)
        if len(contacts.points):
            assert np.array_equal(f.contact_force, contacts.point_data["force_n"])
        # the four bullets: massless points at the net's corners, not the tether's chaser end
        assert len(f.bullets) == 4
        assert set(f.lines[cls == 1].ravel()) >= set(f.bullets)
    assert len(frames[0].contacts) == 0 and len(frames[-1].contacts) > 0, "the net reaches the cube"
    assert frames[-1].net_tension_max > 0.0


def test_frames_are_picked_as_asked(series):
    times = [t for t, _ in animate.collection(series)]
    assert animate.pick(times, every=3) == [0, 3, 6, 9, 12]
    assert animate.pick(times, max_frames=5) == [0, 3, 6, 10, 13]
    # dense to 1 s (every 0.2 s instant), then one per 0.5 s, and the last
    picked = [round(times[i], 6) for i in animate.pick(times, dense_until=1.0, dense_dt=0.2, sparse_dt=0.5)]
    assert picked == [0.0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.6, 2.0, 2.6]
    assert [f.t for f in animate.load_series(series, every=4)] == [times[i] for i in (0, 4, 8, 12)]


def test_the_gif_has_a_frame_per_instant_and_the_net_moves(series, tmp_path):
    frames = animate.load_series(series)
    out = tmp_path / "capture.gif"
    png = tmp_path / "still.png"
    animate.render(frames, out, fps=5, dpi=50, still=(2.4, png), events={"impact": 2.25, "tow": 3.0})
    with Image.open(out) as gif:
        assert gif.n_frames == len(frames) == 14
        assert gif.info["duration"] == 200  # ms at 5 fps
        pics = []
        for k in range(gif.n_frames):
            gif.seek(k)
            a = np.asarray(gif.convert("RGB"), dtype=np.int16)
            pics.append(a[a.shape[0] // 8 :])  # below the title (which shows the time)
    for k in range(1, len(pics)):
        assert np.abs(pics[k] - pics[k - 1]).sum() > 0, f"frame {k} shows what frame {k - 1} does"
    with Image.open(png) as still:
        assert still.format == "PNG" and still.size[0] > 500


def test_the_colours_follow_the_tension(series):
    frames = animate.load_series(series)
    norm = animate.tension_norm(frames)
    peak = max(f.tension.max() for f in frames)
    assert norm.vmax == peak and norm.vmin == pytest.approx(peak * 10.0**-animate.DECADES)
    t = np.array([0.0, norm.vmin, np.sqrt(norm.vmin * norm.vmax), norm.vmax])
    rgba = animate.tension_colours(t, norm)
    assert len({tuple(c) for c in rgba}) == 4, "slack, the scale's ends and its middle differ"
    assert tuple(rgba[0]) == pytest.approx(animate.colour_map().get_bad()), "slack is grey"
    # along the scale the colour runs monotonically through the colormap
    tt = np.geomspace(norm.vmin, norm.vmax, 50)
    v = np.asarray(norm(tt))
    assert np.all(np.diff(v) > 0) and v[0] == pytest.approx(0.0) and v[-1] == pytest.approx(1.0)
    cmap = animate.colour_map()
    assert np.allclose(animate.tension_colours(tt, norm), cmap(v))
