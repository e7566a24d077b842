"""Helpers that emit LAMPA_fixed_function (docs/LAMPA_fixed_function.md) next to the core glTF
and KHR_lights_punctual objects, plus camera and light nodes."""
import math

from . import vec
from .gltf import Exact

EXT = "LAMPA_fixed_function"
KHR_LIGHTS = "KHR_lights_punctual"


def rgba(c):
    """(r, g, b) or (r, g, b, a) -> [r, g, b, a] floats."""
    c = [float(x) for x in c]
    return c + [1.0] if len(c) == 3 else c


def _clamp01(x):
    return min(1.0, max(0.0, x))


def quat(q):
    """A quaternion written with 8 decimals (unit length well within the validator's tolerance)."""
    return [Exact(round(c, 8) + 0.0) for c in q]


# --- materials -----------------------------------------------------------------------------------------------

def face(diffuse, ambient=None, specular=(0, 0, 0), emission=(0, 0, 0), shininess=0.0):
    """One glMaterial face; ambient defaults to the diffuse colour (the usual GL practice)."""
    return {"ambient": rgba(ambient if ambient is not None else diffuse), "diffuse": rgba(diffuse),
            "specular": rgba(specular), "emission": rgba(emission), "shininess": float(shininess)}


def material(doc, name, front, back=None, color_material=None, double_sided=False, metallic=False):
    """A glTF material with the GL parameters in the extension and a PBR approximation for other viewers.
    color_material: None or (face, mode), e.g. ("FRONT_AND_BACK", "AMBIENT_AND_DIFFUSE")."""
    ext = {"front": front}
    if back is not None:
        ext["back"] = back
    if color_material is not None:
        ext["colorMaterial"] = {"face": color_material[0], "mode": color_material[1]}
    has_specular = any(c > 0 for c in front["specular"][:3])
    roughness = math.sqrt(2.0 / (front["shininess"] + 2.0)) if has_specular else 1.0
    pbr = {"baseColorFactor": [_clamp01(c) for c in front["diffuse"]],  # M1: = GL_DIFFUSE (one truth per value)
           "metallicFactor": 1.0 if metallic else 0.0,
           "roughnessFactor": max(0.05, min(1.0, roughness))}
    m = {"name": name, "pbrMetallicRoughness": pbr}
    emissive = [_clamp01(c) for c in front["emission"][:3]]
    if any(emissive):
        m["emissiveFactor"] = emissive
    if double_sided:
        m["doubleSided"] = True
    m["extensions"] = {EXT: ext}
    return doc.add_material(m)


# --- lights ----------------------------------------------------------------------------------------------

def _spot_inner_cone(exponent, outer):
    """The innerConeAngle that KHR's mapping to GL (rule L5: cos((inner + outer) / 2)^e = 0.5) turns into this
    exponent, or None when KHR cannot say it (exponent 0, or a cone it would need wider than the outer one)."""
    if not exponent:
        return None
    inner = 2.0 * math.acos(0.5 ** (1.0 / exponent)) - outer
    return inner if 0.0 <= inner < outer else None


