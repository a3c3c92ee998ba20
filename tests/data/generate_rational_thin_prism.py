#!/usr/bin/env python3
"""Reference vectors for rtf's RationalThinPrism lens, from OpenCV (opencv-python).

OpenCV's full radial-tangential model: cv2.projectPoints with 8 (rational k4..k6), 12 (thin
prism s1..s4) and 14 (tilt, here zero) distCoeffs; its Jacobian output's d pixel / d tvec
(which is d pixel / d X_cam, the lens's chain rule included); cv2.undistortPoints with tight
criteria. Regenerate with:
    python3 tests/data/generate_rational_thin_prism.py   (numpy, opencv-python)
The tests read the CSV; they never run Python.

camera_rational_thin_prism.csv: camera, count (8, 12 or 14), fx fy cx cy, k1 k2 p1 p2 k3 k4 k5
    k6 s1 s2 s3 s4 (zero beyond count), rvec, tvec, X Y Z (world point), u v (cv2.projectPoints),
    J00..J12 (the 2x3 d (u, v) / d tvec, row-major), cv_undistorted_x/y (cv2.undistortPoints),
    true_x/y (the exact normalized point).
"""
import csv
import os

import cv2
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
rng = np.random.default_rng(19)
tight = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 200, 1e-15)


def r(v):
    return repr(float(v))


rows = []
for camera in range(36):
    count = (8, 12, 14)[camera % 3]
    fx, fy = rng.uniform(300, 1500, 2)
    cx, cy = rng.uniform(200, 800, 2)
    rvec = rng.normal(size=3) * rng.uniform(0, 1.2)
    tvec = rng.uniform(-2, 2, 3)
    K = np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1]])
    R, _ = cv2.Rodrigues(rvec)
    # A calibrated wide lens: the rational denominator and the prisms are small corrections.
    c = np.zeros(14)
    c[:8] = [rng.uniform(-0.3, 0.3), rng.uniform(-0.1, 0.1), rng.uniform(-1e-3, 1e-3), rng.uniform(-1e-3, 1e-3),
             rng.uniform(-0.01, 0.01), rng.uniform(-0.3, 0.3), rng.uniform(-0.05, 0.05), rng.uniform(-0.01, 0.01)]
    if count >= 12:
        c[8:12] = rng.uniform(-2e-3, 2e-3, 4)
    coeffs = c[:count]
    points = []
    for _ in range(25):
        z = rng.uniform(0.5, 20)
        pc = np.array([rng.uniform(-0.6, 0.6) * z, rng.uniform(-0.6, 0.6) * z, z])
        points.append(R.T @ (pc - tvec))
    points = np.array(points)
    pixels, jacobian = cv2.projectPoints(points, rvec, tvec, K, coeffs)
    pixels = pixels.reshape(-1, 2)
    undistorted = cv2.undistortPoints(pixels.reshape(-1, 1, 2), K, coeffs, criteria=tight).reshape(-1, 2)
    cam = (R @ points.T + tvec[:, None]).T
    normalized = cam[:, :2] / cam[:, 2:]
    for i, (X, px, und, nrm) in enumerate(zip(points, pixels, undistorted, normalized)):
        d_tvec = jacobian[2 * i:2 * i + 2, 3:6]
        rows.append([camera, count, fx, fy, cx, cy, *c[:12], *rvec, *tvec, *X, *px, *d_tvec.ravel(), *und, *nrm])

with open(os.path.join(HERE, "camera_rational_thin_prism.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["camera", "count", "fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6", "s1", "s2",
                "s3", "s4", "rx", "ry", "rz", "tx", "ty", "tz", "X", "Y", "Z", "u", "v", "J00", "J01", "J02", "J10",
                "J11", "J12", "cv_undistorted_x", "cv_undistorted_y", "true_x", "true_y"])
    for row in rows:
        w.writerow([row[0], row[1]] + [r(v) for v in row[2:]])
print(f"{len(rows)} projections through the rational thin-prism lens, OpenCV {cv2.__version__}")
