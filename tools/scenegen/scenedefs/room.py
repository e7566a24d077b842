"""The room: the default scene. A 6 x 5 x 2.7 m room (x in [-3, 3], z in [-2.5, 2.5], floor at y = 0, door in the
+z wall) with a table, three chairs, a ceiling lamp (point light, distance attenuation) and a table lamp
(spotlight aimed at the table top). Units: metres."""
from sglib import ff, mesh, vec
from .spec import Spec

NAME = "room"
DESCRIPTION = ("Furnished room: matte walls, wooden floor and table, upholstered chairs, a brushed-metal ceiling "
               "lamp (attenuated point light) and a table lamp whose spotlight makes a pool of light on the table.")

W, D, H = 6.0, 5.0, 2.7          # room width (x), depth (z), height (y)
TABLE_C = (-0.6, -0.5)           # table centre (x, z)
TABLE_TOP_Y = 0.75
TABLE_SIZE = (1.6, 0.9)
CEILING_LIGHT = (0.0, 2.12, 0.0)
SHADE_XZ = (-0.78, -0.55)        # where the table lamp's shade hangs (pool centre below it)


def _materials(doc):
    m = {}
    m["wall"] = ff.material(doc, "wall_paint_matte", ff.face((0.78, 0.75, 0.68)))
    m["ceiling"] = ff.material(doc, "ceiling_paint_matte", ff.face((0.86, 0.86, 0.84)))
    m["floor"] = ff.material(doc, "floor_oak", ff.face((0.52, 0.34, 0.18), specular=(0.25, 0.22, 0.18),
                                                       shininess=24))
    m["table"] = ff.material(doc, "table_walnut", ff.face((0.40, 0.24, 0.12), specular=(0.32, 0.28, 0.22),
                                                          shininess=40))
    m["door"] = ff.material(doc, "door_painted_wood", ff.face((0.62, 0.60, 0.55), specular=(0.15, 0.15, 0.15),
                                                              shininess=16))
    m["fabric"] = ff.material(doc, "chair_upholstery", ff.face((0.55, 0.11, 0.08), specular=(0.04, 0.03, 0.03),
                                                               shininess=4))
    m["plastic"] = ff.material(doc, "chair_black_plastic", ff.face((0.07, 0.07, 0.07), specular=(0.45, 0.45, 0.45),
                                                                   shininess=32))
    m["metal"] = ff.material(doc, "lamp_brushed_steel",
                             ff.face((0.40, 0.40, 0.42), ambient=(0.30, 0.30, 0.32), specular=(0.85, 0.85, 0.85),
                                     shininess=96), metallic=True)
    m["brass"] = ff.material(doc, "knob_brass", ff.face((0.55, 0.42, 0.15), specular=(0.9, 0.8, 0.5), shininess=80),
                             metallic=True)
    m["bulb"] = ff.material(doc, "bulb_emissive", ff.face((0, 0, 0), ambient=(0, 0, 0), emission=(1.0, 0.96, 0.82)))
    return m


def _shell(doc, m):
    """Floor, ceiling and four walls, each finely tessellated (Gouraud needs vertices inside a light pool)."""
    hx, hz = W / 2, D / 2
    floor = mesh.plane(W, D, 72, 60)
    ceiling = mesh.patch((-hx, H, -hz), (W, 0, 0), (0, 0, D), 48, 40)                  # faces -y
    back = mesh.patch((-hx, 0, -hz), (W, 0, 0), (0, H, 0), 72, 32)                    # z = -2.5, faces +z
    front = mesh.patch((hx, 0, hz), (-W, 0, 0), (0, H, 0), 72, 32)                    # z = +2.5, faces -z
    left = mesh.patch((-hx, 0, hz), (0, 0, -D), (0, H, 0), 60, 32)                    # x = -3, faces +x
    right = mesh.patch((hx, 0, -hz), (0, 0, D), (0, H, 0), 60, 32)                    # x = +3, faces -x
    walls = mesh.merge([back, front, left, right])
    nodes = [doc.node("floor", doc.mesh("floor", [(floor, m["floor"])])),
             doc.node("ceiling", doc.mesh("ceiling", [(ceiling, m["ceiling"])])),
             doc.node("walls", doc.mesh("walls", [(walls, m["wall"])]))]
    door = mesh.box((0.9, 2.05, 0.04), (8, 16, 1), center=(0, 1.025, -0.02), omit=("+z", "-y"))  # not on wall/floor
    knob = mesh.sphere(0.03, 16, 8, center=(-0.36, 1.0, -0.07))
    nodes.append(doc.node("door", doc.mesh("door", [(door, m["door"]), (knob, m["brass"])]),
                          translation=(1.9, 0.0, hz)))
    return nodes


