#!/usr/bin/env python3
"""Parallel scaling of demFoam: serial against 2 (and 4) ranks, interleaved, on the scenes
users run, with LIGGGHTS 3.8's own 1-against-2-rank scaling on drums of the same sizes.

Scenes (each prepared once: mesh, insertion, settling serially; then every timed run starts
from the settled state and runs the same window):
  drum300   the reference's H-N3A3 (300 particles, tutorials/rotatingCylinder), rotating
  drum20k   the same drum with 20,000 particles of d = 1.5 mm (N3's material), rotating
  drum200k  200,000 particles of d = 0.7 mm (expensive: an hour of settling on 2 cores;
            only with --scenes drum200k)
  pipe      the oscillating pipe (1,600 particles, two-way coupled, k-epsilon,
            tutorials/oscillatingPipe, half-resolution mesh), coupled window after settling
Decompositions: axial slabs (decomposePar simple 1 1 N): the drums' bed lies along the
whole axis; the pipe's cut runs across its periodic axis too (the slabs meet there through
processorCyclic faces), as in its tutorial (--pipe-split vertical: the plane through the
axis instead, simple N 1 1, for comparison).

The runs are interleaved (serial, 2 ranks, [4 ranks,] serial, ...) and the fastest of
--repeat runs of each is kept, with the spread (slowest/fastest - 1) and the speed-up of the
medians, because single runs on a shared machine vary by 20-35 %. Printed per scene and rank count: wall seconds of the
solver process, speed-up against serial, parallel efficiency, the exchange share of the DEM
time (busiest .. idlest rank) and the particle imbalance (max/mean over ranks).

--realtime (root only) runs every timed process under SCHED_FIFO (chrt -f 50), so that other
work on a shared machine cannot take its cores (the kernel's RT throttling still leaves it 5 %
of the CPU); during a serial run a lower-priority spinner holds the other core, so that the
serial and the parallel runs see the same quiet machine. Without it, a busy machine makes
every parallel run wait for descheduled ranks at each DEM step and the figures mean nothing.

Usage (repository root):  . etc/bashrc && python3 bench/parallelScaling/parallelScaling.py
    [--scenes drum300 drum20k pipe] [--repeat 3] [--ranks 1 2] [--no-liggghts]
    [--realtime] [--keep DIR [--prepare-only]] [--sum-order spatial|id]

With --keep DIR a scene prepared there by an earlier run (same parameters) is reused, so the
hour of settling of drum200k can run at any time (--prepare-only, e.g. under nice while the
machine does other work) and the timed runs later on a quiet machine.
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DRUM = os.path.join(ROOT, "tutorials", "rotatingCylinder")

# scene: (particle diameter override or None, count, settle end, window end, fluid step)
SCENES = {
    "drum300": dict(d=None, n=None, settle=0.5, end=1.3),
    # 0.02 s (20 fluid steps, the window of issue 10's own measurement): the start (reading
    # 20,000 particles, Open MPI's, the halo's) is a fixed cost, which a 0.005 s window
    # (5.9 s serially) weighed at about 8 % of the 2-rank wall time
    "drum20k": dict(d=1.5e-3, n=20000, settle=0.12, end=0.14, rotate=0.1),
    # one fluid step (deltaT 0.001): 2,300 DEM steps of 200,000 particles
    "drum200k": dict(d=0.7e-3, n=200000, settle=0.1, end=0.101, rotate=0.08),
    # 100 fluid steps of the coupled oscillation (0.2 s), ending at a write
    # time (writeInterval 0.1) so that the solver prints its DEM time, exchange share and
    # balance; shorter, the start of mpirun and of the coupling weighs more
    "pipe": dict(settle=0.4, end=0.6),
}


REALTIME = False
PIPE_SPLIT = "axial"


def sh(cmd, cwd, log, timed=False, core=None):
    """Run cmd in cwd, output to log; return wall seconds. Exit on failure. A timed run
    under --realtime: SCHED_FIFO, with a spinner on the other cores for fewer ranks. core:
    bind the (serial) run to that core, the spinners to the others."""
    def on(c):
        """preexec_fn binding the child to core c (None: unbound)"""
        return (lambda: os.sched_setaffinity(0, {c})) if c is not None else None
    spinners = []
    cores = sorted(os.sched_getaffinity(0))
    if REALTIME and not timed and cmd[0] in ("demParticleFoam", "mpirun"):
        cmd = ["chrt", "-f", "50"] + cmd      # the settling runs, untimed
    if timed and REALTIME:
        ranks = int(cmd[cmd.index("-np") + 1]) if "-np" in cmd else 1
        # a bound run's spinners take the other cores; an unbound run's are unbound too
        others = [c for c in cores if c != core] if core is not None else [None] * len(cores)
        for c in others[:max(0, len(cores) - ranks)]:
            spinners.append(subprocess.Popen(["chrt", "-f", "40", "sh", "-c", "while :; do :; done"],
                                             preexec_fn=on(c)))
        cmd = ["chrt", "-f", "50"] + cmd
    t0 = time.time()
    with open(os.path.join(cwd, log), "w") as f:
        rc = subprocess.call(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, preexec_fn=on(core))
    dt = time.time() - t0
    for p in spinners:
        p.kill()
        p.wait()
    if rc != 0:
        sys.stderr.write(open(os.path.join(cwd, log)).read()[-3000:])
        raise SystemExit("%s failed in %s (%d)" % (" ".join(cmd), cwd, rc))
    return dt


def set_entry(path, key, value):
    """Replace 'key ...;' at the start of a line of an OpenFOAM dictionary."""
    text = open(path).read()
    new, n = re.subn(r"(?m)^(\s*%s\s+)[^;]*;" % re.escape(key), r"\g<1>%s;" % value, text)
    if n == 0:
        new = text + "\n%s %s;\n" % (key, value)
    open(path, "w").write(new)


def write_decomposition(case, n, nprocs):
    with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
        f.write("FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
                "numberOfSubdomains %d;\nmethod simple;\ncoeffs { n (%s); delta 0.001; }\n"
                % (nprocs, " ".join(str(k) for k in n)))


PREPARED = ".demBenchPrepared"


def preparation(spec):
    """What the prepared state depends on: the scene without its window's end"""
    return repr(sorted((k, v) for k, v in spec.items() if k != "end"))


