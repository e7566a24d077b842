"""Demos of GL's global switches (per scene in LAMPA_fixed_function): each contrast is a pair (or trio) of files
with the same geometry, lights and cameras, or one file with a glTF scene per setting (demo_cull)."""
from functools import partial

from sglib import ff, mesh, vec
from . import common
from .spec import Spec

GOLD = ff.face((0.8, 0.55, 0.1), ambient=(0.35, 0.25, 0.05), specular=(0.7, 0.6, 0.4), shininess=40)
BLUE = ff.face((0.1, 0.3, 0.85), ambient=(0.05, 0.12, 0.35), specular=(0.5, 0.5, 0.6), shininess=20)


# --- two-sided lighting -------------------------------------------------------------------------------

def two_side(doc, spec, mode):
    """An open tube tilted towards the camera and a standing, three-quarter-open cylinder shell: gold outside (front),
    blue inside (back material)."""
    mat = ff.material(doc, "gold_front_blue_back", GOLD, back=BLUE, double_sided=True)
    nodes = [common.floor(doc, 8, 6, 0.25)]
    tube = mesh.frustum(0.55, 0.55, 1.3, 64, 8, y0=-0.65)
    nodes.append(doc.node("open_tube", doc.mesh("open_tube", [(tube, mat)]), translation=(-1.3, 0.9, 0.0),
                          rotation=ff.quat(vec.mat3_to_quat(vec.axis_angle((1, 0, 0), 35)))))
    shell = mesh.frustum(0.6, 0.6, 1.4, 64, 8, arc=(0, 250))
    nodes.append(doc.node("half_shell", doc.mesh("half_shell", [(shell, mat)]), translation=(1.2, 0.0, -0.2),
                          rotation=ff.quat(vec.quat_y(-65))))
    nodes.append(ff.point_light(doc, "key", (0.5, 3.0, 3.0), (1, 1, 1)))
    nodes.append(common.front_camera(doc, target=(0, 0.6, 0), distance=5.0, height=3.0, yfov=40))
    if mode == "gltf_rule":
        state = ff.scene_state(omit=("cullFace", "twoSide"))
    else:
        state = ff.scene_state(two_side=(mode == "on"), cull="NONE")
    doc.scene(f"two_side_{mode}", nodes, state, spec.DESCRIPTION)


# --- local vs infinite viewer ------------------------------------------------------------------------------

def local_viewer(doc, spec, on):
    glossy = ff.material(doc, "glossy_dark_floor", ff.face((0.12, 0.14, 0.2), specular=(0.9, 0.9, 0.9),
                                                           shininess=30))
    balls = ff.material(doc, "glossy_red", ff.face((0.6, 0.08, 0.06), specular=(1, 1, 1), shininess=60))
    nodes = [common.floor(doc, 8, 8, 0.08, glossy, center=(0, 0, -2))]
    nodes += common.sphere_row(doc, [balls] * 3, ["sphere_0", "sphere_1", "sphere_2"], radius=0.35, spacing=1.4,
                               z=-1.5)
    nodes.append(ff.directional_light(doc, "low_backlight", (0.0, -0.45, 1.0), (0.9, 0.9, 0.9)))
    # A diffuse-only fill from the camera side shows the spheres; on a plane it is uniform in both modes.
    nodes.append(ff.directional_light(doc, "fill_diffuse_only", (0.3, -0.6, -1.0), (0.45, 0.45, 0.45),
                                      specular=(0, 0, 0)))
    nodes.append(ff.camera_node(doc, "main", (0.0, 1.1, 1.6), (0.0, 0.0, -2.5), yfov_deg=60))
    doc.scene("local_viewer_on" if on else "local_viewer_off", nodes,
              ff.scene_state(ambient=(0.1, 0.1, 0.1), local_viewer=on), spec.DESCRIPTION)


# --- GL_NORMALIZE / GL_RESCALE_NORMAL ---------------------------------------------------------------------

