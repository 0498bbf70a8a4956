"""Shared code of the sedsph ParaView states (pvstate/*.py): arguments, the run, the time, checks, saving.

Every option --foo-bar of a state can also come from the environment variable SEDSPH_FOO_BAR (the command
line wins), which is how the GUI (`paraview --script=pvstate/X.py`, which passes no arguments) gets the run
directory: SEDSPH_RUN. Data are read through the builtin session (pvbatch, pvpython, the GUI's default).
"""
import argparse
import math
import os
import sys

from paraview import simple as pv

PVSTATE_DIR = os.path.dirname(os.path.abspath(__file__))
REPO_DIR = os.path.dirname(PVSTATE_DIR)
sys.path.insert(0, os.path.join(REPO_DIR, "scripts"))
from sedsph_study import StudyError, runinfo  # noqa: E402  (standard-library modules shared with the study)

# The GUI runs a --script with sys.argv == ['']: no arguments, no exit on error, no screenshot by default.
GUI = not (sys.argv and sys.argv[0])


def fail(message):
    """Stops the state: exit status 1 and the message on stderr (in the GUI: an error in the Output window)."""
    if GUI:
        raise RuntimeError("pvstate: " + message)
    raise SystemExit("pvstate: " + message)


def parse_args(description, add_options=None):
    """The common options (run, --time, --time-origin, --out, --size, --bounds), then the state's own."""
    p = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("run", nargs="?", help="run directory (holding particles.pvd); env SEDSPH_RUN")
    p.add_argument("--time", type=float, help="time to show, s, on the clock of --time-origin "
                   "(default: the state's, usually the last frame)")
    p.add_argument("--time-origin", default="0", help="seconds or a summary.json event, e.g. overtopping_start")
    p.add_argument("--out", help="write the view(s) to this PNG (required outside the GUI)")
    p.add_argument("--size", default="1600", help="image width in pixels, or WxH (default 1600, height to fit)")
    p.add_argument("--bounds", help="region shown, m: XMIN,XMAX,ZMIN,ZMAX (default: the particles)")
    if add_options:
        add_options(p)
    for action in p._actions:   # environment defaults: --foo-bar <- SEDSPH_FOO_BAR
        env = "SEDSPH_" + action.dest.upper()
        if action.dest != "help" and env in os.environ:
            try:
                action.default = action.type(os.environ[env]) if action.type else os.environ[env]
            except ValueError:
                fail("%s=%r: not a number" % (env, os.environ[env]))
    args = p.parse_args([] if GUI else sys.argv[1:])
    if not args.run:
        fail("no run directory: give it as the first argument or in SEDSPH_RUN")
    if not args.out and not GUI:
        fail("no --out FILE.png (or SEDSPH_OUT): pvbatch and pvpython have no window to show the view in")
    return args


def choices(spec, valid, option):
    """A comma list of names, each one of valid; fails naming the option and the valid names."""
    items = [s.strip() for s in spec.split(",") if s.strip()]
    bad = [i for i in items if i not in valid] or ([] if items else ["(none)"])
    if bad:
        fail("%s: unknown '%s'; valid: %s" % (option, bad[0], ", ".join(valid)))
    return items


