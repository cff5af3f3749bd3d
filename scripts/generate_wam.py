#!/usr/bin/env python3
"""Generates the robot pushgrasp ships: a 7-DOF Barrett WAM with a Barrett-like three-finger hand.

Writes data/robots/wam/wam7.urdf, its collision meshes in data/robots/wam/meshes/ and the SRDF
data/robots/wam/wam7.srdf (see data/robots/README.md). Standard library only; the output is deterministic (fixed float formatting,
fixed order), so running the script again reproduces the files byte for byte.

Before writing anything the script checks its own output: every mesh is closed and outward-oriented
(every undirected edge in exactly two triangles, once in each direction; convex with outward faces;
positive volume), also as read back from the bytes written; the URDF parses, is a tree, and its
forward kinematics from wam_base to wam_tool equals the DH product for random configurations.

Usage: python3 scripts/generate_wam.py           write the files
       python3 scripts/generate_wam.py --check   only compare with the files on disk (exit 1 if stale)
"""

import math
import os
import random
import struct
import sys
import xml.etree.ElementTree as ET

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
ROBOT_DIR = os.path.join(ROOT, "data", "robots", "wam")  # the package wam_description
URDF_NAME = "wam7.urdf"
SRDF_NAME = "wam7.srdf"
PACKAGE = "wam_description"
SCRIPT = "scripts/generate_wam.py"

PI = math.pi

# Standard DH parameters of the WAM (a, alpha, d), theta = q_i.
DH = [
    (0.0, -PI / 2, 0.0),
    (0.0, PI / 2, 0.0),
    (0.045, -PI / 2, 0.55),
    (-0.045, PI / 2, 0.0),
    (0.0, -PI / 2, 0.3),
    (0.0, PI / 2, 0.0),
    (0.0, 0.0, 0.06),
]
# (lower, upper, velocity rad/s, effort N m) of wam_j1..wam_j7.
ARM_LIMITS = [
    (-2.6, 2.6, 2.0, 60.0),
    (-2.0, 2.0, 2.0, 60.0),
    (-2.8, 2.8, 2.0, 45.0),
    (-0.9, 3.1, 2.0, 30.0),
    (-4.76, 1.24, 2.5, 10.0),
    (-1.6, 1.6, 2.5, 10.0),
    (-3.0, 3.0, 2.5, 2.0),
]

# The hand, in metres. finger_radius and finger_length are those of data/hands/barrett.yaml.
PALM_HEIGHT = 0.08      # flange (wam_tool) to the palm's front face (bhand_grasp_frame)
PALM_RADIUS = 0.045     # the palm is ~0.09 wide
FINGER_RADIUS = 0.012
FINGER_LENGTH = 0.09    # palm face to the fingertip's far end: a cylinder plus a tip sphere
FINGER_CYLINDER = FINGER_LENGTH - FINGER_RADIUS
# Knuckles on the palm face, in bhand_palm: fingers 1 and 2 side by side, finger 3 opposite.
KNUCKLES = {1: (0.025, -0.02), 2: (-0.025, -0.02), 3: (0.0, 0.035)}
PROXIMAL_LIMITS = (0.0, 2.44, 1.0, 5.0)
SPREAD_LIMITS = (0.0, PI, 1.0, 2.0)

MESH_DECIMALS = 6  # vertex coordinates are rounded to 1 micrometre before checking and writing


# ----------------------------------------------------------------------------------------------
# Number formatting (deterministic)

def num(x):
    """Shortest round-trip decimal of x ('0' for zero, no trailing '.0'); lengths are rounded to
    1e-12 first so 0.06 + 0.08 prints as 0.14."""
    x = float(x)
    if abs(x - round(x, 12)) < 1e-15:
        x = round(x, 12)
    if x == 0:
        return "0"
    s = repr(x)
    return s[:-2] if s.endswith(".0") else s


def fixed(x, decimals):
    s = "%.*f" % (decimals, x)
    if float(s) == 0:
        s = "%.*f" % (decimals, 0.0)  # no "-0.000000"
    return s


def vec(values):
    return " ".join(num(v) for v in values)


# ----------------------------------------------------------------------------------------------
# Small linear algebra on 4x4 lists

def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def identity():
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return [[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]]


def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]]


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]


def trans(x, y, z):
    return [[1, 0, 0, x], [0, 1, 0, y], [0, 0, 1, z], [0, 0, 0, 1]]


def rot_axis(axis, t):
    """Rotation by t about the unit vector axis (Rodrigues)."""
    x, y, z = axis
    c, s, v = math.cos(t), math.sin(t), 1 - math.cos(t)
    return [[c + x * x * v, x * y * v - z * s, x * z * v + y * s, 0],
            [y * x * v + z * s, c + y * y * v, y * z * v - x * s, 0],
            [z * x * v - y * s, z * y * v + x * s, c + z * z * v, 0],
            [0, 0, 0, 1]]


