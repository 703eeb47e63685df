"""IMVR (read the seven buffers, A.1), FBUF (A.2), CIHV (forward kinematics) and
SETMAX against manipulator_model over many random poses."""
import numpy as np
import pytest

from armsession import ArmSession
from manipulator_model import constants as C
from manipulator_model import kinematics as K

TRAVEL_LO = np.array([a.lo_counts for a in C.AXIS_TABLE])
TRAVEL_HI = np.array([a.hi_counts for a in C.AXIS_TABLE])


def random_pots(rng):
    return list(rng.uniform(TRAVEL_LO, TRAVEL_HI))


def imv_units(words):
    """IMV words -> engineering units (degrees, inches)."""
    return np.array([C.from_word(w, a.fmt) * (360.0 if a.kind == "angle" else 1.0)
                     for w, a in zip(words, C.AXIS_TABLE)])


def random_fmv(rng):
    out = []
    for a in C.AXIS_TABLE:
        v = rng.uniform(a.travel_lo, a.travel_hi)
        out.append(C.degrees_to_word(v) if a.kind == "angle" else C.inches_to_word(v))
    return out


@pytest.mark.parametrize("seed", range(20))
def test_imvr_reads_the_buffers_and_scales_them(seed):
    rng = np.random.default_rng(seed)
    pots = random_pots(rng)
    s = ArmSession(initial_counts=pots)
    r = s.call("IMVR")
    ibuf = s.get("IBUF", 7)
    assert ibuf == list(s.gpi.logic.buffers) == [int(b) for b in s.plant.buffers]
    assert ibuf == [int(round(p)) for p in pots]
    assert s.get_signed("IMV", 7) == [K.mpb_to_imv(b, i) for i, b in enumerate(ibuf)]
    # Manual mode, input mode, the tracking A/D on; the arm has not moved
    assert not s.gpi.logic.computer_control and not s.gpi.output_mode
    assert not s.gpi.logic.sad
    assert s.gpi.mux.axis == 0 and not s.gpi.mux.start
    assert s.plant.pot_counts() == pytest.approx(pots, abs=1e-12)
    assert s.gpi.reports == []
    assert r.cycles < 600


def test_imvr_waits_for_the_tracking_ad_when_the_buffers_are_off():
    """Buffers at zero (power-on, 2.7.2): IMVR lets the tracking A/D count them to
    the pots (up to ~20 s) and then reads the right values."""
    pots = [600.3, 300.2, 512.0, 260.0, 700.4, 100.2, 200.1]
    s = ArmSession(initial_counts=pots, initial_buffers=None)
    s.idle(0.1)                        # the filters see the errors (power-on)
    s.call("IMVR", limit_s=25)
    ibuf = s.get("IBUF", 7)
    assert np.all(np.abs(np.array(ibuf) - pots) <= 1.0), (ibuf, pots)
    assert 700 / 50 <= s.seconds <= 700 / 50 + 0.3          # X: 700 counts at 50/s
    assert s.gpi.reports == []


def test_fbuf_is_a2_exactly_and_within_half_a_count_of_the_real_value():
    rng = np.random.default_rng(7)
    s = ArmSession()
    worst = 0.0
    for _ in range(300):
        fmv = random_fmv(rng)
        s.put("FMV", fmv)
        r = s.call("FBUF")
        obuf = s.get("OBUF", 7)
        ref = [K.fmv_to_mpb(w, i) for i, w in enumerate(fmv)]
        units = imv_units(fmv)
        real = K.units_to_counts(units)
        inside = [a.lo_limit <= q <= a.hi_limit for a, q in zip(C.AXIS_TABLE, ref)]
        expect = [q if ok else (a.lo_limit if q < a.lo_limit else a.hi_limit)
                  for a, q, ok in zip(C.AXIS_TABLE, ref, inside)]
        assert obuf == expect
        assert r.a == inside.count(False)
        for ok, o, x in zip(inside, obuf, real):
            if ok:
                worst = max(worst, abs(o - x))
        assert 330 <= r.cycles <= 520
    assert worst <= 0.5 + 1e-9          # rounded to the nearest count
    assert s.gpi.reports == []