def normalize(doc, spec, mode):
    """Spheres of the same size on screen: unscaled, shrunk (data radius 1, scale 0.35: normals 2.9x long),
    grown (data radius 0.175, scale 2: normals half length), and non-uniformly scaled."""
    mat = ff.material(doc, "blue_grey", ff.face((0.35, 0.45, 0.7), specular=(0.5, 0.5, 0.5), shininess=24))
    r = 0.35
    objects = [("unscaled", mesh.sphere(r, 48, 32), (1, 1, 1)),
               ("scaled_0.35", mesh.sphere(1.0, 48, 32), (0.35, 0.35, 0.35)),
               ("scaled_2", mesh.sphere(r / 2, 48, 32), (2, 2, 2)),
               ("scaled_nonuniform", mesh.sphere(r, 48, 32), (1.6, 0.6, 1.0))]
    nodes = [common.floor(doc, 8, 6, 0.25)]
    for x, (name, g, s) in zip(common.row_x(4, 1.35), objects):
        nodes.append(doc.node(f"sphere_{name}", doc.mesh(f"sphere_{name}", [(g, mat)]), translation=(x, 0.5, 0),
                              scale=s))
    nodes.append(ff.directional_light(doc, "key", (0.5, -0.6, -0.6), (0.9, 0.9, 0.9)))
    nodes.append(common.front_camera(doc, distance=4.8, height=1.8, yfov=40))
    state = ff.scene_state(normalize=(mode == "on"), rescale_normal=(mode == "rescale"))
    doc.scene(f"normalize_{mode}", nodes, state, spec.DESCRIPTION)


# --- flat vs smooth ---------------------------------------------------------------------------------------

def shade(doc, spec, model):
    lit = ff.material(doc, "orange_plastic", ff.face((0.85, 0.4, 0.1), specular=(0.6, 0.6, 0.6), shininess=30))
    cm = ff.material(doc, "vertex_colour_matte", ff.face((0.8, 0.8, 0.8)),
                     color_material=("FRONT_AND_BACK", "AMBIENT_AND_DIFFUSE"))
    nodes = [common.floor(doc, 8, 6, 0.5)]
    shapes = [("sphere", mesh.sphere(0.5, 16, 8), lit, 0.5),
              ("cylinder", mesh.cylinder(0.4, 0.9, 12), lit, 0.0),
              ("cone", mesh.cone(0.45, 1.0, 10), lit, 0.0),
              ("colour_grid", common.checker_colors(mesh.patch((-0.5, 0, 0.5), (1, 0, 0), (0, 1, -1), 6, 6),
                                                    cell=1 / 6), cm, 0.05)]
    for x, (name, g, m, y) in zip(common.row_x(4, 1.5), shapes):
        nodes.append(doc.node(name, doc.mesh(name, [(g, m)]), translation=(x, y + 0.01, 0)))
    nodes.append(ff.point_light(doc, "key", (-2.0, 3.0, 3.0), (1, 1, 1)))
    nodes.append(common.front_camera(doc, distance=5.0, height=2.5, yfov=42))
    doc.scene(f"shade_{model.lower()}", nodes, ff.scene_state(shade=model), spec.DESCRIPTION)


# --- lighting disabled ------------------------------------------------------------------------------------

def lighting_off(doc, spec):
    plain = ff.material(doc, "plain", ff.face((0.8, 0.8, 0.8)))
    base_only = ff.material(doc, "base_colour_only", ff.face((0.9, 0.5, 0.15)))
    floor = mesh.with_colors(mesh.plane(8, 6, 16, 12), lambda p, n: (0.3 + 0.03 * p[0], 0.3, 0.35 - 0.03 * p[0], 1.0))
    nodes = [doc.node("floor_vertex_gradient", doc.mesh("floor_vertex_gradient", [(floor, plain)]))]
    ball = common.hue_colors(mesh.sphere(0.5, 48, 32))
    nodes.append(doc.node("rainbow_sphere", doc.mesh("rainbow_sphere", [(ball, plain)]), translation=(-1.6, 0.5, 0)))
    grid = common.checker_colors(mesh.patch((-0.5, 0, 0.5), (1, 0, 0), (0, 1, -1), 8, 8), cell=1 / 8)
    nodes.append(doc.node("colour_grid", doc.mesh("colour_grid", [(grid, plain)]), translation=(0, 0.05, 0)))
    nodes.append(doc.node("no_colour_0", doc.mesh("no_colour_0", [(mesh.sphere(0.5, 48, 32), base_only)]),
                          translation=(1.6, 0.5, 0)))
    nodes.append(ff.point_light(doc, "ignored_light", (0.0, 2.0, 2.0), (1, 0, 0)))
    nodes.append(common.front_camera(doc, distance=5.0, height=2.5, yfov=40))
    doc.scene("lighting_off", nodes, ff.scene_state(lighting=False), spec.DESCRIPTION)


# --- front face and culling -------------------------------------------------------------------------------

