#!/usr/bin/env python3
"""Stiff and extreme fluid-particle coupling cases (demPimpleFoam, two-way).

Each scenario starts from the closed box tests/cases/settlingBox (20 x 60 x 20 mm of
liquid, walls all round, gravity -y), changes a few keywords, runs blockMesh,
demInsertParticles and demPimpleFoam, and checks that the run either stays bounded
(finite fields; no particle faster than it can physically get; the liquid never faster
than the particles that drive it; the particles all there) or stops with the expected
message that names the file and keyword.

    couplingStability.py <scenario>      run one, exit 0 when it behaves as expected
    couplingStability.py --all [--markdown FILE]
                                         run all; write the table into FILE between its
                                         couplingStability markers (docs/stability.md)
    couplingStability.py --list
"""
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "tools"))
import numpy as np  # noqa: E402
from foamFieldIO import read_cloud_field, read_internal_field  # noqa: E402

G = 9.81
TEMPLATE = os.path.join(os.environ["DEM_PROJECT_DIR"], "tests", "cases", "settlingBox")


def set_key(text, key, value, count=1):
    """Replace the value of the first 'key value;' entry (the key must be present)."""
    pattern = r"(^|[\s{])(" + re.escape(key) + r")(\s+)[^;{}]*;"
    new, n = re.subn(pattern, lambda m: m.group(1) + m.group(2) + m.group(3) + value + ";",
                     text, count=count, flags=re.M)
    if n == 0:
        raise KeyError(key)
    return new


def terminal_velocity(d, rho_p, rho_f, nu):
    """Single-particle terminal speed under Schiller-Naumann drag (bisection)."""
    V = math.pi / 6 * d**3
    weight = abs(rho_p - rho_f) * V * G
    def drag(v):
        Re = d * v / nu
        return 3 * math.pi * rho_f * nu * d * (1 + 0.15 * Re**0.687) * v
    lo, hi = 0.0, 100.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if drag(mid) < weight else (lo, mid)
    return 0.5 * (lo + hi)


class Scenario:
    def __init__(self, name, what, d=5e-4, rho_p=2000.0, rho_f=1000.0, nu=1e-6, n=100,
                 region=((0.002, 0.03, 0.002), (0.018, 0.058, 0.018)), void="divided",
                 alpha_min=0.3, dt_fluid=1e-3, end=0.02, dem_dt=1e-4, cells=(4, 12, 4),
                 box=(20, 60, 20), extra=None, expect_error=None, expect_log=None, outer=1):
        self.__dict__.update(locals())
        del self.__dict__["self"]
        self.dem_per_fluid = float("nan")   # measured: DEM steps per fluid step

    def response_time(self):
        """Stokes response time m/beta of one particle [s]."""
        return self.rho_p * self.d**2 / (18 * self.rho_f * self.nu)

    def setup(self, case):
        shutil.copytree(TEMPLATE, case)
        def edit(rel, fn):
            p = os.path.join(case, rel)
            with open(p) as f:
                text = f.read()
            with open(p, "w") as f:
                f.write(fn(text))
        lo, hi = self.region
        def cloud(t):
            t = set_key(t, "timeStep", f"{self.dem_dt:g}")
            t = set_key(t, "fluidDensity", f"{self.rho_f:g}")
            t = re.sub(r"S \{ diameter [^;]*; density [^;]*;",
                       f"S {{ diameter {self.d:g}; density {self.rho_p:g};", t)
            t = re.sub(r"region \{[^}]*\}",
                       "region { type box; min (%g %g %g); max (%g %g %g); }" % (*lo, *hi), t)
            t = re.sub(r"particles \{ S \d+; \}", f"particles {{ S {self.n}; }}", t)
            t = set_key(t, "mode", "twoWay")
            t = set_key(t, "voidFraction", self.void)
            t = set_key(t, "alphacMin", f"{self.alpha_min:g}")
            t = set_key(t, "rhoFluid", f"{self.rho_f:g}")
            for key, value in (self.extra or {}).items():
                # "coupling/key" goes into the coupling sub-dictionary
                scope, _, key = key.rpartition("/")
                try:
                    t = set_key(t, key, value)
                except KeyError:
                    anchor = "coupling\n{" if scope == "coupling" else "cloudName"
                    assert anchor in t, anchor
                    new = f"{anchor}\n    {key} {value};" if scope else f"{key} {value};\n{anchor}"
                    t = t.replace(anchor, new, 1)
            return t
        edit("constant/demCloudProperties", cloud)
        edit("constant/transportProperties", lambda t: set_key(t, "nu", f"{self.nu:g}"))
        edit("system/fvSolution", lambda t: set_key(t, "nOuterCorrectors", str(self.outer)))
        edit("system/controlDict", lambda t: set_key(set_key(set_key(
            t, "deltaT", f"{self.dt_fluid:g}"), "endTime", f"{self.end:g}"),
            "writeInterval", f"{self.end:g}"))
        edit("system/blockMeshDict", lambda t: re.sub(
            r"vertices \(.*?\);",
            "vertices ( (0 0 0) ({0} 0 0) ({0} {1} 0) (0 {1} 0) (0 0 {2}) ({0} 0 {2}) "
            "({0} {1} {2}) (0 {1} {2}) );".format(*self.box), re.sub(
                r"\(4 12 4\)", "(%d %d %d)" % self.cells, t), flags=re.S))

    def bounds(self):
        """Largest slip speed physics allows: starting from rest, no faster than the
        free fall with buoyancy, nor (up to 5 %) than the single-particle terminal speed."""
        g_eff = G * abs(1 - self.rho_f / self.rho_p)
        return 1.05 * min(terminal_velocity(self.d, self.rho_p, self.rho_f, self.nu),
                          g_eff * self.end) + 1e-12