def urdf_origin(xyz, rpy):
    """URDF <origin>: translation xyz, rotation Rz(yaw) Ry(pitch) Rx(roll)."""
    return mat_mul(trans(*xyz), mat_mul(rot_z(rpy[2]), mat_mul(rot_y(rpy[1]), rot_x(rpy[0]))))


def dh_fk(q):
    """wam_base to DH frame 7 (= wam_tool): prod_i Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)."""
    t = identity()
    for qi, (a, alpha, d) in zip(q, DH):
        t = mat_mul(t, mat_mul(rot_z(qi), mat_mul(trans(a, 0, d), rot_x(alpha))))
    return t


# ----------------------------------------------------------------------------------------------
# Meshes

class Mesh:
    """A triangle mesh: vertices (metres, rounded to MESH_DECIMALS) and counter-clockwise (seen
    from outside) triangles as 0-based vertex indices."""

    def __init__(self, name, vertices, triangles):
        self.name = name
        self.vertices = [tuple(round(c, MESH_DECIMALS) + 0.0 for c in v) for v in vertices]
        self.triangles = [tuple(t) for t in triangles]


def box_mesh(name, lo, hi):
    v = [(x, y, z) for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
    # index = 4 ix + 2 iy + iz; each face as two counter-clockwise triangles seen from outside.
    quads = [(0, 1, 3, 2), (4, 6, 7, 5),   # -x, +x
             (0, 4, 5, 1), (2, 3, 7, 6),   # -y, +y
             (0, 2, 6, 4), (1, 5, 7, 3)]   # -z, +z
    tris = []
    for a, b, c, d in quads:
        tris += [(a, b, c), (a, c, d)]
    return Mesh(name, v, tris)


# Right-handed maps from prism coordinates (u, v, w), w along the axis, to link coordinates.
AXES = {"x": lambda u, v, w: (w, u, v), "y": lambda u, v, w: (v, w, u), "z": lambda u, v, w: (u, v, w)}


def prism_mesh(name, axis, centre, radius, w0, w1, sides):
    """A regular prism about a line parallel to `axis` through `centre` (w measured from centre)
    that circumscribes the cylinder of `radius` between w0 and w1: an outer bound of it."""
    rc = radius / math.cos(PI / sides)
    to_link = AXES[axis]
    v = []
    for w in (w0, w1):
        for k in range(sides):
            t = 2 * PI * k / sides
            v.append(to_link(rc * math.cos(t), rc * math.sin(t), w))
    v.append(to_link(0.0, 0.0, w0))
    v.append(to_link(0.0, 0.0, w1))
    v = [(p[0] + centre[0], p[1] + centre[1], p[2] + centre[2]) for p in v]
    bottom, top = 2 * sides, 2 * sides + 1
    tris = []
    for k in range(sides):
        k1 = (k + 1) % sides
        tris += [(k, k1, sides + k1), (k, sides + k1, sides + k)]   # side
        tris.append((bottom, k1, k))                                # bottom cap, normal -w
        tris.append((top, sides + k, sides + k1))                   # top cap, normal +w
    return Mesh(name, v, tris)


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def signed_volume(vertices, triangles):
    return sum(dot(vertices[a], cross(vertices[b], vertices[c])) for a, b, c in triangles) / 6.0


def check_closed_oriented(label, vertices, triangles, convex=True, tol=1e-9):
    """Asserts: 12-200 non-degenerate triangles; every undirected edge in exactly two triangles,
    once in each direction; positive signed volume; for a convex mesh, every vertex on the inner
    side of every face plane (so each face normal points outward). Returns the volume."""
    assert 12 <= len(triangles) <= 200, "%s: %d triangles" % (label, len(triangles))
    directed = {}
    for t in triangles:
        assert len(set(t)) == 3 and all(0 <= i < len(vertices) for i in t), "%s: bad triangle %s" % (label, t)
        n = cross(sub(vertices[t[1]], vertices[t[0]]), sub(vertices[t[2]], vertices[t[0]]))
        assert math.sqrt(dot(n, n)) > 1e-10, "%s: degenerate triangle %s" % (label, t)
        for e in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0])):
            assert e not in directed, "%s: directed edge %s used twice" % (label, e)
            directed[e] = True
    for a, b in directed:
        assert (b, a) in directed, "%s: edge %s has no opposite" % (label, (a, b))
    used = set(i for t in triangles for i in t)
    assert used == set(range(len(vertices))), "%s: unused vertices" % label
    volume = signed_volume(vertices, triangles)
    assert volume > 0, "%s: signed volume %g <= 0" % (label, volume)
    if convex:
        for t in triangles:
            p = vertices[t[0]]
            n = cross(sub(vertices[t[1]], p), sub(vertices[t[2]], p))
            n_len = math.sqrt(dot(n, n))
            for q in vertices:
                assert dot(n, sub(q, p)) / n_len < tol, "%s: face %s not outward/convex" % (label, t)
    return volume


