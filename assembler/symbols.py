"""Symbol table with DAP-16's rules: 4 significant characters, one definition.

A symbol defined twice stays defined with its first value but is marked
multiple, so every line that defines or uses it can be flagged M (as DAP
does).  SET symbols may be redefined freely.  Externals keep their full
(up to 6 character) name for the object tape; common symbols are absolute.
"""
from __future__ import annotations

import heapq
from dataclasses import dataclass, field

LABEL = "label"      # location-field label (or ORG/BES/COMN label)
EQU = "equ"
SET = "set"
EXT = "ext"
COMMON = "common"
UNDEF = "undef"      # never defined: DAP gives it a cell after END


@dataclass
class Symbol:
    name: str
    value: int = 0
    rel: bool = False
    kind: str = LABEL
    ext: str | None = None
    defined: bool = True
    multiple: bool = False
    defs: list[tuple[str, int]] = field(default_factory=list)   # (file, line)
    refs: list[tuple[str, int]] = field(default_factory=list)

    @property
    def display(self) -> str:
        """Name as the symbol table prints it: externals with all 6 characters."""
        return self.ext or self.name

    @property
    def suffix(self) -> str:
        """Symbol-table suffix as DAP prints it: blank rel, A abs, E external."""
        if self.ext:
            return "E"
        return " " if self.rel else "A"


class SymbolTable:
    def __init__(self) -> None:
        self.symbols: dict[str, Symbol] = {}

    def lookup(self, name: str) -> Symbol | None:
        return self.symbols.get(name)

    def define(self, name: str, value: int, rel: bool, kind: str, where: tuple[str, int],
               ext: str | None = None) -> Symbol:
        """Define (pass 1).  A second non-SET definition marks the symbol multiple."""
        sym = self.symbols.get(name)
        if sym is None or not sym.defined:
            sym = Symbol(name, value, rel, kind, ext)
            self.symbols[name] = sym
        elif kind == SET:
            # as the original: SET redefines any symbol (an earlier EQU or label then
            # shows P in pass 2); a definition after a SET is M
            sym.value, sym.rel, sym.kind = value, rel, SET
        elif sym.value != value:
            # the same value again is accepted, even abs vs rel (as the original)
            sym.multiple = True
        sym.defs.append(where)
        return sym

    def sorted(self) -> list[Symbol]:
        """Symbols in DAP's symbol-table order (character code)."""
        return sorted(self.symbols.values(), key=lambda s: s.display)


class TableOrder:
    """Where DAP-16 Mod 2 keeps its table entries, for the order of literal pools and
    of undefined-symbol cells (pass 1 only; our SymbolTable keeps the values).

    Read from the tape (the routines at '1550, '2517, '2444, '2471) and checked on
    the running original: the table is an array of 3-word entries growing down
    from '37777.  Literals, forward references of address fields and defined
    symbols are all entries.  MR instructions share one literal entry per value
    (and pool) and one reference entry per symbol and offset; a DAC (`DAC X`,
    `DAC =5`) or a field with several undefined symbols makes a new entry each
    time.  A new entry goes into the hole nearest the head (the newest end) if
    there is one, else at a new head; only EXT always takes a new head.
    Defining a symbol deletes all the reference entries of its name and puts
    the definition in the nearest hole: the others stay holes, and later
    literals fill them, behind older literals.  FIN and END give the literals
    addresses in table order from the head (each is then re-entered as defined,
    into the nearest hole, and its other entries become holes); END then gives
    the undefined symbols their cells the same way.  Without holes this is the
    reverse of first use.
    """

    def __init__(self) -> None:
        self.slots: list[tuple | None] = []     # oldest (highest address) first; None = hole
        # indexes that keep every operation near constant time (4,000 literals took
        # seconds with list scans): holes as a max-heap of positions (stale ones are
        # skipped), entry -> positions, name -> positions of its references, and
        # pool -> positions of its literals
        self._holes: list[int] = []
        self._at: dict[tuple, set[int]] = {}
        self._refs: dict[str, set[int]] = {}
        self._lits: dict[int, set[int]] = {}

    def _keys(self, e: tuple):
        yield self._at, e
        if e[0] == "lit":
            yield self._at, e[:3]
            yield self._lits, e[1]
        elif e[0] in ("ref", "dac"):
            yield self._refs, e[1]

    def _set(self, i: int, entry: tuple | None) -> None:
        old = self.slots[i]
        if old is not None:
            for index, key in self._keys(old):
                index[key].discard(i)
        self.slots[i] = entry
        if entry is None:
            heapq.heappush(self._holes, -i)
        else:
            for index, key in self._keys(entry):
                index.setdefault(key, set()).add(i)

    def _put(self, entry: tuple, hole: bool = True) -> None:
        while hole and self._holes:
            i = -heapq.heappop(self._holes)
            if self.slots[i] is None:
                self._set(i, entry)
                return
        self.slots.append(None)
        self._set(len(self.slots) - 1, entry)

    def _has(self, entry: tuple) -> bool:
        return bool(self._at.get(entry))

    def literal(self, pool: int, value: int, shared: bool = True) -> None:
        """A literal in an MR instruction (shared per value) or a DAC (a new entry
        each time, as DAC references)."""
        entry = ("lit", pool, value, shared)
        if not shared or not self._has(entry):
            self._put(entry)

    def reference(self, names: list[str], offset: int, shared: bool,
                  external: bool = False) -> None:
        """Undefined symbols of one address field (in scan order; with an external
        term, those before it: the original stops there and never enters the first)."""
        if external:
            for name in names[1:]:
                self._put(("dac", name))
            return
        if len(names) == 1 and shared:
            entry = ("ref", names[0], offset & 0xFFFF)
            if not self._has(entry):
                self._put(entry)
            return
        # DAC, or several undefined symbols: a new entry each time, and the
        # original enters the first symbol of the expression last
        for name in names[1:] + names[:1]:
            self._put(("dac", name))

    def define(self, name: str, ext: bool = False) -> None:
        """A new definition of `name` (not a redefinition)."""
        if ext:
            self._put(("sym", name), hole=False)
            return
        self._drop_refs(name)
        self._put(("sym", name))

    def _drop_refs(self, name: str) -> None:
        for i in list(self._refs.get(name, ())):
            self._set(i, None)

    def dump_pool(self, pool: int) -> list[int]:
        """FIN/END: the pool's values in address order."""
        values = []
        for i in sorted(self._lits.get(pool, ()), reverse=True):
            e = self.slots[i]
            if e is None or e[0] != "lit":
                continue                                # an earlier value's DAC entry
            values.append(e[2])
            for j in list(self._at[e[:3]]):             # its other (DAC) entries go too
                self._set(j, None)
            self._put(("deflit", pool, e[2]))
        return values

    def undefined(self) -> list[str]:
        """END: the undefined symbols in the order of their cells."""
        names = []
        for i in range(len(self.slots) - 1, -1, -1):
            e = self.slots[i]
            if e is not None and e[0] in ("ref", "dac"):
                names.append(e[1])
                self._drop_refs(e[1])
                self._put(("sym", e[1]))
        return names
