"""SAD, the software A/D of 2.7.2 / 3.5: ten trials, 50 ms after each output,
about 0.5 s, within one count of the potentiometers, keeping the rules of 2.8
with the rule monitor fully on: each trial goes out in Computer Control (OCP 01,
OCP 02, SKS 02, OCP 04, seven OTA) and Manual mode comes back at once (OCP 00),
so the motors get the old error's drive for a fraction of a millisecond: a few
amperes, the breaker holds, the arm moves less than 0.001 count."""
import numpy as np
import pytest

from armsession import ArmSession
from manipulator_model import constants as C
from manipulator_model import kinematics as K

LO = np.array([a.lo_counts for a in C.AXIS_TABLE])
HI = np.array([a.hi_counts for a in C.AXIS_TABLE])
MOVED = 0.001          # counts: what the Computer Control windows may move an axis
PEAK = 8.0             # amperes: seven motors at full drive for a whole window draw 7.6


def run_sad(pots, **kw):
    s = ArmSession(initial_counts=pots, **kw)
    log = s.ocp_log()
    cc = []                                  # (on, off) machine times of Computer Control
    inner = s.gpi.plant.set_computer_control

    def watch(on, t):
        cc.append((on, t))
        return inner(on, t)
    s.gpi.plant.set_computer_control = watch
    t0 = s.seconds
    r = s.call("SAD", limit_s=2)
    return s, r, log, s.seconds - t0, cc


def check(s, pots):
    """Within one count, no rule broken, breaker closed, the arm where it was."""
    ibuf = np.array(s.get("IBUF", 7))
    assert np.all(np.abs(ibuf - pots) <= 1.0), (ibuf, pots)
    assert s.gpi.reports == []
    assert not s.plant.breaker_tripped and s.plant.peak_current < PEAK
    assert s.plant.pot_counts() == pytest.approx(pots, abs=MOVED)
    return np.abs(ibuf - pots).max()


@pytest.mark.parametrize("seed", range(8))
def test_sad_converges_in_ten_trials_in_half_a_second(seed):
    rng = np.random.default_rng(seed)
    pots = list(rng.uniform(LO, HI))
    s, r, log, took, cc = run_sad(pots)
    check(s, pots)
    ibuf = s.get("IBUF", 7)
    assert s.get_signed("IMV", 7) == [K.mpb_to_imv(b, i) for i, b in enumerate(ibuf)]
    fns = [f for f, _ in log]
    assert fns.count(6) == 10 and fns.count(4) == 10          # ten trials, ten words
    assert 0.50 <= took <= 0.51, took
    assert not s.gpi.logic.computer_control and not s.gpi.logic.sad
    # ten Computer Control windows, each well under a millisecond
    assert [on for on, _ in cc] == [True, False] * 10
    windows = [off - on for (_, on), (_, off) in zip(cc[::2], cc[1::2])]
    assert all(0 < w < 0.00025 for w in windows), windows   # 0.203 ms


def test_every_ocp04_comes_in_computer_control():
    """Rule 3 by construction: at each OCP 04 the logic is in Computer Control
    and the GPI in OUTPUT mode (the monitor, fully on, agrees: no report)."""
    s = ArmSession(initial_counts=list(C.REST_COUNTS))
    states = []
    inner = s.gpi.ocp

    def ocp(fn, dev):
        if fn == 4:
            states.append((s.gpi.output_mode, s.gpi.logic.computer_control))
        return inner(fn, dev)
    s.gpi.ocp = ocp
    s.call("SAD", limit_s=2)
    assert states == [(True, True)] * 10
    assert s.gpi.rules.enabled and s.gpi.reports == []


def test_sad_result_is_what_a_later_omanip_holds_still():
    """After SAD the buffers agree with the arm: Computer Control comes at once
    and outputting IBUF moves nothing."""
    pots = [700.2, 300.7, 512.4, 100.1, 900.9, 20.3, 1000.6]
    s, r, log, took, cc = run_sad(pots, initial_buffers=[0] * 7)   # buffers useless
    check(s, pots)
    s.put("OBUF", s.get("IBUF", 7))
    t0 = s.seconds
    s.call("OMANIP", limit_s=1)
    assert s.seconds - t0 < 0.050 + 7 * 0.017 + 0.002
    assert np.all(np.abs(np.array(s.plant.pot_counts()) - pots) < 1.0)
    assert s.gpi.reports == []


def test_sad_at_the_ends_of_the_travel():
    """Trials far from the pots on every axis (the worst drive in the windows)."""
    for pots in (list(LO + 0.3), list(HI - 0.3), [lo if k % 2 else hi for k, (lo, hi)
                                                  in enumerate(zip(LO + 0.2, HI - 0.2))]):
        s, *_ = run_sad(pots, initial_buffers=[1023 - round(p) for p in pots])
        check(s, pots)


def test_sad_at_random_phases_of_the_20_cps_clock():
    """SAD started at random machine times (the clocks' phases), at 40 random
    positions: always within 0.7 count, no rule report, the breaker holds, the
    arm stays within 0.001 count."""
    rng = np.random.default_rng(1234)
    worst = 0.0
    for _ in range(40):
        pots = list(rng.uniform(LO, HI))
        s = ArmSession(initial_counts=pots)
        s.idle(rng.uniform(0.001, 0.05))
        s.call("SAD", limit_s=2)
        worst = max(worst, check(s, pots))
    assert worst < 0.7
