"""Per-node GL state (LAMPA_fixed_function 1.1 node blocks): one frame whose objects are drawn with different
lights, switches and projections, as a GL program changes its state between draws."""
from sglib import ff, mesh, vec
from . import common
from .spec import Spec

ORANGE = ff.face((0.9, 0.45, 0.1), specular=(0.5, 0.5, 0.5), shininess=24)
BLUE = ff.face((0.1, 0.3, 0.85), ambient=(0.05, 0.12, 0.35), specular=(0.5, 0.5, 0.6), shininess=20)


def ortho(left, right, bottom, top, near, far):
    """glOrtho's matrix, column-major (GL 2.1 section 2.11.2)."""
    return [2.0 / (right - left), 0.0, 0.0, 0.0,
            0.0, 2.0 / (top - bottom), 0.0, 0.0,
            0.0, 0.0, -2.0 / (far - near), 0.0,
            -(right + left) / (right - left), -(top + bottom) / (top - bottom), -(far + near) / (far - near), 1.0]


def state_blocks(doc, spec):
    lit = ff.material(doc, "orange_plastic", ORANGE, back=BLUE)
    two = ff.material(doc, "orange_front_blue_back", ORANGE, back=BLUE, double_sided=True)
    bulb = ff.material(doc, "bulb_base_colour", ff.face((1.0, 0.9, 0.4)))
    nodes = [common.floor(doc, 8, 5, 0.25)]
    key = ff.light(doc, "key", "point", (1, 1, 1))
    fill = ff.light(doc, "fill", "directional", (0.35, 0.4, 0.6), specular=(0, 0, 0))
    moved = ff.light(doc, "key_moved", "point", (1, 1, 1))  # GL_LIGHT0 again, moved before one draw
    nodes.append(ff.light_node(doc, key, "key", (-2.0, 2.5, 2.5)))
    nodes.append(ff.light_node(doc, fill, "fill", None, (0.4, -0.7, -0.6)))
    nodes.append(ff.light_node(doc, moved, "key_moved", (2.5, 1.0, 1.5)))
    sphere = mesh.sphere(0.45, 32, 20)
    xs = common.row_x(5, 1.1)
    nodes.append(doc.node("both_lights", doc.mesh("both_lights", [(sphere, lit)]), translation=(xs[0], 0.46, 0)))
    nodes.append(doc.node("fill_switched_off", doc.mesh("fill_switched_off", [(sphere, lit)]),
                          translation=(xs[1], 0.46, 0), fixed_function={"lights": [key]}))
    nodes.append(doc.node("unlit_bulb", doc.mesh("unlit_bulb", [(sphere, bulb)]), translation=(xs[2], 0.46, 0),
                          fixed_function={"lighting": False}))
    open_box = mesh.box((0.8, 0.7, 0.8), (4, 4, 4), center=(0, 0.35, 0), omit=("+y",))
    nodes.append(doc.node("box_cull_front_moved_light", doc.mesh("box_cull_front", [(open_box, lit)]),
                          translation=(xs[3], 0.01, 0), rotation=ff.quat(vec.quat_y(25)),
                          fixed_function={"cullFace": "FRONT", "lights": [moved, fill]}))
    tube = mesh.frustum(0.4, 0.4, 0.9, 48, 6, y0=-0.45)
    nodes.append(doc.node("tube_two_side", doc.mesh("tube_two_side", [(tube, two)]), translation=(xs[4], 0.6, 0),
                          rotation=ff.quat(vec.mat3_to_quat(vec.axis_angle((1, 0, 0), 35))),
                          fixed_function={"cullFace": "NONE", "lightModel": {"twoSide": True}}))
    cam = common.front_camera(doc, target=(0, 0.4, 0), distance=6.5, height=2.6, yfov=45)
    # An overlay in the camera's own space (a child of the camera node), drawn last with a glOrtho projection.
    overlay = doc.node("overlay_ortho", doc.mesh("overlay_ortho", [(mesh.sphere(0.3, 24, 16), lit)]),
                       translation=(1.3, 1.3, -3.0),
                       fixed_function={"projectionMatrix": ortho(-2.0, 2.0, -2.0, 2.0, 0.5, 10.0),
                                       "lights": [fill]})
    doc.nodes[cam]["children"] = [overlay]
    nodes.append(cam)
    state = ff.scene_state(cull="BACK")
    state["lights"] = [key, fill]  # key_moved only where a node block lists it
    doc.scene("state_blocks", nodes, state, spec.DESCRIPTION)


SCENES = [
    Spec("demo_state_blocks", "GL state changed between the draws of one frame (node blocks): spheres lit by both "
         "lights and by the key light only (the fill switched off), an unlit bulb (lighting off: its base colour), "
         "an open box with cullFace FRONT lit by the key light moved to the right, an open tube with two-sided "
         "lighting, and an overlay sphere drawn last with an orthographic projection.",
         "Per-node lights, lighting, culling, two-side and projection (LAMPA_fixed_function 1.1 node blocks)",
         state_blocks),
]
