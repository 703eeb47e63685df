"""The two-pass DAP-16 Mod 2 compatible assembler.

Pass 1 assigns locations, collects symbols, literal pools, entry names and the
symbols that are never defined (DAP gives each a cell after END).  Pass 2
re-runs the same statements with everything known and produces words, the
object tape, the listing and diagnostics.  As in the original, pass 2 uses
its own values (a forward reference in BSS or ORG moves what follows) while
symbols keep their pass-1 values; a definition whose value moved is flagged P.
"""
from __future__ import annotations

from dataclasses import dataclass

from . import listing as lst
from . import objtape as ot
from .cards import Card, read_cards
from .diagnostics import Diagnostic
from .constants import ConversionError, is_digits
from .expr import Value, evaluate
from .instructions import MachineOps
from .opcodes import (DDP116, IO, MACHINE_CONFIG, MACHINE_TITLE, MACHINES, MR, OPCODES,
                      PSEUDO_MACHINES, SHIFT)
from .pseudo import CONDITIONAL, PSEUDO_OPS, PseudoOps
from .symbols import EQU, EXT, LABEL, SET, UNDEF, Symbol, SymbolTable, TableOrder

COMMON_BASE = 0o37600
NO_OPERAND = {"ABS", "REL", "LOAD", "FIN", "MOR", "EJCT", "LIST", "NLST", "CF1", "CF3",
              "CF4", "CF5", "EXD", "LXD", "ELSE", "ENDC", "END"}
OPERAND_CLASSES = {MR, SHIFT, IO}
_LABEL_ENDS = frozenset("+-,=")     # a label stops at the first of these (flag F)


@dataclass
class Word:
    """One generated word.

    `item` is the 24-bit object-text item DAP writes; `value` is the word as it
    would sit in memory with the program loaded at 0 and the target in sector 0
    or the instruction's own sector (the loader decides the rest: links for
    off-sector MR references, relocation, external addresses).
    """

    location: int
    value: int
    item: int
    kind: str                     # "word" | "mr" | "dac"
    relocatable: bool = False     # location counter relocatable
    address: int | None = None    # 15-bit target (mr/dac)
    address_rel: bool = False     # target relocatable
    external: str | None = None
    file: str = ""
    line: int = 0


@dataclass
class Result:
    words: list[Word]
    symbols: dict[str, Symbol]
    entries: dict[str, tuple[int, bool]]        # entry name -> (value, relocatable)
    externals: list[str]
    calls: list[tuple[str, int, bool]]          # (name, location, address constant?)
    diagnostics: list[Diagnostic]
    listing: str
    object: bytes | None                        # None when there are errors
    flag_count: int
    start: tuple[int, bool] | None              # END operand; None: no start given
    size: int
    machine: str

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity == "error"]

    @property
    def warnings(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.severity == "warning"]

    @property
    def ok(self) -> bool:
        return not self.errors

    def memory(self) -> dict[int, int]:
        """location -> word (see Word.value for what that means)."""
        return {w.location: w.value for w in self.words}


