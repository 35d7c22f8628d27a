#!/usr/bin/python3
"""Volume convergence of the bfcMesh cylinder (drumOGrid tutorial, D = 50 mm,
L = 90 mm): refines the O-grid, runs bfcMesh (algebraic start and elliptic
result), and writes the relative volume error against pi D^2 L / 4, the
observed order and the run time as a table (bfcMeshVolume.md) and a figure
(bfcMeshVolume.png) next to this script.

Usage (from a shell with etc/bashrc sourced):
    python3 docs/verification/bfcMeshVolume.py [n1 n2 ...]
    (default n = 6 12 24 48 cells per side of the central square; the
     radial count is 2n/3 and the axial count 4, as the volume of the
     extruded section does not depend on it)
    --out DIR: the table and figure into DIR (the long test
    verification.bfcMeshVolume.published compares it with the committed one)
"""
import math, os, re, shutil, subprocess, sys, tempfile, time

try:
    import matplotlib  # noqa: F401
except ImportError:
    # Debian's python3-matplotlib lives with /usr/bin/python3 (not a pyenv one)
    if os.path.exists('/usr/bin/python3') and os.path.realpath(sys.executable) != '/usr/bin/python3.11' \
            and not os.environ.get('BFC_REEXEC'):
        os.environ['BFC_REEXEC'] = '1'
        os.execv('/usr/bin/python3', ['/usr/bin/python3'] + sys.argv)

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import verificationCommon as vc  # noqa: E402  (--out DIR: where the table goes)
project = os.environ.get('DEM_PROJECT_DIR', os.path.abspath(os.path.join(here, '..', '..')))
tutorial = os.path.join(project, 'tutorials', 'meshes', 'drumOGrid')
exact = math.pi * 0.05**2 * 0.09 / 4

ns = [int(a) for a in sys.argv[1:]] or [6, 12, 24, 48]
rows = []
work = tempfile.mkdtemp(prefix='bfcVolume.')
try:
    for n in ns:
        nr, nz = max(2, (2 * n) // 3), 4
        case = os.path.join(work, f'n{n}')
        shutil.copytree(os.path.join(tutorial, 'system'), os.path.join(case, 'system'))
        d = open(os.path.join(case, 'system', 'bfcMeshDict')).read()
        d = re.sub(r'\nn +\d+;', f'\nn {n};', d, count=1)
        d = re.sub(r'\nnr +\d+;', f'\nnr {nr};', d, count=1)
        d = re.sub(r'\nnz +\d+;', f'\nnz {nz};', d, count=1)
        d = d.replace('maxIter          2000;', 'maxIter          20000;')
        open(os.path.join(case, 'system', 'bfcMeshDict'), 'w').write(d)
        t0 = time.time()
        log = subprocess.run(['bfcMesh', '-noDecompose'], cwd=case, capture_output=True, text=True)
        wall = time.time() - t0
        if log.returncode != 0:
            sys.exit(f'bfcMesh failed for n = {n}:\n{log.stdout[-2000:]}{log.stderr[-2000:]}')
        q = open(os.path.join(case, 'postProcessing', 'bfcMesh', 'quality.dat')).read()
        m = re.search(r'algebraic ([0-9.eE+-]+)\s+elliptic ([0-9.eE+-]+)', q)
        va, ve = float(m.group(1)), float(m.group(2))
        it = re.search(r'after (\d+) iterations', log.stdout)
        cells = (n * n + 4 * n * nr) * nz
        rows.append(dict(n=n, nr=nr, cells=cells, h=50.0 / (2 * n + 2 * nr),
                         ea=abs(va - exact) / exact, ee=abs(ve - exact) / exact,
                         iters=int(it.group(1)) if it else 0, time=wall))
        print(f'n = {n:3d}: {cells:6d} cells, error alg {rows[-1]["ea"]:.3e}, '
              f'elliptic {rows[-1]["ee"]:.3e}, {rows[-1]["iters"]} iterations, {wall:.2f} s')
finally:
    shutil.rmtree(work, ignore_errors=True)

def order(key, i):
    if i == 0:
        return ''
    return f'{math.log(rows[i-1][key] / rows[i][key]) / math.log(rows[i]["n"] / rows[i-1]["n"]):.2f}'

with open(os.path.join(vc.outdir, 'bfcMeshVolume.md'), 'w') as f:
    f.write('# bfcMesh: volume of the cylinder against pi D^2 L / 4\n\n')
    f.write('drumOGrid (D = 50 mm, L = 90 mm), n cells per side of the central square, '
            f'2n/3 radial, 4 axial; exact volume {exact:.9e} m^3. '
            'Written by `docs/verification/bfcMeshVolume.py`.\n\n')
    f.write('| n | cells | rel. error algebraic | order | rel. error elliptic | order | elliptic iterations | run time [s] |\n')
    f.write('|---|---|---|---|---|---|---|---|\n')
    for i, r in enumerate(rows):
        f.write(f'| {r["n"]} | {r["cells"]} | {r["ea"]:.3e} | {order("ea", i)} | {r["ee"]:.3e} | '
                f'{order("ee", i)} | {r["iters"]} | {r["time"]:.2f} |\n')

try:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4))
    ns_ = [r['n'] for r in rows]
    a1.loglog(ns_, [r['ea'] for r in rows], 'o-', label='algebraic (TFI)')
    a1.loglog(ns_, [r['ee'] for r in rows], 's-', label='elliptic')
    a1.loglog(ns_, [rows[0]['ee'] * (ns_[0] / x)**2 for x in ns_], 'k--', label='slope -2')
    a1.set_xlabel('n (cells per side of the central block)')
    a1.set_ylabel('|V - pi D^2 L/4| / (pi D^2 L/4)')
    a1.set_title('Volume error')
    a1.legend(); a1.grid(True, which='both', alpha=0.3)
    a2.loglog([r['cells'] for r in rows], [r['time'] for r in rows], 'o-')
    a2.set_xlabel('cells'); a2.set_ylabel('bfcMesh run time [s]')
    a2.set_title('Run time (TFI + elliptic + write)')
    a2.grid(True, which='both', alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(vc.outdir, 'bfcMeshVolume.png'), dpi=110)
except ImportError:
    print('matplotlib missing: no figure')