def weld(points):
    """Triangle soup (3 points per triangle) to indexed vertices, merging equal points."""
    index, vertices, triangles = {}, [], []
    for i in range(0, len(points), 3):
        tri = []
        for p in points[i:i + 3]:
            if p not in index:
                index[p] = len(vertices)
                vertices.append(p)
            tri.append(index[p])
        triangles.append(tuple(tri))
    return vertices, triangles


def normal(m, t):
    a, b, c = (m.vertices[i] for i in t)
    n = cross(sub(b, a), sub(c, a))
    length = math.sqrt(dot(n, n))
    return (n[0] / length, n[1] / length, n[2] / length)


# Writers return bytes; readers parse those bytes back for the self-check.

def write_obj(m, unit_scale):
    d = max(0, MESH_DECIMALS - int(round(math.log10(unit_scale))))
    lines = ["# %s: collision mesh of %s, generated by %s (do not edit)." % (m.name, m.name, SCRIPT),
             "# Units: %s. %d vertices, %d triangles, counter-clockwise seen from outside."
             % ("metres" if unit_scale == 1 else "1/%g m" % unit_scale, len(m.vertices), len(m.triangles)),
             "o %s" % m.name]
    lines += ["v %s" % " ".join(fixed(c * unit_scale, d) for c in v) for v in m.vertices]
    lines += ["f %d %d %d" % (a + 1, b + 1, c + 1) for a, b, c in m.triangles]
    return ("\n".join(lines) + "\n").encode("ascii")


def read_obj(data):
    vertices, triangles = [], []
    for line in data.decode("ascii").splitlines():
        f = line.split()
        if f and f[0] == "v":
            vertices.append(tuple(float(x) for x in f[1:4]))
        elif f and f[0] == "f":
            triangles.append(tuple(int(x) - 1 for x in f[1:4]))
    return vertices, triangles


def write_ascii_stl(m, unit_scale):
    d = max(0, MESH_DECIMALS - int(round(math.log10(unit_scale))))
    lines = ["solid %s" % m.name]
    for t in m.triangles:
        lines.append("  facet normal %s" % " ".join(fixed(c, 6) for c in normal(m, t)))
        lines.append("    outer loop")
        for i in t:
            lines.append("      vertex %s" % " ".join(fixed(c * unit_scale, d) for c in m.vertices[i]))
        lines.append("    endloop")
        lines.append("  endfacet")
    lines.append("endsolid %s" % m.name)
    return ("\n".join(lines) + "\n").encode("ascii")


def read_ascii_stl(data):
    points = [tuple(float(x) for x in line.split()[1:4])
              for line in data.decode("ascii").splitlines() if line.split()[:1] == ["vertex"]]
    return weld(points)


def write_binary_stl(m, unit_scale):
    # The header must not start with "solid": readers would take the file for ASCII STL.
    header = ("binary STL: %s, generated by %s" % (m.name, SCRIPT)).encode("ascii")
    assert not header.startswith(b"solid") and len(header) <= 80
    out = [header.ljust(80, b" "), struct.pack("<I", len(m.triangles))]
    for t in m.triangles:
        coords = list(normal(m, t))
        for i in t:
            coords += [c * unit_scale for c in m.vertices[i]]
        out.append(struct.pack("<12fH", *(coords + [0])))
    return b"".join(out)


def read_binary_stl(data):
    (count,) = struct.unpack_from("<I", data, 80)
    assert len(data) == 84 + 50 * count, "binary STL size"
    points = []
    for k in range(count):
        f = struct.unpack_from("<12fH", data, 84 + 50 * k)
        points += [tuple(f[3:6]), tuple(f[6:9]), tuple(f[9:12])]
    return weld(points)


WRITERS = {"obj": (write_obj, read_obj), "ascii_stl": (write_ascii_stl, read_ascii_stl),
           "binary_stl": (write_binary_stl, read_binary_stl)}


# ----------------------------------------------------------------------------------------------
# The robot

class LinkGeometry:
    """A link's collision mesh: the file, its format, how the URDF refers to it."""

    def __init__(self, mesh, shape, file_name, fmt, uri_style, unit_scale=1.0, origin_rpy=(0, 0, 0),
                 visual=None):
        self.mesh, self.shape = mesh, shape
        self.file_name, self.fmt, self.uri_style, self.unit_scale = file_name, fmt, uri_style, unit_scale
        self.origin_rpy = origin_rpy
        self.visual = visual  # None: the visual uses the collision mesh

    def uri(self):
        if self.uri_style == "package":
            return "package://%s/meshes/%s" % (PACKAGE, self.file_name)
        return "meshes/%s" % self.file_name

    def scale(self):
        return vec([1.0 / self.unit_scale] * 3)


def cylinder_shape(axis, centre, radius, w0, w1):
    return ("cylinder", axis, centre, radius, w0, w1)


def box_shape(lo, hi):
    return ("box", lo, hi)


def make_geometry(name, shape, sides=16):
    if shape[0] == "box":
        return box_mesh(name, shape[1], shape[2])
    _, axis, centre, radius, w0, w1 = shape
    return prism_mesh(name, axis, centre, radius, w0, w1, sides)