def prepared(case, spec):
    """A case that an earlier run with the same --keep folder prepared for this scene (the
    marker holds the scene's parameters, so a changed scene is prepared anew)."""
    try:
        return open(os.path.join(case, PREPARED)).read() == preparation(spec)
    except OSError:
        return False


def mark_prepared(case, spec):
    with open(os.path.join(case, PREPARED), "w") as f:
        f.write(preparation(spec))


def set_window(case, spec):
    """The timed window: from the settled state to the scene's end, written at its end"""
    cd = os.path.join(case, "system", "controlDict")
    set_entry(cd, "endTime", spec["end"])
    set_entry(cd, "writeInterval", spec["end"] - spec["settle"])
    set_entry(cd, "startFrom", "startTime")
    set_entry(cd, "startTime", spec["settle"])


def reuse_prepared(case, spec, name):
    """True if the case is reused: then the decompositions of the earlier timed runs are
    removed (run_scene makes them anew)."""
    if not prepared(case, spec):
        return False
    print("  %s: the case an earlier run prepared is reused" % name, flush=True)
    for p in os.listdir(case):
        if p.startswith("np") and ".processor" in p:
            shutil.rmtree(os.path.join(case, p))
    return True


def prepare_drum(work, name, spec):
    case = os.path.join(work, name)
    if reuse_prepared(case, spec, name):
        set_window(case, spec)
        return case, "demParticleFoam", (1, 1)
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(DRUM, "H-N3A3"), case,
                    ignore=shutil.ignore_patterns("[0-9]*", "processor*", "log.*", "postProcessing"))
    for sub in ("system", "constant"):
        for fn in os.listdir(os.path.join(case, sub)):
            p = os.path.join(case, sub, fn)
            if os.path.isfile(p):
                t = open(p).read().replace('#include "../../common/', '#include "%s/common/' % DRUM)
                open(p, "w").write(t)
    shutil.copy(os.path.join(ROOT, "tutorials", "meshes", "drumOGrid", "system", "bfcMeshDict"),
                os.path.join(case, "system"))
    props = os.path.join(case, "constant", "demCloudProperties")
    text = open(props).read()
    # no frames: the graphic process is measured in bench/graphicProcess
    text += "\n#remove graphics\n"
    if spec["d"]:
        text += ("\nspecies { N3 { diameter %g; density 1140; E 5.0e4; kn 5.0e4; nu 0.46; "
                 "e 0.77; mu 0.4; } }\n" % spec["d"])
        text = re.sub(r"particles\s*\{[^}]*\}", "particles { N3 %d; }" % spec["n"], text)
        # the walls start turning before the timed window (dictionaries merge)
        text += "\nwalls { %s }\n" % " ".join("%s { startTime %g; }" % (w, spec["rotate"])
                                               for w in ("wall", "front", "back"))
    open(props, "w").write(text)
    cd = os.path.join(case, "system", "controlDict")
    set_entry(cd, "endTime", spec["settle"])
    set_entry(cd, "writeInterval", spec["settle"])
    sh(["bfcMesh"], case, "log.bfcMesh")
    sh(["demInsertParticles"], case, "log.demInsertParticles")
    cores = os.cpu_count() or 1
    if spec["d"] and cores >= 2:
        # the large beds settle on 2 ranks (the same bits as serially)
        print("  %s: settling to t = %g s (2 ranks) ..." % (name, spec["settle"]), flush=True)
        write_decomposition(case, (1, 1, 2), 2)
        sh(["decomposePar"], case, "log.decomposePar.settle")
        sh(["mpirun", "-np", "2", "demParticleFoam", "-parallel"], case, "log.settle")
        sh(["reconstructPar", "-latestTime"], case, "log.reconstructPar.settle")
        for p in os.listdir(case):
            if p.startswith("processor"):
                shutil.rmtree(os.path.join(case, p))
    else:
        print("  %s: settling to t = %g s (serial) ..." % (name, spec["settle"]), flush=True)
        sh(["demParticleFoam"], case, "log.settle")
    set_window(case, spec)
    mark_prepared(case, spec)
    return case, "demParticleFoam", (1, 1)


