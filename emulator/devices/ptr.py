"""High-speed paper tape reader on device '01.

OCP '0001 starts tape motion, OCP '0101 stops it.  While moving, a frame comes under
the read head every character time; it waits in the buffer until the program takes
it with INA, and a frame already read is kept across a stop and a restart (loaders
stop the reader after every frame).  Speed: 300 frames/s (choice: the reader of the
DDP-116 era is undocumented, see docs/emulator.md).
"""
from __future__ import annotations

from ..io import Device
from .tape import TapeImage

FRAMES_PER_SECOND = 300.0


class PaperTapeReader(Device):
    name = "paper tape reader"
    addresses = (0o01,)
    mask_bit = 0o000200

    def __init__(self, rate: float = FRAMES_PER_SECOND):
        self.rate = rate
        self.tape: TapeImage | None = None
        self.pending_mount = None       # (path, ascii): opened when the reader starts
        self.reads_past_end = 0
        #: called after an OCP stops the tape (a host watching the reader, e.g. boot
        #: waiting for the loader to finish reading)
        self.on_stop = None
        self.reset_state()

    def attach(self, bus):
        super().attach(bus)
        self.frame_time = self.clock.us(1e6 / self.rate)

    def reset_state(self):
        self.moving = False
        self.ready = False
        self.buffer = 0

    def reset(self):
        super().reset()
        self.reset_state()

    # --- host side ---------------------------------------------------------------------
    def mount(self, tape: TapeImage | None) -> None:
        self.tape = tape
        self.pending_mount = None
        self.reads_past_end = 0

    def mount_file(self, path, ascii_mode=False, lazy=True) -> None:
        """Mount a file; with ``lazy`` it is opened from its start when the program
        next starts the reader (how a second assembler pass re-reads a tape)."""
        if lazy:
            self.tape = None
            self.pending_mount = (path, ascii_mode)
        else:
            self.mount(TapeImage.from_file(path, ascii_mode))
        self.reads_past_end = 0

    @property
    def at_end(self) -> bool:
        return self.tape is None or self.tape.at_end

    # --- motion ------------------------------------------------------------------------
    def _advance(self):
        if self.moving and not self.ready and not self.timer_running:
            self.start_timer(self.frame_time, self._frame, "PTR frame")

    def _frame(self):
        if not self.moving or self.tape is None:
            return
        ch = self.tape.read()
        if ch is None:
            self.reads_past_end += 1      # tape ran out: nothing will ever be ready
            return
        self.buffer = ch
        self.ready = True
        self.bus.irq(self.mask_bit, True)

    def ocp(self, fn, dev):
        if fn == 0:
            if self.pending_mount is not None:
                path, ascii_mode = self.pending_mount
                try:
                    self.mount(TapeImage.from_file(path, ascii_mode))
                except ValueError as e:         # gone or grown since it was mounted
                    self.mount(TapeImage(b"", str(path)))
                    self.bus.warnings.append(f"paper tape reader: {e}")
            self.moving = True
            self._advance()
        elif fn == 1:
            self.moving = False
            self.stop_timer()
            if self.on_stop is not None:
                self.on_stop()
        else:
            super().ocp(fn, dev)

    def sks(self, fn, dev):
        if fn == 0:
            return self.ready
        if fn == 4:
            return not self.ready
        return super().sks(fn, dev)

    def ina(self, fn, dev):
        if fn != 0:
            return super().ina(fn, dev)
        if not self.ready:
            return None
        self.ready = False
        self.bus.irq(self.mask_bit, False)
        self._advance()
        return self.buffer

    def status(self):
        if self.tape is None:
            where = "no tape" if self.pending_mount is None else f"{self.pending_mount[0]} (not yet opened)"
        else:
            where = f"{self.tape.name or 'tape'} frame {self.tape.pos}/{len(self.tape.frames)}"
        return f"{where}, {'moving' if self.moving else 'stopped'}, {'ready' if self.ready else 'not ready'}"