class Run:
    """A run directory: its particles.pvd reader, summary.json and the frame chosen for the state."""

    def __init__(self, path):
        self.dir = os.path.abspath(path)
        self.pvd = os.path.join(self.dir, "particles.pvd")
        if not os.path.isdir(self.dir):
            fail("%s: no such run directory" % path)
        if not os.path.isfile(self.pvd):
            fail("%s: no particles.pvd, not a sedsph run directory (docs/output-format.md)" % path)
        try:
            self.summary = runinfo.read_summary(self.dir)
        except StudyError as e:
            fail(str(e))
        self.reader, self.times = open_pvd(self.pvd, os.path.basename(self.dir))
        if not self.times:
            fail("%s lists no frame" % self.pvd)
        self.name = os.path.basename(self.dir)

    def origin_seconds(self, spec):
        try:
            return runinfo.time_origin_seconds(spec, self.summary, self.dir + " (--time-origin)")
        except StudyError as e:
            fail(str(e))

    def frame_time(self, t):
        """The frame time nearest to run-clock time t, if within half an output interval, else fail."""
        best = min(self.times, key=lambda s: abs(s - t))
        gaps = sorted(b - a for a, b in zip(self.times, self.times[1:]) if b > a)
        half = 0.5 * gaps[len(gaps) // 2] if gaps else 0.0
        if abs(best - t) > half + 1e-9:
            fail("%s: no frame at t = %g s (run clock); frames cover %g to %g s"
                 % (self.pvd, t, self.times[0], self.times[-1]))
        return best

    def select(self, args, default_time=None):
        """Sets the animation time to the requested frame and checks the reader found particles there."""
        origin = self.origin_seconds(args.time_origin)
        wanted = args.time if args.time is not None else default_time
        run_time = self.times[-1] if wanted is None else wanted + origin
        self.time = self.frame_time(run_time)
        self.shown_time = self.time - origin
        self.origin_spec = args.time_origin
        pv.GetAnimationScene().AnimationTime = self.time
        self.points = require_points(self.reader, "%s at t = %g s" % (self.pvd, self.time), self.time)
        print("pvstate: %s t = %g s (run clock %g s): points: %d" % (self.dir, self.shown_time, self.time,
                                                                     self.points))
        self.args, self.bounds = args, bounds_of(self, args)
        self.source = self.crop(self.reader)   # what the states show
        return self

    def crop(self, source):
        return cropped(source, self.args, self.bounds)

    def data(self):
        """The frame as a VTK object (builtin session), for field data and array checks."""
        return self.reader.GetClientSideObject().GetOutputDataObject(0)

    def point_arrays(self):
        return list(self.reader.PointData.keys())

    def require_array(self, name, hint=""):
        if name not in self.point_arrays():
            fail("%s has no point array '%s'%s; arrays: %s" % (self.pvd, name, hint, ", ".join(self.point_arrays())))

    def field_strings(self, name):
        arr = self.data().GetFieldData().GetAbstractArray(name)
        if arr is None:
            fail("%s: field data '%s' missing (docs/output-format.md)" % (self.pvd, name))
        return [arr.GetValue(i) for i in range(arr.GetNumberOfValues())]

    def field_number(self, name):
        arr = self.data().GetFieldData().GetArray(name)
        if arr is None:
            fail("%s: field data '%s' missing (docs/output-format.md)" % (self.pvd, name))
        return arr.GetValue(0)

    def caption(self):
        clock = "" if self.shown_time == self.time else " after %s (run clock %.3f s)" % (self.origin_spec, self.time)
        return "%s   t = %.3f s%s" % (self.name, self.shown_time, clock)


def bounds_of(run, args):
    """XMIN, XMAX, ZMIN, ZMAX: --bounds, else the particles of the frame shown."""
    if args.bounds:
        try:
            b = [float(v) for v in args.bounds.split(",")]
        except ValueError:
            b = []
        if len(b) != 4 or b[0] >= b[1] or b[2] >= b[3]:
            fail("--bounds %r: give XMIN,XMAX,ZMIN,ZMAX in m with XMIN < XMAX and ZMIN < ZMAX" % args.bounds)
        return b
    b = run.reader.GetDataInformation().GetBounds()
    return [b[0], b[1], b[4], b[5]]


def cropped(source, args, bounds):
    """The part of source inside --bounds (particles, curves and points alike; the view shows more than
    the bounds beside the legend), or source itself without --bounds."""
    if not args.bounds:
        return source
    clip = pv.Clip(Input=source, ClipType="Box")
    clip.ClipType.UseReferenceBounds = 0
    clip.ClipType.Position = [bounds[0], -1.0, bounds[2]]
    clip.ClipType.Length = [bounds[1] - bounds[0], 2.0, bounds[3] - bounds[2]]
    clip.Invert = 1   # keep the inside
    return clip


def open_pvd(path, name=None):
    """A PVD reader and its times; the animation scene learns them (the GUI's time controls)."""
    reader = pv.PVDReader(registrationName=name or os.path.basename(path), FileName=path)
    pv.GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
    steps = reader.TimestepValues
    return reader, (list(steps) if hasattr(steps, "__len__") else [steps])


def pvd_times(path):
    """The timestep values a .pvd lists, read from its XML (no reader needed)."""
    import xml.etree.ElementTree as ET
    try:
        return sorted(float(d.get("timestep")) for d in ET.parse(path).getroot().iter("DataSet"))
    except (OSError, ET.ParseError, TypeError, ValueError) as e:
        fail("%s: not a readable .pvd collection (%s)" % (path, e))


def require_points(source, what, time=None):
    if time is not None:
        source.UpdatePipeline(time)
    n = source.GetDataInformation().GetNumberOfPoints()
    if n <= 0:
        fail("%s: the reader found no points (missing or empty data file?)" % what)
    return n


def image_size(args, bounds, rows=1):
    """WxH from --size; a bare width gets the height that fits the bounds' aspect (each of `rows` views)."""
    try:
        parts = [int(v) for v in str(args.size).lower().split("x")]
    except ValueError:
        parts = []
    if not parts or len(parts) > 2 or min(parts) < 200:
        fail("--size %r: give a width or WxH in pixels, each >= 200" % args.size)
    if len(parts) == 2:
        return parts
    width = parts[0]
    aspect = (bounds[1] - bounds[0]) / max(bounds[3] - bounds[2], 1e-9)
    # 80 % of the width for the data, the rest for the legend; 170 px per view for the axes and the caption.
    height = int(math.ceil(0.8 * width / aspect)) + 170
    return [width, rows * min(max(height, 300), 1200)]


def save(run, view_or_layout, args, size):
    """Shows the run's frame time and writes the PNG (unless in the GUI without --out), checking it."""
    pv.GetAnimationScene().AnimationTime = run.time
    if not args.out:
        pv.Render()
        return
    out = os.path.abspath(args.out)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    pv.SaveScreenshot(out, view_or_layout, ImageResolution=size, TransparentBackground=0)
    if not os.path.isfile(out) or os.path.getsize(out) == 0:
        fail("%s: the screenshot was not written" % out)
    print("pvstate: wrote %s (%dx%d)" % (out, size[0], size[1]))
