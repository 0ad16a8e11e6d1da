#!/usr/bin/env python3
"""Writes the mesh fixtures of tests/data/geometry/ (Python 3 standard library only).

From an ascii .vtp (by default OpenSim's femur_r.vtp) it writes the same mesh
in the encodings VTK's XML writer produces, so the tests can check that each
loads to the same vertices and faces as the ascii original:

  femur_r_binary.vtp          format="binary": base64 of [UInt32 byte count][data],
                              encoded as one run (as VTK writes it); Float32/Int32,
                              plus a PointData Normals array the loader must skip
  femur_r_binary_uint64.vtp   header_type="UInt64", Float64 points, UInt32
                              connectivity, UInt64 offsets; header and data encoded
                              as two runs (as some other writers do)
  femur_r_zlib.vtp            compressor="vtkZLibDataCompressor", one 32 KiB block
                              per array (VTK's default block size)
  femur_r_zlib_uint64.vtp     zlib with UInt64 headers and 1368-byte blocks: many
                              blocks, the Float64 points an exact multiple (last
                              block size 0), the others with a partial last block
  femur_r_zlib_bigendian.vtp  byte_order="BigEndian", zlib, Int64 connectivity
  femur_r_appended_base64.vtp format="appended", <AppendedData encoding="base64">
  femur_r_appended_raw_zlib.vtp  format="appended", encoding="raw", zlib

and small .stl/.obj/.vtp fixtures of a tetrahedron and a cube.

Usage: scripts/make_geometry_fixtures.py [path/to/femur_r.vtp] [output folder]
"""

import base64
import os
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SOURCE = os.path.join(HERE, "..", "..", "shared", "opensim-models", "Geometry",
                              "femur_r.vtp")
DEFAULT_OUT = os.path.join(HERE, "..", "tests", "data", "geometry")

TYPE_CODES = {"Int32": "i", "UInt32": "I", "Int64": "q", "UInt64": "Q",
              "Float32": "f", "Float64": "d"}


def read_ascii_vtp(path):
    piece = ET.parse(path).getroot().find("PolyData/Piece")
    points = [float(v) for v in piece.find("Points/DataArray").text.split()]
    arrays = {a.get("Name"): a for a in piece.find("Polys").findall("DataArray")}
    connectivity = [int(v) for v in arrays["connectivity"].text.split()]
    offsets = [int(v) for v in arrays["offsets"].text.split()]
    return points, connectivity, offsets


def pack(values, vtk_type, order):
    return struct.pack(order + str(len(values)) + TYPE_CODES[vtk_type], *values)


def b64(data):
    return base64.b64encode(data).decode("ascii")


class Encoding:
    """How arrays are stored: header word, byte order, compression, base64 runs."""

    def __init__(self, header="UInt32", big_endian=False, zlib_block=None, split=False):
        self.header = header
        self.order = ">" if big_endian else "<"
        self.zlib_block = zlib_block  # block size in bytes, or None
        self.split = split  # uncompressed header and data as separate base64 runs

    def word(self, *values):
        return struct.pack(self.order + str(len(values)) + ("Q" if self.header == "UInt64" else "I"),
                           *values)

    def parts(self, data):
        """The header and the stored data of one array (before any base64)."""
        if self.zlib_block is None:
            return self.word(len(data)), data
        size = self.zlib_block
        blocks = [data[i:i + size] for i in range(0, len(data), size)]
        compressed = [zlib.compress(b) for b in blocks]
        header = self.word(len(blocks), size, len(data) % size, *[len(c) for c in compressed])
        return header, b"".join(compressed)

    def base64_text(self, data):
        header, stored = self.parts(data)
        # VTK encodes the compression header on its own but an uncompressed
        # byte count together with the data.
        if self.zlib_block is not None or self.split:
            return b64(header) + b64(stored)
        return b64(header + stored)

    def root_attributes(self):
        attrs = 'type="PolyData" version="%s" byte_order="%s"' % (
            "1.0" if self.header == "UInt64" else "0.1",
            "BigEndian" if self.order == ">" else "LittleEndian")
        if self.header == "UInt64":
            attrs += ' header_type="UInt64"'
        if self.zlib_block is not None:
            attrs += ' compressor="vtkZLibDataCompressor"'
        return attrs


