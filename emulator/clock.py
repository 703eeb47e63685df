"""Machine time: one clock in half-cycles, shared by the CPU, every device and the plant.

Time is an integer count of half memory cycles (the finest step of the Series 16
timing tables: TCA and shifts cost half cycles).  Nothing here reads the host clock.
Devices schedule callbacks on the event queue; the CPU runs freely until the next
event is due and then lets the clock dispatch it (the SIMH model).

Contract that makes idle-loop skipping exact: everything an I/O instruction can
observe on a device changes only inside an event callback or inside an I/O
instruction of the program itself.
"""
from __future__ import annotations

from heapq import heappop, heappush

NEVER = 1 << 62


class Event:
    """A callback due at ``time``; ``alive`` until it runs or is cancelled.

    The queue holds (time, seq, event) entries, compared as tuples; an entry whose
    seq is no longer its event's is dead.  That lets a device reuse one Event for
    every start of its timer (Device.start_timer): no object per start, and a
    cancelled start left in the queue never fires."""
    __slots__ = ("time", "seq", "callback", "alive", "name")

    def __init__(self, time, seq, callback, name):
        self.time = time
        self.seq = seq
        self.callback = callback
        self.alive = True
        self.name = name

    def __lt__(self, other):
        return (self.time, self.seq) < (other.time, other.seq)

    def __repr__(self):
        return f"Event({self.name or self.callback!r} @ {self.time})"


class Clock:
    """Event queue in machine time.  ``now`` is the current half-cycle count."""

    def __init__(self, cycle_us: float = 1.72):
        self.cycle_us = cycle_us
        self.now = 0
        self._queue: list[tuple[int, int, Event]] = []
        self._seq = 0           # scheduling order: events due at one time run in it
        self.next_time = NEVER
        # Counts every scheduling, cancelling and dispatching: the CPU's wait-loop
        # skip needs to know that nothing happened between two turns of a loop.
        self.changes = 0
        # Called with the new due time when an event earlier than every pending one
        # is scheduled; the CPU uses it to stop its inner loop in time.
        self.wake = lambda t: None
        # Called with its due time when the earliest pending event is cancelled (the
        # CPU need not stop for it).
        self.unwake = lambda t: None

    # --- conversions -------------------------------------------------------------
    @property
    def half_us(self) -> float:
        return self.cycle_us / 2.0

    def us(self, microseconds: float) -> int:
        """Half-cycles closest to a duration in microseconds (at least 1)."""
        return max(1, round(microseconds / self.half_us))

    def seconds(self, t: int | None = None) -> float:
        return (self.now if t is None else t) * self.half_us * 1e-6

    # --- scheduling ---------------------------------------------------------------
    def at(self, time: int, callback, name: str = "") -> Event:
        ev = Event(time, 0, callback, name)
        self.schedule(ev, time)
        return ev

    def after(self, delay: int, callback, name: str = "") -> Event:
        return self.at(self.now + delay, callback, name)

    def schedule(self, ev: Event, time: int) -> None:
        """(Re)schedule ``ev`` (not pending) at ``time``, or now if that is past."""
        if time < self.now:
            time = self.now
        seq = self._seq
        self._seq = seq + 1
        ev.time = time
        ev.seq = seq
        ev.alive = True
        self.changes += 1
        heappush(self._queue, (time, seq, ev))
        if time < self.next_time:
            self.next_time = time
            self.wake(time)

    def cancel(self, ev: Event | None) -> None:
        if ev is not None and ev.alive:
            ev.alive = False
            self.changes += 1
            t = ev.time
            if t == self.next_time:
                self._prune()
                if self.next_time != t:
                    self.unwake(t)

    def _prune(self):
        q = self._queue
        while q:
            time, seq, ev = q[0]
            if ev.alive and ev.seq == seq:
                self.next_time = time
                return
            heappop(q)
        self.next_time = NEVER

    def run_due(self) -> None:
        """Dispatch every event due at or before ``now``, in time order.

        Each callback runs with ``now`` set to its own due time, so a device that
        reschedules itself keeps its exact period however late the CPU noticed it.
        """
        q = self._queue
        current = self.now
        while q:
            time, seq, ev = q[0]
            if not (ev.alive and ev.seq == seq):
                heappop(q)                  # cancelled
            elif time <= current:
                heappop(q)
                ev.alive = False
                self.changes += 1
                self.now = time
                ev.callback()
            else:
                self.next_time = time
                break
        else:
            self.next_time = NEVER
        self.now = current

    def pending(self):
        return sorted(ev for _, seq, ev in self._queue if ev.alive and ev.seq == seq)
