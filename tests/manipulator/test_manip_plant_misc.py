"""Determinism, machine time only, state snapshot, recorder."""
import csv
import time

import pytest

from manipulator_model import constants as C
from manipulator_model.plant import ServoPlant


EVENTS = [
    (0.0, "set_computer_control", (True,)),
    (0.0105, "set_buffer", (0, 700)),
    (0.0307, "set_buffer", (4, 400)),
    (0.05, "set_hand", (C.HAND_OPEN | C.HAND_CW,)),
    (0.0712, "set_buffer", (3, 500)),
    (1.2345, "set_buffer", (6, 520)),
]


def scenario(p, advance_step):
    """Apply EVENTS with plain advance_to calls every advance_step in between."""
    t = 0.0
    for te, name, args in EVENTS:
        while t + advance_step < te:
            t += advance_step
            p.advance_to(t)
        getattr(p, name)(*args, te)
        t = te
    while t < 3.0:
        t = min(3.0, t + advance_step)
        p.advance_to(t)
    return p.state()


def test_same_inputs_same_result():
    assert scenario(ServoPlant(), 0.001) == scenario(ServoPlant(), 0.001)


@pytest.mark.parametrize("step", [0.0003, 0.01, 0.25])
def test_result_nearly_independent_of_advance_granularity(step):
    """Each interval between two calls is one step (at most max_step), so the
    calls' spacing changes the result only by the integration's error: well
    under 0.01 count (tests/manipulator/test_manip_integration.py)."""
    a, b = scenario(ServoPlant(), step), scenario(ServoPlant(), 3.0)
    assert a["counts"] == pytest.approx(b["counts"], abs=0.01)
    assert a["velocity_counts"] == pytest.approx(b["velocity_counts"], abs=1e-6)
    assert a["rotation"] == pytest.approx(b["rotation"], abs=1e-9)
    for key in ("time", "buffers", "null_lines", "error_status", "grip", "hand_bits",
                "breaker_tripped", "limit_switches"):
        assert a[key] == b[key], key


def test_never_reads_host_clock(monkeypatch):
    def boom(*a, **k):
        raise AssertionError("host clock read")
    for name in ("time", "monotonic", "perf_counter", "time_ns", "monotonic_ns",
                 "perf_counter_ns"):
        monkeypatch.setattr(time, name, boom)
    scenario(ServoPlant(), 0.1)


def test_time_must_not_go_backwards():
    p = ServoPlant()
    p.advance_to(1.0)
    with pytest.raises(ValueError):
        p.advance_to(0.5)


def test_buffer_range_checked():
    with pytest.raises(ValueError):
        ServoPlant().set_buffer(0, 1024, 0.0)


def test_rest_position_is_constant():
    p = ServoPlant()
    assert p.rest_position() == ServoPlant.rest_position() == C.REST_COUNTS
    assert p.pot_counts() == [float(c) for c in C.REST_COUNTS]
    assert list(p.null_lines()) == [(False, False)] * 7
    assert not p.breaker_tripped


def test_state_snapshot():
    s = ServoPlant().state()
    for key in ("time", "counts", "units", "hand", "grip", "rotation",
                "breaker_tripped", "limit_switches", "null_lines", "buffers",
                "computer_control", "error_status"):
        assert key in s
    assert s["units"] == {n: 0.0 for n in C.AXES}
    assert s["hand"] == pytest.approx({"HX": 0, "HY": 0, "HZ": -57, "W": 0, "R": 0})
    assert s["limit_switches"] == [(False, False)] * 7


def test_idle_time_is_cheap():
    p = ServoPlant()
    p.advance_to(0.5)
    t0 = time.perf_counter()
    p.advance_to(3600.0)                       # an hour of machine time at rest
    assert time.perf_counter() - t0 < 0.5
    assert p.time == pytest.approx(3600.0)


def test_recorder_writes_trajectory(tmp_path):
    path = tmp_path / "traj.csv"
    p = ServoPlant(computer_control=True)
    p.record(path, interval=0.1)
    p.set_buffer(4, 600, 0.0)
    p.advance_to(2.0)
    p.stop_recording()
    rows = list(csv.DictReader(open(path)))
    assert len(rows) == 21
    assert [float(r["t"]) for r in rows] == pytest.approx([k / 10 for k in range(21)])
    assert float(rows[0]["X_counts"]) == 512.0
    assert float(rows[-1]["X_counts"]) == pytest.approx(
        512 + 2.0 * C.AXIS_BY_NAME["X"].rate_counts, abs=0.5)
    assert float(rows[-1]["HX_in"]) == pytest.approx(float(rows[-1]["X_in"]))
    assert float(rows[-1]["HZ_in"]) == pytest.approx(-57.0)
    assert set(ServoPlant.CSV_COLUMNS) == set(rows[0])


def test_recorder_writes_only_while_something_moves(tmp_path):
    path = tmp_path / "idle.csv"
    p = ServoPlant(computer_control=True)
    p.record(path, interval=0.5)
    p.advance_to(10.0)                        # at rest: the first row only
    p.set_buffer(4, 530, 10.0)                # 18 counts: a short move of X
    p.advance_to(30.0)
    p.close()
    t = [float(r["t"]) for r in csv.DictReader(open(path))]
    assert t[0] == 0.0 and t == sorted(t)
    assert len([x for x in t if x < 10.0]) <= 2     # the start, the state at rest
    assert t[-1] < 13.0                       # came to rest; the rest is not recorded
    rows = list(csv.DictReader(open(path)))
    assert float(rows[-1]["X_counts"]) == pytest.approx(530, abs=0.5)


@pytest.mark.parametrize("z,n,below", [(-24.0, 9.0, False), (-24.0, 15.0, True)])
def test_state_flags_hand_below_floor(z, n, below):
    counts = list(C.REST_COUNTS)
    counts[6] = C.AXIS_BY_NAME["Z"].to_counts(z)
    p = ServoPlant(initial_counts=counts, hand_length=n)
    assert p.state()["below_floor"] is below


def test_an_axis_at_rest_is_settled_while_another_moves():
    """docs/hardware.md section 8 (choice): an axis that has come to rest while
    another still moves is settled at once -- its filter exactly on its bridge
    input, no current -- and left out of the steps, not stepped on at float-noise
    level until the whole plant rests."""
    p = ServoPlant()
    p.set_computer_control(True, 0.0)
    p.set_buffer(0, C.REST_COUNTS[0] + 3, 0.0)      # SP: 3 counts
    p.set_buffer(3, C.REST_COUNTS[3] + 40, 0.0)     # SR: 40 counts, about 1.2 s
    for ms in range(1, 1001):
        p.advance_to(ms * 1e-3)
    s = p.state()
    assert not p.at_rest and s["velocity_counts"][3] > 0.0
    assert s["velocity_counts"][0] == 0.0 and s["drive"][0] == 0.0
    assert p.filtered_error()[0] == p.buffers[0] - p.pot_counts()[0]
    assert abs(p.buffers[0] - p.pot_counts()[0]) < C.AMP_DEAD_BAND
    pot = p.pot_counts()[0]
    for ms in range(1001, 1101):
        p.advance_to(ms * 1e-3)
    assert p.pot_counts()[0] == pot and p.state()["velocity_counts"][3] > 0.0
