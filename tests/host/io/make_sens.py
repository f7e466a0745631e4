#!/usr/bin/python3
"""Writes a ScanNet .sens (version 4, as SensReader's sensorData.h lays it out) from a sequence in
the export layout: its JPEG frames' bytes as they are, its poses and colour intrinsics, and a
zlib-compressed 16-bit depth image per frame (zeros: odam reads no depth). Written here with
struct and zlib only, independently of odam's reader.

With --export DIR it also writes what SensReader's export of that file holds: DIR/color/<i>.jpg
(the same bytes), DIR/pose/<i>.txt and DIR/intrinsic/intrinsic_color.txt (the float32 values
the file holds, written exactly).

usage: make_sens.py SEQ OUT.sens [--export DIR]
"""
import pathlib
import struct
import sys
import zlib


def matrix(path):
    values = [float(v) for v in pathlib.Path(path).read_text().split()]
    assert len(values) == 16, path
    return values


def as_float32(values):
    return list(struct.unpack("<%df" % len(values), struct.pack("<%df" % len(values), *values)))


def write_matrix(path, values):
    path.parent.mkdir(parents=True, exist_ok=True)
    rows = [values[4 * r:4 * r + 4] for r in range(4)]
    path.write_text("".join(" ".join(repr(v) for v in row) + "\n" for row in rows))


def main():
    seq, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    export = pathlib.Path(sys.argv[4]) if len(sys.argv) == 5 and sys.argv[3] == "--export" else None
    frames = sorted((int(p.stem), p) for p in (seq / "color").glob("*.jpg"))
    first = frames[0][1].read_bytes()
    # The JPEG's size from its first start-of-frame marker.
    at = 2
    while first[at + 1] not in (0xC0, 0xC1, 0xC2):
        at += 2 + struct.unpack(">H", first[at + 2:at + 4])[0]
    height, width = struct.unpack(">HH", first[at + 5:at + 9])
    identity = [1.0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]
    k = matrix(seq / "intrinsic" / "intrinsic_color.txt")
    name = b"odam test writer"
    depth = zlib.compress(bytes(2 * width * height))
    with open(out, "wb") as f:
        f.write(struct.pack("<IQ", 4, len(name)) + name)
        for m in (k, identity, k, identity):
            f.write(struct.pack("<16f", *m))
        f.write(struct.pack("<iiIIIIfQ", 2, 1, width, height, width, height, 1000.0, len(frames)))
        for i, path in frames:
            colour = path.read_bytes()
            f.write(struct.pack("<16f", *matrix(seq / "pose" / ("%d.txt" % i))))
            f.write(struct.pack("<QQQQ", 1000 * i, 1000 * i + 1, len(colour), len(depth)))
            f.write(colour + depth)
            if export:
                (export / "color").mkdir(parents=True, exist_ok=True)
                (export / "color" / ("%d.jpg" % i)).write_bytes(colour)
                write_matrix(export / "pose" / ("%d.txt" % i), as_float32(matrix(seq / "pose" / ("%d.txt" % i))))
        f.write(struct.pack("<Q", 0))  # no IMU frames
    if export:
        write_matrix(export / "intrinsic" / "intrinsic_color.txt", as_float32(k))


if __name__ == "__main__":
    main()
