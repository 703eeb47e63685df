"""Obstacle avoidance (dap_src/manip/obst.dap): TEST, RDTC, DTCT, ISCT, FLAGGT and
HOPOUT with obstacles, against the float model manipulator_model/handopt.py and
the plant (report 3.3.4.3, Figure 3-22)."""
import numpy as np
import pytest

from armsession import ArmSession
from manipulator_model import constants as C
from manipulator_model import handopt as H
from manipulator_model import kinematics as K
from test_manip_grid import hv_units, mv_units, mv_words, random_config, run_grid

START = [30.0, 60.0, 90.0, 0.0, 20.0, 0.0, 0.0]     # as test_manip_hopout
#: Figure 3-22 (choice of numbers; the figure is lost): a table under the path of the
#: hand when it goes 40 in to -X from START (operator's bounds LX HX LY HY Z).
TABLE = (30.0, 50.0, -15.0, 15.0, -48.0)


def quantised(box):
    return H.Box(*[C.word_to_inches(C.inches_to_word(v, "round")) for v in box])


def put_obstacles(s, boxes):
    words = []
    for k in range(C.MAX_OBSTACLES):
        if k < len(boxes):
            words += [0o141301 + k] + [C.inches_to_word(v, "round") for v in boxes[k]]
        else:
            words += [0] * 6
    s.put("OBST", words)


@pytest.fixture(scope="module")
def session():
    return ArmSession()


def test_test_checks_the_three_pivots_and_the_hand(session):
    s = session
    mv = [30, 60, 90, 0, 20, 0, 0]
    pts = H.pivots(mv)
    s.put("FMV", mv_words(mv))
    for k, p in enumerate(pts):
        box = quantised(H.Box(p[0] - 2, p[0] + 2, p[1] - 2, p[1] + 2, p[2] + 2))
        put_obstacles(s, [box])
        assert s.call("TEST", a=s.addr("FMV")).a == 1, k
        put_obstacles(s, [quantised(box._replace(z=p[2] - 0.5))])   # just below it
        assert s.call("TEST", a=s.addr("FMV")).a == 0, k
    put_obstacles(s, [])
    r = s.call("TEST", a=s.addr("FMV"))
    assert r.a == 0 and r.cycles < 1800        # CADS (eight sines and cosines)


@pytest.mark.slow
def test_rdtc_and_dtct_agree_with_the_model(session):
    rng = np.random.default_rng(5)
    s = session
    hits = 0
    for _ in range(30):
        a = random_config(rng)
        b = [min(max(v + rng.uniform(-1, 1) * (30 if i < 4 else 20), ax.travel_lo * 0.9),
                 ax.travel_hi * 0.9) for i, (v, ax) in enumerate(zip(a, C.AXIS_TABLE))]
        aw, bw = mv_words(a), mv_words(b)
        mid = K.forward((mv_units(aw) + mv_units(bw)) / 2)[:3]
        box = quantised(H.Box(*(mid[0] - rng.uniform(0, 15), mid[0] + rng.uniform(0, 15),
                                mid[1] - rng.uniform(0, 15), mid[1] + rng.uniform(0, 15),
                                mid[2] + rng.uniform(-10, 10))))
        put_obstacles(s, [box])
        s.put("IMV", aw)
        s.put("FMV", bw)
        for rate_mode, name in ((True, "RDTC"), (False, "DTCT")):
            r = s.call(name, limit_s=20)
            ref = H.path_collides(mv_units(aw), mv_units(bw), [box], rate_mode=rate_mode)
            assert (r.a == 1) == ref, (name, a, b, box)
            hits += ref
            assert r.cycles * 1.72e-6 < 1.5
    assert 10 <= hits <= 50


def test_isct_counts_the_obstacles_on_the_hand_line(session):
    rng = np.random.default_rng(11)
    s = session
    for _ in range(100):
        ihv = [rng.uniform(-100, 100), rng.uniform(-80, 80), -50, 0, 0]
        fhv = [rng.uniform(-100, 100), rng.uniform(-80, 80), -50, 0, 0]
        boxes = []
        for _ in range(rng.integers(0, 5)):
            x, y = rng.uniform(-90, 90), rng.uniform(-70, 70)
            boxes.append(quantised(H.Box(x, x + rng.uniform(1, 40), y, y + rng.uniform(1, 40),
                                         -40)))
        put_obstacles(s, boxes)
        iw = [C.inches_to_word(v, "round") for v in ihv[:3]] + [0, 0]
        fw = [C.inches_to_word(v, "round") for v in fhv[:3]] + [0, 0]
        s.put("IHV", iw)
        s.put("FHV", fw)
        r = s.call("ISCT")
        ref = H.isct(hv_units(iw), hv_units(fw), boxes)
        assert r.a == len(ref), (ihv, fhv, boxes)


