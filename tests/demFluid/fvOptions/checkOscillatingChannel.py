#!/usr/bin/python3
"""Compare the reversal times of demOscillatingPressureGradient with the exact solution.

Channel of height H between walls, kinematic viscosity nu, at rest at t = 0, driven by a
uniform gradient G(t) = s_k G for t_k <= t < t_k+1. The centre velocity of the start-up
flow at height y under a unit gradient switched on at t = 0 is
    f(t) = y (H - y)/(2 nu) - sum_{n odd} 4 H^2/(nu n^3 pi^3) sin(n pi y/H) exp(-n^2 pi^2 nu t/H^2)
and by linearity u(y, t) = G [f(t) + sum_k (s_k - s_{k-1}) f(t - t_k)]. The probe is the
cell centre y = 0.525 (20 cells across H = 1).
The source reverses s when s u_c >= U_s, tested at the start of each time step.
"""
import sys
import numpy as np

case = sys.argv[1]
H, nu, G, Us = 1.0, 0.1, 1.0, 0.8
dt, t_end = 0.0025, 6.0


y = 0.525


def f(t):
    t = np.maximum(t, 0.0)
    n = np.arange(1, 200, 2)
    terms = (4 * H**2 / (nu * n**3 * np.pi**3) * np.sin(n * np.pi * y / H)
             * np.exp(-np.outer(t, n**2) * np.pi**2 * nu / H**2))
    return (y * (H - y) / (2 * nu) - terms.sum(axis=1)) * (t > 0)


# exact reversal times (continuous time)
switches, signs = [], [1.0]
t = np.linspace(0, t_end, 600001)
u = G * f(t)
while True:
    s = signs[-1]
    hit = np.nonzero(s * u >= Us)[0]
    hit = hit[t[hit] > (switches[-1] if switches else 0)]
    if len(hit) == 0:
        break
    tk = t[hit[0]]
    switches.append(tk)
    signs.append(-s)
    u = u + G * (-2 * s) * f(t - tk)

import glob
files = glob.glob(f"{case}/postProcessing/drive/*/switching.dat")
if not files:
    print("FAIL: no postProcessing/drive/*/switching.dat written")
    sys.exit(1)
data = np.loadtxt(files[0], ndmin=2)
print(f"exact reversal times : {np.round(switches, 4)}")
print(f"logged reversal times: {data[:, 0]}")
ok = len(data) == len(switches) and len(switches) >= 3
if ok:
    # a reversal is detected at the first step after the crossing (<= dt late);
    # the 20-cell profile adds a small spatial error
    err = np.abs(data[:, 0] - np.array(switches))
    print(f"max |t_logged - t_exact| = {err.max():.4f} s (tolerance 0.02 s; first order in dt)")
    ok = err.max() < 0.02 and np.all(np.abs(np.abs(data[:, 1]) - Us) < 0.01)
    ok = ok and np.all(data[:, 2] == np.array(signs[1:]))
else:
    print(f"FAIL: {len(data)} reversals logged, {len(switches)} exact")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
