"""Program labels for the console: a name where an address goes (``break OUT1``,
``e TTYX+3``), and ``LABEL+n`` where an address is shown (traces, disassembly).

The emulator knows no assembler: whoever loads a program (tools/boot) hands over the
name -> address table it has (every label of the sources, or the entry names of an
image); an empty table changes nothing.
"""
from __future__ import annotations

import bisect
import re

#: farthest an address is shown relative to the label below it (a data area or a
#: subroutine body; beyond this the bare octal address is clearer)
MAX_OFFSET = 0o200

_REF = re.compile(r"^([A-Za-z$.][A-Za-z0-9$.]*)\s*(?:([+-])\s*(\S+))?$")


class Symbols:
    def __init__(self, names: dict[str, int] | None = None):
        self.by_name: dict[str, int] = {}
        self.by_address: dict[int, str] = {}
        self._sorted: list[int] = []
        self.update(names or {})

    def update(self, names: dict[str, int]) -> None:
        for name, addr in names.items():
            self.by_name[name.upper()] = addr
            self.by_address.setdefault(addr, name.upper())
        self._sorted = sorted(self.by_address)

    def __bool__(self) -> bool:
        return bool(self.by_name)

    def resolve(self, text: str, number) -> int | None:
        """``NAME``, ``NAME+n`` or ``NAME-n`` (n parsed by ``number``) -> address;
        None when ``text`` is not of that form or names no label."""
        m = _REF.match(text.strip())
        if not m or m.group(1).upper() not in self.by_name:
            return None
        addr = self.by_name[m.group(1).upper()]
        if m.group(2):
            n = number(m.group(3))
            addr = addr + n if m.group(2) == "+" else addr - n
        return addr

    def describe(self, addr: int) -> str:
        """``LABEL`` or ``LABEL+n`` for the nearest label at or below, '' if none near."""
        i = bisect.bisect_right(self._sorted, addr) - 1
        if i < 0:
            return ""
        base = self._sorted[i]
        if addr - base > MAX_OFFSET:
            return ""
        name = self.by_address[base]
        return name if addr == base else f"{name}+{addr - base}"
