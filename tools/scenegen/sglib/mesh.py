"""Mesh builders. Every builder returns a Geometry whose triangles are counter-clockwise when seen from the
side its normals point to (glTF's and GL's default front face), with unit normals and no degenerate
triangles; check() verifies that."""
import math

from . import vec


class Geometry:
    def __init__(self, positions=None, normals=None, indices=None, colors=None, uvs=None):
        self.positions = positions or []  # [(x, y, z)]
        self.normals = normals or []      # [(x, y, z)], unit length
        self.indices = indices or []      # flat triangle list
        self.colors = colors              # None or [(r, g, b, a)] (COLOR_0)
        self.uvs = uvs                    # None or [(u, v)] (TEXCOORD_0)

    def vertex_count(self):
        return len(self.positions)

    def triangle_count(self):
        return len(self.indices) // 3


def merge(parts):
    """One geometry from several (all with colours or none)."""
    out = Geometry(colors=[] if parts and parts[0].colors is not None else None)
    for g in parts:
        base = len(out.positions)
        out.positions += g.positions
        out.normals += g.normals
        out.indices += [base + i for i in g.indices]
        if (out.colors is None) != (g.colors is None):
            raise ValueError("merge: mixing geometries with and without colours")
        if out.colors is not None:
            out.colors += g.colors
    return out


def transform(g, rotation=vec.IDENTITY3, translation=(0.0, 0.0, 0.0), uniform_scale=1.0):
    """A copy moved by p' = R (s p) + t; normals are rotated (a uniform scale keeps them)."""
    pos = [vec.add(vec.mat3_mul_vec(rotation, vec.scale(p, uniform_scale)), translation) for p in g.positions]
    nrm = [vec.normalize(vec.mat3_mul_vec(rotation, n)) for n in g.normals]
    return Geometry(pos, nrm, list(g.indices), None if g.colors is None else list(g.colors),
                    None if g.uvs is None else list(g.uvs))


def translate(g, t):
    return transform(g, translation=t)


def flip_winding(g):
    """Same surface and normals with every triangle reversed (clockwise seen from its normal side)."""
    idx = []
    for k in range(0, len(g.indices), 3):
        a, b, c = g.indices[k:k + 3]
        idx += [a, c, b]
    return Geometry(list(g.positions), list(g.normals), idx, None if g.colors is None else list(g.colors))


def turn_inside_out(g):
    """Normals negated and winding reversed: the inner side of an open surface."""
    f = flip_winding(g)
    f.normals = [vec.scale(n, -1.0) for n in f.normals]
    return f


def with_colors(g, fn):
    """A copy with COLOR_0 = fn(position, normal) -> (r, g, b, a)."""
    out = Geometry(list(g.positions), list(g.normals), list(g.indices), uvs=None if g.uvs is None else list(g.uvs))
    out.colors = [tuple(fn(p, n)) for p, n in zip(g.positions, g.normals)]
    return out


def check(g, name="geometry"):
    """Raises if a triangle is degenerate, faces against its vertex normals, or a normal is not unit."""
    for n in g.normals:
        if abs(vec.length(n) - 1.0) > 1e-6:
            raise AssertionError(f"{name}: normal {n} is not unit length")
    for k in range(0, len(g.indices), 3):
        a, b, c = (g.positions[i] for i in g.indices[k:k + 3])
        face = vec.cross(vec.sub(b, a), vec.sub(c, a))
        if vec.length(face) < 1e-12:
            raise AssertionError(f"{name}: triangle {k // 3} is degenerate")
        nsum = (0.0, 0.0, 0.0)
        for i in g.indices[k:k + 3]:
            nsum = vec.add(nsum, g.normals[i])
        if vec.dot(face, nsum) <= 0:
            raise AssertionError(f"{name}: triangle {k // 3} is wound against its normals")


# --- flat patches ------------------------------------------------------------------------------------------