def link_geometries():
    """Collision geometry of the arm links and the palm, each in its link frame. Link i's frame
    is DH frame i-1 rotated by q_i about its z; at q = 0 the arm stands straight up along base z."""
    g = {}

    def add(link, shape, fmt, uri_style, unit_scale=1.0, sides=16, origin_rpy=(0, 0, 0), visual=None,
            file_name=None):
        ext = "obj" if fmt == "obj" else "stl"
        name = file_name or link
        g[link] = LinkGeometry(make_geometry(link, shape, sides), shape, "%s.%s" % (name, ext), fmt,
                               uri_style, unit_scale, origin_rpy, visual)

    # Base housing below the shoulder (J1/J2 intersection at the origin): 0.28 x 0.28 x 0.30.
    add("wam_base", box_shape((-0.14, -0.14, -0.44), (0.14, 0.14, -0.14)), "obj", "package")
    # Shoulder housing around the J2 axis (link-1 y): the mesh is a prism along its own z, turned
    # onto y by the collision origin roll of +pi/2.
    add("wam_link1", cylinder_shape("z", (0, 0, 0), 0.07, -0.11, 0.11), "binary_stl", "relative",
        origin_rpy=(PI / 2, 0, 0))
    # Shoulder collar around the J3 axis, which is link-2 -y (up at q = 0).
    add("wam_link2", cylinder_shape("y", (0, 0, 0), 0.06, -0.10, -0.04), "obj", "package")
    # Upper arm along z, 0.55 long to the elbow; the mesh is written in millimetres. Its visual
    # mesh does not exist on purpose (the loader's "missing visual mesh is a warning" path).
    add("wam_link3", cylinder_shape("z", (0, 0, 0), 0.06, 0.10, 0.49), "ascii_stl", "relative",
        unit_scale=1000.0, file_name="wam_link3_mm", visual="meshes/visual/wam_link3_fine.dae")
    # Elbow: J4 axis is link-4 z through the origin; the upper and forearm axes are x = -0.045,
    # the upper arm toward +y, the forearm toward -y.
    add("wam_link4", box_shape((-0.10, -0.065, -0.06), (0.06, 0.05, 0.06)), "obj", "package")
    # Forearm along the J5 axis (link-5 z) up to the wrist at z = 0.3.
    add("wam_link5", cylinder_shape("z", (0, 0, 0), 0.045, 0.07, 0.245), "obj", "package")
    # Wrist housing around the J6 axis (link-6 z), centred on the wrist centre.
    add("wam_link6", cylinder_shape("z", (0, 0, 0), 0.045, -0.045, 0.045), "obj", "relative", sides=12)
    # Flange disk, the last 0.04 before wam_tool (at z = 0.06).
    add("wam_link7", cylinder_shape("z", (0, 0, 0), 0.04, 0.02, 0.06), "obj", "package")
    # Palm: from the flange to the palm face, ~0.09 wide.
    add("bhand_palm", cylinder_shape("z", (0, 0, 0), PALM_RADIUS, 0.0, PALM_HEIGHT), "binary_stl", "package")
    return g


# Approximate masses (kg); inertias are those of a uniform solid of the collision shape.
MASSES = {"wam_base": 9.97, "wam_link1": 10.77, "wam_link2": 3.87, "wam_link3": 1.80, "wam_link4": 2.40,
          "wam_link5": 0.12, "wam_link6": 0.42, "wam_link7": 0.07, "bhand_palm": 0.9}
FINGER_MASS = 0.1


def solid_inertia(shape, mass, origin_rpy):
    """(centroid, (ixx, iyy, izz)) in the link frame of the (axis-aligned) collision shape."""
    if shape[0] == "box":
        lo, hi = shape[1], shape[2]
        s = [hi[i] - lo[i] for i in range(3)]
        c = [(hi[i] + lo[i]) / 2 for i in range(3)]
        return c, (mass * (s[1] ** 2 + s[2] ** 2) / 12, mass * (s[0] ** 2 + s[2] ** 2) / 12,
                   mass * (s[0] ** 2 + s[1] ** 2) / 12)
    _, axis, centre, r, w0, w1 = shape
    h = w1 - w0
    along, across = mass * r * r / 2, mass * (3 * r * r + h * h) / 12
    mid = AXES[axis](0.0, 0.0, (w0 + w1) / 2)
    c = [centre[i] + mid[i] for i in range(3)]
    diag = {"x": (along, across, across), "y": (across, along, across), "z": (across, across, along)}[axis]
    if origin_rpy != (0, 0, 0):  # only a roll of +pi/2 is used: z -> -y
        assert origin_rpy == (PI / 2, 0, 0) and axis == "z"
        c = [c[0], -c[2], c[1]]
        diag = (diag[0], diag[2], diag[1])
    return c, diag


