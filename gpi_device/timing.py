"""Timing constants of the GPI and the manipulator logic, and phase-fixed timebases.

Every free-running clock of the logic (the 200 kHz multiplexer clock, the 20 cps
Computer-Control clock, the tracking A/D count clock) has its phase fixed at machine
time 0: tick k happens at k * period microseconds, i.e. at the first half-cycle at or
after that instant.  Nothing here polls: the device asks for "the next tick after
now" only when it has work for that tick.
"""
from __future__ import annotations

import math
from decimal import Decimal

from emulator import isa
from manipulator_model import constants as _C

# --- report-given values ---------------------------------------------------------
MUX_PERIOD_US = 5.0          # 200 kHz multiplexer clock (section 2.8)
CC_CLOCK_PERIOD_US = 1e6 / _C.MODE_CLOCK_HZ  # the 20 cps clock admitting Computer Control
RULE1_WAIT_US = 10.0         # section 2.8 rule 1: wait 10 us after INA/OTA
# OCP, SKS, INA and OTA take 2 cycles; the CPU calls the device with clock.now at the
# end of the instruction (emulator/core.py).  Rule 1 is measured from the INA/OTA's
# transfer to the *start* of the OCP instruction: that is the instant up to which
# the CPU has dispatched the multiplexer's events when the OCP acts.
IO_INSTRUCTION_HALF_CYCLES = isa.FETCH + isa.IO_EXTRA

# --- our choices (docs/gpi.md, "Timing choices") -----------------------------------
# "After a slight delay, the axis counter is incremented": 4 us after the leading
# edge, always before the next edge; worst case OTA -> increment = 5 + 4 = 9 us,
# inside the report's "up to ten us".
AXIS_INCREMENT_DELAY_US = 4.0
# Tracking A/D count clock: 50 cps (constants.TRACK_CLOCK_HZ), one count per 20 ms ->
# full scale (1023 counts) in about 20.5 s, the report's "up to 20 seconds" (2.7.2).
TRACK_PERIOD_US = 1e6 / _C.TRACK_CLOCK_HZ
# Periodic plant advance while the arm moves: the instants the null lines are
# sampled for SKS 01 / OCP 06 (the plant integrates each interval between two events
# in one step); None disables it (plant advanced lazily, lines read live).
ADVANCE_PERIOD_US = 1_000.0


class Timebase:
    """Exact conversion between microseconds and the clock's half-cycles, in integers.

    A half-cycle is ``hn/hd`` microseconds exactly (the cycle time read as the decimal
    it is written as: 1.72 us -> 43/50); a period is the exact binary value of the
    float it is given as.  Every conversion is one integer division, rounding up:
    these run on every tick of the logic, so no Fraction arithmetic here."""

    def __init__(self, clock):
        self.clock = clock
        n, d = Decimal(repr(float(clock.cycle_us))).as_integer_ratio()
        g = math.gcd(n, 2 * d)
        self._hn, self._hd = n // g, 2 * d // g      # half-cycle = hn/hd us
        self._ratios = {}
        self._ticks = {}      # (period, offset) -> (a, b, c): tick k at ceil((k*a + b) / c)
        self._indices = {}    # period -> (a, c): first k after t is t*a // c + 1

    def _ratio(self, us):
        r = self._ratios.get(us)
        if r is None:
            r = self._ratios[us] = (us if isinstance(us, int) else float(us)).as_integer_ratio()
        return r

    def at_us(self, us) -> int:
        """First half-cycle at or after the instant ``us`` microseconds."""
        n, d = self._ratio(us)
        return -(-(n * self._hd) // (d * self._hn))

    def to_us(self, t: int) -> float:
        return t * self._hn / self._hd

    def next_index(self, period_us, after: int | None = None) -> int:
        """Index k of the first tick k*period strictly after machine time ``after``."""
        t = self.clock.now if after is None else after
        r = self._indices.get(period_us)
        if r is None:
            n, d = self._ratio(period_us)
            # tick k is at ceil(k*p/half) > t  <=>  k*p > t*half
            r = self._indices[period_us] = (self._hn * d, self._hd * n)
        return t * r[0] // r[1] + 1

    def tick_time(self, period_us, k: int, offset_us=0) -> int:
        """Machine time of tick k (plus an offset): ceil((k*period + offset) / half)."""
        r = self._ticks.get((period_us, offset_us))
        if r is None:
            pn, pd = self._ratio(period_us)
            on, od = self._ratio(offset_us)
            r = self._ticks[(period_us, offset_us)] = (
                pn * od * self._hd, on * pd * self._hd, pd * od * self._hn)
        return -(-(k * r[0] + r[1]) // r[2])
