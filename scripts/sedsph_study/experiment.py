"""The sedsph experiment CSV (docs/extract.md, "Experimental data"): one measured curve at one time per file.

Standard library only: used by the report plots (/usr/bin/python3) and by pvstate/profiles.py (pvbatch).
"""
import os

from . import StudyError

MAGIC = "# sedsph-experiment: 1"
REQUIRED_KEYS = ("source", "curve", "time_s", "units")
UNIT_SCALE = {"m": 1.0, "cm": 0.01, "mm": 0.001}
CURVES = ("bed", "free-surface", "interface")


class Measurement:
    """One digitised curve: points in solver metres, in digitised order (x may go back where it overturns)."""

    def __init__(self, path, keys, points):
        self.path = path
        self.name = os.path.basename(path)
        self.source = keys["source"]
        self.curve = keys["curve"]
        self.time = _number(keys, "time_s", path)
        self.time_origin = keys.get("time_origin", "0")
        self.reference_height = (_number(keys, "reference_height_m", path)
                                 if "reference_height_m" in keys else None)
        self.x = [p[0] for p in points]
        self.z = [p[1] for p in points]


def _number(keys, key, path):
    try:
        return float(keys[key])
    except ValueError:
        raise StudyError("%s: header key '%s' is not a number: %r" % (path, key, keys[key])) from None


def is_experiment_file(path):
    with open(path, encoding="utf-8") as f:
        return f.readline().strip() == MAGIC


def read_measurement(path):
    """Parses one file; raises StudyError naming the file and line on any malformed content."""
    keys, raw, columns = {}, [], False
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            t = line.strip()
            if not t:
                continue
            if t.startswith("#"):
                key, colon, value = t[1:].partition(":")
                if colon:
                    keys[key.strip()] = value.strip()
                continue
            if not columns:
                if t != "x,z":
                    raise StudyError("%s:%d: expected the column header 'x,z', got %r" % (path, number, t))
                columns = True
                continue
            cells = t.split(",")
            try:
                if len(cells) != 2:
                    raise ValueError
                raw.append((float(cells[0]), float(cells[1])))
            except ValueError:
                raise StudyError("%s:%d: expected two numbers 'x,z', got %r" % (path, number, t)) from None
    if "sedsph-experiment" not in keys:
        raise StudyError("%s: not a sedsph experiment CSV (first line must be '%s')" % (path, MAGIC))
    for key in REQUIRED_KEYS:
        if key not in keys:
            raise StudyError("%s: header key '%s' missing; required: %s" % (path, key, ", ".join(REQUIRED_KEYS)))
    if keys["units"] not in UNIT_SCALE:
        raise StudyError("%s: units '%s' unknown; valid: %s" % (path, keys["units"], ", ".join(UNIT_SCALE)))
    if keys["curve"] not in CURVES:
        raise StudyError("%s: curve '%s' unknown; valid: %s" % (path, keys["curve"], ", ".join(CURVES)))
    if len(raw) < 2:
        raise StudyError("%s: fewer than two x,z points" % path)
    scale = UNIT_SCALE[keys["units"]]
    dx = _number(keys, "x_offset_m", path) if "x_offset_m" in keys else 0.0
    dz = _number(keys, "z_offset_m", path) if "z_offset_m" in keys else 0.0
    return Measurement(path, keys, [(scale * x + dx, scale * z + dz) for x, z in raw])


def load_directory(directory):
    """Every sedsph experiment CSV of a directory (other CSV files beside them are skipped), by time."""
    if not os.path.isdir(directory):
        raise StudyError("%s: no such experiment directory" % directory)
    files = sorted(os.path.join(directory, n) for n in os.listdir(directory) if n.endswith(".csv"))
    found = [read_measurement(p) for p in files if is_experiment_file(p)]
    if not found:
        raise StudyError("%s: no sedsph experiment CSV (first line '%s')" % (directory, MAGIC))
    return sorted(found, key=lambda m: (m.curve, m.time, m.name))
