#!/usr/bin/python3
"""PNG plots of demMixingAnalysis's tables (postProcessing/demMixingAnalysis/*.dat).

Usage: /usr/bin/python3 plotMixing.py [dataDir] [-o outDir] [-t time ...] [--title T]

  dataDir   folder of the .dat files (default: postProcessing/demMixingAnalysis)
  -o        where the PNGs go (default: dataDir)
  -t        times of the distribution plots (default: first, middle and last)

Writes lacey.png (Lacey index vs time), segregation.png (axial segregation index and
axial centre-of-mass offsets vs time), axialDistribution.png and radialDistribution.png
(species fractions at the selected times, one panel per species present: a species
without particles in axialDistribution.dat gets no panel or curve), and with bed.dat:
bedSegregation.png (mean height per species, large-species share in the top layer),
bedSurface.png and bedform.png (surface amplitude against time and its spectrum); with
endZones.dat: endZones.png (share per species in the end zones against the middle, and the
end excess over uniform centres); with crossSection.dat: crossSection.png (species share by
angle across the bed, mean over the times, and the angle offsets against time).
Needs numpy and matplotlib (Debian's /usr/bin/python3 has both).
"""
import argparse
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read_table(path):
    """Columns of a .dat file by the names of its last '#' header line."""
    names = None
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                words = line[1:].split("(")[0].split()
                if words and words[0] == "time":
                    names = words
            else:
                break
    data = np.loadtxt(path, comments="#", ndmin=2)
    if names is None or data.size == 0:
        raise SystemExit(f"plotMixing: {path} has no header or no data")
    return {n: data[:, i] for i, n in enumerate(names[:data.shape[1]])}


# The species drawn: those with particles (set by main from the histograms, so that tables
# with columns of a species the case defines but never inserts get no panel or curve for it)
PRESENT = None


def species_of(table, prefix):
    names = [k[len(prefix):] for k in table if k.startswith(prefix)]
    return [s for s in names if PRESENT is None or s in PRESENT]


def present_species(hist):
    """Species with at least one particle in the histogram at one of its times."""
    return [k[2:] for k in hist if k.startswith("n_") and np.nansum(hist[k]) > 0]


