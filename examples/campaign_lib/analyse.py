"""Figures of a campaign's results: a heat map of the capture success
fraction for every study that varies two grids, histograms of the peak net
thread tension and of the final |h| of the target, and a printed table."""

import os

import numpy as np


def analyse(campaign, table, out_dir):
    """Write the figures, print the table; returns the figure paths."""
    import matplotlib

    matplotlib.use("Agg")
    rows = table.to_pylist()
    paths = []
    for s in campaign.studies:
        grids = s.grids()
        mine = [r for r in rows if r["study"] == s.name]
        if len(grids) == 2 and "captured" in campaign.outputs and mine:
            paths.append(heat_map(campaign, s, grids, mine, out_dir))
            print_cells(s, grids, mine)
    for column, label in (("peak_net_tension_n", "peak net thread tension [N]"), ("final_h_n_m_s", "final |h| of the target [N m s]")):
        if column in campaign.outputs:
            paths.append(histogram(campaign, rows, column, label, out_dir))
    print_summary(campaign, rows)
    return paths


def success_grid(grids, rows):
    """Fraction of captured runs per cell (rows: first grid, columns: second); NaN where no run ended ok."""
    xs, ys = grids[0].arg, grids[1].arg
    frac = np.full((len(ys), len(xs)), np.nan)
    for i, y in enumerate(ys):
        for j, x in enumerate(xs):
            cell = [r for r in rows if r[grids[0].name] == x and r[grids[1].name] == y]
            if cell:
                frac[i, j] = np.mean([bool(r.get("captured")) for r in cell])
    return frac


def heat_map(campaign, s, grids, rows, out_dir):
    import matplotlib.pyplot as plt

    frac = success_grid(grids, rows)
    fig, ax = plt.subplots(figsize=(1.2 * len(grids[0].arg) + 2.5, 0.9 * len(grids[1].arg) + 1.8))
    im = ax.imshow(frac, origin="lower", cmap="RdYlGn", vmin=0.0, vmax=1.0, aspect="auto")
    ax.set_xticks(range(len(grids[0].arg)), [label(x) for x in grids[0].arg])
    ax.set_yticks(range(len(grids[1].arg)), [label(y) for y in grids[1].arg])
    ax.set_xlabel(f"{grids[0].name} ({grids[0].key})")
    ax.set_ylabel(f"{grids[1].name} ({grids[1].key})")
    for (i, j), f in np.ndenumerate(frac):
        ax.text(j, i, "-" if np.isnan(f) else f"{f:.2f}", ha="center", va="center")
    fig.colorbar(im, ax=ax, label="capture success")
    ax.set_title(f"{campaign.name}: {s.name}")
    fig.tight_layout()
    path = os.path.join(out_dir, f"campaign_{campaign.name}_{s.name}.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def histogram(campaign, rows, column, label, out_dir):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    values = {s.name: [r[column] for r in rows if r["study"] == s.name and r["ok"] and r[column] is not None] for s in campaign.studies}
    every = [x for v in values.values() for x in v]
    bins = np.histogram_bin_edges(every, bins=20) if every else 20  # the same bins for every study
    for name, v in values.items():
        if v:
            ax.hist(v, bins=bins, alpha=0.6, label=name)
    ax.set_xlabel(label)
    ax.set_ylabel("runs")
    ax.legend()
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    path = os.path.join(out_dir, f"campaign_{campaign.name}_{column}.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def print_cells(s, grids, rows):
    frac = success_grid(grids, rows)
    xs, ys = grids[0].arg, grids[1].arg
    print(f"\ncapture success, study {s.name}: rows {grids[1].name}, columns {grids[0].name}")
    print(f"{'':>10} " + " ".join(f"{label(x):>7}" for x in xs))
    for y, line in zip(ys, frac):
        print(f"{label(y):>10} " + " ".join("      -" if np.isnan(f) else f"{f:7.2f}" for f in line))


def print_summary(campaign, rows):
    print(f"\n{'study':<20} {'runs':>5} {'failed':>6} {'captured':>8} {'peak T net [N]':>16} {'final |h| [N m s]':>18} {'runs wall [s]':>13}")
    for s in campaign.studies:
        mine = [r for r in rows if r["study"] == s.name]
        ok = [r for r in mine if r["ok"]]
        print(
            f"{s.name:<20} {len(mine):>5} {len(mine) - len(ok):>6} {sum(bool(r.get('captured')) for r in ok):>8} "
            f"{spread(ok, 'peak_net_tension_n'):>16} {spread(ok, 'final_h_n_m_s'):>18} {sum(r.get('wall_s') or 0 for r in mine):>13.1f}"
        )
    failed = [r for r in rows if not r["ok"]]
    for r in failed[:10]:
        print(f"run {r['run_id']} failed: {r['error']}")
    if len(failed) > 10:
        print(f"... and {len(failed) - 10} more failed runs")


def spread(rows, column):
    """median (min..max), or '-' for a column not kept."""
    v = [r[column] for r in rows if r.get(column) is not None]
    return f"{np.median(v):.3g} ({min(v):.3g}..{max(v):.3g})" if v else "-"


def label(x):
    return f"{x:g}" if isinstance(x, (int, float)) else str(x)
