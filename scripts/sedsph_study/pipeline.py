"""The extract tools for a study: extract-profile per run, extract-report for the table (docs/extract.md)."""
import os
import shutil
import subprocess

from . import StudyError, runinfo

TOOLS = {"sph-solve": "solver/sph-solve", "extract-profile": "extract/extract-profile",
         "extract-report": "extract/extract-report"}


def tools(build_dir):
    """The three executables of a build directory; fails naming what is missing and how to build it."""
    found = {}
    for name, rel in TOOLS.items():
        path = os.path.join(os.path.abspath(build_dir), rel)
        if not os.access(path, os.X_OK):
            raise StudyError("%s: no %s; build it with: cmake --build %s --target sph-solve extract-profile "
                             "extract-report (or give --build DIR)" % (path, name, build_dir))
        found[name] = path
    return found


def times_arg(times):
    return ",".join("%g" % t for t in times)


def curve_csv(run, curve):
    """Where extract-profile writes a run's envelope by default: RUN/extract/<curve>.csv."""
    return os.path.join(run.path, "extract", curve + ".csv")


def _call(cmd, what):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise StudyError("%s failed (exit %d): %s\n  command: %s"
                         % (what, p.returncode, p.stderr.strip(), " ".join(cmd)))
    return p.stdout


def extract(study, run, tool, log=print):
    """The study's curve of one run at every time it is needed, into RUN/extract/<curve>.{csv,pvd,...}."""
    times = study.times_of(run)
    if not times:
        log("study: %s: in neither the table nor a figure, nothing to extract" % run.name)
        return
    cmd = [tool, run.path, "--curve", study.curve, "--times", times_arg(times), "--time-origin", study.time_origin]
    for phase in study.phases:
        cmd += ["--phase", phase]
    _call(cmd, "extract-profile for " + run.name)
    log("study: %s: %s at t = %s s -> %s" % (run.name, study.curve, times_arg(times), curve_csv(run, study.curve)))


def measurements_for_table(study, measurements, summary, out_dir):
    """A directory of the measurements at the study's times, matched on the study's clock (its time
    origin, which may differ from the files'): the report keeps copies of exactly what it compared with."""
    chosen = [m for t in study.times for m in runinfo.measurements_at(
        measurements, study.curve, t, study.time_origin, summary, study.file)]
    if not chosen:
        raise StudyError("%s: no %s measurement at t = %s s in %s" % (
            study.file, study.curve, times_arg(study.times), study.experiment))
    os.makedirs(out_dir)
    for m in chosen:
        shutil.copyfile(m.path, os.path.join(out_dir, m.name))
    return out_dir


def table(study, tool, out_dir, experiment_dir=None):
    """extract-report over the convergence runs: table.md/.csv/.tex and norms.csv in out_dir."""
    cmd = [tool, "--runs"] + [r.path for r in study.convergence]
    if experiment_dir:
        cmd += ["--experiment", experiment_dir]
    cmd += ["--curve", study.curve, "--time-origin", study.time_origin, "--reference-height",
            repr(study.reference_height), "--times", times_arg(study.times), "--format", "md,csv,tex", "--out", out_dir]
    for phase in study.phases:
        cmd += ["--phase", phase]
    _call(cmd, "extract-report")
    return cmd
