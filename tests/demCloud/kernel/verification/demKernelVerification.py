#!/usr/bin/env python3
"""DEM kernel verification: error against wall-clock run time.

Runs demKernelVerify (built from tests/demCloud/kernel/verification with wmake)
over a range of time steps dt = t_c/N and writes, to docs/verification/:
    demKernelVerification.md   the table of what this run measured
    demKernelVerification.png  error against wall-clock seconds per case

With --laws, the contact-law benchmark set instead (sliding and spinning
impacts, damped restitution, rolling resistance, heap angle), written to
    contactLawsVerification.md / contactLawsVerification.png
(docs/verification/contactLaws.md explains the laws and the cases).

Usage (from the repository root, after `. etc/bashrc`):
    python3 tests/demCloud/kernel/verification/demKernelVerification.py [-r REPEATS] [--laws]
                                                                        [--out DIR]
(--out: the table and figure into DIR, not docs/verification; the long tests
verification.demKernelVerification.published and .contactLawsVerification.published
compare it with the committed one)
"""
import argparse
import os
import subprocess
import sys
from collections import defaultdict

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", "..", ".."))
OUT = os.path.join(ROOT, "docs", "verification")
FRACTIONS = [5, 10, 20, 50, 100, 200, 500]
LAW_FRACTIONS = [5, 10, 20, 50, 100, 200]


def driver():
    testbin = os.environ.get("DEM_TESTBIN")
    if not testbin:
        sys.exit("DEM_TESTBIN is not set: source etc/bashrc first")
    exe = os.path.join(testbin, "demKernelVerify")
    if not os.path.exists(exe):
        subprocess.check_call(["wmake", "tests/demCloud/kernel/verification"], cwd=ROOT,
                              env=dict(os.environ, WM_NCOMPPROCS="1"))
    return exe


def ensure_matplotlib():
    """Re-run under the system python when this one has no matplotlib."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        if os.path.exists("/usr/bin/python3") and sys.executable != "/usr/bin/python3":
            os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
        raise


def main():
    ensure_matplotlib()
    ap = argparse.ArgumentParser()
    ap.add_argument("-r", "--repeats", type=int, default=5,
                    help="runs per point; the fastest wall-clock time is kept")
    ap.add_argument("--laws", action="store_true",
                    help="the contact-law benchmark set (contactLawsVerification.*)")
    ap.add_argument("--out", default=OUT,
                    help="the folder of the .md and .png (default docs/verification)")
    args = ap.parse_args()
    exe = driver()
    fractions = LAW_FRACTIONS if args.laws else FRACTIONS
    out = subprocess.check_output([exe, "-r", str(args.repeats)]
                                  + (["-laws"] if args.laws else [])
                                  + [str(f) for f in fractions], text=True)
    name = "contactLawsVerification" if args.laws else "demKernelVerification"
    rows, refused = [], []
    for line in out.splitlines():
        if " refused: " in line:
            refused.append(line.lstrip("# "))
            continue
        if line.startswith("#") or not line.strip():
            continue
        c, q, n, dt, err, sec, steps, meas, an = line.split()
        rows.append(dict(case=c, quantity=q, N=float(n), dt=float(dt), error=float(err),
                         seconds=float(sec), steps=int(steps), measured=float(meas),
                         analytic=float(an)))

    os.makedirs(args.out, exist_ok=True)
    md = os.path.join(args.out, name + ".md")
    with open(md, "w") as f:
        if args.laws:
            f.write("# Contact-law benchmark set: error against run time\n\n")
            f.write("Written by `tests/demCloud/kernel/verification/demKernelVerification.py "
                    "--laws` (do not edit by hand; the laws and cases: contactLaws.md). "
                    "dt = t_c/N; error relative to the analytic or converged value "
                    "(restitutionVsConverged: the same law at dt = t_c/4000; heap: N = 0, "
                    "measured angle in degrees, no reference); seconds: fastest of %d "
                    "wall-clock runs on this machine, one core.\n\n" % args.repeats)
        else:
            f.write("# DEM kernel verification: error against run time\n\n")
            f.write("Written by `tests/demCloud/kernel/verification/demKernelVerification.py` "
                    "(do not edit by hand). dt = t_c/N, t_c the analytic contact duration of "
                    "the scene's pair; error is relative to the analytic value (oblique "
                    "impact: absolute on the tangential restitution, spin relative to "
                    "max(|omega|, v_n/r)); seconds: fastest of %d wall-clock runs on this "
                    "machine, one core.\n\n" % args.repeats)
        f.write("![error vs run time](%s.png)\n\n" % name)
        if refused:
            f.write("Steps the stability check refuses (dt = t_c/N beyond a dashpot's explicit "
                    "limit; not run):\n\n")
            for r in refused:
                f.write("- %s\n" % r.split(": time step")[0])
            f.write("\n")
        f.write("| case | quantity | N | dt [s] | steps | measured | analytic | error | seconds |\n")
        f.write("|---|---|---:|---:|---:|---:|---:|---:|---:|\n")
        for r in rows:
            f.write("| %s | %s | %g | %.3e | %d | %.8g | %.8g | %.2e | %.2e |\n" % (
                r["case"], r["quantity"], r["N"], r["dt"], r["steps"], r["measured"],
                r["analytic"], r["error"], r["seconds"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    series = defaultdict(list)
    for r in rows:
        series[(r["case"], r["quantity"])].append(r)
    fig, axes = plt.subplots(1, 2, figsize=(15, 6.5))
    for ax, which in zip(axes, ("impacts", "other")):
        for (c, q), rs in sorted(series.items()):
            # no reference to converge to: the heap angles, the law's own e, the
            # unclipped net-impulse ratio (a property of the law, not an error)
            if args.laws and (c.startswith("heap") or q in ("convergedVsInput", "wrongSignSteps",
                                                             "angularMomentumError")
                              or (q == "frictionOverNetImpulse" and "Clip" not in c)):
                continue
            impacts = ("Impact" in c or "oblique" in c) if not args.laws else \
                ("sliding" in c or "backspin" in c or "restitution" in c)
            if (which == "impacts") != impacts:
                continue
            rs = sorted(rs, key=lambda r: r["N"])
            xs = [max(r["seconds"], 1e-7) for r in rs]
            ys = [max(r["error"], 1e-16) for r in rs]
            ax.loglog(xs, ys, "o-", ms=3, label="%s %s" % (c, q))
        ax.set_xlabel("wall-clock run time [s] (dt = t_c/N, N = %s)" %
                      ",".join(str(f) for f in fractions))
        ax.set_ylabel("error against analytic answer")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6.5, ncol=2)
    if args.laws:
        axes[0].set_title("sliding/spinning impacts, damped restitution")
        axes[1].set_title("rolling resistance: rolling to rest, inclines")
    else:
        axes[0].set_title("normal and oblique impacts")
        axes[1].set_title("free fall, resting particle and column, incline, elastic-gas energy")
    fig.suptitle("demFoam DEM kernel verification (errors below 1e-16 drawn at 1e-16)",
                 fontsize=10)
    fig.tight_layout()
    png = os.path.join(args.out, name + ".png")
    fig.savefig(png, dpi=110)
    print("wrote", md, "and", png)


if __name__ == "__main__":
    main()
