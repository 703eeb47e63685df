"""GRID, FSRT, CFES/CFMV and CADS (dap_src/manip/hand.dap) against the float
reference model manipulator_model/handopt.py, and the generated grid tables."""
import math

import numpy as np
import pytest

from armsession import ArmSession
from manipulator_model import constants as C
from manipulator_model import handopt as H
from manipulator_model import kinematics as K
from tools import gen_tables

CYCLE_US = 1.72
GRID_BUDGET_CYCLES = 80e3 / CYCLE_US      # 80 ms (report 3.3.4.2, section 4.2)


def mv_units(words):
    return np.array([C.from_word(w, a.fmt) * (360.0 if a.kind == "angle" else 1.0)
                     for w, a in zip(words, C.AXIS_TABLE)])


def mv_words(units):
    return [C.degrees_to_word(v, "round") if a.kind == "angle"
            else C.inches_to_word(v, "round") for v, a in zip(units, C.AXIS_TABLE)]


def hv_words(hv):
    r = (hv[4] + 180.0) % 360.0 - 180.0
    return [C.inches_to_word(hv[0], "round"), C.inches_to_word(hv[1], "round"),
            C.inches_to_word(hv[2], "round"), C.degrees_to_word(hv[3], "round"),
            C.degrees_to_word(r, "round")]


def hv_units(words):
    return [C.word_to_inches(words[0]), C.word_to_inches(words[1]),
            C.word_to_inches(words[2]), C.word_to_degrees(words[3]),
            C.word_to_degrees(words[4])]


def random_config(rng, scale=0.9):
    """Manipulator variables inside the travel whose limbs keep the relative
    angles of the constraint table (no folded elbow or wrist)."""
    while True:
        mv = [rng.uniform(a.travel_lo * scale, a.travel_hi * scale) for a in C.AXIS_TABLE]
        mv[3] = rng.uniform(-175.0, 175.0)
        if abs(mv[1] - mv[0]) < 130 and abs(mv[2] - mv[1]) < 130:
            return mv


@pytest.fixture(scope="module")
def session():
    return ArmSession()


def run_grid(s, imv_w, fhv_w):
    s.put("IMV", imv_w)
    s.put("FHV", fhv_w)
    return s.call("GRID", limit_s=2)


def test_checked_in_grid_tables_equal_the_generator():
    assert gen_tables.GRID_TARGET.read_text() == gen_tables.generate_grid(), (
        "run python3 -m tools.gen_tables")


def test_assembled_grid_tables_hold_the_model_words(session):
    words = H.dap_grid_words()
    for label in ("GANG", "LSIN", "LCOS", "MSIN", "MCOS", "CTAB", "CTED"):
        got = session.get_signed(label, len(words[label]))
        assert [g for g, w in zip(got, words[label]) if w is not None] == [
            w for w in words[label] if w is not None], label
    for label in ("XRCH", "YRCH", "ZRCH", "SRLO", "SRHI"):
        assert session.get_signed(label)[0] == words[label], label
    assert session.get_signed("SPAN", 15) == words["GANG"][H.SP_OFFSET:H.SP_OFFSET + 15]
    assert session.get_signed("GNSP")[0] == H.N_SP == 15
    assert session.get_signed("GNEP")[0] == H.N_EP == 25