def front_face_cw(doc, spec):
    mat = ff.material(doc, "green_matte", ff.face((0.3, 0.75, 0.3), specular=(0.3, 0.3, 0.3), shininess=20))
    # The floor must stay visible under CW: it is wound clockwise too.
    floor = mesh.flip_winding(mesh.plane(8, 6, 32, 24))
    nodes = [doc.node("floor_wound_cw", doc.mesh("floor_wound_cw", [
        (floor, ff.material(doc, "floor_matte_grey", common.FLOOR_GREY))]))]
    cube = mesh.box((0.8, 0.8, 0.8), (4, 4, 4))
    rot = ff.quat(vec.quat_y(30))
    cw = doc.mesh("cube_wound_cw", [(mesh.flip_winding(cube), mat)])
    ccw = doc.mesh("cube_wound_ccw", [(cube, mat)])
    nodes.append(doc.node("cube_wound_cw", cw, translation=(-1.6, 0.41, 0), rotation=rot))
    nodes.append(doc.node("cube_wound_ccw", ccw, translation=(0, 0.41, 0), rotation=rot))
    nodes.append(doc.node("cube_wound_cw_mirrored", cw, translation=(1.6, 0.41, 0), rotation=rot,
                          scale=(-1, 1, 1)))
    nodes.append(ff.point_light(doc, "key", (-2.0, 3.0, 3.0), (1, 1, 1)))
    nodes.append(common.front_camera(doc, distance=5.0, height=2.8, yfov=40))
    doc.scene("front_face_cw", nodes, ff.scene_state(front_face="CW"), spec.DESCRIPTION)


CULL_MODES = ["BACK", "FRONT", "NONE", "FRONT_AND_BACK"]


def cull(doc, spec):
    mat = ff.material(doc, "orange_front_only", ff.face((0.9, 0.45, 0.1), specular=(0.4, 0.4, 0.4), shininess=20),
                      back=BLUE)
    nodes = [common.floor(doc, 7, 4, 0.25)]
    open_box = mesh.box((1.0, 0.8, 1.0), (4, 4, 4), center=(0, 0.4, 0), omit=("+y",))
    nodes.append(doc.node("open_box", doc.mesh("open_box", [(open_box, mat)]), translation=(-1.0, 0.01, 0),
                          rotation=ff.quat(vec.quat_y(25))))
    bowl = mesh.sphere(0.55, 48, 24, lat=(-90, 40))
    nodes.append(doc.node("open_sphere", doc.mesh("open_sphere", [(bowl, mat)]), translation=(1.1, 0.56, 0)))
    nodes.append(ff.point_light(doc, "key", (0.5, 3.0, 2.5), (1, 1, 1)))
    nodes.append(common.front_camera(doc, target=(0, 0.3, 0), distance=4.5, height=3.2, yfov=40))
    for mode in CULL_MODES:
        doc.scene(f"cull_{mode.lower()}", nodes, ff.scene_state(cull=mode),
                  {"BACK": "cullFace BACK (default scene): outsides only, the far inner walls are culled",
                   "FRONT": "cullFace FRONT: only the inner walls (back faces, lit with the front material)",
                   "NONE": "cullFace NONE: both; the inner walls are lit as front faces (two-side off)",
                   "FRONT_AND_BACK": "cullFace FRONT_AND_BACK: no triangle is drawn, only the clear colour"}[mode])


# --- separate specular colour ---------------------------------------------------------------------------

def separate_specular(doc, spec, on):
    mat = ff.material(doc, "saturated_red", ff.face((0.95, 0.25, 0.1), ambient=(0.3, 0.1, 0.05),
                                                    specular=(0.9, 0.9, 0.9), shininess=12))
    nodes = [common.floor(doc, 8, 6, 0.5)]
    spheres = [mesh.sphere(0.55, 10, 6), mesh.sphere(0.55, 16, 10), mesh.sphere(0.55, 48, 32)]
    for x, g, n in zip(common.row_x(3, 1.5), spheres, ["coarse", "medium", "fine"]):
        nodes.append(doc.node(f"sphere_{n}", doc.mesh(f"sphere_{n}", [(g, mat)]), translation=(x, 0.55, 0)))
    nodes.append(ff.point_light(doc, "bright_key", (-1.0, 2.5, 3.0), (1.3, 1.3, 1.3)))
    nodes.append(common.front_camera(doc, distance=4.5, height=2.0, yfov=40))
    state = ff.scene_state(color_control="SEPARATE_SPECULAR_COLOR" if on else "SINGLE_COLOR")
    doc.scene("separate_specular_on" if on else "separate_specular_off", nodes, state, spec.DESCRIPTION)


_TWO = "An open tube and a cylinder shell open on one side, gold front material and blue back material, cullFace NONE: "
_NRM = ("Four spheres of one size on screen: unscaled, node scale 0.35 (normals too long), scale 2 (too short), "
        "scale (1.6, 0.6, 1) (non-uniform); ")
