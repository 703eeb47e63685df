"""Hand position control, float reference model (report 3.3.4 - 3.3.4.3.3).

Written from the report, not from the DAP program: it is what the DAP routines
GRID, FSRT, CFES/CFMV (and, in ``obstacles``, PHCK ... SUBG) are tested against,
and what plots use.  Angles are degrees, lengths inches, times seconds.

The optimisation (3.3.4.2): SP and EP take every multiple of ``GRID_STEP_DEG``
inside their travel; for each intersection equation (3) gives MX MY MZ from the
final hand variables (WP = W, SR from the azimuth R by ``fsrt``); the transit time
is the largest of the X Y Z SP EP times, equations (5)-(6).  An intersection whose
MX MY MZ leave the boundary table, or whose constraint-table entry is the zero
flag or does not admit WP, is flagged with the largest time.  The smallest time
wins (the first one, SP outer and EP inner, on a tie).

The tables the DAP program loads (``dap_grid_words``) come from here: the grid
angles, L sin SP, L cos SP, M sin EP, M cos EP, the pivot-constraint table
derived from the arm's geometry (``constraint_limits``, docs/hardware.md) and
the X/Y/Z boundary table (the travel the buffers can reach).
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from . import constants as C
from .kinematics import elbow_position, forward, wrist_position

SP_AXIS, EP_AXIS, WP_AXIS = (C.AXIS_BY_NAME[n] for n in ("SP", "EP", "WP"))
FLAG = math.inf          # a flagged grid time (the DAP program stores '77777)


def grid_angles(axis: C.Axis) -> list[float]:
    """Every multiple of the grid step inside the axis's travel, degrees."""
    step = C.GRID_STEP_DEG
    lo = math.ceil(axis.travel_lo / step)
    hi = math.floor(axis.travel_hi / step)
    return [k * step for k in range(lo, hi + 1)]


GRID_SP = grid_angles(SP_AXIS)      # -105 .. 105: 15 values
GRID_EP = grid_angles(EP_AXIS)      # -180 .. 180: 25 values
N_SP, N_EP = len(GRID_SP), len(GRID_EP)
UNIT_DEG = C.WP_LIMIT_UNIT_REV * 360.0


def _reach_units(axis: C.Axis) -> tuple[float, float]:
    """The travel the buffers reach (whole counts LOLM..HILM), engineering units."""
    return axis.to_units(axis.lo_limit), axis.to_units(axis.hi_limit)


def boundary_table() -> list[float]:
    """X lo, X hi, Y lo, Y hi, Z lo, Z hi (inches), then SR lo, SR hi (degrees):
    the reachable travel, rounded inwards to the program's word (1/128 in,
    1/8192 rev) so that FBUF never clips a grid solution."""
    out = []
    for name in ("X", "Y", "Z", "SR"):
        a = C.AXIS_BY_NAME[name]
        lo, hi = _reach_units(a)
        q = a.fmt.scale * (1 / 360 if a.kind == "angle" else 1)
        out += [math.ceil(lo * q) / q, math.floor(hi * q) / q]
    return out


BOUNDS = boundary_table()


# ---- the pivot-constraint table (Figure 3-15 lost; derived, docs/hardware.md) ----

def _plane_points(start, angles_deg, length, step):
    """Points every ``step`` inches along a limb from ``start`` at an absolute angle
    from the downward vertical, in the arm's plane (r horizontal, z up): one row of
    points per angle of ``angles_deg`` (a sequence; each angle as math.sin/cos
    give it, so a row is the same whether alone or with others)."""
    n = max(1, math.ceil(length / step))
    tl = np.linspace(0.0, 1.0, n + 1) * length
    a = [math.radians(x) for x in angles_deg]
    sin = np.array([math.sin(x) for x in a])[:, None]
    cos = np.array([math.cos(x) for x in a])[:, None]
    return np.stack([start[0] + tl * sin, start[1] - tl * cos], axis=-1)


