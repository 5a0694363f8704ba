#!/usr/bin/env python3
"""Writes the malformed-mesh corpus: one small file per way a surface mesh can be wrong.

Run from this folder (`python3 make.py`); the files are committed, and
`tests/cli/malformed.rs` asserts each file's message. Deterministic: no randomness."""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def put(name, data):
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def grid(n=2, skip=()):
    """An n x n patch of unit squares, z = 0.1 x y, each square as two triangles; `skip` lists
    triangles (i, j, k) to leave out (k = 0 lower, 1 upper). 0-based vertex indices."""
    v = [(i, j, 0.1 * i * j) for j in range(n + 1) for i in range(n + 1)]
    w = n + 1
    t = []
    for j in range(n):
        for i in range(n):
            a, b, c, d = j * w + i, j * w + i + 1, (j + 1) * w + i + 1, (j + 1) * w + i
            if (i, j, 0) not in skip:
                t.append((a, b, c))
            if (i, j, 1) not in skip:
                t.append((a, c, d))
    return v, t


def obj(v, t, extra=""):
    s = "".join(f"v {x} {y} {z}\n" for x, y, z in v)
    s += "".join("f " + " ".join(str(k + 1) for k in f) + "\n" for f in t)
    return s + extra


def ply_ascii(v, t, header_extra=""):
    s = f"ply\nformat ascii 1.0\nelement vertex {len(v)}\nproperty float x\nproperty float y\nproperty float z\n"
    s += f"element face {len(t)}\nproperty list uchar int vertex_indices\n{header_extra}end_header\n"
    s += "".join(f"{x} {y} {z}\n" for x, y, z in v)
    s += "".join(f"{len(f)} " + " ".join(str(k) for k in f) + "\n" for f in t)
    return s


def ply_binary(v, t, big=False, vcount=None, fcount=None):
    e = ">" if big else "<"
    name = "binary_big_endian" if big else "binary_little_endian"
    h = (f"ply\nformat {name} 1.0\nelement vertex {len(v) if vcount is None else vcount}\n"
         "property float x\nproperty float y\nproperty float z\n"
         f"element face {len(t) if fcount is None else fcount}\nproperty list uchar int vertex_indices\nend_header\n")
    b = h.encode()
    for p in v:
        b += struct.pack(e + "3f", *p)
    for f in t:
        b += struct.pack(e + "B", len(f)) + struct.pack(e + f"{len(f)}i", *f)
    return b


def stl_ascii(v, t):
    s = "solid corpus\n"
    for f in t:
        s += " facet normal 0 0 1\n  outer loop\n"
        s += "".join(f"   vertex {v[k][0]} {v[k][1]} {v[k][2]}\n" for k in f)
        s += "  endloop\n endfacet\n"
    return s + "endsolid corpus\n"


def stl_binary(v, t, count=None):
    b = b"binary corpus".ljust(80, b" ")
    b += struct.pack("<I", len(t) if count is None else count)
    for f in t:
        b += struct.pack("<3f", 0, 0, 1)
        for k in f:
            b += struct.pack("<3f", *v[k])
        b += struct.pack("<H", 0)
    return b


V, T = grid()
# A third triangle on the edge 0-4 (the first square's diagonal): non-manifold edge.
V_nme = V + [(0.5, 0.5, 2.0)]
T_nme = T + [(0, 4, len(V))]
# Two boundary loops touching at a vertex: a 3 x 3 patch without its middle square and one
# triangle beside it.
V_nmv, T_nmv = grid(3, skip={(1, 1, 0), (1, 1, 1), (0, 1, 0)})
# The second triangle flipped.
T_flip = [T[0], (T[1][0], T[1][2], T[1][1])] + T[2:]
# Two pieces.
V_two = V + [(10, 0, 0), (11, 0, 0), (10, 1, 0)]
T_two = T + [(9, 10, 11)]
# A tetrahedron: closed.
V_tet = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
T_tet = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]
# A sliver of zero area.
V_deg = [(0, 0, 0), (1, 0, 0), (2, 0, 0)]
T_deg = [(0, 1, 2)]
V_nan = [(x if k != 4 else math.nan, y, z) for k, (x, y, z) in enumerate(V)]
V_inf = [(x, y if k != 2 else math.inf, z) for k, (x, y, z) in enumerate(V)]

