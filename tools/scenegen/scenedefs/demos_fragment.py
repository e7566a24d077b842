"""Per-fragment state and line primitives (LAMPA_fixed_function 1.2 node blocks): a stencilled window onto
objects that show only through it, translucent and additive blending in the program's draw order, and lines,
as a GL 1.x program draws them."""
import math

from sglib import ff, mesh, vec
from . import common
from .demos_gltf import png_rgba
from .spec import Spec

RED = ff.face((0.85, 0.15, 0.1), specular=(0.6, 0.6, 0.6), shininess=40)
GREEN = ff.face((0.15, 0.75, 0.25), specular=(0.4, 0.4, 0.4), shininess=20)
GOLD = ff.face((0.8, 0.6, 0.15), specular=(0.9, 0.8, 0.5), shininess=60)
FRAME = ff.face((0.3, 0.25, 0.2), specular=(0.2, 0.2, 0.2), shininess=10)
GLASS = ff.face((0.3, 0.55, 0.9, 0.45), ambient=(0.1, 0.2, 0.35, 0.45), specular=(0.8, 0.8, 0.8), shininess=50)
GLOW = ff.face((0.0, 0.0, 0.0), ambient=(0.0, 0.0, 0.0), emission=(0.35, 0.2, 0.05))
LINE_CYAN = ff.face((0.2, 0.9, 0.9))
LINE_WHITE = ff.face((0.95, 0.95, 0.95), specular=(0.5, 0.5, 0.5), shininess=16)

# The window writes stencil 1 where it is seen and nothing else (no colour, no depth).
WINDOW_STENCIL = {"func": "ALWAYS", "ref": 1, "depthPass": "REPLACE"}
THROUGH_WINDOW = {"func": "EQUAL", "ref": 1, "valueMask": 255}
NO_COLOUR = [False, False, False, False]
OVER = {"src": "SRC_ALPHA", "dst": "ONE_MINUS_SRC_ALPHA"}
ADD = {"src": "ONE", "dst": "ONE", "srcAlpha": "ZERO", "dstAlpha": "ONE"}  # colour added, alpha kept


