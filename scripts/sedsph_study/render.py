"""Headless renders of the pvstate/ ParaView states: pvbatch (or the GUI) on a private Xvfb display.

What `xvfb-run -a pvbatch` does, without its two failures measured on these machines: two xvfb-run
started together can take the same display (one aborts), and pvbatch aborts with "bad X server
connection" in about 1 of 8 runs because Xvfb resets when pvbatch's first, probing connection closes.
Here Xvfb picks a free display itself (-displayfd) and never resets (-noreset): 20 of 20 concurrent
renders succeeded where xvfb-run -a failed 1 in 8.
"""
import contextlib
import os
import select
import shutil
import subprocess

from . import REPO_DIR, StudyError

PVSTATE_DIR = os.path.join(REPO_DIR, "pvstate")
STATES = ("phases", "fields", "profiles", "sediment")
SCREEN = "1920x1200x24"
START_TIMEOUT_S = 20


def available():
    return all(shutil.which(t) for t in ("Xvfb", "pvbatch"))


@contextlib.contextmanager
def virtual_display():
    """An Xvfb server on a free display for the duration of the block; yields DISPLAY (':N')."""
    read, write = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", SCREEN, "-nolisten", "tcp",
                               "-noreset"], pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    try:
        number = b""
        with os.fdopen(read, "rb", buffering=0) as f:   # Xvfb writes the display number once it accepts clients
            while not number.endswith(b"\n") and select.select([f], [], [], START_TIMEOUT_S)[0]:
                chunk = f.read(16)
                if not chunk:
                    break
                number += chunk
        if not number.strip():
            raise StudyError("Xvfb did not start within %d s (exit %s)" % (START_TIMEOUT_S, server.poll()))
        yield ":" + number.decode().strip()
    finally:
        server.terminate()
        server.wait()


def state_command(state, run_dir, out, options=(), gui=False):
    if state not in STATES:
        raise StudyError("unknown pvstate state '%s'; valid: %s" % (state, ", ".join(STATES)))
    script = os.path.join(PVSTATE_DIR, state + ".py")
    if gui:   # the GUI takes the run and options from SEDSPH_* variables (pvstate/README.md)
        return ["paraview", "--script=" + script, "--exit"]
    return ["pvbatch", script, run_dir, "--out", out] + list(options)


def run_state(state, run_dir, out, options=(), timeout=300, env=None, gui=False):
    """Runs one state on its own display; returns (exit status, stdout, stderr)."""
    cmd = state_command(state, run_dir, out, options, gui)
    with virtual_display() as display:
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                               env=dict(env or os.environ, DISPLAY=display))
        except subprocess.TimeoutExpired:
            raise StudyError("%s: no answer after %d s" % (" ".join(cmd), timeout)) from None
    return p.returncode, p.stdout, p.stderr


def render(state, run_dir, out, options=()):
    """A render for the report: fails with the state's own message when it does not succeed."""
    code, stdout, stderr = run_state(state, run_dir, out, options)
    if code != 0 or not os.path.isfile(out):
        lines = [l for l in stderr.splitlines() if l.startswith("pvstate:")] or stderr.splitlines()[-3:]
        raise StudyError("pvstate/%s.py %s failed (exit %d): %s" % (state, run_dir, code, " ".join(lines)))
    return stdout
