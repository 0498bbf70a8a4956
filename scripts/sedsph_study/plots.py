"""The report's figures as PNG (matplotlib, Agg): profiles per time, variant figures, error vs dr and cost.

They read only the extract outputs (envelope CSV, norms.csv), summary.json and the experiment CSV files.
"""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402

from . import pipeline, results, runinfo  # noqa: E402

DPI = 110
COLOURS = plt.rcParams["axes.prop_cycle"].by_key()["color"]


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI, metadata={"Software": None})   # no version string: same bytes on rerun
    plt.close(fig)


def _panel(ax, study, runs, time, measurements, summary):
    """One time: the envelope of each run, the measured points of the study's curve at that time."""
    for k, run in enumerate(runs):
        x, z = results.envelope_at(pipeline.curve_csv(run, study.curve), time)
        ax.plot(x, z, color=COLOURS[k % len(COLOURS)], lw=1.4, label=run.label)
    shown = runinfo.measurements_at(measurements, study.curve, time, study.time_origin, summary, study.file)
    for m in shown:
        ax.plot(m.x, m.z, "o", ms=3.5, mfc="none", mec="black", label="measured (%s)" % m.name)
    origin = "" if runinfo.same_origin(study.time_origin, 0) else " after %s" % study.time_origin
    ax.set_title("t = %g s%s" % (time, origin), fontsize=10)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.grid(True, lw=0.4, alpha=0.5)
    ax.legend(fontsize=8, loc="best")
    return len(shown)


def profiles(study, time, measurements, summary, path):
    """Computed (every convergence run) against measured at one time: paper Figs 5 and 7."""
    fig, ax = plt.subplots(figsize=(10, 3.6))
    found = _panel(ax, study, study.convergence, time, measurements, summary)
    ax.set_title("%s envelope, %s" % (study.curve, ax.get_title()), fontsize=10)
    _save(fig, path)
    return found


def variants(study, figure, measurements, summary, path):
    """The curve of several variant runs, one panel per time: paper Figs 8 and 9."""
    n = len(figure["times"])
    fig, axes = plt.subplots(n, 1, figsize=(10, 2.9 * n), squeeze=False)
    for ax, time in zip(axes[:, 0], figure["times"]):
        _panel(ax, study, figure["runs"], time, measurements if figure["experiment"] else [], summary)
    fig.suptitle(figure["title"], fontsize=11)
    _save(fig, path)


def _by_time(norm_rows, value):
    """{time: [(value(row), error %), ...] sorted}; with several times also their mean, under key None."""
    series, per_value = {}, {}
    for r in norm_rows:
        if r["error_pct"] > 0.0:   # a log axis has no zero
            series.setdefault(r["time_s"], []).append((value(r), r["error_pct"]))
            per_value.setdefault(value(r), []).append(r["error_pct"])
    if len(series) > 1:
        series[None] = [(v, sum(es) / len(es)) for v, es in per_value.items()]
    return {t: sorted(pts) for t, pts in series.items()}


def _loglog(series, xlabel, title, path, annotate=(), references=()):
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    if not series:   # every error is zero (a run against itself): nothing has a place on a log axis
        ax.text(0.5, 0.5, "every error is zero", transform=ax.transAxes, ha="center")
        ax.set_title(title, fontsize=10)
        _save(fig, path)
        return
    for k, (t, pts) in enumerate(sorted(series.items(), key=lambda kv: (kv[0] is None, kv[0] or 0.0))):
        style = dict(color="black", lw=2.0, ls="--") if t is None else dict(color=COLOURS[k % len(COLOURS)], lw=1.2)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o",
                label="mean over times" if t is None else "t = %g s" % t, **style)
    for label, pts, ls in references:
        ax.plot([p[0] for p in pts], [p[1] for p in pts], color="grey", lw=1.0, ls=ls, label=label)
    for (x, y), text in annotate:
        ax.annotate(text, (x, y), textcoords="offset points", xytext=(0, -14), ha="center", fontsize=8)
    for axis, scale in ((ax.xaxis, ax.set_xscale), (ax.yaxis, ax.set_yscale)):
        scale("log")
        _plain_log_labels(axis)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("approximate average error (%)")
    ax.margins(x=0.12, y=0.1)   # room for the dr labels at both ends
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", lw=0.4, alpha=0.5)
    ax.legend(fontsize=8)
    _save(fig, path)


def _plain_log_labels(axis):
    """Tick labels as plain numbers (0.006, not 6x10^-3); minor ticks labelled when under a decade shows."""
    lo, hi = axis.get_view_interval()
    axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: "%g" % v))
    narrow = hi < 10.0 * lo
    axis.set_minor_formatter(ticker.FuncFormatter(lambda v, _: "%g" % v if narrow else ""))


def _overall(series):
    return series.get(None) or next(iter(series.values()), [])


def error_vs_dr(norm_rows, path):
    """Error against dr (log-log), with slopes 1 and 2 through the finest point of the mean."""
    series = _by_time(norm_rows, lambda r: r["dr_m"])
    mean = _overall(series)
    refs = []
    if len(mean) > 1:
        x0, y0 = mean[0]
        refs = [("slope %d" % p, [(x, y0 * (x / x0) ** p) for x, _ in mean], ls) for p, ls in ((1, ":"), (2, "-."))]
    _loglog(series, "dr (m)", "error against particle spacing", path, references=refs)


def error_vs_wall_time(norm_rows, wall_by_run, path):
    """Error against the wall time of each run (log-log), each point of the mean labelled with its dr."""
    series = _by_time(norm_rows, lambda r: wall_by_run[r["run"]])
    dr_of = {wall_by_run[r["run"]]: r["dr_m"] for r in norm_rows}
    labels = [((x, y), "dr = %g m" % dr_of[x]) for x, y in _overall(series)]
    _loglog(series, "wall time (s, summary.json wall_seconds)", "what accuracy costs", path, annotate=labels)