def blend_lines_stencil(doc, spec):
    nodes = [common.floor(doc, 8, 5, 0.25)]
    key = ff.light(doc, "key", "point", (1, 1, 1))
    fill = ff.light(doc, "fill", "directional", (0.3, 0.35, 0.5), specular=(0, 0, 0))
    nodes.append(ff.light_node(doc, key, "key", (-1.5, 3.0, 3.0)))
    nodes.append(ff.light_node(doc, fill, "fill", None, (0.4, -0.7, -0.6)))
    # 1. The window: an upright disc that writes stencil 1 only, then its frame (an ordinary opaque draw).
    window = mesh.transform(mesh.disc(0.9, 48, 2), vec.axis_angle((1, 0, 0), 90))
    plain = ff.material(doc, "window_stencil_only", ff.face((1, 1, 1)), double_sided=True)
    nodes.append(doc.node("window_stencil", doc.mesh("window_stencil", [(window, plain)]), translation=(-1.3, 1.1, 0),
                          fixed_function={"colorMask": NO_COLOUR, "depth": {"mask": False},
                                          "stencil": WINDOW_STENCIL, "cullFace": "NONE"}))
    frame = ff.material(doc, "window_frame_wood", FRAME)
    ring = mesh.merge([mesh.rod((0.95 * c, 0.95 * s, 0), (0.95 * c2, 0.95 * s2, 0), 0.05, 8)
                       for c, s, c2, s2 in _ring(24)])
    nodes.append(doc.node("window_frame", doc.mesh("window_frame", [(ring, frame)]), translation=(-1.3, 1.1, 0)))
    # 2. Objects behind the window, drawn only where the stencil is 1: seen through it, cut off around it.
    red = ff.material(doc, "red_plastic", RED)
    green = ff.material(doc, "green_plastic", GREEN)
    for name, mat, pos, r in (("behind_red", red, (-1.7, 1.0, -1.2), 0.55), ("behind_green", green, (-0.8, 1.4, -1.8), 0.6)):
        nodes.append(doc.node(name, doc.mesh(name, [(mesh.sphere(r, 32, 20), mat)]), translation=pos,
                              fixed_function={"stencil": THROUGH_WINDOW}))
    # 3. Opaque gold sphere, then translucent glass over it in the file's order (depth writes off), then an
    #    additive glow: GL's over and add operators, no sorting.
    gold = ff.material(doc, "gold_metal", GOLD, metallic=True)
    nodes.append(doc.node("gold", doc.mesh("gold", [(mesh.sphere(0.45, 32, 20), gold)]), translation=(0.6, 0.46, 0.2)))
    glass = ff.material(doc, "blue_glass", GLASS)
    nodes.append(doc.node("glass_blend_over", doc.mesh("glass", [(mesh.box((1.4, 1.1, 0.2), (2, 2, 1)), glass)]),
                          translation=(0.8, 0.56, 0.9), fixed_function={"blend": OVER, "depth": {"mask": False}}))
    glow = ff.material(doc, "orange_glow", GLOW)
    nodes.append(doc.node("glow_blend_add", doc.mesh("glow", [(mesh.sphere(0.35, 24, 16), glow)]),
                          translation=(1.5, 1.3, 0.4), fixed_function={"blend": ADD, "depth": {"mask": False}}))
    # 4. Lines: an unlit wire box (width 2) around the gold sphere and a lit, stippled helix.
    cyan = ff.material(doc, "cyan_wire", LINE_CYAN)
    nodes.append(doc.node("wire_box_lines", doc.mesh("wire_box", [(mesh.box_edges((1.0, 1.0, 1.0), (0, 0.5, 0)), cyan)]),
                          translation=(0.6, 0.0, 0.2), fixed_function={"lighting": False, "line": {"width": 2}}))
    white = ff.material(doc, "white_wire", LINE_WHITE)
    nodes.append(doc.node("helix_line_strip", doc.mesh("helix", [(mesh.helix(0.35, 1.6, 4, 160, 0.05), white)]),
                          translation=(1.95, 0.0, -0.5),
                          fixed_function={"line": {"width": 1.5, "stipple": {"factor": 2, "pattern": 0xF0F0}}}))
    nodes.append(common.front_camera(doc, target=(0, 0.8, 0), distance=6.0, height=2.2, yfov=45))
    state = ff.scene_state(cull="BACK")
    doc.scene("blend_lines_stencil", nodes, state, spec.DESCRIPTION)


def _ring(n):
    import math
    for i in range(n):
        a, b = 2 * math.pi * i / n, 2 * math.pi * (i + 1) / n
        yield math.cos(a), math.sin(a), math.cos(b), math.sin(b)


# Fog (LAMPA_fixed_function 1.2 "fog"): the scene's linear fog towards the background's colour, with node blocks
# of EXP2 and EXP fog and one lamp left unfogged.
FOG_GREY = (0.62, 0.66, 0.72, 1.0)
STONE = ff.face((0.7, 0.66, 0.58), specular=(0.25, 0.25, 0.25), shininess=12)
TEAL = ff.face((0.1, 0.6, 0.55), specular=(0.7, 0.7, 0.7), shininess=50)
AMBER = ff.face((0.85, 0.45, 0.1), specular=(0.5, 0.5, 0.5), shininess=30)
LAMP = ff.face((0.0, 0.0, 0.0), ambient=(0.0, 0.0, 0.0), emission=(1.0, 0.9, 0.55))