def test_fbuf_clips_to_the_travel():
    s = ArmSession()
    fmv = [C.degrees_to_word(-170), C.degrees_to_word(184), C.degrees_to_word(0),
           C.degrees_to_word(-200), C.inches_to_word(100), C.inches_to_word(-80),
           C.inches_to_word(23.5)]
    s.put("FMV", fmv)
    r = s.call("FBUF")
    obuf = s.get("OBUF", 7)
    lo = [a.lo_limit for a in C.AXIS_TABLE]
    hi = [a.hi_limit for a in C.AXIS_TABLE]
    assert obuf[0] == lo[0] and obuf[3] == lo[3] and obuf[4] == hi[4] and obuf[5] == lo[5]
    assert obuf[2] == 512
    assert obuf[1] == K.fmv_to_mpb(fmv[1], 1) and obuf[6] == K.fmv_to_mpb(fmv[6], 6)
    assert r.a == 4


@pytest.mark.parametrize("held", [0.0, 5.5])
def test_cihv_matches_the_kinematics_within_0_015_inch(held):
    rng = np.random.default_rng(11 + int(held))
    worst = 0.0
    for _ in range(60):
        pots = random_pots(rng)
        s = ArmSession(initial_counts=pots)
        if held:
            s.put("HLEN", [C.inches_to_word(held)])
        r = s.call("CIHV")
        imv = s.get_signed("IMV", 7)
        ihv = s.get_signed("IHV", 5)
        ref = K.forward(imv_units(imv), n=C.GEOMETRY.N + held)
        err = np.abs(np.array(ihv[:3]) / 128 - ref[:3])
        worst = max(worst, err.max())
        assert ihv[3] == imv[2] and ihv[4] == imv[3]         # W = WP, R = SR
        # and against the arm itself (buffers are the pots to the nearest count)
        real = K.forward_counts(pots, n=C.GEOMETRY.N + held)
        assert np.abs(np.array(ihv[:3]) / 128 - real[:3]).max() < 1.0
        assert r.cycles < 2000
        assert s.gpi.reports == []
    assert worst <= 0.015, worst       # measured 0.0096 over 500 poses


def test_cihv_at_rest():
    s = ArmSession()
    s.call("CIHV")
    assert s.get_signed("IHV", 5) == [0, 0, C.inches_to_word(-57.0), 0, 0]


def test_setmax_is_the_largest_table_2_1_transit_time():
    rng = np.random.default_rng(3)
    s = ArmSession()
    for _ in range(100):
        imv, fmv = random_fmv(rng), random_fmv(rng)
        s.put("IMV", imv)
        s.put("FMV", fmv)
        r = s.call("SETMAX")
        exact = K.travel_times(imv_units(imv), imv_units(fmv)).max()
        t = r.signed_a / 128
        assert s.get_signed("TMAX")[0] == r.signed_a
        # the pivots' inverse rate is exact (40 s/rev); only truncation to 1/128 s
        assert exact - 1 / 128 - 1e-9 <= t <= exact + 1e-9, (t, exact)
        assert r.cycles < 400


def test_flim_limits_targets_beyond_the_travel_and_says_so():
    """FLIM sets each FMV axis FBUF would clip to the A.1 value of its limit count
    (so FBUF then clips nothing and gives that count) and types a line per axis;
    targets inside the travel are left alone, silently."""
    s = ArmSession()
    inside = random_fmv(np.random.default_rng(5))
    s.put("FMV", inside)
    r = s.call("FLIM")
    assert r.a == 0 and r.printed == "" and s.get("FMV", 7) == [w & 0xFFFF for w in inside]
    far = list(inside)
    far[0] = C.degrees_to_word(120.0)                  # SP beyond its travel
    far[6] = C.inches_to_word(-30.0)                   # Z below
    s.put("FMV", far)
    r = s.call("FLIM", limit_s=10)
    assert r.a == 2
    assert r.printed == "LIMIT SP 109.86\r\nLIMIT Z -23.96\r\n"
    got = s.get_signed("FMV", 7)
    sp, z = C.AXIS_TABLE[0], C.AXIS_TABLE[6]
    assert got[0] == K.mpb_to_imv(sp.hi_limit, 0) and got[6] == K.mpb_to_imv(z.lo_limit, 6)
    assert got[1:6] == [((w + 0x8000) & 0xFFFF) - 0x8000 for w in far[1:6]]
    assert s.call("FBUF").a == 0                        # nothing left to clip
    assert s.get("OBUF", 7)[0] == sp.hi_limit and s.get("OBUF", 7)[6] == z.lo_limit