# OBJ
put("obj-nonmanifold-edge.obj", obj(V_nme, T_nme))
put("obj-nonmanifold-vertex.obj", obj(V_nmv, T_nmv))
put("obj-inconsistent-orientation.obj", obj(V, T_flip))
put("obj-degenerate-triangle.obj", obj(V_deg, T_deg))
put("obj-repeated-vertex.obj", obj(V, T, "f 1 2 2\n"))
put("obj-nan-coordinate.obj", obj(V_nan, T))
put("obj-inf-coordinate.obj", obj(V_inf, T))
put("obj-index-out-of-range.obj", obj(V, T, "f 1 2 99\n"))
put("obj-index-zero.obj", obj(V, T, "f 0 1 2\n"))
put("obj-relative-index-before-first.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n")
put("obj-index-too-large.obj", obj(V, T, "f 1 2 99999999999\n"))
put("obj-two-components.obj", obj(V_two, T_two))
put("obj-closed.obj", obj(V_tet, T_tet))
put("obj-no-faces.obj", "".join(f"v {x} {y} {z}\n" for x, y, z in V))
put("obj-only-polylines.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nl 1 2 3 1\n")
put("obj-empty.obj", "")
put("obj-text-garbage.obj", "Dear architect,\nplease find the roof attached.\n")
put("obj-binary-garbage.obj", bytes((k * 37 + 11) % 256 for k in range(200)))
put("obj-vertex-two-coordinates.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
put("obj-vertex-not-a-number.obj", "v 0 0 0\nv 1 O 0\nv 0 1 0\nf 1 2 3\n")
put("obj-face-two-vertices.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n")
put("obj-bad-vertex-reference.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1/1/1 2 3\n")
put("obj-unfinished-continuation.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\\n")
put("obj-nul-bytes.obj", b"\0" * 64)

# PLY, ASCII
put("ply-not-a-ply.ply", "plx\nformat ascii 1.0\nend_header\n")
put("ply-no-format.ply", "ply\nelement vertex 0\nend_header\n")
put("ply-unknown-format.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n")
put("ply-no-end-header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n")
put("ply-count-not-a-number.ply", "ply\nformat ascii 1.0\nelement vertex three\nend_header\n")
put("ply-unknown-type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float128 x\nend_header\n")
put("ply-no-z.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nend_header\n")
put("ply-no-face-list.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty int a\nproperty int b\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 1\n")
put("ply-float-list-count.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\nend_header\n")
put("ply-ascii-truncated.ply", ply_ascii(V, T).rsplit("\n", 4)[0] + "\n")
put("ply-ascii-index-out-of-range.ply", ply_ascii(V, T[:-1] + [(0, 1, 42)]))
put("ply-ascii-negative-index.ply", ply_ascii(V, T[:-1] + [(0, 1, -1)]))
put("ply-ascii-nan-coordinate.ply", ply_ascii(V_nan, T))
put("ply-ascii-face-two-vertices.ply", ply_ascii(V, T[:-1] + [(0, 1)]))
put("ply-ascii-repeated-vertex.ply", ply_ascii(V, T[:-1] + [(0, 1, 1)]))
put("ply-ascii-not-a-number.ply", ply_ascii(V, T).replace("\n1.0 0.0", "\n1.0 zero", 1).replace("\n1 0 0.0\n", "\n1 O 0.0\n", 1))
put("ply-ascii-huge-declared-count.ply", "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\n"
    "property float y\nproperty float z\nend_header\n0 0 0\n")
put("ply-ascii-nonmanifold-edge.ply", ply_ascii(V_nme, T_nme))
put("ply-ascii-closed.ply", ply_ascii(V_tet, T_tet))
put("ply-ascii-no-faces.ply", ply_ascii(V, []))
put("ply-empty.ply", "")

# PLY, binary
put("ply-binary-truncated.ply", ply_binary(V, T)[:-7])
put("ply-binary-index-out-of-range.ply", ply_binary(V, T[:-1] + [(0, 1, 1000)]))
put("ply-binary-big-endian-nan.ply", ply_binary(V_nan, T, big=True))
put("ply-binary-huge-declared-faces.ply", ply_binary(V, T, fcount=4000000000))
put("ply-binary-two-components.ply", ply_binary(V_two, T_two))
put("ply-binary-inconsistent-orientation.ply", ply_binary(V, T_flip, big=True))

# STL, ASCII
put("stl-ascii-truncated.stl", stl_ascii(V, T)[:-60])
put("stl-ascii-bad-keyword.stl", stl_ascii(V, T).replace("outer loop", "inner loop", 1))
put("stl-ascii-two-corners.stl", "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid s\n")
put("stl-ascii-not-a-number.stl", stl_ascii(V, T).replace("vertex 0 0 0.0", "vertex 0 0 zero", 1))
put("stl-ascii-degenerate-triangle.stl", stl_ascii(V_deg, T_deg))
put("stl-ascii-nan-coordinate.stl", stl_ascii(V_nan, T))
put("stl-ascii-empty-solid.stl", "solid nothing\nendsolid nothing\n")
put("stl-ascii-closed.stl", stl_ascii(V_tet, T_tet))
put("stl-ascii-nonmanifold-edge.stl", stl_ascii(V_nme, T_nme))
put("stl-ascii-two-components.stl", stl_ascii(V_two, T_two))

# STL, binary
put("stl-binary-truncated.stl", stl_binary(V, T)[:-20])
put("stl-binary-short-header.stl", b"\x01\x02" * 20)
put("stl-binary-huge-declared-count.stl", stl_binary(V, T, count=4000000000))
put("stl-binary-nan-coordinate.stl", stl_binary(V_nan, T))
put("stl-binary-no-triangles.stl", stl_binary(V, []))
put("stl-binary-inconsistent-orientation.stl", stl_binary(V, T_flip))
put("stl-binary-degenerate-triangle.stl", stl_binary(V_deg, T_deg))
put("stl-empty.stl", "")

# Names and kinds
put("mesh-without-extension", obj(V, T))
put("roof.dxf", "0\nSECTION\n")
os.makedirs(os.path.join(HERE, "a-directory.obj"), exist_ok=True)
put("a-directory.obj/.gitkeep", "")
