#!/usr/bin/python3
"""Pressure drop of a fixed packed bed against the Ergun relation.

A bed of 1600 glass spheres (d = 2 mm, 2500 kg/m3) settles (DEM only) on the
floor of a 20 x 20 x 80 mm box, periodic in x and y (docs/verification/cases/
ergunBed). Then water (nu = 1e-6 m2/s) flows DOWN through it, two-way
coupled: it enters at the top and leaves through the floor, which is both the
bed's DEM wall (an exact plane) and the liquid's outlet (p = 0), so the drag
presses the bed onto the floor and the bed stays fixed. Once steady, the
slope of the layer-averaged pressure inside the bed is compared with

    Ergun:  dp/dz = 150 mu (1-e)^2 U/(e^3 d^2) + 1.75 rho (1-e) U^2/(e^3 d)

(U superficial, e the bed's porosity measured from the particle positions in
the same layers), and with what demPimpleFoam's equations give for the drag
law: the liquid keeps the whole -grad p and loses the drag beta (u - v) and
the reaction of the pressure-gradient force -V_p grad p it gives the
particles (pressureGradientForce yes, model A), so in steady flow through a
fixed bed (1 - c) grad p = n beta u, i.e. dp/dz = n beta(e, u) u / e with
u = U/e the interstitial velocity and n = (1-e)/V_p (for Gidaspow: Ergun).

Usage (from a shell with etc/bashrc sourced):
    python3 docs/verification/ergunBed.py                (Gidaspow and DiFelice, 5 velocities)
    python3 docs/verification/ergunBed.py --test         (CTest: one Gidaspow point, no table)
Writes docs/verification/ergunBed.md and .png (--out DIR: into DIR instead; the long test
verification.ergunBed.published compares that table with the committed one).
"""
import math, os, re, shutil, sys, tempfile
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import verificationCommon as vc
from demLogTable import read_progress  # tests/tools, on the path through verificationCommon
import numpy as np

rho, nu, d, rhoP = 1000.0, 1e-6, 2e-3, 2500.0
mu = rho * nu
Vp = math.pi / 6 * d**3
tSettle, tFlow = 1.0, 0.1
template = os.path.join(vc.here, 'cases', 'ergunBed')

args = sys.argv[1:]
test = '--test' in args
velocities = [0.01] if test else [0.002, 0.005, 0.01, 0.02, 0.04]
drags = ['Gidaspow'] if test else ['Gidaspow', 'DiFelice']
# a subset, for a look at one point (writes no table): --only <drag> <U>
if '--only' in args:
    i = args.index('--only')
    drags, velocities = [args[i + 1]], [float(args[i + 2])]


def ergun(e, U):
    return 150 * mu * (1 - e)**2 * U / (e**3 * d**2) + 1.75 * rho * (1 - e) * U**2 / (e**3 * d)


def model_gradient(drag, e, U):
    """dp/dz [Pa/m] of our equations for a fixed uniform bed: n beta u / e."""
    u = U / e
    if drag == 'Gidaspow':
        # K = 150 (1-e)^2 mu/(e d^2) + 1.75 (1-e) rho u/d (e <= 0.8), n beta = K
        K = 150 * (1 - e)**2 * mu / (e * d**2) + 1.75 * (1 - e) * rho * u / d
        return K * u / e
    Re = e * d * u / nu
    Cd = (0.63 + 4.8 / math.sqrt(Re))**2
    chi = 3.7 - 0.65 * math.exp(-0.5 * (1.5 - math.log10(Re))**2)
    beta = 0.5 * rho * Cd * math.pi * d * d / 4 * e**(2 - chi) * u
    return (1 - e) / Vp * beta * u / e


def set_coupling(props, key, value):
    text = open(props).read()
    text = re.sub(r'(?m)^(    ' + key + r'\s+)\S+;', r'\g<1>' + value + ';', text, count=1)
    open(props, 'w').write(text)


def cloud_positions(case, tname):
    """Particle centres (the plain IOField demCloud writes next to the
    barycentric 'positions')."""
    for name in ['x', 'position', 'centres']:
        p = os.path.join(case, tname, 'lagrangian', 'demCloud', name)
        if os.path.exists(p):
            return vc.read_cloud_field(p).reshape(-1, 3)
    sys.exit(f'no particle centre field in {case}/{tname}/lagrangian/demCloud: '
             f'{os.listdir(os.path.join(case, tname, "lagrangian", "demCloud"))}')