def inertial_xml(mass, centroid, diag, indent="    "):
    return [indent + "<inertial>",
            indent + '  <origin xyz="%s" rpy="0 0 0"/>' % vec(centroid),
            indent + '  <mass value="%s"/>' % num(mass),
            indent + '  <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>'
            % tuple(num(round(x, 9)) for x in diag),
            indent + "</inertial>"]


def joint_xml(name, jtype, parent, child, xyz, rpy, axis=None, limits=None, mimic=None):
    out = ['  <joint name="%s" type="%s">' % (name, jtype),
           '    <parent link="%s"/>' % parent,
           '    <child link="%s"/>' % child,
           '    <origin xyz="%s" rpy="%s"/>' % (vec(xyz), vec(rpy))]
    if axis is not None:
        out.append('    <axis xyz="%s"/>' % vec(axis))
    if limits is not None:
        out.append('    <limit lower="%s" upper="%s" velocity="%s" effort="%s"/>' % tuple(num(v) for v in limits))
    if mimic is not None:
        out.append('    <mimic joint="%s" multiplier="%s" offset="%s"/>' % (mimic[0], num(mimic[1]), num(mimic[2])))
    out.append("  </joint>")
    return out


def mesh_link_xml(link, geo):
    c, diag = solid_inertia(geo.shape, MASSES[link], geo.origin_rpy)
    origin = '      <origin xyz="0 0 0" rpy="%s"/>' % vec(geo.origin_rpy)
    mesh = '      <geometry><mesh filename="%s" scale="%s"/></geometry>' % (geo.uri(), geo.scale())
    out = ['  <link name="%s">' % link]
    out += inertial_xml(MASSES[link], c, diag)
    out.append("    <visual>")
    if geo.visual is None:
        if geo.origin_rpy != (0, 0, 0):
            out.append(origin)
        out.append(mesh)
    else:
        out.append("      <!-- This visual mesh does not exist on purpose: a missing visual mesh is only a")
        out.append("           warning for the loader (collision geometry is what the planner needs). -->")
        out.append('      <geometry><mesh filename="%s"/></geometry>' % geo.visual)
    out.append('      <material name="%s"/>' % ("bhand_grey" if link.startswith("bhand") else "wam_white"))
    out.append("    </visual>")
    out.append("    <collision>")
    if geo.origin_rpy != (0, 0, 0):
        out.append(origin)
    out.append(mesh)
    out.append("    </collision>")
    out.append("  </link>")
    return out


def finger_link_xml(link):
    r, h = FINGER_RADIUS, FINGER_CYLINDER
    diag = (FINGER_MASS * (3 * r * r + h * h) / 12, FINGER_MASS * (3 * r * r + h * h) / 12, FINGER_MASS * r * r / 2)
    out = ['  <link name="%s">' % link]
    out += inertial_xml(FINGER_MASS, (0, 0, h / 2), diag)
    for tag in ("visual", "collision"):
        out.append("    <%s>" % tag)
        out.append('      <origin xyz="0 0 %s" rpy="0 0 0"/>' % num(h / 2))
        out.append('      <geometry><cylinder radius="%s" length="%s"/></geometry>' % (num(r), num(h)))
        if tag == "visual":
            out.append('      <material name="bhand_grey"/>')
        out.append("    </%s>" % tag)
        out.append("    <%s>" % tag)
        out.append('      <origin xyz="0 0 %s" rpy="0 0 0"/>' % num(h))
        out.append('      <geometry><sphere radius="%s"/></geometry>' % num(r))
        if tag == "visual":
            out.append('      <material name="bhand_grey"/>')
        out.append("    </%s>" % tag)
    out.append("  </link>")
    return out


HEADER = """<?xml version="1.0"?>
<!-- GENERATED FILE, do not edit: generated by scripts/generate_wam.py; change the script and run
     python3 scripts/generate_wam.py (from the repository root) to regenerate. See data/robots/README.md.

     A 7-DOF Barrett WAM (standard DH kinematics, below) with a Barrett-like three-finger hand.
     Lengths in metres, angles in radians.

     Arm: links wam_base, wam_link1 .. wam_link7, wam_tool. Joint wam_ji (revolute, axis z) has
     parent link i-1 and origin Tz(d_(i-1)) Tx(a_(i-1)) Rx(alpha_(i-1)) (identity for wam_j1), so
     link i's frame is DH frame i-1 rotated by q_i about its z, and wam_tool is DH frame 7:
     X_base_tool(q) = prod_i Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
       i   a       alpha   d      limits
%(dh_rows)s
     At q = 0 the arm stands straight up along wam_base z; wam_tool is at (0, 0, 0.91).

     Hand: bhand_palm is fixed on the flange (wam_tool), the palm extending along +z for %(palm)s m;
     bhand_grasp_frame (the tool frame IK places) is the centre of the palm's front face, z the palm
     normal (approach and pushing direction). Finger 1 turns about its knuckle by bhand_spread,
     finger 2 by bhand_spread2 = -bhand_spread (a mimic joint), finger 3 does not spread; each
     finger closes by its proximal joint. A finger is a cylinder of radius %(r)s and length %(hc)s
     capped by a sphere of radius %(r)s: %(fl)s m from the palm face to the fingertip's far end.

     Relation to data/hands/barrett.yaml (the planar pushing profile the mechanics use):
     finger_radius %(r)s and finger_length %(fl)s are these fingers' radius and palm-face-to-tip
     length; wrist_length 0.12 is the palm face back to the end of wam_link7's collision mesh
     (0.08 palm + 0.04 flange). The profile's push frame (x lateral, y pushing direction, z up) is
     (y, z, x) of bhand_grasp_frame when the hand pushes with x up; its origin is this frame's
     origin. palm_width 0.28 and the apertures are parameters of the planar model (the paper's
     pushing surface), not dimensions of this ~0.09 wide palm.

     Collision meshes (meshes/, closed and outward-oriented; prisms circumscribe the nominal
     cylinders): Wavefront OBJ, one binary STL through a package:// URI and one through a relative
     path, and one ASCII STL in millimetres (scale 0.001). package://%(pkg)s/ is the folder that
     holds this file (its package.xml names the package). -->
"""