def _table(doc, m, top_cells=(64, 36)):
    """top_cells: the table top's quads along x and z (per-vertex lighting: the spot pool's edge follows them)."""
    tw, td = TABLE_SIZE
    top = mesh.box((tw, 0.04, td), (top_cells[0], 1, top_cells[1]), center=(0, TABLE_TOP_Y - 0.02, 0))
    legs = [mesh.box((0.06, TABLE_TOP_Y - 0.04, 0.06), (1, 4, 1), omit=("-y",),   # no faces on the floor plane
                     center=(sx * (tw / 2 - 0.08), (TABLE_TOP_Y - 0.04) / 2, sz * (td / 2 - 0.08)))
            for sx in (-1, 1) for sz in (-1, 1)]
    body = mesh.merge([top] + legs)
    return doc.node("table", doc.mesh("table", [(body, m["table"])]), translation=(TABLE_C[0], 0, TABLE_C[1]))


def _chair_mesh(doc, m):
    """A chair facing +z (the sitter looks along +z), seat centre above the origin."""
    seat = mesh.box((0.46, 0.07, 0.46), (8, 1, 8), center=(0, 0.475, 0))
    back = mesh.box((0.46, 0.46, 0.06), (8, 8, 1), center=(0, 0.78, -0.23))
    legs = [mesh.box((0.035, 0.44, 0.035), (1, 3, 1), center=(sx * 0.2, 0.22, sz * 0.2), omit=("-y",))
            for sx in (-1, 1) for sz in (-1, 1)]
    posts = [mesh.box((0.035, 0.36, 0.035), (1, 3, 1), center=(sx * 0.2, 0.69, -0.2)) for sx in (-1, 1)]
    return doc.mesh("chair", [(mesh.merge([seat, back]), m["fabric"]), (mesh.merge(legs + posts), m["plastic"])])


def _ceiling_lamp(doc, m):
    x, y, z = CEILING_LIGHT
    canopy = mesh.cylinder(0.08, 0.03, 24, y0=H - 0.03)
    stem = mesh.cylinder(0.008, H - 0.03 - 2.25, 8, caps=False, y0=2.25)
    shade_out = mesh.frustum(0.24, 0.05, 0.2, 48, 4, y0=2.05)
    shade_in = mesh.turn_inside_out(shade_out)
    shade_top = mesh.disc(0.05, 48, 1, y=2.25, up=True)
    metal = mesh.merge([canopy, stem, shade_out, shade_in, shade_top])
    bulb = mesh.sphere(0.055, 24, 12, center=(0, y, 0))
    return doc.node("ceiling_lamp", doc.mesh("ceiling_lamp", [(metal, m["metal"]), (bulb, m["bulb"])]),
                    translation=(x, 0, z))


