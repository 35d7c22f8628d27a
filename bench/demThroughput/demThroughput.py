#!/usr/bin/env python3
"""Rotating-drum throughput benchmark: demFoam's DEM kernel against LIGGGHTS 3.8.

For each size (default 300, 20000, 200000 particles) the driver demThroughput
builds the scene, runs it with our kernel and writes the identical scene (same
initial positions and velocities, same drum triangulation, same material
values, time step and skin) for LIGGGHTS, which is then run in the same
script. Printed per size and code: particle-steps/s of the timed steps,
contacts per particle (particle-particle, both codes sampled every 100 timed
steps), peak memory per particle (peak RSS of the process / N), and the
ratio ours/LIGGGHTS. The benchmark is not part of the test suite.

Usage (repository root):  . etc/bashrc && python3 bench/demThroughput/demThroughput.py
    [--sizes 300 20000 200000] [--warmup 2000] [--steps S...] [--wall cylinder|mesh|both]
    [--no-liggghts] [--out FILE] [--repeat R]
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def run(cmd, cwd=None):
    """Run cmd, return (stdout+stderr text, peak RSS in bytes, CPU seconds) of that child."""
    p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    out = p.stdout.read()
    _, status, ru = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.stderr.write(out[-3000:])
        raise SystemExit("%s failed (%d)" % (cmd[0], p.returncode))
    return out, ru.ru_maxrss * 1024, ru.ru_utime + ru.ru_stime


def ensure_liggghts():
    if shutil.which("liggghts"):
        return True
    print("installing LIGGGHTS 3.8 (Debian package liggghts) ...", flush=True)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    sudo = [] if os.geteuid() == 0 else ["sudo"]
    subprocess.call(sudo + ["apt-get", "install", "-y", "liggghts"], env=env,
                    stdout=subprocess.DEVNULL)
    return shutil.which("liggghts") is not None


def ensure_driver():
    exe = shutil.which("demThroughput")
    if exe:
        return exe
    env = dict(os.environ, WM_NCOMPPROCS="1")
    subprocess.check_call(["wmake", "libso", "src/demCloud/kernel"], cwd=ROOT, env=env)
    subprocess.check_call(["wmake", "bench/demThroughput"], cwd=ROOT, env=env)
    return os.path.join(os.environ["FOAM_USER_APPBIN"], "demThroughput")


def ours(exe, n, warmup, steps, wall, ligdir):
    cmd = [exe, "-n", str(n), "-warmup", str(warmup), "-steps", str(steps), "-wall", wall]
    if ligdir:
        cmd += ["-liggghts", ligdir]
    out, rss, _ = run(cmd)
    m = re.search(r"^RESULT (.*)$", out, re.M)
    r = dict(kv.split("=") for kv in m.group(1).split())
    return dict(code="demFoam(%s)" % wall, n=n, steps=steps, seconds=float(r["seconds"]),
                psps=float(r["psps"]), cpuPsps=float(r["cpuPsps"]), contacts=float(r["ppContactsPerParticle"]),
                wallContacts=float(r["wallContactsPerParticle"]), rss=rss / n,
                kernelBytes=float(r["kernelBytesPerParticle"]))


def liggghts(ligdir, n, steps):
    import time
    t0 = time.time()
    out, rss, cpu = run(["liggghts", "-in", "in.drum", "-log", "log.liggghts"], cwd=ligdir)
    wall = time.time() - t0
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps", out)
    secs, nsteps = float(loops[-1][0]), int(loops[-1][1])
    # LIGGGHTS reports wall-clock loop times only (process CPU includes start-up)
    # thermo lines of the timed run: "step atoms csum"
    timed = out.split("Loop time")[-2]
    csum = [float(m.group(2)) for m in re.finditer(r"^\s+(\d+)\s+%d\s+([0-9.eE+-]+)\s*$" % n,
                                                    timed, re.M)]
    csum = csum[1:] if len(csum) > 1 else csum      # first line repeats the warm-up end
    return dict(code="LIGGGHTS 3.8 (mesh)", n=n, steps=nsteps, seconds=secs,
                psps=n * nsteps / secs, cpuPsps=float("nan"), contacts=sum(csum) / len(csum) / n if csum else float("nan"),
                wallContacts=float("nan"), rss=rss / n, kernelBytes=float("nan"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[300, 20000, 200000])
    ap.add_argument("--warmup", type=int, default=2000)
    ap.add_argument("--steps", type=int, nargs="+", default=None,
                    help="timed steps per size (default 20000/2000/500)")
    ap.add_argument("--wall", choices=["cylinder", "mesh", "both"], default="both")
    ap.add_argument("--no-liggghts", action="store_true")
    ap.add_argument("--out", default=None, help="also write the table (markdown) here")
    ap.add_argument("--repeat", type=int, default=1,
                    help="runs per code and size; the fastest is kept (shared machines)")
    args = ap.parse_args()
    steps = args.steps or [20000 if n <= 1000 else 2000 if n <= 50000 else 500 for n in args.sizes]
    if len(steps) == 1:
        steps = steps * len(args.sizes)
    exe = ensure_driver()
    have_lig = not args.no_liggghts and ensure_liggghts()
    walls = ["cylinder", "mesh"] if args.wall == "both" else [args.wall]

    rows = []
    for n, s in zip(args.sizes, steps):
        tmp = tempfile.mkdtemp(prefix="demThroughput%d_" % n)
        for i, w in enumerate(walls):
            runs = [ours(exe, n, args.warmup, s, w, tmp if i == 0 and have_lig and k == 0 else None)
                    for k in range(args.repeat)]
            r = max(runs, key=lambda q: q["psps"])
            rows.append(r)
            print("%-20s N=%-7d %.3e particle-steps/s  contacts/particle %.2f  peak RSS %.0f B/particle"
                  % (r["code"], n, r["psps"], r["contacts"], r["rss"]), flush=True)
        if have_lig:
            lig = max((liggghts(tmp, n, s) for k in range(args.repeat)), key=lambda q: q["psps"])
            rows.append(lig)
            print("%-20s N=%-7d %.3e particle-steps/s  contacts/particle %.2f  peak RSS %.0f B/particle"
                  % (lig["code"], n, lig["psps"], lig["contacts"], lig["rss"]), flush=True)
            for r in rows:
                if r["n"] == n and r["code"].startswith("demFoam"):
                    r["ratio"] = r["psps"] / lig["psps"]
                    print("    ratio %s / LIGGGHTS = %.2f (wall-clock loop time)"
                          % (r["code"], r["ratio"]), flush=True)
        shutil.rmtree(tmp, ignore_errors=True)

    lines = ["| code | N | timed steps | particle-steps/s | ours/LIGGGHTS "
             "| ours: particle-steps per CPU-s | pp contacts/particle "
             "| peak RSS [B/particle] |", "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append("| %s | %d | %d | %.3e | %s | %s | %.2f | %.0f |" % (
            r["code"], r["n"], r["steps"], r["psps"],
            "%.2f" % r["ratio"] if "ratio" in r else "",
            "%.3e" % r["cpuPsps"] if r["cpuPsps"] == r["cpuPsps"] else "",
            r["contacts"], r["rss"]))
    big = [r for r in rows if r["code"] == "demFoam(cylinder)" and r["n"] >= 20000]
    if len(big) >= 2:
        c = [1 / r["psps"] for r in big]
        lines.append("\nCost per particle-step (wall), largest/smallest of N >= 20000 (cylinder): %.2f"
                     % (max(c) / min(c)))
    print("\n".join(lines))
    if args.out:
        with open(args.out, "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
