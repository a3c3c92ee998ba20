#!/usr/bin/env python3
"""Reference vectors for rtf's wide-angle lens models, from their published formulas.

Each pixel is computed from the camera-frame point X = (x, y, z) as the papers write the
projection (not through the normalized point rtf uses), in numpy's double precision:
  unified (Mei & Rives, ICRA 2007):      m = (x, y) / (z + xi |X|)
  EUCM (Khomutenko et al., RA-L 2016):   m = (x, y) / (alpha d + (1 - alpha) z),
                                         d = sqrt(beta (x^2 + y^2) + z^2)
  double sphere (Usenko et al., 3DV 2018): m = (x, y) / (alpha d2 + (1 - alpha) (xi d1 + z)),
                                         d1 = |X|, d2 = |(x, y, xi d1 + z)|
  FOV (Devernay & Faugeras 2001, eq. 13): m = (r_d / r_u) (x, y) / z, r_u = |(x, y)| / z,
                                         r_d = atan(2 r_u tan(omega / 2)) / omega
and pixel = (fx mx + cx, fy my + cy). Points reach 80 degrees off the axis. Regenerate with:
    python3 tests/data/generate_wide_angle.py   (numpy)
The tests read the CSV; they never run Python.

camera_wide_angle.csv: camera, model (0 unified, 1 EUCM, 2 double sphere, 3 FOV), fx fy cx cy,
    p0 p1 (xi; alpha beta; xi alpha; omega), x y z (camera frame), u v.
"""
import csv
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
rng = np.random.default_rng(2018)


def project(model, p, X):
    x, y, z = X
    if model == 0:
        (xi,) = p[:1]
        denominator = z + xi * np.linalg.norm(X)
    elif model == 1:
        alpha, beta = p
        d = np.sqrt(beta * (x * x + y * y) + z * z)
        denominator = alpha * d + (1 - alpha) * z
    elif model == 3:
        omega = p[0]
        r_u = np.hypot(x, y) / z
        r_d = np.arctan(2 * r_u * np.tan(omega / 2)) / omega
        return r_d / r_u * x / z, r_d / r_u * y / z
    else:
        xi, alpha = p
        d1 = np.linalg.norm(X)
        w = xi * d1 + z
        d2 = np.sqrt(x * x + y * y + w * w)
        denominator = alpha * d2 + (1 - alpha) * w
    return x / denominator, y / denominator


rows = []
for camera in range(40):
    model = camera % 4
    fx, fy = rng.uniform(200, 600, 2)
    cx, cy = rng.uniform(300, 700, 2)
    if model == 0:
        p = [rng.uniform(0.0, 2.0), 0.0]  # xi past 1: a fisheye through the sphere
    elif model == 1:
        p = [rng.uniform(0.3, 0.9), rng.uniform(0.5, 2.0)]
    elif model == 2:
        p = [rng.uniform(-0.5, 0.5), rng.uniform(0.3, 0.8)]
    else:
        p = [rng.uniform(0.3, 2.0), 0.0]  # omega: the field of view the lens images whole
    for _ in range(30):
        theta = rng.uniform(0, np.radians(80))
        phi = rng.uniform(-np.pi, np.pi)
        distance = rng.uniform(0.2, 30)
        X = distance * np.array([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)])
        mx, my = project(model, p, X)
        rows.append([camera, model, fx, fy, cx, cy, p[0], p[1], *X, fx * mx + cx, fy * my + cy])

with open(os.path.join(HERE, "camera_wide_angle.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["camera", "model", "fx", "fy", "cx", "cy", "p0", "p1", "x", "y", "z", "u", "v"])
    for row in rows:
        w.writerow([row[0], row[1]] + [repr(float(v)) for v in row[2:]])
print(f"{len(rows)} wide-angle projections")