def test_constraint_table_follows_the_stated_rules():
    """The derivation of docs/hardware.md: a folded elbow (limbs closer than 45
    degrees) is the zero flag; otherwise the limits keep the wrist within 135
    degrees of the forearm and inside the WP travel, and admit WP = EP."""
    cl = C.CLEARANCE
    for k, entry in enumerate(H.CONSTRAINTS):
        sp, ep = H.GRID_SP[k // H.N_EP], H.GRID_EP[k % H.N_EP]
        if 180 - abs(ep - sp) < cl.min_limb_angle:
            assert entry is None, (sp, ep)
            continue
        assert entry is not None, (sp, ep)
        lo, hi = entry[0] * H.UNIT_DEG, entry[1] * H.UNIT_DEG
        assert lo >= -270 and hi <= 270
        assert lo >= ep - 135 - 1e-9 and hi <= ep + 135 + 1e-9
        assert lo <= ep <= hi or abs(ep) > 265, (sp, ep, entry)
        assert H.unpack_constraint(H.pack_constraint(entry)) == entry
    # the motor platform cuts some limits at the fold limit (Figure 3-15a)
    narrowed = [e for k, e in enumerate(H.CONSTRAINTS) if e is not None
                and (e[1] - e[0]) * H.UNIT_DEG < 260]
    assert narrowed


def test_the_two_columns_give_back_the_whole_constraint_table():
    """GRID's reading of CTAB and CTED (dap_src/README.md): outside row i's band the
    zero flag, at its ends CTED's entry for the EP, inside CTAB's."""
    inner, ends = H.CONSTRAINT_COLUMNS
    for k, entry in enumerate(H.CONSTRAINTS):
        i, j = divmod(k, H.N_EP)
        lo, hi = H.band_ends(i)
        read = None if not lo <= j <= hi else (ends if j in (lo, hi) else inner)[j]
        assert read == entry, (H.GRID_SP[i], H.GRID_EP[j])


@pytest.mark.parametrize("r,isr,want", [
    (10, 0, 10), (350, 0, -10), (-170, 170, 190), (170, -170, 170),
    (0, 500, 360), (180, 0, 180), (-180, 0, 180), (90, 530, 450), (-90, -175, -90)])
def test_fsrt_least_rotation_inside_the_travel(session, r, isr, want):
    s = session
    s.put("IMV", mv_words([0, 0, 0, isr, 0, 0, 0]))
    s.put("FHV", [0, 0, 0, 0, 0])
    ref = H.fsrt(r, C.word_to_degrees(C.degrees_to_word(isr, "round")))
    assert ref == pytest.approx(want, abs=0.05)
    # FSRT reads ISR from GRID's copy of IMV: run GRID once to fill it
    s.call("GRID", limit_s=2)
    got = s.call("FSRT", a=C.degrees_to_word(r, "round"))
    assert abs(C.word_to_degrees(got.signed_a) - want) <= 0.05
    assert got.cycles < 30


def test_cads_projects_the_limbs(session):
    rng = np.random.default_rng(3)
    s = session
    for _ in range(50):
        mv = random_config(rng)
        w = mv_words(mv)
        s.put("FMV", w)
        s.call("CADS", a=s.addr("FMV"))
        got = np.array(s.get_signed("CDSV", 9)) / 128
        q = mv_units(w)
        q0 = q.copy()
        q0[4:] = 0
        elbow = K.elbow_position(q0)
        wrist = K.wrist_position(q0)
        hand = K.forward(q0)[:3]
        want = np.concatenate([elbow, wrist - elbow, hand - wrist])
        assert np.max(np.abs(got - want)) < 0.02, (mv, got - want)


def test_grid_matches_the_float_model_for_200_random_goals(session):
    """Report 3.3.4.2: the (SP, EP) intersection of the float model, or one whose
    float time is within 1 % of it (fixed-point rounding near ties); TMAX within
    2 %; FMV = equation (3) for that intersection; at most 80 ms every time."""
    rng = np.random.default_rng(2026)
    s = session
    done = worst_cycles = 0
    same = 0
    while done < 200:
        imv_w = mv_words(random_config(rng))
        fhv_w = hv_words(K.forward(np.array(random_config(rng))))
        ref = H.grid(mv_units(imv_w), hv_units(fhv_w))
        r = run_grid(s, imv_w, fhv_w)
        worst_cycles = max(worst_cycles, r.cycles)
        if ref.index is None:
            assert r.a == 1
            continue
        assert r.a == 0
        k = s.get("GPTR")[0]
        tmin = ref.times.flat[ref.index]
        assert ref.times.flat[k] <= tmin * 1.01 + 1e-9, (k, ref.index)
        same += k == ref.index
        i, j = divmod(k, H.N_EP)
        fhv = hv_units(fhv_w)
        want = H.final_mv(H.GRID_SP[i], H.GRID_EP[j], fhv, ref.fmv[3], C.GEOMETRY.N)
        got = mv_units(s.get_signed("FMV", 7))
        assert np.max(np.abs(got[:4] - want[:4])) < 0.03      # degrees (word rounding)
        assert np.max(np.abs(got[4:] - want[4:])) < 0.03      # inches
        tmax = C.word_to_seconds(s.get_signed("TMAX")[0])
        want_t = float(np.max(np.abs(want - mv_units(imv_w)) * H.default_inverse_rates()))
        assert tmax == pytest.approx(want_t, rel=0.02, abs=1 / 64)
        assert tmax == pytest.approx(ref.tmax, rel=0.02)
        gtt = np.array(s.common("GTTA", 375)) / 128
        flagged = gtt >= 255.99
        fin = ~flagged & np.isfinite(ref.times.flat)
        assert np.all(np.abs(gtt[fin] - ref.times.flat[fin]) < 0.05)
        assert np.sum(flagged != ~np.isfinite(ref.times.flat)) <= 2
        done += 1
    assert same >= 150
    assert worst_cycles <= GRID_BUDGET_CYCLES


def test_grid_flags_out_of_reach_and_keeps_fmv(session):
    s = session
    s.put("FMV", [1, 2, 3, 4, 5, 6, 7])
    for fhv in ([150, 0, -40, 90, 0], [0, 0, -120, 0, 0], [500 / 3, 0, 0, 0, 0]):
        r = run_grid(s, mv_words([0] * 7), hv_words(fhv))
        assert r.a == 1, fhv
        assert s.get_signed("FMV", 7) == [1, 2, 3, 4, 5, 6, 7]


def test_rates_from_irte_change_the_optimum(session):
    """GRID uses the inverse rate table: a slow bridge (X) makes the arm reach
    further instead of moving the bridge."""
    s = session
    imv_w = mv_words([0, 0, 90, 0, 0, 0, 0])
    fhv_w = hv_words([57 - 30, 0, 0, 90, 0])
    run_grid(s, imv_w, fhv_w)
    fast = s.get_signed("FMV", 7)
    irat = s.get_signed("IRAT", 7)
    slow = list(irat)
    slow[4] = irat[4] * 3
    s.put("IRAT", slow)
    try:
        run_grid(s, imv_w, fhv_w)
        slowx = s.get_signed("FMV", 7)
        inv = H.default_inverse_rates()
        inv[4] *= 3
        ref = H.grid(mv_units(imv_w), hv_units(fhv_w), inverse_rates=inv)
        assert s.get("GPTR")[0] == ref.index
        assert abs(slowx[4] - imv_w[4]) < abs(fast[4] - imv_w[4])
    finally:
        s.put("IRAT", irat)


def test_grid_cost_is_within_80_ms(session):
    """The report's figure (section 4.2, "approximately 80 msec")."""
    r = run_grid(session, mv_words([30, 60, 90, 0, 20, 0, 0]),
                 hv_words([11.8, 0, -32.8, 90, 0]))
    assert r.a == 0
    assert r.cycles <= GRID_BUDGET_CYCLES
    assert math.isfinite(r.cycles)
