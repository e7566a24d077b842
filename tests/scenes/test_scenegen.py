#!/usr/bin/env python3
"""Checks of the scene generator (tools/scenegen) and the committed scenes, standard library only:
mesh builders (unit outward normals, CCW fronts, no degenerate triangles), determinism, the glTF layout
(alignment, POSITION bounds, buffer sizes) and the LAMPA_fixed_function names and value ranges.
Run: python3 tests/scenes/test_scenegen.py"""
import json
import math
import os
import struct
import sys
import unittest

sys.dont_write_bytecode = True
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "scenegen"))

from sglib import mesh, vec  # noqa: E402
import generate  # noqa: E402

SCENE_KEYS = {"lighting", "lightModel", "normalize", "rescaleNormal", "shadeModel", "frontFace", "cullFace", "lights", "texGen",
              "fog", "clearColor"}
NODE_KEYS = {"lights", "lighting", "lightModel", "normalize", "rescaleNormal", "frontFace", "cullFace",
             "projectionMatrix",  # LAMPA_fixed_function 1.1 node blocks
             "depth", "blend", "colorMask", "alphaTest", "line", "point", "scissor", "polygonOffset", "stencil",
             "depthRange", "logicOp", "polygonMode", "clear", "fog", "textureUnits"}  # 1.2
LIGHT_MODEL_KEYS = {"ambient", "localViewer", "twoSide", "colorControl"}
LIGHT_KEYS = {"ambient", "diffuse", "specular", "spotCutoff", "spotExponent", "spotDirection", "attenuation"}
FACE_KEYS = {"ambient", "diffuse", "specular", "emission", "shininess"}
ENUMS = {"colorControl": {"SINGLE_COLOR", "SEPARATE_SPECULAR_COLOR"}, "shadeModel": {"SMOOTH", "FLAT"},
         "frontFace": {"CCW", "CW"}, "cullFace": {"FRONT", "BACK", "FRONT_AND_BACK", "NONE"}}
CM_FACES = {"FRONT", "BACK", "FRONT_AND_BACK"}
CM_MODES = {"EMISSION", "AMBIENT", "DIFFUSE", "SPECULAR", "AMBIENT_AND_DIFFUSE"}
GLTF_FEATURE_SCENES = {"demo_unlit.gltf", "demo_alpha.gltf", "demo_texture_transform.gltf"}  # plain glTF materials


def closed_shapes():
    return {"box": (mesh.box((1, 2, 3), (3, 4, 5)), (0, 0, 0)),
            "cylinder": (mesh.cylinder(0.5, 2.0, 24, 3, y0=-1.0, cap_rings=2), (0, 0, 0)),
            "cone": (mesh.cone(0.5, 1.0, 16, 3, y0=-0.25), (0, 0, 0)),
            "sphere": (mesh.sphere(0.7, 24, 12, center=(1, 2, 3)), (1, 2, 3))}


class MeshBuilders(unittest.TestCase):
    def test_closed_shapes_face_outwards(self):
        for name, (g, centre) in closed_shapes().items():
            mesh.check(g, name)
            for k in range(0, len(g.indices), 3):
                a, b, c = (g.positions[i] for i in g.indices[k:k + 3])
                face = vec.cross(vec.sub(b, a), vec.sub(c, a))
                mid = vec.scale(vec.add(vec.add(a, b), c), 1 / 3)
                self.assertGreater(vec.dot(face, vec.sub(mid, centre)), 0, f"{name} triangle {k // 3} faces inwards")

    def test_closed_shapes_are_watertight_in_area(self):
        # The signed volume of a closed, outward-wound mesh is positive and close to the analytic one.
        g, _ = closed_shapes()["box"]
        vol = sum(vec.dot(g.positions[g.indices[k]], vec.cross(g.positions[g.indices[k + 1]],
                                                               g.positions[g.indices[k + 2]]))
                  for k in range(0, len(g.indices), 3)) / 6
        self.assertAlmostEqual(vol, 6.0, places=9)

    def test_plane_and_patch_face_their_normal(self):
        g = mesh.plane(2, 3, 4, 5)
        mesh.check(g, "plane")
        self.assertTrue(all(n == (0.0, 1.0, 0.0) for n in g.normals))
        self.assertEqual(g.triangle_count(), 40)

    def test_inside_out_and_flip(self):
        g = mesh.frustum(1.0, 0.5, 1.0, 12, 2)
        mesh.check(mesh.turn_inside_out(g), "inside")
        with self.assertRaises(AssertionError):
            mesh.check(mesh.flip_winding(g), "flipped")

    def test_look_rotation(self):
        for f in [(0, 0, -1), (1, 0, 0), (0, -1, 0), (0.3, -0.5, 0.8)]:
            r = vec.look_rotation(f)
            minus_z = (-r[0][2], -r[1][2], -r[2][2])
            for a, b in zip(minus_z, vec.normalize(f)):
                self.assertAlmostEqual(a, b, places=12)


def load(name):
    with open(os.path.join(ROOT, "scenes", name)) as f:
        return json.load(f)


