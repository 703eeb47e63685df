"""Coordinate transformation of the automatic mode (report 3.4.3), in floating point:
the reference the DAP IREF and RELHND are tested against.

Equations (10)-(14): the object's origin P0 and three points 8 inches along its X, Y
and Z axes, measured in manipulator coordinates, give

    [T] = P0'                 [A] = 1/8 [P1' - P0', P2' - P0', P3' - P0']  (columns)

and a point P of the object goes to P' = [A] P + [T].  A relative hand variable
block also carries the hand's elevation W and azimuth R (degrees, as WP and SR); the
hand's direction from its wrist pivot is transformed with the positions (the
difference of the transformed hand and wrist pivot) and gives W' and R' with
0 <= W' < 180 (equation 9).
"""
from __future__ import annotations

import numpy as np

REFERENCE_DISTANCE = 8.0      # inches from P0 to each reference point, equation (11)


def transformation(p0, p1, p2, p3):
    """[A] (3x3) and [T] (3,) from the four measured points, equations (13), (14)."""
    p0 = np.asarray(p0, dtype=float)
    a = np.column_stack([np.asarray(p, dtype=float) - p0 for p in (p1, p2, p3)])
    return a / REFERENCE_DISTANCE, p0.copy()


def hand_direction(w_deg, r_deg):
    """Unit vector from the wrist pivot to the fingertip for elevation W, azimuth R."""
    w, r = np.radians(w_deg), np.radians(r_deg)
    return np.array([np.sin(w) * np.cos(r), np.sin(w) * np.sin(r), -np.cos(w)])


def relative_to_hand(rel, origin, a, t):
    """Hand variables (X, Y, Z, W, R) in manipulator coordinates of a relative hand
    block rel = (X, Y, Z, W, R) recorded with the object origin ``origin``."""
    rel = np.asarray(rel, dtype=float)
    pos = a @ (rel[:3] - np.asarray(origin, dtype=float)) + t
    d = a @ hand_direction(rel[3], rel[4])
    w = np.degrees(np.arctan2(np.hypot(d[0], d[1]), -d[2]))
    r = np.degrees(np.arctan2(d[1], d[0]))
    return np.array([*pos, w, r])


def placed(points, angle_deg: float, shift):
    """Points (N, 3) of an object turned by ``angle_deg`` about Z (about the
    manipulator origin) and shifted by ``shift``: how the tests move an object."""
    c, s = np.cos(np.radians(angle_deg)), np.sin(np.radians(angle_deg))
    rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return np.asarray(points, dtype=float) @ rot.T + np.asarray(shift, dtype=float)