def _hits_arm_base(points, cl: C.Clearance = C.CLEARANCE) -> np.ndarray:
    """Per row of points: does any lie in the motor platform or the hoist tube."""
    r, z = np.abs(points[..., 0]), points[..., 1]
    platform = (r < cl.platform_radius) & (z > -cl.platform_below) & (z < cl.platform_above)
    tube = (r < cl.tube_radius) & (z >= cl.platform_above)
    return np.any(platform | tube, axis=-1)


def constraint_limits(sp: float, ep: float, geometry: C.Geometry = C.GEOMETRY,
                      cl: C.Clearance = C.CLEARANCE):
    """(lo, hi) wrist-pivot limits in units of ``WP_LIMIT_UNIT_REV`` for the grid
    intersection (sp, ep) in degrees, or None (the zero flag) if no WP is allowed.

    Rules: the angle between upper arm and forearm, 180 - |EP - SP|, and between
    forearm and hand, 180 - |WP - EP|, at least ``min_limb_angle``; the forearm
    (elbow to wrist pivot) and the hand (wrist pivot to fingertip, N) clear of the
    motor platform and the hoist tube; WP inside its reachable travel.  The limits
    are the widest run of allowed unit steps containing WP = EP (the hand in line
    with the forearm), or the widest run if EP itself is not allowed."""
    g = geometry
    if 180.0 - abs(ep - sp) < cl.min_limb_angle:
        return None
    s = math.radians(sp)
    elbow = (g.L * math.sin(s), -g.L * math.cos(s))
    forearm = _plane_points(elbow, [ep], g.M, cl.sample_step)[0]
    if _hits_arm_base(forearm[1:], cl):
        return None
    wrist = tuple(forearm[-1])
    wlo, whi = _reach_units(WP_AXIS)
    units = range(math.ceil(wlo / UNIT_DEG), math.floor(whi / UNIT_DEG) + 1)
    wps = [u * UNIT_DEG for u in units]
    hits = _hits_arm_base(_plane_points(wrist, wps, g.N, cl.sample_step), cl)
    ok = [(u, 180.0 - abs(wp - ep) >= cl.min_limb_angle and not hit)
          for u, wp, hit in zip(units, wps, hits.tolist())]
    runs, cur = [], []
    for u, good in ok:
        if good:
            cur.append(u)
        elif cur:
            runs.append(cur)
            cur = []
    if cur:
        runs.append(cur)
    if not runs:
        return None
    home = [r for r in runs if r[0] * UNIT_DEG <= ep <= r[-1] * UNIT_DEG]
    run = home[0] if home else max(runs, key=len)
    return run[0], run[-1]


def constraint_table():
    """The table row by row (SP outer, EP inner): (lo, hi) units or None."""
    return [constraint_limits(sp, ep) for sp in GRID_SP for ep in GRID_EP]


CONSTRAINTS = constraint_table()


def pack_constraint(entry) -> int:
    """The DAP word of one entry: lo in the high byte (signed), hi + 128 in the low
    byte; the zero flag is 0 (no allowed entry packs to 0: that would be hi < lo)."""
    if entry is None:
        return 0
    lo, hi = entry
    return ((lo & 0xFF) << 8) | (hi + 128)


def unpack_constraint(word: int):
    """Inverse of ``pack_constraint`` (a 16-bit pattern or a signed word)."""
    w = int(word) & 0xFFFF
    if w == 0:
        return None
    lo = w >> 8
    return (lo - 256 if lo & 0x80 else lo), (w & 0xFF) - 128


def wp_allowed(entry, wp_deg: float) -> bool:
    return entry is not None and entry[0] * UNIT_DEG <= wp_deg <= entry[1] * UNIT_DEG


# ---- FSRT and the grid ---------------------------------------------------------

def fsrt(r_deg: float, isr_deg: float, bounds=BOUNDS) -> float:
    """The shoulder rotation that points the arm at azimuth R with the least
    rotation from ISR, inside SR's travel (Appendix III, FSRT)."""
    d = (r_deg - isr_deg + 180.0) % 360.0 - 180.0
    fsr = isr_deg + d
    if fsr > bounds[7]:
        fsr -= 360.0
    elif fsr < bounds[6]:
        fsr += 360.0
    return fsr


