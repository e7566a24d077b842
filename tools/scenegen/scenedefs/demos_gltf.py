"""Ratified glTF features and their GL equivalents (docs/LAMPA_fixed_function.md, rules U1, A1-A3, T2):
KHR_materials_unlit (lighting off), alphaMode MASK (alpha test) and BLEND (blending, back to front), and
KHR_texture_transform (the GL texture matrix). The materials are plain glTF PBR materials, mapped."""
import math
import struct
import zlib

from sglib import ff, mesh
from . import common
from .spec import Spec

UNLIT = "KHR_materials_unlit"
TRANSFORM = "KHR_texture_transform"


def png_rgba(width, height, pixel):
    """A deterministic RGBA8 PNG: pixel(x, y) -> (r, g, b, a) bytes, row 0 at the top."""
    raw = bytearray()
    for y in range(height):
        raw.append(0)  # filter: none
        for x in range(width):
            raw += bytes(pixel(x, y))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(bytes(raw), 9)) +
            chunk(b"IEND", b""))


def letter_f(x, y):
    """16x16: an orange 'F' on a blue and white checker, so offset, rotation, scale and mirroring show."""
    f = (3 <= x <= 5 and 2 <= y <= 13) or (3 <= x <= 12 and 2 <= y <= 4) or (3 <= x <= 10 and 7 <= y <= 9)
    if f:
        return (240, 130, 20, 255)
    return (40, 70, 200, 255) if (x // 4 + y // 4) % 2 else (235, 235, 235, 255)


def pbr(doc, name, base, unlit=False, alpha_mode=None, cutoff=None, texture=None, transform=None,
        double_sided=False, metallic=0.0, roughness=0.6):
    """A glTF PBR material (lampa maps it: rules M1-M6), optionally unlit, alpha-tested or blended."""
    p = {"baseColorFactor": [float(c) for c in ff.rgba(base)], "metallicFactor": metallic, "roughnessFactor": roughness}
    if texture is not None:
        info = {"index": texture}
        if transform is not None:
            info["extensions"] = {TRANSFORM: transform}
            doc.extensions_used.add(TRANSFORM)
        p["baseColorTexture"] = info
    m = {"name": name, "pbrMetallicRoughness": p}
    if alpha_mode is not None:
        m["alphaMode"] = alpha_mode
    if cutoff is not None:
        m["alphaCutoff"] = cutoff
    if double_sided:
        m["doubleSided"] = True
    if unlit:
        m["extensions"] = {UNLIT: {}}
        doc.extensions_used.add(UNLIT)
    return doc.add_material(m)


def card(width, height, nu=8, nv=8, uvs=True):
    """A vertical rectangle facing +Z, centred on the origin, with TEXCOORD_0 (image upright) unless told."""
    return mesh.patch((-width / 2, -height / 2, 0.0), (width, 0.0, 0.0), (0.0, height, 0.0), nu, nv, uvs=uvs)


def unlit(doc, spec):
    tex = doc.texture("letter_f", png_rgba(16, 16, letter_f))
    red_lit = pbr(doc, "red_lit", (0.85, 0.2, 0.15))
    red_unlit = pbr(doc, "red_unlit", (0.85, 0.2, 0.15), unlit=True)
    rainbow_unlit = pbr(doc, "vertex_colour_x_base_unlit", (1.0, 0.8, 0.6), unlit=True)
    card_unlit = pbr(doc, "texture_x_base_unlit", (0.9, 1.0, 0.8), unlit=True, texture=tex, double_sided=True)
    nodes = [common.floor(doc, 9, 5, 0.25)]
    ball = mesh.sphere(0.5, 48, 32)
    xs = common.row_x(4, 1.4)
    nodes.append(doc.node("sphere_lit", doc.mesh("sphere_lit", [(ball, red_lit)]), translation=(xs[0], 0.5, 0)))
    nodes.append(doc.node("sphere_unlit", doc.mesh("sphere_unlit", [(ball, red_unlit)]), translation=(xs[1], 0.5, 0)))
    rainbow = common.hue_colors(mesh.sphere(0.5, 48, 32))
    nodes.append(doc.node("sphere_unlit_vertex_colours", doc.mesh("sphere_unlit_vertex_colours",
                                                                  [(rainbow, rainbow_unlit)]),
                          translation=(xs[2], 0.5, 0)))
    nodes.append(doc.node("card_unlit_textured", doc.mesh("card_unlit_textured", [(card(0.9, 0.9), card_unlit)]),
                          translation=(xs[3], 0.55, 0)))
    nodes.append(ff.point_light(doc, "key", (-2.5, 3.0, 2.5), (1, 1, 1)))
    nodes.append(common.front_camera(doc, distance=6.0))
    doc.scene("unlit", nodes, ff.scene_state(), spec.DESCRIPTION)


def alpha(doc, spec):
    nodes = [common.floor(doc, 9, 6, 0.25)]
    # MASK: a card whose vertex alpha falls from 1 (left) to 0 (right); cutoff 0.5 keeps the left half,
    # alpha >= cutoff, as GL's glAlphaFunc(GL_GEQUAL, 0.5). A second card with cutoff 0.25 keeps more.
    fade = mesh.with_colors(card(1.0, 1.0, 16, 4, uvs=False), lambda p, n: (1.0, 1.0, 1.0, 0.5 - p[0]))
    mask50 = pbr(doc, "mask_cutoff_0.5", (0.2, 0.75, 0.3), alpha_mode="MASK", double_sided=True)
    mask25 = pbr(doc, "mask_cutoff_0.25", (0.2, 0.55, 0.85), alpha_mode="MASK", cutoff=0.25, double_sided=True)
    nodes.append(doc.node("card_mask_0.5", doc.mesh("card_mask_0.5", [(fade, mask50)]), translation=(-2.6, 0.6, 0)))
    nodes.append(doc.node("card_mask_0.25", doc.mesh("card_mask_0.25", [(fade, mask25)]), translation=(-1.4, 0.6, 0)))
    # BLEND: an opaque box behind three overlapping translucent spheres at different depths (drawn back to
    # front whatever their node order), and a translucent card in front of them all, listed first.
    box = pbr(doc, "opaque_box", (0.85, 0.85, 0.8))
    nodes.append(doc.node("opaque_box", doc.mesh("opaque_box", [(mesh.box((1.6, 1.1, 0.3), (8, 6, 2)), box)]),
                          translation=(1.2, 0.55, -1.2)))
    glass = mesh.sphere(0.45, 40, 28)
    card_glass = pbr(doc, "blend_card_yellow", (1.0, 0.9, 0.2, 0.35), alpha_mode="BLEND", double_sided=True)
    nodes.append(doc.node("card_blend_front", doc.mesh("card_blend_front", [(card(2.2, 0.5, 8, 2, uvs=False), card_glass)]),
                          translation=(1.2, 0.45, 1.1)))
    for name, colour, pos in (("sphere_blend_red_near", (0.95, 0.15, 0.1, 0.5), (0.9, 0.5, 0.5)),
                              ("sphere_blend_green_far", (0.15, 0.85, 0.2, 0.5), (1.5, 0.55, -0.4)),
                              ("sphere_blend_blue_middle", (0.15, 0.3, 0.95, 0.6), (1.2, 0.9, 0.05))):
        m = pbr(doc, name, colour, alpha_mode="BLEND")
        nodes.append(doc.node(name, doc.mesh(name, [(glass, m)]), translation=pos))
    nodes.append(ff.point_light(doc, "key", (-2.0, 3.0, 3.0), (1, 1, 1)))
    nodes.append(common.front_camera(doc, target=(0.0, 0.5, 0.0), distance=6.0, height=2.0))
    doc.scene("alpha", nodes, ff.scene_state(), spec.DESCRIPTION)


def texture_transform(doc, spec):
    tex = doc.texture("letter_f", png_rgba(16, 16, letter_f))
    cases = [("identity", None),
             ("offset", {"offset": [0.25, 0.5]}),
             ("rotation_30", {"rotation": math.radians(30.0)}),
             ("scale_2x3", {"scale": [2.0, 3.0]}),
             ("offset_rotation_scale", {"offset": [0.5, -0.25], "rotation": math.radians(-45.0), "scale": [1.5, 0.75]})]
    nodes = [common.floor(doc, 9, 5, 0.25)]
    xs = common.row_x(len(cases), 1.15)
    g = card(1.0, 1.0)
    for x, (name, t) in zip(xs, cases):
        m = pbr(doc, f"texture_{name}", (1, 1, 1), texture=tex, transform=t, double_sided=True)
        nodes.append(doc.node(f"card_{name}", doc.mesh(f"card_{name}", [(g, m)]), translation=(x, 0.6, 0)))
    nodes.append(ff.directional_light(doc, "key", (0.2, -0.3, -1.0), (1, 1, 1)))
    nodes.append(common.front_camera(doc, target=(0.0, 0.55, 0.0), distance=5.0, height=1.2))
    doc.scene("texture_transform", nodes, ff.scene_state(), spec.DESCRIPTION)


SCENES = [
    Spec("demo_unlit", "KHR_materials_unlit: a lit red sphere beside the same material unlit (flat base colour), "
         "an unlit sphere showing vertex colour x base colour, and an unlit textured card (texture x base colour).",
         "KHR_materials_unlit as glDisable(GL_LIGHTING) for the material's draws", unlit),
    Spec("demo_alpha", "glTF alphaMode: two MASK cards whose vertex alpha fades left to right, cut at 0.5 and "
         "0.25 (the alpha test); three overlapping BLEND spheres and a translucent card in front of an opaque "
         "box, blended back to front.",
         "alphaMode MASK (glAlphaFunc(GL_GEQUAL, cutoff)) and BLEND (glBlendFunc, no depth writes, back to front)",
         alpha),
    Spec("demo_texture_transform", "KHR_texture_transform: the same 'F' texture untransformed, offset, rotated "
         "by 30 degrees, scaled 2x3, and all three at once.",
         "KHR_texture_transform as the GL_TEXTURE matrix (T x R x S)", texture_transform),
]