_SHD = ("Coarse sphere, cylinder, cone and a vertex-coloured grid (colour material) under one light, ")
_SEP = "Bright red spheres (coarse, medium, fine) with a white highlight under a light brighter than 1, "

SCENES = [
    Spec("demo_two_side_on", _TWO + "twoSide on, so the insides are lit blue with the reversed normal.",
         "GL_LIGHT_MODEL_TWO_SIDE on, front/back materials", partial(two_side, mode="on")),
    Spec("demo_two_side_off", _TWO + "twoSide off, so the insides use the gold front material and the outward "
         "normal (dark where they face away).", "GL_LIGHT_MODEL_TWO_SIDE off", partial(two_side, mode="off")),
    Spec("demo_two_side_gltf_rule", _TWO.replace(", cullFace NONE", "") + "cullFace and twoSide left out of the "
         "scene, so glTF's doubleSided: true decides (no culling, two-sided lighting): should match "
         "demo_two_side_on.", "doubleSided fallback when cullFace/twoSide are absent",
         partial(two_side, mode="gltf_rule")),
    Spec("demo_local_viewer_on", "Local viewer on: a glossy floor and spheres lit from behind by a low directional "
         "light; the floor shows a highlight where the reflection reaches the eye.",
         "GL_LIGHT_MODEL_LOCAL_VIEWER on", partial(local_viewer, on=True)),
    Spec("demo_local_viewer_off", "Local viewer off (infinite viewer): same scene; with a directional light the half "
         "vector is the same at every floor vertex, so the floor is one uniform colour.",
         "GL_LIGHT_MODEL_LOCAL_VIEWER off", partial(local_viewer, on=False)),
    Spec("demo_normalize_off", _NRM + "GL_NORMALIZE and GL_RESCALE_NORMAL off: scaled spheres are too bright or too "
         "dark.", "Scaled normals without GL_NORMALIZE", partial(normalize, mode="off")),
    Spec("demo_normalize_on", _NRM + "GL_NORMALIZE on: all four are shaded correctly.", "GL_NORMALIZE",
         partial(normalize, mode="on")),
    Spec("demo_rescale_normal", _NRM + "GL_RESCALE_NORMAL on: uniform scales are fixed, the non-uniform one is not.",
         "GL_RESCALE_NORMAL", partial(normalize, mode="rescale")),
    Spec("demo_shade_flat", _SHD + "shadeModel FLAT: one colour per triangle, taken from its last (provoking) vertex.",
         "glShadeModel(GL_FLAT), provoking vertex = last", partial(shade, model="FLAT")),
    Spec("demo_shade_smooth", _SHD + "shadeModel SMOOTH: Gouraud interpolation of vertex colours.",
         "glShadeModel(GL_SMOOTH)", partial(shade, model="SMOOTH")),
    Spec("demo_lighting_off", "Lighting disabled: a rainbow COLOR_0 sphere and a vertex-coloured grid and floor show "
         "their vertex colours as is; the right sphere has no COLOR_0 and shows its base colour; the red light is "
         "ignored.", "glDisable(GL_LIGHTING): vertex colours only", lighting_off),
    Spec("demo_front_face_cw", "frontFace CW with back-face culling: the left cube is wound clockwise and looks right; "
         "the middle one is wound counter-clockwise and shows its inside; the right one is the CW mesh under a "
         "mirroring node (scale x -1): the mirror reverses its screen winding and glTF's negative-determinant rule "
         "reverses the front face, so it still looks right.",
         "glFrontFace(GL_CW), mirrored node", front_face_cw),
    Spec("demo_cull", "Culling: an open box and an open sphere with an orange front material; one glTF scene per "
         "cullFace mode (0 BACK, 1 FRONT, 2 NONE, 3 FRONT_AND_BACK), two-sided lighting off.",
         "glCullFace FRONT / BACK / NONE / FRONT_AND_BACK (`--scene 0..3`)", cull),
    Spec("demo_separate_specular_on", _SEP + "SEPARATE_SPECULAR_COLOR: specular is clamped and interpolated on its "
         "own, so highlights stay white where the diffuse colour saturates (most visible on the coarse sphere).",
         "GL_SEPARATE_SPECULAR_COLOR", partial(separate_specular, on=True)),
    Spec("demo_separate_specular_off", _SEP + "SINGLE_COLOR: specular is summed and clamped with the rest at each "
         "vertex before interpolation.", "GL_SINGLE_COLOR (compare with _on)", partial(separate_specular, on=False)),
]
