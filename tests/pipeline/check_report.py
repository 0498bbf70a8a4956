"""Checks a study's report folder: the tables hold numbers, every figure exists and is not blank, both
pages name every figure (used by pipeline_test.py report)."""
import glob
import html.parser
import math
import os
import sys
import tomllib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "pvstate"))
from pngcheck import MIN_COLOURED, MIN_FRACTION, coloured_fraction, non_background_fraction  # noqa: E402

COST_ROWS = ("cost: particles", "cost: steps", "cost: wall s", "cost: threads")
VOID_TAGS = {"meta", "img", "br", "hr", "link", "input"}


class Problems(list):
    def need(self, ok, message):
        if not ok:
            self.append(message)


def number(cell):
    try:
        v = float(cell)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def check_table(problems, path, times, n_runs):
    """table.md: a row per study time with a percentage per run and an order p (or '-') per pair; the four
    cost rows with a positive number per run."""
    with open(path) as f:
        rows = [[c.strip() for c in l.strip().strip("|").split("|")] for l in f if l.startswith("|")]
    body = {r[0]: r[1:] for r in rows[2:]}   # after the header and the alignment row
    problems.need(len(rows[0]) == 1 + n_runs + (n_runs - 1), "%s: header %s: want time, %d runs and %d orders"
                  % (path, rows[0], n_runs, n_runs - 1))
    for t in times:
        cells = body.get("%g" % t)
        if cells is None:
            problems.append("%s: no row for t = %g s" % (path, t))
            continue
        errors = [number(c) for c in cells[:n_runs]]
        problems.need(all(e is not None and 0.0 < e < 100.0 for e in errors),
                      "%s: t = %g s: errors %s are not percentages in (0, 100)" % (path, t, cells[:n_runs]))
        problems.need(all(c == "-" or number(c) is not None for c in cells[n_runs:]),
                      "%s: t = %g s: orders %s are not numbers" % (path, t, cells[n_runs:]))
    for name in COST_ROWS:
        cells = body.get(name, [])
        problems.need(len(cells) >= n_runs and all((number(c) or 0) > 0 for c in cells[:n_runs]),
                      "%s: row %r: want a positive number per run, got %s" % (path, name, cells))


class Tags(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.stack, self.errors, self.images = [], [], []

    def handle_starttag(self, tag, attrs):
        if tag == "img":
            self.images.append(dict(attrs).get("src"))
        if tag not in VOID_TAGS:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if not self.stack or self.stack.pop() != tag:
            self.errors.append("unbalanced </%s>" % tag)


def check(study_file, runs_root):
    with open(study_file, "rb") as f:
        s = tomllib.load(f)
    report = os.path.join(runs_root, "report")
    times = s["compare"]["times"]
    n_runs = len(s.get("convergence", {}).get("runs", s["run"]))
    problems = Problems()
    for name in ("report.md", "report.html", "table.md", "table.csv", "table.tex", "norms.csv"):
        path = os.path.join(report, name)
        problems.need(os.path.isfile(path) and os.path.getsize(path) > 0, "%s: missing or empty" % path)
    if problems:
        raise SystemExit("check_report: FAIL:\n  " + "\n  ".join(problems))
    check_table(problems, os.path.join(report, "table.md"), times, n_runs)
    plots = ["error_vs_dr.png", "error_vs_wall_time.png"] + ["profiles_t%g.png" % t for t in times] + [
        "variants_%s.png" % f["name"] for f in s.get("figure", [])]
    renders = ["render_t%g.png" % t for t in times] if s.get("report", {}).get("render", True) else []
    for name in plots + renders:
        path = os.path.join(report, name)
        if not os.path.isfile(path) or os.path.getsize(path) == 0:
            problems.append("%s: missing or empty" % name)
            continue
        value, least, what = ((coloured_fraction(path), MIN_COLOURED, "coloured") if name in plots
                              else (non_background_fraction(path), MIN_FRACTION, "non-background"))
        print("check_report: %-28s %.4f %s (threshold %g)" % (name, value, what, least))
        problems.need(value >= least, "%s looks blank: %.4f %s pixels < %g" % (name, value, what, least))
    with open(os.path.join(report, "report.md")) as f:
        md = f.read()
    tags = Tags()
    with open(os.path.join(report, "report.html")) as f:
        tags.feed(f.read())
    problems.need(not tags.errors and not tags.stack, "report.html: %s, unclosed %s" % (tags.errors, tags.stack))
    for name in plots + renders:
        problems.need("](%s)" % name in md, "report.md does not show %s" % name)
        problems.need(name in tags.images, "report.html does not show %s" % name)
    leftovers = glob.glob(os.path.join(runs_root, "report.tmp-*")) + glob.glob(os.path.join(runs_root, "report.old-*"))
    problems.need(not leftovers, "temporary report folders left: %s" % leftovers)
    if problems:
        raise SystemExit("check_report: FAIL:\n  " + "\n  ".join(problems))
    print("check_report: %s: tables, %d figures and both pages ok" % (report, len(plots + renders)))
