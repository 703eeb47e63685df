"""The manipulator control logic behind the GPI (report, section 2.7).

Seven 10-bit position buffers (buffer order SP EP WP SR X Y Z), the 4-bit hand
register, the SAD flip-flop, the Manual / Computer Control mode, the error status of
each axis (the null-detector lines), the 20 cps clock that admits Computer Control,
and the hardware tracking A/D: in Manual mode with SAD reset the buffers are up/down
counters that follow the null lines.

Everything physical (D/A, bridge, filter, null detector, motors, pots) is the plant's,
reached only through manipulator_model.interface.ArmPlant.  The logic calls
``plant.advance_to(t)`` before every look at the plant and before every change it
hands to the plant, so the plant always sees machine time in order.
"""
from __future__ import annotations

from .formats import HAND_MASK, N_AXES, POSITION_MASK, error_word
from .timing import (ADVANCE_PERIOD_US, CC_CLOCK_PERIOD_US, TRACK_PERIOD_US,
                     Timebase)


class ControlLogic:
    def __init__(self, clock, plant, *, initial_buffers="track",
                 advance_period_us=ADVANCE_PERIOD_US,
                 track_period_us=TRACK_PERIOD_US,
                 cc_period_us=CC_CLOCK_PERIOD_US):
        self.clock = clock
        self.plant = plant
        self.tb = Timebase(clock)
        self.advance_period_us = advance_period_us
        self.track_period_us = track_period_us
        self.cc_period_us = cc_period_us

        self.buffers = [0] * N_AXES
        self.hand = 0
        self.sad = False           # SAD mode: tracking counter clock inhibited
        self.computer_control = False
        self.cc_requested = False  # OCP 01 given, waiting for a 20 cps tick
        self._plant_t = None       # last time handed to plant.advance_to
        self._plant_s = None       # the same in seconds
        self._advance_k = None     # index and time of the last plant-advance tick scheduled
        self._advance_at = None
        self._track_ev = None
        self._cc_ev = None
        self._advance_ev = None
        self._lines = None         # null lines latched at the last sample
        # observers: called as hook(axis, old, new) after a buffer change
        self.buffer_hooks = []

        self._sync()
        if initial_buffers == "track":
            # as if the tracking A/D had long since converged on the pots
            pots = plant.pot_counts()
            init = [min(POSITION_MASK, max(0, round(p))) for p in pots]
        elif initial_buffers is None:
            init = [0] * N_AXES
        else:
            init = [int(v) & POSITION_MASK for v in initial_buffers]
        t = self.seconds()
        for axis, v in enumerate(init):
            self.buffers[axis] = v
            plant.set_buffer(axis, v, t)
        plant.set_computer_control(False, t)
        plant.set_hand(0, t)
        self._sample()
        self._update_tracking()
        self._schedule_advance()
        # the operator's own inputs to the plant (levers, hand switches, breaker)
        # wake the logic's ticks again
        if hasattr(plant, "on_disturb"):
            plant.on_disturb = self._wake

    # --- time and the plant ----------------------------------------------------------
    def seconds(self) -> float:
        return self.clock.seconds()

    def _sync(self) -> float:
        """Advance the plant to now and return the time (seconds) to hand to it.

        Never backwards: an event dispatched late runs with ``clock.now`` at its own
        due time, which may lie before the last time the plant was given."""
        now = self.clock.now
        if self._plant_t is None or now > self._plant_t:
            self._plant_t = now
            self._plant_s = self.clock.seconds(now)
            self.plant.advance_to(self._plant_s)
        return self._plant_s

    def _at_rest(self) -> bool:
        """The plant says nothing in it can change until an input does (a plant
        that cannot tell is taken as always moving)."""
        return getattr(self.plant, "at_rest", False)

    def _schedule_advance(self):
        if not self.advance_period_us or self._advance_ev is not None:
            return
        tb, period, now = self.tb, self.advance_period_us, self.clock.now
        t = None
        if now == self._advance_at:
            # at the last tick's instant (from the tick itself): the first tick after
            # now is the one after it, unless both fall on the same half-cycle
            k = self._advance_k + 1
            t = tb.tick_time(period, k)
        if t is None or t <= now:
            k = tb.next_index(period)
            t = tb.tick_time(period, k)
        self._advance_k, self._advance_at = k, t
        self._advance_ev = self.clock.at(t, self._advance, "gpi plant advance")

    def _advance(self):
        """One tick of the plant advance.  While the plant is at rest there is none:
        its lines cannot change, so the ones latched at the last tick stay right, and
        the next input (``_wake``) starts the ticks again at the next grid point --
        the same instants as if they had run all along."""
        self._advance_ev = None
        self._sample()
        if not self._at_rest():
            self._schedule_advance()

    def _wake(self):
        """Something was handed to the plant: it may move, so the plant advance and
        the tracking A/D (if on) tick again."""
        self._schedule_advance()
        self._update_tracking()

    # --- what the logic sees of the plant --------------------------------------------
    def _sample(self):
        """Latch the null-detector lines (done in every event of the logic)."""
        self._sync()
        lines = self.plant.null_lines()
        if type(lines) is not tuple:        # a plant may hand out lists of numpy bools
            lines = tuple((bool(a), bool(b)) for a, b in lines)
        self._lines = lines
        return lines

    def null_lines(self):
        """The error lines as an I/O instruction sees them.

        With periodic advance events the lines are sampled in those events (every
        ADVANCE_PERIOD_US) and held in between, so what SKS 01 / OCP 06 observe
        changes only inside events -- the clock's contract that makes idle-loop
        skipping exact.  Without them the plant is read live."""
        if self.advance_period_us and self._lines is not None:
            return self._lines
        return self._sample()

    def any_error(self) -> bool:
        return any(a or b for a, b in self.null_lines())

    def error_word(self) -> int:
        return error_word(self.null_lines())

    # --- buffers ------------------------------------------------------------------------
    def write_buffer(self, axis: int, value: int) -> None:
        value &= POSITION_MASK
        old = self.buffers[axis]
        if value == old:
            return
        t = self._sync()
        self.buffers[axis] = value
        self.plant.set_buffer(axis, value, t)
        self._wake()
        for hook in self.buffer_hooks:
            hook(axis, old, value)

    def read_buffer(self, axis: int) -> int:
        return self.buffers[axis]

    # --- modes --------------------------------------------------------------------------
    def force_manual(self) -> None:
        """OCP 00 (and master clear): Manual mode now; the hand register is cleared
        by the DC level of Manual mode, so the hand motors stop."""
        t = self._sync()
        self.cc_requested = False
        self.clock.cancel(self._cc_ev)
        self._cc_ev = None
        was = self.computer_control
        self.computer_control = False
        if was:
            self.plant.set_computer_control(False, t)
            self._schedule_advance()
        self._clear_hand(t)
        self._update_tracking()

    def set_computer_control(self) -> None:
        """Computer Control mode now (OCP 02 in OUTPUT mode, or an admitting tick)."""
        self.cc_requested = False
        self.clock.cancel(self._cc_ev)
        self._cc_ev = None
        if not self.computer_control:
            t = self._sync()
            self.computer_control = True
            self.plant.set_computer_control(True, t)
            self._schedule_advance()
        self._update_tracking()

    def request_computer_control(self) -> None:
        """OCP 01: admit Computer Control at the next tick of the 20 cps clock on
        which no axis shows an error (tried again on every tick while requested)."""
        if self.computer_control or self.cc_requested:
            return
        self.cc_requested = True
        self._schedule_cc_tick()

    def _schedule_cc_tick(self):
        k = self.tb.next_index(self.cc_period_us)
        self._cc_ev = self.clock.at(self.tb.tick_time(self.cc_period_us, k),
                                    self._cc_tick, "gpi 20 cps clock")

    def _cc_tick(self):
        self._cc_ev = None
        if not self.cc_requested or self.computer_control:
            return
        if any(a or b for a, b in self._sample()):
            self._schedule_cc_tick()
        else:
            self.set_computer_control()

    def set_sad(self, on: bool) -> None:
        self.sad = bool(on)
        self._update_tracking()

    # --- hand register ------------------------------------------------------------------
    def load_hand(self, bits: int) -> bool:
        """OCP 06 in OUTPUT mode with AXIS 0: acts only in Computer Control mode."""
        if not self.computer_control:
            return False
        bits &= HAND_MASK
        if bits != self.hand:
            t = self._sync()
            self.hand = bits
            self.plant.set_hand(bits, t)
            self._schedule_advance()
        return True

    def _clear_hand(self, t):
        if self.hand:
            self.hand = 0
            self.plant.set_hand(0, t)
            self._schedule_advance()

    # --- hardware tracking A/D ------------------------------------------------------
    @property
    def tracking(self) -> bool:
        return not self.computer_control and not self.sad

    def _update_tracking(self):
        if self.tracking:
            if self._track_ev is None:
                k = self.tb.next_index(self.track_period_us)
                self._track_ev = self.clock.at(self.tb.tick_time(self.track_period_us, k),
                                               self._track_tick, "gpi tracking A/D")
        elif self._track_ev is not None:
            self.clock.cancel(self._track_ev)
            self._track_ev = None

    def _track_tick(self):
        """One count of the tracking A/D.  With the plant at rest and no error line
        set it would count nothing until an input, so it stops ticking until
        ``_wake`` (same instants: the ticks are phase-fixed)."""
        self._track_ev = None
        if not self.tracking:
            return
        lines = self._sample()
        for axis, (above, below) in enumerate(lines):
            v = self.buffers[axis]
            if above and v > 0:           # set point above position: count down
                self.write_buffer(axis, v - 1)
            elif below and v < POSITION_MASK:   # set point below: count up
                self.write_buffer(axis, v + 1)
        if self._at_rest() and not any(a or b for a, b in lines):
            return
        self._update_tracking()

    def shutdown(self):
        for ev in (self._track_ev, self._cc_ev, self._advance_ev):
            self.clock.cancel(ev)
        self._track_ev = self._cc_ev = self._advance_ev = None

    def status(self) -> str:
        mode = "CC" if self.computer_control else ("Manual*" if self.cc_requested else "Manual")
        bufs = " ".join(f"{n}={v:04o}" for n, v in zip(
            ("SP", "EP", "WP", "SR", "X", "Y", "Z"), self.buffers))
        return f"{mode} SAD={int(self.sad)} hand={self.hand:02o} {bufs}"
