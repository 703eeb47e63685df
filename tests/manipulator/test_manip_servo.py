"""Servo loops: reaching set points at the Table 2-1 rates, null lines, dead zone,
active filter delay, limit switches."""
import pytest

from manipulator_model import constants as C
from manipulator_model.interface import ArmPlant
from manipulator_model.plant import ServoPlant

from manip_helpers import cc_plant, run_until, settle_time

# Final approach (proportional band, motor and filter lags) costs a little time on
# top of distance / rate; the axis is never faster than its rate.
SETTLE_SLACK = 0.5


def test_implements_armplant_protocol():
    for name in ("advance_to", "set_buffer", "set_computer_control", "set_hand",
                 "null_lines", "pot_counts", "breaker_tripped"):
        assert hasattr(ServoPlant(), name), name
    assert {n for n in dir(ArmPlant) if not n.startswith("_")} <= set(dir(ServoPlant))


@pytest.mark.parametrize("name,step", [
    ("SP", 400), ("EP", -200), ("WP", 150), ("SR", 500), ("X", 60), ("Y", -100),
    ("Z", 300), ("SP", 2), ("X", -1)])
def test_axis_reaches_set_point_in_rate_time(name, step):
    a = C.AXIS_BY_NAME[name]
    p = cc_plant()
    target = C.REST_COUNTS[a.index] + step
    p.set_buffer(a.index, target, 0.0)
    expected = abs(step) / a.rate_counts
    t = settle_time(p, a.index, target, 0.0, expected + 2.0)
    assert t is not None
    assert expected <= t <= expected + SETTLE_SLACK
    assert abs(p.pot_counts()[a.index] - target) < C.NULL_DEAD_ZONE


@pytest.mark.parametrize("name,step", [("SP", -37), ("EP", 5), ("WP", 1), ("SR", 90),
                                       ("X", -3), ("Y", 12), ("Z", -1)])
def test_settled_servo_stops_inside_the_amplifier_dead_band(name, step):
    """Report 2.4.1 item 2: the stiction bias is deleted only when the signal is
    (nearly) zero, so the axis creeps on after its null lines clear and comes to
    rest short of the set point by less than the small AMP_DEAD_BAND, within a
    second of the null lines clearing."""
    a = C.AXIS_BY_NAME[name]
    p = cc_plant()
    target = C.REST_COUNTS[a.index] + step
    p.set_buffer(a.index, target, 0.0)
    t_null = settle_time(p, a.index, target, 0.0, abs(step) / a.rate_counts + 1.0)
    assert t_null is not None
    t_rest = run_until(p, lambda q: q.at_rest, t_null + 1.0)
    assert t_rest is not None
    short = (target - p.pot_counts()[a.index]) * (1 if step > 0 else -1)
    assert 0.0 < short < C.AMP_DEAD_BAND
    assert p.null_lines()[a.index] == (False, False)


@pytest.mark.parametrize("name", C.AXES)
def test_full_speed_is_table_2_1_rate(name):
    a = C.AXIS_BY_NAME[name]
    p = cc_plant()
    p.set_buffer(a.index, C.REST_COUNTS[a.index] + 200, 0.0)
    p.advance_to(1.0)
    c0 = p.pot_counts()[a.index]
    p.advance_to(2.0)
    v = p.pot_counts()[a.index] - c0
    assert v == pytest.approx(a.rate_counts, rel=0.01)
    assert v / a.counts_per_unit == pytest.approx(a.rate, rel=0.01)


def test_other_axes_do_not_move():
    p = cc_plant()
    p.set_buffer(4, 600, 0.0)
    p.advance_to(3.0)
    pots = p.pot_counts()
    assert [pots[i] for i in range(7) if i != 4] == \
        [float(C.REST_COUNTS[i]) for i in range(7) if i != 4]


@pytest.mark.parametrize("pot,buffer,lines", [
    (511.3, 512, (True, False)),    # error +0.7: set point above position
    (512.7, 512, (False, True)),    # error -0.7: set point below position
    (512.3, 512, (False, False)),   # inside the dead zone
    (511.5, 512, (False, False)),   # +0.5 still inside
    (100.0, 900, (True, False)),
    (900.0, 100, (False, True)),
])
def test_null_lines_and_dead_zone(pot, buffer, lines):
    counts = list(C.REST_COUNTS)
    counts[0] = pot
    p = ServoPlant(initial_counts=counts)  # Manual mode: nothing moves
    p.set_buffer(0, buffer, 0.0)
    p.advance_to(0.2)
    assert p.null_lines()[0] == lines
    assert p.pot_counts()[0] == pytest.approx(pot)


