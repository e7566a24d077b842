"""Demos of the terms of GL's lighting equation: diffuse, ambient, specular, emission, light types, 8 lights."""
import math

from sglib import ff, mesh
from . import common
from .spec import Spec

COLORS5 = [(0.85, 0.15, 0.12), (0.15, 0.7, 0.2), (0.15, 0.3, 0.9), (0.85, 0.85, 0.85), (0.45, 0.45, 0.45)]


def diffuse(doc, spec):
    mats = [ff.material(doc, f"diffuse_{i}", ff.face(c, ambient=(0, 0, 0))) for i, c in enumerate(COLORS5)]
    floor_mat = ff.material(doc, "floor_diffuse_only", ff.face((0.5, 0.5, 0.5), ambient=(0, 0, 0)))
    nodes = [common.floor(doc, 10, 6, 0.125, floor_mat)]
    nodes += common.sphere_row(doc, mats, [f"sphere_{i}" for i in range(5)])
    nodes.append(ff.point_light(doc, "key", (-2.5, 3.0, 2.5), (1, 1, 1)))
    nodes.append(common.front_camera(doc))
    doc.scene("diffuse", nodes, ff.scene_state(ambient=(0, 0, 0)), spec.DESCRIPTION)


def ambient(doc, spec):
    mats = [ff.material(doc, f"ambient_{i}", ff.face((0.2, 0.2, 0.2), ambient=(0.9, 0.9, 0.9))) for i in range(5)]
    floor_mat = ff.material(doc, "floor_ambient", ff.face((0.15, 0.15, 0.15), ambient=(0.6, 0.6, 0.6)))
    nodes = [common.floor(doc, 10, 6, 0.125, floor_mat)]
    nodes += common.sphere_row(doc, mats, [f"sphere_{i}" for i in range(5)], spacing=1.5)
    nodes.append(ff.point_light(doc, "orange_ambient", (4.2, 1.0, 0.0), (0.35, 0.35, 0.35),
                                ambient=(0.9, 0.5, 0.1), specular=(0, 0, 0), attenuation=(0.4, 0.35, 0.0)))
    nodes.append(common.front_camera(doc, distance=6.0))
    doc.scene("ambient", nodes, ff.scene_state(ambient=(0.06, 0.08, 0.3)), spec.DESCRIPTION)


SHININESS = [0, 8, 16, 32, 64, 128]


def specular(doc, spec):
    mats = [ff.material(doc, f"shininess_{s}", ff.face((0.45, 0.06, 0.05), specular=(1, 1, 1), shininess=s))
            for s in SHININESS]
    nodes = [common.floor(doc, 10, 6, 0.25)]
    ball = mesh.sphere(0.5, 72, 48)
    nodes += common.sphere_row(doc, mats, [f"sphere_shininess_{s}" for s in SHININESS], spacing=1.25,
                               geometry=ball)
    nodes.append(ff.directional_light(doc, "key", (0.45, -0.55, -0.7), (1, 1, 1)))
    nodes.append(common.front_camera(doc, distance=6.0, yfov=42))
    doc.scene("specular", nodes, ff.scene_state(), spec.DESCRIPTION)


def emission(doc, spec):
    faces = [ff.face((0, 0, 0), ambient=(0, 0, 0), emission=(0.9, 0.1, 0.1)),
             ff.face((0, 0, 0), ambient=(0, 0, 0), emission=(0.1, 0.8, 0.2)),
             ff.face((0, 0, 0), ambient=(0, 0, 0), emission=(0.2, 0.35, 1.0)),
             ff.face((0.5, 0.5, 0.5), specular=(0.6, 0.6, 0.6), shininess=40),
             ff.face((0.5, 0.5, 0.5), specular=(0.6, 0.6, 0.6), emission=(0.35, 0.25, 0.0), shininess=40)]
    names = ["emission_red", "emission_green", "emission_blue", "lit_no_emission", "lit_plus_emission"]
    mats = [ff.material(doc, n, f) for n, f in zip(names, faces)]
    nodes = [common.floor(doc, 10, 6, 0.25)]
    nodes += common.sphere_row(doc, mats, names)
    nodes.append(ff.point_light(doc, "dim_key", (-2.0, 3.0, 3.0), (0.6, 0.6, 0.6)))
    nodes.append(common.front_camera(doc))
    doc.scene("emission", nodes, ff.scene_state(ambient=(0.1, 0.1, 0.1)), spec.DESCRIPTION)


def light_types(doc, spec):
    white = ff.material(doc, "white_matte", ff.face((0.85, 0.85, 0.85), ambient=(0.2, 0.2, 0.2),
                                                    specular=(0.3, 0.3, 0.3), shininess=20))
    nodes = [common.floor(doc, 10, 7, 0.08)]
    nodes += common.sphere_row(doc, [white] * 5, [f"sphere_{i}" for i in range(5)], radius=0.4, spacing=1.8)
    nodes.append(ff.directional_light(doc, "red_directional", (1.0, -1.0, -0.4), (0.8, 0.1, 0.1)))
    nodes.append(ff.point_light(doc, "green_point", (0.0, 0.9, 1.0), (0.1, 0.85, 0.2)))
    nodes.append(common.marker(doc, "green_point_marker", (0.0, 0.9, 1.0), common.marker_material(doc)))
    nodes.append(common.front_camera(doc, target=(0, 0.2, 0.3), distance=5.5, height=3.0, yfov=45))
    doc.scene("light_types", nodes, ff.scene_state(ambient=(0.05, 0.05, 0.05)), spec.DESCRIPTION)