def urdf_text(geos):
    dh_rows = []
    for i, ((a, alpha, d), lim) in enumerate(zip(DH, ARM_LIMITS), start=1):
        alpha_txt = {0.0: "0", PI / 2: "pi/2", -PI / 2: "-pi/2"}[alpha]
        dh_rows.append("       %d   %-7s %-7s %-6s [%s, %s]" % (i, num(a), alpha_txt, num(d), num(lim[0]), num(lim[1])))
    header = HEADER % {"dh_rows": "\n".join(dh_rows), "palm": num(PALM_HEIGHT), "r": num(FINGER_RADIUS),
                       "hc": num(FINGER_CYLINDER), "fl": num(FINGER_LENGTH), "pkg": PACKAGE}
    out = [header.rstrip("\n")]
    comment = out[0][out[0].index("<!--") + 4:out[0].rindex("-->")]
    assert "--" not in comment, "an XML comment must not contain '--'"
    out.append('<robot name="wam7">')
    out.append('  <material name="wam_white"><color rgba="0.9 0.9 0.9 1"/></material>')
    out.append('  <material name="bhand_grey"><color rgba="0.3 0.3 0.3 1"/></material>')
    out.append("")
    out.append("  <!-- Arm -->")
    out += mesh_link_xml("wam_base", geos["wam_base"])
    for i in range(1, 8):
        parent = "wam_base" if i == 1 else "wam_link%d" % (i - 1)
        if i == 1:
            xyz, rpy = (0, 0, 0), (0, 0, 0)
        else:
            a, alpha, d = DH[i - 2]
            xyz, rpy = (a, 0, d), (alpha, 0, 0)
        lo, hi, vel, eff = ARM_LIMITS[i - 1]
        out += joint_xml("wam_j%d" % i, "revolute", parent, "wam_link%d" % i, xyz, rpy, axis=(0, 0, 1),
                         limits=(lo, hi, vel, eff))
        out += mesh_link_xml("wam_link%d" % i, geos["wam_link%d" % i])
    a7, alpha7, d7 = DH[6]
    out += joint_xml("wam_tool_joint", "fixed", "wam_link7", "wam_tool", (a7, 0, d7), (alpha7, 0, 0))
    out.append('  <link name="wam_tool"/>')
    out.append("")
    out.append("  <!-- Hand -->")
    out += joint_xml("bhand_palm_joint", "fixed", "wam_tool", "bhand_palm", (0, 0, 0), (0, 0, 0))
    out += mesh_link_xml("bhand_palm", geos["bhand_palm"])
    out += joint_xml("bhand_grasp_joint", "fixed", "bhand_palm", "bhand_grasp_frame", (0, 0, PALM_HEIGHT), (0, 0, 0))
    out.append('  <link name="bhand_grasp_frame"/>')
    for f in (1, 2):
        x, y = KNUCKLES[f]
        knuckle = "bhand_finger%d_knuckle" % f
        if f == 1:
            out += joint_xml("bhand_spread", "revolute", "bhand_palm", knuckle, (x, y, PALM_HEIGHT), (0, 0, 0),
                             axis=(0, 0, 1), limits=SPREAD_LIMITS)
        else:
            lo, hi, vel, eff = SPREAD_LIMITS
            out += joint_xml("bhand_spread2", "revolute", "bhand_palm", knuckle, (x, y, PALM_HEIGHT), (0, 0, 0),
                             axis=(0, 0, 1), limits=(-hi, -lo, vel, eff), mimic=("bhand_spread", -1.0, 0.0))
        out.append('  <link name="%s"/>' % knuckle)
        # At spread 0, fingers 1 and 2 close toward +y (toward finger 3): rotation about -x.
        out += joint_xml("bhand_finger%d_proximal" % f, "revolute", knuckle, "bhand_finger%d" % f, (0, 0, 0),
                         (0, 0, 0), axis=(-1, 0, 0), limits=PROXIMAL_LIMITS)
        out += finger_link_xml("bhand_finger%d" % f)
    x, y = KNUCKLES[3]
    out += joint_xml("bhand_finger3_proximal", "revolute", "bhand_palm", "bhand_finger3", (x, y, PALM_HEIGHT),
                     (0, 0, 0), axis=(1, 0, 0), limits=PROXIMAL_LIMITS)
    out += finger_link_xml("bhand_finger3")
    out.append("</robot>")
    return "\n".join(out) + "\n"


