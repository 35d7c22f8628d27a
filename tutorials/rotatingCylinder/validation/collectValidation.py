#!/usr/bin/python3
"""Table of the long drum runs for docs/validation.md (issue 14).

Usage: collectValidation.py [--runs DIR] [--from-rev 10] [--to-rev R] [--out FILE.md]

Reads every run under DIR (default <project>/runs):
  ours:      <case>-<variant>-s<seed>/<case>/ (postProcessing/demMixingAnalysis/
             endZones.dat, crossSection.dat, mixing.dat; the clouds' x and U)
  LIGGGHTS:  liggghts-<case>-s<seed>/ (endZones.dat, crossSection.dat, post/dump.*)
and averages each measure over the developed state, from revolution --from-rev
to --to-rev or the end of the run (0.93 rev/s after 0.5 s settling):
  endExcess_k   fraction of species k with its centre within 6.4 mm of an end plate,
                over that of centres spread uniformly (1: no preference)
  endShare_k / middleShare_k   number share of k in the end zones and in the middle
  dAngle_k      mean angle of k about the axis minus that of all [deg], > 0: toward
                the rising wall
  bedAngle      mean angle of all particles [deg]: how far the wall lifts the bed
  dAxial_A3     (s_A3 - s_all)/L of mixing.dat (> 0: A3 toward z = L, the higher end
                of the inclined drums)
  slip          mean azimuthal speed of the particles within one diameter of the
                wall over the wall speed (1: carried with the wall, 0: the bed slides)
Noise: the standard deviation of the run averages over the seeds of a case and
variant ("sd(seeds)"), and within one run the standard error of the block means
("se(blocks)", blocks of 2 revolutions).
"""
import argparse
import glob
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tests", "tools"))
from foamFieldIO import read_cloud_field  # noqa: E402

R, OMEGA = 0.025, 2 * math.pi * 0.93
T0 = 0.5


def read_dat(path):
    names = None
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                w = line[1:].split("(")[0].split()
                if w and w[0] == "time":
                    names = w
    data = np.loadtxt(path, comments="#", ndmin=2)
    return {n: data[:, i] for i, n in enumerate(names[:data.shape[1]])}


def of_list(path):
    with open(path, "rb") as f:
        head = f.read(2048)
    if re.search(rb"format\s+binary\s*;", head):    # the tutorials write binary
        return read_cloud_field(path)
    txt = open(path).read()
    u = re.search(r"\n(\d+)\s*\{([^}]*)\}", txt)
    if u:       # a uniform list, N{value}
        return np.full(int(u.group(1)), float(u.group(2)))
    m = re.search(r"\n(\d+)\s*\n\(", txt)
    n = int(m.group(1))
    body = txt[m.end():]
    if body.lstrip().startswith("("):
        v = re.findall(r"\(([^()]*)\)", body)[:n]
        return np.array([list(map(float, s.split())) for s in v])
    return np.array([float(s) for s in body.split(")")[0].split()][:n])


def slip_ours(case, t_from):
    out = []
    for d in os.listdir(case):
        try:
            t = float(d)
        except ValueError:
            continue
        c = os.path.join(case, d, "lagrangian", "demCloud")
        if t < t_from or not os.path.isfile(os.path.join(c, "U")):
            continue
        x, u, dd = of_list(os.path.join(c, "x")), of_list(os.path.join(c, "U")), of_list(os.path.join(c, "d"))
        out.append((t, slip_of(x, u, dd)))
    out.sort()
    return np.array(out)


def slip_of(x, u, d):
    r = np.hypot(x[:, 0], x[:, 1])
    sel = r > R - d
    ut = (x[sel, 0] * u[sel, 1] - x[sel, 1] * u[sel, 0]) / r[sel]
    return ut.mean() / (OMEGA * R) if sel.any() else float("nan")


def slip_liggghts(run, t_from, dt):
    out = []
    for p in glob.glob(os.path.join(run, "post", "dump.*.txt")):
        t = int(re.search(r"dump\.(\d+)\.txt", p).group(1)) * dt
        if t < t_from:
            continue
        lines = open(p).read().splitlines()
        i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
        cols = lines[i].split()[2:]
        if "vx" not in cols:
            return np.zeros((0, 2))
        a = np.array([list(map(float, l.split())) for l in lines[i + 1:]])
        c = {n: a[:, j] for j, n in enumerate(cols)}
        x = np.c_[c["x"], c["y"], c["z"]]
        u = np.c_[c["vx"], c["vy"], c["vz"]]
        out.append((t, slip_of(x, u, 2 * c["radius"])))
    out.sort()
    return np.array(out)


def block_se(t, v, block):
    if len(v) < 2:
        return float("nan")
    b = np.floor((t - t[0]) / block)
    means = [v[b == k].mean() for k in np.unique(b) if (b == k).sum() > 0]
    if len(means) < 2:
        return float("nan")
    return np.std(means, ddof=1) / math.sqrt(len(means))


COUNTS = {"H-N3A3": {"N3": 150, "A3": 150}, "H-N6A3": {"N6": 50, "A3": 150},
          "H-N6A3-air": {"N6": 50, "A3": 150},
          "I-N3A3": {"N3": 150, "A3": 150}, "I-N6A3": {"N6": 50, "A3": 150}}