def pick_times(all_times, wanted):
    times = np.unique(all_times)
    if wanted:
        return [times[np.argmin(np.abs(times - float(t)))] for t in wanted]
    idx = sorted({0, len(times) // 2, len(times) - 1})
    return [times[i] for i in idx]


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print("plotMixing: wrote", path)


def plot_lacey(mix, out, title):
    fig, ax = plt.subplots(figsize=(6, 4))
    for s in species_of(mix, "Lacey_"):
        ax.plot(mix["time"], mix["Lacey_" + s], "o-", ms=3, label=s)
    ax.axhline(1, color="grey", lw=0.8, ls="--")
    ax.axhline(0, color="grey", lw=0.8, ls=":")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("Lacey mixing index M")
    ax.set_title(title + "Lacey index (1: random mixture, 0: segregated)")
    ax.legend()
    save(fig, out, "lacey.png")


def plot_segregation(mix, out, title):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    for s in species_of(mix, "segIndex_"):
        a1.plot(mix["time"], mix["segIndex_" + s], "o-", ms=3, label=s)
        a2.plot(mix["time"], mix["dAxialCoM_" + s], "o-", ms=3, label=s)
    a1.set_ylabel("axial segregation index")
    a1.set_title(title + "axial segregation (0: uniform along the axis)")
    a1.legend()
    a2.axhline(0, color="grey", lw=0.8)
    a2.set_ylabel("(s_k - s_all)/L")
    a2.set_xlabel("time [s]")
    a2.legend()
    save(fig, out, "segregation.png")


def plot_distribution(table, coord, out, name, times, xlabel, title):
    sp = species_of(table, "n_")
    fig, axes = plt.subplots(1, len(sp), figsize=(4.5 * len(sp), 3.8), squeeze=False)
    for t in times:
        sel = table["time"] == t
        x = table[coord][sel]
        for ax, s in zip(axes[0], sp):
            n = table["n_" + s][sel]
            frac = n / max(n.sum(), 1)
            w = x[1] - x[0] if len(x) > 1 else 2 * x[0]
            edges = np.append(x - 0.5 * w, x[-1] + 0.5 * w)
            ax.stairs(frac, edges, label=f"t = {t:g} s")
    for ax, s in zip(axes[0], sp):
        ax.set_title(title + s)
        ax.set_xlabel(xlabel)
        ax.set_ylabel("share of the species' particles")
        ax.legend(fontsize=8)
    save(fig, out, name)


def plot_bed(bed, out, title):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    for s in species_of(bed, "meanHeight_"):
        a1.plot(bed["time"], 1e3 * bed["meanHeight_" + s], "o-", ms=3, label=s)
    a1.set_ylabel("mean height [mm]")
    a1.set_title(title + "vertical segregation")
    a1.legend()
    a2.plot(bed["time"], bed["largeTopShare"], "o-", ms=3, label="large species in top layer")
    a2.plot(bed["time"], bed["largeShareAll"], "--", label="large species overall")
    a2.set_ylabel("number share")
    a2.set_xlabel("time [s]")
    a2.legend()
    save(fig, out, "bedSegregation.png")


def plot_surface(surf, out, times, title):
    fig, ax = plt.subplots(figsize=(6, 4))
    for t in times:
        sel = surf["time"] == t
        ax.plot(1e3 * surf["s"][sel], 1e3 * surf["height"][sel], "o-", ms=3,
                label=f"t = {t:g} s")
    ax.set_xlabel("axial position s [mm]")
    ax.set_ylabel("bed surface height [mm]")
    ax.set_title(title + "bed surface along the axis")
    ax.legend(fontsize=8)
    save(fig, out, "bedSurface.png")


def plot_end_zones(ez, out, title):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    for i, s in enumerate(species_of(ez, "endShare_")):
        if not np.any(np.isfinite(ez["endExcess_" + s])):
            continue        # a declared species with no particles
        c = f"C{i}"
        a1.plot(ez["time"], ez["endShare_" + s], "-", color=c, lw=1, label=s + " in the end zones")
        a1.plot(ez["time"], ez["middleShare_" + s], "--", color=c, lw=1, label=s + " in the middle")
        a2.plot(ez["time"], ez["endExcess_" + s], "-", color=c, lw=1, label=s)
    a1.set_ylabel("number share")
    a1.set_title(title + "end zones against the middle")
    a1.legend(fontsize=7)
    a2.axhline(1, color="grey", lw=0.8, ls="--")
    a2.set_ylabel("end fraction / uniform")
    a2.set_xlabel("time [s]")
    a2.legend(fontsize=8)
    save(fig, out, "endZones.png")


def plot_cross_section(cs, dist, out, title):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 6.5))
    sp = species_of(dist, "n_")
    angles = np.unique(dist["angle"])
    counts = np.array([[dist["n_" + s][dist["angle"] == a].sum() for a in angles] for s in sp])
    total = counts.sum(axis=0)
    used = total > 0.002 * total.sum()
    for i, s in enumerate(sp):
        if counts[i].sum() == 0:
            continue        # a declared species with no particles
        share = np.where(total > 0, counts[i] / np.maximum(total, 1), np.nan)
        a1.plot(angles[used], share[used], "o-", ms=3, label=s)
    a1.set_xlabel("angle from the bottom [deg] (> 0: toward the rising wall)")
    a1.set_ylabel("number share (all times)")
    a1.set_title(title + "species share across the bed")
    a1.legend(fontsize=8)
    for s in species_of(cs, "dAngle_"):
        if np.any(np.isfinite(cs["dAngle_" + s])):
            a2.plot(cs["time"], cs["dAngle_" + s], "-", lw=1, label=s)
    a2.axhline(0, color="grey", lw=0.8)
    a2.set_xlabel("time [s]")
    a2.set_ylabel("mean angle offset [deg]")
    a2.legend(fontsize=8)
    save(fig, out, "crossSection.png")