def fake_normals(points):
    """Unit vectors from the origin: any Float32 array will do for the loader to skip."""
    out = []
    for i in range(0, len(points), 3):
        x, y, z = points[i:i + 3]
        n = (x * x + y * y + z * z) ** 0.5 or 1.0
        out += [x / n, y / n, z / n]
    return out


def write_vtp(path, mesh, enc, types, mode="binary", appended_encoding="base64", normals=False):
    """mode: "binary" (inline base64) or "appended"."""
    points, connectivity, offsets = mesh
    arrays = []  # (where, attributes, bytes)
    if normals:
        arrays.append(("PointData", 'type="Float32" Name="Normals" NumberOfComponents="3"',
                       pack(fake_normals(points), "Float32", enc.order)))
    arrays.append(("Points", 'type="%s" NumberOfComponents="3"' % types[0],
                   pack(points, types[0], enc.order)))
    arrays.append(("Polys", 'type="%s" Name="connectivity"' % types[1],
                   pack(connectivity, types[1], enc.order)))
    arrays.append(("Polys", 'type="%s" Name="offsets"' % types[2],
                   pack(offsets, types[2], enc.order)))

    appended = b""
    elements = {}
    for where, attrs, data in arrays:
        if mode == "binary":
            line = '<DataArray %s format="binary">%s</DataArray>' % (attrs, enc.base64_text(data))
        else:
            line = '<DataArray %s format="appended" offset="%d"/>' % (attrs, len(appended))
            if appended_encoding == "base64":
                appended += enc.base64_text(data).encode("ascii")
            else:
                header, stored = enc.parts(data)
                appended += header + stored
        elements.setdefault(where, []).append(line)

    out = ['<?xml version="1.0"?>', "<VTKFile %s>" % enc.root_attributes(), "  <PolyData>",
           '    <Piece NumberOfPoints="%d" NumberOfVerts="0" NumberOfLines="0" '
           'NumberOfStrips="0" NumberOfPolys="%d">' % (len(points) // 3, len(offsets))]
    for where in ("PointData", "Points", "Polys"):
        if where in elements:
            out.append('      <%s%s>' % (where, ' Normals="Normals"' if where == "PointData" else ""))
            out += ["        " + line for line in elements[where]]
            out.append("      </%s>" % where)
    out += ["    </Piece>", "  </PolyData>"]
    text = ("\n".join(out) + "\n").encode("ascii")
    if mode == "appended":
        text += ('  <AppendedData encoding="%s">\n   _' % appended_encoding).encode("ascii")
        text += appended + b"\n  </AppendedData>\n"
    text += b"</VTKFile>\n"
    with open(path, "wb") as f:
        f.write(text)


# A tetrahedron with outward faces, and a cube, for the .stl/.obj/strip fixtures.
TET_POINTS = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TET_FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def write_stl(folder):
    def normal(a, b, c):
        u = [b[i] - a[i] for i in range(3)]
        v = [c[i] - a[i] for i in range(3)]
        return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])

    lines = ["solid tetrahedron"]
    binary = bytearray(b"binary STL tetrahedron written by make_geometry_fixtures.py".ljust(80))
    binary += struct.pack("<I", len(TET_FACES))
    for face in TET_FACES:
        corners = [TET_POINTS[i] for i in face]
        n = normal(*corners)
        lines.append("  facet normal %g %g %g" % n)
        lines.append("    outer loop")
        lines += ["      vertex %g %g %g" % c for c in corners]
        lines += ["    endloop", "  endfacet"]
        binary += struct.pack("<3f", *n)
        for c in corners:
            binary += struct.pack("<3f", *c)
        binary += b"\0\0"
    lines.append("endsolid tetrahedron")
    with open(os.path.join(folder, "tetrahedron_ascii.stl"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(folder, "tetrahedron_binary.stl"), "wb") as f:
        f.write(binary)


def write_obj(folder):
    corners = [(x, y, z) for x in (0, 1) for y in (0, 1) for z in (0, 1)]
    # Quads, 1-based, counterclockwise seen from outside; two use v/t/n and v//n.
    quads = ["1 2 4 3", "5 7 8 6", "1 5 6 2", "3 4 8 7", "1 3 7 5", "2 6 8 4"]
    lines = ["# unit cube written by make_geometry_fixtures.py", "o cube"]
    lines += ["v %g %g %g" % c for c in corners]
    lines += ["vt 0 0", "vn 0 0 -1"]
    for i, q in enumerate(quads):
        if i == 0:
            q = " ".join(v + "/1/1" for v in q.split())
        elif i == 1:
            q = " ".join(v + "//1" for v in q.split())
        lines.append("f " + q)
    with open(os.path.join(folder, "cube.obj"), "w") as f:
        f.write("\n".join(lines) + "\n")


def write_strips_vtp(folder):
    """The tetrahedron as one 4-point strip (2 triangles) plus 2 polygons, in ascii."""
    points = " ".join("%g %g %g" % p for p in TET_POINTS)
    text = """<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">
  <PolyData>
    <Piece NumberOfPoints="4" NumberOfStrips="1" NumberOfPolys="2">
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="ascii">%s</DataArray>
      </Points>
      <Strips>
        <DataArray type="Int32" Name="connectivity" format="ascii">1 2 3 0</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">4</DataArray>
      </Strips>
      <Polys>
        <DataArray type="Int32" Name="connectivity" format="ascii">0 2 1 0 1 3</DataArray>
        <DataArray type="Int32" Name="offsets" format="ascii">3 6</DataArray>
      </Polys>
    </Piece>
  </PolyData>
</VTKFile>
""" % points
    with open(os.path.join(folder, "tetrahedron_strips.vtp"), "w") as f:
        f.write(text)


def main():
    source = sys.argv[1] if len(sys.argv) > 1 else DEFAULT_SOURCE
    folder = sys.argv[2] if len(sys.argv) > 2 else DEFAULT_OUT
    os.makedirs(folder, exist_ok=True)
    mesh = read_ascii_vtp(source)

    def out(name):
        return os.path.join(folder, name)

    write_vtp(out("femur_r_binary.vtp"), mesh, Encoding(), ("Float32", "Int32", "Int32"),
              normals=True)
    write_vtp(out("femur_r_binary_uint64.vtp"), mesh, Encoding(header="UInt64", split=True),
              ("Float64", "UInt32", "UInt64"))
    write_vtp(out("femur_r_zlib.vtp"), mesh, Encoding(zlib_block=32768),
              ("Float32", "Int32", "Int32"))
    write_vtp(out("femur_r_zlib_uint64.vtp"), mesh, Encoding(header="UInt64", zlib_block=1368),
              ("Float64", "Int64", "UInt64"))
    write_vtp(out("femur_r_zlib_bigendian.vtp"), mesh,
              Encoding(big_endian=True, zlib_block=4096), ("Float32", "Int64", "Int32"))
    write_vtp(out("femur_r_appended_base64.vtp"), mesh, Encoding(), ("Float32", "Int64", "Int64"),
              mode="appended", appended_encoding="base64", normals=True)
    write_vtp(out("femur_r_appended_raw_zlib.vtp"), mesh, Encoding(zlib_block=32768),
              ("Float32", "Int32", "Int32"), mode="appended", appended_encoding="raw",
              normals=True)
    write_stl(folder)
    write_obj(folder)
    write_strips_vtp(folder)


if __name__ == "__main__":
    main()
