"""Read OpenFOAM field files (volume fields; lagrangian IOFields, ASCII or binary) into numpy.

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


_COMPONENTS = {"scalarField": 1, "labelField": 1, "vectorField": 3, "tensorField": 9,
               "symmTensorField": 6, "sphericalTensorField": 1}


def _binary_cloud_field(raw, path):
    """A binary IOField: header, then 'n' and '(' and n raw values and ')'."""
    end = raw.index(b"}", raw.index(b"FoamFile"))
    header = raw[:end].decode("ascii", "replace")
    cls = re.search(r"class\s+(\w+)\s*;", header).group(1)
    arch = re.search(r'arch\s+"([^"]*)"', header)
    label_bytes = 8 if arch and "label=64" in arch.group(1) else 4
    scalar_bytes = 4 if arch and "scalar=32" in arch.group(1) else 8
    if cls not in _COMPONENTS:
        raise ValueError(path + ": binary class " + cls + " not supported")
    body = raw[end + 1:]
    body = re.sub(rb"//[^\n]*", b"", body, count=1)    # the '// * * *' banner
    m = re.match(rb"\s*(\d+)\s*\(", body)
    if not m:
        m0 = re.match(rb"\s*0\s*", body)
        if m0:
            return np.zeros((0,))
        raise ValueError(path + ": not a binary IOField list")
    n = int(m.group(1))
    ncomp = _COMPONENTS[cls]
    if cls == "labelField":
        dtype = np.dtype("<i8" if label_bytes == 8 else "<i4")
    else:
        dtype = np.dtype("<f8" if scalar_bytes == 8 else "<f4")
    start = m.end()
    data = np.frombuffer(body[start:start + n*ncomp*dtype.itemsize], dtype=dtype)
    if body[start + n*ncomp*dtype.itemsize:start + n*ncomp*dtype.itemsize + 1] != b")":
        raise ValueError(path + ": binary list of %d values not closed by ')'" % n)
    arr = data.astype(float).reshape(n, ncomp)
    return arr[:, 0] if ncomp == 1 else arr


def read_cloud_field(path):
    """A lagrangian IOField (one value per particle): (n,) or (n, 3); ASCII or binary
    (writeFormat binary: the values are read bit for bit)."""
    raw = open(path, "rb").read()
    head = raw[:raw.find(b"}") + 1] if b"FoamFile" in raw[:2000] else b""
    if re.search(rb"format\s+binary\s*;", head):
        return _binary_cloud_field(raw, path)
    text = _strip_header(raw.decode()).strip()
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