def scenarios():
    s = [
        Scenario("reference", "0.5 mm, s.g. 2 in water (response time 14 ms)"),
        Scenario("stiffResponse", "viscous liquid (nu 1e-2): response time 2.8e-6 s, 360x "
                 "below the 1 ms fluid step (8 DEM steps)", nu=1e-2),
        Scenario("stiffResponseBelowDemStep", "nu 1: response time 2.8e-8 s, 36,000x below "
                 "the fluid step and 13x below the DEM step", nu=1.0),
        Scenario("denseStiffSuspension", "1,000 particles of 1 mm (7 % solids) in the viscous "
                 "liquid: response time 1.1e-5 s, 90x below the fluid step", d=1e-3, n=1000,
                 nu=1e-2),
        Scenario("densityRatio0.1", "light particles (100 kg/m3) rising in water", rho_p=100.0,
                 region=((0.002, 0.002, 0.002), (0.018, 0.03, 0.018))),
        Scenario("densityRatio1", "neutrally buoyant particles (1000 kg/m3)", rho_p=1000.0),
        Scenario("densityRatio1000", "gas-solid: 1000 kg/m3 particles in a gas of 1 kg/m3, "
                 "nu 1.5e-5", rho_p=1000.0, rho_f=1.0, nu=1.5e-5, end=0.05),
        Scenario("packedCells", "35 particles of 1 mm packed into one 5 mm cell, centre "
                 "kernel, alphacMin 0.9: the liquid fraction sits at its minimum",
                 d=1e-3, n=35, region=((0.005, 0.03, 0.005), (0.01, 0.035, 0.01)),
                 void="centre", alpha_min=0.9, end=0.05, expect_log="clipped"),
        Scenario("cellsSmallerThanParticles", "3 mm particles in 0.5 mm cells (6 cells per "
                 "diameter), gaussian kernel of radius 4.5 mm", d=3e-3, n=10, box=(10, 20, 10),
                 cells=(20, 40, 20), region=((0.001, 0.002, 0.001), (0.009, 0.018, 0.009)),
                 void="gaussian", alpha_min=0.05, extra={"coupling/kernelRadius": "0.0045"}),
        Scenario("refusedCellsSmallerThanParticles", "the same with the divided kernel",
                 d=3e-3, n=10, box=(10, 20, 10), cells=(20, 40, 20),
                 region=((0.001, 0.002, 0.001), (0.009, 0.018, 0.009)), alpha_min=0.05,
                 expect_error=r"needs cells larger than the particles"),
        Scenario("pimpleOuterCorrectors", "the stiff suspension in PIMPLE mode (3 outer "
                 "correctors; the exchange stays once per fluid step)", d=1e-3, n=1000,
                 nu=1e-2, outer=3),
        Scenario("largeCouplingRatio", "a 10 ms fluid step over DEM steps of 3.7e-7 s",
                 dt_fluid=1e-2, dem_dt=1e-5, end=0.1),
        Scenario("refusedFluidStepNotMultiple", "fluidStepMultiple yes with deltaT 1e-3 s "
                 "and timeStep 3e-5 s", dem_dt=3e-5, extra={"fluidStepMultiple": "yes"},
                 expect_error=r"must be a whole multiple"),
        Scenario("refusedDemStepOverLimit", "timeStep 1e-4 s, 270x the stable t_c/10 = "
                 "3.7e-7 s, autoSubStep no", extra={"autoSubStep": "no"},
                 expect_error=r"Keyword 'timeStep' = 0\.0001 is too large"),
        Scenario("refusedMissingFluidField", "coupling twoWay but no 0/U",
                 expect_error=r"cannot find file.*0/U|0/U.*cannot find"),
    ]
    return {x.name: x for x in s}


def run_app(case, app, log):
    with open(os.path.join(case, log), "w") as f:
        return subprocess.call([app], cwd=case, stdout=f, stderr=subprocess.STDOUT)


