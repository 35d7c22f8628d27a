"""Shared helpers of the verification scripts in docs/verification: run an
OpenFOAM/demFoam command in a case and time it, read fields, cell centres and
volumes, and find the written times, and the folder the tables go to (--out).
Imported by the scripts next to it.
"""
import os, re, subprocess, sys, time

here = os.path.dirname(os.path.abspath(__file__))
project = os.environ.get('DEM_PROJECT_DIR', os.path.abspath(os.path.join(here, '..', '..')))
sys.path.insert(0, os.path.join(project, 'tests', 'tools'))



def reexec_with_numpy():
    """Debian's numpy and matplotlib live with /usr/bin/python3 (not a pyenv one):
    run the calling script again with it when this python lacks them."""
    try:
        import numpy  # noqa: F401
        import matplotlib  # noqa: F401
    except ImportError:
        if os.path.exists('/usr/bin/python3') and not os.environ.get('DEM_VERIF_REEXEC'):
            os.environ['DEM_VERIF_REEXEC'] = '1'
            os.execv('/usr/bin/python3', ['/usr/bin/python3'] + sys.argv)
        raise


reexec_with_numpy()
import numpy as np  # noqa: E402
from foamFieldIO import read_internal_field, read_cloud_field  # noqa: E402,F401


def take_out_dir():
    """The folder a script writes its .md and .png to: '--out DIR' (taken out of sys.argv, so
    that the script's own arguments stay as they were), else this folder, where the docs
    cite them. The long tests (tests/verification) write to a temporary folder and compare."""
    if '--out' not in sys.argv[1:]:
        return here
    i = sys.argv.index('--out')
    if i + 1 >= len(sys.argv):
        sys.exit('--out needs a folder')
    out = os.path.abspath(sys.argv[i + 1])
    del sys.argv[i:i + 2]
    os.makedirs(out, exist_ok=True)
    return out


# (after the re-exec above, which passes sys.argv on whole)
outdir = take_out_dir()


def run(case, *cmd, log=None):
    """Runs cmd in case (niced: the machine is shared), returns the wall time [s];
    exits with the log's tail on failure."""
    name = log or 'log.' + os.path.basename(cmd[0])
    t0 = time.time()
    with open(os.path.join(case, name), 'w') as f:
        rc = subprocess.run(['nice', '-n', '5'] + list(cmd), cwd=case, stdout=f,
                            stderr=subprocess.STDOUT).returncode
    wall = time.time() - t0
    if rc != 0:
        tail = open(os.path.join(case, name)).read()[-3000:]
        sys.exit(f'{" ".join(cmd)} failed in {case} (rc {rc}):\n{tail}')
    return wall


def times(case):
    """The written times of a case, as (float, folder name), sorted."""
    out = []
    for t in os.listdir(case):
        try:
            out.append((float(t), t))
        except ValueError:
            pass
    return sorted(out)


def cell_geometry(case, time_name):
    """Cell centres (n, 3) and volumes (n,) of a case, written by postProcess."""
    run(case, 'postProcess', '-func', 'writeCellCentres', '-time', time_name, log='log.C')
    run(case, 'postProcess', '-func', 'writeCellVolumes', '-time', time_name, log='log.V')
    C = read_internal_field(os.path.join(case, time_name, 'C'))
    V = read_internal_field(os.path.join(case, time_name, 'V'))[:, 0]
    return C, V


def set_entry(path, key, value):
    """Sets a top-level 'key value;' entry of a dictionary file."""
    text = open(path).read()
    new, n = re.subn(r'(?m)^' + re.escape(key) + r'\s+[^;]*;', f'{key} {value};', text, count=1)
    if n != 1:
        sys.exit(f'{path}: no entry {key}')
    open(path, 'w').write(new)


def order(e0, e1, h0, h1):
    """Observed order between two errors at sizes h0 > h1."""
    return np.log(e0 / e1) / np.log(h0 / h1)


def finish(checks):
    """Print each (what, good) check and exit 0 when all hold (the CTest versions)."""
    ok = True
    for what, good in checks:
        print(('ok   ' if good else 'FAIL ') + what)
        ok = ok and good
    print('PASS' if ok else 'FAIL')
    sys.exit(0 if ok else 1)
