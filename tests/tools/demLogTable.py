"""Read the DEM progress table of a solver log (demProgressTable: lines '<cloud> | ...').

    rows, headers = read_progress(logText, cloud="demCloud")

rows: one dict per row, column name -> cell text; headers: the header lines, each as
(line index among the table's lines, the line). Columns are split at their right edges
(the cells are right-aligned under their headers), so names with spaces ("kinetic [J]")
stay whole. Raises ValueError on a row that is not aligned with its header.
"""
import re


def _columns(header, prefix):
    """(name, end) of each column of a header line: names (which may hold single
    spaces) two or more spaces apart."""
    body = header[len(prefix):]
    out = []
    for m in re.finditer(r"\S+(?: \S+)*", body):
        out.append((m.group(0), len(prefix) + m.end()))
    return out


def read_progress(text, cloud="demCloud"):
    prefix = cloud + " |"
    lines = [l.rstrip("\n") for l in text.splitlines() if l.startswith(prefix)]
    rows, headers, cols = [], [], None
    for i, line in enumerate(lines):
        if re.match(re.escape(prefix) + r"\s+Time\s", line):
            headers.append((i, line))
            cols = _columns(line, prefix)
            continue
        if cols is None:
            raise ValueError("table row before any header: " + line)
        if len(line) != cols[-1][1]:
            raise ValueError("row not aligned with its header (%d vs %d characters):\n%s\n%s"
                             % (len(line), cols[-1][1], headers[-1][1], line))
        row, start = {}, len(prefix)
        for name, end in cols:
            cell = line[start:end]
            if not cell.startswith("  ") or not cell.strip():
                raise ValueError("cell of %s not right-aligned: %r" % (name, line))
            row[name] = cell.strip()
            start = end
        rows.append(row)
    return rows, headers
