"""Line printer on device '03: a 120-column printer fed two characters a word.

The protocol is the one Honeywell software uses (DAP-16's listing device 3) as Adrian
Wise's emulator models it: OCP '0103 starts a scan of the 120 print positions, each
OTA '0003 fills the next two (left byte first, 7-bit ASCII, 0 = blank); when all 120
are filled the line is printed.  OCP '1703 steps the paper one line, '1603 skips to
the next vertical-tab stop (every 3 lines), '1303 is a form feed.  SKS '0203 (not
busy), '0303 (no alarm) and '0403 (not shifting paper) test the printer.
Timing (choice, docs/emulator.md): printing a line keeps the printer busy 200 ms
(300 lines a minute); while busy, OTA is refused and SKS '0203 does not skip.
"""
from __future__ import annotations

from ..io import Device

COLUMNS = 120
LINE_TIME_US = 200_000.0
LINES_PER_PAGE = 66
VTAB = 3


class LinePrinter(Device):
    name = "line printer"
    addresses = (0o03,)
    mask_bit = 0o000004

    def __init__(self, line_time_us=LINE_TIME_US):
        self.line_time_us = line_time_us
        self.text = bytearray()
        self.path = None
        self.file = None
        self.written = 0                # bytes of text already in the file
        self.reset_state()

    def attach(self, bus):
        super().attach(bus)
        self.line_time = self.clock.us(self.line_time_us)

    def reset_state(self):
        self.scan = 0
        self.line = bytearray(b" " * COLUMNS)
        self.busy = False
        self.pending_newline = False
        self.line_number = 0

    def reset(self):
        super().reset()
        self.reset_state()

    def attach_file(self, path):
        """Print into ``path`` (emptied now; OSError leaves the printer as it was);
        each line reaches the file as it is printed."""
        f = open(path, "wb")
        if self.file is not None:
            self.file.close()
        self.path, self.file, self.written = path, f, 0
        self.text = bytearray()

    def flush(self):
        if self.file is not None:
            self.file.write(bytes(self.text[self.written:]))
            self.file.flush()
            self.written = len(self.text)

    @property
    def lines(self) -> list[str]:
        return bytes(self.text).decode("ascii", "replace").replace("\f", "").splitlines()

    # --- paper -------------------------------------------------------------------------
    def _newline(self):
        self.text += b"\n"
        self.line_number += 1
        if self.line_number >= LINES_PER_PAGE:
            self.line_number = 0
            self.text += b"\f"

    def _settle(self):
        if self.pending_newline:
            self.pending_newline = False
            self._newline()

    def _print_line(self):
        self.text += bytes(self.line).rstrip(b" ")
        self.pending_newline = True
        self.line[:] = b" " * COLUMNS
        self.busy = True
        self.start_timer(self.line_time, self._done, "LPT line")
        self.flush()

    def _done(self):
        self.busy = False

    # --- I/O instructions --------------------------------------------------------------
    def ocp(self, fn, dev):
        if fn == 0o01:                  # start scan
            self.scan = 0
        elif fn == 0o02:                # stop scan
            pass
        elif fn == 0o17:                # step one line
            self.text += b"\n"
            self.pending_newline = False
            self.line_number = (self.line_number + 1) % LINES_PER_PAGE
        elif fn == 0o16:                # skip to the next vertical-tab stop
            self._settle()
            while self.line_number % VTAB:
                self._newline()
        elif fn == 0o13:                # form feed
            self._settle()
            if self.line_number:
                self.line_number = 0
                self.text += b"\f"
        else:
            super().ocp(fn, dev)

    def sks(self, fn, dev):
        if fn == 0:
            return False                # "ready" is never shown (as AW)
        if fn == 0o02:
            return not self.busy
        if fn in (0o03, 0o04):
            return True
        return super().sks(fn, dev)

    def ota(self, fn, dev, a):
        if fn != 0:
            return super().ota(fn, dev, a)
        if self.busy:
            return False
        if self.scan < COLUMNS - 1:
            for i, ch in enumerate(((a >> 8) & 0o177, a & 0o177)):
                self.line[self.scan + i] = ch or 0o40
            self.scan += 2
        if self.scan >= COLUMNS:
            self._print_line()
        return True

    def status(self):
        return (f"{self.path or 'no file'}, {len(self.lines)} lines, "
                f"{'busy' if self.busy else 'idle'}, scan {self.scan}")
