"""The rule monitor: notices each broken programming rule of the report's section 2.8.

The hazards themselves are physics (gpi_device.multiplexer does what the machine did);
this module only tells the program author that a rule was broken, where and when.

Rules (report, section 2.8, and the caution of Table 2-2):

  1  After an INA or OTA instruction, wait at least ten us before using an OCP
     instruction.  Reported for any OCP starting less than 10 us after the transfer
     of an INA/OTA (the end of that instruction) that started
     a multiplexer sequence (START set, AXIS not zero); the report says the sequence
     does not occur when the AXIS counter is zero, so e.g. OTA then OCP 06 for the
     hand register is not reported.
  2  Before changing modes in the GPI, execute an OCP 02 to clear the AXIS counter.
     Reported for OCP 00 / OCP 01 while AXIS is not zero or START is set.
  3  After an OCP 01, wait until Computer Control mode is established (SKS 02)
     before executing an OCP 04.  Reported for OCP 04 in OUTPUT mode while the logic
     is not (yet) in Computer Control mode.
  4  Table 2-2, OCP 04 caution: first clear the AXIS counter.  Reported for OCP 04
     while AXIS is not zero or START is set (e.g. a partial transfer not closed by
     the mandatory OCP 02).
"""
from __future__ import annotations

from dataclasses import dataclass

from .timing import IO_INSTRUCTION_HALF_CYCLES, RULE1_WAIT_US

RULES = {
    1: "after an INA or OTA, wait at least 10 us before an OCP",
    2: "before changing the GPI mode, execute an OCP 02 to clear the AXIS counter",
    3: "after OCP 01, wait for Computer Control mode (SKS 02) before OCP 04",
    4: "OCP 04: first clear the AXIS counter (Table 2-2 caution; partial transfers "
       "need OCP 02)",
}


@dataclass(frozen=True)
class RuleReport:
    time: int                 # machine time, half-cycles
    seconds: float            # the same in seconds
    address: int | None       # address of the offending instruction (CPU P - 1), or None
    rule: int                 # 1..4, see RULES
    instruction: str          # e.g. "OCP '0240"
    detail: str

    @property
    def text(self) -> str:
        return RULES[self.rule]

    def __str__(self):
        where = "?" if self.address is None else f"'{self.address:05o}"
        return (f"GPI rule {self.rule} broken at {where} ({self.instruction}, "
                f"t={self.seconds * 1e6:.2f} us): {self.text} -- {self.detail}")


class RuleMonitor:
    def __init__(self, gpi, callback=None, *, limit=10_000):
        self.gpi = gpi
        self.reports: list[RuleReport] = []
        self.callback = callback
        self.limit = limit
        self.enabled = True
        self._last_io_time = None    # time of the last INA/OTA that started a sequence
        self._last_io_name = ""

    def clear(self):
        self.reports.clear()

    # --- hooks called by the GPI -----------------------------------------------------
    def after_io(self, name: str, sequence_started: bool) -> None:
        if sequence_started:
            self._last_io_time = self.gpi.clock.now
            self._last_io_name = name

    def before_ocp(self, fn: int) -> None:
        if not self.enabled:
            return
        gpi = self.gpi
        mux = gpi.mux
        now = gpi.clock.now
        name = f"OCP '{fn:02o}40"
        if self._last_io_time is not None:
            # from the INA/OTA's transfer to the start of this OCP instruction
            dt_us = gpi.tb.to_us(now - IO_INSTRUCTION_HALF_CYCLES - self._last_io_time)
            if dt_us < RULE1_WAIT_US:
                self._report(1, name, f"{dt_us:.2f} us after {self._last_io_name}")
        if fn in (0, 1) and (mux.axis != 0 or mux.start):
            self._report(2, name, f"AXIS={mux.axis} START={int(mux.start)}")
        if fn == 4:
            if gpi.output_mode and not gpi.logic.computer_control:
                self._report(3, name, "logic still in Manual mode")
            if mux.axis != 0 or mux.start:
                self._report(4, name, f"AXIS={mux.axis} START={int(mux.start)}")

    # --- reporting ------------------------------------------------------------------
    def _address(self):
        """The offending instruction's address: the CPU has already advanced P past
        the I/O instruction when it calls the device (fetch increments P), so P-1."""
        cpu = getattr(self.gpi.bus, "cpu", None)
        if cpu is None:
            return None
        try:
            p = cpu.p
        except AttributeError:
            return None
        return (p - 1) & 0o77777 if isinstance(p, int) else None

    def _report(self, rule: int, instruction: str, detail: str) -> None:
        now = self.gpi.clock.now
        rep = RuleReport(now, self.gpi.clock.seconds(now), self._address(), rule,
                         instruction, detail)
        if len(self.reports) < self.limit:
            self.reports.append(rep)
        if self.callback is not None:
            self.callback(rep)