def fog_colonnade(doc, spec):
    nodes = [common.floor(doc, 7, 26, 0.5, center=(0, 0, -9))]
    sun = ff.light(doc, "sun", "directional", (0.8, 0.78, 0.7), specular=(0.6, 0.6, 0.6))
    nodes.append(ff.light_node(doc, sun, "sun", None, (-0.3, -0.8, -0.5)))
    stone = ff.material(doc, "column_stone", STONE)
    column = mesh.cylinder(0.28, 3.0, 24, 6)
    for k in range(7):  # two rows receding into the fog, the scene's LINEAR fog
        for x in (-1.8, 1.8):
            name = "column_%s%d" % ("l" if x < 0 else "r", k)
            nodes.append(doc.node(name, doc.mesh(name, [(column, stone)]), translation=(x, 0, -3.0 * k)))
    teal = ff.material(doc, "teal_plastic", TEAL)
    ball = mesh.sphere(0.4, 32, 16)
    for k in range(4):  # EXP2: clear near, gone quickly
        name = "ball_exp2_%d" % k
        nodes.append(doc.node(name, doc.mesh(name, [(ball, teal)]), translation=(-0.6, 0.4, -1.0 - 4.0 * k),
                              fixed_function={"fog": {"mode": "EXP2", "density": 0.11, "color": list(FOG_GREY)}}))
    amber = ff.material(doc, "amber_plastic", AMBER)
    for k in range(4):  # EXP
        name = "ball_exp_%d" % k
        nodes.append(doc.node(name, doc.mesh(name, [(ball, amber)]), translation=(0.6, 0.4, -2.5 - 4.0 * k),
                              fixed_function={"fog": {"mode": "EXP", "density": 0.09, "color": list(FOG_GREY)}}))
    lamp = ff.material(doc, "lamp_emissive", LAMP)
    nodes.append(doc.node("lamp_unfogged", doc.mesh("lamp", [(mesh.sphere(0.25, 24, 12), lamp)]),
                          translation=(0.0, 2.6, -16.0), fixed_function={"fog": {"enabled": False}}))
    nodes.append(ff.camera_node(doc, "main", (0.0, 1.5, 4.0), (0.0, 1.1, -10.0), yfov_deg=50))
    state = ff.scene_state(cull="BACK")
    state["fog"] = {"mode": "LINEAR", "start": 3.0, "end": 22.0, "color": list(FOG_GREY)}
    state["clearColor"] = list(FOG_GREY)
    doc.scene("fog_colonnade", nodes, state, spec.DESCRIPTION)


# Sphere mapping (LAMPA_fixed_function 1.2 "texGen" SPHERE_MAP): the scene's texgen makes every textured draw read
# its texture at GL's sphere-map coordinates of the eye normal, so a 32x32 picture of a sky over dark ground
# becomes a chrome-like reflection that follows the camera.
CHROME = ff.face((0.85, 0.85, 0.9), ambient=(0.25, 0.25, 0.28), specular=(1.0, 1.0, 1.0), shininess=90)
COPPER = ff.face((0.95, 0.6, 0.4), ambient=(0.3, 0.18, 0.12), specular=(0.9, 0.7, 0.5), shininess=50)


def sky_map(x, y):
    """A sphere-map image: a sky paling towards the horizon above dark green ground, a white sun upper left, all
    inside the unit disc a sphere map covers (black around it). Row y is GL's t = (y + 0.5) / 32 (glTF's image
    row 0 is texture row 0), and a sphere map's t grows with the reflection's y: the sky is in the last rows."""
    u, v = (x + 0.5) / 16.0 - 1.0, (y + 0.5) / 16.0 - 1.0
    r = math.hypot(u, v)
    if r > 1.0:
        return (0, 0, 0, 255)
    if math.hypot(u + 0.35, v - 0.45) < 0.18:
        return (255, 250, 225, 255)
    if v > -0.1:
        t = min(1.0, (v + 0.1) / 1.1)
        return (int(200 - 150 * t), int(220 - 110 * t), int(245 - 40 * t), 255)
    return (int(40 + 30 * r), int(70 + 40 * r), int(35 + 10 * r), 255)


def with_sphere_uvs(g):
    """TEXCOORD_0 from the direction of each vertex (for viewers without texgen; lampa generates s and t)."""
    g.uvs = []
    for p in g.positions:
        length = math.sqrt(sum(c * c for c in p)) or 1.0
        g.uvs.append((0.5 + math.atan2(p[2], p[0]) / (2 * math.pi), 0.5 - math.asin(max(-1.0, min(1.0, p[1] / length))) / math.pi))
    return g


