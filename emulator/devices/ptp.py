"""Paper tape punch on device '02: 110 frames/s after a power-on warm-up.

A punch has a finite reel: when ``capacity`` frames have been punched it stays not
ready and says so once, instead of losing frames or growing without bound.
An attached file receives each frame as it is punched, so a run that is stopped
(Ctrl-C, SIGTERM, an error) keeps the tape punched so far.
"""
from __future__ import annotations

from pathlib import Path

from ..io import Device
from .tape import REEL_FRAMES

FRAMES_PER_SECOND = 110.0
WARMUP_S = 5.0            # AW's model of the punch motor start
CAPACITY = REEL_FRAMES    # frames on a reel


class PaperTapePunch(Device):
    name = "paper tape punch"
    addresses = (0o02,)
    mask_bit = 0o000100

    def __init__(self, rate=FRAMES_PER_SECOND, warmup_s=WARMUP_S, capacity=CAPACITY):
        self.rate = rate
        self.warmup_s = warmup_s
        self.capacity = capacity
        self.frames = bytearray()
        self.path: Path | None = None
        self.file = None                  # open file punched into, frame by frame
        self.full_reported = False
        self.reset_state()

    def attach(self, bus):
        super().attach(bus)
        self.frame_time = self.clock.us(1e6 / self.rate)
        self.warmup = self.clock.us(self.warmup_s * 1e6)

    def reset_state(self):
        self.power = False
        self.ready = False

    def reset(self):
        super().reset()
        self.reset_state()

    def attach_file(self, path) -> None:
        """Punch into ``path`` (emptied now); OSError leaves the punch as it was."""
        self.attach_stream(open(path, "wb", buffering=0), path)

    def attach_stream(self, f, path=None) -> None:
        """Punch into an open binary file (unbuffered: each frame reaches it at once)."""
        self.detach()
        self.file = f
        self.path = Path(path if path is not None else f.name)
        self.frames = bytearray()
        self.full_reported = False

    def detach(self) -> None:
        if self.file is not None:
            self.file.close()
        self.file = self.path = None

    def flush(self) -> None:
        if self.file is not None:
            self.file.flush()

    @property
    def full(self) -> bool:
        return len(self.frames) >= self.capacity

    def _set_ready(self, on):
        self.ready = on and not self.full
        self.bus.irq(self.mask_bit, self.ready)

    def _power_on(self):
        if not self.power:
            self.power = True
            self.start_timer(self.warmup, self._done, "PTP warm-up")

    def _done(self):
        if self.power:
            self._set_ready(True)

    def ocp(self, fn, dev):
        if fn == 0:
            self._power_on()
        elif fn == 1:
            self.power = False
            self.stop_timer()
            self._set_ready(False)
        else:
            super().ocp(fn, dev)

    def sks(self, fn, dev):
        if fn == 0:
            return self.ready
        if fn == 1:
            return self.power
        if fn == 4:
            return not self.ready
        return super().sks(fn, dev)

    def ota(self, fn, dev, a):
        if fn != 0:
            return super().ota(fn, dev, a)
        if not self.power:
            self._power_on()
            return False
        if self.full:
            if not self.full_reported:
                self.full_reported = True
                self.bus.warnings.append(f"paper tape punch: reel full after {len(self.frames)} frames")
            return False
        if not self.ready:
            return False
        self.frames.append(a & 0o377)
        if self.file is not None:
            self.file.write(bytes((a & 0o377,)))
        self._set_ready(False)
        self.start_timer(self.frame_time, self._done, "PTP frame")
        return True

    def status(self):
        return (f"{self.path or 'no file'}, {len(self.frames)} frames, power "
                f"{'on' if self.power else 'off'}, {'ready' if self.ready else 'not ready'}"
                f"{', FULL' if self.full else ''}")
