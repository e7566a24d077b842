"""A deterministic glTF 2.0 writer: one external .bin per file, 4-byte aligned bufferViews, POSITION min/max,
objects kept in creation order and floats written with a fixed rounding, so the same input gives the same
bytes on every run."""
import struct

ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963
FLOAT = 5126
UNSIGNED_SHORT = 5123
UNSIGNED_INT = 5125
TRIANGLES = 4

GENERATOR = "lampa scenegen (tools/scenegen/generate.py)"
FLOAT_DIGITS = 6


def f32(x):
    """x rounded to the nearest float32, as a Python float."""
    return struct.unpack("<f", struct.pack("<f", x))[0]


class Exact(float):
    """A float written with full precision (accessor min/max must equal the float32 data exactly)."""


def _clean(obj):
    if isinstance(obj, Exact):
        return float(obj) + 0.0
    if isinstance(obj, float):
        r = round(obj, FLOAT_DIGITS)
        return 0.0 if r == 0 else r  # no "-0.0"
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    return obj


def _dump(obj, indent=0):
    """JSON with one level of indentation per nesting, arrays of numbers kept on one line."""
    pad, pad1 = "  " * indent, "  " * (indent + 1)
    if isinstance(obj, dict):
        if not obj:
            return "{}"
        items = [f'{pad1}"{k}": {_dump(v, indent + 1)}' for k, v in obj.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(obj, list):
        if not obj:
            return "[]"
        if all(not isinstance(v, (dict, list)) for v in obj):
            return "[" + ", ".join(_dump(v) for v in obj) + "]"
        return "[\n" + ",\n".join(pad1 + _dump(v, indent + 1) for v in obj) + "\n" + pad + "]"
    if isinstance(obj, bool):
        return "true" if obj else "false"
    if isinstance(obj, str):
        import json
        return json.dumps(obj, ensure_ascii=True)
    if isinstance(obj, float):
        return repr(obj)
    if isinstance(obj, int):
        return str(obj)
    if obj is None:
        return "null"
    raise TypeError(f"cannot write {type(obj)}")


class Document:
    """Collects glTF objects; `lights` and `extensions_used` are filled by the helpers in ff.py."""

    def __init__(self, name, description, copyright_text=None):
        self.name = name
        self.asset = {"version": "2.0", "generator": GENERATOR, "extras": {"description": description}}
        if copyright_text:
            self.asset["copyright"] = copyright_text
        self.bin = bytearray()
        self.buffer_views, self.accessors = [], []
        self.meshes, self.materials, self.nodes, self.cameras, self.scenes = [], [], [], [], []
        self.lights = []
        self.images, self.samplers, self.textures = [], [], []
        self.extensions_used = set()
        self._geometry_cache = {}

    # --- binary data ---------------------------------------------------------------------------------------
    def _view(self, data, target):
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data), "target": target}
        self.bin += data
        self.buffer_views.append(view)
        return len(self.buffer_views) - 1

    def _float_accessor(self, values, type_, with_bounds=False):
        flat = [f32(c) for v in values for c in v]
        data = struct.pack(f"<{len(flat)}f", *flat)
        acc = {"bufferView": self._view(data, ARRAY_BUFFER), "componentType": FLOAT,
               "count": len(values), "type": type_}
        if with_bounds:
            n = len(values[0])
            acc["min"] = [Exact(min(flat[k::n])) for k in range(n)]
            acc["max"] = [Exact(max(flat[k::n])) for k in range(n)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def _index_accessor(self, indices, vertex_count):
        if vertex_count <= 65535:
            ctype, data = UNSIGNED_SHORT, struct.pack(f"<{len(indices)}H", *indices)
        else:
            ctype, data = UNSIGNED_INT, struct.pack(f"<{len(indices)}I", *indices)
        self.accessors.append({"bufferView": self._view(data, ELEMENT_ARRAY_BUFFER), "componentType": ctype,
                               "count": len(indices), "type": "SCALAR"})
        return len(self.accessors) - 1

    def geometry(self, g):
        """Accessors of a geometry (written once, shared by every mesh that uses it)."""
        key = id(g)
        if key not in self._geometry_cache:
            attrs = {"POSITION": self._float_accessor(g.positions, "VEC3", with_bounds=True),
                     "NORMAL": self._float_accessor(g.normals, "VEC3")}
            if g.colors is not None:
                attrs["COLOR_0"] = self._float_accessor(g.colors, "VEC4")
            if getattr(g, "uvs", None) is not None:
                attrs["TEXCOORD_0"] = self._float_accessor(g.uvs, "VEC2")
            if getattr(g, "uvs1", None) is not None:  # a second set (a light map's, LAMPA_fixed_function textureUnits)
                attrs["TEXCOORD_1"] = self._float_accessor(g.uvs1, "VEC2")
            self._geometry_cache[key] = (g, attrs, self._index_accessor(g.indices, g.vertex_count()))
        _, attrs, idx = self._geometry_cache[key]
        return dict(attrs), idx

    # --- objects -----------------------------------------------------------------------------------------
    def add_material(self, material):
        self.materials.append(material)
        if "LAMPA_fixed_function" in material.get("extensions", {}):
            self.extensions_used.add("LAMPA_fixed_function")
        return len(self.materials) - 1

    def texture(self, name, png, mag_filter=9728, min_filter=9728, wrap=10497):
        """A texture whose PNG bytes live in the buffer (bufferView image); the sampler defaults to NEAREST
        filters (9728) with REPEAT wrapping (10497). Returns the texture index."""
        while len(self.bin) % 4:
            self.bin.append(0)
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(png)}
        self.bin += png
        self.buffer_views.append(view)
        self.images.append({"name": name, "bufferView": len(self.buffer_views) - 1, "mimeType": "image/png"})
        self.samplers.append({"magFilter": mag_filter, "minFilter": min_filter, "wrapS": wrap, "wrapT": wrap})
        self.textures.append({"name": name, "source": len(self.images) - 1, "sampler": len(self.samplers) - 1})
        return len(self.textures) - 1

    def mesh(self, name, parts):
        """parts: [(Geometry, material index)]; a Geometry with a `mode` (mesh.lines) is that primitive."""
        prims = []
        for g, mat in parts:
            attrs, idx = self.geometry(g)
            # A geometry's mode: triangles unless it says (lines.py: LINES 1, LINE_LOOP 2, LINE_STRIP 3).
            prims.append({"attributes": attrs, "indices": idx, "material": mat, "mode": getattr(g, "mode", TRIANGLES)})
        self.meshes.append({"name": name, "primitives": prims})
        return len(self.meshes) - 1

    def node(self, name, mesh=None, translation=None, rotation=None, scale=None, camera=None, light=None,
             children=None, extras=None, fixed_function=None):
        """fixed_function: the node's LAMPA_fixed_function 1.1 state block (its own mesh draws)."""
        n = {"name": name}
        if mesh is not None:
            n["mesh"] = mesh
        if camera is not None:
            n["camera"] = camera
        if light is not None:
            n["extensions"] = {"KHR_lights_punctual": {"light": light}}
        if fixed_function is not None:
            n.setdefault("extensions", {})["LAMPA_fixed_function"] = fixed_function
            self.extensions_used.add("LAMPA_fixed_function")
        if translation is not None and tuple(translation) != (0, 0, 0):
            n["translation"] = list(translation)
        if rotation is not None and tuple(rotation) != (0, 0, 0, 1):
            n["rotation"] = list(rotation)
        if scale is not None and tuple(scale) != (1, 1, 1):
            n["scale"] = list(scale)
        if children:
            n["children"] = list(children)
        if extras:
            n["extras"] = extras
        self.nodes.append(n)
        return len(self.nodes) - 1

    def camera(self, name, yfov, znear=0.05, zfar=100.0):
        """A perspective camera; aspectRatio is left out so the render target's aspect is used."""
        self.cameras.append({"name": name, "type": "perspective",
                             "perspective": {"yfov": yfov, "znear": znear, "zfar": zfar}})
        return len(self.cameras) - 1

    def scene(self, name, nodes, fixed_function=None, description=None):
        s = {"name": name, "nodes": list(nodes)}
        if fixed_function is not None:
            s["extensions"] = {"LAMPA_fixed_function": fixed_function}
            self.extensions_used.add("LAMPA_fixed_function")
        if description:
            s["extras"] = {"description": description}
        self.scenes.append(s)
        return len(self.scenes) - 1

    # --- output ------------------------------------------------------------------------------------------
    def camera_names(self):
        return [c["name"] for c in self.cameras]

    def write(self, bin_name):
        """(json bytes, bin bytes) of the document, the buffer referring to `bin_name`."""
        while len(self.bin) % 4:
            self.bin.append(0)
        doc = {"asset": self.asset}
        if self.extensions_used:
            doc["extensionsUsed"] = sorted(self.extensions_used)
        if self.lights:
            doc["extensions"] = {"KHR_lights_punctual": {"lights": self.lights}}
        doc["scene"] = 0
        doc["scenes"] = self.scenes
        doc["nodes"] = self.nodes
        for key, items in (("cameras", self.cameras), ("meshes", self.meshes), ("materials", self.materials),
                           ("textures", self.textures), ("images", self.images), ("samplers", self.samplers),
                           ("accessors", self.accessors), ("bufferViews", self.buffer_views)):
            if items:
                doc[key] = items
        doc["buffers"] = [{"uri": bin_name, "byteLength": len(self.bin)}]
        return (_dump(_clean(doc)) + "\n").encode("ascii"), bytes(self.bin)
