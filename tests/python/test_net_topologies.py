"""The IOD pieces of examples/net_topologies.py (the paper's section 4.2
comparison): the measures' geometry on known shapes, the cone the example
builds by `scene.set` on `iod` (8 bullets, the knot numbering its measures
rely on), and a short capture of each net (the ring closes around the cube,
which the net then covers and encloses). About 10 s."""

import math
import sys

import numpy as np
import pytest
from conftest import ROOT

sys.path.insert(0, str(ROOT / "examples"))
import animate  # noqa: E402
import net_topologies as nt  # noqa: E402


def cube_mesh(half, n):
    """Vertices and triangles of a closed cube surface, n cells a side."""
    verts, tris = [], []
    g = np.linspace(-half, half, n + 1)
    for axis in range(3):
        for sign in (-1.0, 1.0):
            base = len(verts)
            for a in g:
                for b in g:
                    p = [0.0, 0.0, 0.0]
                    p[axis], p[(axis + 1) % 3], p[(axis + 2) % 3] = sign * half, a, b
                    verts.append(p)
            for i in range(n):
                for j in range(n):
                    k = base + i * (n + 1) + j
                    tris += [[k, k + 1, k + n + 2], [k, k + n + 2, k + n + 1]]
    return np.array(verts), np.array(tris)


def test_enclosure_of_a_closed_bag_a_plane_and_nothing():
    verts, tris = cube_mesh(1.0, 4)
    assert nt.enclosure([0.1, -0.2, 0.3], verts, tris) == 1.0
    plane = nt.Net("planar", 200.0, 10.0, ())
    n = round(plane.size_m / plane.mesh_m) + 1
    r, c = np.divmod(np.arange(n * n), n)
    pts = np.stack([(c - (n - 1) / 2) * 10.0, np.full(n * n, 1.0), (r - (n - 1) / 2) * 10.0], 1)
    assert abs(nt.enclosure([0.0, 0.0, 0.0], pts, plane.triangles()) - 0.5) < 0.01  # a plane 1 m away, 100 m each way: 0.497
    assert nt.enclosure([0.0, 5.0, 0.0], pts, plane.triangles()) > 0.45  # from the other side too
    assert nt.enclosure([0.0, 0.0, 0.0], verts + [10.0, 0.0, 0.0], tris) < 0.01  # a small bag far away


def test_box_samples_cover_the_faces_with_their_area():
    hexa = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0], [0, 0, 3], [2, 0, 3], [2, 1, 3], [0, 1, 3]], float)
    pts, w = nt.box_samples(hexa[None], 0.25)
    assert math.isclose(w.sum(), 2 * (2 * 1 + 1 * 3 + 2 * 3))
    on_face = np.isclose(pts, 0.0) | np.isclose(pts, [2.0, 1.0, 3.0])
    assert on_face.any(axis=1).all()


def test_cone_triangles_close_the_surface_from_mouth_to_apex():
    cone = nt.IOD_CONE
    tris = cone.triangles()
    assert tris.shape == ((cone.rings - 1) * cone.meridians * 2 + cone.meridians, 3)
    assert tris.max() == cone.knots - 1  # the apex
    assert len(np.unique(tris)) == cone.knots
    assert math.isclose(cone.spans_m(), 2.0 * math.sin(math.pi / 32) * 32 / 8)


@pytest.fixture(scope="module")
def captures(unzipped, model_description, tmp_path_factory):
    """The IOD planar and conical nominal cases up to 1 s into the tow, and their measures."""
    out = {}
    for topo in ("planar", "conical"):
        case = nt.Case("iod", topo)
        s = nt.setup(case, iod_tow_s=1.0)
        d = tmp_path_factory.mktemp(topo) / "series"
        run = nt.simulate(case, s, unzipped, model_description, d)
        first = animate.load_frame(*animate.collection(d)[0])
        out[topo] = (s, run, nt.measure(case, s, run, d)[0], first)
    return out


def test_the_cone_has_eight_bullets_on_its_mouth_and_the_apex_on_the_tether(captures):
    s, _, _, f = captures["conical"]
    assert len(f.bullets) == 8
    knots = s.net.knot_points(f)
    apex = knots[-1]
    assert any(np.allclose(f.points[i], apex) for i in np.unique(f.lines[f.cls == 0]))  # the tether holds the apex
    mouth = knots[: s.net.meridians]
    assert np.allclose(mouth[list(s.net.bullets)], f.points[f.bullets])  # bullets on meridians 0, 4, ..., 28
    axis = np.array([0.0, 1.0, 0.0])
    assert (mouth @ axis > apex @ axis).all()  # the mouth flies first


@pytest.mark.parametrize("topo", ["planar", "conical"])
def test_the_ring_closes_and_the_net_covers_the_cube(captures, topo):
    s, run, m, _ = captures[topo]
    assert run["error"] is None
    assert 2.0 < m["t_first_contact_s"] < 2.5  # 2.5 m at about 1.1-1.2 m/s of the net's front
    assert m["ring_closed"] and m["captured"], m
    assert m["wrap_closed"] > 0.9 and m["enclosure_closed"] > 0.85, m
    assert m["reeled_m"] == pytest.approx([s.law.reel_m] * len(s.net.bullets))
