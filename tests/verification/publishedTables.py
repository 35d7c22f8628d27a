#!/usr/bin/python3
"""The long verification tests: run a sweep of docs/verification in full, into a temporary
folder, and compare the tables it writes with the committed ones that the docs cite.

    publishedTables.py [options] NAME.md [NAME.md ...] -- COMMAND [ARG ...]
        runs COMMAND ARG ... --out TMP (TMP a new temporary folder), then compares each
        TMP/NAME.md with docs/verification/NAME.md; the committed files are never written
        (checked: their contents before and after)
    publishedTables.py [options] --compare FRESH.md PUBLISHED.md
        compares two tables only (to see a mismatch fail)

The tables (markdown, in the order they come) must have the same headers and rows; each cell
is split into its numbers and the text around them: the text must be equal, the numbers equal
within the tolerance of their column: |fresh - published| <= max(rtol max(|fresh|,
|published|), atol, one unit of the published value's last printed digit) (a rounding flip);
integers (counts: steps, cells, iterations, N) must be equal unless the column has its own
tolerance.
List items ('- ...', the refused steps of the kernel tables) are compared the same way.
Options (COL: a column header, or 'header#k' for the k-th column of that name):
    --rtol X | COL=X      relative tolerance, default 1e-6: the numbers as published, to the
                          digits printed (3 to 4 in most tables; the kernel's 8 to 1e-6)
    --atol COL=X          absolute tolerance of a column (round-off-level quantities)
    --skip COL            a column not compared; timings are never compared: the columns
                          whose header says 'wall time', 'run time' or 'seconds'
    --bound COL=LO:HI     every number of the column in the fresh table in [LO, HI]: a bound
                          that the doc states in words ("second order")
A mismatch names the table, the row, the column and both values; exit 1.
DEM_KEEP_TEST_CASES=1 keeps the temporary folder.
"""
import os, re, shutil, subprocess, sys, tempfile, time, hashlib

here = os.path.dirname(os.path.abspath(__file__))
docs = os.path.abspath(os.path.join(here, '..', '..', 'docs', 'verification'))
# a number, as the scripts print them (the text around it is compared as text)
number = re.compile(r'[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?')
integer = re.compile(r'[+-]?\d+')
timing = re.compile(r'wall time|run time|^seconds$')


def parse(path):
    """The tables of a markdown file: a list of (header cells, rows of cells, first line number);
    the list items go in as one table of one column."""
    tables, items, cur = [], [], None
    for ln, line in enumerate(open(path, encoding='utf-8'), 1):
        line = line.rstrip('\n')
        if line.startswith('|'):
            cells = [c.strip() for c in line.strip().strip('|').split('|')]
            if cur is None:
                cur = (cells, [], ln)
                tables.append(cur)
            elif not all(re.fullmatch(r':?-+:?', c) for c in cells):
                cur[1].append((ln, cells))
            continue
        cur = None
        if line.startswith('- '):
            items.append((ln, [line[2:].strip()]))
    if items:
        tables.append((['list item'], items, items[0][0]))
    return tables


def split(cell):
    """(text with the numbers taken out, the numbers)"""
    return number.sub('#', cell), [m.group(0) for m in number.finditer(cell)]


def last_digit(s):
    """One unit of the last printed digit of a number as printed ('1.832e-02' -> 1e-5)."""
    m = re.fullmatch(r'[+-]?(\d*)\.?(\d*)(?:[eE]([+-]?\d+))?', s)
    return 10.0**(-len(m.group(2)) + (int(m.group(3)) if m.group(3) else 0))


def column_names(header):
    """(name, 'name#k' for the k-th of a repeated name, else the name) of every column."""
    seen, out = {}, []
    for h in header:
        seen[h] = seen.get(h, 0) + 1
        out.append((h, f'{h}#{seen[h]}' if header.count(h) > 1 else h))
    return out


def lookup(table, names, default=None):
    for n in names:
        if n in table:
            return table[n]
    return default


