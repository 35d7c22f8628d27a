#!/usr/bin/python3
"""Assert that a plane-channel run matches Poiseuille flow.

Usage: checkPlaneChannel.py <case> <time> [--compare <otherCase>] [--tol-rel T]

Checks, against u(y) = 6 Ubar (y/H)(1 - y/H) with Ubar = 1, H = 1, nu = 0.1:
- the velocity at every cell centre (relative to the peak 1.5 m/s): max error < tol
- the driving pressure gradient found by meanVelocityForce. The momentum balance of the
  fraction-weighted equations with a uniform liquid fraction alphac,
      alphac nu u'' = -G   (the pressure gradient G is not weighted),
  gives G = 12 alphac nu Ubar / H^2: 1.2 for the pure liquid, 0.6 for alphac = 0.5.
With --compare, the two cases' velocity fields must agree to 1e-8 (serial vs parallel).
"""
import argparse
import re
import sys
import os

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import numpy as np
from foamFieldIO import read_internal_field

ap = argparse.ArgumentParser()
ap.add_argument("case")
ap.add_argument("time")
ap.add_argument("--compare")
ap.add_argument("--log", default="log.demPimpleFoam")
ap.add_argument("--tol-rel", type=float, default=0.01)
ap.add_argument("--alphac", type=float, default=1.0)
a = ap.parse_args()

C = read_internal_field(f"{a.case}/{a.time}/C")
U = read_internal_field(f"{a.case}/{a.time}/U", len(C))
y = C[:, 1]
u_exact = 6.0 * y * (1.0 - y)
err_u = np.max(np.abs(U[:, 0] - u_exact)) / 1.5
print(f"max |u - u_exact| / u_max = {err_u:.3e} (tolerance {a.tol_rel})")

grads = re.findall(r"pressure gradient = ([-+0-9.eE]+)", open(f"{a.case}/{a.log}").read())
if not grads:
    print("FAIL: no 'pressure gradient' line in the log")
    sys.exit(1)
dpdx = float(grads[-1])
G = 12 * a.alphac * 0.1
err_p = abs(dpdx - G) / G
print(f"driving pressure gradient {dpdx:.6f}, exact {G:.6f} (alphac {a.alphac}), "
      f"relative error {err_p:.3e}")

ok = err_u < a.tol_rel and err_p < a.tol_rel and abs(np.mean(U[:, 1])) < 1e-8
if a.compare:
    U2 = read_internal_field(f"{a.compare}/{a.time}/U", len(C))
    diff = np.max(np.abs(U - U2))
    print(f"max |U - U_compare| = {diff:.3e} (tolerance 1e-8)")
    ok = ok and diff < 1e-8
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
