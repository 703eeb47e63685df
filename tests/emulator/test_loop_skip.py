"""Delay and wait loops fast-forwarded by the CPU give the machine it would be without.

Each loop shape the control program uses (profile of a motion session: WTIM's
``IRS '62 / JMP *-1`` in sector 0, TICK's ``IRS DLC / JMP *-1`` in the current
sector, ICHR's key loop ``SKS / JMP / JST EXCK / SR4 / JMP* EXCK / JMP``) is run
with the skip (idle_skip on) and without it (every instruction executed), with an
interrupt and a device becoming ready at chosen times inside the loop, and with the
run's limit and a breakpoint falling inside it: cycles, instruction count, all of
memory, the registers and the instants the device saw the handler are the same.
"""
import pytest

from emulator.io import Device
from emulator.machine import Machine

HLT, ENB = 0o000000, 0o000401
JMP, LDA, STA, IRS, JST = 0o002000, 0o004000, 0o010000, 0o024000, 0o020000
CUR, IND = 0o001000, 0o100000          # current-sector and indirect bits
SR4 = 0o100002                         # skip if sense switch 4 is reset
SMK = 0o170020


def sks(fn, dev):
    return 0o070000 | fn << 6 | dev


def ocp(fn, dev):
    return 0o030000 | fn << 6 | dev


class Timed(Device):
    """Requests an interrupt (mask '000010) at ``irq_at``, becomes ready (SKS 1)
    at ``ready_at``; records the machine time of every OCP (the handler's)."""
    name = "timed"
    mask_bit = 0o000010

    def __init__(self, irq_at, ready_at):
        self.irq_at, self.ready_at = irq_at, ready_at
        self.ready = False
        self.ocps = []

    def attach(self, bus):
        super().attach(bus)
        if self.irq_at is not None:
            self.clock.at(self.irq_at, lambda: bus.irq(self.mask_bit, True))
        if self.ready_at is not None:
            self.clock.at(self.ready_at, self._set_ready)

    def _set_ready(self):
        self.ready = True

    def ocp(self, fn, dev):
        self.ocps.append(self.clock.now)
        self.bus.irq(self.mask_bit, False)

    def sks(self, fn, dev):
        return self.ready


def counted(base, counter):
    """LDA =-N (in '70), STA COUNTER, IRS COUNTER, JMP *-1, HLT at ``base``."""
    def addr(a):
        return (a & 0o777) | (CUR if a >= 0o1000 else 0)
    jmp_back = JMP | addr(base + 2)
    return [LDA | 0o70, STA | addr(counter), IRS | addr(counter), jmp_back, HLT]


def key_loop(base):
    """ICHR / EXCK: wait for the device with a subroutine that tests switch 4."""
    sub = base + 0o20
    c = CUR
    return {base: [sks(1, 0o30), JMP | c | (base + 0o10) & 0o777, HLT],
            base + 0o10: [JST | c | sub & 0o777, JMP | c | base & 0o777],
            sub: [0, SR4, JMP | c | (sub + 4) & 0o777, JMP | IND | c | sub & 0o777,
                  STA | c | (sub + 6) & 0o777, JMP | IND | c | sub & 0o777]}


def run(model, program, start, *, skip, irq_at=None, ready_at=None, count=0,
        limit=None, breakpoints=(), max_instructions=None):
    m = Machine(model, idle_skip=skip)
    dev = m.bus.attach(Timed(irq_at, ready_at), 0o30)
    # interrupt handler: '63 -> '500; count in '600, clear the request, ENB, return
    m.deposit(0o63, [0o500])
    m.deposit(0o500, [0, IRS | 0o100, ocp(0, 0o30), ENB, JMP | IND | 0o500])
    m.deposit(0o70, [(-count) & 0xFFFF, 0o10, start])
    for a, ws in program.items():
        m.deposit(a, ws)
    # mask in the device, interrupts on, then the loop
    m.deposit(0o40, [LDA | 0o71, SMK, ENB, JMP | IND | 0o72])
    m.cpu.p = 0o40
    reason = m.cpu.run(limit, breakpoints=breakpoints, max_instructions=max_instructions)
    return dict(reason=reason, cycles=m.cpu.cycles, instructions=m.cpu.instructions,
                memory=list(m.memory), registers=m.cpu.registers(), ocps=dev.ocps)


def same_both_ways(model, program, start, **kw):
    fast = run(model, program, start, skip=True, **kw)
    slow = run(model, program, start, skip=False, **kw)
    for key in fast:
        assert fast[key] == slow[key], key
    return fast


COUNTED = {
    "sector 0 counter, loop in sector 0": ({0o200: counted(0o200, 0o62)}, 0o200),
    "sector 0 counter, loop in sector 1 (WTIM)": ({0o1776: counted(0o1776, 0o62)}, 0o1776),
    "current-sector counter (TICK)": ({0o3740: counted(0o3740, 0o3737)}, 0o3740),
}


@pytest.mark.parametrize("model", ["ddp116", "h316"])
@pytest.mark.parametrize("shape", sorted(COUNTED))
@pytest.mark.parametrize("count", [1, 2, 1135, 65535])
def test_counted_loop_to_its_end(model, shape, count):
    program, start = COUNTED[shape]
    r = same_both_ways(model, program, start, count=count)
    assert r["reason"] == "HLT"


