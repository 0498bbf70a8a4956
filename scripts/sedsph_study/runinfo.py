"""What a run directory says about itself (docs/output-format.md): summary.json, events, time origins.

Standard library only: used by the study (/usr/bin/python3) and by pvstate/ (pvbatch).
"""
import json
import os

from . import StudyError

# Two times closer than this are the same time: the digitised times and the study times are written to the
# millisecond, and every output interval of the cases is at least 5 ms.
TIME_MATCH_S = 5e-4


def read_summary(run_dir):
    """summary.json as a dict, or None when the run has none (not started)."""
    path = os.path.join(run_dir, "summary.json")
    if not os.path.exists(path):
        return None
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise StudyError("%s: unreadable summary.json (%s)" % (path, e)) from None


def time_origin_seconds(spec, summary, where):
    """A time origin: a number of seconds, or the name of an event in summary.json 'events'."""
    try:
        return float(spec)
    except (TypeError, ValueError):
        pass
    events = (summary or {}).get("events", {})
    if spec not in events or events[spec] is None:
        raise StudyError("%s: time origin '%s' is neither a number nor an event of summary.json; events: %s"
                         % (where, spec, ", ".join(sorted(events)) or "none"))
    return float(events[spec])


def same_origin(a, b):
    try:
        return float(a) == float(b)
    except (TypeError, ValueError):
        return str(a) == str(b)


def measurements_at(measurements, curve, time, origin, summary, where):
    """The measurements of `curve` taken at `time` on the clock of `origin` (summary.json for events)."""
    found = []
    for m in measurements:
        if m.curve != curve:
            continue
        t = m.time
        if not same_origin(m.time_origin, origin):
            t += (time_origin_seconds(m.time_origin, summary, m.path)
                  - time_origin_seconds(origin, summary, where))
        if abs(t - time) <= TIME_MATCH_S:
            found.append(m)
    return found