def set_pipe_window(case, spec):
    """The pipe's timed window (its controlDict takes endTime from system/endTime)"""
    cd = os.path.join(case, "system", "controlDict")
    with open(os.path.join(case, "system", "endTime"), "w") as f:
        f.write("endTime %g;\n" % spec["end"])
    set_entry(cd, "startFrom", "startTime")
    set_entry(cd, "startTime", spec["settle"])


def prepare_pipe(work, spec):
    src = os.path.join(ROOT, "tutorials", "oscillatingPipe")
    case = os.path.join(work, "pipe")
    split = (1, 1) if PIPE_SPLIT == "axial" else (2, 1)
    if reuse_prepared(case, spec, "pipe"):
        set_pipe_window(case, spec)
        return case, "demPimpleFoam", split
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(src, case, ignore=shutil.ignore_patterns(
        "[1-9]*", "0.[0-9]*", "processor*", "log.*", "postProcessing"))
    allrun = os.path.join(case, "Allrun")
    t = open(allrun).read()
    t = t.replace("../../etc/bashrc", os.path.join(ROOT, "etc", "bashrc"))
    t = t.replace("../meshes/", os.path.join(ROOT, "tutorials", "meshes") + "/")
    open(allrun, "w").write(t)
    print("  pipe: mesh, insertion, settling and a first coupled step (tutorial Allrun) ...",
          flush=True)
    env = dict(os.environ)
    with open(os.path.join(case, "log.Allrun"), "w") as f:
        rc = subprocess.call(["./Allrun", str(spec["settle"] + 0.001), "1"], cwd=case,
                             stdout=f, stderr=subprocess.STDOUT, env=env)
    if rc != 0:
        raise SystemExit("pipe Allrun failed: %s/log.Allrun" % case)
    with open(os.path.join(case, "constant", "demCloudProperties"), "a") as f:
        f.write("\n#remove graphics\n")
    set_pipe_window(case, spec)
    for t in os.listdir(case):
        if re.match(r"^[0-9.e-]+$", t) and float(t) > spec["settle"] + 1e-9:
            shutil.rmtree(os.path.join(case, t))
    mark_prepared(case, spec)
    return case, "demPimpleFoam", split