def test_every_pot_position_has_a_null_buffer_value():
    # dead zone wider than half a count: the A/D conversions always terminate
    for k in range(11):
        pot = 300 + k / 10
        counts = list(C.REST_COUNTS)
        counts[2] = pot
        p = ServoPlant(initial_counts=counts)
        p.set_buffer(2, int(round(pot)), 0.0)
        p.advance_to(0.1)
        assert p.null_lines()[2] == (False, False)


def test_error_status_word_from_null_lines():
    p = ServoPlant()
    p.set_buffer(0, 600, 0.0)   # SP above
    p.set_buffer(6, 400, 0.0)   # Z below
    p.advance_to(0.1)
    assert p.error_status_word() == 0o20000 | 0o1


@pytest.mark.parametrize("old,new", [(1023, 511), (0, 513), (512 + 256, 511)])
def test_filter_delay_about_50_ms(old, new):
    # pot at 512; a big error, then a trial 1 count to the other side of the pot
    p = ServoPlant()
    p.set_buffer(0, old, 0.0)
    p.advance_to(0.3)
    p.set_buffer(0, new, 0.3)
    want = (new > 512, new < 512)
    p.advance_to(0.3 + 0.020)
    assert p.null_lines()[0] != want          # not yet meaningful at 20 ms
    t = run_until(p, lambda q: q.null_lines()[0] == want, 1.0)
    assert 0.030 <= t - 0.3 <= 0.052          # meaningful after ~50 ms
    p.advance_to(0.6)
    assert p.null_lines()[0] == want


def test_small_step_is_seen_within_50_ms():
    p = ServoPlant()
    p.set_buffer(1, 513, 0.0)
    t = run_until(p, lambda q: q.null_lines()[1] == (True, False), 1.0)
    assert t <= 0.050


def test_filter_attenuates_above_20_cps():
    # a +-100 count square wave at 60 cps on the set point: the filtered error
    # stays well inside its amplitude (51 counts at the switching instants)
    p = ServoPlant()
    peak = 0.0
    t = 0.0
    for k in range(60):
        t = k / 120
        p.set_buffer(3, 260 + (100 if k % 2 else -100), t)
        for j in range(8):
            p.advance_to(t + j * 0.001)
            peak = max(peak, abs(p.filtered_error()[3]))
    assert peak < 52


@pytest.mark.parametrize("name,target", [("SP", 1023), ("WP", 0), ("SR", 1023),
                                         ("Z", 0)])
def test_limit_switch_stops_motion_out_of_range(name, target):
    a = C.AXIS_BY_NAME[name]
    p = cc_plant()
    p.set_buffer(a.index, target, 0.0)
    end = a.hi_counts if target > 512 else a.lo_counts
    t_end = abs(end - C.REST_COUNTS[a.index]) / a.rate_counts
    p.advance_to(t_end + 1.0)
    assert p.pot_counts()[a.index] == pytest.approx(end)
    lo, hi = p.limit_switches()[a.index]
    assert (lo, hi) == ((False, True) if target > 512 else (True, False))
    assert any(p.null_lines()[a.index])       # the error persists
    p.advance_to(t_end + 2.0)
    assert p.pot_counts()[a.index] == pytest.approx(end)
    # motion back into range is allowed
    p.set_buffer(a.index, 512, t_end + 2.0)
    p.advance_to(t_end + 3.0)
    assert abs(p.pot_counts()[a.index] - end) > 0.5 * a.rate_counts
    assert p.limit_switches()[a.index] == (False, False)


def test_manual_mode_ignores_buffers():
    p = ServoPlant()
    p.set_buffer(4, 700, 0.0)
    p.advance_to(2.0)
    assert p.pot_counts()[4] == 512.0
    assert p.null_lines()[4] == (True, False)
    p.set_computer_control(True, 2.0)
    p.advance_to(3.0)
    assert p.pot_counts()[4] > 512 + 0.9 * C.AXIS_BY_NAME["X"].rate_counts * 0.9
