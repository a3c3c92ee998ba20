#!/usr/bin/env python3
"""Reference vectors for rtf's pinhole camera, from OpenCV (opencv-python).

Regenerate with:  python3 tests/data/generate_camera.py   (numpy, opencv-python)
The tests read the CSV files; they never run Python.

camera_projection.csv: camera, fx fy cx cy, rx ry rz (OpenCV rvec, world -> camera),
                       tx ty tz (tvec), X Y Z (world point), u v (cv2.projectPoints)
camera_distortion.csv: camera, fisheye (0 = radial-tangential k1 k2 p1 p2 k3, 1 = fisheye
                       k1..k4 in c0..c3), K, coefficients, rvec, tvec, world point, the
                       OpenCV pixel, OpenCV's undistorted normalized point and the true one.
camera_skew.csv:       a skewed K: cv2.projectPoints's pixel (which ignores the skew) and the
                       exact one, q ~ K (R X + t), from numpy.
camera_decomposition.csv: case, scale (the factor P was multiplied by), P (3x4 row-major),
                       K R C from cv2.decomposeProjectionMatrix (K normalized by OpenCV's
                       own K(2,2)), and the true K R C the P was built from.
"""
import csv
import os

import cv2
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
rng = np.random.default_rng(6)


def random_camera():
    fx, fy = rng.uniform(300, 1500, 2)
    cx, cy = rng.uniform(200, 800, 2)
    rvec = rng.normal(size=3) * rng.uniform(0, 1.2)
    tvec = rng.uniform(-2, 2, 3)
    return fx, fy, cx, cy, rvec, tvec


def r(v):
    return repr(float(v))


projection_rows = []
for camera in range(40):
    fx, fy, cx, cy, rvec, tvec = random_camera()
    K = np.array([[fx, 0, cx], [0, fy, cy], [0, 0, 1]])
    R, _ = cv2.Rodrigues(rvec)
    points = []
    while len(points) < 25:
        pc = np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0.5, 20)])
        points.append(R.T @ (pc - tvec))  # a world point in front of the camera
    points = np.array(points)
    pixels, _ = cv2.projectPoints(points, rvec, tvec, K, None)
    pixels = pixels.reshape(-1, 2)
    # Independent check with numpy: q ~ K (R X + t).
    q = (K @ (R @ points.T + tvec[:, None])).T
    assert np.max(np.abs(q[:, :2] / q[:, 2:] - pixels)) < 1e-9
    for X, px in zip(points, pixels):
        projection_rows.append([camera, fx, fy, cx, cy, *rvec, *tvec, *X, *px])

decomposition_rows = []
for case in range(60):
    fx, fy, cx, cy, rvec, tvec = random_camera()
    skew = rng.uniform(-5, 5) if case % 3 == 0 else 0.0
    K = np.array([[fx, skew, cx], [0, fy, cy], [0, 0, 1]])
    R, _ = cv2.Rodrigues(rvec)
    C = -R.T @ tvec
    scale = rng.uniform(0.01, 100) * (-1 if case % 2 else 1)
    P = scale * K @ np.hstack([R, tvec[:, None]])
    K_cv, R_cv, C_h, *_ = cv2.decomposeProjectionMatrix(P)
    K_cv = K_cv / K_cv[2, 2]
    C_cv = (C_h[:3] / C_h[3]).ravel()
    decomposition_rows.append([case, scale, *P.ravel(), *K_cv.ravel(), *R_cv.ravel(), *C_cv,
                               *K.ravel(), *R.ravel(), *C])


