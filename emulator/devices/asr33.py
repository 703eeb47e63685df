"""ASR-33 teletype on device '04: keyboard, printer, 10 characters per second.

The keyboard and the printer share the teletype's line, as on the Series 16: every
key typed goes to the printer as well as to the interface, so the ASR prints what is
typed (local copy) and a program never echoes.  Input mode (OCP '0004) delivers keys
to the program, output mode (OCP '0104) prints what the program sends.  A character
takes one character time on the line either way, 11 bits at 110 baud = 100 ms of
machine time; while a key's copy is printing the printer is busy, and the program's
next character waits for it.  Keys come from the host as a queue (the keyboard, or a
script standing for the ASR's reader) and one is typed each time the line is free in
input mode, so a host that types faster than the machine reads loses nothing; a key
the interface misses because the program selected output mode while it was being
typed is sent again, without a second copy, at the next input mode (choices,
docs/emulator.md).
"""
from __future__ import annotations

from collections import deque

from ..io import Device

CHAR_TIME_US = 100_000.0
XOFF = 0o023


def six_bit_to_ascii(a: int) -> int:
    """OTA '0204: bits '077 and '200 from A, bit '100 = NOT bit '040."""
    return (a & 0o277) | (0 if a & 0o040 else 0o100)


class ASR33(Device):
    name = "ASR-33 teletype"
    addresses = (0o04,)
    mask_bit = 0o000040

    def __init__(self, char_time_us: float = CHAR_TIME_US):
        self.char_time_us = char_time_us
        self.keys: deque[int] = deque()
        self.printed = bytearray()        # everything printed, 7-bit ASCII
        self.on_print = None              # callback(char) for a live terminal
        self.reset_state()

    def reset_state(self):
        self.output_mode = False
        self.ready = False
        self.busy = False                 # the line carries a character (program's or key's)
        self.buffer = 0
        self.key_on_line = None           # the key being typed: printed, not yet received
        self.held = None                  # a key the interface missed (output mode)

    def reset(self):
        super().reset()
        self.reset_state()

    def attach(self, bus):
        super().attach(bus)
        self.char_time = self.clock.us(self.char_time_us)

    @property
    def keys_pending(self) -> bool:
        """A key typed but not yet read by the program (queued, on the line, held or
        waiting in the buffer)."""
        return (bool(self.keys) or self.key_on_line is not None or self.held is not None
                or (self.ready and not self.output_mode))

    # --- host side ---------------------------------------------------------------------
    def type(self, text: str | bytes) -> None:
        """Queue keys as typed on the keyboard (upper case, bit 8 set)."""
        data = text.encode("ascii", "replace") if isinstance(text, str) else text
        for ch in data:
            ch &= 0o177
            if ch == 0o12:
                ch = 0o15               # the ASR keyboard has RETURN, not newline
            if 0o141 <= ch <= 0o172:
                ch -= 0o40
            self.keys.append(ch | 0o200)
        self._want_input()

    def _want_input(self):
        """Type the next key if the line is free in input mode and no key is unread;
        a held key goes first, without a second copy."""
        if self.output_mode or self.busy or self.ready:
            return
        if self.held is not None:
            self.key_on_line, self.held = self.held, None
        elif self.keys:
            self.key_on_line = self.keys.popleft()
            self._print(self.key_on_line)    # the local copy
        else:
            return
        self.busy = True
        self.start_timer(self.char_time, self._key_received, "ASR key")

    def _key_received(self):
        self.busy = False
        ch, self.key_on_line = self.key_on_line, None
        if self.output_mode:              # the interface was not listening: the key
            self.held = ch                # is sent again at the next input mode
        else:
            self.buffer = ch
        self._set_ready(True)             # a key, or the printer free for output

    def _print(self, ch):
        ch &= 0o177
        self.printed.append(ch)
        if self.on_print:
            self.on_print(ch)

    def _set_ready(self, on):
        self.ready = on
        self.bus.irq(self.mask_bit, on)

    def _output_done(self):
        self.busy = False
        if self.output_mode:
            self._set_ready(True)
        else:
            self._want_input()

    # --- I/O instructions --------------------------------------------------------------
    def ocp(self, fn, dev):
        if fn == 0:                       # input mode (a no-op in input mode, as SIMH)
            if self.output_mode:
                self.output_mode = False
                self._set_ready(False)
            self._want_input()
        elif fn == 1:                     # output mode: ready at once if the line is free
            if not self.output_mode and self.ready:
                self.held = self.buffer   # a key not read yet: sent again later
            self.output_mode = True
            self._set_ready(not self.busy)
        else:
            super().ocp(fn, dev)

    def sks(self, fn, dev):
        if fn == 0:
            return self.ready
        if fn == 1:
            return not self.busy
        if fn == 4:
            return not self.ready
        if fn == 5:                        # AW: input mode, ready, and the char is X-OFF
            return (not self.output_mode and self.ready and (self.buffer & 0o177) == XOFF)
        return super().sks(fn, dev)

    def ina(self, fn, dev):
        if fn not in (0, 2):
            return super().ina(fn, dev)
        if self.output_mode or not self.ready:
            return None
        ch = self.buffer
        self._set_ready(False)
        self._want_input()
        return ch & 0o77 if fn == 2 else ch

    def ota(self, fn, dev, a):
        if fn not in (0, 2):
            return super().ota(fn, dev, a)
        if not self.output_mode or not self.ready:
            return False
        ch = (a & 0o377) if fn == 0 else six_bit_to_ascii(a)
        self._print(ch)
        self._set_ready(False)
        self.busy = True
        self.start_timer(self.char_time, self._output_done, "ASR print")
        return True

    def status(self):
        return (f"{'output' if self.output_mode else 'input'} mode, "
                f"{'ready' if self.ready else 'not ready'}{', busy' if self.busy else ''}, "
                f"{len(self.keys)} key(s) queued"
                + (", a key held" if self.held is not None else ""))