def _table_lamp(doc, m):
    """Base near the table's back-left corner, a stem, an arm reaching over the table, a downward shade."""
    tx, tz = TABLE_C
    bx, bz = tx - 0.58, tz - 0.28                   # base centre (world)
    sx, sz = SHADE_XZ
    y0 = TABLE_TOP_Y
    shade_bottom, shade_h = y0 + 0.40, 0.16
    local = lambda x, y, z: (x - bx, y - y0, z - bz)    # lamp geometry is built relative to its base
    base = mesh.merge([mesh.frustum(0.09, 0.09, 0.025, 32), mesh.disc(0.09, 32, 2, y=0.025)])  # no bottom on the table
    stem = mesh.rod(local(bx, y0 + 0.02, bz), local(bx, y0 + 0.52, bz), 0.011, 12)
    arm = mesh.rod(local(bx, y0 + 0.52, bz), local(sx, shade_bottom + shade_h + 0.01, sz), 0.009, 12)
    shade_out = mesh.translate(mesh.frustum(0.11, 0.035, shade_h, 48, 4), local(sx, shade_bottom, sz))
    shade_in = mesh.turn_inside_out(shade_out)
    cap = mesh.translate(mesh.disc(0.035, 48), local(sx, shade_bottom + shade_h, sz))
    metal = mesh.merge([base, stem, arm, shade_out, shade_in, cap])
    bulb_c = local(sx, shade_bottom + 0.05, sz)
    bulb = mesh.sphere(0.03, 20, 10, center=bulb_c)
    node = doc.node("table_lamp", doc.mesh("table_lamp", [(metal, m["metal"]), (bulb, m["bulb"])]),
                    translation=(bx, y0, bz))
    return node, (sx, shade_bottom + 0.05, sz)


def _build(doc, spec, top_cells=(64, 36)):
    m = _materials(doc)
    nodes = _shell(doc, m)
    nodes.append(_table(doc, m, top_cells))
    chair = _chair_mesh(doc, m)
    tx, tz = TABLE_C
    nodes.append(doc.node("chair_north", chair, translation=(tx - 0.25, 0, tz - 0.62)))
    nodes.append(doc.node("chair_south", chair, translation=(tx + 0.62, 0, tz + 0.66),
                          rotation=ff.quat(vec.quat_y(188.0))))
    nodes.append(doc.node("chair_east", chair, translation=(tx + 1.12, 0, tz + 0.05),
                          rotation=ff.quat(vec.quat_y(-100.0))))
    nodes.append(_ceiling_lamp(doc, m))
    lamp_node, bulb = _table_lamp(doc, m)
    nodes.append(lamp_node)

    nodes.append(ff.point_light(doc, "ceiling_light", CEILING_LIGHT, (1.0, 0.93, 0.80), specular=(0.9, 0.86, 0.76),
                                ambient=(0.06, 0.06, 0.05), attenuation=(1.0, 0.15, 0.06)))
    nodes.append(ff.spot_light(doc, "table_lamp_light", bulb, (0.0, -1.0, 0.0), (1.0, 0.88, 0.66),
                               specular=(1.0, 0.92, 0.75), cutoff=38.0, exponent=6.0, attenuation=(1.0, 0.0, 1.0)))

    nodes.append(ff.camera_node(doc, "door", (1.9, 1.7, 2.25), (-0.45, 0.85, -0.75), yfov_deg=58))
    nodes.append(ff.camera_node(doc, "table", (0.35, 1.55, 0.75), (-0.72, 0.75, -0.55), yfov_deg=45))
    nodes.append(ff.camera_node(doc, "eye_level", (0.0, 1.6, 2.3), rotation=(0.0, 0.0, 0.0, 1.0), yfov_deg=60))

    state = ff.scene_state(ambient=(0.12, 0.12, 0.13), local_viewer=True, normalize=True)
    doc.scene("room", nodes, state, spec.DESCRIPTION)


FINE_NAME = "room_fine_table"
FINE_DESCRIPTION = ("The room with its table top tessellated three times finer (192 x 108 quads instead of 64 x 36): "
                    "per-vertex lighting samples the spotlight at each vertex, so the pool's saw-toothed edge follows "
                    "the mesh and grows smoother and rounder with more vertices (docs/room.md).")

SCENES = [Spec(NAME, DESCRIPTION, "Default scene: ceiling point light with distance attenuation, table-lamp "
               "spotlight pool, materials per object (matte, wood, fabric, plastic, brushed metal, emissive)",
               _build),
          Spec(FINE_NAME, FINE_DESCRIPTION, "Gouraud shading and tessellation: the same spot pool on a finer table top",
               lambda doc, spec: _build(doc, spec, top_cells=(192, 108)))]
