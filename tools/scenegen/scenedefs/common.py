"""Shared pieces of the demo scenes: a tessellated floor, rows of spheres, light markers, standard cameras."""
import colorsys
import math

from sglib import ff, mesh

FLOOR_GREY = ff.face((0.55, 0.55, 0.55))


def floor(doc, size_x, size_z, spacing, material=None, center=(0.0, 0.0, 0.0), name="floor"):
    """A horizontal floor with vertices every `spacing` metres (Gouraud pools need them)."""
    mat = material if material is not None else ff.material(doc, "floor_matte_grey", FLOOR_GREY)
    nx, nz = max(1, round(size_x / spacing)), max(1, round(size_z / spacing))
    return doc.node(name, doc.mesh(name, [(mesh.plane(size_x, size_z, nx, nz, center), mat)]))


def row_x(count, spacing, x0=None):
    """x coordinates of `count` objects `spacing` apart, centred on 0."""
    start = -(count - 1) * spacing / 2 if x0 is None else x0
    return [start + i * spacing for i in range(count)]


def sphere_row(doc, materials, names, radius=0.5, spacing=1.3, y=None, z=0.0, segments=48, rings=32,
               geometry=None):
    """One sphere per material along x, resting on y = 0 unless y is given; they share one geometry."""
    g = geometry if geometry is not None else mesh.sphere(radius, segments, rings)
    cy = radius if y is None else y
    nodes = []
    for x, mat, name in zip(row_x(len(materials), spacing), materials, names):
        nodes.append(doc.node(name, doc.mesh(name, [(g, mat)]), translation=(x, cy, z)))
    return nodes


def marker_material(doc):
    return ff.material(doc, "marker_emissive", ff.face((0, 0, 0), ambient=(0, 0, 0), emission=(1.0, 1.0, 0.85)))


def marker(doc, name, position, material, radius=0.04):
    """A small emissive ball showing where a light is (it is not lit by it in any meaningful way)."""
    g = mesh.sphere(radius, 12, 6)
    return doc.node(name, doc.mesh(name, [(g, material)]), translation=position)


def hue_colors(g, saturation=0.85, value=1.0):
    """COLOR_0 from the angle around +Y (a rainbow), darker towards the bottom."""
    ys = [p[1] for p in g.positions]
    lo, hi = min(ys), max(ys)

    def color(p, n):
        h = (math.atan2(-p[2], p[0]) / (2 * math.pi)) % 1.0
        v = value * (0.55 + 0.45 * ((p[1] - lo) / (hi - lo) if hi > lo else 1.0))
        return colorsys.hsv_to_rgb(h, saturation, v) + (1.0,)
    return mesh.with_colors(g, color)


def checker_colors(g, cell=0.25, palette=((0.9, 0.2, 0.15), (0.15, 0.55, 0.9), (0.95, 0.85, 0.2),
                                          (0.2, 0.8, 0.3))):
    """COLOR_0 varying per vertex in a repeating pattern (shows which vertex colours a triangle)."""
    def color(p, n):
        k = int(math.floor(p[0] / cell + 1e-9)) + 2 * int(math.floor(p[2] / cell + 1e-9))
        return tuple(palette[k % len(palette)]) + (1.0,)
    return mesh.with_colors(g, color)


def front_camera(doc, target=(0.0, 0.4, 0.0), distance=5.5, height=2.2, yfov=40.0, name="main"):
    """A camera on +z looking back at `target`."""
    eye = (target[0], height, target[2] + distance)
    return ff.camera_node(doc, name, eye, target, yfov_deg=yfov)


def top_camera(doc, height=7.0, yfov=50.0, name="top", center=(0.0, 0.0, 0.0)):
    """Looking straight down; the image's up is world -z."""
    eye = (center[0], height, center[2])
    return ff.camera_node(doc, name, eye, center, yfov_deg=yfov)