def clean_later_times(case, start):
    for root in [case] + [os.path.join(case, p) for p in os.listdir(case) if p.startswith("processor")]:
        for t in os.listdir(root):
            if re.match(r"^[0-9.e-]+$", t) and float(t) > start + 1e-9:
                shutil.rmtree(os.path.join(root, t))


def parse_log(path):
    """From the solver log: the progress table's last row (exchange share: the largest over
    the processors), the balance line, and the DEM-only wall time per simulated second
    (the master's 'DEM time' line)."""
    sys.path.insert(0, os.path.join(ROOT, "tests", "tools"))
    from demLogTable import read_progress
    text = open(path).read()
    rows = read_progress(text)[0]
    last = rows[-1] if rows else {}
    imb = re.findall(r"imbalance max/mean ([0-9.e+-]+)", text)
    dem = re.findall(r"DEM wall time per simulated s ([0-9.e+-]+)", text)
    return dict(share=last.get("exchange [%]") if last.get("exchange [%]", "-") != "-" else None,
                imbalance=imb[-1] if imb else None, particles=last.get("particles", "?"),
                dem=float(dem[-1]) if dem else None)


def run_scene(case, solver, split, start, ranks, repeat):
    for np_ in ranks:
        if np_ > 1:
            for p in os.listdir(case):
                if p.startswith("processor"):
                    shutil.rmtree(os.path.join(case, p))
            n = (split[0], split[1], np_) if split == (1, 1) else (np_, 1, 1)
            write_decomposition(case, n, np_)
            sh(["decomposePar", "-time", "%g" % start], case, "log.decomposePar.%d" % np_)
            os.rename(os.path.join(case, "processor0"), os.path.join(case, "np%d.processor0" % np_))
            for k in range(1, np_):
                os.rename(os.path.join(case, "processor%d" % k), os.path.join(case, "np%d.processor%d" % (np_, k)))
    times = {r: [] for r in ranks}
    dem = {r: [] for r in ranks}
    info = {}
    serialByCore = {}
    for rep in range(repeat):
        for np_ in ranks:
            # the decomposition of this rank count in place
            for p in os.listdir(case):
                if p.startswith("processor"):
                    shutil.rmtree(os.path.join(case, p))
            if np_ > 1:
                for k in range(np_):
                    shutil.copytree(os.path.join(case, "np%d.processor%d" % (np_, k)),
                                    os.path.join(case, "processor%d" % k))
            clean_later_times(case, start)
            cmd = [solver] if np_ == 1 else (
                ["mpirun", "-np", str(np_)] + mpirun_flags(np_) + [solver, "-parallel"])
            log = "log.run.%d.%d" % (np_, rep)
            # the serial runs take the cores in turn: the cores of a shared virtual machine
            # need not be equally fast (one of two measured 30 % slower for an hour)
            mine = sorted(os.sched_getaffinity(0))
            core = mine[rep % len(mine)] if np_ == 1 else None
            times[np_].append(sh(cmd, case, log, timed=True, core=core))
            if core is not None:
                serialByCore.setdefault(core, []).append(times[np_][-1])
            info[np_] = parse_log(os.path.join(case, log))
            if info[np_]["dem"]:
                dem[np_].append(info[np_]["dem"])
            print("    run %d, %d rank(s)%s: %.1f s" % (rep + 1, np_, " on core %d" % core
                                                      if core is not None else "",
                                                      times[np_][-1]), flush=True)
    if serialByCore:
        print("    serial, fastest per core: %s" % ", ".join(
            "core %d %.2f s" % (c, min(t)) for c, t in sorted(serialByCore.items())), flush=True)
    info["serialByCore"] = {c: min(t) for c, t in serialByCore.items()}
    return times, dem, info


