"""OMANIP (17 ms between axis outputs, the breaker holds), OMANIP + ETST moves
against the Table 2-1 times, ETST's request for assistance, RATE (rate-simulated
mode) and OUTMAN, all with the GPI rule monitor silent."""
import numpy as np
import pytest

from armsession import ArmSession
from manipulator_model import constants as C
from manipulator_model import kinematics as K

SPACING = C.BREAKER.spacing          # 17 ms


def fmv_words(units):
    return [C.degrees_to_word(units[a.name]) if a.kind == "angle"
            else C.inches_to_word(units[a.name]) for a in C.AXIS_TABLE]


def units_of(words):
    return np.array([C.from_word(w, a.fmt) * (360.0 if a.kind == "angle" else 1.0)
                     for w, a in zip(words, C.AXIS_TABLE)])


POSE = {"SP": 30, "EP": -40, "WP": 20, "SR": 60, "X": 10, "Y": -8, "Z": 5}


def random_units(rng, frac=0.3):
    """A move of up to ``frac`` of each axis's half travel from the rest pose."""
    out = {}
    for a in C.AXIS_TABLE:
        mid = (a.travel_lo + a.travel_hi) / 2 if a.name != "SR" else 0.0
        half = (a.travel_hi - a.travel_lo) / 2
        out[a.name] = mid + rng.uniform(-frac, frac) * half
    return out


def output_times(s, since=0.0):
    """(time, axis, value) of every buffer change the plant was handed after
    ``since`` (the GPI's initial buffers excluded)."""
    return [(t, a, v) for t, a, v in s.plant.buffer_log if t is not None and t > since]


def test_omanip_spaces_the_axes_17_ms_and_the_breaker_holds():
    s = ArmSession()
    s.call("IMVR")
    s.put("FMV", fmv_words(POSE))
    s.call("FBUF")
    t0 = s.seconds
    r = s.call("OMANIP", limit_s=1)
    outs = output_times(s, t0)
    assert [a for _, a, _ in outs] == list(range(7))           # SP EP WP SR X Y Z
    assert [v for _, _, v in outs] == s.get("OBUF", 7)
    gaps = np.diff([t for t, _, _ in outs])
    assert np.all(gaps >= SPACING) and np.all(gaps <= SPACING + 0.0005), gaps
    # 20 cps clock (<= 50 ms) + 7 x 17 ms
    assert 7 * SPACING <= s.seconds - t0 <= 0.050 + 7 * SPACING + 0.002
    assert r.cycles * 1.72e-6 == pytest.approx(s.seconds - t0, abs=1e-5)
    st = s.plant.state()
    assert not st["breaker_tripped"] and s.plant.peak_current < 12.0
    assert s.gpi.logic.computer_control and s.gpi.mux.axis == 0
    assert s.gpi.reports == []


def test_omanip_in_computer_control_already_starts_at_once():
    s = ArmSession()
    s.call("IMVR")
    s.put("FMV", fmv_words(POSE))
    s.call("FBUF")
    s.call("OMANIP", limit_s=1)
    s.call("ETST", limit_s=30)
    s.put("FMV", fmv_words({**POSE, "SR": 70}))
    s.call("FBUF")
    t0 = s.seconds
    s.call("OMANIP", limit_s=1)
    outs = output_times(s, t0)
    assert [a for _, a, _ in outs] == [3]                       # only SR changed
    assert s.seconds - t0 == pytest.approx(7 * SPACING, abs=0.001)
    assert s.gpi.reports == []


def test_omanip_from_manual_with_errors_lets_the_tracking_ad_catch_up():
    """Buffers off the pots in Manual mode (e.g. after SAD was left set and the
    operator moved the arm): OMANIP first lets the tracking A/D null the errors,
    so that no motor starts when Computer Control comes."""
    pots = list(C.REST_COUNTS)
    bufs = [p + d for p, d in zip(pots, (20, -30, 0, 10, 0, 5, -5))]
    s = ArmSession(initial_counts=pots, initial_buffers=bufs)
    s.idle(0.1)
    s.put("OBUF", pots)
    s.call("OMANIP", limit_s=3)
    assert not s.plant.state()["breaker_tripped"]
    assert np.all(np.abs(np.array(s.plant.pot_counts()) - pots) < 0.5)
    assert s.gpi.reports == []


@pytest.mark.parametrize("seed", range(4))
def test_omanip_etst_move_arrives_within_the_table_2_1_time(seed):
    rng = np.random.default_rng(100 + seed)
    start = random_units(rng)
    s = ArmSession(initial_counts=list(K.units_to_counts(
        np.array([start[a.name] for a in C.AXIS_TABLE]))))
    s.call("IMVR")
    target = random_units(rng)
    s.put("FMV", fmv_words(target))
    t0 = s.seconds
    s.call("OUTMAN", limit_s=2)
    tmax = s.get("TMAX")[0] / 128
    r = s.call("ETST", limit_s=200)
    took = s.seconds - t0
    imv = units_of(s.get_signed("IMV", 7))
    table = K.travel_times(imv, units_of(fmv_words(target))).max()
    assert r.a == 0 and r.printed == ""
    assert tmax == pytest.approx(table, abs=1 / 128)
    # Table 2-1 time of the longest move, plus the OMANIP spacing before the last
    # axis starts (at most 6 x 17 ms) and up to 0.3 s of final approach
    assert table <= took <= table + 0.050 + 6 * SPACING + 0.3, (took, table)
    obuf = s.get("OBUF", 7)
    assert np.all(np.abs(np.array(s.plant.pot_counts()) - obuf) < 0.6)
    st = s.plant.state()
    assert not st["breaker_tripped"] and s.plant.peak_current < 12.0
    assert s.gpi.reports == []


