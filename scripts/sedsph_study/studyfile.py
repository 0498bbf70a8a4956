"""The study file (TOML, docs/reports.md): which runs, what to compare, which variants form which figure.

Every error names the file, the key and the valid choices. Paths in the file are relative to the file
(scenes, experiment) or to the repository root (runs_root).
"""
import os
import re
import tomllib

from . import REPO_DIR, StudyError

TABLES = {
    "study": {"name", "title", "description", "runs_root"},
    "compare": {"curve", "times", "time_origin", "experiment", "reference_height", "phases"},
    "run": {"scene", "dir", "label", "end"},
    "convergence": {"runs"},
    "figure": {"name", "title", "runs", "times", "experiment"},
    "report": {"render"},
}
CURVES = ("bed", "free-surface", "interface")
NAME = re.compile(r"^[A-Za-z0-9_.+-]+$")


class Run:
    def __init__(self, scene, dir_name, label, end, path):
        self.scene, self.name, self.label, self.end = scene, dir_name, label, end
        self.path = path          # the run directory


class Study:
    """The validated content of a study file, with absolute paths."""

    def __init__(self, path, data, runs_root=None):
        self.file = os.path.abspath(path)
        self.dir = os.path.dirname(self.file)
        check_keys(self.file, data, {"study", "compare", "run", "convergence", "figure", "report"}, "top level")
        study = table(self.file, data, "study")
        self.name = string(self.file, study, "study.name", required=True)
        if not NAME.match(self.name):
            raise StudyError("%s: study.name %r: use letters, digits and _ . + - only" % (self.file, self.name))
        self.title = string(self.file, study, "study.title", default=self.name)
        self.description = string(self.file, study, "study.description", default="")
        root = runs_root or os.path.join(REPO_DIR, string(self.file, study, "study.runs_root",
                                                           default=os.path.join("runs", self.name)))
        self.runs_root = os.path.abspath(root)
        self._compare(table(self.file, data, "compare"))
        self.runs = [self._run(i, r) for i, r in enumerate(data.get("run", []))]
        if not self.runs:
            raise StudyError("%s: no [[run]] table; a study lists its runs (scene, dir, label)" % self.file)
        names = [r.name for r in self.runs]
        for n in names:
            if names.count(n) > 1:
                raise StudyError("%s: two [[run]] tables have dir = %r; each run needs its own" % (self.file, n))
        conv = table(self.file, data, "convergence", optional=True)
        self.convergence = self._refs(conv.get("runs", names), "convergence.runs")
        self.figures = [self._figure(i, f) for i, f in enumerate(data.get("figure", []))]
        report = table(self.file, data, "report", optional=True)
        self.render = report.get("render", True)
        if not isinstance(self.render, bool):
            raise StudyError("%s: report.render must be true or false" % self.file)

    def _compare(self, c):
        self.curve = string(self.file, c, "compare.curve", required=True)
        if self.curve not in CURVES:
            raise StudyError("%s: compare.curve %r unknown; valid: %s" % (self.file, self.curve, ", ".join(CURVES)))
        self.times = times(self.file, c.get("times"), "compare.times")
        self.time_origin = str(c.get("time_origin", 0))
        exp = string(self.file, c, "compare.experiment", default="")
        self.experiment = os.path.normpath(os.path.join(self.dir, exp)) if exp else None
        if self.experiment and not os.path.isdir(self.experiment):
            raise StudyError("%s: compare.experiment: no directory %s" % (self.file, self.experiment))
        h = c.get("reference_height")
        if not isinstance(h, (int, float)) or isinstance(h, bool) or h <= 0:
            raise StudyError("%s: compare.reference_height must be a height > 0 in m (the H_ref of the "
                             "percentage error), got %r" % (self.file, h))
        self.reference_height = float(h)
        self.phases = c.get("phases", [])
        if not isinstance(self.phases, list) or not all(isinstance(p, str) for p in self.phases):
            raise StudyError("%s: compare.phases must be a list of phase names" % self.file)

    def _run(self, i, r):
        where = "run[%d]" % i
        check_keys(self.file, r, TABLES["run"], where)
        scene = os.path.normpath(os.path.join(self.dir, string(self.file, r, where + ".scene", required=True)))
        if not os.path.isfile(scene):
            raise StudyError("%s: %s.scene: no scene file %s" % (self.file, where, scene))
        name = string(self.file, r, where + ".dir", required=True)
        if not NAME.match(name):
            raise StudyError("%s: %s.dir %r: a directory name (letters, digits, _ . + -)" % (self.file, where, name))
        end = r.get("end")
        if end is not None and (not isinstance(end, (int, float)) or end <= 0):
            raise StudyError("%s: %s.end must be an end time > 0 in s" % (self.file, where))
        label = string(self.file, r, where + ".label", default=name)
        return Run(scene, name, label, end, os.path.join(self.runs_root, name))

    def _refs(self, names, where):
        by_name = {r.name: r for r in self.runs}
        if not isinstance(names, list) or not names:
            raise StudyError("%s: %s must be a non-empty list of run dirs" % (self.file, where))
        for n in names:
            if n not in by_name:
                raise StudyError("%s: %s: no [[run]] with dir = %r; runs: %s"
                                 % (self.file, where, n, ", ".join(by_name)))
        return [by_name[n] for n in names]

    def _figure(self, i, f):
        where = "figure[%d]" % i
        check_keys(self.file, f, TABLES["figure"], where)
        name = string(self.file, f, where + ".name", required=True)
        if not NAME.match(name):
            raise StudyError("%s: %s.name %r: letters, digits and _ . + - only" % (self.file, where, name))
        fig = {"name": name, "title": string(self.file, f, where + ".title", default=name),
               "runs": self._refs(f.get("runs"), where + ".runs"),
               "times": times(self.file, f["times"], where + ".times") if "times" in f else self.times,
               "experiment": f.get("experiment", False)}
        if not isinstance(fig["experiment"], bool):
            raise StudyError("%s: %s.experiment must be true or false" % (self.file, where))
        return fig

    def times_of(self, run):
        """Every time a run is extracted at: the study's if it is in the table, and its figures'."""
        ts = set(self.times) if run in self.convergence else set()
        for f in self.figures:
            if run in f["runs"]:
                ts.update(f["times"])
        return sorted(ts)


def check_keys(path, t, valid, where):
    for k in t:
        if k not in valid:
            raise StudyError("%s: unknown key '%s' in %s; valid: %s" % (path, k, where, ", ".join(sorted(valid))))


def table(path, data, name, optional=False):
    t = data.get(name)
    if t is None and optional:
        return {}
    if not isinstance(t, dict):
        raise StudyError("%s: missing table [%s] (keys: %s)" % (path, name, ", ".join(sorted(TABLES[name]))))
    check_keys(path, t, TABLES[name], "[%s]" % name)
    return t


def string(path, t, key, required=False, default=None):
    v = t.get(key.split(".")[-1], default)
    if (v is None and required) or (v is not None and not isinstance(v, str)):
        raise StudyError("%s: %s must be a string%s" % (path, key, " (required)" if required else ""))
    return v


def times(path, v, key):
    if (not isinstance(v, list) or not v or
            not all(isinstance(t, (int, float)) and not isinstance(t, bool) for t in v)):
        raise StudyError("%s: %s must be a non-empty list of times in s" % (path, key))
    return sorted(float(t) for t in v)


def load(path, runs_root=None):
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except FileNotFoundError:
        raise StudyError("%s: no such study file" % path) from None
    except tomllib.TOMLDecodeError as e:
        raise StudyError("%s: not valid TOML: %s" % (path, e)) from None
    return Study(path, data, runs_root)
