"""Is a PNG more than background? Shared by the pvstate and pipeline tests (/usr/bin/python3, matplotlib).

The background is the colour of the image's corner pixels (white for pvstate and matplotlib figures); a
pixel differing from it by more than 0.02 in any channel (5 of 255 levels, above PNG rounding) counts.

MIN_FRACTION, measured on the d38 dam break (dr = 4 mm, 1600 px wide): the decorations alone (caption,
axes, legend: the view moved off the particles with --bounds) cover 1.3 % (phases) to 1.7 % (fields) of
the image; a real render covers 6.9 % (phases at 0.281 s) to 8 % (profiles), the synthetic embankment
27 %. 4 % lies above twice the decorations and below 0.6 times the sparsest real render.

MIN_COLOURED, for the report's matplotlib plots, whose empty axes (frame, grey grid, labels) already cover
3.4 % of the image: the fraction of coloured pixels (max - min channel > 0.2; black, white and grey are
not). Empty axes have none; the sparsest plot of the tiny study (error against dr, two points per line)
has 0.89 %. 0.2 % is a quarter of that.
"""
import matplotlib.image
import numpy

MIN_FRACTION = 0.04
MIN_COLOURED = 0.002
TOLERANCE = 0.02
SATURATION = 0.2


def _rgb(path):
    rgb = matplotlib.image.imread(path)[..., :3].astype(float)
    return rgb / 255.0 if rgb.max() > 1.0 else rgb   # 8-bit images read as integers


def coloured_fraction(path):
    rgb = _rgb(path)
    return float(((rgb.max(axis=-1) - rgb.min(axis=-1)) > SATURATION).mean())


def non_background_fraction(path):
    rgb = _rgb(path)
    corners = numpy.array([rgb[0, 0], rgb[0, -1], rgb[-1, 0], rgb[-1, -1]])
    background = numpy.median(corners, axis=0)
    return float(numpy.any(numpy.abs(rgb - background) > TOLERANCE, axis=-1).mean())
