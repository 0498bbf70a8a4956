"""The extracted bed / free-surface curves and the measured points over the particles (Figs 5, 7).

  xvfb-run -a pvbatch pvstate/profiles.py RUN --time T --out profiles.png [--curves free-surface]
          [--experiment cases/dam_break_wet/experiment] [--time-origin overtopping_start]
  SEDSPH_RUN=RUN SEDSPH_TIME=T paraview --script=pvstate/profiles.py

The curves are the VTP series that extract-profile writes (RUN/extract/<curve>.pvd, on the run's clock); the
points are the sedsph experiment CSV files (docs/extract.md) of the curve's kind at the time shown.
"""
import glob
import os
import sys

# This folder, for the shared modules: the GUI runs a --script without __file__ but names it on its command line.
_script = globals().get("__file__") or next((a[9:] for a in open("/proc/self/cmdline").read().split("\0")
                                             if a.startswith("--script=")), "pvstate/profiles.py")
sys.path.insert(0, os.environ.get("SEDSPH_PVSTATE", os.path.dirname(os.path.abspath(_script))))
from paraview import simple as pv  # noqa: E402

import phases  # noqa: E402
import pv_look  # noqa: E402
import sedsph_pv  # noqa: E402
from sedsph_study import StudyError, experiment, runinfo  # noqa: E402

CURVE_COLOUR = pv_look.BLACK
POINT_COLOUR = [1.0, 0.5, 0.0]


def add_options(p):
    p.add_argument("--curves", help="comma list of curve names (bed, free-surface, interface: "
                   "RUN/extract/<name>.pvd) or .pvd paths; default: every .pvd in RUN/extract")
    p.add_argument("--experiment", help="directory of sedsph experiment CSV files "
                   "(default: cases/<case>/experiment of this repository, if it holds any; 'none' for no points)")


def curve_files(run, spec):
    """[(kind or None, path)]: the named curves, or every .pvd in RUN/extract."""
    extract_dir = os.path.join(run.dir, "extract")
    if not spec:
        paths = sorted(glob.glob(os.path.join(extract_dir, "*.pvd")))
        if not paths:
            sedsph_pv.fail("%s: no extracted curve (.pvd); make one with: extract-profile %s --curve bed|"
                           "free-surface --times ..." % (extract_dir, run.dir))
    else:
        paths = []
        for item in (s.strip() for s in spec.split(",") if s.strip()):
            candidates = [item] if item.endswith(".pvd") else [
                os.path.join(extract_dir, item + ".pvd"), os.path.join(extract_dir, item.replace("-", "_") + ".pvd")]
            found = [c for c in candidates if os.path.isfile(c)]
            if not found:
                sedsph_pv.fail("--curves %s: no %s; curves present: %s" % (item, " or ".join(candidates), ", ".join(
                    os.path.basename(p) for p in sorted(glob.glob(os.path.join(extract_dir, "*.pvd")))) or "none"))
            paths.append(found[0])
    kinds = [os.path.basename(p)[:-4].replace("_", "-") for p in paths]
    return [(k if k in experiment.CURVES else None, p) for k, p in zip(kinds, paths)]


def show_curve(run, view, path):
    """One extracted curve at the frame shown; fails when extract-profile did not write that time."""
    reader, steps = sedsph_pv.open_pvd(path)
    if not any(abs(s - run.time) <= runinfo.TIME_MATCH_S for s in steps):
        sedsph_pv.fail("%s has no curve at run-clock t = %g s; it holds %s; extract it with extract-profile "
                       "%s --curve ... --times ..." % (path, run.time, ", ".join("%g" % s for s in steps), run.dir))
    sedsph_pv.require_points(reader, "%s at t = %g s" % (path, run.time), run.time)
    d = pv.Show(run.crop(reader), view)
    d.SetRepresentationType("Surface")
    d.ColorArrayName = ["POINTS", ""]
    d.AmbientColor = d.DiffuseColor = CURVE_COLOUR
    d.LineWidth = 3.0
    return reader


def experiment_dir(run, args):
    if args.experiment:
        return None if args.experiment == "none" else args.experiment
    case = (run.summary or {}).get("case") or run.field_strings("case")[0]
    default = os.path.join(sedsph_pv.REPO_DIR, "cases", case, "experiment")
    has_files = os.path.isdir(default) and any(experiment.is_experiment_file(p) for p in glob.glob(
        os.path.join(default, "*.csv")))
    return default if has_files else None   # the default may hold no measurement yet: then none


def show_points(run, view, measurements):
    """The measured points as discs (a vtkPolyData fed through a TrivialProducer)."""
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    pts, verts = vtkPoints(), vtkCellArray()
    for m in measurements:
        for x, z in zip(m.x, m.z):
            verts.InsertNextCell(1)
            verts.InsertCellPoint(pts.InsertNextPoint(x, -1e-3, z))   # just in front of the particles
    poly = vtkPolyData()
    poly.SetPoints(pts)
    poly.SetVerts(verts)
    src = pv.TrivialProducer(registrationName="experiment")
    src.GetClientSideObject().SetOutput(poly)
    d = pv.Show(run.crop(src), view)
    d.SetRepresentationType("Points")
    d.ColorArrayName = ["POINTS", ""]
    d.AmbientColor = d.DiffuseColor = POINT_COLOUR
    d.PointSize, d.RenderPointsAsSpheres = 9.0, 1


def main():
    args = sedsph_pv.parse_args(__doc__, add_options)
    run = sedsph_pv.Run(args.run)
    curves = curve_files(run, args.curves)
    first = min(steps for _, path in curves for steps in sedsph_pv.pvd_times(path))
    run.select(args, default_time=first - run.origin_seconds(args.time_origin))
    directory = experiment_dir(run, args)
    try:
        ms = experiment.load_directory(directory) if directory else []
        found = [m for kind, _ in curves if kind for m in runinfo.measurements_at(
            ms, kind, run.shown_time, args.time_origin, run.summary, run.dir)]
    except StudyError as e:
        sedsph_pv.fail(str(e))
    measured = ", ".join(m.name for m in found) or "no measurement of these curves at this time"
    print("pvstate: experiment %s: %s" % (directory or "none", measured))
    title = "computed (black): %s   measured (orange): %s" % (
        ", ".join(os.path.basename(p) for _, p in curves), measured)

    def view(bounds, size, _):
        v = pv_look.particle_view(run, bounds, size, title)
        phases.show_phases(run, v)
        for _, path in curves:
            show_curve(run, v, path)
        if found:
            show_points(run, v, found)
        return v

    pv_look.render_views(run, args, [None], view)


if __name__ == "__main__":
    main()