class GridResult(NamedTuple):
    index: int | None         # k = i * N_EP + j of the minimum, None if all flagged
    times: np.ndarray         # (N_SP, N_EP) transit times, inf where flagged
    fmv: np.ndarray | None    # the chosen manipulator variables (7)
    tmax: float | None        # its transit time over all seven axes


def default_inverse_rates() -> np.ndarray:
    """Seconds per degree / inch at the Table 2-1 rates."""
    return np.array([1.0 / a.rate for a in C.AXIS_TABLE])


def final_mv(sp, ep, fhv, fsr, n) -> np.ndarray:
    """Equation (3) solved for MX MY MZ with SP, EP given (CFMV)."""
    hx, hy, hz, w, _ = fhv
    g = C.GEOMETRY
    s, e, wp, r = (math.radians(v) for v in (sp, ep, w, fsr))
    reach = g.L * math.sin(s) + g.M * math.sin(e) + n * math.sin(wp)
    drop = g.L * math.cos(s) + g.M * math.cos(e) + n * math.cos(wp)
    return np.array([sp, ep, w, fsr, hx - g.MX0 - reach * math.cos(r),
                     hy - g.MY0 - reach * math.sin(r), hz - g.MZ0 + drop])


def grid(imv, fhv, n: float | None = None, inverse_rates=None) -> GridResult:
    """The minimum-time configuration for hand variables ``fhv`` (HX HY HZ W R) from
    manipulator variables ``imv`` (7, degrees / inches)."""
    imv = np.asarray(imv, dtype=float)
    inv = default_inverse_rates() if inverse_rates is None else np.asarray(inverse_rates)
    nn = C.GEOMETRY.N if n is None else n
    fsr = fsrt(fhv[4], imv[3])
    times = np.full((N_SP, N_EP), FLAG)
    best, best_t = None, FLAG
    for i, sp in enumerate(GRID_SP):
        for j, ep in enumerate(GRID_EP):
            if not wp_allowed(CONSTRAINTS[i * N_EP + j], fhv[3]):
                continue
            mv = final_mv(sp, ep, fhv, fsr, nn)
            if not all(BOUNDS[2 * k] <= mv[4 + k] <= BOUNDS[2 * k + 1] for k in range(3)):
                continue
            t = float(np.max(np.abs(mv - imv)[[0, 1, 4, 5, 6]] * inv[[0, 1, 4, 5, 6]]))
            times[i, j] = t
            if t < best_t:
                best, best_t = i * N_EP + j, t
    if best is None:
        return GridResult(None, times, None, None)
    i, j = divmod(best, N_EP)
    fmv = final_mv(GRID_SP[i], GRID_EP[j], fhv, fsr, nn)
    return GridResult(best, times, fmv, float(np.max(np.abs(fmv - imv) * inv)))


def held_time(imv, fhv, n: float | None = None, inverse_rates=None) -> float | None:
    """The transit time with SP and EP held at their initial values (Figures 3-16,
    3-18 compare the optimum with it); None if that configuration is out of the
    working area."""
    imv = np.asarray(imv, dtype=float)
    inv = default_inverse_rates() if inverse_rates is None else np.asarray(inverse_rates)
    nn = C.GEOMETRY.N if n is None else n
    mv = final_mv(imv[0], imv[1], fhv, fsrt(fhv[4], imv[3]), nn)
    if not all(BOUNDS[2 * k] <= mv[4 + k] <= BOUNDS[2 * k + 1] for k in range(3)):
        return None
    return float(np.max(np.abs(mv - imv) * inv))


# ---- the DAP tables --------------------------------------------------------------

