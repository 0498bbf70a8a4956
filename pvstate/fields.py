"""Pressure and velocity magnitude of the fluid particles, walls grey, one view above the other (Fig 6).

  xvfb-run -a pvbatch pvstate/fields.py RUN --time T --out fields.png [--fields pressure,velocity]
  SEDSPH_RUN=RUN SEDSPH_TIME=T paraview --script=pvstate/fields.py
"""
import os
import sys

# This folder, for the shared modules: the GUI runs a --script without __file__ but names it on its command line.
_script = globals().get("__file__") or next((a[9:] for a in open("/proc/self/cmdline").read().split("\0")
                                             if a.startswith("--script=")), "pvstate/fields.py")
sys.path.insert(0, os.environ.get("SEDSPH_PVSTATE", os.path.dirname(os.path.abspath(_script))))
import pv_look  # noqa: E402
import sedsph_pv  # noqa: E402

# field -> (point array, component, legend title)
FIELDS = {
    "pressure": ("pressure", None, "pressure (Pa)"),
    "velocity": ("velocity", "Magnitude", "velocity magnitude (m/s)"),
    "density": ("density", None, "density (kg/m^3)"),
}


def add_options(p):
    p.add_argument("--fields", default="pressure,velocity",
                   help="comma list of the views, top to bottom; valid: " + ", ".join(FIELDS))


def field_view(run, bounds, size, material, walls, field):
    array, component, title = FIELDS[field]
    run.require_array(array, " (the scene's [output] fields must list it)")
    view = pv_look.particle_view(run, bounds, size, title)
    dr = run.field_number("dr")
    pv_look.show_particles(walls, view, dr, pv_look.WALL_GREY)
    pv_look.continuous(pv_look.show_particles(material, view, dr), view, array, title, component)
    return view


def main():
    args = sedsph_pv.parse_args(__doc__, add_options)
    fields = sedsph_pv.choices(args.fields, list(FIELDS), "--fields")
    run = sedsph_pv.Run(args.run).select(args)
    run.require_array("phase", " (needed to tell walls from fluid)")
    material, walls = pv_look.split_walls(run.source)
    sedsph_pv.require_points(material, "%s: fluid particles at t = %g s" % (run.pvd, run.time), run.time)
    pv_look.render_views(run, args, fields, lambda b, size, f: field_view(run, b, size, material, walls, f))


if __name__ == "__main__":
    main()
