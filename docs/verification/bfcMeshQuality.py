#!/usr/bin/python3
"""Algebraic (TFI) start against the elliptic result on the O-grid drum
(tutorials/meshes/drumOGrid): runs bfcMesh -algebraic and bfcMesh, draws the
cross-section z = 0 of both meshes and the per-block quality table, and
writes bfcMeshQuality.png and bfcMeshQuality.md next to this script.

Usage (from a shell with etc/bashrc sourced):
    python3 docs/verification/bfcMeshQuality.py [tutorialName] [--out DIR]
    (--out: the table and figure into DIR; the long test
     verification.bfcMeshQuality.published compares it with the committed one)
"""
import os, re, shutil, subprocess, sys, tempfile

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import verificationCommon as vc  # noqa: E402  (--out DIR: where the table goes)
project = os.environ.get('DEM_PROJECT_DIR', os.path.abspath(os.path.join(here, '..', '..')))
name = sys.argv[1] if len(sys.argv) > 1 else 'drumOGrid'
tutorial = os.path.join(project, 'tutorials', 'meshes', name)


def foam_list(path):
    txt = open(path).read()
    txt = txt[txt.index('FoamFile'):]
    txt = txt[txt.index('}') + 1:]
    m = re.search(r'\n(\d+)\s*\n\(', txt)
    return int(m.group(1)), txt[m.end():]


def read_points(case):
    n, body = foam_list(os.path.join(case, 'constant', 'polyMesh', 'points'))
    vals = re.findall(r'\(([^()]*)\)', body)[:n]
    return [tuple(map(float, v.split())) for v in vals]


def read_faces(case):
    n, body = foam_list(os.path.join(case, 'constant', 'polyMesh', 'faces'))
    vals = re.findall(r'\d+\(([^()]*)\)', body)[:n]
    return [list(map(int, v.split())) for v in vals]


def patch_range(case, patch):
    txt = open(os.path.join(case, 'constant', 'polyMesh', 'boundary')).read()
    m = re.search(patch + r'\s*\{[^}]*?nFaces\s+(\d+);[^}]*?startFace\s+(\d+);', txt)
    return int(m.group(2)), int(m.group(1))


def run(case, args):
    r = subprocess.run(['bfcMesh', '-noDecompose'] + args, cwd=case, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(r.stdout[-3000:] + r.stderr[-3000:])
    return r.stdout


work = tempfile.mkdtemp(prefix='bfcQuality.')
try:
    cases = {}
    for label, args in (('algebraic', ['-algebraic']), ('elliptic', [])):
        case = os.path.join(work, label)
        shutil.copytree(os.path.join(tutorial, 'system'), os.path.join(case, 'system'))
        # the tutorials write binary (commit 772306a); the points and faces are read as text
        cd = os.path.join(case, 'system', 'controlDict')
        text = re.sub(r'(?m)^writeFormat\s+\w+;', 'writeFormat     ascii;', open(cd).read())
        open(cd, 'w').write(text)
        log = run(case, args)
        pts, faces = read_points(case), read_faces(case)
        start, n = patch_range(case, 'front')
        cases[label] = [[pts[i][:2] for i in faces[f]] for f in range(start, start + n)]
        if label == 'elliptic':
            report = open(os.path.join(case, 'postProcessing', 'bfcMesh', 'quality.dat')).read()
            residuals = [tuple(map(float, l.split())) for l in
                         open(os.path.join(case, 'postProcessing', 'bfcMesh', 'residuals.dat'))
                         if not l.startswith('#')]
            conv = re.search(r'elliptic: (converged|stopped).*', log).group(0)
finally:
    shutil.rmtree(work, ignore_errors=True)

rows = [l.split() for l in report.splitlines() if l.strip() and not l.strip().startswith('#')]
with open(os.path.join(vc.outdir, 'bfcMeshQuality.md'), 'w') as f:
    f.write(f'# bfcMesh: algebraic start against elliptic result ({name})\n\n')
    f.write('Written by `docs/verification/bfcMeshQuality.py` from '
            '`postProcessing/bfcMesh/quality.dat`. minJac: smallest scaled corner Jacobian '
            '(1 = cube); maxNonOrth: largest face non-orthogonality [deg] (as checkMesh); '
            'maxSkew: largest face skewness (as checkMesh); maxAspect: largest cell aspect '
            'ratio; maxWallNO: largest angle [deg] between a wall face normal and the line '
            'from its cell centre to the face centre.\n\n')
    f.write(f'Elliptic iteration: {conv}\n\n')
    f.write('| block | minJac alg | minJac ell | maxNonOrth alg | maxNonOrth ell | maxSkew alg | '
            'maxSkew ell | maxAspect alg | maxAspect ell | maxWallNO alg | maxWallNO ell |\n')
    f.write('|---|---|---|---|---|---|---|---|---|---|---|\n')
    for r in rows:
        a, e = r[1:6], r[7:12]
        f.write(f'| {r[0]} | ' + ' | '.join(f'{x} | {y}' for x, y in zip(a, e)) + ' |\n')

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
from matplotlib.collections import PolyCollection

fig = plt.figure(figsize=(13, 4.6))
for i, label in enumerate(('algebraic', 'elliptic')):
    ax = fig.add_subplot(1, 3, i + 1)
    ax.add_collection(PolyCollection([[(x * 1e3, y * 1e3) for x, y in f] for f in cases[label]],
                                     facecolors='none', edgecolors='k', linewidths=0.4))
    ax.set_xlim(-26, 26); ax.set_ylim(-26, 26); ax.set_aspect('equal')
    all_row = [r for r in rows if r[0] == 'all'][0]
    q = all_row[1:6] if label == 'algebraic' else all_row[7:12]
    ax.set_title(f'{label}: max non-orth {float(q[1]):.1f} deg,\nwall {float(q[4]):.2f} deg, '
                 f'min Jacobian {float(q[0]):.2f}', fontsize=9)
    ax.set_xlabel('x [mm]'); ax.set_ylabel('y [mm]')
ax = fig.add_subplot(1, 3, 3)
ax.semilogy([r[0] for r in residuals], [r[1] for r in residuals])
ax.set_xlabel('iteration'); ax.set_ylabel('residual (RMS correction / cell size)')
ax.set_title('Eq. (1) residual, largest block', fontsize=9)
ax.grid(True, which='both', alpha=0.3)
fig.suptitle(f'bfcMesh {name}: cross-section z = 0')
fig.tight_layout()
fig.savefig(os.path.join(vc.outdir, 'bfcMeshQuality.png'), dpi=110)
print(open(os.path.join(vc.outdir, 'bfcMeshQuality.md')).read())
