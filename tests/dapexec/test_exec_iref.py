"""N (IREF) and RELHND against the float reference of equations 9-14
(manipulator_model/transform.py).  Tolerances: [A] typed to 3 decimals within 0.002
(the points are typed to 0.01 in, [A] = differences / 8); RELHND positions within
0.02 in and angles within 0.1 degree of the reference for the same [A] and [T]."""
import numpy as np
import pytest

from manipulator_model import transform as TR
from tools import tasktape as tt

#: the object: origin and the three points of equation (11), then moved
OBJECT = np.array([[10.0, 5.0, -40.0], [18.0, 5.0, -40.0], [10.0, 13.0, -40.0],
                   [10.0, 5.0, -32.0]])
TURN, SHIFT = 30.0, (4.0, -6.0, 2.5)


def enter_points(exe, pts):
    lines = [f"N R {x:.2f} {y:.2f} {z:.2f} {i}" for i, (x, y, z) in enumerate(pts)]
    return exe.script(lines + ["N T"])


def poke_points(exe, pts):
    """The points as N R would store them (faster than typing), then N T."""
    for i, v in enumerate(np.asarray(pts, dtype=float).ravel()):
        exe.m.memory[exe.labels["REFP"] + i] = tt.to_word(f"{v:.2f}", "in")
    for i in range(4):
        exe.m.memory[exe.labels["RFL"] + i] = 1
    return exe.script(["N T"])


def typed_points(pts):
    return np.round(np.asarray(pts), 2)


def call(exe, entry):
    """JST to a routine of the loaded program from a stub at '17000; returns A."""
    m, stub = exe.m, 0o17000
    # JST* (indirect, this sector) through the word at stub+2, then HLT
    m.memory[stub] = 0o100000 | 0o020000 | 0o001000 | ((stub + 2) & 0o777)
    m.memory[stub + 1] = 0                                           # HLT
    m.memory[stub + 2] = exe.labels[entry]
    m.cpu.p = stub
    reason = m.cpu.run(m.cpu.cycles + m.clock.us(5e6))
    assert reason == "HLT", reason
    return m.cpu.a


def words(exe, label, n):
    return [tt.signed(exe.m.memory[exe.labels[label] + i]) for i in range(n)]


def test_N_T_needs_all_four_points(exe):
    assert exe.script(["N T"]) == "N T\nMISSING POINT\n> "
    out = exe.script(["N R 1 2 3 0", "N R 9 2 3 1", "N T"])
    assert out.endswith("N T\nMISSING POINT\n> ")


def test_N_P_prints_the_identity_at_load(exe):
    assert exe.script(["N P"]) == ("N P\n1.000  0.000  0.000  0.00\n0.000  1.000  0.000  "
                                   "0.00\n0.000  0.000  1.000  0.00\n> ")


@pytest.mark.slow
def test_N_T_and_N_P_for_a_turned_and_shifted_object(exe):
    moved = TR.placed(OBJECT, TURN, SHIFT)
    out = enter_points(exe, moved)
    assert "/" not in out and out.endswith("N T\n> ")
    a, t = TR.transformation(*typed_points(moved))
    text = exe.script(["N P"]).splitlines()[1:4]
    got = np.array([[float(v) for v in ln.split()] for ln in text])
    assert np.abs(got[:, :3] - a).max() <= 0.002
    assert np.abs(got[:, 3] - t).max() <= 0.005
    am = np.array(words(exe, "AM", 9), dtype=float).reshape(3, 3).T / 2 ** 14
    assert np.abs(am - a).max() <= 1 / 1024 + 1e-9    # differences in 1/128 in, / 8


@pytest.mark.parametrize("pts", [
    [(0, 0, 0), (8, 0, 0), (16, 0, 0), (0, 0, 8)],        # P2 on the X axis: singular
    [(0, 0, 0), (8, 0, 0), (0, 8, 0), (0, 0, 20)],        # 20 in from P0
])
def test_N_T_refuses_a_singular_or_impossible_set(exe, pts):
    assert poke_points(exe, pts) == "N T\nSINGULAR\n> "
    exe.m.memory[exe.labels["RBUF"]] = 0
    assert call(exe, "RELH") == 1                       # RELHND will not use it
    assert exe.printed.endswith("\r\nN T NEEDED")


def test_N_S_takes_the_hand_position(exe):
    exe.script(["M A X 6 S 30 T", "N S 2"])
    assert words(exe, "REFP", 12)[6:9] == words(exe, "IHV", 3)   # CIHV's HX HY HZ
    assert words(exe, "IHV", 1)[0] > 6 * 128
    assert exe.script(["N S 4", "1"]).startswith("N S 4/")


def test_RELHND_against_equations_10_to_14(exe):
    moved = TR.placed(OBJECT, TURN, SHIFT)
    assert poke_points(exe, moved) == "N T\n> "
    a, t = TR.transformation(*typed_points(moved))
    rng = np.random.default_rng(7)
    origin = (0.5, -1.25, 2.0)
    o = exe.labels["ORGN"]
    for i, v in enumerate(origin):
        exe.m.memory[o + i] = tt.to_word(f"{v}", "in")
    for _ in range(12):
        rel = [*rng.uniform(-12, 12, 3).round(2), round(rng.uniform(0, 170), 1),
               round(rng.uniform(-179, 179), 1)]
        units = ("in", "in", "in", "deg", "deg")
        for i, (v, u) in enumerate(zip(rel, units)):
            exe.m.memory[exe.labels["RBUF"] + i] = tt.to_word(f"{v}", u)
        exact = [float(tt.signed(tt.to_word(f"{v}", u)) * tt.UNITS[u])
                 for v, u in zip(rel, units)]
        assert call(exe, "RELH") == 0
        fhv = words(exe, "FHV", 5)
        got = np.array([*(np.array(fhv[:3]) / 128), *(np.array(fhv[3:]) * 360 / 8192)])
        ref = TR.relative_to_hand(exact, origin, a, t)
        assert np.abs(got[:3] - ref[:3]).max() < 0.02, (rel, got, ref)
        assert 0 <= got[3] < 180                                     # equation 9
        assert abs(got[3] - ref[3]) < 0.1
        if 1 < ref[3] < 179:
            assert abs((got[4] - ref[4] + 180) % 360 - 180) < 0.1


def test_a_point_entered_after_N_T_invalidates_it(exe):
    exe.script(["N R 0 0 0 0"])
    assert call(exe, "RELH") == 1
