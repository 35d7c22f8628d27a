#!/usr/bin/env python3
"""Rotating-drum throughput benchmark: demFoam's DEM kernel against LIGGGHTS 3.8 and LAMMPS.

For each size (default 300, 20000, 200000 particles) the driver demThroughput
builds the scene, runs it with our kernel and writes the identical scene (same
initial positions and velocities, same material values, time step and skin)
for LIGGGHTS (the drum as an STL mesh) and for LAMMPS (the drum as a closed
cylindrical region turning about its axis, pair granular Hertz-Mindlin with
history), which are run in the same script. The codes are interleaved
(ours, LIGGGHTS, LAMMPS, ours, ... : a load change on a shared machine hits all
of them) and each is run --repeat times; the table gives the fastest run of
each with the spread (slowest/fastest). Every timed run is bound to the same
core (--cpu; by default the faster of the cores in a short calibration that is
printed): the cores of a shared virtual machine can differ in speed.

The start: by default (--settle 10000) our kernel first runs the lattice fill for 10,000
steps (0.1 s; not timed) in the faceted drum and saves the state, and every code's runs
begin from that settled, rotating bed (positions, velocities and spins; no springs), then
take --warmup steps before the timed ones. A bed straight from the lattice (--settle 0,
the earlier benchmark) bounces for thousands of steps, so two sizes timed after the same
number of steps sample different states (2.7 against 5.8 contacts per particle at 20,000
and 200,000 after 1,000 steps), and the cost per particle-step compared them.

Printed per size and code: particle-steps/s of the timed steps (wall clock;
the peers report wall-clock loop times; per CPU-second where known), contacts per particle
(particle-particle, sampled every 100 timed steps), our kernel's memory per
particle (demSystem::memoryBytes / N), peak RSS per particle, and the ratios.
Ours also runs the linear spring-dashpot law of the tutorials (same scene).
The benchmark is not part of the test suite.

Usage (repository root):  . etc/bashrc && python3 bench/demThroughput/demThroughput.py
    [--sizes 300 20000 200000] [--warmup 2000] [--steps S...] [--settle S...] [--repeat 3]
    [--wall cylinder|mesh|both] [--no-linear] [--no-liggghts] [--no-lammps] [--out FILE]
    [--cpu auto|none|K]
A full run at 200,000 particles takes about an hour on a 2-core machine:
--sizes 300 20000 for a quick one.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


# the core every timed run is bound to (None: not bound); see --cpu
CPU = None


def run(cmd, cwd=None, cpu="default"):
    """Run cmd, return (stdout+stderr text, peak RSS in bytes, CPU seconds) of that child."""
    cpu = CPU if cpu == "default" else cpu
    pin = (lambda: os.sched_setaffinity(0, {cpu})) if cpu is not None else None
    p = subprocess.Popen(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                         preexec_fn=pin)
    out = p.stdout.read()
    _, status, ru = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        sys.stderr.write(out[-3000:])
        raise SystemExit("%s failed (%d)" % (cmd[0], p.returncode))
    return out, ru.ru_maxrss * 1024, ru.ru_utime + ru.ru_stime


def ensure_package(exe, package):
    if shutil.which(exe):
        return True
    print("installing %s (Debian package %s) ..." % (exe, package), flush=True)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    sudo = [] if os.geteuid() == 0 else ["sudo"]
    subprocess.call(sudo + ["apt-get", "install", "-y", package], env=env,
                    stdout=subprocess.DEVNULL)
    return shutil.which(exe) is not None


def ensure_driver():
    exe = shutil.which("demThroughput")
    if exe:
        return exe
    env = dict(os.environ, WM_NCOMPPROCS="1")
    subprocess.check_call(["wmake", "libso", "src/demCloud/kernel"], cwd=ROOT, env=env)
    subprocess.check_call(["wmake", "bench/demThroughput"], cwd=ROOT, env=env)
    return os.path.join(os.environ["FOAM_USER_APPBIN"], "demThroughput")


def ours(exe, n, warmup, steps, wall, model, scenedir=None, start=None):
    cmd = [exe, "-n", str(n), "-warmup", str(warmup), "-steps", str(steps), "-wall", wall,
           "-model", model]
    if scenedir:
        cmd += ["-liggghts", scenedir]
    if start:
        cmd += ["-start", start]
    out, rss, _ = run(cmd)
    m = re.search(r"^RESULT (.*)$", out, re.M)
    r = dict(kv.split("=") for kv in m.group(1).split())
    name = "demFoam(%s)" % wall if model == "hertzMindlin" else "demFoam(%s, linear)" % wall
    return dict(code=name, n=n, steps=steps, psps=float(r["psps"]), cpuPsps=float(r["cpuPsps"]),
                contacts=float(r["ppContactsPerParticle"]), rss=rss / n,
                kernelBytes=float(r["kernelBytesPerParticle"]))


def peer(name, cmd, scenedir, n):
    """LIGGGHTS or LAMMPS on the scene in scenedir (same output format)."""
    out, rss, _ = run(cmd, cwd=scenedir)
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on 1 procs for (\d+) steps", out)
    secs, nsteps = float(loops[-1][0]), int(loops[-1][1])
    # thermo lines of the timed run: "step atoms csum"
    timed = out.split("Loop time")[-2]
    csum = [float(m.group(2)) for m in re.finditer(r"^\s+(\d+)\s+%d\s+([0-9.eE+-]+)\s*$" % n,
                                                    timed, re.M)]
    csum = csum[1:] if len(csum) > 1 else csum      # first line repeats the warm-up end
    # LAMMPS also prints the CPU share of the loop (LIGGGHTS 3.8 does not)
    cpu = re.findall(r"([0-9.]+)% CPU use with 1 MPI tasks", out)
    cpuPsps = n * nsteps / (secs * float(cpu[-1]) / 100) if cpu and float(cpu[-1]) > 0 else float("nan")
    return dict(code=name, n=n, steps=nsteps, psps=n * nsteps / secs, cpuPsps=cpuPsps,
                contacts=sum(csum) / len(csum) / n if csum else float("nan"),
                rss=rss / n, kernelBytes=float("nan"))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[300, 20000, 200000])
    ap.add_argument("--warmup", type=int, default=2000)
    ap.add_argument("--settle", type=int, nargs="+", default=[10000],
                    help="steps of ours (not timed) from the lattice to the start state that "
                         "every code's runs begin from (one value, or one per size; 0: the "
                         "lattice itself)")
    ap.add_argument("--steps", type=int, nargs="+", default=None,
                    help="timed steps per size (default 20000/2000/500)")
    ap.add_argument("--wall", choices=["cylinder", "mesh", "both"], default="both")
    ap.add_argument("--no-linear", action="store_true", help="skip ours with the linear law")
    ap.add_argument("--no-liggghts", action="store_true")
    ap.add_argument("--no-lammps", action="store_true")
    ap.add_argument("--out", default=None, help="also write the table (markdown) here")
    ap.add_argument("--repeat", type=int, default=3,
                    help="interleaved runs per code and size; the fastest is kept, with the spread")
    ap.add_argument("--cpu", default="auto",
                    help="the core every timed run (ours and the peers') is bound to: a number, "
                         "'auto' (the fastest core of a short calibration run on each) or 'none'")
    args = ap.parse_args()
    global CPU
    steps = args.steps or [20000 if n <= 1000 else 2000 if n <= 50000 else 500 for n in args.sizes]
    if len(steps) == 1:
        steps = steps * len(args.sizes)
    settle = args.settle * len(args.sizes) if len(args.settle) == 1 else args.settle
    if len(settle) != len(args.sizes) or min(settle) < 0:
        raise SystemExit("--settle: one number >= 0, or one per size (%d)" % len(args.sizes))
    exe = ensure_driver()
    have_lig = not args.no_liggghts and ensure_package("liggghts", "liggghts")
    have_lmp = not args.no_lammps and ensure_package("lmp", "lammps")
    walls = ["cylinder", "mesh"] if args.wall == "both" else [args.wall]
    # The cores of a shared virtual machine need not be equally fast (measured here: one of
    # two 30 % slower than the other for an hour, neighbours on the host), and an unbound
    # process lands on either: every code runs on the same core, so that their ratios do not
    # depend on where each run landed. The calibration's figures are printed.
    cores = sorted(os.sched_getaffinity(0))
    if args.cpu == "none":
        CPU = None
    elif args.cpu == "auto":
        speed = {}
        for _ in range(2):
            for c in cores:
                out, _, _ = run([exe, "-n", "2000", "-warmup", "200", "-steps", "1000"], cpu=c)
                m = re.search(r"psps=([0-9.e+]+)", out)
                speed[c] = max(speed.get(c, 0.0), float(m.group(1)) if m else 0.0)
        CPU = max(cores, key=lambda c: speed[c])
        print("cores (calibration, 2,000 particles, fastest of 2): %s; timed runs on core %d"
              % (", ".join("%d: %.3e" % (c, speed[c]) for c in cores), CPU), flush=True)
    else:
        CPU = int(args.cpu)
        if CPU not in cores:
            raise SystemExit("--cpu %d: not one of this process's cores %s" % (CPU, cores))

    rows = []
    for n, s, st in zip(args.sizes, steps, settle):
        tmp = tempfile.mkdtemp(prefix="demThroughput%d_" % n)
        start = None
        if st > 0:
            # the shared start: the lattice run on by ours (Hertz-Mindlin), saved with 17
            # digits; every code's timed runs begin from it, without springs. It settles in the
            # faceted drum (LIGGGHTS' STL): the facets lie inside the analytic cylinder of
            # the other runs (by up to 0.04 d at 300 beads), so a bed that rests on them
            # starts just clear of the cylinder, while one that rests on the cylinder would
            # start deep in LIGGGHTS' facets.
            start = os.path.join(tmp, "start.state")
            t1 = time.time()
            run([exe, "-n", str(n), "-warmup", "0", "-steps", str(st), "-wall", "mesh",
                 "-save", start])
            print("N=%d: start state after %d settling steps of ours (%.0f s, not timed)"
                  % (n, st, time.time() - t1), flush=True)
        # our jobs and the peers' in one interleaved round
        jobs = [(w, "hertzMindlin") for w in walls]
        if not args.no_linear:
            jobs.append((walls[0], "linearSpringDashpot"))
        results = {}
        t0 = time.time()
        for k in range(args.repeat):
            for j, (w, model) in enumerate(jobs):
                # the first run writes the peers' scene (same warm-up and timed steps)
                r = ours(exe, n, args.warmup, s, w, model, tmp if k == 0 and j == 0 else None,
                         start)
                results.setdefault(r["code"], []).append(r)
            if have_lig:
                r = peer("LIGGGHTS 3.8 (mesh)", ["liggghts", "-in", "in.drum", "-log", "none"], tmp, n)
                results.setdefault(r["code"], []).append(r)
            if have_lmp:
                r = peer("LAMMPS (cylinder)", ["lmp", "-in", "in.drum.lammps", "-log", "none"], tmp, n)
                results.setdefault(r["code"], []).append(r)
        best = {}
        for code, runs in results.items():
            r = dict(max(runs, key=lambda q: q["psps"]))
            r["spread"] = min(q["psps"] for q in runs) / r["psps"]
            r["cpuPsps"] = max(q["cpuPsps"] for q in runs)
            r["runs"] = len(runs)
            r["settle"] = st
            best[code] = r
            rows.append(r)
        for code in ("LIGGGHTS 3.8 (mesh)", "LAMMPS (cylinder)"):
            if code not in best:
                continue
            for r in best.values():
                if r["code"].startswith("demFoam"):
                    r.setdefault("ratio", {})[code] = r["psps"] / best[code]["psps"]
        for r in best.values():
            print("%-28s N=%-7d %.3e particle-steps/s (fastest of %d, spread %.2f)  contacts/particle"
                  " %.2f  kernel %s B/particle  peak RSS %.0f B/particle %s"
                  % (r["code"], n, r["psps"], r["runs"], r["spread"], r["contacts"],
                     "%.0f" % r["kernelBytes"] if r["kernelBytes"] == r["kernelBytes"] else "-",
                     r["rss"], " ".join("x%.2f vs %s" % (v, c.split()[0])
                                        for c, v in r.get("ratio", {}).items())), flush=True)
        print("    (N=%d: %.0f s)" % (n, time.time() - t0), flush=True)
        shutil.rmtree(tmp, ignore_errors=True)

    lines = ["| code | N | start | timed steps | particle-steps/s (fastest) | spread | ours/LIGGGHTS "
             "| ours/LAMMPS | particle-steps per CPU-s | pp contacts/particle "
             "| kernel memory [B/particle] | peak RSS [B/particle] |",
             "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        ratio = r.get("ratio", {})
        lines.append("| %s | %d | %s | %d | %.3e | %.2f | %s | %s | %s | %.2f | %s | %.0f |" % (
            r["code"], r["n"],
            "settled %d + %d" % (r["settle"], args.warmup) if r["settle"] else "lattice + %d" % args.warmup,
            r["steps"], r["psps"], r["spread"],
            "%.2f" % ratio["LIGGGHTS 3.8 (mesh)"] if "LIGGGHTS 3.8 (mesh)" in ratio else "",
            "%.2f" % ratio["LAMMPS (cylinder)"] if "LAMMPS (cylinder)" in ratio else "",
            "%.3e" % r["cpuPsps"] if r["cpuPsps"] == r["cpuPsps"] else "",
            r["contacts"], "%.0f" % r["kernelBytes"] if r["kernelBytes"] == r["kernelBytes"] else "",
            r["rss"]))
    lines.append("\nfastest of %d interleaved runs per code; spread = slowest/fastest; ratios of the "
                 "wall-clock figures; per CPU-s: ours from getrusage, LAMMPS from its '%% CPU use' "
                 "line (LIGGGHTS 3.8 prints none); %s" % (args.repeat,
                 "every run on core %d" % CPU if CPU is not None else "runs not bound to a core"))
    big = [r for r in rows if r["code"] == "demFoam(%s)" % walls[0] and r["n"] >= 20000]
    if len(big) >= 2:
        c = {r["n"]: 1 / r["psps"] for r in big}
        lines.append("Cost per particle-step (wall), N=%d / N=%d (%s): %.2f"
                     % (max(c), min(c), walls[0], c[max(c)] / c[min(c)]))
    print("\n".join(lines))
    if args.out:
        with open(args.out, "w") as f:
            f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
