"""Section 2.8: each broken rule gives the misrouted result by timing alone, and the
rule monitor reports it."""
import pytest

from gpi_helpers import FakePlant, Sim

POTS = [100, 200, 300, 400, 500, 600, 700]


def rules_of(sim):
    return sorted({r.rule for r in sim.gpi.reports})


def start_output(sim):
    sim.ocp(2); sim.ocp(1); sim.wait_cc(); sim.ocp(4)


def test_ocp02_before_the_edge_loses_the_word():
    sim = Sim(FakePlant(pots=POTS))
    start_output(sim)
    sim.ota_wait(0o1001)
    sim.wait_us(10)
    sim.to_edge()                  # just past an edge: the next one is ~5.8 us away
    assert sim.ota(0o1002)
    sim.ocp(2)                     # 3.44 us after the OTA, before the edge
    sim.wait_us(50)
    assert sim.gpi.logic.buffers[:2] == [0o1001, 200]     # EP never arrived
    assert (sim.gpi.mux.axis, sim.gpi.mux.start) == (0, False)
    assert rules_of(sim) == [1]


@pytest.mark.parametrize("wait_us, hand_expected, reported", [
    (0, 0, [1]),           # OCP 02 inside the sequence: stale increment, AXIS = 1
    (10, 0o12, []),        # rule 1 obeyed
])
def test_ocp02_before_the_increment_leaves_axis_one(wait_us, hand_expected, reported):
    sim = Sim(FakePlant(pots=POTS))
    start_output(sim)
    sim.ota_wait(0o1001)
    sim.wait_us(10)
    sim.to_edge(k_after=1, offset=-5)       # the OTA's transfer 1 half-cycle
    assert sim.ota(0o1002)                  # before an edge: taken at once
    sim.nop()                               # the OCP starts just after the edge
    sim.wait_us(wait_us)
    sim.ocp(2)
    sim.wait_us(50)
    assert sim.gpi.logic.buffers[:3] == [0o1001, 0o1002, 300]
    # now the hand: OTA the hand word, OCP 06 (acts only with AXIS 0)
    assert sim.ota(0o12)
    sim.ocp(6)
    assert sim.plant.hand == hand_expected
    assert sim.gpi.mux.axis == (1 if wait_us == 0 else 0)
    assert rules_of(sim) == reported


def test_ocp00_right_after_ota_turns_the_transfer_around():
    sim = Sim(FakePlant(pots=POTS))
    start_output(sim)
    sim.ota_wait(0o1001)
    sim.wait_us(10)
    sim.to_edge()
    assert sim.ota(0o1002)
    sim.ocp(0)                     # operator interrupt style: INPUT mode, Manual
    sim.wait_us(50)
    logic = sim.gpi.logic
    assert logic.buffers[1] == 200                 # EP word lost
    assert sim.gpi.buffer == 200                   # EP buffer read back instead
    assert sim.gpi.mux.axis == 3 and sim.gpi.ready
    assert not logic.computer_control
    assert rules_of(sim) == [1, 2]


@pytest.mark.parametrize("obey", [False, True])
def test_ocp04_inside_an_input_sequence_shifts_the_axes(obey):
    sim = Sim(FakePlant(pots=POTS))
    sim.ocp(2); sim.ocp(0); sim.ocp(4)
    assert sim.ina_wait() == 100
    sim.wait_us(10)
    sim.to_edge(k_after=1, offset=-5)
    assert sim.ina(0o10) == 200          # EP; the edge at once fetches WP
    sim.nop()
    if obey:                             # the Figure 2-9 restart
        sim.wait_us(10)
        sim.ocp(2)
        sim.ocp(0)                       # OCP 00 resets READY: the stale WP is dropped
    sim.ocp(4)                           # restart the input: AXIS := 1 ...
    words = [sim.ina_wait() for _ in range(7)]
    if obey:
        assert words == POTS
        assert rules_of(sim) == []
    else:
        # ... but the pending increment makes it 2, and WP is already in the buffer
        assert words == [300, 200, 300, 400, 500, 600, 700]
        assert rules_of(sim) == [1, 4]


