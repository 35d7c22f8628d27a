"""The end-zone and cross-section measures of demMixingAnalysis
(demMixingStatistics.H, docs/analysis.md), for particle sets that are not an
OpenFOAM cloud (the LIGGGHTS dumps): the same definitions, axis z from z = 0.
"""
import math
import os


def uniform_end_fraction(w, d, L):
    reach = L - d
    if reach <= 0:
        return float("nan")
    return min(1.0, 2 * max(0.0, min(w, L / 2) - d / 2) / reach)


def bed_angle(x, up, rising):
    # axis z: drop the z parts
    down = (-up[0], -up[1])
    m = math.hypot(*down)
    down = (down[0] / m, down[1] / m)
    s = (rising[0], rising[1])
    dot = s[0] * down[0] + s[1] * down[1]
    s = (s[0] - dot * down[0], s[1] - dot * down[1])
    m = math.hypot(*s)
    s = (s[0] / m, s[1] / m)
    return math.atan2(x[0] * s[0] + x[1] * s[1], x[0] * down[0] + x[1] * down[1])


def write_tables(out, rows, names, diam, width, length, rising, up):
    """rows: [(time, [(species, (x, y, z), d), ...])]"""
    nan = float("nan")
    with open(os.path.join(out, "endZones.dat"), "w") as ez, \
            open(os.path.join(out, "crossSection.dat"), "w") as cs:
        ez.write("# endZones.dat (endZoneMeasures.py)\n# time nEnd nMiddle"
                 + "".join(" endShare_" + k for k in names)
                 + "".join(" middleShare_" + k for k in names)
                 + "".join(" endFraction_" + k for k in names)
                 + "".join(" endExcess_" + k for k in names) + "\n")
        cs.write("# crossSection.dat (endZoneMeasures.py)\n# time"
                 + "".join(" meanAngle_" + k for k in names)
                 + "".join(" dAngle_" + k for k in names) + "\n")
        for t, parts in rows:
            n = {k: 0 for k in names}
            ne = {k: 0 for k in names}
            ang = {k: 0.0 for k in names}
            for k, x, d in parts:
                n[k] += 1
                s = x[2]
                if (0 <= s <= width) or (length - width <= s <= length):
                    ne[k] += 1
                ang[k] += bed_angle(x, up, rising)
            nE = sum(ne.values())
            nM = sum(n.values()) - nE
            vals = [nE, nM]
            vals += [ne[k] / nE if nE else nan for k in names]
            vals += [(n[k] - ne[k]) / nM if nM else nan for k in names]
            vals += [ne[k] / n[k] if n[k] else nan for k in names]
            vals += [ne[k] / n[k] / uniform_end_fraction(width, diam[k], length) if n[k] else nan
                     for k in names]
            ez.write("%g " % t + " ".join("%.10g" % v for v in vals) + "\n")
            allMean = sum(ang.values()) / sum(n.values())
            deg = 180 / math.pi
            vals = [deg * ang[k] / n[k] if n[k] else nan for k in names]
            vals += [deg * (ang[k] / n[k] - allMean) if n[k] else nan for k in names]
            cs.write("%g " % t + " ".join("%.10g" % v for v in vals) + "\n")
