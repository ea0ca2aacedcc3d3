#!/usr/bin/env python3
"""An animation of a capture from the ParaView time series tethernet writes
(the FMU's `output.vtk_dir`, the CLI's `--vtk DIR`), headless (matplotlib
Agg): a GIF (matplotlib's PillowWriter), or an MP4 when OUT_FILE ends in
.mp4 and ffmpeg is on the PATH.

Each frame has two panels, both in the chaser's LVLH axes relative to the
chaser (x toward the Earth, y along-track = V-bar, z = -orbit normal):
- left, the view from the chaser: a perspective 3D view looking along +y
  (V-bar) towards the target;
- right, the side view: the y-z plane seen from the Earth (along -x; y to
  the right, z up as in the left panel), where the tow line drifts.
Threads are coloured by tension on a log scale (colorbar; slack threads,
tension 0, light grey), the closing ring drawn thicker under the perimeter
it runs along, the target's box as translucent faces (left) and both boxes
as wireframes (right), the bullets as black triangles, the contacts as red
dots; the title gives the time, the phase (when known), the largest net
tension and the number of contacts. The axis limits are fixed over
the animation (from all its frames), with equal aspect.

  python examples/animate.py SERIES_DIR OUT_FILE [--fps N] [--every K] [--max-frames M]
      [--dense-until T --dense-dt DT --sparse-dt DT2] [--still T PNG]

Frames: all of the series', or every K-th, or (with --dense-until) one per
DT until T s and one per DT2 after; at most M (evenly thinned).
"""

from __future__ import annotations

import argparse
import pathlib
import shutil
import sys
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import animation, colors  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from PIL import Image  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection  # noqa: E402

NET_CLASSES = (1, 2, 3)  # the net's own threads (net.tension_max)
RING = 4
# VTK hexahedron: corners 0-3 one face, 4-7 the opposite one
HEX_FACES = np.array([[0, 1, 2, 3], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]])
HEX_EDGES = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [4, 5], [5, 6], [6, 7], [7, 4], [0, 4], [1, 5], [2, 6], [3, 7]])
BODY_COLOURS = {0: "tab:blue", 1: "tab:orange"}  # chaser, target
CMAP = "plasma"
ELEV, AZIM, FOCAL, ZOOM = 7.0, -98.0, 1.0, 1.2  # the view from the chaser
DECADES = 4  # the log colour scale spans this many decades below the peak tension


@dataclass
class Frame:
    """One instant of the series: positions relative to the chaser in its
    LVLH axes [m], tensions [N]."""

    t: float
    points: np.ndarray  # (N, 3): free nodes, then attachment points
    velocity: np.ndarray  # (N, 3) [m/s]
    mass: np.ndarray  # (N,) [kg]; attachment points 0
    lines: np.ndarray  # (M, 2) point indices of each segment
    tension: np.ndarray  # (M,) [N]
    strain: np.ndarray  # (M,)
    cls: np.ndarray  # (M,) 0 tether, 1 perimeter, 2 median, 3 other, 4 ring
    slack: np.ndarray  # (M,) 1 = no tension
    boxes: np.ndarray  # (B, 8, 3) corners, VTK hexahedron order
    box_body: np.ndarray  # (B,) model body index (chaser 0, target 1)
    contacts: np.ndarray  # (C, 3) points under the contacts
    contact_force: np.ndarray  # (C, 3) [N]

    @property
    def bullets(self) -> np.ndarray:
        """Indices of the bullets' attachment points: massless points that
        are no tether end (the tether's chaser end is massless too)."""
        tether_ends = np.unique(self.lines[self.cls == 0])
        idx = np.flatnonzero(self.mass == 0.0)
        return idx[~np.isin(idx, tether_ends)]

    @property
    def net_tension_max(self) -> float:
        """Largest tension of the net's threads (classes 1-3) [N], as the output `net.tension_max`."""
        sel = np.isin(self.cls, NET_CLASSES)
        return float(self.tension[sel].max()) if sel.any() else 0.0


def read_vtu(path) -> dict:
    """Arrays of an ASCII VTK XML UnstructuredGrid as {section: {name: array}}
    (sections PointData, CellData, Points, Cells), each reshaped to
    (n, NumberOfComponents) when that is above 1. Empty grids give empty arrays."""
    root = ET.parse(path).getroot()
    out = {}
    piece = root.find("UnstructuredGrid/Piece")
    for section in piece:
        arrays = {}
        for da in section.iter("DataArray"):
            kind = np.int64 if da.get("type", "").startswith(("Int", "UInt")) else np.float64
            a = np.array((da.text or "").split(), dtype=kind)
            k = int(da.get("NumberOfComponents", "1"))
            arrays[da.get("Name")] = a.reshape(-1, k) if k > 1 else a
        out[section.tag] = arrays
    return out