def test_mode_change_without_ocp02_misroutes_the_input():
    sim = Sim(FakePlant(pots=POTS))
    start_output(sim)
    sim.ota_wait(0o1001)
    sim.ota_wait(0o1002)           # partial output, AXIS = 3, no OCP 02
    sim.wait_us(20)
    sim.ocp(0)                     # rule 2: mode change with AXIS not cleared
    sim.wait_us(20)
    sim.ocp(4)                     # rule 4: AXIS not cleared
    words = [sim.ina_wait() for _ in range(7)]
    # READY reset by OCP 00 let the multiplexer fetch WP at once; read as "SP"
    assert words == [300, 0o1001, 0o1002, 300, 400, 500, 600]
    assert rules_of(sim) == [2, 4]
    assert [r.instruction for r in sim.gpi.reports] == ["OCP '0040", "OCP '0440"]


def test_hand_word_after_partial_output_lands_in_a_position_buffer():
    sim = Sim(FakePlant(pots=POTS))
    start_output(sim)
    for w in (101, 201, 301):
        sim.ota_wait(w)            # AXIS = 4 afterwards, OCP 02 forgotten
    sim.wait_us(20)
    sim.ota_wait(0o10)             # meant as "open hand"
    sim.wait_us(20)
    sim.ocp(6)
    assert sim.plant.hand == 0
    assert sim.gpi.logic.buffers[3] == 0o10        # SR driven to '10!


@pytest.mark.parametrize("sad_after", [False, True])
def test_ocp04_before_computer_control_writes_into_manual_logic(sad_after):
    sim = Sim(FakePlant(pots=POTS))
    words = [0o1000 + i for i in range(7)]
    sim.ocp(2); sim.ocp(1)
    sim.ocp(4)                     # rule 3: Computer Control not yet established
    for w in words:
        sim.ota_wait(w)
    sim.wait_us(10)
    if not sad_after:
        sim.ocp(5)                 # SAD reset: tracking counts the set points away
    sim.step(sim.clock.us(30e6))   # 30 s
    logic = sim.gpi.logic
    if sad_after:
        # buffers keep the set points, so every 20 cps tick sees errors: never CC
        assert logic.buffers == words
        assert not logic.computer_control
        assert not any(c[0] == "cc" and c[1] for c in sim.plant.calls)
    else:
        # the buffers tracked back to the pots, then the tick admitted CC: the arm
        # is under computer control but the commanded positions are gone
        assert logic.buffers == POTS
        assert logic.computer_control
    assert sim.plant.pots == POTS
    assert rules_of(sim) == [3]


def test_report_carries_address_rule_and_time():
    seen = []
    sim = Sim(FakePlant(pots=POTS), on_rule=seen.append)
    sim.ocp(2); sim.ocp(1)
    sim.p = 0o2345
    sim.ocp(4)
    t = sim.clock.now                  # the CPU's time of the OCP's effect
    (rep,) = sim.gpi.reports
    assert seen == [rep]
    assert (rep.address, rep.rule, rep.time) == (0o2345, 3, t)
    assert rep.seconds == pytest.approx(t * 0.86e-6)
    assert "'02345" in str(rep) and "rule 3" in str(rep)


def test_report_address_none_without_cpu():
    sim = Sim()
    sim.bus.cpu = None
    sim.ocp(2); sim.ocp(1); sim.ocp(4)
    assert [r.address for r in sim.gpi.reports] == [None]


def test_ota_then_ocp06_with_axis_zero_is_not_a_rule1_break():
    sim = Sim()
    sim.output_positions([512] * 7)
    assert sim.ota(0o4)
    sim.ocp(6)
    assert sim.plant.hand == 0o4
    assert sim.gpi.reports == []


def test_hazards_happen_with_the_monitor_disabled():
    sim = Sim(FakePlant(pots=POTS))
    sim.gpi.rules.enabled = False
    start_output(sim)
    sim.ota_wait(0o1001)
    sim.wait_us(10)
    sim.to_edge()
    assert sim.ota(0o1002)
    sim.ocp(2)
    sim.wait_us(50)
    assert sim.gpi.logic.buffers[1] == 200 and sim.gpi.reports == []
