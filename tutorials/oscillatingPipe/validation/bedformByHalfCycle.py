#!/usr/bin/python3
"""Bedform amplitude of the oscillating pipe half cycle by half cycle (issue 14, row P1).

Usage: bedformByHalfCycle.py CASE [--out FILE.md] [--png FILE.png]

Reads postProcessing/demMixingAnalysis/bedform.dat (demMixingAnalysis' bed surface about its
axial mean: rms, half range, amplitude of the axial modes m = 1..9 of the 90 mm periodic
pipe) and the drive's reversals (postProcessing/oscillatingDrive/*/switching.dat: the
gradient flips when the centre velocity reaches +-1.5 m/s). Between two reversals the flow
decelerates through zero (slack water) and accelerates to the next peak. Per half cycle
it prints the surface rms at slack water (the written time closest to the middle between
the reversals, where the centre velocity passes through zero) and its largest rms (at the
velocity peak), and the amplitude of the dominant mode at slack water. A bedform that
grows over the cycles shows as a slack-water rms that rises from one half cycle to the
next; the line fitted to the slack-water rms against time gives its growth rate, with the
standard error of the slope. The last column is the vertical segregation of the same half
cycle (bed.dat: the mean share of L-particles among the highest 20 %; 0.333 is no
segregation).
"""
import argparse
import glob
import os
import sys

import numpy as np


def read_table(path):
    rows = [l.split() for l in open(path) if l.strip() and not l.startswith("#")]
    return np.array([[float(v) for v in r] for r in rows])


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--out", default=None)
    ap.add_argument("--png", default=None)
    a = ap.parse_args(argv)
    bf = read_table(os.path.join(a.case, "postProcessing", "demMixingAnalysis", "bedform.dat"))
    t, rms, half = bf[:, 0], bf[:, 2], bf[:, 3]
    bed = read_table(os.path.join(a.case, "postProcessing", "demMixingAnalysis", "bed.dat"))
    tb, topL = bed[:, 0], bed[:, 7]          # time, topShare_L
    modes = bf[:, 7:16]
    rev = []
    for f in sorted(glob.glob(os.path.join(a.case, "postProcessing", "oscillatingDrive", "*", "switching.dat"))):
        rev += [r[0] for r in read_table(f)]
    rev = sorted(set(round(r, 6) for r in rev))
    if len(rev) < 2:
        sys.exit("bedformByHalfCycle: fewer than 2 reversals in switching.dat")
    settled = rms[np.argmin(np.abs(t - 0.4))]
    lines = ["| half cycle | reversals [s] | slack water t [s] | rms at slack water [mm] | half range at slack water [mm] | dominant mode at slack water (m, amplitude [mm]) | largest rms in the half cycle [mm] (t [s]) | L share of the top 20 % (mean) |",
             "|---|---|---|---|---|---|---|---|"]
    slack_t, slack_rms = [], []
    for k in range(len(rev) - 1):
        r0, r1 = rev[k], rev[k + 1]
        inside = (t >= r0) & (t <= r1)
        if not inside.any() or t[inside][-1] < r1 - 0.15:
            continue                      # a half cycle the run has not finished
        i = int(np.argmin(np.abs(t - 0.5 * (r0 + r1))))
        j = np.where(inside)[0][np.argmax(rms[inside])]
        m = int(np.nanargmax(modes[i])) + 1
        slack_t.append(t[i]); slack_rms.append(rms[i])
        lines.append(f"| {k + 1} | {r0:.2f} – {r1:.2f} | {t[i]:.1f} | {rms[i]*1e3:.2f} | {half[i]*1e3:.2f} | "
                     f"{m}, {modes[i, m - 1]*1e3:.2f} | {rms[j]*1e3:.2f} ({t[j]:.1f}) | "
                     f"{topL[(tb >= r0) & (tb <= r1)].mean():.2f} |")
    st, sr = np.array(slack_t), np.array(slack_rms)
    summary = f"settled bed (t = 0.4 s): rms {settled*1e3:.2f} mm; {len(st)} complete half cycles"
    if len(st) >= 3:
        A = np.vstack([st, np.ones_like(st)]).T
        coef, res, *_ = np.linalg.lstsq(A, sr, rcond=None)
        dof = len(st) - 2
        s2 = float(res[0]) / dof if res.size and dof > 0 else float("nan")
        se = np.sqrt(s2 / np.sum((st - st.mean()) ** 2)) if dof > 0 else float("nan")
        summary += (f"; slack-water rms {sr.min()*1e3:.2f} – {sr.max()*1e3:.2f} mm (mean {sr.mean()*1e3:.2f}, sd {sr.std(ddof=1)*1e3:.2f}); "
                    f"fitted growth {coef[0]*1e3:+.4f} ± {se*1e3:.4f} mm/s (slope ± its standard error)")
    text = "\n".join(lines) + "\n\n" + summary + "\n"
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write("<!-- written by tutorials/oscillatingPipe/validation/bedformByHalfCycle.py -->\n" + text)
    if a.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(9, 4))
        ax.plot(t, rms * 1e3, lw=0.8, label="surface rms about the axial mean")
        ax.plot(st, sr * 1e3, "o", label="at slack water")
        ax.axhline(settled * 1e3, color="grey", ls=":", label="settled bed")
        for r in rev:
            if r <= t[-1]:
                ax.axvline(r, color="k", lw=0.4, alpha=0.4)
        ax.set_xlabel("t [s] (thin lines: reversals of the drive)")
        ax.set_ylabel("bed surface rms [mm]")
        ax.set_title("oscillating pipe: bedform amplitude against time")
        ax.legend(loc="upper right", fontsize=8)
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print("bedformByHalfCycle: wrote", a.png)


if __name__ == "__main__":
    main(sys.argv[1:])
