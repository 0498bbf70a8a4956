"""Renders one pvstate state headless and checks the result (ctest label pvstate; /usr/bin/python3).

  check_render.py STATE RUN OUT.png [--expect ok|fail|blank] [--message REGEX] [--gui] [-- STATE OPTIONS]

--expect ok (default): exit 0, the state's line "points: N" with N > 0, and the PNG holds at least
MIN_FRACTION of non-background pixels. --expect fail: non-zero exit, stderr matching --message, no PNG.
--expect blank: the state succeeds but the PNG is background only (below MIN_FRACTION): the negative
control showing the pixel check rejects a render without particles. --gui: the state runs in the ParaView
GUI (paraview --script ... --exit) with SEDSPH_RUN, SEDSPH_OUT and SEDSPH_* options from the environment.
"""
import argparse
import os
import re
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(HERE)), "scripts"))
from sedsph_study import render  # noqa: E402
from pngcheck import MIN_FRACTION, non_background_fraction  # noqa: E402


def gui_environment(run, out, options):
    """SEDSPH_* from '--name value' pairs; a fresh settings dir without the welcome dialog, which is modal
    and would wait for a click before the script runs."""
    env = dict(os.environ, SEDSPH_RUN=run, SEDSPH_OUT=out)
    for name, value in zip(options[::2], options[1::2]):
        env["SEDSPH_" + name.lstrip("-").replace("-", "_").upper()] = value
    config = tempfile.mkdtemp(prefix="sedsph-pv-config-")
    os.makedirs(os.path.join(config, "ParaView"))
    with open(os.path.join(config, "ParaView", "ParaView5.11.0.ini"), "w") as f:
        f.write("[General]\nGeneralSettings.ShowWelcomeDialog=0\n")
    env["XDG_CONFIG_HOME"] = config
    return env


def main():
    p = argparse.ArgumentParser()
    p.add_argument("state", choices=render.STATES)
    p.add_argument("run")
    p.add_argument("out")
    p.add_argument("--expect", choices=("ok", "fail", "blank"), default="ok")
    p.add_argument("--message", default=".", help="regex the stderr of a failure must match")
    p.add_argument("--gui", action="store_true")
    argv = sys.argv[1:]
    cut = argv.index("--") if "--" in argv else len(argv)
    a = p.parse_args(argv[:cut])
    a.options = argv[cut + 1:]
    if os.path.exists(a.out):
        os.remove(a.out)
    env = gui_environment(a.run, a.out, a.options) if a.gui else None
    try:
        code, out, err = render.run_state(a.state, a.run, a.out, a.options, env=env, gui=a.gui)
    finally:
        if env:
            shutil.rmtree(env["XDG_CONFIG_HOME"], ignore_errors=True)
    sys.stdout.write(out)
    sys.stderr.write(err)
    problems = []
    if a.expect == "fail":
        if code == 0:
            problems.append("the state succeeded (exit 0) but should have failed")
        if not re.search(a.message, err):
            problems.append("stderr does not match %r" % a.message)
        if os.path.exists(a.out):
            problems.append("a PNG was written although the state failed: " + a.out)
    else:
        points = [int(n) for n in re.findall(r"points: (\d+)", out)]
        if code != 0:
            problems.append("exit status %d" % code)
        if not points or min(points) <= 0:
            problems.append("no 'points: N' line with N > 0: the reader found no particles")
        if not os.path.isfile(a.out) or os.path.getsize(a.out) == 0:
            problems.append("no PNG (or an empty one) at " + a.out)
        else:
            fraction = non_background_fraction(a.out)
            print("check_render: %s: %.4f of the pixels are not background (threshold %.2f)"
                  % (a.out, fraction, MIN_FRACTION))
            if a.expect == "ok" and fraction < MIN_FRACTION:
                problems.append("the PNG is (nearly) background only: %.4f < %.2f" % (fraction, MIN_FRACTION))
            if a.expect == "blank" and fraction >= MIN_FRACTION:
                problems.append("a view without particles passed the pixel check (%.4f)" % fraction)
    for problem in problems:
        print("check_render: FAIL: " + problem, file=sys.stderr)
    print("check_render: %s %s: %s" % (a.state, a.expect, "FAIL" if problems else "ok"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