def dap_grid_words() -> dict[str, list[int]]:
    """Signed words of the tables tools/gen_tables.py writes to
    dap_src/tables/grid.dap."""
    g = C.GEOMETRY
    ang = [C.degrees_to_word(a, rounding="round") for a in GRID_EP]

    def lin(v):
        return C.inches_to_word(v, rounding="round")
    words = {
        "GANG": ang,
        "LSIN": [lin(g.L * math.sin(math.radians(a))) for a in GRID_SP],
        "LCOS": [lin(g.L * math.cos(math.radians(a))) for a in GRID_SP],
        "MSIN": [lin(g.M * math.sin(math.radians(a))) for a in GRID_EP],
        "MCOS": [lin(g.M * math.cos(math.radians(a))) for a in GRID_EP],
        "CTAB": [_signed(e) for e in CONSTRAINT_COLUMNS[0]],
        "CTED": [None if e is None else _signed(e) for e in CONSTRAINT_COLUMNS[1]],
        "GCTO": SP_OFFSET - CTAB_HALF_WIDTH,
        "GCTH": SP_OFFSET + CTAB_HALF_WIDTH,
        "SRLO": C.degrees_to_word(BOUNDS[6]),
        "SRHI": C.degrees_to_word(BOUNDS[7]),
    }
    for k, lab in enumerate(("XRCH", "YRCH", "ZRCH")):
        lo, hi = BOUNDS[2 * k], BOUNDS[2 * k + 1]
        assert lo == -hi, "the program's boundary test assumes travel symmetric about 0"
        words[lab] = C.inches_to_word(hi)
    return words


def _half_width() -> int:
    """The zero flag is exactly |EP - SP| more than this many grid steps (limbs
    closer than the least relative angle): GRID flags the entries outside without
    reading a table."""
    w = max(abs(j - i - SP_OFFSET) for k, e in enumerate(CONSTRAINTS) if e is not None
            for i, j in [divmod(k, N_EP)])
    assert all((e is None) == (abs(j - i - SP_OFFSET) > w)
               for k, e in enumerate(CONSTRAINTS) for i, j in [divmod(k, N_EP)]), \
        "the zero flags are not a band about EP = SP: GRID cannot skip them"
    return w


#: Index of the first SP grid angle in GANG (the EP grid, which contains SP's).
SP_OFFSET = GRID_EP.index(GRID_SP[0])
CTAB_HALF_WIDTH = _half_width()


def band_ends(i: int) -> tuple[int, int]:
    """The EP indexes of row i's band ends, |EP - SP| = the half width (either may
    lie outside 0 .. N_EP - 1, where the row is cut by EP's travel)."""
    return i + SP_OFFSET - CTAB_HALF_WIDTH, i + SP_OFFSET + CTAB_HALF_WIDTH


def _constraint_columns():
    """The table by EP alone: inside the band every row has the same entry for an
    EP (the relative angles and WP's travel decide it), and at the band's ends,
    where the elbow is folded to its limit and the platform narrows WP, every row
    has another one.  So the DAP program loads two columns of N_EP entries, CTAB
    inside and CTED at the ends (None where no row reads it), not N_SP x N_EP."""
    inner, ends = [None] * N_EP, [None] * N_EP
    for k, e in enumerate(CONSTRAINTS):
        i, j = divmod(k, N_EP)
        if e is not None:
            column = ends if j in band_ends(i) else inner
            assert column[j] in (None, e), \
                "the constraint table is not one entry per EP inside its band and " \
                "one at its ends: GRID cannot read it by columns"
            column[j] = e
    return inner, ends


def _signed(entry) -> int:
    w = pack_constraint(entry)
    return w - 0x10000 if w & 0x8000 else w


#: (CTAB, CTED): the entries inside the band and at its ends, per EP index
CONSTRAINT_COLUMNS = _constraint_columns()


# ---- obstacles (3.3.4.3) -----------------------------------------------------------

