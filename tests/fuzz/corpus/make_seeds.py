#!/usr/bin/env python3
"""Writes the seed corpora of tests/fuzz (one folder per harness): a few inputs each that
reach every branch of the harness with ordinary numbers and with the edges of the double
range (NaN, Inf, DBL_MAX, subnormals, -0). libFuzzer grows its own corpus from these."""
import math
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
EDGES = [0.0, -0.0, 1.0, -1.0, 0.5, math.pi, 1e-300, 1e300, 5e-324, 1.7976931348623157e308,
         float("nan"), float("inf"), -float("inf")]


def doubles(values):
    return b"".join(struct.pack("<d", v) for v in values)


def bounded(value, limit):
    """The bytes fuzz_input.hpp's Input::bounded(limit) reads as value."""
    return struct.pack("<Q", round((value / limit + 1) / 2 * 2**53) << 11)


def write(harness, name, data):
    folder = os.path.join(HERE, harness)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data)


def main():
    identity = [1, 0, 0, 0, 1, 0, 0, 0, 1]
    rotation = [0.36, 0.48, -0.8, -0.8, 0.6, 0.0, 0.48, 0.64, 0.6]
    for mode in range(6):
        write("rotation_factories", f"identity_{mode}", bytes([mode]) + doubles(identity))
        write("rotation_factories", f"rotation_{mode}", bytes([mode]) + doubles(rotation))
        write("rotation_factories", f"edges_{mode}", bytes([mode]) + doubles(EDGES[:9]))
        write("rotation_factories", f"huge_{mode}", bytes([mode]) + doubles([1.7976931348623157e308] + [0] * 8))
    # Mode 5, products: 64 steps of r = r q r, then two translations.
    write("rotation_factories", "chain_5", bytes([5]) + doubles([0.9, 0.1, 0.2, 0.3, 0.7, -0.4, 0.1, 0.5]) +
          bytes([63]) + doubles([1, 2, 3, -4, 5, 6]))
    for which in (0, 5, 6, 11, 12, 23, 0x80, 0x86 + 12):
        write("euler", f"sequence_{which}", bytes([which]) + bytes(range(24)))
    for mode in range(3):
        write("exp_log", f"mode_{mode}", bytes([mode]) + bytes(range(8 * 3)) + bytes([mode * 40]) + bytes(range(8, 8 + 8 * 5)))
    for mode in range(16):
        write("undistort", f"mode_{mode}", bytes([mode]) + doubles([0.3, -0.2]) + bytes([10, 20]) + bytes(range(40)))
    # The wide-angle models (mode 32 + 64 model), with parameters in their ranges.
    for model, (p0, p1) in enumerate([(0.9, 0), (0.6, 1.1), (-0.2, 0.6), (0.9, 0)]):
        write("undistort", f"wide_angle_{model}",
              bytes([32 + 64 * model]) + doubles([0.3, -0.2]) + bytes([10, 20]) + bounded(p0, 4) + bounded(p1, 4))
    write("undistort", "nan_target", bytes([1]) + doubles([float("nan"), 0.0]) + bytes([10, 20]) + bytes(range(40)))
    write("camera_projective", "camera", bytes([1]) + bytes(range(64)) + bytes([0, 128]))
    write("camera_projective", "camera_negative", bytes([1]) + bytes(range(64, 128)) + bytes([1, 3]))
    write("camera_projective", "projective_identity", bytes([0]) + doubles([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]))
    write("camera_projective", "projective_edges", bytes([0]) + doubles(EDGES + [2.0, 3.0, 4.0]))
    # projection: model byte, K (5), rvec (3), t (3 or 3 raw), n, then (kind, value) per coordinate.
    ordinary_points = bytes([12]) + b"".join(bytes([0]) + struct.pack("<Q", (i * 0x9E3779B97F4A7C15) % 2**64)
                                            for i in range(36))
    edge_points = bytes([len(EDGES)]) + b"".join(bytes([200]) + doubles([e]) for e in EDGES * 3)
    for model in (0, 1, 2, 0x80, 0x81, 0x82):
        camera = bytes([model]) + bytes(range(40, 40 + 8 * 8))
        if model & 0x80:
            camera += doubles([0.1, -0.2, 1e300])
        else:
            camera += bytes(range(100, 100 + 8 * 3))
        write("projection", f"ordinary_{model}", camera + ordinary_points)
        write("projection", f"edges_{model}", camera + edge_points)
    # The fisheye and the wide-angle models (3 to 7), with parameters in their ranges.
    for model, lens in [(3, b""), (4, bounded(0.9, 4)), (5, bounded(0.6, 4) + bounded(1.1, 4)),
                        (6, bounded(-0.2, 4) + bounded(0.6, 4)), (7, bounded(0.9, 4))]:
        camera = bytes([model]) + bytes(range(40, 40 + 8 * 8)) + bytes(range(100, 100 + 8 * 3)) + lens
        write("projection", f"ordinary_{model}", camera + ordinary_points)
    return 0


if __name__ == "__main__":
    sys.exit(main())