def run(sc, keep=False):
    """Run one scenario: (ok, verdict text, wall time)."""
    work = tempfile.mkdtemp(prefix="demStability-" + sc.name + "-")
    case = os.path.join(work, "case")
    try:
        sc.setup(case)
        if sc.name == "refusedMissingFluidField":
            os.remove(os.path.join(case, "0", "U"))
        for app in ("blockMesh", "demInsertParticles"):
            if run_app(case, app, "log." + app) != 0:
                return False, app + " failed: " + open(os.path.join(case, "log." + app)).read()[-800:], 0
        t0 = time.time()
        rc = run_app(case, "demPimpleFoam", "log.demPimpleFoam")
        wall = time.time() - t0
        log = open(os.path.join(case, "log.demPimpleFoam")).read()
        if sc.expect_error:
            flat = " ".join(log.split())
            if rc == 0:
                return False, "ran, but should have been refused", wall
            m = re.search(sc.expect_error, flat)
            if not m:
                return False, "failed without the expected message:\n" + log[-1500:], wall
            fatal = flat[flat.find("FOAM FATAL"):] if "FOAM FATAL" in flat else m.group(0)
            fatal = fatal.replace(case, "<case>")
            fatal = fatal[:fatal.find(" From function")] if " From function" in fatal else fatal[:300]
            return True, "refused: " + fatal, wall
        if rc != 0:
            return False, "demPimpleFoam failed:\n" + log[-2000:], wall
        tdir = os.path.join(case, "%g" % sc.end)
        vp = read_cloud_field(os.path.join(tdir, "lagrangian", "demCloud", "U")).reshape(-1, 3)
        ncells = sc.cells[0] * sc.cells[1] * sc.cells[2]
        U = read_internal_field(os.path.join(tdir, "U"), ncells)
        vmax, umax = np.abs(vp).max(), np.abs(U).max()
        speed = np.linalg.norm(vp, axis=1).max()
        bound = sc.bounds()
        problems = []
        if len(vp) != sc.n:
            problems.append(f"{len(vp)} particles, expected {sc.n}")
        if not (np.isfinite(vp).all() and np.isfinite(U).all()):
            problems.append("non-finite velocities")
        # the slip is at most the terminal speed; the liquid a cloud drags along adds to it
        if speed > bound + umax:
            problems.append(f"particle speed {speed:.3g} m/s above the physical bound "
                            f"{bound:.3g} + liquid {umax:.3g}")
        if umax > 1.05 * vmax + 1e-12:
            problems.append(f"liquid {umax:.3g} m/s faster than the particles {vmax:.3g} m/s")
        steps = re.findall(r"demCloud: time [^,]*, steps (\d+),", log)
        sc.dem_per_fluid = int(steps[-1]) / round(sc.end / sc.dt_fluid) if steps else float("nan")
        clipped = re.findall(r"clipped to alphacMin \S+ in (\d+) cells at (\d+) steps so far "
                             r"\(at most (\d+) at once\)", log)
        if sc.expect_log and sc.expect_log not in log:
            problems.append(f"no '{sc.expect_log}' warning in the log")
        text = (f"bounded: max particle speed {speed:.3g} m/s (slip bound {bound:.3g}), "
                f"max liquid speed {umax:.3g} m/s")
        if clipped and int(clipped[-1][1]) > 0:
            n, steps, most = clipped[-1]
            text += f"; clipped to alphacMin at {steps} steps (up to {most} cells)"
        if problems:
            return False, text + "; " + "; ".join(problems), wall
        return True, text, wall
    finally:
        if keep or os.environ.get("DEM_KEEP_TEST_CASES"):
            print("case kept in", case)
        else:
            shutil.rmtree(work, ignore_errors=True)


def main(argv):
    table = scenarios()
    if "--list" in argv:
        print("\n".join(table))
        return 0
    names = list(table) if "--all" in argv else [a for a in argv if not a.startswith("--")]
    md = argv[argv.index("--markdown") + 1] if "--markdown" in argv else None
    if md in names:
        names.remove(md)
    rows, nfail = [], 0
    for name in names:
        sc = table[name]
        ok, text, wall = run(sc, keep="--keep" in argv)
        nfail += 0 if ok else 1
        ratio = sc.response_time() / sc.dt_fluid
        print(f"{name}: {'PASS' if ok else 'FAIL'} ({wall:.1f} s): {text}")
        rows.append(f"| `{name}` | {sc.what} | {sc.rho_p / sc.rho_f:g} | {ratio:.2g} | "
                    f"{'—' if math.isnan(sc.dem_per_fluid) else f'{sc.dem_per_fluid:.0f}'} | {text} | {wall:.1f} | "
                    f"{'as expected' if ok else '**FAIL**'} |")
    if md:
        table = ("| scenario | what | rho_p/rho_f | m/beta / fluid step | DEM steps per fluid "
                 "step | outcome | wall time [s] | check |\n|---|---|---|---|---|---|---|---|\n"
                 + "\n".join(rows) + "\n")
        # into an existing page between its markers, else a page of its own
        begin, end = "<!-- couplingStability:begin -->\n", "<!-- couplingStability:end -->"
        text = open(md).read() if os.path.exists(md) else begin + end + "\n"
        i, j = text.find(begin), text.find(end)
        if i < 0 or j < i:
            raise SystemExit(md + ": no couplingStability markers")
        with open(md, "w") as f:
            f.write(text[:i + len(begin)] + table + text[j:])
    print(f"{len(names) - nfail} passed, {nfail} failed")
    return 1 if nfail else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