def slab_porosity(z, r, z0, z1):
    """1 - (volume of the spheres inside z0 < z < z1)/(slab volume), exact caps."""
    def below(zc, h):   # volume of a sphere of centre zc below the plane z = h
        s = np.clip(h - (zc - r), 0, 2 * r)
        return math.pi * s**2 * (3 * r - s) / 3
    vs = below(z, z1) - below(z, z0)
    return 1 - np.sum(vs) / (0.02 * 0.02 * (z1 - z0))


work = tempfile.mkdtemp(prefix='demVerif-ergun.')
rows = []
try:
    bed = os.path.join(work, 'bed')
    shutil.copytree(template, bed)
    if test:
        # the CTest's cheaper bed: a shorter settling
        tSettle = 0.6
        vc.set_entry(os.path.join(bed, 'system', 'controlDict'), 'endTime', f'{tSettle:g}')
        vc.set_entry(os.path.join(bed, 'system', 'controlDict'), 'writeInterval', f'{tSettle:g}')
    vc.run(bed, 'blockMesh')
    vc.run(bed, 'demInsertParticles')
    tBed = vc.run(bed, 'demPimpleFoam', log='log.settle')
    settleName = vc.times(bed)[-1][1]
    X0 = cloud_positions(bed, settleName)
    V0 = vc.read_cloud_field(os.path.join(bed, settleName, 'lagrangian', 'demCloud', 'U')).reshape(-1, 3)
    vmax0 = float(np.max(np.linalg.norm(V0, axis=1)))
    top = float(np.max(X0[:, 2])) + d / 2
    z0, z1 = 2 * d, top - 2.5 * d
    print(f'bed settled in {tBed:.1f} s: top {1e3*top:.2f} mm, max particle speed {vmax0:.2e} m/s', flush=True)
    # does the settled bed stay at rest with a larger DEM step? (DEM only, 0.2 s more)
    restTest = []
    if not test and '--only' not in args:
        for dtD, e in [(2e-5, 0.3), (2e-5, 0.9), (5e-6, 0.3)]:
            case = os.path.join(work, f'rest-{dtD:g}-{e:g}')
            shutil.copytree(bed, case)
            props = os.path.join(case, 'constant', 'demCloudProperties')
            vc.set_entry(props, 'timeStep', f'{dtD:g}')
            text = open(props).read().replace('e 0.3;', f'e {e:g};')
            open(props, 'w').write(text)
            vc.set_entry(os.path.join(case, 'system', 'controlDict'), 'endTime', f'{tSettle + 0.2:g}')
            vc.set_entry(os.path.join(case, 'system', 'controlDict'), 'writeInterval', '0.1')
            vc.run(case, 'demPimpleFoam')
            ke = [float(r['kinetic [J]']) for r in read_progress(open(os.path.join(case, 'log.demPimpleFoam')).read())[0]]
            restTest.append((dtD, e, ke[0], ke[-1]))
            print(f'bed at rest? DEM step {dtD:g} s, e = {e:g}: kinetic energy after 0.1 s {ke[0]:.2e} J, after 0.2 s {ke[-1]:.2e} J', flush=True)
    for drag in drags:
        for U in velocities:
            case = os.path.join(work, f'{drag}-{U:g}')
            shutil.copytree(bed, case)
            for t, name in vc.times(case):
                if 0 < t < tSettle - 1e-9:
                    shutil.rmtree(os.path.join(case, name))
            for f in ['U', 'p', 'alphac']:
                shutil.copy(os.path.join(case, '0', f), os.path.join(case, settleName, f))
            text = open(os.path.join(case, settleName, 'U')).read()
            text = text.replace('value uniform (0 0 -0.01);', f'value uniform (0 0 {-U:g});')
            open(os.path.join(case, settleName, 'U'), 'w').write(text)
            props = os.path.join(case, 'constant', 'demCloudProperties')
            set_coupling(props, 'mode', 'twoWay')
            set_coupling(props, 'drag', drag)
            cd = os.path.join(case, 'system', 'controlDict')
            vc.set_entry(cd, 'endTime', f'{tSettle + tFlow:g}')
            # four write intervals: the last two are compared (the first holds
            # the start of the flow)
            vc.set_entry(cd, 'writeInterval', f'{tFlow / 4:g}')
            wall = vc.run(case, 'demPimpleFoam')
            (ta, na), (tb, nb) = vc.times(case)[-2:]
            C, Vc = vc.cell_geometry(case, nb)
            X = cloud_positions(case, nb)
            r = d / 2
            # porosity between the first and the last cell centre of the fit
            zsAll = np.unique(np.round(C[:, 2], 9))
            zin = zsAll[(zsAll > z0) & (zsAll < z1)]
            eps = slab_porosity(X[:, 2], r, zin.min(), zin.max())
            # the gradient of the time-averaged p over each of the last two write
            # intervals (fieldAverage), and how far the instantaneous p at the end
            # strays from a straight line through the bed
            grads = []
            for name, field in ((na, 'pMean'), (nb, 'pMean'), (nb, 'p')):
                p = vc.read_internal_field(os.path.join(case, name, field), len(Vc))[:, 0] * rho
                zs = np.unique(np.round(C[:, 2], 9))
                pm = np.array([p[np.abs(C[:, 2] - z) < 1e-9].mean() for z in zs])
                inside = (zs > z0) & (zs < z1)
                fit = np.polyfit(zs[inside], pm[inside], 1)
                grads.append(fit[0])
                if field == 'p':
                    pNoise = float(np.max(np.abs(pm[inside] - np.polyval(fit, zs[inside]))))
            g = grads[1]
            gInst = grads[2]
            ge = ergun(eps, U)
            # our equations with the liquid fraction the drag sees (the cells'
            # alphac of the layers, trapezoid weights between the fit's centres)
            ac = vc.read_internal_field(os.path.join(case, nb, 'alphac'), len(Vc))[:, 0]
            al = np.array([ac[np.abs(C[:, 2] - z) < 1e-9].mean() for z in zin])
            gl = np.array([model_gradient(drag, a, U) for a in al])
            gm = float(np.sum(0.5 * (gl[1:] + gl[:-1]) * np.diff(zin)) / (zin[-1] - zin[0]))
            gmEps = model_gradient(drag, eps, U)
            # displacement, nearest periodic image in x and y
            dX = X - X0
            dX[:, :2] -= 0.02 * np.round(dX[:, :2] / 0.02)
            disp = float(np.max(np.linalg.norm(dX, axis=1)))
            alphac = vc.read_internal_field(os.path.join(case, nb, 'alphac'))[:, 0] \
                if os.path.exists(os.path.join(case, nb, 'alphac')) else None
            row = dict(drag=drag, U=U, eps=eps, Re=rho * U * d / (mu * (1 - eps)), grad=g,
                       ergun=ge, model=gm, eErgun=(g - ge) / ge, eModel=(g - gm) / gm,
                       steady=abs(grads[1] - grads[0]) / abs(grads[1]), disp=disp, wall=wall,
                       gInst=gInst, pNoise=pNoise, gmEps=gmEps, alphaMean=float(al.mean()),
                       zs=zs, pm=pm, z0=z0, z1=z1)
            rows.append(row)
            print(f'{drag:9s} U = {U:.3f} m/s: porosity {eps:.4f}, dp/dz {g:.2f} Pa/m, Ergun {ge:.2f} '
                  f'({100*row["eErgun"]:+.1f} %), our equations n beta u/e {gm:.2f} ({100*row["eModel"]:+.1f} %), '
                  f'change over the last {tFlow/4:g} s {row["steady"]:.1e}, instantaneous dp/dz {gInst:.2f} '
                  f'(off the line by up to {pNoise:.2f} Pa), max displacement '
                  f'{1e6*disp:.1f} um, wall {wall:.1f} s', flush=True)