def patch(origin, u, v, nu, nv, uvs=False):
    """A flat parallelogram origin + s*u + t*v (s, t in [0, 1]) split into nu x nv quads; it faces u x v.
    uvs: TEXCOORD_0 = (s, 1 - t), so an image appears upright when v points up (glTF's uv origin is the
    image's top-left corner)."""
    n = vec.normalize(vec.cross(u, v))
    g = Geometry(uvs=[] if uvs else None)
    for j in range(nv + 1):
        for i in range(nu + 1):
            g.positions.append(vec.add(origin, vec.add(vec.scale(u, i / nu), vec.scale(v, j / nv))))
            g.normals.append(n)
            if uvs:
                g.uvs.append((i / nu, 1.0 - j / nv))
    row = nu + 1
    for j in range(nv):
        for i in range(nu):
            a = j * row + i
            g.indices += [a, a + 1, a + row + 1, a, a + row + 1, a + row]
    return g


def plane(size_x, size_z, nx, nz, center=(0.0, 0.0, 0.0)):
    """A horizontal rectangle facing +Y."""
    cx, cy, cz = center
    return patch((cx - size_x / 2, cy, cz + size_z / 2), (size_x, 0.0, 0.0), (0.0, 0.0, -size_z), nx, nz)


# Box faces: name -> (outward normal axis, u axis, v axis) with u x v = normal.
_BOX_FACES = {
    "+x": ((1, 0, 0), (0, 0, -1), (0, 1, 0)),
    "-x": ((-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    "+y": ((0, 1, 0), (1, 0, 0), (0, 0, -1)),
    "-y": ((0, -1, 0), (1, 0, 0), (0, 0, 1)),
    "+z": ((0, 0, 1), (1, 0, 0), (0, 1, 0)),
    "-z": ((0, 0, -1), (-1, 0, 0), (0, 1, 0)),
}


def box(size, segments=(1, 1, 1), center=(0.0, 0.0, 0.0), omit=()):
    """An axis-aligned box with outward faces; segments = quads along x, y, z; omit e.g. ("+y",) leaves
    that face open."""
    half = [s / 2 for s in size]
    parts = []
    for name, (n, u, v) in _BOX_FACES.items():
        if name in omit:
            continue
        ua, va = [a.index(1) if 1 in a else a.index(-1) for a in (u, v)]
        uvec = tuple(u[k] * size[k] for k in range(3))
        vvec = tuple(v[k] * size[k] for k in range(3))
        origin = tuple(center[k] + n[k] * half[k] - uvec[k] / 2 - vvec[k] / 2 for k in range(3))
        parts.append(patch(origin, uvec, vvec, segments[ua], segments[va]))
    return merge(parts)


# --- surfaces of revolution about +Y -----------------------------------------------------------------------

def revolve(profile, segments, arc=(0.0, 360.0)):
    """Revolves a profile [(r, y, nr, ny)] (listed so that its outward normal (nr, ny) is on the right of
    the direction of travel, e.g. bottom to top for an outer wall) about +Y. x = r cos(a), z = -r sin(a)."""
    g = Geometry()
    a0, a1 = arc
    full = abs(a1 - a0 - 360.0) < 1e-9
    cols = segments if full else segments + 1
    for j, (r, y, nr, ny) in enumerate(profile):
        nlen = math.hypot(nr, ny)
        for i in range(cols):
            a = math.radians(a0 + (a1 - a0) * i / segments)
            c, s = math.cos(a), math.sin(a)
            g.positions.append((r * c, y, -r * s))
            g.normals.append((nr / nlen * c, ny / nlen, -nr / nlen * s))
    for j in range(len(profile) - 1):
        r_here, r_next = profile[j][0], profile[j + 1][0]
        for i in range(segments):
            i1 = (i + 1) % cols
            p00, p10 = j * cols + i, j * cols + i1
            p01, p11 = (j + 1) * cols + i, (j + 1) * cols + i1
            if r_here > 0:
                g.indices += [p00, p10, p11]
            if r_next > 0:
                g.indices += [p00, p11, p01]
    return g


def frustum(r_bottom, r_top, height, segments, rings=1, y0=0.0, arc=(0.0, 360.0)):
    """The open side wall of a cone frustum (a cylinder when the radii match, a cone when r_top is 0)."""
    nr, ny = height, r_bottom - r_top
    prof = [(r_bottom + (r_top - r_bottom) * j / rings, y0 + height * j / rings, nr, ny) for j in range(rings + 1)]
    return revolve(prof, segments, arc)


def disc(radius, segments, rings=1, y=0.0, up=True):
    """A flat disc at height y facing +Y (up) or -Y."""
    radii = [radius * (rings - j) / rings for j in range(rings + 1)]  # outer to centre
    if up:
        prof = [(r, y, 0.0, 1.0) for r in radii]
    else:
        prof = [(r, y, 0.0, -1.0) for r in reversed(radii)]
    return revolve(prof, segments)


def cylinder(radius, height, segments, rings=1, y0=0.0, caps=True, cap_rings=1):
    parts = [frustum(radius, radius, height, segments, rings, y0)]
    if caps:
        parts += [disc(radius, segments, cap_rings, y0 + height, True), disc(radius, segments, cap_rings, y0, False)]
    return merge(parts)


def cone(radius, height, segments, rings=1, y0=0.0, cap=True):
    parts = [frustum(radius, 0.0, height, segments, rings, y0)]
    if cap:
        parts.append(disc(radius, segments, 1, y0, False))
    return merge(parts)


def sphere(radius, segments, rings, center=(0.0, 0.0, 0.0), lat=(-90.0, 90.0)):
    """A UV sphere (or a latitude band of one): `rings` steps from latitude lat[0] to lat[1]."""
    prof = []
    for j in range(rings + 1):
        phi = math.radians(lat[0] + (lat[1] - lat[0]) * j / rings)
        c, s = math.cos(phi), math.sin(phi)
        if abs(c) < 1e-12:
            c = 0.0
        prof.append((radius * c, radius * s, c, s))
    return translate(revolve(prof, segments), center)


def rod(p0, p1, radius, segments=12):
    """A capped cylinder from point p0 to point p1."""
    d = vec.sub(p1, p0)
    h = vec.length(d)
    y = vec.normalize(d)
    helper = (1.0, 0.0, 0.0) if abs(y[0]) < 0.9 else (0.0, 0.0, 1.0)
    x = vec.normalize(vec.cross(y, helper))
    z = vec.cross(x, y)
    rot = ((x[0], y[0], z[0]), (x[1], y[1], z[1]), (x[2], y[2], z[2]))
    return transform(cylinder(radius, h, segments), rot, p0)


LINES, LINE_LOOP, LINE_STRIP = 1, 2, 3


def lines(points, indices, mode=LINES, normal=(0.0, 1.0, 0.0)):
    """A line primitive (glTF mode LINES, LINE_LOOP or LINE_STRIP) through `points`, `indices` in the mode's
    order; every vertex has the one `normal` (lines are lit like any vertex)."""
    g = Geometry([tuple(map(float, p)) for p in points], [tuple(map(float, normal))] * len(points), list(indices))
    g.mode = mode
    return g


def box_edges(size, center=(0.0, 0.0, 0.0)):
    """The 12 edges of a box as LINES."""
    hx, hy, hz = (s / 2.0 for s in size)
    cx, cy, cz = center
    pts = [(cx + sx * hx, cy + sy * hy, cz + sz * hz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    edges = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]
    return lines(pts, [i for e in edges for i in e])


def helix(radius, height, turns, steps, y0=0.0):
    """A helix around +Y as one LINE_STRIP, each vertex's normal pointing away from the axis."""
    pts, normals = [], []
    for i in range(steps + 1):
        a = 2.0 * math.pi * turns * i / steps
        pts.append((radius * math.cos(a), y0 + height * i / steps, radius * math.sin(a)))
        normals.append((math.cos(a), 0.0, math.sin(a)))
    g = Geometry(pts, normals, list(range(steps + 1)))
    g.mode = LINE_STRIP
    return g