def test_etst_requests_assistance_when_the_transit_time_is_exceeded():
    s = ArmSession()
    s.call("IMVR")
    s.put("FMV", fmv_words(POSE))           # X needs 6.25 s
    s.call("FBUF")
    s.call("OMANIP", limit_s=1)
    s.put("TMAX", [0])                      # pretend the move should be instant
    t0 = s.seconds
    r = s.call("ETST", limit_s=30)
    assert r.a == 1
    assert r.printed == "ASSIST\r\n"         # called at the start of a line
    took = s.seconds - t0
    assert 6.0 < took < 7.5                  # typed after 2 s, went on waiting
    assert np.all(np.abs(np.array(s.plant.pot_counts()) - s.get("OBUF", 7)) < 0.6)
    assert s.gpi.reports == []


def test_etst_gives_up_when_sense_switch_4_is_set():
    """Sense switch 4 (the simulated interrupt) ends ETST's wait at once with
    A = -1, the arm still moving, for the Exec to abandon the command."""
    s = ArmSession()
    s.call("IMVR")
    s.put("FMV", fmv_words(POSE))           # X needs 6.25 s
    s.call("SETMAX")
    s.call("FBUF")
    s.call("OMANIP", limit_s=1)
    s.machine.cpu.set_sense(4, True)
    t0 = s.seconds
    r = s.call("ETST", limit_s=30)
    assert r.signed_a == -1 and r.printed == ""
    assert s.seconds - t0 < 0.01
    s.machine.cpu.set_sense(4, False)


def test_etst_returns_at_once_when_nothing_moves():
    s = ArmSession()
    s.call("IMVR")
    s.put("OBUF", list(C.REST_COUNTS))
    s.call("OMANIP", limit_s=1)
    t0 = s.seconds
    r = s.call("ETST")
    assert r.a == 0
    assert s.seconds - t0 == pytest.approx(2 / 128, abs=0.001)   # two tests


@pytest.mark.parametrize("seed", range(3))
def test_rate_simulated_move(seed):
    rng = np.random.default_rng(200 + seed)
    target = random_units(rng, 0.15)
    s = ArmSession()
    s.call("IMVR")
    s.put("FMV", fmv_words(target))
    s.put("RSFL", [1])
    t0 = s.seconds
    s.call("OUTMAN", limit_s=60)
    t1 = s.seconds
    tmax = s.get("TMAX")[0] / 128
    steps = max(1, s.get("TMAX")[0] // 4)
    # K equal steps of 1/32 s plus the arithmetic (about 1 ms a step)
    assert steps / 32 <= t1 - t0 <= steps * (1 / 32 + 0.0015) + 0.06
    r = s.call("ETST", limit_s=60)
    assert r.a == 0
    assert s.seconds - t1 < 0.5                      # the arm kept up with the steps
    fb = ArmSession()
    fb.put("FMV", fmv_words(target))
    fb.call("FBUF")
    assert s.get("OBUF", 7) == fb.get("OBUF", 7)     # ends on FBUF(FMV)
    # the path: every axis moves in equal increments, all in step
    outs = output_times(s, t0)
    for ax in range(7):
        seq = [v for _, a, v in outs if a == ax]
        if seq:
            assert np.all(np.abs(np.diff(seq)) <= 2)        # fine increments
    st = s.plant.state()
    assert not st["breaker_tripped"] and s.plant.peak_current < 12.0
    assert np.all(np.abs(np.array(s.plant.pot_counts()) - s.get("OBUF", 7)) < 0.6)
    assert s.gpi.reports == []
    assert tmax > 0


def test_rate_keeps_the_axes_in_step():
    """Half way through the steps every axis is half way (within a count)."""
    s = ArmSession()
    s.call("IMVR")
    target = {**POSE, "X": 3}
    s.put("FMV", fmv_words(target))
    s.call("SETMAX")
    k = max(1, s.get("TMAX")[0] // 4)
    t0 = s.seconds
    s.call("RATE", limit_s=30)
    outs = output_times(s, t0)
    start = np.array(C.REST_COUNTS, dtype=float)
    final = np.array(s.get("OBUF", 7), dtype=float)
    # buffer values the plant held after step k/2
    mid = t0 + (k // 2) * (1 / 32 + 0.001) + 0.06
    held = start.copy()
    for t, a, v in outs:
        if t <= mid:
            held[a] = v
    frac = (held - start) / np.where(final != start, final - start, 1)
    moving = final != start
    assert np.ptp(frac[moving]) < 0.15, frac
    assert s.gpi.reports == []


def test_the_spacing_is_what_holds_the_breaker():
    """The same move with OMANIP's 17 ms (OMSP in the installation table) patched
    to 1 ms trips the 15 A breaker (docs/hardware.md: seven axes started 1 ms
    apart, about 20 A)."""
    s = ArmSession()
    assert s.get("OMSP", 1) == [-17 & 0xFFFF]
    s.put("OMSP", [-1 & 0xFFFF])
    s.call("IMVR")
    s.put("FMV", fmv_words(POSE))
    s.call("FBUF")
    s.call("OMANIP", limit_s=1)
    s.idle(0.1)
    assert s.plant.state()["breaker_tripped"]