class Box(NamedTuple):
    """Effective bounds of one obstacle (the operator's enlarged by the margin):
    LX < x < HX, LY < y < HY, z < Z (the sides go down to the floor)."""
    lx: float
    hx: float
    ly: float
    hy: float
    z: float

    @classmethod
    def from_operator(cls, lx, hx, ly, hy, z, margin: float = C.OBSTACLE_MARGIN):
        return cls(lx - margin, hx + margin, ly - margin, hy + margin, z + margin)

    def contains(self, p) -> bool:
        return self.lx < p[0] < self.hx and self.ly < p[1] < self.hy and p[2] < self.z


def pivots(mv, n: float | None = None) -> np.ndarray:
    """(4, 3): shoulder, elbow and wrist pivots and the hand (TEST's points)."""
    q = np.asarray(mv, dtype=float)
    g = C.GEOMETRY
    shoulder = np.array([g.MX0 + q[4], g.MY0 + q[5], g.MZ0 + q[6]])
    return np.stack([shoulder, elbow_position(q), wrist_position(q),
                     forward(q, n=n)[:3]])


def collides(mv, boxes, n: float | None = None) -> bool:
    return any(b.contains(p) for p in pivots(mv, n) for b in boxes)


def path_length_bound(a, b, n: float | None = None) -> float:
    """An upper bound of how far any tested point moves between manipulator
    variables a and b (inches): the linear axes plus each angle times the
    radius it swings (SR: the whole reach)."""
    g = C.GEOMETRY
    nn = g.N if n is None else n
    d = np.abs(np.asarray(b, dtype=float) - np.asarray(a, dtype=float))
    rad = np.radians(d[:4])
    return float(d[4] + d[5] + d[6] + g.L * rad[0] + g.M * rad[1] + nn * rad[2]
                 + (g.L + g.M + nn) * rad[3])


def segment_collides(a, b, boxes, n: float | None = None, step: float = C.PATH_STEP):
    """The straight path (in manipulator variables) from a to b, cut into 2**m
    equal parts no longer than ``step`` (bound), every point tested, b included."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    parts = 1
    while parts * step < path_length_bound(a, b, n):
        parts *= 2
    return any(collides(a + (b - a) * k / parts, boxes, n) for k in range(1, parts + 1))


def normal_path(imv, fmv, inverse_rates=None) -> list[np.ndarray]:
    """Manipulator variables at the start and every time an axis arrives, when
    each axis runs at its own rate (normal output mode): the path is straight
    between them and bends where an axis stops."""
    imv, fmv = np.asarray(imv, dtype=float), np.asarray(fmv, dtype=float)
    inv = default_inverse_rates() if inverse_rates is None else np.asarray(inverse_rates)
    times = np.abs(fmv - imv) * inv
    pts = [imv]
    for t in sorted(set(times[times > 0])):
        frac = np.where(times > 0, np.minimum(1.0, t / np.where(times > 0, times, 1)), 1)
        pts.append(imv + (fmv - imv) * frac)
    return pts


def path_collides(imv, fmv, boxes, rate_mode=False, n=None, inverse_rates=None) -> bool:
    """DTCT (normal mode) or RDTC (rate-simulated mode)."""
    if not boxes:
        return False
    if rate_mode:
        return segment_collides(imv, fmv, boxes, n)
    pts = normal_path(imv, fmv, inverse_rates)
    return any(segment_collides(p, q, boxes, n) for p, q in zip(pts, pts[1:]))


def crossing(p, q, box: Box):
    """Parameters (t_in, t_out) where the straight XY line p -> q passes through
    the inside of the box's X and Y bounds, or None (touching is not crossing)."""
    t0, t1 = 0.0, 1.0
    for lo, hi, a, d in ((box.lx, box.hx, p[0], q[0] - p[0]),
                         (box.ly, box.hy, p[1], q[1] - p[1])):
        if d == 0:
            if not lo < a < hi:
                return None
            continue
        ta, tb = (lo - a) / d, (hi - a) / d
        t0, t1 = max(t0, min(ta, tb)), min(t1, max(ta, tb))
    return (t0, t1) if t0 < t1 else None


