"""The look shared by the sedsph ParaView states: 2D views of the x-z plane, particles, colours, legends."""
from paraview import simple as pv

from sedsph_pv import fail, image_size, save

WHITE, BLACK = [1.0, 1.0, 1.0], [0.0, 0.0, 0.0]
WALL_GREY = [0.55, 0.55, 0.55]
# The paper's colours where it names them (Fig 3: blue water, red PEO; Fig 4: brown sediment), then a palette.
PHASE_COLOURS = {"water": [0.12, 0.35, 0.85], "peo": [0.85, 0.15, 0.15], "sediment": [0.55, 0.35, 0.17]}
PALETTE = [[0.20, 0.63, 0.17], [1.00, 0.50, 0.00], [0.42, 0.24, 0.60], [0.09, 0.75, 0.81], [0.89, 0.47, 0.76]]


def phase_colour(name, index):
    return PHASE_COLOURS.get(name.lower(), PALETTE[index % len(PALETTE)])


def split_walls(source):
    """(material, walls): particles with a phase (fluid, sediment, buffer) and those without (phase -1)."""
    material = pv.Threshold(Input=source, Scalars=["POINTS", "phase"], LowerThreshold=-0.5,
                            UpperThreshold=1.0e9, ThresholdMethod="Between")
    walls = pv.Threshold(Input=source, Scalars=["POINTS", "phase"], LowerThreshold=-1.0e9,
                         UpperThreshold=-0.5, ThresholdMethod="Between")
    return material, walls


def particle_view(run, bounds, size, title=""):
    """A white 2D view of the x-z plane fitted to bounds, with axes in metres and the run/time caption."""
    view = pv.CreateView("RenderView")
    view.ViewSize = size
    view.UseColorPaletteForBackground = 0  # ParaView 5.11: before Background, or the palette wins
    view.Background = WHITE
    view.OrientationAxesVisibility = 0
    view.CameraParallelProjection = 1
    # The data take 76 % of the width, centred at 44 % (the legend is on the right), and leave 130 px for the
    # axes and the caption.
    half_height = 1.04 * max(0.5 * (bounds[3] - bounds[2]) * size[1] / max(size[1] - 130, 1),
                             0.5 * (bounds[1] - bounds[0]) / 0.76 * size[1] / size[0])
    world_width = 2.0 * half_height * size[0] / size[1]
    cx, cz = 0.5 * (bounds[0] + bounds[1]) + 0.06 * world_width, 0.5 * (bounds[2] + bounds[3])
    view.CameraFocalPoint = [cx, 0.0, cz]
    view.CameraPosition = [cx, -10.0, cz]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraParallelScale = half_height
    grid = view.AxesGrid
    grid.Visibility = 1
    grid.AxesToLabel = 1 | 4   # vtkGridAxesHelper MIN_X | MIN_Z: numbers below and left of the data only
    grid.UseCustomBounds = 1
    grid.CustomBounds = [bounds[0], bounds[1], 0.0, 0.0, bounds[2], bounds[3]]
    grid.XTitle, grid.ZTitle = "x (m)", "z (m)"
    for axis in "XYZ":
        for part in ("Title", "Label"):
            setattr(grid, axis + part + "Color", BLACK)
    caption = pv.Text(Text=run.caption() + ("   " + title if title else ""))
    shown = pv.Show(caption, view)
    shown.Color, shown.FontSize, shown.WindowLocation = BLACK, 14, "Upper Left Corner"
    return view


def show_particles(source, view, dr, colour=None):
    """Discs of diameter dr in world units (touching on the initial lattice)."""
    d = pv.Show(source, view)
    d.SetRepresentationType("Point Gaussian")
    d.ShaderPreset = "Plain circle"
    d.GaussianRadius = 0.5 * dr
    d.ScaleByArray = 0
    if colour is not None:
        d.ColorArrayName = ["POINTS", ""]
        d.AmbientColor = d.DiffuseColor = colour
    return d


def legend(display, view, lut, title):
    display.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = title, ""
    bar.TitleColor = bar.LabelColor = BLACK
    bar.TitleFontSize = bar.LabelFontSize = 14
    bar.WindowLocation = "Any Location"
    bar.Position = [0.88, 0.12]
    bar.ScalarBarLength = 0.7
    return bar


def categorical(display, view, array, entries, title):
    """Colours by an integer array with a categorical legend: entries = [(value, label, rgb), ...]."""
    pv.ColorBy(display, ("POINTS", array))
    lut = pv.GetColorTransferFunction(array + "_" + title.replace(" ", "_"))
    display.LookupTable = lut
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = [str(v) for e in entries for v in (e[0], e[1])]
    lut.IndexedColors = [c for e in entries for c in e[2]]
    return legend(display, view, lut, title)


def continuous(display, view, array, title, component=None, log=False, preset="Jet"):
    """Colours by a real array (a component or 'Magnitude'), range of the frame shown, optional log scale."""
    pv.ColorBy(display, ("POINTS", array, component) if component else ("POINTS", array))
    lut = pv.GetColorTransferFunction(array)
    display.LookupTable = lut
    lut.ApplyPreset(preset, True)
    display.RescaleTransferFunctionToDataRange(False, True)
    if log:
        rng = lut.RGBPoints[0], lut.RGBPoints[-4]
        lut.MapControlPointsToLogSpace()
        lut.UseLogScale = 1
        if rng[0] <= 0.0:
            fail("array '%s' has values <= 0 (%g); a log scale needs positive values" % (array, rng[0]))
    bar = legend(display, view, lut, title)
    bar.RangeLabelFormat = "%.4g"
    return bar


def stacked(views, size):
    """One layout with the views one above the other (for a single PNG of several fields)."""
    layout = pv.CreateLayout("sedsph")
    cells = [0]
    for k in range(len(views) - 1):   # split the last cell: 1/n for the first view, the rest below
        layout.SplitVertical(cells[-1], 1.0 / (len(views) - k))
        cells[-1:] = [2 * cells[-1] + 1, 2 * cells[-1] + 2]
    for view, cell in zip(views, cells):
        pv.AssignViewToLayout(view=view, layout=layout, hint=cell)
    layout.SetSize(size[0], size[1])
    return layout


def render_views(run, args, names, make_view):
    """make_view(bounds, size, name) for each name, one above the other in one image, then saved (or,
    in the GUI without --out, left on screen)."""
    size = image_size(args, run.bounds, rows=len(names))
    one = [size[0], size[1] // len(names)]
    save(run, stacked([make_view(run.bounds, one, n) for n in names], size), args, size)
