#!/usr/bin/python3
# demFoam: CFD-DEM for OpenFOAM v1912. License: GPL-3.0-or-later
"""Plots and summary numbers of the oscillating-pipe tutorial (section 3.4).

Usage: /usr/bin/python3 plotOscillatingPipe.py [caseDir]

Reads, under caseDir/postProcessing:
  oscillatingDrive/<t>/switching.dat   the drive's reversals (time, probe velocity, sign)
  centreProbe/<t>/U                    the velocity at the pipe centre, every fluid step
  demMixingAnalysis/bed.dat            mean heights, top-layer shares
  demMixingAnalysis/bedSurface.dat     bed surface height per axial bin
Writes to postProcessing/oscillatingPipe: drive.png (centre velocity against time, the
reversals marked), bedSurfaceMap.png (surface height minus its axial mean, against axial
position and time, and its spread along the axis against time) and summary.txt (the
numbers the README quotes); prints summary.txt.
"""
import glob
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.environ.get("DEM_PROJECT_DIR", "../.."),
                                "applications", "utilities", "postProcessing",
                                "demMixingAnalysis"))
from plotMixing import read_table  # noqa: E402


def time_folders(path):
    """Files of the same name in every start-time folder, oldest first (restarts)."""
    dirs = glob.glob(path)
    return sorted(dirs, key=lambda p: float(os.path.basename(os.path.dirname(p))))


def read_switching(pp):
    rows = []
    for f in time_folders(os.path.join(pp, "oscillatingDrive", "*", "switching.dat")):
        d = np.loadtxt(f, comments="#", ndmin=2)
        if d.size:
            rows.append(d)
    return np.vstack(rows) if rows else np.zeros((0, 4))


def read_probe(pp):
    t, uz = [], []
    for f in time_folders(os.path.join(pp, "centreProbe", "*", "U")):
        with open(f) as fh:
            for line in fh:
                if line.startswith("#"):
                    continue
                w = line.replace("(", " ").replace(")", " ").split()
                if len(w) >= 4:
                    t.append(float(w[0]))
                    uz.append(float(w[3]))
    return np.array(t), np.array(uz)


def main(argv):
    case = argv[0] if argv else "."
    pp = os.path.join(case, "postProcessing")
    out = os.path.join(pp, "oscillatingPipe")
    os.makedirs(out, exist_ok=True)
    lines = []

    sw = read_switching(pp)
    t, uz = read_probe(pp)
    fig, ax = plt.subplots(figsize=(7, 3.5))
    if t.size:
        ax.plot(t, uz, "-", lw=1, label="axial velocity at the pipe centre")
    for ts in sw[:, 0]:
        ax.axvline(ts, color="grey", lw=0.6, ls=":")
    ax.axhline(1.5, color="r", lw=0.6, ls="--", label="switch velocity +-1.5 m/s")
    ax.axhline(-1.5, color="r", lw=0.6, ls="--")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("u_z(centre) [m/s]")
    ax.set_title("oscillatingPipe: drive (dotted: pressure-gradient reversals)")
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "drive.png"), dpi=110)
    plt.close(fig)

    lines.append(f"reversals: {len(sw)}")
    for r in sw:
        lines.append(f"  t = {r[0]:.4f} s  probe velocity {r[1]:+.4f} m/s  new sign {r[2]:+.0f}")
    if len(sw) >= 2:
        half = np.diff(sw[:, 0])
        lines.append("half periods [s]: " + " ".join(f"{h:.4f}" for h in half))
    if t.size:
        lines.append(f"centre velocity: min {uz.min():+.3f} m/s, max {uz.max():+.3f} m/s "
                     f"over t = {t[0]:g} .. {t[-1]:g} s")

    bed_path = os.path.join(pp, "demMixingAnalysis", "bed.dat")
    if os.path.isfile(bed_path):
        bed = read_table(bed_path)
        sp = [k[len("meanHeight_"):] for k in bed if k.startswith("meanHeight_")]
        for i in (0, len(bed["time"]) - 1):
            parts = [f"t = {bed['time'][i]:g} s: N = {bed['nParticles'][i]:.0f}"]
            parts += [f"mean height {s} {1e3 * bed['meanHeight_' + s][i]:.2f} mm" for s in sp]
            parts.append(f"L share top 20 % {bed['largeTopShare'][i]:.3f} "
                         f"(overall {bed['largeShareAll'][i]:.3f})")
            lines.append(", ".join(parts))

        surf = read_table(os.path.join(pp, "demMixingAnalysis", "bedSurface.dat"))
        times = np.unique(surf["time"])
        s = np.unique(surf["s"])
        H = np.full((len(times), len(s)), np.nan)
        for k, tk in enumerate(times):
            sel = surf["time"] == tk
            H[k, np.searchsorted(s, surf["s"][sel])] = surf["height"][sel]
        dev = H - np.nanmean(H, axis=1, keepdims=True)
        spread = np.nanmax(H, axis=1) - np.nanmin(H, axis=1)
        rms = np.sqrt(np.nanmean(dev**2, axis=1))
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.5, 6), sharex=True,
                                     gridspec_kw={"height_ratios": [2, 1]},
                                     constrained_layout=True)
        lim = max(np.nanmax(np.abs(dev)), 1e-6) * 1e3
        m = a1.pcolormesh(times, 1e3 * s, 1e3 * dev.T, shading="nearest",
                          cmap="RdBu_r", vmin=-lim, vmax=lim)
        # the colour bar takes its width from both axes, so that their times line up
        fig.colorbar(m, ax=[a1, a2], label="surface height - axial mean [mm]",
                     fraction=0.05, pad=0.02)
        for ts in sw[:, 0]:
            a1.axvline(ts, color="k", lw=0.5, ls=":")
        a1.set_ylabel("axial position s [mm]")
        a1.set_title("oscillatingPipe: bed surface along the axis")
        a2.plot(times, 1e3 * spread, "o-", ms=3, label="max - min along the axis")
        a2.plot(times, 1e3 * rms, "s-", ms=3, label="rms about the axial mean")
        a2.set_xlabel("time [s]")
        a2.set_ylabel("[mm]")
        a2.legend(fontsize=8)
        fig.savefig(os.path.join(out, "bedSurfaceMap.png"), dpi=110)
        plt.close(fig)
        for k in (0, len(times) - 1):
            lines.append(f"t = {times[k]:g} s: bed surface mean {1e3 * np.nanmean(H[k]):.2f} mm, "
                         f"max - min {1e3 * spread[k]:.2f} mm, rms {1e3 * rms[k]:.2f} mm")

    with open(os.path.join(out, "summary.txt"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print("plotOscillatingPipe: wrote", os.path.join(out, "drive.png"),
          os.path.join(out, "bedSurfaceMap.png"), os.path.join(out, "summary.txt"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