# Distortion: OpenCV's radial-tangential (cv2.projectPoints with distCoeffs) and fisheye
# (cv2.fisheye.projectPoints, with a skew alpha) models, and their inverses with tight
# iteration criteria (cv2.undistortPoints and cv2.fisheye.undistortPoints with criteria).
tight = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 200, 1e-15)
distortion_rows = []
for camera in range(40):
    fisheye = camera % 2 == 1
    fx, fy, cx, cy, rvec, tvec = random_camera()
    R, _ = cv2.Rodrigues(rvec)
    if fisheye:
        coeffs = rng.uniform(-0.05, 0.05, 4)
        # cv2.fisheye.undistortPoints ignores the skew alpha (and then reports failure as
        # -1e6), so only every other fisheye camera has one: those check projection only.
        alpha = rng.uniform(-0.01, 0.01) if camera % 4 == 1 else 0.0
        reach = 1.2
    else:
        coeffs = np.array([rng.uniform(-0.3, 0.3), rng.uniform(-0.1, 0.1), rng.uniform(-1e-3, 1e-3),
                           rng.uniform(-1e-3, 1e-3), rng.uniform(-0.01, 0.01)])
        alpha = 0.0
        reach = 0.6
    K = np.array([[fx, fx * alpha, cx], [0, fy, cy], [0, 0, 1]])
    points = []
    for _ in range(25):
        z = rng.uniform(0.5, 20)
        pc = np.array([rng.uniform(-reach, reach) * z, rng.uniform(-reach, reach) * z, z])
        points.append(R.T @ (pc - tvec))
    points = np.array(points)
    if fisheye:
        pixels, _ = cv2.fisheye.projectPoints(points.reshape(-1, 1, 3), rvec, tvec, K, coeffs, alpha=alpha)
        undistorted = cv2.fisheye.undistortPoints(pixels, K, coeffs, criteria=tight)
        if alpha != 0.0:
            undistorted = np.full_like(undistorted, np.nan)
    else:
        pixels, _ = cv2.projectPoints(points, rvec, tvec, K, coeffs)
        undistorted = cv2.undistortPoints(pixels, K, coeffs, criteria=tight)
    pixels = pixels.reshape(-1, 2)
    undistorted = undistorted.reshape(-1, 2)
    # The exact normalized coordinates the points had, for checking the inverses.
    normalized = ((R @ points.T + tvec[:, None])[:2] / (R @ points.T + tvec[:, None])[2]).T
    for X, px, und, nrm in zip(points, pixels, undistorted, normalized):
        padded = list(coeffs) + [0.0] * (5 - len(coeffs))
        distortion_rows.append([camera, 1.0 if fisheye else 0.0, fx, fy, cx, cy, fx * alpha, *padded, *rvec, *tvec,
                                *X, *px, *und, *nrm])


# Skew: cv2.projectPoints reads only fx, fy, cx, cy and ignores K[0, 1]; the exact pixel
# of q ~ K (R X + t) with the skew is computed with numpy beside it.
skew_rows = []
for camera in range(10):
    fx, fy, cx, cy, rvec, tvec = random_camera()
    skew = rng.uniform(2, 20)
    K = np.array([[fx, skew, cx], [0, fy, cy], [0, 0, 1]])
    R, _ = cv2.Rodrigues(rvec)
    for _ in range(5):
        pc = np.array([rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(0.5, 20)])
        X = R.T @ (pc - tvec)
        cv_px, _ = cv2.projectPoints(X.reshape(1, 3), rvec, tvec, K, None)
        q = K @ (R @ X + tvec)
        skew_rows.append([camera, fx, fy, cx, cy, skew, *rvec, *tvec, *X, *cv_px.ravel(), *(q[:2] / q[2])])


def write(name, header, rows):
    with open(os.path.join(HERE, name), "w", newline="") as f:
        f.write(f"# generated by generate_camera.py with OpenCV {cv2.__version__}, numpy {np.__version__}\n")
        w = csv.writer(f)
        w.writerow(header)
        for row in rows:
            w.writerow([row[0]] + [r(v) for v in row[1:]])


write("camera_projection.csv",
      ["camera", "fx", "fy", "cx", "cy", "rx", "ry", "rz", "tx", "ty", "tz", "X", "Y", "Z", "u", "v"],
      projection_rows)
write("camera_decomposition.csv",
      ["case", "scale"] + [f"P{i}{j}" for i in range(3) for j in range(4)]
      + [f"cvK{i}{j}" for i in range(3) for j in range(3)] + [f"cvR{i}{j}" for i in range(3) for j in range(3)]
      + ["cvCx", "cvCy", "cvCz"]
      + [f"K{i}{j}" for i in range(3) for j in range(3)] + [f"R{i}{j}" for i in range(3) for j in range(3)]
      + ["Cx", "Cy", "Cz"],
      decomposition_rows)
write("camera_distortion.csv",
      ["camera", "fisheye", "fx", "fy", "cx", "cy", "skew", "c0", "c1", "c2", "c3", "c4", "rx", "ry", "rz",
       "tx", "ty", "tz", "X", "Y", "Z", "u", "v", "cv_undistorted_x", "cv_undistorted_y", "true_x", "true_y"],
      distortion_rows)
write("camera_skew.csv",
      ["camera", "fx", "fy", "cx", "cy", "skew", "rx", "ry", "rz", "tx", "ty", "tz", "X", "Y", "Z",
       "cv_u", "cv_v", "u", "v"], skew_rows)
print(f"{len(distortion_rows)} distorted projections, {len(skew_rows)} skewed")
print(f"{len(projection_rows)} projections, {len(decomposition_rows)} decompositions")