def test_flaggt_takes_the_next_best_intersection(session):
    s = session
    put_obstacles(s, [])
    imv_w = mv_words(START)
    fhv = list(K.forward(np.array(START)))
    fhv[0] -= 40
    fhv_w = [C.inches_to_word(v, "round") for v in fhv[:3]] + [
        C.degrees_to_word(fhv[3], "round"), C.degrees_to_word(fhv[4], "round")]
    run_grid(s, imv_w, fhv_w)
    times = np.array(s.common("GTTA", 375))
    order = [k for k in np.argsort(times, kind="stable") if times[k] < 0o77777]
    assert s.get("GPTR")[0] == order[0]
    for want in order[1:4]:
        r = s.call("FLAGGT", limit_s=2)
        assert r.a == 0
        assert s.get("GPTR")[0] == want
        assert r.cycles < 10000
    for k in order:
        times[k] = 0o77777
    s.machine.deposit(s.get("GTTA")[0] & 0o37777, [int(t) for t in times])
    assert s.call("FLAGGT", limit_s=2).a == 1            # exhausted


def start_session(boxes):
    s = ArmSession(initial_counts=list(K.units_to_counts(START)))
    put_obstacles(s, boxes)
    s.call("CIHV")
    fhv = s.get_signed("IHV", 5)
    fhv[0] -= 40 * 128
    s.put("FHV", fhv)
    return s


@pytest.mark.slow
def test_figure_3_22_the_table_under_the_first_path_is_avoided():
    """The first path (GRID's optimum) would enter the table's effective bounds.  The
    hand line crosses the table, but SUBG finds no path (the goal is above the
    table, so none around; over, the second leg's optimum would hit it): HOPOUT
    searches the grid time table for a clear configuration; the plant's pivots and
    hand never enter the operator's bounds."""
    eff = quantised(H.Box.from_operator(*TABLE))
    ref = H.grid(np.array(START), hv_units([C.inches_to_word(v) for v in (
        K.forward(np.array(START))[0] - 40, 0, K.forward(np.array(START))[2])] + [
        C.degrees_to_word(90), 0]))
    assert H.path_collides(START, ref.fmv, [eff])        # the first path would hit it
    s = start_session([eff])
    a, printed, samples, evasion = hopout_sampled(s)
    assert a == 0 and printed == b""
    assert evasion <= EVASION_BUDGET_S
    assert s.get("GPTR")[0] != ref.index
    table = H.Box(*TABLE)
    pts = points(samples)
    assert len(pts) > 100
    assert not any(table.contains(p) for pv in pts for p in pv)
    hand = K.forward_counts(s.plant.pot_counts())
    goal = hv_units(s.get_signed("FHV", 5))
    assert np.linalg.norm(hand[:3] - goal[:3]) < 0.3


#: SUBG's cases (choice of numbers, found with handopt.subg): the start, the hand
#: increment (dHX, dHY, dHZ) and the operator's bounds of one obstacle on the hand line
#: that the first path would hit
OVER = ([0, 0, 0, 0, 0, 0, 0], (32.8, -9.1, 1.0), (13.1, 19.6, -14.3, 5.2, -36.9))
AROUND = (START, (-42.5, 46.3, 0.8), (30.6, 50.5, 15.4, 30.9, -31.1))
EVASIONS = [OVER, AROUND,
            ([0, 0, 0, 0, 0, 0, 0], (46.7, -4.2, 6.7), (19.8, 26.8, -8.6, 4.4, -35.2)),
            ([-30, -60, -90, 0, 0, 0, 0], (-35.2, 32.0, 3.7), (-69.5, -49.3, 11.3, 20.7, -15.8)),
            ([20, 40, 60, 0, 0, 0, 10], (-30.9, -41.8, 7.1), (5.2, 26.7, -31.8, -10.0, -42.2)),
            (START, (-33.3, 41.6, -6.9), (35.3, 54.9, 15.0, 26.6, -51.1))]
EVASION_BUDGET_S = 2.0          # "seldom more than two seconds" (section 4.2)


def evasion_session(start, dhv, boxes):
    s = ArmSession(initial_counts=list(K.units_to_counts(start)))
    put_obstacles(s, boxes)
    s.call("CIHV")
    fhv = s.get_signed("IHV", 5)
    for k in range(3):
        fhv[k] += C.inches_to_word(dhv[k], "round")
    s.put("FHV", fhv)
    return s


def model_evasion(s, boxes):
    imv = mv_units(s.get_signed("IMV", 7))
    ihv, fhv = hv_units(s.get_signed("IHV", 5)), hv_units(s.get_signed("FHV", 5))
    assert H.isct(ihv, fhv, boxes) == [0]
    assert H.path_collides(imv, H.grid(imv, fhv).fmv, boxes)     # the first path hits
    return H.subg(imv, ihv, fhv, boxes, 0)


