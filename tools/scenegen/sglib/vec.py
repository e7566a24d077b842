"""Tiny 3D math on tuples: vectors, 3x3 rotations (row-major tuples of rows) and unit quaternions (x, y, z, w)."""
import math


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(a, s):
    return (a[0] * s, a[1] * s, a[2] * s)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def length(a):
    return math.sqrt(dot(a, a))


def normalize(a):
    n = length(a)
    if n == 0.0:
        raise ValueError("cannot normalize a zero vector")
    return (a[0] / n, a[1] / n, a[2] / n)


def lerp(a, b, t):
    return (a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t)


# --- rotations -------------------------------------------------------------------------------------------

IDENTITY3 = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def mat3_mul_vec(m, v):
    return (dot(m[0], v), dot(m[1], v), dot(m[2], v))


def mat3_mul(a, b):
    cols = list(zip(*b))
    return tuple(tuple(dot(row, col) for col in cols) for row in a)


def axis_angle(axis, degrees):
    """Rotation matrix for a right-handed rotation of `degrees` about `axis`."""
    x, y, z = normalize(axis)
    a = math.radians(degrees)
    c, s, t = math.cos(a), math.sin(a), 1.0 - math.cos(a)
    return ((t * x * x + c, t * x * y - s * z, t * x * z + s * y),
            (t * x * y + s * z, t * y * y + c, t * y * z - s * x),
            (t * x * z - s * y, t * y * z + s * x, t * z * z + c))


def look_rotation(forward, up=(0.0, 1.0, 0.0)):
    """Rotation whose -Z axis points along `forward` and whose +Y is as close to `up` as possible
    (how glTF cameras, spot and directional lights are aimed)."""
    f = normalize(forward)
    if abs(dot(f, normalize(up))) > 0.999:
        up = (0.0, 0.0, -1.0) if f[1] < 0 else (0.0, 0.0, 1.0)
    r = normalize(cross(f, up))
    u = cross(r, f)
    b = scale(f, -1.0)
    return ((r[0], u[0], b[0]), (r[1], u[1], b[1]), (r[2], u[2], b[2]))  # columns r, u, b


def mat3_to_quat(m):
    """Unit quaternion (x, y, z, w) of a rotation matrix, w >= 0."""
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = ((m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, 0.25 * s)
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2
        q = (0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s)
    elif m[1][1] > m[2][2]:
        s = math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2
        q = ((m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s)
    else:
        s = math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2
        q = ((m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s, (m[1][0] - m[0][1]) / s)
    if q[3] < 0:
        q = tuple(-c for c in q)
    n = math.sqrt(sum(c * c for c in q))
    return tuple(c / n for c in q)


def look_quat(forward, up=(0.0, 1.0, 0.0)):
    return mat3_to_quat(look_rotation(forward, up))


def quat_y(degrees):
    """Quaternion for a rotation about +Y (yaw)."""
    return mat3_to_quat(axis_angle((0.0, 1.0, 0.0), degrees))
