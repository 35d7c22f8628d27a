#!/usr/bin/python3
"""H-N6A3 runs against time, one line per run (ours per seed, LIGGGHTS, variants):
N6 end excess, A3 angle offset toward the rising wall, the bed's angle.

Usage: plotCompare.py [--runs DIR] [-o PNG]
"""
import argparse
import glob
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from collectValidation import read_dat  # noqa: E402


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", default=os.path.join(here, "..", "..", "..", "runs"))
    ap.add_argument("-o", "--out", default="H-N6A3_runs.png")
    a = ap.parse_args(argv)
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 8.5), sharex=True)
    for top in sorted(glob.glob(os.path.join(a.runs, "*"))):
        name = os.path.basename(top)
        m = re.match(r"(liggghts-)?(H-N6A3(?:-air)?)-(?:([A-Za-z0-9.]+)-)?s(\d+)$", name)
        if not m:
            continue
        d = top if m.group(1) else os.path.join(top, m.group(2), "postProcessing", "demMixingAnalysis")
        if not os.path.isfile(os.path.join(d, "endZones.dat")):
            continue
        ez, cs = read_dat(os.path.join(d, "endZones.dat")), read_dat(os.path.join(d, "crossSection.dat"))
        rev = (ez["time"] - 0.5) * 0.93
        label = ("LIGGGHTS" if m.group(1) else "demFoam") + " " + m.group(2) \
            + ("" if (m.group(3) or "base") == "base" else " " + m.group(3)) + " seed " + m.group(4)
        style = dict(lw=1.4 if m.group(1) else 0.9, ls="--" if m.group(1) else "-")
        axes[0].plot(rev, ez["endExcess_N6"], label=label, **style)
        axes[1].plot(rev, cs["dAngle_A3"], **style)
        axes[2].plot(rev, (50 * cs["meanAngle_N6"] + 150 * cs["meanAngle_A3"]) / 200, **style)
    axes[0].axhline(1, color="grey", lw=0.8, ls=":")
    axes[0].set_ylabel("N6 end excess\n(6.4 mm zones, 1: uniform)")
    axes[0].set_title("H-N6A3: end gathering of N6, A3 toward the rising wall, bed angle")
    axes[0].legend(fontsize=7, ncol=2)
    axes[1].axhline(0, color="grey", lw=0.8)
    axes[1].set_ylabel("A3 angle offset [deg]\n(> 0: toward rising wall)")
    axes[2].axhline(np.degrees(np.arctan(0.4)), color="grey", lw=0.8, ls="--")
    axes[2].text(0.5, np.degrees(np.arctan(0.4)) + 1, "atan(0.4) = 21.8 deg (wall friction)", fontsize=7)
    axes[2].set_ylabel("bed angle [deg]")
    axes[2].set_xlabel("revolutions (0.93 rev/s after 0.5 s of settling)")
    fig.tight_layout()
    fig.savefig(a.out, dpi=100)
    print("plotCompare: wrote", a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