def collection(series_dir) -> list[tuple[float, dict]]:
    """The series' instants, sorted: (time, {part name: file path}) from its tethernet.pvd."""
    d = pathlib.Path(series_dir)
    by_t = {}
    for e in ET.parse(d / "tethernet.pvd").getroot().iter("DataSet"):
        by_t.setdefault(float(e.get("timestep")), {})[e.get("name")] = d / e.get("file")
    return sorted(by_t.items())


def load_frame(t: float, files: dict) -> Frame:
    """One Frame from its net, bodies and contacts files."""
    net, bodies, contacts = (read_vtu(files[n]) for n in ("net", "bodies", "contacts"))
    hexes = bodies["Cells"]["connectivity"].reshape(-1, 8)
    cp = contacts["Points"]["points"].reshape(-1, 3)
    return Frame(
        t=t,
        points=net["Points"]["points"].reshape(-1, 3),
        velocity=net["PointData"]["velocity_m_s"].reshape(-1, 3),
        mass=net["PointData"]["mass_kg"].astype(float),
        lines=net["Cells"]["connectivity"].reshape(-1, 2),
        tension=net["CellData"]["tension_n"].astype(float),
        strain=net["CellData"]["strain"].astype(float),
        cls=net["CellData"]["class"].astype(int),
        slack=net["CellData"]["slack"].astype(int),
        boxes=bodies["Points"]["points"].reshape(-1, 3)[hexes] if hexes.size else np.zeros((0, 8, 3)),
        box_body=bodies["CellData"].get("body_id", np.zeros(0, dtype=np.int64)).astype(int),
        contacts=cp,
        contact_force=contacts["PointData"].get("force_n", np.zeros((0, 3))).reshape(-1, 3),
    )


def pick(times, every=1, dense_until=None, dense_dt=0.1, sparse_dt=2.0, max_frames=None) -> list[int]:
    """Indices of the instants to show: every `every`-th; or, with
    `dense_until`, the first instant at or after each multiple of `dense_dt`
    up to `dense_until`, then one per `sparse_dt`, and the last; at most
    `max_frames` (evenly thinned, the first and last kept)."""
    times = np.asarray(times, dtype=float)
    if dense_until is None:
        idx = list(range(0, len(times), max(1, every)))
    else:
        marks = list(np.arange(0.0, dense_until + 1e-9, dense_dt))
        marks += list(np.arange(dense_until + sparse_dt, times[-1] + 1e-9, sparse_dt))
        idx = sorted({int(np.searchsorted(times, m - 1e-9)) for m in marks if m <= times[-1] + 1e-9} | {len(times) - 1})
    if max_frames is not None and len(idx) > max_frames:
        idx = [idx[int(round(k))] for k in np.linspace(0, len(idx) - 1, max_frames)]
    return idx


def load_series(series_dir, **selection) -> list[Frame]:
    """The series' frames (all, or those `pick(times, **selection)` keeps; only those files are read)."""
    entries = collection(series_dir)
    idx = pick([t for t, _ in entries], **selection) if selection else range(len(entries))
    return [load_frame(*entries[i]) for i in idx]


def tension_norm(frames, decades=DECADES) -> colors.LogNorm:
    """Log colour scale from the peak thread tension over `frames` down `decades` decades."""
    vmax = max((float(f.tension.max()) for f in frames if f.tension.size), default=1.0)
    vmax = vmax if vmax > 0.0 else 1.0
    return colors.LogNorm(vmin=vmax * 10.0**-decades, vmax=vmax, clip=False)


def colour_map():
    """The thread colormap: tensions below the scale in its lowest colour,
    slack threads (mapped as NaN) light grey."""
    cmap = plt.get_cmap(CMAP)
    return cmap.with_extremes(under=cmap(0.0), bad="0.8")


def tension_colours(tension, norm, cmap=None) -> np.ndarray:
    """RGBA (n, 4) of each tension [N]: `cmap(norm(T))`, light grey for slack threads (T <= 0)."""
    cmap = colour_map() if cmap is None else cmap
    t = np.asarray(tension, dtype=float)
    return cmap(norm(np.where(t > 0.0, t, np.nan)))


def limits(frames, pad=0.2, chaser=True) -> np.ndarray:
    """(3, 2) axis limits [m] holding every point, box (the chaser's only
    if `chaser`) and contact of `frames`, `pad` beyond them."""
    pts = [f.points for f in frames] + [f.boxes[(f.box_body != 0) | chaser].reshape(-1, 3) for f in frames] + [f.contacts for f in frames]
    allp = np.concatenate([p for p in pts if len(p)])
    return np.stack([allp.min(axis=0) - pad, allp.max(axis=0) + pad], axis=1)


