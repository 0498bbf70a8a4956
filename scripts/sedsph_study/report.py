"""The report folder of a study: extract-report's tables, the plots, renders, report.md and report.html.

Everything is written into REPORT.tmp-PID and renamed to REPORT only when complete, so a report folder is
never half-written; a failure removes the temporary folder and leaves the previous report as it was.
"""
import os
import shutil

from . import StudyError, experiment, page, pipeline, plots, render, results, runinfo, runs


def _t(time):
    return "t%g" % time


class Builder:
    def __init__(self, study, out):
        self.study, self.out = study, out
        self.summaries = {r.name: runinfo.read_summary(r.path) or {} for r in study.runs}
        self.measurements = experiment.load_directory(study.experiment) if study.experiment else []
        self.page = page.Page(study.title)

    def path(self, name):
        return os.path.join(self.out, name)

    def intro(self):
        s = self.study
        if s.description:
            self.page.para(s.description)
        reference = ("the measurements in `%s`" % runs.repo_relative(s.experiment) if s.experiment
                     else "the finest run (no experiment given): a convergence measure, not agreement with data"
                     if len(s.convergence) >= 2 else "nothing (one run, no measurement)")
        times = ", ".join("%g" % t for t in s.times)
        self.page.para("Study `%s` (`%s`): the %s curve at t = %s s (time origin %s) against %s; H_ref = %g m. "
                       "Runs in `%s`." % (s.name, runs.repo_relative(s.file), s.curve, times, s.time_origin,
                                          reference, s.reference_height, runs.repo_relative(s.runs_root)))
        self.page.para("Made by `scripts/study %s` from the run directories' summary.json and the extract "
                       "outputs only; run the same command again to refresh it." % runs.repo_relative(s.file))

    def runs_table(self, norm_rows):
        mean = {}
        for r in norm_rows:
            mean.setdefault(r["run"], []).append(r["error_pct"])
        rows = []
        for run in self.study.runs:
            s = self.summaries[run.name]
            errors = mean.get(run.path)
            rows.append([run.label, run.name, runs.repo_relative(run.scene), "%g" % s.get("dr", 0.0),
                         s.get("particles", {}).get("total", ""), s.get("steps", ""),
                         "%.1f" % s.get("wall_seconds", 0.0), s.get("threads", ""), "%g" % s.get("time", 0.0),
                         "%.2f" % (sum(errors) / len(errors)) if errors else "-"])
        self.page.heading(2, "Runs")
        self.page.table(["run", "dir", "scene", "dr (m)", "particles", "steps", "wall s", "threads", "t end (s)",
                         "mean error (%)"], rows)
        self.page.para("Wall time is summary.json `wall_seconds`: for a resumed run, the time of the work "
                       "that led to its final state (the solver carries it in its checkpoints), so work lost "
                       "after the last checkpoint of an interrupted session is not counted.")

    def error_table(self):
        caption, header, rows = results.table(self.path("table.csv"))
        header = ["time (s)" if h == "time_s" else h for h in header]   # as in table.md
        self.page.heading(2, "Error table (paper Table 1 layout)")
        self.page.table(header, rows, caption)
        self.page.links([("table.md", "table.md"), ("table.csv", "table.csv"), ("table.tex", "table.tex"),
                         ("norms.csv (L1, L2, Linf per time and run)", "norms.csv")])

    def cost(self, norm_rows):
        wall = {r.path: self.summaries[r.name].get("wall_seconds", 0.0) for r in self.study.runs}
        missing = sorted({r["run"] for r in norm_rows} - set(wall))
        if missing:
            raise StudyError("norms.csv names runs the study does not list: %s" % ", ".join(missing))
        plots.error_vs_dr(norm_rows, self.path("error_vs_dr.png"))
        plots.error_vs_wall_time(norm_rows, wall, self.path("error_vs_wall_time.png"))
        self.page.heading(2, "What accuracy costs")
        self.page.image("error_vs_dr.png", "Approximate average error (%) against dr, per time and their mean; "
                        "grey: slopes 1 and 2 through the finest run.")
        self.page.image("error_vs_wall_time.png", "Approximate average error (%) against the wall time of "
                        "each run (summary.json), per time and their mean.")

    def profiles(self):
        s = self.study
        finest = min(s.convergence, key=lambda r: self.summaries[r.name].get("dr", float("inf")))
        summary = self.summaries[finest.name]
        can_render = s.render and render.available()
        self.page.heading(2, "Profiles (paper Figs 5 and 7)")
        for time in s.times:
            name = "profiles_%s.png" % _t(time)
            found = plots.profiles(s, time, self.measurements, summary, self.path(name))
            self.page.image(name, "Computed %s envelopes of the runs%s at t = %g s." % (
                s.curve, " and the measured points" if found else " (no measurement at this time)", time))
            if can_render:
                shot = "render_%s.png" % _t(time)
                render.render("profiles", finest.path, self.path(shot), [
                    "--time", "%g" % time, "--time-origin", s.time_origin, "--curves", s.curve,
                    "--experiment", s.experiment or "none"])
                self.page.image(shot, "Particles of %s by phase and its extracted %s curve (black)%s at t = %g s "
                                "(pvstate/profiles.py)." % (finest.label, s.curve,
                                                            " with the measurements (orange)" if found else "", time))
        if s.render and not can_render:
            self.page.para("No particle renders: xvfb-run or pvbatch is not installed.")

    def variants(self):
        if not self.study.figures:
            return
        self.page.heading(2, "Variants (paper Figs 8 and 9)")
        summary = self.summaries[self.study.figures[0]["runs"][0].name]
        for fig in self.study.figures:
            name = "variants_%s.png" % fig["name"]
            plots.variants(self.study, fig, self.measurements, summary, self.path(name))
            self.page.image(name, "%s: %s envelopes of %s." % (fig["title"], self.study.curve,
                                                                ", ".join(r.label for r in fig["runs"])))

    def write(self):
        with open(self.path("report.md"), "w", encoding="utf-8") as f:
            f.write(page.markdown(self.page))
        with open(self.path("report.html"), "w", encoding="utf-8") as f:
            f.write(page.html_page(self.page))
        for b in self.page.blocks:   # every image the page names is there and not empty
            if b[0] == "image" and not os.path.getsize(self.path(b[1])):
                raise StudyError("%s is empty" % self.path(b[1]))


