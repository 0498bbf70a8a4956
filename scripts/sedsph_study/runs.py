"""What each run of a study needs (nothing, a fresh start, a resume) and running sph-solve for it.

A run whose summary.json says "complete" (and reached the study's end time) is never redone; a run dir with
a checkpoint but not complete is resumed with `sph-solve SCENE --restart DIR`; one that never wrote a
checkpoint starts again. The solver runs with the repository root as working directory, so summary.json
records the scene path relative to it.
"""
import ctypes
import glob
import os
import signal
import subprocess
import sys

from . import REPO_DIR, StudyError, runinfo

COMPLETE, FRESH, RESUME, EXTEND, RESTART = "complete", "fresh", "resume", "extend", "restart"
EXIT_MEANING = {2: "bad input", 3: "the run went unstable (see DIR/failure/diagnosis.txt)", 4: "an I/O failure",
                5: "stopped by a signal, with a checkpoint that the next study run resumes"}
END_TOLERANCE_S = 1e-9
PROGRESS_S = 30   # seconds between the solver's progress lines in the study log


def repo_relative(path):
    rel = os.path.relpath(path, REPO_DIR)
    return path if rel.startswith("..") else rel


def _same_scene(recorded, scene):
    """summary.json 'scene' as written by sph-solve run from the repository root (or an absolute path)."""
    if not recorded:
        return True
    full = recorded if os.path.isabs(recorded) else os.path.join(REPO_DIR, recorded)
    return os.path.realpath(full) == os.path.realpath(scene)


def plan(run):
    """(action, why) for one run; raises StudyError when the directory holds something else."""
    path = run.path
    if not os.path.isdir(path) or not os.listdir(path):
        return FRESH, "not started"
    summary = runinfo.read_summary(path)
    checkpoints = glob.glob(os.path.join(path, "checkpoint", "*.bin"))
    if summary is None:
        if checkpoints:
            return RESUME, "checkpoints but no summary.json"
        if os.path.exists(os.path.join(path, "log.txt")) or os.path.isdir(os.path.join(path, "frames")):
            return RESTART, "started but never checkpointed"
        raise StudyError("%s exists and is not a sedsph run directory (no summary.json, log.txt or frames/); "
                         "move it away or change the run's dir in the study file" % path)
    if not _same_scene(summary.get("scene"), run.scene):
        raise StudyError("%s holds a run of scene %s (summary.json 'scene'), the study lists %s; remove the "
                         "directory or give this run another dir"
                         % (path, summary.get("scene"), repo_relative(run.scene)))
    status = summary.get("status")
    if status == "complete":
        reached = summary.get("time", summary.get("time_end", 0.0))
        if run.end is not None and reached < run.end - END_TOLERANCE_S:
            return EXTEND, "complete to %g s, the study asks for %g s" % (reached, run.end)
        return COMPLETE, "complete (t = %g s, %g wall s)" % (reached, summary.get("wall_seconds", 0.0))
    if status == "failed" and str(summary.get("failure", "")).startswith("I/O failure") and checkpoints:
        # A full disk or the like (sph-solve exit 4): every listed frame is whole and the last checkpoint
        # continues the run to the same bytes.
        return RESUME, "stopped by an I/O failure at t = %g s; resuming from its checkpoint" % summary.get("time", 0.0)
    if status == "failed":
        raise StudyError("%s failed (summary.json status 'failed'%s); see %s; remove the directory to run it "
                         "again" % (path, ": " + summary["failure"] if summary.get("failure") else "",
                                    os.path.join(path, "failure", "diagnosis.txt")))
    if checkpoints:
        return RESUME, "interrupted at t = %g s of %g s" % (summary.get("time", 0.0), summary.get("time_end", 0.0))
    return RESTART, "status %r without a checkpoint" % status


def command(run, action, sph_solve, threads):
    scene = repo_relative(run.scene)
    cmd = [sph_solve, scene, "--progress", str(PROGRESS_S)]
    if threads is not None:   # otherwise the solver chooses (and changes its choice when the machine gets busy)
        cmd += ["--threads", str(threads)]
    if action in (RESUME, EXTEND):
        cmd += ["--restart", run.path]
    else:
        cmd += ["--out", run.path] + (["--overwrite"] if action == RESTART else [])
    if run.end is not None:
        cmd += ["--end", repr(float(run.end))]
    return cmd


def _die_with_parent():
    """In the child: SIGTERM when the study process dies, even by SIGKILL (Linux prctl PR_SET_PDEATHSIG)."""
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)
    except OSError:
        pass


def execute(run, action, sph_solve, threads, log=print):
    """Runs sph-solve for one run, its output on our stdout; a signal to the study stops the solver too."""
    cmd = command(run, action, sph_solve, threads)
    log("study: %s: %s" % (run.name, " ".join(cmd)))
    sys.stdout.flush()
    child = subprocess.Popen(cmd, cwd=REPO_DIR, preexec_fn=_die_with_parent)
    try:
        code = child.wait()
    except BaseException:   # SIGTERM/SIGINT/SIGHUP of the study (see cli.py): stop the solver, then go
        child.terminate()
        child.wait()
        raise
    if code != 0:
        meaning = EXIT_MEANING.get(code, "signal %d" % -code if code < 0 else "exit %d" % code)
        raise StudyError("sph-solve for %s stopped: %s (exit %d); its log: %s" % (
            run.name, meaning.replace("DIR", run.path), code, os.path.join(run.path, "log.txt")))
