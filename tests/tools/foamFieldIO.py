"""Read OpenFOAM ASCII field files (volume fields and lagrangian IOFields) into numpy.

Only what the tests need: the internalField of a vol*Field (uniform or nonuniform)
and plain lagrangian IOField lists (scalar, label or vector).
"""
import re
import numpy as np

_NUM = r"[-+0-9.eE]+"


def _strip_header(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    return re.sub(r"FoamFile\s*\{.*?\}", "", text, count=1, flags=re.S)


def _parse_list(body, count):
    body = body.strip()
    if body.startswith("("):
        vals = re.findall(_NUM, body)
        return np.array(vals, dtype=float).reshape(count, -1)
    return np.array(re.findall(_NUM, body), dtype=float).reshape(count, -1)


def read_internal_field(path, ncells=None):
    """Cell values of a vol field: an (n, 1) or (n, 3) array."""
    text = _strip_header(open(path).read())
    m = re.search(r"internalField\s+uniform\s+(\([^)]*\)|" + _NUM + r")\s*;", text)
    if m:
        vals = np.array(re.findall(_NUM, m.group(1)), dtype=float)
        if ncells is None:
            raise ValueError(path + ": uniform field, give ncells")
        return np.tile(vals, (ncells, 1))
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\((.*?)\)\s*;",
                  text, flags=re.S)
    if not m:
        raise ValueError(path + ": no internalField found")
    n = int(m.group(1))
    return _parse_list(m.group(2), n)


def read_cloud_field(path):
    """A lagrangian IOField (one value per particle): (n,) or (n, 3)."""
    text = _strip_header(open(path).read()).strip()
    m = re.match(r"(\d+)\s*\((.*)\)\s*$", text, flags=re.S)
    if not m:
        m0 = re.match(r"0\s*\(\s*\)", text)
        if m0:
            return np.zeros((0,))
        m = re.match(r"(\d+)\s*\{\s*(" + _NUM + r")\s*\}", text)
        if m:
            return np.full(int(m.group(1)), float(m.group(2)))
        # a uniform vector list, n{(x y z)}
        m = re.match(r"(\d+)\s*\{\s*\(([^)]*)\)\s*\}", text)
        if m:
            vals = np.array(re.findall(_NUM, m.group(2)), dtype=float)
            return np.tile(vals, (int(m.group(1)), 1))
        raise ValueError(path + ": not an IOField list")
    n = int(m.group(1))
    arr = _parse_list(m.group(2), n) if n else np.zeros((0, 1))
    return arr[:, 0] if arr.shape[1] == 1 else arr