def compare(fresh, published, opts, label=None):
    """The mismatches between two table files, as messages."""
    label = label or os.path.basename(published)
    A, B = parse(fresh), parse(published)
    bad = []
    if len(A) != len(B):
        return [f'{label}: {len(A)} tables written, {len(B)} published']
    for k, ((ha, ra, _), (hb, rb, lb)) in enumerate(zip(A, B), 1):
        where = f'{label} table {k} (line {lb})'
        if ha != hb:
            bad.append(f'{where}: header {ha} written, {hb} published')
            continue
        if len(ra) != len(rb):
            bad.append(f'{where}: {len(ra)} rows written, {len(rb)} published')
            continue
        cols = column_names(hb)
        for (_, ca), (lnb, cb) in zip(ra, rb):
            row = f'row "{" | ".join(cb[:3])}" (line {lnb})'
            if len(ca) != len(cb):
                bad.append(f'{where} {row}: {len(ca)} cells written, {len(cb)} published')
                continue
            for (name, nth), a, b in zip(cols, ca, cb):
                if timing.search(name) or lookup(opts['skip'], (nth, name)):
                    continue
                (ta, na), (tb, nb) = split(a), split(b)
                if ta != tb or len(na) != len(nb):
                    bad.append(f"{where} {row} column '{nth}': written '{a}', published '{b}'")
                    continue
                rtol = lookup(opts['rtol'], (nth, name), opts['rtol_default'])
                atol = lookup(opts['atol'], (nth, name), 0.0)
                explicit = lookup(opts['rtol'], (nth, name)) is not None \
                    or lookup(opts['atol'], (nth, name)) is not None
                for x, y in zip(na, nb):
                    fx, fy = float(x), float(y)
                    if integer.fullmatch(y) and integer.fullmatch(x) and not explicit:
                        tol = 0.0   # counts (steps, cells, iterations, N): exact
                    else:
                        tol = max(rtol * max(abs(fx), abs(fy)), atol, last_digit(y) * (1 + 1e-9))
                    if abs(fx - fy) > tol:
                        bad.append(f"{where} {row} column '{nth}': written {x}, published {y} "
                                   f"(difference {abs(fx - fy):.3g} > tolerance {tol:.3g})")
    return bad


def bounds(fresh, opts):
    """The stated bounds that the fresh tables break, as messages."""
    bad = []
    for col, (lo, hi) in opts['bound'].items():
        seen = 0
        for k, (h, rows, _) in enumerate(parse(fresh), 1):
            for i, (name, nth) in enumerate(column_names(h)):
                if col not in (name, nth):
                    continue
                for ln, cells in rows:
                    for x in split(cells[i])[1]:
                        seen += 1
                        if not lo <= float(x) <= hi:
                            bad.append(f"{os.path.basename(fresh)} table {k} line {ln} column "
                                       f"'{nth}': {x} outside the stated bound [{lo:g}, {hi:g}]")
        if not seen:
            bad.append(f"{os.path.basename(fresh)}: no number in a column '{col}' to bound")
    return bad


def options(argv):
    opts = dict(rtol={}, atol={}, skip={}, bound={}, rtol_default=1e-6)
    rest, i = [], 0
    while i < len(argv):
        a = argv[i]
        if a in ('--rtol', '--atol', '--skip', '--bound'):
            v = argv[i + 1]
            i += 2
            if a == '--skip':
                opts['skip'][v] = True
            elif a == '--rtol' and '=' not in v:
                opts['rtol_default'] = float(v)
            else:
                col, val = v.rsplit('=', 1)
                if a == '--bound':
                    lo, hi = val.split(':')
                    opts['bound'][col] = (float(lo), float(hi))
                else:
                    opts[a[2:]][col] = float(val)
        else:
            rest.append(a)
            i += 1
    return opts, rest


def digest(path):
    return hashlib.sha256(open(path, 'rb').read()).hexdigest()


def main():
    argv = sys.argv[1:]
    cmd = []
    if '--' in argv:
        i = argv.index('--')
        argv, cmd = argv[:i], argv[i + 1:]
    opts, rest = options(argv)
    if rest and rest[0] == '--compare':
        if len(rest) != 3:
            sys.exit('usage: publishedTables.py [options] --compare FRESH.md PUBLISHED.md')
        bad = compare(rest[1], rest[2], opts) + bounds(rest[1], opts)
        names = [rest[2]]
    else:
        if not rest or not cmd:
            sys.exit(__doc__)
        published = [os.path.join(docs, n) for n in rest]
        before = {p: digest(p) for p in published}
        out = tempfile.mkdtemp(prefix='demVerif-published.')
        try:
            t0 = time.time()
            print('running', ' '.join(cmd), '--out', out, flush=True)
            rc = subprocess.run(cmd + ['--out', out]).returncode
            print(f'the sweep took {time.time() - t0:.0f} s', flush=True)
            if rc != 0:
                sys.exit(f'FAIL: the sweep exited with {rc}')
            bad = []
            for n, p in zip(rest, published):
                f = os.path.join(out, n)
                if not os.path.exists(f):
                    bad.append(f'{n}: not written into {out}')
                    continue
                png = os.path.splitext(f)[0] + '.png'
                if not os.path.exists(png):
                    bad.append(f'{n}: its figure {os.path.basename(png)} not written')
                bad += compare(f, p, opts) + bounds(f, opts)
                if digest(p) != before[p]:
                    bad.append(f'{p}: the committed table was changed by the run')
        finally:
            if os.environ.get('DEM_KEEP_TEST_CASES'):
                print('kept', out)
            else:
                shutil.rmtree(out, ignore_errors=True)
        names = rest
    for b in bad:
        print('FAIL', b)
    print(('FAIL: ' if bad else 'PASS: ') + ', '.join(os.path.basename(n) for n in names)
          + (f': {len(bad)} mismatches' if bad else ' as published'))
    sys.exit(1 if bad else 0)


if __name__ == '__main__':
    main()