def isct(ihv, fhv, boxes) -> list[int]:
    """Indexes of the obstacles the straight hand line crosses (ISCT)."""
    return [k for k, b in enumerate(boxes) if crossing(ihv, fhv, b) is not None]


# ---- obstacle evasion (3.3.4.3.3) -----------------------------------------------

#: How far outside the effective bounds SUBG's goals are: over the top, and the
#: corners of the X, Y bounds (choice: the report's "top of obstacle plus one inch").
EVASION_CLEARANCE = 1.0
EVASION_PATHS = ("over", "counter-clockwise", "clockwise")


def _corners(box: Box) -> list[tuple[float, float]]:
    """The corners of the X, Y bounds, EVASION_CLEARANCE outside, counter-clockwise
    from (LX, LY)."""
    c = EVASION_CLEARANCE
    return [(box.lx - c, box.ly - c), (box.hx + c, box.ly - c),
            (box.hx + c, box.hy + c), (box.lx - c, box.hy + c)]


def evasion_goals(ihv, fhv, box: Box, path: str):
    """SUBG's hand goals for one path (the last one is fhv), or None: 'over' passes
    where the hand line enters and leaves the box at its top + 1 in, W and R a third
    and two thirds of the way; 'counter-clockwise' / 'clockwise' go from the first
    corner the hand reaches straight (whose next one in that direction it does not)
    corner after corner until the line to fhv is clear, the M-th of N legs with HZ,
    W and R M/N of the way.  R turns the shorter way."""
    ihv, fhv = np.asarray(ihv, dtype=float), np.asarray(fhv, dtype=float)
    fr = ihv[4] + (fhv[4] - ihv[4] + 180.0) % 360.0 - 180.0
    end = np.array([fhv[0], fhv[1], fhv[2], fhv[3], fr])

    def between(m, n):
        return ihv + (end - ihv) * (m / n)
    if path == "over":
        t = crossing(ihv, fhv, box)
        goals = []
        for m, tt in ((1, t[0]), (2, t[1])):
            g = between(m, 3)
            g[:2] = ihv[:2] + (fhv[:2] - ihv[:2]) * tt
            g[2] = box.z + EVASION_CLEARANCE
            goals.append(g)
        return goals + [np.asarray(fhv, dtype=float)]
    d = 1 if path == "counter-clockwise" else -1
    cs = _corners(box)

    def sees(p, k):
        return crossing(p, cs[k % 4], box) is None
    first = next((k for k in range(4) if sees(ihv, k) and not sees(ihv, k + d)), None)
    if first is None:
        return None
    ks = [first]
    while not sees(fhv, ks[-1]):
        if len(ks) == 3:
            return None
        ks.append(ks[-1] + d)
    n = len(ks) + 1
    goals = []
    for m, k in enumerate(ks, 1):
        g = between(m, n)
        g[:2] = cs[k % 4]
        goals.append(g)
    return goals + [np.asarray(fhv, dtype=float)]


class Evasion(NamedTuple):
    path: str                     # one of EVASION_PATHS
    legs: list                    # (goal hand variables, GridResult) of each leg
    time: float                   # the sum of the legs' TMAX


def subg(imv, ihv, fhv, boxes, k: int, rate_mode=False, n=None, inverse_rates=None):
    """The quickest evasion path around obstacle ``boxes[k]`` (every leg reachable
    by GRID and clear of every obstacle), or None; the first of EVASION_PATHS wins
    a tie."""
    best = None
    for path in EVASION_PATHS:
        goals = evasion_goals(ihv, fhv, boxes[k], path)
        if goals is None:
            continue
        mv, legs, total = np.asarray(imv, dtype=float), [], 0.0
        for g in goals:
            r = grid(mv, g, n, inverse_rates)
            if r.index is None or path_collides(mv, r.fmv, boxes, rate_mode, n,
                                                inverse_rates):
                break
            legs.append((g, r))
            total += r.tmax
            mv = r.fmv
        else:
            if best is None or total < best.time:
                best = Evasion(path, legs, total)
    return best