# ----------------------------------------------------------------------------------------------
# Self-checks

# The SRDF's disabled collision pairs (link1, link2, reason): pairs whose collision meshes touch
# in every configuration although they are not adjacent (pushgrasp skips adjacent links itself,
# through links without geometry). Found by sampling (data/robots/README.md, "Self-collision"):
# none, so the SRDF holds no pair; it is shipped so that the path that reads it is exercised.
DISABLED_COLLISIONS = []

SRDF_HEADER = """<?xml version="1.0"?>
<!-- GENERATED FILE, do not edit: generated by %(script)s; change the script and run
     python3 %(script)s (from the repository root) to regenerate. See data/robots/README.md.

     The semantic description (MoveIt SRDF) of wam7.urdf. pushgrasp reads its <disable_collisions>
     pairs and skips adjacent links itself (robot/self_collision.hpp): two links with geometry are
     adjacent iff the tree path between them passes only through links without geometry. Sampling
     random configurations found no other pair in contact in every configuration, so none is
     disabled here. -->
"""


def srdf_text():
    out = [(SRDF_HEADER % {"script": SCRIPT}).rstrip("\n")]
    out.append('<robot name="wam7">')
    out.append('  <group name="arm"><chain base_link="wam_base" tip_link="bhand_grasp_frame"/></group>')
    out.append('  <group_state name="home" group="arm">')
    for i in range(1, 8):
        out.append('    <joint name="wam_j%d" value="0"/>' % i)
    out.append("  </group_state>")
    for link1, link2, reason in DISABLED_COLLISIONS:
        out.append('  <disable_collisions link1="%s" link2="%s" reason="%s"/>' % (link1, link2, reason))
    out.append("</robot>")
    return "\n".join(out) + "\n"


def check_srdf(text, urdf):
    """The SRDF parses, names the URDF's robot, and its pairs name two different URDF links once."""
    robot = ET.fromstring(text)
    model = ET.fromstring(urdf)
    assert robot.tag == "robot" and robot.get("name") == model.get("name"), "SRDF robot name"
    links = {l.get("name") for l in model.findall("link")}
    seen = set()
    for d in robot.findall("disable_collisions"):
        pair = frozenset((d.get("link1"), d.get("link2")))
        assert len(pair) == 2 and pair <= links and pair not in seen, "bad disabled pair %s" % sorted(pair)
        seen.add(pair)


def parse_floats(text, n):
    values = [float(v) for v in text.split()]
    assert len(values) == n, text
    return values


