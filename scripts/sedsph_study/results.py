"""Readers of the extract outputs (docs/extract.md): the envelope CSV, norms.csv, table.csv."""
import csv
import math
import re

from . import StudyError, runinfo

ENVELOPE_COLUMN = re.compile(r"^z_m_t=(.+)s$")


def _rows(path):
    """(comment lines, data rows) of a CSV whose header lines start with '#'."""
    try:
        with open(path, newline="", encoding="utf-8") as f:
            lines = f.read().splitlines()
    except OSError as e:
        raise StudyError("%s: cannot read (%s)" % (path, e)) from None
    comments = [l[1:].strip() for l in lines if l.startswith("#")]
    return comments, list(csv.reader(l for l in lines if l and not l.startswith("#")))


def envelope(path):
    """x (list) and {time: z list, None where the curve is absent} from an extract-profile envelope CSV."""
    _, rows = _rows(path)
    if not rows or rows[0][0] != "x_m":
        raise StudyError("%s: not an extract-profile envelope (first column x_m)" % path)
    times = []
    for name in rows[0][1:]:
        m = ENVELOPE_COLUMN.match(name)
        if not m:
            raise StudyError("%s: unexpected column %r (want z_m_t=<time>s)" % (path, name))
        times.append(float(m.group(1)))
    x = [float(r[0]) for r in rows[1:]]
    z = {t: [float(r[k + 1]) if r[k + 1] else None for r in rows[1:]] for k, t in enumerate(times)}
    return x, z


def envelope_at(path, time):
    """The envelope at one time (x, z with NaN gaps); fails naming the times the file holds."""
    x, z = envelope(path)
    for t, values in z.items():
        if abs(t - time) <= runinfo.TIME_MATCH_S:
            return x, [math.nan if v is None else v for v in values]
    raise StudyError("%s has no envelope at t = %g s; it holds %s" % (path, time, ", ".join("%g" % t for t in z)))


def norms(path):
    """norms.csv as a list of dicts with numbers where the column is numeric."""
    _, rows = _rows(path)
    if not rows or "error_pct" not in rows[0]:
        raise StudyError("%s: not an extract-report norms.csv (no error_pct column)" % path)
    out = []
    for r in rows[1:]:
        d = dict(zip(rows[0], r))
        for k in ("time_s", "dr_m", "error_pct", "L1_m", "L2_m", "Linf_m"):
            d[k] = float(d[k])
        out.append(d)
    return out


def table(path):
    """table.csv: (caption, header, rows)."""
    comments, rows = _rows(path)
    if not rows:
        raise StudyError("%s: empty table" % path)
    return (comments[0] if comments else ""), rows[0], rows[1:]