def hopout_sampled(s, limit_s=120):
    """HOPOUT: its A, what it typed, the plant's counts every 20 ms and the machine
    seconds up to the first output (OUTMAN), the evasion."""
    samples, orig = [], s.plant.advance_to

    def advance_to(t):              # the logic's calls: every 1 ms while moving
        orig(t)
        if round(s.plant.time * 1000) % 20 == 0:
            samples.append(s.plant.pot_counts())
    s.plant.advance_to = advance_to
    prog = s.program("HOPOUT")
    s.load(prog)
    printed = len(s.machine.asr.printed)
    cpu = s.machine.cpu
    cpu.p, c0 = prog.call, cpu.cycles
    reason = cpu.run(c0 + int(limit_s / 1.72e-6 * 2),
                     breakpoints={prog.image.symbols["OUTMAN"] + 1})
    evasion = (cpu.cycles - c0) / 2 * 1.72e-6
    if reason != "HLT":                 # at the first output: on to the end
        reason = cpu.run(c0 + int(limit_s / 1.72e-6 * 2))
    assert reason == "HLT" and cpu.p == prog.hlt + 1, reason
    return cpu.a, bytes(s.machine.asr.printed[printed:]), samples, evasion


def points(samples):
    return np.array([H.pivots(K.counts_to_units(c)) for c in samples])


@pytest.mark.parametrize("case,path", [(OVER, "over"), (AROUND, "clockwise")])
def test_subg_goes_over_or_around_the_obstacle(case, path):
    """Report 3.3.4.3.3: the hand line crosses one obstacle and the first path would
    hit it: SUBG's quickest clear path (the float model's), leg by leg; the plant's
    pivots and hand never enter the operator's bounds; over: the hand passes above
    the X, Y bounds, around: it never enters them."""
    start, dhv, op = case
    eff = quantised(H.Box.from_operator(*op))
    s = evasion_session(start, dhv, [eff])
    ref = model_evasion(s, [eff])
    assert ref.path == path
    a, printed, samples, evasion = hopout_sampled(s)
    assert a == 0 and printed == b""
    assert evasion <= EVASION_BUDGET_S
    pts = points(samples)
    table = H.Box(*op)
    assert not any(table.contains(p) for pv in pts for p in pv)
    over_box = [eff.lx < h[0] < eff.hx and eff.ly < h[1] < eff.hy for h in pts[:, 3]]
    assert any(over_box) == (path == "over")
    hand = K.forward_counts(s.plant.pot_counts())
    goal = hv_units(s.get_signed("FHV", 5))
    assert np.linalg.norm(hand[:3] - goal[:3]) < 0.3


@pytest.mark.slow
def test_subg_picks_the_models_path():
    """For six cases SUBG outputs the path the float model picks (the quickest of
    over, counter-clockwise and clockwise whose legs GRID reaches and DTCT finds
    clear), within the evasion budget."""
    for start, dhv, op in EVASIONS:
        eff = quantised(H.Box.from_operator(*op))
        s = evasion_session(start, dhv, [eff])
        ref = model_evasion(s, [eff])
        r = s.call("ISCT")
        assert r.a == 1
        r = s.call("SUBG", limit_s=120)
        assert r.a == 0
        legs = s.get_signed("FMV", 7)        # the last leg ends at the model's last leg
        want = ref.legs[-1][1].fmv
        assert np.max(np.abs(mv_units(legs)[:4] - want[:4])) < 0.05
        assert np.max(np.abs(mv_units(legs)[4:] - want[4:])) < 0.05


def test_two_obstacles_on_the_hand_line_ask_for_assistance():
    eff = quantised(H.Box.from_operator(*TABLE))
    second = quantised(H.Box(23, 25, -10, 10, -38))   # a wall across the line too
    s = start_session([eff, second])
    buffers = list(s.gpi.logic.buffers)
    r = s.call("HOPOUT", limit_s=30)
    assert r.a == 3
    assert r.printed == "ASSIST"
    s.idle(1.0)
    assert list(s.gpi.logic.buffers) == buffers
    assert not s.gpi.logic.computer_control


def test_an_unreachable_goal_beyond_an_obstacle_gets_a_message_and_nothing_moves():
    eff = quantised(H.Box.from_operator(*OVER[2]))
    s = evasion_session(OVER[0], (150.0, 0.0, 0.0), [eff])
    buffers = list(s.gpi.logic.buffers)
    r = s.call("HOPOUT", limit_s=30)
    assert (r.a, r.printed) == (2, "OUT OF REACH")
    s.idle(1.0)
    assert list(s.gpi.logic.buffers) == buffers
    assert not s.gpi.logic.computer_control


def test_phck_tells_the_travel_limits_through_flim(session):
    """The hand commands output through PHCK (and SUBG's legs), which calls FLIM as
    M does: a variable beyond the travel goes to its limit and a line says so
    (GRID's configurations are inside the travel, so this is the guard)."""
    s = session
    put_obstacles(s, [])
    s.put("IMV", mv_words(START))
    s.put("FMV", mv_words(START[:4] + [200.0, 0.0, 0.0]))
    r = s.call("PHCK", limit_s=60)
    assert r.a == 0
    assert r.printed.startswith("LIMIT X ") and r.printed.endswith("\r\n")
    limited = mv_units(s.get_signed("FMV", 7))[4]
    assert limited == pytest.approx(C.AXIS_BY_NAME["X"].travel_hi, abs=0.2)
    s.call("ETST", limit_s=60)


def test_an_empty_table_costs_little(session):
    s = session
    put_obstacles(s, [])
    for name in ("RDTC", "DTCT"):
        r = s.call(name)
        assert r.a == 0 and r.cycles < 100
