"""The plant's interval integration against a finely sliced reference.

The plant integrates each interval between two calls as one step (the drive held,
everything else in closed form; docs/hardware.md section 8).  The reference is the
same model cut into 10 us slices (max_step 10 us, a call every 10 us): the
continuous-time model to well within the tolerances below.  Both get the same
inputs at the same instants (sub-millisecond, as the GPI hands them over); the
plant under test is advanced every 1 ms in between, as the control logic does
while the arm moves.  Tolerances: pots and filter output 0.01 count, breaker
current 0.25 A at every millisecond (until a trip) and its peak 2 %, the trip
instant 50 us, the arrival 1 ms (measured: 0.002 count, 0.14 A, 1 %, 4 us).
"""
import pytest

from manipulator_model import constants as C
from manipulator_model.plant import ServoPlant

REST = list(C.REST_COUNTS)
FINE_US = 10


def run(events, end_us, call_us, **kw):
    """Apply events [(t_us, method, args)] to a plant advanced every call_us
    between them; sample (pots, filter outputs, current, error lines) every 1 ms."""
    p = ServoPlant(max_step=call_us * 1e-6, **kw)
    samples = []
    events = sorted(events, key=lambda e: e[0])
    k = 0
    for us in range(0, end_us + 1, call_us):
        while k < len(events) and events[k][0] <= us:
            t_us, name, args = events[k]
            if name == "set_panel_hand":
                p.set_panel_hand(*args, t=t_us * 1e-6)
            else:
                getattr(p, name)(*args, t_us * 1e-6)
            k += 1
        p.advance_to(us * 1e-6)
        if us % 1000 == 0:
            samples.append((p.pot_counts(), p.filtered_error(), p.current,
                            p.null_lines()))
    return p, samples


def compare(events, end_us, pos_tol=0.01, **kw):
    test, a = run(events, end_us, 1000, **kw)
    ref, b = run(events, end_us, FINE_US, **kw)
    assert test.breaker_tripped == ref.breaker_tripped
    trip_ms = 1e9
    if ref.breaker_tripped:
        assert test.trip_time == pytest.approx(ref.trip_time, abs=50e-6)
        trip_ms = min(test.trip_time, ref.trip_time) * 1000
    for ms, ((pa, fa, ia, _), (pb, fb, ib, _)) in enumerate(zip(a, b)):
        assert pa == pytest.approx(pb, abs=pos_tol), ms
        assert fa == pytest.approx(fb, abs=0.01), ms
        if ms < trip_ms:
            assert ia == pytest.approx(ib, abs=0.25), ms
    assert test.peak_current == pytest.approx(ref.peak_current, rel=0.02)
    return test, ref, a, b


def arrival(samples, axis):
    """The first 1 ms sample after which the axis shows no error line."""
    last = None
    for k, (_, _, _, lines) in enumerate(samples):
        if any(lines[axis]):
            last = k
    return last + 1


def test_one_long_move_transit_and_final_approach():
    ev = [(0, "set_computer_control", (True,)),
          (100_337, "set_buffer", (3, REST[3] + 40))]      # SR, 40 counts, ~1.2 s
    test, ref, a, b = compare(ev, 2_200_000)
    assert abs(arrival(a, 3) - arrival(b, 3)) <= 1        # ms
    # then the creep into the amplifier's dead band, to rest
    assert ref.at_rest and test.at_rest
    assert 0.0 < REST[3] + 40 - ref.pot_counts()[3] < C.AMP_DEAD_BAND


def test_seven_started_17_ms_apart_currents():
    ev = [(0, "set_computer_control", (True,))]
    ev += [(100_000 + 17_000 * i + 123, "set_buffer", (i, REST[i] + 30)) for i in range(7)]
    test, ref, a, b = compare(ev, 400_000)
    assert not ref.breaker_tripped and 9.0 < ref.peak_current < 11.0
    assert test.peak_time == pytest.approx(ref.peak_time, abs=0.0005)


@pytest.mark.parametrize("spacing_us", [0, 9, 400, 1000])
def test_seven_at_once_trip_instant(spacing_us):
    ev = [(0, "set_computer_control", (True,))]
    ev += [(100_050 + spacing_us * i, "set_buffer", (i, REST[i] + 60)) for i in range(7)]
    test, ref, a, b = compare(ev, 160_000)
    assert ref.breaker_tripped


def test_rate_simulated_increments_on_all_axes():
    ev = [(0, "set_computer_control", (True,))]
    for k in range(1, 9):                    # RATE: all seven, 1 count, every 1/32 s
        ev += [(31_250 * k + 60 * i, "set_buffer", (i, REST[i] + k)) for i in range(7)]
    compare(ev, 400_000)


def test_computer_control_windows_of_90_us():
    """SAD's trials (docs/gpi.md): Manual with the buffers 200-500 counts off the
    pots, Computer Control for 90 us ten times 50 ms apart; the drive counts for
    the 90 us it is applied.  Nothing trips, nothing moves."""
    off = [300, -200, 350, -250, 400, -450, 500]
    ev = [(0, "set_buffer", (i, REST[i] + off[i])) for i in range(7)]
    for k in range(10):
        t = 60_000 + 50_000 * k + 777 * k
        ev += [(t, "set_computer_control", (True,)), (t + 90, "set_computer_control", (False,))]
    test, ref, a, b = compare(ev, 560_000, pos_tol=1e-6)
    assert not ref.breaker_tripped and ref.peak_current < 0.3 * C.BREAKER.trip_amps
    assert max(abs(x - r) for x, r in zip(ref.pot_counts(), REST)) < 0.01


def test_manual_levers_and_hand():
    ev = [(20_500, "set_lever", (0, 0.5)), (40_250, "set_lever", (4, -1.0)),
          (300_010, "set_lever", (0, 0.0)), (300_020, "set_lever", (4, 0.0)),
          (10_000, "set_panel_hand", (1, -1))]
    test, ref, a, b = compare(ev, 500_000)
    assert test.grip == pytest.approx(ref.grip, abs=1e-9)
    assert test.rotation == pytest.approx(ref.rotation, abs=1e-9)