def plot_bedform(bf, out, title):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 6.5))
    t = bf["time"]
    a1.plot(t, 1e3 * bf["rmsSurface"], "o-", ms=3, label="rms about the mean")
    a1.plot(t, 1e3 * bf["halfRange"], "s-", ms=3, label="(max - min)/2")
    a1.plot(t, 1e3 * bf["dominantAmplitude"], "^-", ms=3, label="dominant mode")
    a1.set_xlabel("time [s]")
    a1.set_ylabel("bedform amplitude [mm]")
    a1.set_title(title + "bed surface amplitude along the axis")
    a1.legend(fontsize=8)
    modes = sorted((int(k[2:]) for k in bf if k.startswith("a_")))
    if modes:
        a = np.array([1e3 * bf[f"a_{m}"] for m in modes])
        ok = np.all(np.isfinite(a), axis=0)
        if ok.any():
            im = a2.pcolormesh(t[ok], modes, a[:, ok], shading="nearest")
            fig.colorbar(im, ax=a2, label="amplitude [mm]")
    a2.set_xlabel("time [s]")
    a2.set_ylabel("mode m (wavelength L/m)")
    save(fig, out, "bedform.png")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dataDir", nargs="?", default="postProcessing/demMixingAnalysis")
    ap.add_argument("-o", "--out", default=None)
    ap.add_argument("-t", "--times", nargs="*", default=None)
    ap.add_argument("--title", default="")
    a = ap.parse_args(argv)
    out = a.out or a.dataDir
    os.makedirs(out, exist_ok=True)
    title = (a.title + ": ") if a.title else ""

    mix_path = os.path.join(a.dataDir, "mixing.dat")
    if not os.path.isfile(mix_path):
        raise SystemExit(f"plotMixing: no {mix_path}: run demMixingAnalysis first")
    mix = read_table(mix_path)
    axial = read_table(os.path.join(a.dataDir, "axialDistribution.dat"))
    global PRESENT
    PRESENT = present_species(axial)
    if not PRESENT:
        raise SystemExit("plotMixing: no particles in " + a.dataDir)
    print("plotMixing: species present:", " ".join(PRESENT))
    plot_lacey(mix, out, title)
    plot_segregation(mix, out, title)

    times = pick_times(axial["time"], a.times)
    plot_distribution(axial, "s", out, "axialDistribution.png", times,
                      "axial position s [m]", title + "axial distribution, ")
    radial = read_table(os.path.join(a.dataDir, "radialDistribution.dat"))
    plot_distribution(radial, "r", out, "radialDistribution.png", times,
                      "radius r [m]", title + "radial distribution, ")

    bed_path = os.path.join(a.dataDir, "bed.dat")
    if os.path.isfile(bed_path):
        plot_bed(read_table(bed_path), out, title)
        surf = read_table(os.path.join(a.dataDir, "bedSurface.dat"))
        plot_surface(surf, out, pick_times(surf["time"], a.times), title)
        bf_path = os.path.join(a.dataDir, "bedform.dat")
        if os.path.isfile(bf_path):
            plot_bedform(read_table(bf_path), out, title)
    ez_path = os.path.join(a.dataDir, "endZones.dat")
    if os.path.isfile(ez_path):
        plot_end_zones(read_table(ez_path), out, title)
    cs_path = os.path.join(a.dataDir, "crossSection.dat")
    if os.path.isfile(cs_path):
        plot_cross_section(read_table(cs_path),
                           read_table(os.path.join(a.dataDir, "crossSectionDistribution.dat")),
                           out, title)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
