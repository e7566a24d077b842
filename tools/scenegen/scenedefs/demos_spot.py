"""Spotlights and attenuation: cutoff sweep, exponent sweep, constant/linear/quadratic attenuation, and spot
parameters on directional lights."""
import math

from sglib import ff, mesh, vec
from . import common
from .spec import Spec

DOWN = (0.0, -1.0, 0.0)


def _pool_row(doc, spec, radii, height, make_light, floor_z=4.6, spacing=0.06):
    """Spotlights pointing straight down in a row along x, spaced so their pools (radii) do not overlap."""
    gap = 0.3
    xs, x = [], 0.0
    for i, r in enumerate(radii):
        if i:
            x += radii[i - 1] + gap + r
        xs.append(x)
    shift = (xs[0] - radii[0] + xs[-1] + radii[-1]) / 2
    xs = [x - shift for x in xs]
    width = xs[-1] + radii[-1] - (xs[0] - radii[0]) + 1.0
    floor_mat = ff.material(doc, "floor_light_grey", ff.face((0.8, 0.8, 0.8)))
    nodes = [common.floor(doc, width, floor_z, spacing, floor_mat)]
    mark = common.marker_material(doc)
    for i, x in enumerate(xs):
        nodes.append(make_light(i, (x, height, 0.0)))
        nodes.append(common.marker(doc, f"light_{i}_marker", (x, height, 0.0), mark, radius=0.03))
    nodes.append(common.front_camera(doc, target=(0, 0, 0), distance=width * 0.58, height=width * 0.5, yfov=42))
    nodes.append(common.top_camera(doc, height=width * 0.5, yfov=60))
    return nodes


CUTOFFS = [10, 20, 30, 45, 60]


def spot_cutoff(doc, spec):
    h = 0.8
    radii = [h * math.tan(math.radians(c)) for c in CUTOFFS]
    nodes = _pool_row(doc, spec, radii, h, lambda i, p: ff.spot_light(
        doc, f"spot_cutoff_{CUTOFFS[i]}", p, DOWN, (0.9, 0.9, 0.9), cutoff=CUTOFFS[i], exponent=0), spacing=0.05)
    doc.scene("spot_cutoff", nodes, ff.scene_state(ambient=(0.1, 0.1, 0.1)), spec.DESCRIPTION)


EXPONENTS = [0, 2, 8, 32, 128]


def spot_exponent(doc, spec):
    h, cut = 0.8, 40
    radii = [h * math.tan(math.radians(cut))] * len(EXPONENTS)
    nodes = _pool_row(doc, spec, radii, h, lambda i, p: ff.spot_light(
        doc, f"spot_exponent_{EXPONENTS[i]}", p, DOWN, (0.9, 0.9, 0.9), cutoff=cut, exponent=EXPONENTS[i]))
    doc.scene("spot_exponent", nodes, ff.scene_state(ambient=(0.1, 0.1, 0.1)), spec.DESCRIPTION)


ATTENUATIONS = [("none", (1.0, 0.0, 0.0)), ("constant", (2.0, 0.0, 0.0)), ("linear", (0.25, 1.5, 0.0)),
                ("quadratic", (0.25, 0.0, 3.0))]


def attenuation(doc, spec):
    h, cut = 0.5, 62
    radii = [h * math.tan(math.radians(cut))] * len(ATTENUATIONS)
    nodes = _pool_row(doc, spec, radii, h, lambda i, p: ff.spot_light(
        doc, f"attenuation_{ATTENUATIONS[i][0]}", p, DOWN, (1.0, 1.0, 1.0), cutoff=cut, exponent=0,
        attenuation=ATTENUATIONS[i][1]))
    doc.scene("attenuation", nodes, ff.scene_state(ambient=(0.08, 0.08, 0.08)), spec.DESCRIPTION)


def spot_directional(doc, spec):
    """Directional lights (all shining along -y) carrying spot parameters: the spot factor is the same for
    every vertex, since the light direction does not vary."""
    white = ff.material(doc, "white_matte", ff.face((0.85, 0.85, 0.85), ambient=(0.3, 0.3, 0.3)))
    nodes = [common.floor(doc, 8, 6, 0.25)]
    nodes += common.sphere_row(doc, [white] * 3, ["sphere_0", "sphere_1", "sphere_2"], spacing=1.5)
    travel = vec.normalize((0.3, -1.0, -0.4))
    tilt = lambda deg: (0.0, math.sin(math.radians(deg)), -math.cos(math.radians(deg)))  # node space
    nodes.append(ff.directional_light(doc, "red_spot_20deg_exp8", travel, (0.9, 0.15, 0.1), cutoff=45.0,
                                      exponent=8.0, spot_direction=tilt(20)))
    nodes.append(ff.directional_light(doc, "green_spot_outside_cutoff", travel, (0.1, 0.9, 0.2), cutoff=30.0,
                                      exponent=0.0, spot_direction=tilt(60)))
    nodes.append(ff.directional_light(doc, "blue_no_spot", travel, (0.1, 0.2, 0.6)))
    nodes.append(common.front_camera(doc, distance=6.0))
    doc.scene("spot_directional", nodes, ff.scene_state(ambient=(0.1, 0.1, 0.1)), spec.DESCRIPTION)


SCENES = [
    Spec("demo_spot_cutoff", "Spot cutoff sweep: five white spotlights 0.8 m above the floor, exponent 0, cutoffs "
         "10, 20, 30, 45, 60 degrees (left to right): hard-edged pools of growing radius.",
         "GL_SPOT_CUTOFF", spot_cutoff),
    Spec("demo_spot_exponent", "Spot exponent sweep: five spotlights with cutoff 40 degrees and exponents 0, 2, 8, "
         "32, 128 (left to right): the pool narrows and its edge softens as the exponent grows.",
         "GL_SPOT_EXPONENT", spot_exponent),
    Spec("demo_attenuation", "Attenuation: four identical spotlights 0.5 m above the floor with attenuation none "
         "(1,0,0), constant (2,0,0), linear (0.25,1.5,0) and quadratic (0.25,0,3): half as bright everywhere vs "
         "faster and faster falloff away from the centre.",
         "GL_CONSTANT/LINEAR/QUADRATIC_ATTENUATION", attenuation),
    Spec("demo_spot_directional", "Spot parameters on directional lights (GL allows it): red is scaled uniformly by "
         "cos(20 deg)^8 = 0.61, green lies outside its 30 degree cutoff and adds nothing, blue has no spot.",
         "GL_SPOT_* on a directional light (w = 0)", spot_directional),
]