class Figure:
    """The two-panel figure and its artists, updated frame by frame."""

    def __init__(self, frames, norm=None, events=None, dpi=90, size=(11.0, 5.4)):
        self.norm = tension_norm(frames) if norm is None else norm
        self.cmap = colour_map()
        self.events = events or {}
        self.fig = plt.figure(figsize=size, dpi=dpi)
        ax3 = self.fig.add_axes([-0.02, 0.05, 0.56, 0.84], projection="3d")
        ax2 = self.fig.add_axes([0.57, 0.1, 0.32, 0.78])
        cax = self.fig.add_axes([0.915, 0.12, 0.015, 0.74])
        self.ax3, self.ax2 = ax3, ax2
        lim = limits(frames, chaser=False)  # the view from the chaser leaves it out
        half = (lim[[0, 2], 1] - lim[[0, 2], 0]).max() / 2.0  # x and z (across the view) alike
        lim[[0, 2]] = lim[[0, 2]].mean(axis=1)[:, None] + [-half, half]
        ax3.set_xlim(*lim[0])
        ax3.set_ylim(*lim[1])
        ax3.set_zlim(*lim[2])
        ax3.set_box_aspect(tuple(lim[:, 1] - lim[:, 0]), zoom=ZOOM)  # equal scale on the three axes
        ax3.set_proj_type("persp", focal_length=FOCAL)
        ax3.view_init(elev=ELEV, azim=AZIM)  # behind the chaser (-y), looking along +y (V-bar)
        ax3.set_xlabel("x, to Earth [m]", labelpad=-6)
        ax3.set_ylabel("y, V-bar [m]", labelpad=-6)
        ax3.set_zlabel("z [m]", labelpad=-6)
        ax3.tick_params(labelsize=7, pad=-2)
        ax3.text2D(0.5, 0.98, "from the chaser, along +V-bar (chaser not drawn)", transform=ax3.transAxes, ha="center", fontsize=10)
        lim = limits(frames)
        ax2.set_xlim(*lim[1])
        ax2.set_ylim(*lim[2])
        ax2.set_aspect("equal", adjustable="box")
        ax2.set_xlabel("y, V-bar [m]")
        ax2.set_ylabel("z [m]")
        ax2.set_title("side view: the y-z plane, seen from the Earth", fontsize=10)
        ax2.grid(True, alpha=0.3)
        sm = plt.cm.ScalarMappable(norm=self.norm, cmap=self.cmap)
        cb = self.fig.colorbar(sm, cax=cax, extend="min")
        cb.set_label("thread tension [N], log scale; light grey: slack")
        self.title = self.fig.suptitle("", fontsize=12)

        # artists: the ring (thick) under the other threads, boxes, bullets, contacts
        self.ring3 = ax3.add_collection3d(Line3DCollection([], linewidths=2.6, alpha=0.7), autolim=False)
        self.lines3 = ax3.add_collection3d(Line3DCollection([], linewidths=0.9), autolim=False)
        self.boxes3 = ax3.add_collection3d(Poly3DCollection([], linewidths=0.8, alpha=0.15), autolim=False)
        (self.bullets3,) = ax3.plot([], [], [], "k^", ms=4, label="bullets")
        (self.contacts3,) = ax3.plot([], [], [], "o", color="red", ms=2.5, label="contacts")
        self.ring2 = ax2.add_collection(LineCollection([], linewidths=2.6, alpha=0.7), autolim=False)
        self.lines2 = ax2.add_collection(LineCollection([], linewidths=0.9), autolim=False)
        self.boxes2 = ax2.add_collection(LineCollection([], linewidths=1.0), autolim=False)
        (self.bullets2,) = ax2.plot([], [], "k^", ms=4, label="bullets")
        (self.contacts2,) = ax2.plot([], [], "o", color="red", ms=2.5, label="contacts")
        ax2.plot([], [], "-", color="0.4", lw=2.6, alpha=0.7, label="closing ring")
        ax2.legend(loc="lower left", fontsize=7, framealpha=0.7)

    def phase(self, t):
        """The capture phase at t, from `events` (the times of 'impact',
        'close' (the winches start) and 'tow', those known; 'thrust_n')."""
        ti, tc, tt = (self.events.get(k) for k in ("impact", "close", "tow"))
        if tt is not None and t >= tt:
            return f"towing at {self.events.get('thrust_n', 15.0):g} N"
        if tc is not None and t >= tc:
            return "closing the ring"
        if ti is not None and t >= ti:
            return "net on the target"
        return "net in flight" if self.events else ""

    def draw(self, f: Frame):
        """Show frame `f`."""
        seg = f.points[f.lines]  # (M, 2, 3)
        rgba = tension_colours(f.tension, self.norm, self.cmap)
        ring = f.cls == RING
        self.ring3.set_segments(seg[ring])
        self.ring3.set_color(rgba[ring])
        self.lines3.set_segments(seg[~ring])
        self.lines3.set_color(rgba[~ring])
        self.ring2.set_segments(seg[ring][:, :, [1, 2]])
        self.ring2.set_color(rgba[ring])
        self.lines2.set_segments(seg[~ring][:, :, [1, 2]])
        self.lines2.set_color(rgba[~ring])
        bc = [BODY_COLOURS.get(int(b), "tab:gray") for b in f.box_body]
        away = f.box_body != 0  # the view from the chaser leaves it out
        self.boxes3.set_verts([c for box in f.boxes[away] for c in box[HEX_FACES]])
        self.boxes3.set_facecolor([c for c, a in zip(bc, away) if a for _ in HEX_FACES])
        self.boxes3.set_edgecolor([c for c, a in zip(bc, away) if a for _ in HEX_FACES])
        self.boxes2.set_segments([e for box in f.boxes for e in box[HEX_EDGES][:, :, [1, 2]]])
        self.boxes2.set_color([c for c in bc for _ in HEX_EDGES])
        b = f.points[f.bullets]
        self.bullets3.set_data_3d(b[:, 0], b[:, 1], b[:, 2])
        self.bullets2.set_data(b[:, 1], b[:, 2])
        c = f.contacts
        self.contacts3.set_data_3d(c[:, 0], c[:, 1], c[:, 2])
        self.contacts2.set_data(c[:, 1], c[:, 2])
        phase = self.phase(f.t)
        self.title.set_text(
            f"t = {f.t:7.2f} s" + (f"   {phase}" if phase else "") + f"   net max {f.net_tension_max:.2f} N, {len(c)} contacts"
        )

    def close(self):
        plt.close(self.fig)


