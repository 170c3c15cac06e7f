#!/usr/bin/env python3
"""Writes the workcell meshes the shipped tasks load (problems/meshes/).

machine-cell.stl: a machine tool's enclosure (problems/machine-tend.yaml),
0.44 m deep, 0.64 m wide, 0.57 m tall from the table, 2 cm walls, with a
window 0.24 m wide and 0.2 m tall in its front wall. Eight boxes that touch
but do not overlap (the mesh's inside is where a ray crosses its surface an
odd number of times), each 12 outward triangles, as ASCII STL.

  /usr/bin/python3 scripts/workcell_meshes.py   # from the repository root
"""
import os

# (x0, x1, y0, y1, z0, z1), metres, world frame (the mesh is placed at the identity).
BOXES = [
    (0.33, 0.77, -0.32, 0.32, 0.50, 0.52),   # roof
    (0.75, 0.77, -0.32, 0.32, -0.05, 0.50),  # back
    (0.35, 0.75, 0.30, 0.32, -0.05, 0.50),   # left side
    (0.35, 0.75, -0.32, -0.30, -0.05, 0.50),  # right side
    (0.33, 0.35, -0.32, 0.32, -0.05, 0.12),  # front, below the window
    (0.33, 0.35, -0.32, 0.32, 0.32, 0.50),   # front, above it
    (0.33, 0.35, 0.12, 0.32, 0.12, 0.32),    # front, left of it
    (0.33, 0.35, -0.32, -0.12, 0.12, 0.32),  # front, right of it
]


def box_triangles(x0, x1, y0, y1, z0, z1):
    """12 triangles, counter-clockwise seen from outside."""
    c = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]  # corner k: bits x, y, z
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    out = []
    for a, b, d, e in quads:
        out += [(c[a], c[b], c[d]), (c[a], c[d], c[e])]
    return out


def normal(t):
    u = [t[1][i] - t[0][i] for i in range(3)]
    v = [t[2][i] - t[0][i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    s = sum(x * x for x in n) ** 0.5
    return [x / s for x in n]


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    path = os.path.join(root, "problems", "meshes", "machine-cell.stl")
    lines = ["solid machine-cell"]
    for box in BOXES:
        for t in box_triangles(*box):
            lines.append("facet normal %g %g %g" % tuple(normal(t)))
            lines.append(" outer loop")
            lines += ["  vertex %g %g %g" % p for p in t]
            lines.append(" endloop")
            lines.append("endfacet")
    lines.append("endsolid machine-cell")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote %s: %d boxes, %d triangles" % (path, len(BOXES), 12 * len(BOXES)))


if __name__ == "__main__":
    main()
