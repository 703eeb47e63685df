"""Real-time clock option (316/516-12) on device '20: 60 Hz memory-increment breaks.

Each tick steals one break (a forced IRS '61, 2 cycles); when '61 overflows to zero
the clock requests an interrupt (mask bit 16) until OCP '0020 or '0220 clears it.
"""
from __future__ import annotations

from ..io import Device

TICK_HZ = 60.0
COUNTER = 0o61
BREAK_HALF_CYCLES = 4


class RealTimeClock(Device):
    name = "real-time clock"
    addresses = (0o20,)
    mask_bit = 0o000001

    def __init__(self, cpu, hz: float = TICK_HZ):
        self.cpu = cpu
        self.hz = hz
        self.running = False
        self.requesting = False

    def attach(self, bus):
        super().attach(bus)
        self.period = self.clock.us(1e6 / self.hz)

    def reset(self):
        super().reset()
        self.running = False
        self.requesting = False

    def _request(self, on):
        self.requesting = on
        self.bus.irq(self.mask_bit, on)

    def _tick(self):
        self.start_timer(self.period, self._tick, "RTC tick")
        v = (self.cpu.memory[COUNTER] + 1) & 0xFFFF
        self.cpu.poke(COUNTER, v)
        self.cpu.steal(BREAK_HALF_CYCLES)
        if v == 0:
            self._request(True)

    def ocp(self, fn, dev):
        if fn == 0:
            self._request(False)
            if not self.running:
                self.running = True
                self.start_timer(self.period, self._tick, "RTC tick")
        elif fn == 2:
            self._request(False)
            self.running = False
            self.stop_timer()
        else:
            super().ocp(fn, dev)

    def sks(self, fn, dev):
        if fn == 0:
            return not self.requesting
        return super().sks(fn, dev)