class GifWriter(animation.PillowWriter):
    """matplotlib's PillowWriter keeping each frame as the palette image
    Pillow's GIF encoder would make of it anyway: a third of the memory."""

    def grab_frame(self, **savefig_kwargs):
        super().grab_frame(**savefig_kwargs)
        if self._frames[-1].mode == "RGB":
            self._frames[-1] = self._frames[-1].convert("P", palette=Image.Palette.ADAPTIVE)


def render(frames, out, fps=10, events=None, dpi=90, still=None) -> pathlib.Path:
    """Write the animation of `frames` to `out` (.gif with PillowWriter;
    .mp4 with ffmpeg, which must be on the PATH). `still` = (t, png path):
    also save the first frame at or after t as a PNG. Returns `out`."""
    out = pathlib.Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig = Figure(frames, events=events, dpi=dpi)
    try:
        if out.suffix.lower() == ".mp4":
            if shutil.which("ffmpeg") is None:
                raise RuntimeError("no ffmpeg on the PATH: write a .gif")
            writer = animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])
        else:
            writer = GifWriter(fps=fps)
        with writer.saving(fig.fig, str(out), dpi):
            for f in frames:
                fig.draw(f)
                writer.grab_frame()
        if still is not None:
            t, png = still
            k = next((i for i, f in enumerate(frames) if f.t >= t - 1e-9), len(frames) - 1)
            fig.draw(frames[k])
            fig.fig.savefig(png, dpi=dpi * 1.2)
    finally:
        fig.close()
    return out


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("series_dir")
    p.add_argument("out_file", help=".gif, or .mp4 (ffmpeg)")
    p.add_argument("--fps", type=float, default=10.0)
    p.add_argument("--every", type=int, default=1, help="every K-th instant of the series")
    p.add_argument("--max-frames", type=int, default=None)
    p.add_argument("--dense-until", type=float, default=None, help="one frame per --dense-dt until this time [s], then one per --sparse-dt")
    p.add_argument("--dense-dt", type=float, default=0.1)
    p.add_argument("--sparse-dt", type=float, default=2.0)
    p.add_argument("--still", nargs=2, metavar=("T", "PNG"), help="also save the frame at T s as a PNG")
    p.add_argument("--dpi", type=int, default=90)
    a = p.parse_args(argv)
    t0 = time.time()
    sel = dict(every=a.every, max_frames=a.max_frames)
    if a.dense_until is not None:
        sel.update(dense_until=a.dense_until, dense_dt=a.dense_dt, sparse_dt=a.sparse_dt)
    frames = load_series(a.series_dir, **sel)
    t1 = time.time()
    still = (float(a.still[0]), a.still[1]) if a.still else None
    render(frames, a.out_file, fps=a.fps, dpi=a.dpi, still=still)
    print(f"{a.out_file}: {len(frames)} frames, t = {frames[0].t:g}..{frames[-1].t:g} s (read {t1 - t0:.1f} s, render {time.time() - t1:.1f} s)")


if __name__ == "__main__":
    sys.exit(main())