class CommittedScenes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.names = sorted(n for n in os.listdir(os.path.join(ROOT, "scenes")) if n.endswith(".gltf"))

    def test_generator_is_deterministic(self):
        self.assertEqual(generate.build_all(["demo_cull", "demo_shade_flat"]),
                         generate.build_all(["demo_cull", "demo_shade_flat"]))

    def test_enough_scenes(self):
        self.assertIn("room.gltf", self.names)
        self.assertGreaterEqual(len([n for n in self.names if n.startswith("demo_")]), 11)

    def test_layout_and_bounds(self):
        for name in self.names:
            doc = load(name)
            with open(os.path.join(ROOT, "scenes", doc["buffers"][0]["uri"]), "rb") as f:
                data = f.read()
            self.assertEqual(len(doc["buffers"]), 1, name)
            self.assertEqual(len(data), doc["buffers"][0]["byteLength"], name)
            for v in doc["bufferViews"]:
                self.assertEqual(v["byteOffset"] % 4, 0, name)
            for mesh_ in doc["meshes"]:
                for p in mesh_["primitives"]:
                    acc = doc["accessors"][p["attributes"]["POSITION"]]
                    view = doc["bufferViews"][acc["bufferView"]]
                    vals = struct.unpack_from(f"<{acc['count'] * 3}f", data, view["byteOffset"])
                    self.assertEqual(acc["min"], [min(vals[k::3]) for k in range(3)], name)
                    self.assertEqual(acc["max"], [max(vals[k::3]) for k in range(3)], name)

    def test_extension_names_and_ranges(self):
        for name in self.names:
            doc = load(name)
            self.assertIn("LAMPA_fixed_function", doc["extensionsUsed"], name)
            self.assertNotIn("extensionsRequired", doc, name)
            self.assertTrue(doc["asset"]["extras"]["description"], name)
            self.assertTrue(doc.get("cameras"), name)
            for s in doc["scenes"]:
                ext = s["extensions"]["LAMPA_fixed_function"]
                self.assertLessEqual(set(ext), SCENE_KEYS, name)
                self.assertLessEqual(set(ext["lightModel"]), LIGHT_MODEL_KEYS, name)
                for key, allowed in ENUMS.items():
                    value = ext["lightModel"].get(key) if key == "colorControl" else ext.get(key)
                    if value is not None:
                        self.assertIn(value, allowed, f"{name}: {key}")
            lights = doc.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])
            self.assertLessEqual(len(lights), 8, name)
            for n in doc["nodes"]:
                block = n.get("extensions", {}).get("LAMPA_fixed_function")
                if block is None:
                    continue
                self.assertIn("mesh", n, name)  # a block applies to the node's own draws only
                self.assertLessEqual(set(block), NODE_KEYS, name)
                self.assertLessEqual(set(block.get("lightModel", {})), LIGHT_MODEL_KEYS, name)
                for i in block.get("lights", []):
                    self.assertLess(i, len(lights), name)
                if "projectionMatrix" in block:
                    self.assertEqual(len(block["projectionMatrix"]), 16, name)
            if lights:
                self.assertIn("KHR_lights_punctual", doc["extensionsUsed"], name)
            for light in lights:
                ext = light["extensions"]["LAMPA_fixed_function"]
                self.assertLessEqual(set(ext), LIGHT_KEYS, name)
                cutoff = ext.get("spotCutoff", 180)
                self.assertTrue(0 <= cutoff <= 90 or cutoff == 180, name)
                self.assertTrue(0 <= ext.get("spotExponent", 0) <= 128, name)
                if light["type"] == "spot":
                    outer = light["spot"]["outerConeAngle"]
                    self.assertAlmostEqual(math.degrees(outer), cutoff, places=3, msg=name)
                    self.assertLessEqual(outer, math.pi / 2 + 1e-9, name)
            for m in doc["materials"]:
                self.assertIn("pbrMetallicRoughness", m, name)
                ext = m.get("extensions", {}).get("LAMPA_fixed_function")
                if ext is None:  # a plain glTF material, mapped (the glTF-feature demos: demos_gltf.py)
                    self.assertTrue(name in GLTF_FEATURE_SCENES, name)
                    continue
                for face in ("front", "back"):
                    if face in ext:
                        self.assertLessEqual(set(ext[face]), FACE_KEYS, name)
                        self.assertTrue(0 <= ext[face]["shininess"] <= 128, name)
                if "colorMaterial" in ext:
                    self.assertIn(ext["colorMaterial"]["face"], CM_FACES, name)
                    self.assertIn(ext["colorMaterial"]["mode"], CM_MODES, name)

    def test_gltf_feature_demos(self):
        unlit = load("demo_unlit.gltf")
        self.assertIn("KHR_materials_unlit", unlit["extensionsUsed"])  # not required: others fall back to PBR
        self.assertTrue(any("KHR_materials_unlit" in m.get("extensions", {}) for m in unlit["materials"]))
        modes = {m.get("alphaMode", "OPAQUE") for m in load("demo_alpha.gltf")["materials"]}
        self.assertEqual(modes, {"OPAQUE", "MASK", "BLEND"})
        xf = load("demo_texture_transform.gltf")
        transforms = [m["pbrMetallicRoughness"]["baseColorTexture"].get("extensions", {}).get("KHR_texture_transform")
                      for m in xf["materials"] if "baseColorTexture" in m["pbrMetallicRoughness"]]
        self.assertEqual(sum(t is not None for t in transforms), 4)

    def test_room(self):
        doc = load("room.gltf")
        cams = {c["name"] for c in doc["cameras"]}
        self.assertLessEqual({"door", "table", "eye_level"}, cams)
        eye = next(n for n in doc["nodes"] if n.get("name") == "eye_level")
        self.assertNotIn("rotation", eye)  # looks horizontally along -z, no pitch
        types = sorted(l["type"] for l in doc["extensions"]["KHR_lights_punctual"]["lights"])
        self.assertEqual(types, ["point", "spot"])
        size = os.path.getsize(os.path.join(ROOT, "scenes", "room.bin"))
        self.assertLess(size, 3_000_000)


if __name__ == "__main__":
    unittest.main(verbosity=1)