@pytest.mark.parametrize("model", ["ddp116", "h316"])
@pytest.mark.parametrize("shape", sorted(COUNTED))
@pytest.mark.parametrize("irq_at", [101, 102, 103, 104, 105, 106, 107, 108, 5003])
def test_counted_loop_interrupted(model, shape, irq_at):
    program, start = COUNTED[shape]
    r = same_both_ways(model, program, start, count=1135, irq_at=irq_at)
    assert r["reason"] == "HLT" and len(r["ocps"]) == 1 and r["memory"][0o100] == 1


@pytest.mark.parametrize("shape", sorted(COUNTED))
@pytest.mark.parametrize("limit", [50, 51, 52, 53, 54, 55, 56, 57, 7000])
def test_counted_loop_stopped_by_the_limit(shape, limit):
    program, start = COUNTED[shape]
    r = same_both_ways("ddp116", program, start, count=1135, limit=limit)
    assert r["reason"] == "limit"


@pytest.mark.parametrize("shape", sorted(COUNTED))
def test_counted_loop_breakpoint_is_hit(shape):
    program, start = COUNTED[shape]
    r = same_both_ways("ddp116", program, start, count=1135, breakpoints={start + 3})
    assert r["reason"].startswith("breakpoint")


WAITS = dict(COUNTED, **{
    "SKS / JMP *-1": ({0o1000: [sks(1, 0o30), JMP | CUR | 0, HLT]}, 0o1000),
    "JMP * (until the interrupt)": ({0o1000: [JMP | CUR | 0, HLT]}, 0o1000),
})


@pytest.mark.parametrize("shape", sorted(WAITS))
@pytest.mark.parametrize("limit,irq_at", [(3000, None), (3001, None), (3002, None),
                                          (3003, None), (3100, 3001), (3100, 3002)])
def test_wait_stopped_by_the_limit_or_an_interrupt(shape, limit, irq_at):
    """The time and the instruction count where a wait is cut, at an odd or even
    number of half-cycles into it (JMP * counted its turns one too many there)."""
    program, start = WAITS[shape]
    same_both_ways("h316", program, start, count=60000, irq_at=irq_at, limit=limit)


@pytest.mark.parametrize("shape", sorted(WAITS))
@pytest.mark.parametrize("n", [1, 5, 6, 7, 8, 20, 21, 100, 101, 1001, 1002, 1003, 2270, 2271,
                               2272, 2273, 2280, 40_000])
def test_instruction_limit_inside_a_skipped_loop(shape, n):
    """A run of at most ``n`` instructions (a loader's max_instructions) skips loops
    only over fewer instructions than are left: it stops after exactly ``n``, at the
    machine the interpreter reaches, the limit inside a loop included."""
    program, start = WAITS[shape]
    r = same_both_ways("h316", program, start, count=1135, irq_at=3001, ready_at=2003,
                       max_instructions=n)
    assert r["instructions"] == n or r["reason"] == "HLT"


@pytest.mark.parametrize("model", ["ddp116", "h316"])
@pytest.mark.parametrize("irq_at", [None, 300, 301, 302, 303, 20_001, 20_007])
@pytest.mark.parametrize("ready_at", [150, 20_011, 20_013, 333_333])
def test_key_loop(model, irq_at, ready_at):
    r = same_both_ways(model, key_loop(0o1000), 0o1000, irq_at=irq_at, ready_at=ready_at)
    assert r["reason"] == "HLT"
    assert len(r["ocps"]) == (irq_at is not None and irq_at < ready_at)


@pytest.mark.parametrize("limit", [10_000, 10_001, 10_002, 10_003, 10_005, 10_007])
def test_key_loop_stopped_by_the_limit(limit):
    r = same_both_ways("ddp116", key_loop(0o1000), 0o1000, ready_at=50_000, limit=limit)
    assert r["reason"] == "limit"


def test_key_loop_breakpoint_is_hit():
    bp = {0o1000 + 0o21}                    # SR4 in the subroutine
    r = same_both_ways("ddp116", key_loop(0o1000), 0o1000, ready_at=50_000, breakpoints=bp)
    assert r["reason"].startswith("breakpoint")


def test_the_skips_do_skip():
    """Not a timing: the fast runs execute (trace) far fewer instructions than they
    count."""
    m = Machine("ddp116")
    m.deposit(0o200, counted(0o200, 0o62))
    m.deposit(0o70, [(-60000) & 0xFFFF])
    m.cpu.p = 0o200
    calls = []
    m.cpu.run(tracer=lambda *a: calls.append(a))
    assert m.cpu.instructions == 3 + 60000 + 59999     # LDA STA HLT, the IRSs, the JMPs
    assert len(calls) < 10
    m = Machine("ddp116")
    m.bus.attach(Timed(None, 1_000_000), 0o30)
    for a, ws in key_loop(0o1000).items():
        m.deposit(a, ws)
    m.cpu.p = 0o1000
    calls.clear()
    m.cpu.run(tracer=lambda *a: calls.append(a))
    turns = 1_000_000 // 20                 # 6 instructions, 20 half-cycles a turn
    assert m.cpu.instructions > 6 * turns and len(calls) < 100
