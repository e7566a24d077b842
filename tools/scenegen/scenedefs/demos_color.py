"""Colour material: the vertex colour (COLOR_0) replacing each material colour in turn."""
from sglib import ff, mesh, vec
from . import common
from .spec import Spec

MODES = ["EMISSION", "AMBIENT", "DIFFUSE", "SPECULAR", "AMBIENT_AND_DIFFUSE", None]
BASE = ff.face((0.5, 0.5, 0.5), ambient=(0.2, 0.2, 0.2), specular=(0.5, 0.5, 0.5), shininess=30)


def color_material(doc, spec):
    ball = common.hue_colors(mesh.sphere(0.45, 48, 32))
    nodes = [common.floor(doc, 10, 6, 0.25)]
    for x, mode in zip(common.row_x(len(MODES), 1.2, ), MODES):
        name = f"color_material_{mode.lower()}" if mode else "color_material_off"
        mat = ff.material(doc, name, BASE, color_material=("FRONT_AND_BACK", mode) if mode else None)
        nodes.append(doc.node(name, doc.mesh(name, [(ball, mat)]), translation=(x, 0.45, 0.6)))
    # An open bowl whose colour material applies to the FRONT face only: rainbow outside, plain grey inside.
    # (BACK-only colour material hits a Mesa 22.3 bug -- undefined y/z of the back light products -- so the
    # reference cannot show it; tests/test_mesa_quirks.cpp pins that case, docs/exactness.md explains it.)
    bowl = common.hue_colors(mesh.sphere(0.5, 48, 16, lat=(-90, 0)))
    bowl_mat = ff.material(doc, "color_material_front_diffuse", BASE, back=BASE, color_material=("FRONT", "DIFFUSE"))
    nodes.append(doc.node("bowl_front_face_colour", doc.mesh("bowl_front_face_colour", [(bowl, bowl_mat)]),
                          translation=(0, 0.5, -1.0), rotation=ff.quat(vec.mat3_to_quat(vec.axis_angle((1, 0, 0), 40)))))
    nodes.append(ff.directional_light(doc, "key", (0.4, -0.7, -0.6), (0.8, 0.8, 0.8)))
    nodes.append(common.front_camera(doc, target=(0, 0.2, -0.2), distance=5.5, height=3.6, yfov=45))
    state = ff.scene_state(ambient=(0.35, 0.35, 0.35), two_side=True, cull="NONE")
    doc.scene("color_material", nodes, state, spec.DESCRIPTION)


SCENES = [
    Spec("demo_color_material", "Colour material: rainbow COLOR_0 spheres with colour material EMISSION, AMBIENT, "
         "DIFFUSE, SPECULAR, AMBIENT_AND_DIFFUSE and off (left to right), and a bowl behind them whose colour "
         "material is on its FRONT face only (rainbow outside, grey inside; two-sided lighting on).",
         "glColorMaterial modes and faces with COLOR_0", color_material),
]