def build(study, tools, report_dir, log=print):
    """Writes the whole report into report_dir (replacing the previous one only once complete)."""
    final = os.path.abspath(report_dir)
    tmp = "%s.tmp-%d" % (final, os.getpid())
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    try:
        b = Builder(study, tmp)
        # An error needs a reference: measurements, or a finer run of the same model.
        comparable = bool(study.experiment) or len(study.convergence) >= 2
        norm_rows = []
        if comparable:
            measured = pipeline.measurements_for_table(study, b.measurements, b.summaries[study.convergence[0].name],
                                                       b.path("measurements")) if study.experiment else None
            pipeline.table(study, tools["extract-report"], tmp, measured)
            norm_rows = results.norms(b.path("norms.csv"))
        b.intro()
        b.runs_table(norm_rows)
        if comparable:
            b.error_table()
            b.cost(norm_rows)
        else:
            b.page.para("No error table: one run and no measurement to compare it with. Put digitised profiles in "
                        "the case's experiment/ folder (docs/extract.md) or run the full study of the case.")
        b.profiles()
        b.variants()
        b.write()
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    old = "%s.old-%d" % (final, os.getpid())
    if os.path.exists(final):
        os.rename(final, old)
    os.rename(tmp, final)
    shutil.rmtree(old, ignore_errors=True)
    log("study: report %s (report.md, report.html, %d files)" % (final, len(os.listdir(final))))
    return final
