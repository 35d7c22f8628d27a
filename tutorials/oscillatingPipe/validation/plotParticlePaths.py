#!/usr/bin/python3
"""Particle paths in the oscillating pipe (issue 14: the pipe's 'pathlines').

Usage: plotParticlePaths.py CASE [--from T0] [--to T1] [--per-species 8] [-o PNG]

The pipe's flow goes to and fro, so lines through a time-averaged velocity field (what
demPathlines draws for the drums, Fig. 4 of the reference) would show almost nothing. This
draws the paths of individual particles instead, read from the written times of a serial or
reconstructed case: for each species the particles starting highest in the bed (the surface
layer, where the flow acts) and some starting deep in it, their axial position unwrapped
through the cyclic ends (a jump of more than half the pipe length between two writes is a
wrap) against their height, and the height against time. The net axial drift over the window
and the number of particles that rose into the top layer are printed.
"""
import argparse
import glob
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "tests", "tools"))
from foamFieldIO import read_cloud_field  # noqa: E402

L = 0.09          # pipe length [m] (periodicPipe4Blocks)
SPECIES = {0: ("S", "#1f77b4"), 1: ("L", "#d62728")}


def times_of(case, t0, t1):
    out = []
    for d in glob.glob(os.path.join(case, "[0-9]*")):
        try:
            t = float(os.path.basename(d))
        except ValueError:
            continue
        if t0 - 1e-9 <= t <= t1 + 1e-9 and os.path.isfile(os.path.join(d, "lagrangian", "demCloud", "x")):
            out.append((t, d))
    return sorted(out)


def read(d):
    c = os.path.join(d, "lagrangian", "demCloud")
    ids = read_cloud_field(os.path.join(c, "origId")).astype(int)
    o = np.argsort(ids)
    return (ids[o], read_cloud_field(os.path.join(c, "x"))[o],
            read_cloud_field(os.path.join(c, "speciesId")).astype(int)[o])


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--from", dest="t0", type=float, default=0.4)
    ap.add_argument("--to", dest="t1", type=float, default=1e9)
    ap.add_argument("--per-species", type=int, default=8)
    ap.add_argument("-o", "--out", default=None)
    a = ap.parse_args(argv)
    ts = times_of(a.case, a.t0, a.t1)
    if len(ts) < 3:
        sys.exit(f"plotParticlePaths: fewer than 3 written times with a cloud in {a.case} in [{a.t0}, {a.t1}]")
    ids0, x0, sp0 = read(ts[0][1])
    n = len(ids0)
    pick = []
    for k in SPECIES:
        sel = np.where(sp0 == k)[0]
        order = sel[np.argsort(-x0[sel, 1])]           # highest first
        m = a.per_species // 2
        pick += list(order[:m]) + list(order[-(a.per_species - m):])
    pick = np.array(pick)
    z = np.empty((len(ts), len(pick)))
    y = np.empty_like(z)
    top_rise = {k: 0 for k in SPECIES}
    for j, (t, d) in enumerate(ts):
        ids, x, sp = read(d)
        if len(ids) != n or not np.array_equal(ids, ids0):
            sys.exit(f"plotParticlePaths: the particle set changed at t = {t}")
        z[j], y[j] = x[pick, 2], x[pick, 1]
        if j == len(ts) - 1:
            thresh = np.percentile(x[:, 1], 80)
            thresh0 = np.percentile(x0[:, 1], 80)
            for k in SPECIES:
                top_rise[k] = int(np.sum((sp == k) & (x[:, 1] >= thresh) & (x0[:, 1] < thresh0)))
    # unwrap the cyclic ends
    dz = np.diff(z, axis=0)
    dz -= L * np.round(dz / L)
    zu = np.vstack([z[:1], z[:1] + np.cumsum(dz, axis=0)])
    t = np.array([t for t, _ in ts])

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 8))
    for c, i in enumerate(pick):
        name, col = SPECIES[int(sp0[i])]
        a1.plot(zu[:, c] * 1e3, y[:, c] * 1e3, color=col, lw=0.8, alpha=0.8)
        a1.plot(zu[0, c] * 1e3, y[0, c] * 1e3, "o", color=col, ms=3)
        a2.plot(t, y[:, c] * 1e3, color=col, lw=0.8, alpha=0.8)
    for k, (name, col) in SPECIES.items():
        a1.plot([], [], color=col, label=f"{name}-particles")
    a1.legend(loc="upper right")
    a1.set_xlabel("axial position, unwrapped through the cyclic ends [mm]")
    a1.set_ylabel("height above the axis [mm]")
    a1.set_title(f"particle paths, t = {t[0]:g}-{t[-1]:g} s (dots: start; half from the bed's top, half from deep in it)")
    a2.set_xlabel("t [s]")
    a2.set_ylabel("height above the axis [mm]")
    fig.tight_layout()
    out = a.out or os.path.join(a.case, "postProcessing", "oscillatingPipe", "particlePaths.png")
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=110)
    drift = (zu[-1] - zu[0]) * 1e3
    # the to-and-fro excursion (max - min of the unwrapped axial position over the window)
    # of the particles that started at the bed's top and of those that started deepest
    excursion = (zu.max(axis=0) - zu.min(axis=0)) * 1e3
    top = np.concatenate([np.arange(k * a.per_species, k * a.per_species + a.per_species // 2)
                          for k in range(len(SPECIES))])
    deep = np.setdiff1d(np.arange(len(pick)), top)
    print(f"axial excursion over the window: top-layer particles {excursion[top].mean():.0f} mm "
          f"(range {excursion[top].min():.0f} .. {excursion[top].max():.0f}), deepest "
          f"particles {excursion[deep].mean():.0f} mm (range {excursion[deep].min():.0f} .. "
          f"{excursion[deep].max():.0f}); the pipe is {L*1e3:.0f} mm long")
    for k, (name, col) in SPECIES.items():
        m = sp0[pick] == k
        print(f"{name}: net axial drift of the drawn particles {np.mean(drift[m]):+.1f} mm "
              f"(range {drift[m].min():+.1f} .. {drift[m].max():+.1f}); {top_rise[k]} {name}-particles "
              f"rose into the top 20 % between {t[0]:g} and {t[-1]:g} s")
    print(f"plotParticlePaths: wrote {out} ({len(ts)} times, {len(pick)} particles)")


if __name__ == "__main__":
    main(sys.argv[1:])