class Assembler(PseudoOps, MachineOps):
    """Two passes over the cards; the statement handlers live in the mixins."""

    def __init__(self, sources: list[tuple[str, str]], machine: str = DDP116,
                 reloc_flags: bool = False, cross_reference: bool = False,
                 list_skipped: bool = True) -> None:
        if machine not in MACHINES:
            raise ValueError(f"unknown machine {machine!r}; choose from {', '.join(MACHINES)}")
        self.initial_machine = machine
        self.reloc_flags = reloc_flags
        self.cross_reference = cross_reference
        self.list_skipped = list_skipped
        self.cards: list[Card] = []
        self.file_ends: set[int] = set()
        for name, text in sources:
            self.cards.extend(read_cards(name, text))
            self.file_ends.add(len(self.cards))
        self.symtab = SymbolTable()
        self.pools: list[tuple[int, bool, list[int]]] = []
        self.pool_offsets: dict[int, dict[int, int]] = {}   # pass 2: value -> offset
        self.order = TableOrder()               # DAP's entry order (pools, undefined cells)
        self.entry_decls: list[tuple[str, str]] = []
        self.first_fin: int | None = None        # statement index of the first FIN
        self.first_literal: int | None = None    # ... of the first literal reference
        self.diagnostics: list[Diagnostic] = []
        numbered = [c for c in self.cards if c.kind != "deleted"]   # as DAP numbers them
        self.card_numbers = {id(c): i + 1 for i, c in enumerate(numbered)}

    # ------------------------------------------------------------------ driver
    def run(self) -> Result:
        self.pass_no = 1
        self._pass()
        self.pass_no = 2
        self._pass()
        return self._result()

    def _reset(self) -> None:
        self.loc = 0
        self.rel = False
        self.load_mode = False
        self.machine = self.initial_machine
        self.cond: list[tuple[bool, bool]] = []   # (enclosing active, this branch true)
        self.pool: dict[int, int] = {}
        self.pool_no = 0
        self.common_base = COMMON_BASE
        self.ended = False
        self.start: tuple[int, bool] | None = None
        self.lo: int | None = None
        self.hi: int | None = None
        if self.pass_no == 2:
            self.words: list[Word] = []
            self.calls: list[tuple[str, int, bool]] = []
            self.flag_count = 0
            self.listing = lst.Listing(self.reloc_flags)
            self.obj = ot.ObjectWriter()
            # DAP writes the entry blocks of one location in reverse order of declaration
            self.entries_at: dict[str, list[str]] = {}
            for name, local in reversed(self.entry_decls):
                self.entries_at.setdefault(local, []).append(name)
            self.entries: dict[str, tuple[int, bool]] = {}

    @property
    def active(self) -> bool:
        return not self.cond or all(a and b for a, b in self.cond)

    @property
    def p2(self) -> bool:
        return self.pass_no == 2

    def _pass(self) -> None:
        self._reset()
        after_end = None
        for idx, card in enumerate(self.cards):
            if self.ended:
                if card.kind != "blank" or after_end is None:
                    after_end = after_end or card
                continue
            self._statement(idx, card)
        if not self.ended:
            last = self.cards[-1] if self.cards else Card("<none>", 0, " " * 80)
            if self.p2:
                self._error_at(last, 1, "", "no END statement: DAP-16 would read past the end of "
                               "the tape")
            self._end(None, None)
        elif after_end is not None and self.p2:
            self.diagnostics.append(Diagnostic(after_end.file, after_end.line, 1, "warning",
                                               "text after END is not assembled"))

    # ---------------------------------------------------------- diagnostics
    def _error_at(self, card: Card, col: int, flag: str, message: str) -> None:
        self.diagnostics.append(Diagnostic(card.file, card.line, card.source_col(col),
                                           "error", message, flag))

    def flag(self, letter: str, col: int, message: str | None) -> None:
        """Raise DAP flag `letter` (several letters when the original prints several
        for one problem, e.g. CVC for a bad octal digit); message None = listing only."""
        if self.p2:
            self.line_msgs.append((letter, col, message))

    def _conversion_flags(self, e: ConversionError) -> None:
        self.flag(e.flag, 12, str(e))

    def warn(self, col: int, message: str) -> None:
        if self.p2:
            self.line_warnings.append((col, message))

    # ------------------------------------------------------- expression ctx
    @property
    def location(self) -> int:
        return self.loc

    @property
    def location_rel(self) -> bool:
        return self.rel

    def lookup(self, name: str) -> Symbol | None:
        return self.symtab.lookup(name)

    def expr(self, text: str, col: int = 12, address: bool = False,
             undefined_flag: str = "U") -> tuple[Value, bool]:
        """Evaluate; returns (value, had undefined symbols)."""
        ev = evaluate(text, self)
        if self.pass_no == 1:
            if address and ev.undefined:
                names = ev.undefined
                if ev.value.ext:                # only the symbols before the external
                    names = []
                    for name in ev.symbols:
                        sym = self.symtab.lookup(name)
                        if sym is not None and sym.ext:
                            break
                        if sym is None or not sym.defined:
                            names.append(name)
                self.order.reference(names, ev.value.value, shared=self.card.op != "DAC",
                                     external=bool(ev.value.ext))
            return ev.value, bool(ev.undefined)
        where = (self.card.file, self.card.line)
        for letter, msg in ev.messages:
            if letter:
                self.flag(letter, col, msg)
                continue
            sym = self.symtab.lookup(msg)          # a symbol reference, in scan order
            if sym is None or not sym.defined:
                self.flag(undefined_flag, col, f"undefined symbol {msg}")
                continue
            sym.refs.append(where)
            if sym.multiple:
                self.flag("M", col, f"symbol {msg} is defined more than once")
            if sym.kind == UNDEF:
                self.flag("U", col, f"undefined symbol {msg}")
        return ev.value, bool(ev.undefined)

    # ----------------------------------------------------------- emission
    def _track(self, loc: int, n: int = 1) -> None:
        if n <= 0:
            return
        lo, hi = loc, loc + n - 1
        self.lo = lo if self.lo is None else min(self.lo, lo)
        self.hi = hi if self.hi is None else max(self.hi, hi)

    def emit(self, value: int, item: int, kind: str, text: str, *, address: int | None = None,
             address_rel: bool = False, external: str | None = None) -> None:
        loc = self.loc & 0o77777
        if self.lo is None:                 # _track(loc), inline: once per word
            self.lo = self.hi = loc
        elif loc < self.lo:
            self.lo = loc
        elif loc > self.hi:
            self.hi = loc
        if self.pass_no == 2:
            self.words.append(Word(loc, value & 0xFFFF, item, kind, self.rel, address,
                                   address_rel, external, self.card.file, self.card.line))
            self.obj.item(loc, item)
            self.line_words.append((loc, text, address_rel))
        self.loc = (self.loc + 1) & 0o77777

    def emit_data(self, word: int) -> None:
        self.emit(word, ot.word_item(word), "word", lst.fmt_word(word))

    # ------------------------------------------------------------ labels
    def define(self, name: str, value: int, rel: bool, kind: str = LABEL,
               ext: str | None = None) -> None:
        if not name:
            return
        card = self.card
        if is_digits(name):
            self.flag("L", 1, f"{name!r}: a label made of digits is a number, not a symbol")
            return
        if not _LABEL_ENDS.isdisjoint(name):
            self.flag("F", 1, f"{name!r} is not a valid label")
            for i, c in enumerate(name):         # DAP keeps the part before the delimiter
                if c in "+-,=":
                    name = name[:i]
                    break
            if not name or is_digits(name):
                return
        where = (card.file, card.line)
        if self.pass_no == 1:
            sym = self.symtab.lookup(name)
            if sym is None or not sym.defined:
                self.order.define(name, ext=kind == EXT)
            self.symtab.define(name, value & 0o177777, rel, kind, where, ext)
            return
        sym = self.symtab.lookup(name)
        if sym is None:
            return
        if kind == SET:
            sym.value, sym.rel = value & 0o177777, rel
        elif sym.multiple:
            self.flag("M", 1, f"symbol {name} is defined more than once")
        elif sym.value != (value & 0o177777) and kind != EXT:
            self.flag("P", 1, f"{name} has a different value in pass 2 (phase error, or "
                      "redefined by SET)")
        if kind in (LABEL, EQU) and not sym.multiple:
            for ename in self.entries_at.get(name, ()):
                self.entries[ename] = (sym.value, sym.rel)
                self.obj.entry(ename, sym.value)

    def define_label(self) -> None:
        self.define(self.card.label, self.loc, self.rel)

    # --------------------------------------------------------- statements
    def _statement(self, idx: int, card: Card) -> None:
        self.card = card
        self.stmt_index = idx
        self.line_msgs: list[tuple[str, int, str]] = []
        self.line_warnings: list[tuple[int, str]] = []
        self.line_words: list[tuple[int, str, bool]] = []
        self.show_loc: int | None = None
        self.show_obj = ""
        self.extra_lines: list[lst.Line] = []
        self.eject_after = False
        op = card.op
        if card.kind == "deleted":
            if self.p2:
                for col, msg in card.notes:
                    self.diagnostics.append(Diagnostic(card.file, card.line,
                                                       card.source_col(col), "warning", msg))
            return
        if card.kind == "comment":
            if not self.active and not self.list_skipped:
                return
            self._finish(card)
            return
        if not self.active and not (card.kind == "statement"
                                    and (op in CONDITIONAL or op == "END")):
            if self.list_skipped and self.p2:
                self._finish(card, skipped=True)
            return
        for col, note in card.notes:
            self.warn(col, note)
        if card.kind == "blank":
            self.flag("O", 1, "blank line: DAP-16 assembles it as a zero word")
            self.warn(1, "blank lines are not allowed in DAP-16 source; this one became a zero "
                      "word at this location")
            self._unknown_op()
            self._finish(card)
            return
        opc = OPCODES.get(op)
        if not card.opfield_ok:
            self.flag("O", 6, f"operation field {card.text[5:10].strip()!r} is not a mnemonic "
                      "starting in column 6")
            self._unknown_op()
        elif op == "FAIL":
            self.flag("O", 6, "FAIL is not an operation of DAP-16 Mod 2 Rev C (nothing "
                      "assembled)")
        elif opc is not None:
            self._col13_trap(opc.cls in OPERAND_CLASSES)
            if self.machine not in opc.machines:
                self.flag("O", 6, f"{op} does not exist on the {MACHINE_TITLE[self.machine]} "
                          f"({MACHINE_CONFIG[self.machine]})")
            self.define_label()
            self._machine_op(opc)
        elif op in PSEUDO_OPS:
            self._col13_trap(op not in NO_OPERAND or op == "END")
            if op in PSEUDO_MACHINES and self.machine not in PSEUDO_MACHINES[op]:
                self.flag("O", 6, f"{op} does not exist on the {MACHINE_TITLE[self.machine]} "
                          f"({MACHINE_CONFIG[self.machine]})")
            getattr(self, "op_" + op)(idx)
        else:
            self.flag("O", 6, f"unknown operation {op!r}" if op else "missing operation")
            self._unknown_op()
        self._finish(card)

    def _col13_trap(self, wants_operand: bool) -> None:
        v = self.card.variable
        if wants_operand and v[:1] == " " and v.strip():
            col = 12 + len(v) - len(v.lstrip())
            self.warn(col, f"operand starts in column {col}; DAP-16 reads the variable field "
                      "only from column 12, so this text is a comment")

    def _finish(self, card: Card, skipped: bool = False) -> None:
        if not self.p2:
            return
        letters = ""
        seen = set()
        for letter, col, msg in self.line_msgs:
            letters += letter
            if msg is not None and (letter, col, msg) not in seen:
                seen.add((letter, col, msg))
                self._error_at(card, col, letter, msg)
        letters = letters[:4]
        self.flag_count += len(letters)
        for col, msg in self.line_warnings:
            self.diagnostics.append(Diagnostic(card.file, card.line, card.source_col(col),
                                               "warning", msg))
        number = self.card_numbers[id(card)]
        first_loc, first_obj, rel = (self.line_words[0] if self.line_words
                                     else (self.show_loc, self.show_obj, False))
        # under NLST flagged lines stay unlisted too (as the original); they still count
        self.listing.add(lst.Line(letters, number, None if skipped else first_loc,
                                  "" if skipped else first_obj, card.text.rstrip(), rel))
        for loc, text, r in self.line_words[1:]:
            self.listing.add(lst.Line("", None, loc, text, "", r))
        for line in self.extra_lines:
            self.listing.add(line)
        if self.eject_after:
            self.listing.eject()

    # ------------------------------------------------------------ result
    def _result(self) -> Result:
        symbols = [s for s in self.symtab.sorted()]
        trailer = lst.trailer(symbols, self.flag_count)
        if self.cross_reference:
            trailer += lst.cross_reference(symbols)
        text = self.listing.text(trailer)
        errors = any(d.severity == "error" for d in self.diagnostics)
        size = 0 if self.lo is None else self.hi - self.lo + 1
        externals = [s.ext for s in symbols if s.ext]
        return Result(words=self.words, symbols=dict(self.symtab.symbols), entries=self.entries,
                      externals=externals, calls=self.calls, diagnostics=self.diagnostics,
                      listing=text, object=None if errors else self.obj.tape(),
                      flag_count=self.flag_count, start=self.start, size=size,
                      machine=self.initial_machine)


def assemble(sources: list[tuple[str, str]], machine: str = DDP116, *,
             reloc_flags: bool = False, cross_reference: bool = False,
             list_skipped: bool = True) -> Result:
    """Assemble DAP-16 source files (name, text), concatenated as one program.

    Several files behave like several tapes separated by MOR.  `machine`
    is the initial configuration (ddp116 = CF1 by default); CFx statements in
    the source still switch it.
    """
    return Assembler(sources, machine, reloc_flags, cross_reference, list_skipped).run()