def textured(doc, name, face, texture):
    m = ff.material(doc, name, face)
    doc.materials[m]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": texture}
    return m


def sphere_mapped(doc, spec):
    nodes = [common.floor(doc, 8, 5, 0.25)]
    key = ff.light(doc, "key", "directional", (0.9, 0.9, 0.85), specular=(1, 1, 1))
    nodes.append(ff.light_node(doc, key, "key", None, (-0.4, -0.8, -0.45)))
    sky = doc.texture("sky_sphere_map", png_rgba(32, 32, sky_map), mag_filter=9729, min_filter=9729)
    chrome = textured(doc, "chrome_sphere_mapped", CHROME, sky)
    copper = textured(doc, "copper_sphere_mapped", COPPER, sky)
    ball = with_sphere_uvs(mesh.sphere(0.55, 48, 32))
    nodes.append(doc.node("chrome_ball", doc.mesh("chrome_ball", [(ball, chrome)]), translation=(-1.3, 0.55, 0.0)))
    nodes.append(doc.node("copper_ball", doc.mesh("copper_ball", [(ball, copper)]), translation=(0.0, 0.55, -0.3)))
    can = with_sphere_uvs(mesh.cylinder(0.4, 1.1, 48, 8))
    nodes.append(doc.node("chrome_can", doc.mesh("chrome_can", [(can, chrome)]), translation=(1.3, 0.0, 0.0)))
    nodes.append(common.front_camera(doc, target=(0, 0.5, 0), distance=4.6, height=1.6, yfov=45))
    state = ff.scene_state(cull="BACK", normalize=True)
    state["texGen"] = {"s": {"mode": "SPHERE_MAP"}, "t": {"mode": "SPHERE_MAP"}}
    doc.scene("sphere_mapped", nodes, state, spec.DESCRIPTION)


