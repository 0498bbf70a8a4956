"""scripts/study STUDY.toml [--background] [--threads N] [--report-only] [--status] [--stop] ...

Runs what is missing of a study (one run at a time), extracts the curves, builds the tables, the plots and
the report (docs/reports.md). Interrupted (Ctrl-C, kill, --stop), the same command resumes.
"""
import argparse
import os
import signal
import sys
import time

from . import REPO_DIR, StudyError, background, pipeline, report, runs, studyfile


class Interrupted(BaseException):
    """A signal asked the study to stop (after stopping its solver)."""


def _on_signal(number, _frame):
    raise Interrupted(number)


def parse(argv):
    p = argparse.ArgumentParser(prog="scripts/study", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("study", help="study file (TOML), e.g. cases/dam_break_wet/convergence.toml")
    p.add_argument("--background", action="store_true", help="detach (nohup), log to RUNS_ROOT/study.log")
    p.add_argument("--threads", type=int, default=None,
                   help="threads per solver run (default: the solver's own choice, all cores or one, whichever "
                        "it measures faster; the results are the same bytes)")
    p.add_argument("--report-only", action="store_true", help="run no solver: extract and report complete runs")
    p.add_argument("--status", action="store_true", help="where the study stands (runs, background process, log)")
    p.add_argument("--stop", action="store_true", help="stop the background study and its solver")
    p.add_argument("--build", default=os.environ.get("SEDSPH_BUILD_DIR", os.path.join(REPO_DIR, "build")),
                   help="build directory holding solver/sph-solve and extract/ (default: build, or SEDSPH_BUILD_DIR)")
    p.add_argument("--runs-root", help="directory of the run directories (default: the study's runs_root)")
    p.add_argument("--report", help="report directory (default: RUNS_ROOT/report)")
    p.add_argument("--no-render", action="store_true", help="no ParaView renders in the report")
    a = p.parse_args(argv)
    if a.threads is not None and a.threads < 1:
        p.error("--threads must be >= 1")
    return a


def solve(study, tools, threads, log):
    """Plans every run first (so a bad directory stops the study before any solver starts), then runs
    what is missing one at a time; returns the runs that failed."""
    planned = [(r,) + runs.plan(r) for r in study.runs]
    for run, action, why in planned:
        log("study: %-16s %-8s %s" % (run.name, action, why))
    failed = []
    for run, action, _ in planned:
        if action == runs.COMPLETE:
            continue
        t0 = time.time()
        try:
            runs.execute(run, action, tools["sph-solve"], threads, log)
        except StudyError as e:
            log("study: ERROR: %s" % e)
            failed.append(run.name)
            continue
        log("study: %s complete (%.0f s in this session)" % (run.name, time.time() - t0))
    return failed


def work(args, study, log):
    tools = pipeline.tools(args.build)
    if args.report_only:
        todo = [(r.name, why) for r in study.runs for action, why in [runs.plan(r)] if action != runs.COMPLETE]
        if todo:
            raise StudyError("--report-only, but these runs are not complete: %s; run the study without "
                             "--report-only" % "; ".join("%s (%s)" % t for t in todo))
    else:
        failed = solve(study, tools, args.threads, log)
        if failed:
            raise StudyError("runs not complete: %s (see above); no report written" % ", ".join(failed))
    for run in study.runs:
        pipeline.extract(study, run, tools["extract-profile"], log)
    if args.no_render:
        study.render = False
    report.build(study, tools, args.report or os.path.join(study.runs_root, "report"), log)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    args = parse(argv)
    sys.stdout.reconfigure(line_buffering=True)

    def log(line):
        print(line, flush=True)

    try:
        study = studyfile.load(args.study, args.runs_root)
        if args.status:
            background.status(study)
            return 0
        if args.stop:
            background.stop(study)
            return 0
        if args.background:
            pipeline.tools(args.build)   # fail here, not in the log, when the build is missing
            background.start(study, [a for a in argv if a != "--background"])
            return 0
        for s in (signal.SIGTERM, signal.SIGHUP, signal.SIGINT):
            signal.signal(s, _on_signal)
        background.acquire(study)
        try:
            work(args, study, log)
        finally:
            background.release(study)
    except StudyError as e:
        print("study: error: %s" % e, file=sys.stderr, flush=True)
        return 1
    except Interrupted as e:
        print("study: stopped by signal %d; run the same command again to resume" % e.args[0], file=sys.stderr)
        return 128 + e.args[0]
    log("study: done")
    return 0