def mpirun_flags(np_):
    """As the tutorials (etc/scripts/demDecomposition.sh, demMpirunFlags): more ranks than
    cores yield their core while they wait (etc/bashrc's default); with a core each they poll;
    on one host, the shared-memory transport without the network ones' probing at the start."""
    out = subprocess.check_output(
        ["bash", "-c", '. "%s/etc/scripts/demDecomposition.sh" && demMpirunFlags %d'
         % (ROOT, np_)], text=True)
    return out.split()


def liggghts_scaling(work, n, repeat):
    """LIGGGHTS' own 1- and 2-rank times on the demThroughput drum of n particles."""
    if not shutil.which("liggghts") or not shutil.which("demThroughput"):
        return None
    d = os.path.join(work, "liggghts%d" % n)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    # 4e7 particle-steps (2,000 steps at 20,000): a LIGGGHTS run of a minute or less
    steps = max(200, int(4e7/n))
    # the driver writes its Hertz-Mindlin drum for LIGGGHTS (and times our kernel on it)
    subprocess.check_call(["demThroughput", "-n", str(n), "-steps", str(steps), "-warmup", "200",
                           "-liggghts", d],
                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    inp = [f for f in os.listdir(d) if f.startswith("in.")][0]
    times = {1: [], 2: []}
    for rep in range(repeat):
        for np_ in (1, 2):
            cmd = ["liggghts", "-in", inp] if np_ == 1 else (
                ["mpirun", "-np", "2"] + mpirun_flags(2)
                + ["liggghts", "-in", inp])
            times[np_].append(sh(cmd, d, "log.%d.%d" % (np_, rep), timed=True))
    return times


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", nargs="+", default=["drum300", "drum20k", "pipe"], choices=list(SCENES))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--ranks", type=int, nargs="+", default=None)
    ap.add_argument("--no-liggghts", action="store_true")
    ap.add_argument("--keep", default=None, help="work folder to keep (default: a temporary one)")
    ap.add_argument("--prepare-only", action="store_true",
                    help="prepare (settle) the scenes in the --keep folder and stop; a later run "
                         "with the same --keep reuses them")
    ap.add_argument("--realtime", action="store_true", help="SCHED_FIFO timed runs (root)")
    ap.add_argument("--sum-order", choices=["spatial", "id"], default="spatial",
                    help="the pair sums' order in the timed runs (spatialSumOrder yes, the "
                         "default, or no: the id order)")
    ap.add_argument("--pipe-split", choices=["axial", "vertical"], default="axial",
                    help="the pipe's decomposition: slabs along the axis (the tutorial's) or "
                         "the vertical plane through it")
    a = ap.parse_args()
    global REALTIME, PIPE_SPLIT
    REALTIME = a.realtime
    PIPE_SPLIT = a.pipe_split
    if os.geteuid() == 0:
        # Open MPI refuses root without these
        os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    cores = os.cpu_count() or 1
    ranks = a.ranks or ([1, 2, 4] if cores >= 4 else [1, 2])
    if a.prepare_only and not a.keep:
        ap.error("--prepare-only needs --keep DIR")
    work = a.keep or tempfile.mkdtemp(prefix="demBench-scaling-")
    os.makedirs(work, exist_ok=True)
    rows = []
    percore = {}
    for name in a.scenes:
        spec = SCENES[name]
        print("%s: preparing in %s" % (name, work), flush=True)
        if name == "pipe":
            case, solver, split = prepare_pipe(work, spec)
        else:
            case, solver, split = prepare_drum(work, name, spec)
        if a.prepare_only:
            continue
        set_entry(os.path.join(case, "constant", "demCloudProperties"), "spatialSumOrder",
                  "yes" if a.sum_order == "spatial" else "no")
        times, dem, info = run_scene(case, solver, split, spec["settle"], ranks, a.repeat)
        percore[name] = info.pop("serialByCore")
        base = min(times[1])
        mbase = statistics.median(times[1])
        dbase = min(dem[1]) if dem[1] else None
        for np_ in ranks:
            best = min(times[np_])
            spread = max(times[np_])/best - 1
            i = info[np_]
            dbest = min(dem[np_]) if dem[np_] else None
            rows.append((name, i["particles"], np_, best, spread, base/best, base/best/np_,
                         mbase/statistics.median(times[np_]),
                         "%.2f (%.2f)" % (dbest, dbase/dbest) if dbest and dbase else "-",
                         "%s %%" % i["share"] if i["share"] else "-", i["imbalance"] or "-"))
        if name in ("drum20k", "drum200k") and not a.no_liggghts:
            lt = liggghts_scaling(work, SCENES[name]["n"], a.repeat)
            if lt:
                b = min(lt[1])
                for np_ in (1, 2):
                    best = min(lt[np_])
                    rows.append(("LIGGGHTS drum %d" % SCENES[name]["n"], SCENES[name]["n"], np_, best,
                                 max(lt[np_])/best - 1, b/best, b/best/np_,
                                 statistics.median(lt[1])/statistics.median(lt[np_]), "-", "-", "-"))
    if a.prepare_only:
        print("prepared in %s: %s" % (work, " ".join(a.scenes)))
        return
    print()
    print("| scene | particles | ranks | wall s of the solver (fastest of %d) | spread | speed-up "
          "| efficiency | speed-up of the medians | DEM wall s per simulated s (speed-up) "
          "| exchange share of DEM time (largest over ranks) | imbalance max/mean |" % a.repeat)
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %s | %d | %.1f | %.0f %% | %.2f | %.2f | %.2f | %s | %s | %s |"
              % (r[0], r[1], r[2], r[3], 100*r[4], r[5], r[6], r[7], r[8], r[9], r[10]))
    print()
    print("Serial runs, fastest per core (the serial runs take the cores in turn; the speed-ups "
          "above are against the fastest serial run on any core): " + "; ".join(
              "%s %s" % (n, ", ".join("core %d %.2f s" % (c, t) for c, t in sorted(pc.items())))
              for n, pc in percore.items()))
    print("Machine: %d cores (%s)%s; pair sums in the %s order; windows: %s" % (cores, cpu_name(),
          ", timed runs SCHED_FIFO (--realtime)" if REALTIME else "", a.sum_order, ", ".join(
        "%s %g..%g s" % (s, SCENES[s]["settle"], SCENES[s]["end"]) for s in a.scenes))
          + ("; pipe cut %s" % ("in axial slabs" if PIPE_SPLIT == "axial" else
                                "by the vertical plane through its axis")
             if "pipe" in a.scenes else ""))
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)


def cpu_name():
    try:
        for l in open("/proc/cpuinfo"):
            if l.startswith("model name"):
                return l.split(":", 1)[1].strip()
    except OSError:
        pass
    return "?"


if __name__ == "__main__":
    main()