# Multitexture (LAMPA_fixed_function 1.2 "textureUnits", GL 1.3): a brick wall whose bricks (TEXCOORD_0, repeated)
# are modulated on unit 1 by a light map (TEXCOORD_1 across the wall: a warm pool of light) -- the classic GL 1.x
# light-mapping pass in one draw --, and a checkered ball with the sky sphere map added on unit 1 (unit 1's texgen
# SPHERE_MAP, GL_ADD), its highlights from the reflection.
def brick(x, y):
    mortar = y % 8 == 0 or (x + (4 if (y // 8) % 2 else 0)) % 16 == 0
    return (200, 195, 185, 255) if mortar else (150 + (x * 7 + y * 3) % 30, 60 + (x * 5) % 20, 45, 255)


def light_map(x, y):
    u, v = (x + 0.5) / 32.0 - 0.5, (y + 0.5) / 32.0 - 0.35
    g = max(0.15, 1.0 - 2.2 * math.hypot(u, v))
    return (int(255 * g), int(235 * g), int(190 * g), 255)


def checker(x, y):
    return (230, 230, 235, 255) if ((x // 4) + (y // 4)) % 2 == 0 else (40, 60, 150, 255)


def multitextured(doc, spec):
    nodes = [common.floor(doc, 8, 5, 0.25)]
    key = ff.light(doc, "key", "directional", (0.9, 0.9, 0.85), specular=(1, 1, 1))
    nodes.append(ff.light_node(doc, key, "key", None, (-0.3, -0.7, -0.65)))
    bricks = doc.texture("bricks", png_rgba(32, 32, brick), mag_filter=9729, min_filter=9729)
    lights = doc.texture("light_map", png_rgba(32, 32, light_map), mag_filter=9729, min_filter=9729)
    sky = doc.texture("sky_sphere_map", png_rgba(32, 32, sky_map), mag_filter=9729, min_filter=9729)
    squares = doc.texture("checker", png_rgba(32, 32, checker), mag_filter=9729, min_filter=9729)
    wall_face = textured(doc, "light_mapped_bricks", ff.face((1, 1, 1), ambient=(0.6, 0.6, 0.6)), bricks)
    ball_face = textured(doc, "checkered_chrome", CHROME, squares)
    wall = mesh.patch((-2.0, 0.0, -1.0), (4.0, 0.0, 0.0), (0.0, 2.4, 0.0), 8, 6, uvs=True)
    wall.uvs1 = list(wall.uvs)
    wall.uvs = [(3.0 * u, 2.0 * v) for u, v in wall.uvs]  # the bricks repeated, the light map once
    lit_by_map = {"textureUnits": [{"texture": {"index": lights, "texCoord": 1}}]}
    nodes.append(doc.node("light_mapped_wall", doc.mesh("light_mapped_wall", [(wall, wall_face)]), fixed_function=lit_by_map))
    ball = with_sphere_uvs(mesh.sphere(0.55, 48, 32))
    reflecting = {"textureUnits": [{"texture": {"index": sky}, "texEnv": {"mode": "ADD"},
                                    "texGen": {"s": {"mode": "SPHERE_MAP"}, "t": {"mode": "SPHERE_MAP"}}}]}
    nodes.append(doc.node("reflecting_ball", doc.mesh("reflecting_ball", [(ball, ball_face)]), translation=(0.9, 0.55, 0.4),
                          fixed_function=reflecting))
    nodes.append(common.front_camera(doc, target=(0, 0.8, 0), distance=4.8, height=1.4, yfov=45))
    doc.scene("multitextured", nodes, ff.scene_state(cull="BACK", normalize=True), spec.DESCRIPTION)


SCENES = [
    Spec("demo_blend_lines_stencil", "Per-fragment state and lines in the program's draw order: a round window "
         "that writes only the stencil buffer (no colour, no depth), a red and a green sphere behind it drawn "
         "where the stencil is 1 (seen through the window, cut off around it), a gold sphere under a blue glass "
         "pane blended over it (SRC_ALPHA, ONE_MINUS_SRC_ALPHA, no depth writes) and an orange glow added "
         "(ONE, ONE; the alpha kept: ZERO, ONE), an unlit cyan wire box of GL_LINES at width 2 and a lit white helix line strip, stippled.",
         "Stencil, blending (over and add), colour and depth masks, lines with width and stipple "
         "(LAMPA_fixed_function 1.2 node blocks)",
         blend_lines_stencil),
    Spec("demo_fog", "Fog as GL 1.x draws it: a colonnade receding into the scene's linear fog (start 3, end 22) "
         "towards the background's grey, teal balls in EXP2 fog (density 0.11) and amber ones in EXP fog (0.09) "
         "from node blocks, and an emissive lamp at the far end with its fog off.",
         "Fog: LINEAR, EXP, EXP2, per scene and per node (LAMPA_fixed_function 1.2 fog)",
         fog_colonnade),
    Spec("demo_sphere_map", "Sphere mapping as GL 1.x draws it: a chrome ball, a copper ball and a chrome can "
         "whose texture, a small picture of a sky over dark ground with a sun, is read at glTexGen GL_SPHERE_MAP "
         "coordinates of the eye normal (GL_MODULATE with the lit colour), so the reflection moves with the camera.",
         "Sphere-map texgen (LAMPA_fixed_function 1.2 texGen SPHERE_MAP) with lighting",
         sphere_mapped),
    Spec("demo_multitexture", "Multitexture as GL 1.3 draws it: a brick wall whose bricks (TEXCOORD_0, repeated) are "
         "modulated on texture unit 1 by a light map (TEXCOORD_1: a warm pool of light), and a checkered ball with a "
         "sky sphere map added on unit 1 (its texgen SPHERE_MAP, GL_ADD), both lit.",
         "Texture units past 0 (LAMPA_fixed_function 1.2 textureUnits): a light map, a sphere map added",
         multitextured),
]