EIGHT = [(1.0, 0.15, 0.1), (1.0, 0.55, 0.05), (0.95, 0.9, 0.1), (0.2, 0.95, 0.2),
         (0.1, 0.9, 0.9), (0.15, 0.3, 1.0), (0.7, 0.2, 1.0), (1.0, 1.0, 1.0)]


def eight_lights(doc, spec):
    white = ff.material(doc, "white_glossy", ff.face((0.8, 0.8, 0.8), ambient=(0.1, 0.1, 0.1),
                                                     specular=(0.7, 0.7, 0.7), shininess=48))
    mark = common.marker_material(doc)
    nodes = [common.floor(doc, 7, 7, 0.07)]
    nodes.append(doc.node("sphere", doc.mesh("sphere", [(mesh.sphere(0.7, 64, 40), white)]),
                          translation=(0, 0.7, 0)))
    for i, c in enumerate(EIGHT):
        a = 2 * math.pi * i / 8
        pos = (2.0 * math.cos(a), 0.5, -2.0 * math.sin(a))
        nodes.append(ff.point_light(doc, f"light_{i}", pos, c, attenuation=(1.0, 0.0, 0.6)))
        nodes.append(common.marker(doc, f"light_{i}_marker", pos, mark))
    nodes.append(common.front_camera(doc, target=(0, 0.3, 0), distance=6.0, height=4.0, yfov=50))
    nodes.append(common.top_camera(doc, height=7.5, yfov=55))
    doc.scene("eight_lights", nodes, ff.scene_state(ambient=(0.05, 0.05, 0.05)), spec.DESCRIPTION)


def lecture_example(doc, spec):
    """The lecture's worked example (tests/test_probes.cpp LectureWorkedExample): a square facing the camera under a
    directional light along the view axis, so N.L = N.H = 1 at every vertex."""
    mat = ff.material(doc, "lecture_material", ff.face((0.2, 1.0, 0.15), ambient=(0.5, 0.4, 1.0), specular=(1, 1, 1),
                                                       shininess=10))
    square = mesh.patch((-1.0, -1.0, 0.0), (2.0, 0.0, 0.0), (0.0, 2.0, 0.0), 1, 1)
    nodes = [doc.node("square", doc.mesh("square", [(square, mat)]))]
    nodes.append(ff.directional_light(doc, "lecture_light", (0.0, 0.0, -1.0), (100 / 255, 0.0, 200 / 255),
                                      specular=(20 / 255, 30 / 255, 50 / 255), ambient=(0.0, 0.0, 30 / 255)))
    nodes.append(ff.camera_node(doc, "front", (0.0, 0.0, 3.0), target=(0.0, 0.0, 0.0), yfov_deg=45.0))
    doc.scene("lecture_example", nodes, ff.scene_state(ambient=(0, 0, 0)), spec.DESCRIPTION)


SCENES = [
    Spec("demo_diffuse", "Diffuse term only: five coloured spheres under one white point light with every ambient "
         "(global, light, material) at 0 and no specular, so unlit sides are black.",
         "Diffuse (Lambert) only", diffuse),
    Spec("demo_ambient", "Ambient: a dark blue global ambient everywhere plus an orange per-light ambient that fades "
         "with the light's linear attenuation from right to left (materials are mostly ambient).",
         "Global ambient (GL_LIGHT_MODEL_AMBIENT) and per-light GL_AMBIENT, attenuated", ambient),
    Spec("demo_specular_shininess", "Specular shininess sweep 0, 8, 16, 32, 64, 128 (left to right) under a "
         "directional light; shininess 0 is Mesa's degenerate case (the whole lit side gets the specular colour).",
         "GL_SPECULAR with GL_SHININESS 0..128", specular),
    Spec("demo_emission", "Emission: three spheres with emission only glow flat red, green and blue whatever the light; "
         "the last two are the same lit material without and with an added emission.",
         "GL_EMISSION", emission),
    Spec("demo_directional_vs_positional", "Directional vs positional: a red directional light hits every sphere and "
         "the floor from the same direction (uniform floor); a green point light near the floor lights each sphere "
         "from its own direction and makes a hotspot.",
         "Directional (w = 0) vs positional (w = 1) lights", light_types),
    Spec("demo_eight_lights", "Eight lights at once: eight coloured point lights (quadratic attenuation) in a ring "
         "around a white glossy sphere, each making its own pool on the floor.",
         "GL_LIGHT0..GL_LIGHT7 all enabled", eight_lights),
    Spec("demo_lecture_example", "The lecture's worked example: light diffuse (100,0,200), specular (20,30,50), "
         "ambient (0,0,30) /255 on material diffuse (0.2,1,0.15), specular 1, ambient (0.5,0.4,1), no global ambient; "
         "the square facing the light is (20,0,30) + (20,30,50) + (0,0,30) = (40,30,110) (lampa explain shows it).",
         "The lighting sum term by term (docs/explain.md)", lecture_example),
]