def light(doc, name, kind, diffuse, specular=None, ambient=(0, 0, 0), attenuation=None, cutoff=None,
          exponent=None, spot_direction=None):
    """A KHR_lights_punctual light ('point', 'spot', 'directional') carrying the exact GL colours.
    cutoff/exponent: GL_SPOT_CUTOFF (degrees) / GL_SPOT_EXPONENT; a spot light needs a cutoff in (0, 90].
    One truth per value (docs/LAMPA_fixed_function.md): the KHR fields say what they can, equal to the GL values
    through rules L1-L6 (a field KHR cannot make equal is left out, at its default); the extension holds the
    exact GL values."""
    diffuse, attenuation = rgba(diffuse), [float(k) for k in (attenuation or (1.0, 0.0, 0.0))]
    khr = {"name": name, "type": kind}
    brightest = max(diffuse[:3])
    if kind == "directional" and brightest > 1.0:
        khr["color"], khr["intensity"] = [c / brightest for c in diffuse[:3]], brightest  # L2: color x intensity
    elif brightest <= 1.0:
        khr["color"] = [_clamp01(c) for c in diffuse[:3]]  # L2 (intensity 1) / L3: color
        if kind != "directional" and attenuation[:2] == [1.0, 0.0] and attenuation[2] > 0.0:
            khr["intensity"] = Exact(1.0 / attenuation[2])  # L3: attenuation (1, 0, 1 / intensity)
    ext = {"ambient": rgba(ambient), "diffuse": diffuse,
           "specular": rgba(specular if specular is not None else diffuse)}
    if kind == "spot":
        if cutoff is None or not 0 < cutoff <= 90:
            raise ValueError(f"{name}: a spot light needs a cutoff in (0, 90]")
        outer = math.radians(cutoff)
        khr["spot"] = {"outerConeAngle": Exact(outer)}
        inner = _spot_inner_cone(exponent, outer)
        if inner is not None:
            khr["spot"]["innerConeAngle"] = Exact(inner)
    if cutoff is not None:
        ext["spotCutoff"] = float(cutoff)
        ext["spotExponent"] = float(exponent or 0.0)
    if spot_direction is not None:
        ext["spotDirection"] = [float(c) for c in vec.normalize(spot_direction)]
    if kind != "directional":
        ext["attenuation"] = attenuation
    elif attenuation != [1.0, 0.0, 0.0]:
        raise ValueError(f"{name}: GL ignores attenuation on directional lights; leave it out")
    khr["extensions"] = {EXT: ext}
    doc.lights.append(khr)
    doc.extensions_used.update({KHR_LIGHTS, EXT})
    return len(doc.lights) - 1


def light_node(doc, light_index, name, position, direction=None):
    """A node carrying a light at `position`, its -Z along `direction` (spot / directional aim)."""
    rot = quat(vec.look_quat(direction)) if direction is not None else None
    return doc.node(name, translation=position, rotation=rot, light=light_index)


def point_light(doc, name, position, diffuse, **kw):
    return light_node(doc, light(doc, name, "point", diffuse, **kw), name, position)


def spot_light(doc, name, position, direction, diffuse, cutoff, exponent=0.0, **kw):
    idx = light(doc, name, "spot", diffuse, cutoff=cutoff, exponent=exponent, **kw)
    return light_node(doc, idx, name, position, direction)


def directional_light(doc, name, direction, diffuse, **kw):
    """Shines along `direction` (the node's -Z); the node sits at the origin."""
    return light_node(doc, light(doc, name, "directional", diffuse, **kw), name, None, direction)


# --- cameras and scenes -------------------------------------------------------------------------------------

def camera_node(doc, name, eye, target=None, yfov_deg=45.0, znear=0.05, zfar=100.0, rotation=None):
    """A named camera at `eye` looking at `target` (or with an explicit rotation quaternion)."""
    cam = doc.camera(name, math.radians(yfov_deg), znear, zfar)
    if rotation is None:
        rotation = vec.look_quat(vec.sub(target, eye))
    return doc.node(name, translation=eye, rotation=quat(rotation), camera=cam)


def scene_state(lighting=True, ambient=(0.2, 0.2, 0.2), local_viewer=False, two_side=False,
                color_control="SINGLE_COLOR", normalize=False, rescale_normal=False, shade="SMOOTH",
                front_face="CCW", cull="BACK", omit=()):
    """The scene's GL switches, every field written out (GL defaults unless told) except those in `omit`."""
    s = {"lighting": lighting,
         "lightModel": {"ambient": rgba(ambient), "localViewer": local_viewer, "twoSide": two_side,
                        "colorControl": color_control},
         "normalize": normalize, "rescaleNormal": rescale_normal, "shadeModel": shade,
         "frontFace": front_face, "cullFace": cull}
    for key in omit:
        if key == "twoSide":
            del s["lightModel"]["twoSide"]
        else:
            del s[key]
    return s