def add_bed_angle(cs, counts):
    tot = sum(counts.values())
    cs["_bedAngle"] = sum(cs["meanAngle_" + k] * n for k, n in counts.items()) / tot


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--runs", default=os.path.join(here, "..", "..", "..", "runs"))
    ap.add_argument("--from-rev", type=float, default=10)
    ap.add_argument("--to-rev", type=float, default=1e9, help="end of the window (default: the run's end)")
    ap.add_argument("--out", default=None)
    a = ap.parse_args(argv)
    t_from = T0 + a.from_rev / 0.93
    t_to = T0 + a.to_rev / 0.93

    def inw(t):
        return (t >= t_from - 1e-9) & (t <= t_to + 1e-9)

    rows = []
    for top in sorted(glob.glob(os.path.join(a.runs, "*"))):
        name = os.path.basename(top)
        m = re.match(r"(liggghts-)?([HI]-N[36]A3(?:-air)?)-(?:([A-Za-z0-9.]+)-)?s(\d+)$", name)
        if not m:
            continue
        lig, case, variant, seed = m.group(1), m.group(2), m.group(3) or "base", m.group(4)
        species = list(COUNTS[case])
        if lig:
            d = top
            code = "LIGGGHTS 3.8"
            slip = slip_liggghts(top, t_from, 1e-5)
        else:
            d = os.path.join(top, case, "postProcessing", "demMixingAnalysis")
            code = "demFoam"
            slip = slip_ours(os.path.join(top, case), t_from)
        ezp, csp = os.path.join(d, "endZones.dat"), os.path.join(d, "crossSection.dat")
        if not (os.path.isfile(ezp) and os.path.isfile(csp)):
            continue
        cs = read_dat(csp)
        add_bed_angle(cs, COUNTS[case])
        ez = read_dat(ezp)
        t = ez["time"]
        sel = inw(t)
        s = {"case": case, "variant": variant, "seed": seed, "code": code,
             "tEnd": float(t[-1]), "revs": (float(t[-1]) - T0) * 0.93, "nTimes": int(sel.sum())}
        if a.to_rev < 1e8 and s["revs"] < a.to_rev - 0.5:
            continue        # the run does not cover the window
        i0 = int(np.argmin(np.abs(t - T0)))
        big0 = [k for k in species if k != "A3"][0]
        s["settledExcess"] = float(ez["endExcess_" + big0][i0])
        block = 2 / 0.93
        for k in species:
            for key, tab in (("endExcess_", ez), ("endShare_", ez), ("middleShare_", ez), ("dAngle_", cs)):
                v = tab[key + k][inw(tab["time"])]
                s[key + k] = float(np.nanmean(v)) if len(v) else float("nan")
                s["se_" + key + k] = block_se(tab["time"][inw(tab["time"])], v, block)
        mixp = os.path.join(d, "mixing.dat")
        if os.path.isfile(mixp):
            mx = read_dat(mixp)
            v = mx["dAxialCoM_A3"][inw(mx["time"])]
            s["dAxial_A3"] = float(np.nanmean(v)) if len(v) else float("nan")
        else:
            s["dAxial_A3"] = float("nan")
        v = cs["_bedAngle"][inw(cs["time"])]
        s["bedAngle"] = float(np.mean(v)) if len(v) else float("nan")
        sl = slip[inw(slip[:, 0])] if len(slip) else slip
        s["slip"] = float(sl[:, 1].mean()) if len(sl) else float("nan")
        rows.append(s)

    lines = ["| code | case | variant | seed | revolutions | window | N6 or N3 endExcess | A3 endExcess "
             "| end share / middle share (N6 or N3) | dAngle A3 [deg] | bed angle [deg] | slip (wall layer) | N6/N3 endExcess settled (t = 0.5 s) | A3 axial offset (s_A3 - s_all)/L |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for s in rows:
        big = [k for k in COUNTS[s["case"]] if k != "A3"][0]
        lines.append("| %s | %s | %s | %s | %.1f | rev %.0f-%.0f (%d times) | %.3f ± %.3f | %.3f ± %.3f | %.3f / %.3f | %+.1f ± %.1f | %.1f | %.3f | %.3f | %+.3f |" % (
            s["code"], s["case"], s["variant"], s["seed"], s["revs"], a.from_rev, min(s["revs"], a.to_rev), s["nTimes"],
            s["endExcess_" + big], s["se_endExcess_" + big], s["endExcess_A3"], s["se_endExcess_A3"],
            s["endShare_" + big], s["middleShare_" + big], s["dAngle_A3"], s["se_dAngle_A3"],
            s["bedAngle"], s["slip"], s["settledExcess"], s["dAxial_A3"]))
    # seed statistics per code, case and variant
    lines += ["", "| code | case | variant | seeds | N6/N3 endExcess mean ± sd(seeds) | A3 endExcess | "
              "dAngle A3 [deg] | bed angle [deg] | slip |", "|---|---|---|---|---|---|---|---|---|"]
    groups = {}
    for s in rows:
        groups.setdefault((s["code"], s["case"], s["variant"]), []).append(s)
    for (code, case, variant), g in sorted(groups.items()):
        big = [k for k in COUNTS[case] if k != "A3"][0]

        def ms(key):
            v = np.array([x[key] for x in g])
            return "%.3f ± %.3f" % (v.mean(), v.std(ddof=1)) if len(v) > 1 else "%.3f" % v.mean()
        lines.append("| %s | %s | %s | %d | %s | %s | %s | %s | %s |" % (
            code, case, variant, len(g), ms("endExcess_" + big), ms("endExcess_A3"),
            ms("dAngle_A3"), ms("bedAngle"), ms("slip")))
    text = "\n".join(lines) + "\n"
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write("<!-- written by tutorials/rotatingCylinder/validation/collectValidation.py -->\n" + text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