finally:
    if not os.environ.get('DEM_KEEP_TEST_CASES'):
        shutil.rmtree(work, ignore_errors=True)

if '--only' in args:
    sys.exit(0)
if test:
    r = rows[0]
    checks = [(f'Gidaspow: dp/dz within 6 % of Ergun ({100*r["eErgun"]:+.2f} %; e x Ergun, -60 %, '
               'before the consistent exchange)', abs(r['eErgun']) < 0.06),
              (f'Gidaspow: dp/dz within 6 % of our equations\' n beta u/e with the cells\' alphac '
               f'({100*r["eModel"]:+.2f} %)', abs(r['eModel']) < 0.06),
              (f'steady: change of dp/dz over the last {tFlow/4:g} s below 5e-3 ({r["steady"]:.1e})',
               r['steady'] < 5e-3),
              (f'fixed bed: largest particle displacement below d/10 ({1e6*r["disp"]:.1f} um)',
               r['disp'] < d / 10),
              (f'porosity of a random packing, in (0.36, 0.46): {r["eps"]:.4f}', 0.36 < r['eps'] < 0.46)]
    vc.finish(checks)

with open(os.path.join(vc.outdir, 'ergunBed.md'), 'w') as f:
    f.write('# Fixed packed bed: pressure drop against Ergun\n\n')
    f.write('Reproduce: `python3 docs/verification/ergunBed.py` (from a shell with `etc/bashrc` sourced; '
            'the CTest `verification.ergunBed` runs the Gidaspow point at U = 10 mm/s).\n\n')
    f.write('1600 glass spheres (d = 2 mm, 2500 kg/m³) settle for 1 s (DEM only) on the floor of a '
            '20 x 20 x 80 mm box, periodic in x and y (`docs/verification/cases/ergunBed`; cells '
            '20 x 20 x 5 mm, one across the periodic section, so about 290 particles per layer and a smooth '
            'liquid fraction; void fraction `divided`); the floor is both the DEM wall (an exact plane, '
            '`geometry plane` of a wall patch) and the liquid\'s outlet (p = 0). Water (nu = 1e-6 m²/s) '
            'then flows down through the bed for 0.1 s, two-way coupled; the drag presses the bed onto '
            f'the floor. Bed top {1e3*top:.1f} mm; the pressure slope is fitted to the layer-averaged p '
            f'at the cell centres between z = {1e3*z0:.1f} and {1e3*z1:.1f} mm (2 d above the floor, 2.5 d '
            'below the top), and the porosity e is measured from the particle positions between the first '
            'and the last of those centres (exact sphere caps). With cells of 5 x 5 x 2.5 mm (a few '
            'particle diameters; tried first) the liquid fraction varied from cell to cell between 0.3 '
            'and 0.6, the flow channelled through single loose cells and the pressure gradient missed the '
            'bed average by up to a factor 4 at some velocities.\n\n')
    f.write('Exact: Ergun, dp/dz = 150 mu (1−e)² U/(e³ d²) + 1.75 rho (1−e) U²/(e³ d), U superficial. '
            'Our equations: the liquid keeps the whole −grad p (Eq. 3 of the reference times Phi) and loses '
            'what the particles receive, the drag beta (u − v) and the pressure-gradient force −V_p grad p '
            '(`pressureGradientForce yes`, model A of `demFluidCoupling.H`); for a fixed bed '
            '(1 − c) grad p = n beta u, i.e. dp/dz = n beta(e, u) u/e with u = U/e and n = (1−e)/V_p. For '
            'Gidaspow (Ergun\'s K for e ≤ 0.8) that is Ergun\'s formula itself; for Di Felice it is the Di '
            'Felice law.\n\n')
    f.write('"Our equations" uses the liquid fraction the drag sees, the cells\' alphac of the fitted layers '
            '(trapezoid rule between their centres); the geometric porosity e (sphere caps) enters Ergun. '
            'The pressure is the time average over the last 25 ms (`fieldAverage`); the instantaneous '
            'gradient at the end is listed too.\n\n')
    f.write('| drag | U [mm/s] | Re_p = rho U d/(mu (1−e)) | porosity e | mean alphac of the layers | '
            'dp/dz computed [Pa/m] | Ergun [Pa/m] | '
            'error vs Ergun | our equations n beta u/e [Pa/m] | error vs n beta u/e | steady (change of the mean over 25 ms) | '
            'max particle displacement [µm] | instantaneous dp/dz at the end [Pa/m] | its layers off the line [Pa] | '
            'wall time [s] |\n')
    f.write('|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n')
    for r in rows:
        f.write(f'| {r["drag"]} | {1e3*r["U"]:g} | {r["Re"]:.2f} | {r["eps"]:.4f} | {r["alphaMean"]:.4f} | '
                f'{r["grad"]:.2f} | '
                f'{r["ergun"]:.2f} | {100*r["eErgun"]:+.1f} % | {r["model"]:.2f} | {100*r["eModel"]:+.2f} % | '
                f'{r["steady"]:.1e} | {1e6*r["disp"]:.1f} | {r["gInst"]:.2f} | {r["pNoise"]:.2f} | {r["wall"]:.1f} |\n')
    f.write(f'\nBed settling (DEM only, 1 s): {tBed:.1f} s wall time, largest particle speed at its end '
            f'{vmax0:.1e} m/s.\n\n')
    g = [r for r in rows if r['drag'] == 'Gidaspow']
    df = [r for r in rows if r['drag'] == 'DiFelice']
    if g and df:
        good = [r for r in rows if abs(r['eModel']) < 0.06]
        bad = [r for r in rows if abs(r['eModel']) >= 0.06]
        gg = [r for r in good if r['drag'] == 'Gidaspow']
        f.write(f'**Verdict.** {len(good)} of {len(rows)} points give what our equations give for the bed, '
                'n beta u/e, within '
                + (f'{100*max(abs(r["eModel"]) for r in good):.1f} %' if good else '–')
                + ', systematically low by a few per cent (not traced: the liquid fraction the particles see '
                'is a weighted mean over cells, the cell-centred velocity is not exactly U/alphac, the '
                'bed creeps by µm as the flow presses it): the momentum the particles receive is what the '
                'liquid loses. With Gidaspow that is Ergun: '
                + (f'{100*min(r["eErgun"] for r in gg):+.1f} to {100*max(r["eErgun"] for r in gg):+.1f} %'
                   if gg else '–')
                + '. Di Felice differs from Ergun by what its correlation differs (the table). Before commit '
                '601c8dc the liquid did not lose the pressure-gradient force, its −grad p was not weighted, '
                'and Gidaspow gave e x Ergun (−60 %); the scripts of this page showed it.\n\n')
        if bad:
            f.write('**Beyond 6 %:** ' + '; '.join(
                f'{r["drag"]} at U = {1e3*r["U"]:g} mm/s ({100*r["eModel"]:+.1f} % against n beta u/e)'
                for r in bad) + '. '
                + ('For Gidaspow the deficit grows steadily with the velocity, i.e. with the share of the '
                   'inertial (1.75) term; not traced yet. '
                   if all(a['eModel'] > b['eModel'] for a, b in zip(g, g[1:])) else '')
                + 'Reproduce one point, keeping its case: '
                '`DEM_KEEP_TEST_CASES=1 python3 docs/verification/ergunBed.py --only <drag> <U>`.\n\n')
        f.write(                '**DEM step.** The bed is settled with the DEM step 5e-6 s (tc/45 of the linear spring, '
                'kn = 1e3 N/m). An earlier build (kernel of 02:20 UTC) kept a settled bed jittering at '
                '2e-5 s (tc/11, e = 0.3: kinetic energy constant at 3.5e-7 J, mean speed ~1 mm/s, over 0.7 s; '
                'decaying with e = 0.9 or with 5e-6 s). The same check with the current build, the settled bed '
                'run on for 0.2 s (DEM only):\n\n'
                '| DEM step [s] | e | kinetic energy after 0.1 s [J] | after 0.2 s [J] |\n|---|---|---|---|\n'
                + ''.join(f'| {a:g} | {b:g} | {c0:.2e} | {c1:.2e} |\n' for a, b, c0, c1 in restTest))

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
fig, ax = plt.subplots(1, 3, figsize=(15, 4.3))
Us = np.array(velocities)
eps_mean = np.mean([r['eps'] for r in rows])
ax[0].loglog(Us * 1e3, [ergun(eps_mean, U) for U in Us], 'k-', label=f'Ergun (e = {eps_mean:.3f})')
for drag, c, m in zip(drags, ['C0', 'C1'], ['o', 's']):
    s = [r for r in rows if r['drag'] == drag]
    ax[0].loglog([1e3 * r['U'] for r in s], [r['grad'] for r in s], m, color=c, label=f'demPimpleFoam, {drag}')
    ax[0].loglog([1e3 * r['U'] for r in s], [r['model'] for r in s], '--', color=c, label=f'n beta u/e, {drag}')
    ax[1].semilogx([1e3 * r['U'] for r in s], [100 * r['eErgun'] for r in s], m + '-', color=c,
                   label=f'{drag} vs Ergun')
    ax[1].semilogx([1e3 * r['U'] for r in s], [100 * r['eModel'] for r in s], m + ':', color=c,
                   label=f'{drag} vs n beta u/e')
    ax[2].semilogy([r['wall'] for r in s], [abs(r['eModel']) for r in s], m, color=c, label=f'{drag} vs n beta u/e')
ax[0].set_xlabel('superficial velocity U [mm/s]'); ax[0].set_ylabel('dp/dz [Pa/m]'); ax[0].set_title('pressure gradient in the bed')
ax[1].set_xlabel('U [mm/s]'); ax[1].set_ylabel('relative error [%]'); ax[1].set_title('error')
ax[2].set_xlabel('demPimpleFoam wall time [s] (0.1 s of flow)'); ax[2].set_ylabel('|error| vs n beta u/e')
ax[2].set_title('error against run time')
for a in ax:
    a.grid(True, which='both', alpha=0.3); a.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(vc.outdir, 'ergunBed.png'), dpi=110)
print('wrote ergunBed.md and ergunBed.png')
