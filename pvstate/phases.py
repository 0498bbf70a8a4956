"""Particles coloured by phase, walls grey, categorical legend from the field data phase_names (Figs 3, 4).

  xvfb-run -a pvbatch pvstate/phases.py RUN --time T --out phases.png
  SEDSPH_RUN=RUN SEDSPH_TIME=T paraview --script=pvstate/phases.py
"""
import os
import sys

# This folder, for the shared modules: the GUI runs a --script without __file__ but names it on its command line.
_script = globals().get("__file__") or next((a[9:] for a in open("/proc/self/cmdline").read().split("\0")
                                             if a.startswith("--script=")), "pvstate/phases.py")
sys.path.insert(0, os.environ.get("SEDSPH_PVSTATE", os.path.dirname(os.path.abspath(_script))))
import pv_look  # noqa: E402
import sedsph_pv  # noqa: E402


def phase_legend(run, display, view):
    """The categorical legend: every phase present in the frame, then the walls."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    names = run.field_strings("phase_names")
    present = set(int(v) for v in vtk_to_numpy(run.data().GetPointData().GetArray("phase")))
    entries = [(i, n, pv_look.phase_colour(n, i)) for i, n in enumerate(names) if i in present]
    entries.append((-1, "wall", pv_look.WALL_GREY))
    return pv_look.categorical(display, view, "phase", entries, "phase")


def show_phases(run, view):
    run.require_array("phase", " (the scene's [output] fields must list it)")
    display = pv_look.show_particles(run.source, view, run.field_number("dr"))
    phase_legend(run, display, view)
    return display


def main():
    args = sedsph_pv.parse_args(__doc__)
    run = sedsph_pv.Run(args.run).select(args)

    def view(bounds, size, _):
        v = pv_look.particle_view(run, bounds, size)
        show_phases(run, v)
        return v

    pv_look.render_views(run, args, [None], view)


if __name__ == "__main__":
    main()