def check_urdf(text, files):
    """Parses the URDF and checks its structure, mesh references and kinematics; returns the
    parsed joints by name."""
    robot = ET.fromstring(text)
    links = [l.get("name") for l in robot.findall("link")]
    assert len(set(links)) == len(links), "duplicate link names"
    joints = {}
    for j in robot.findall("joint"):
        origin = j.find("origin")
        axis = j.find("axis")
        joints[j.get("name")] = {
            "type": j.get("type"), "parent": j.find("parent").get("link"), "child": j.find("child").get("link"),
            "origin": urdf_origin(parse_floats(origin.get("xyz"), 3), parse_floats(origin.get("rpy"), 3)),
            "axis": parse_floats(axis.get("xyz"), 3) if axis is not None else None,
            "limit": j.find("limit"), "mimic": j.find("mimic")}
    children = [j["child"] for j in joints.values()]
    assert len(set(children)) == len(children), "a link with two parent joints"
    roots = [l for l in links if l not in children]
    assert roots == ["wam_base"], "roots: %s" % roots
    for j in joints.values():
        assert j["parent"] in links and j["child"] in links
        if j["type"] == "revolute":
            lo, hi = float(j["limit"].get("lower")), float(j["limit"].get("upper"))
            assert lo < hi and float(j["limit"].get("velocity")) > 0 and float(j["limit"].get("effort")) > 0
            assert abs(math.sqrt(sum(c * c for c in j["axis"])) - 1) < 1e-12
    mimics = [(n, j["mimic"]) for n, j in joints.items() if j["mimic"] is not None]
    assert mimics and all(m.get("joint") in joints for _, m in mimics), "expected a valid mimic joint"

    # Mesh references resolve to generated files, except the one visual mesh missing on purpose.
    missing = []
    for mesh in robot.iter("mesh"):
        uri = mesh.get("filename")
        rel = uri[len("package://%s/" % PACKAGE):] if uri.startswith("package://") else uri
        assert uri.startswith("package://%s/" % PACKAGE) or not uri.startswith("package://")
        if rel not in files:
            missing.append(rel)
    assert missing == ["meshes/visual/wam_link3_fine.dae"], "missing meshes: %s" % missing
    assert any(float(m.get("scale").split()[0]) != 1 for m in robot.iter("mesh") if m.get("scale"))

    # The chain wam_base .. wam_tool is wam_j1 .. wam_j7, wam_tool_joint.
    by_child = {j["child"]: (n, j) for n, j in joints.items()}
    chain, link = [], "wam_tool"
    while link != "wam_base":
        name, j = by_child[link]
        chain.append(name)
        link = j["parent"]
    chain.reverse()
    assert chain == ["wam_j%d" % i for i in range(1, 8)] + ["wam_tool_joint"], chain

    def urdf_fk(q, tip="wam_tool"):
        names, link = [], tip
        while link != "wam_base":
            names.append(by_child[link][0])
            link = by_child[link][1]["parent"]
        t, qs = identity(), dict(zip(["wam_j%d" % i for i in range(1, 8)], q))
        for name in reversed(names):
            j = joints[name]
            t = mat_mul(t, j["origin"])
            if j["type"] != "fixed":
                t = mat_mul(t, rot_axis(j["axis"], qs[name]))
        return t

    rng = random.Random(7)
    lims = [(float(joints["wam_j%d" % i]["limit"].get("lower")), float(joints["wam_j%d" % i]["limit"].get("upper")))
            for i in range(1, 8)]
    for _ in range(5):
        q = [rng.uniform(lo, hi) for lo, hi in lims]
        a, b = dh_fk(q), urdf_fk(q)
        err = max(abs(a[i][j] - b[i][j]) for i in range(4) for j in range(4))
        assert err < 1e-9, "URDF FK differs from DH FK by %g at q = %s" % (err, q)
        g = urdf_fk(q, "bhand_grasp_frame")
        expected = mat_mul(a, trans(0, 0, PALM_HEIGHT))
        assert max(abs(g[i][j] - expected[i][j]) for i in range(4) for j in range(4)) < 1e-9
    return joints


def check_meshes(geos, files):
    """Closed/oriented checks of the meshes in memory and as read back from their bytes."""
    report = []
    for link, geo in geos.items():
        m = geo.mesh
        volume = check_closed_oriented(link, m.vertices, m.triangles)
        v, t = WRITERS[geo.fmt][1](files["meshes/" + geo.file_name])
        v = [tuple(c / geo.unit_scale for c in p) for p in v]
        assert len(v) == len(m.vertices) and len(t) == len(m.triangles), "%s: read back differs" % link
        back = check_closed_oriented(link + " (read back)", v, t, tol=1e-6)  # float32 in binary STL
        assert abs(back - volume) < 1e-6 * volume
        report.append((link, geo.file_name, geo.fmt, len(m.triangles), volume))
    return report


def format_matrix(t):
    return "\n".join("  [" + ", ".join("% .12f" % (c + 0.0) for c in row) + "]" for row in t)


# ----------------------------------------------------------------------------------------------

def main(argv):
    check_only = argv[1:] == ["--check"]
    if argv[1:] and not check_only:
        sys.stderr.write(__doc__)
        return 2
    geos = link_geometries()
    files = {}
    for geo in geos.values():
        files["meshes/" + geo.file_name] = WRITERS[geo.fmt][0](geo.mesh, geo.unit_scale)
    text = urdf_text(geos)
    files[URDF_NAME] = text.encode("utf-8")
    srdf = srdf_text()
    files[SRDF_NAME] = srdf.encode("utf-8")

    report = check_meshes(geos, files)
    check_urdf(text, files)
    check_srdf(srdf, text)

    stale = []
    for rel in sorted(files):
        path = os.path.join(ROBOT_DIR, rel)
        old = open(path, "rb").read() if os.path.exists(path) else None
        if old == files[rel]:
            continue
        stale.append(rel)
        if not check_only:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "wb") as f:
                f.write(files[rel])
    where = os.path.relpath(ROBOT_DIR, ROOT)
    if check_only:
        for rel in stale:
            print("stale: %s/%s" % (where, rel))
        return 1 if stale else 0
    print("self-checks passed (meshes closed and outward, URDF tree, URDF FK = DH FK, SRDF pairs)")
    for link, name, fmt, n, volume in report:
        print("  %-11s %-20s %-10s %3d triangles, volume %.6f m^3" % (link, name, fmt, n, volume))
    print("%s/: %d files, %d changed" % (where, len(files), len(stale)))
    for label, q in (("q = 0", [0.0] * 7), ("q = (0.3, -0.5, 0.7, 1.2, -0.4, 0.8, 0.2)",
                                            [0.3, -0.5, 0.7, 1.2, -0.4, 0.8, 0.2])):
        print("X_wam_base_wam_tool at %s:\n%s" % (label, format_matrix(dh_fk(q))))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
