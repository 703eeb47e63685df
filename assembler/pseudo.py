"""The pseudo-operations, one method each (mixed into the Assembler).

Each `op_XXX(idx)` runs in both passes; pass 1 only needs locations and
symbols, so emission and flags are guarded by `self.p2` / `self.flag`.  The
behaviours follow DAP-16 Mod 2 Rev C as observed (research/dap16.md §5 and
the oracle tests), including its quirks.
"""
from __future__ import annotations

from . import listing as lst
from .constants import (ConversionError, bci_words, dbp_words, dec_words, hex_word, is_digits,
                        oct_word)
from .expr import SYMBOL_LENGTH, Value
from .opcodes import CONFIG_PSEUDO, OPCODES
from .symbols import COMMON, EQU, EXT, LABEL, SET, UNDEF, Symbol
from . import objtape as ot

CONTROL = {"ABS", "REL", "LOAD", "ORG", "END", "FIN", "MOR", "EJCT", "LIST", "NLST",
           "CF1", "CF3", "CF4", "CF5", "SETB", "EXD", "LXD"}
CONDITIONAL = {"IFP", "IFM", "IFZ", "IFN", "ELSE", "ENDC"}
DEFINITION = {"EQU", "SET"}
DATA = {"DAC", "XAC", "OCT", "DEC", "DBP", "HEX", "BCI", "VFD", "BSS", "BES", "BSZ"}
LINKAGE = {"SUBR", "ENT", "EXT", "CALL", "COMN", "SETC"}
PSEUDO_OPS = CONTROL | CONDITIONAL | DEFINITION | DATA | LINKAGE

EXT_LENGTH = 6          # external names keep 6 characters, ordinary symbols 4


def _signed16(v: int) -> int:
    v &= 0xFFFF
    return v - 0x10000 if v & 0x8000 else v


class PseudoOps:
    # ---------------------------------------------------- assembly control
    def _mode(self, rel: bool, load: bool = False) -> None:
        self.define_label()
        self.rel = rel
        self.load_mode = self.load_mode or load     # the original keeps checking after REL/ABS
        if self.p2:
            self.obj.mode(rel)

    def op_ABS(self, idx):
        self._mode(False)

    def op_REL(self, idx):
        self._mode(True)

    def op_LOAD(self, idx):
        self._mode(False, load=True)

    def _count(self, idx: int, op: str) -> int:
        """Operand of BSS/BES/BSZ/COMN: an absolute count (pass 2 uses its own value;
        a forward reference shows as P on the labels that move)."""
        if not self.card.operand:           # the original takes an empty field as 0
            return 0
        val, undef = self.expr(self.card.operand, undefined_flag="V")
        if val.rel:
            self.flag("R", 12, f"{op} count must be absolute")
        if val.ext:
            self.flag("E", 12, f"{op} count cannot be external")
        if val.value & 0xFFFF > 0o77777:
            self.flag("V", 12, f"{op} count '{val.value & 0xFFFF:o} is negative or beyond the "
                      "address space")
        return val.value & 0o77777

    def op_ORG(self, idx):
        self.define_label()
        val, undef = (self.expr(self.card.operand, undefined_flag="V") if self.card.operand
                      else (Value(), False))    # an empty field is ORG 0 in the original
        if val.value & 0xFFFF > 0o77777:
            self.flag("V", 12, f"ORG '{val.value & 0xFFFF:o} is beyond the 15-bit address "
                      f"space (it would wrap to '{val.value & 0o77777:o})")
        self.loc = val.value & 0o77777
        if self.p2:
            self.obj.origin(self.loc)

    def op_END(self, idx):
        if self.cond:
            self.flag("Z", 6, "END inside IFx ... ENDC: a conditional block is not closed")
        start = None
        if self.card.operand:
            val, undef = self.expr(self.card.operand, undefined_flag="V")
            if val.ext:
                self.flag("E", 12, "the start address cannot be external")
            start = (val.value & 0o77777, val.rel)
        self._end(start, idx)

    def _end(self, start, idx) -> None:
        self._dump_pool()
        if self.pass_no == 1:
            for name in self.order.undefined():         # DAP's table order, as the pools
                sym = self.symtab.lookup(name)
                if sym is None or not sym.defined:
                    self.symtab.symbols[name] = Symbol(name, self.loc, self.rel, UNDEF,
                                                       defs=[])
                    self._track(self.loc)
                    self.loc += 1
        else:
            for sym in sorted(self.symtab.symbols.values(), key=lambda s: s.value):
                if sym.kind == UNDEF:
                    # the original lists only names made of letters (IR2, 1F, X/2 got
                    # cells but no line)
                    if sym.name.isalpha():
                        self.extra_lines.append(lst.Line(sym.name, None, sym.value, "", ""))
                    self._track(self.loc)
                    self.loc += 1
            # the End block's start address is in the current mode: an absolute start
            # (or none, = absolute 0) in REL mode first switches the object to ABS
            switch = self.rel and not (start and start[1])
            self.start = start
            # The original writes the final-location block only when its symbol table
            # is not empty (literals live there too): observed, cause unknown.
            used = bool(self.symtab.symbols) or any(values for _, _, values in self.pools)
            self.obj.end(start[0] if start else 0, self.loc, switch, always_address=used)
        self.ended = True

    def _dump_pool(self) -> None:
        # values in address order: DAP's table order (symbols.TableOrder)
        if self.pass_no == 1:
            values = self.order.dump_pool(self.pool_no)
            self.pools.append((self.loc, self.rel, values))
        elif (self.pool_no < len(self.pools)
              and set(self.pools[self.pool_no][2]) == set(self.pool)):
            values = self.pools[self.pool_no][2]
        else:       # pass 2 differs (the FIN bug): reverse first use
            values = sorted(self.pool, key=self.pool.get, reverse=True)
        for w in values:
            self.emit_data(w)
        self.pool = {}
        self.pool_no += 1

    def op_FIN(self, idx):
        self.define_label()
        if self.pass_no == 1:
            if self.first_fin is None:
                self.first_fin = idx
        elif (idx == self.first_fin and self.first_literal is not None
              and self.first_literal > idx):
            # DAP-16 Mod 2 Rev C bug, observed: a first FIN before any literal gets the
            # later literals dumped here in pass 2 (P) and the references go wrong
            self.flag("P", 6, "FIN before the program's first literal: DAP-16 Mod 2 would "
                      "misplace the later literals here (phase error); remove this FIN")
        self._dump_pool()

    def op_MOR(self, idx):
        self.define_label()

    def op_EJCT(self, idx):
        if self.p2:
            self.eject_after = True

    def op_LIST(self, idx):
        if self.p2:
            self.listing.enabled = True

    def op_NLST(self, idx):
        if self.p2:
            self.listing.enabled = False

    def _config(self):
        self.machine = CONFIG_PSEUDO[self.card.op]

    op_CF1 = op_CF3 = op_CF4 = op_CF5 = lambda self, idx: self._config()

    def op_SETB(self, idx):
        val, _ = self.expr(self.card.operand, undefined_flag="V") if self.card.operand \
            else (Value(), False)
        if self.p2:
            self.obj.setb(val.value)

    def op_EXD(self, idx):
        if self.p2:
            self.obj.extended(True)

    def op_LXD(self, idx):
        if self.p2:
            self.obj.extended(False)

    # ------------------------------------------------------- conditionals
    def _if(self, idx, test) -> None:
        enclosing = self.active
        truth = False
        if enclosing:
            if not self.card.operand:       # the original takes an empty field as 0
                val = Value()
            else:
                val, _ = self.expr(self.card.operand, undefined_flag="V")
            truth = test(_signed16(val.value))
        self.cond.append((enclosing, truth))

    def op_IFP(self, idx):
        self._if(idx, lambda v: v >= 0)

    def op_IFM(self, idx):
        self._if(idx, lambda v: v < 0)

    def op_IFZ(self, idx):
        self._if(idx, lambda v: v == 0)

    def op_IFN(self, idx):
        self._if(idx, lambda v: v != 0)

    def op_ELSE(self, idx):
        if not self.cond:
            self.flag("Z", 6, "ELSE without IF")
            return
        enclosing, truth = self.cond[-1]
        self.cond[-1] = (enclosing, not truth)

    def op_ENDC(self, idx):
        if not self.cond:
            self.flag("Z", 6, "ENDC without IF")
            return
        self.cond.pop()

    # ---------------------------------------------------- symbol definition
    def _equate(self, idx, kind) -> None:
        card = self.card
        if not card.label:
            self.flag("L", 1, f"{card.op} needs a label")
        if not card.operand:                # the original takes an empty field as 0
            val, undef = Value(), False
        else:
            val, undef = self.expr(card.operand)
        if val.ext:
            self.flag("E", 12, f"{card.op} of an external symbol")
        v = val.value & 0o177777
        self.define(card.label, v, val.rel, kind)
        self.show_obj = lst.fmt_word(v)

    def op_EQU(self, idx):
        self._equate(idx, EQU)

    def op_SET(self, idx):
        self._equate(idx, SET)

    # ------------------------------------------------------ data generation
    def op_DAC(self, idx):
        self.define_label()
        card = self.card
        addr, rel, ext, tag = self._address(wide=True)     # DAC keeps 16 address bits
        item = ot.dac_item(card.indirect, bool(tag), addr, rel)
        value = ((card.indirect << 15) | (tag << 14) | addr) & 0xFFFF
        self.emit(value, item, "dac", lst.fmt_dac(card.indirect, tag, addr),
                  address=addr & 0o77777, address_rel=rel, external=ext)
        if ext and self.p2:
            self.calls.append((ext, self.loc - 1, True))
            self.obj.call(ext, True)

    def _external_name(self) -> str:
        name = self.card.operand.split(",")[0]
        for c in "+-":
            name = name.split(c)[0]
        if not name:
            self.flag("V", 12, f"{self.card.op} needs a name")
        return name[:EXT_LENGTH]

    def op_XAC(self, idx):
        self.define_label()
        name = self._external_name()
        if not name:
            return                          # the original generates nothing
        self.emit(0, ot.dac_item(False, False, 0, False), "dac", lst.fmt_dac(False, 0, 0),
                  address=0, external=name or None)
        if name and self.p2:
            self.calls.append((name, self.loc - 1, True))
            self.obj.call(name, True)

    def op_CALL(self, idx):
        self.define_label()
        name = self._external_name()
        jst = OPCODES["JST"].op6
        self.emit(jst << 10, ot.mr_item(jst, 0, False), "mr", lst.fmt_mr(False, 0, jst, 0),
                  address=0, external=name or None)
        if name and self.p2:
            self.calls.append((name, self.loc - 1, False))
            self.obj.call(name, False)

    def _list_items(self, convert) -> None:
        self.define_label()
        for item in self.card.operand.split(",") if self.card.operand else ["0"]:
            item = item or "0"              # the original takes an empty item as 0
            try:
                words = convert(item)
            except ConversionError as e:
                self._conversion_flags(e)
                words = e.words
            for w in words:
                self.emit_data(w)

    def op_OCT(self, idx):
        self._list_items(lambda s: [oct_word(s)])

    def op_HEX(self, idx):
        self._list_items(lambda s: [hex_word(s)])

    def _decimal_or_expression(self, item: str, convert, pad: int) -> list[int]:
        """DEC/DBP item: a number, or (as the original does) an expression when it
        starts with a letter -- a lone symbol is then flagged C, `Y+1` is not."""
        if is_digits(item[:1]) or item[:1] in "+-.":
            return convert(item)
        before = len(self.line_msgs)
        seen = {m[0] for m in self.line_msgs}
        val, _ = self.expr(item, undefined_flag="V")
        if not any(c in item for c in "+-"):
            self.flag("C", 12, f"{item!r}: a symbol where a decimal number belongs")
        # observed: a second such item adds no letters already on the line (DEC A,B: VC)
        self.line_msgs[before:] = [m for m in self.line_msgs[before:]
                                   if m[0] not in seen or m[0] not in "VC"]
        return [val.value & 0xFFFF] + [0] * pad

    def op_DEC(self, idx):
        self._list_items(lambda item: self._decimal_or_expression(item, dec_words, 0))

    def op_DBP(self, idx):
        # the original puts double-precision constants at an even address (DLD/DST
        # need one); the skipped word is left unloaded
        if self.loc & 1:
            self.loc += 1
            if self.p2:
                self.obj.origin(self.loc)     # like an ORG, as the original's blocks show
        self._list_items(lambda item: self._decimal_or_expression(item, dbp_words, 1))

    def op_BCI(self, idx):
        self.define_label()
        try:
            words, _ = bci_words(self.card.variable)
        except ConversionError as e:
            self._conversion_flags(e)
            words = e.words
        for w in words:
            self.emit_data(w)

    def op_VFD(self, idx):
        self.define_label()
        parts = self.card.operand.split(",") if self.card.operand else []
        if not parts or len(parts) % 2:
            self.flag("V", 12, "VFD needs width,value pairs")
        word = total = 0
        for i in range(0, len(parts) - 1, 2):
            w_text, v_text = parts[i], parts[i + 1]
            if not is_digits(w_text):
                self.flag("V", 12, f"VFD width {w_text!r} must be a decimal number "
                          "(type letters are not supported)")
                continue
            width = int(w_text) if len(w_text) <= 3 else 999   # any width over 16 is flagged
            val, _ = self.expr(v_text) if v_text else (Value(), False)
            if total + width > 16:
                self.flag("C", 12, "VFD fields exceed 16 bits")
                break
            total += width
            word = (word << width) | (val.value & ((1 << width) - 1))
        word = (word << (16 - total)) & 0xFFFF
        self.emit_data(word)

    def op_BSS(self, idx):
        n = self._count(idx, "BSS")
        self.define_label()
        self._reserve(n)

    def op_BES(self, idx):
        n = self._count(idx, "BES")
        self._reserve(n)
        self.show_loc = self.loc             # listed with the address after the block
        self.define_label()

    def _reserve(self, n: int) -> None:
        if self.loc + n > 0o100000:
            self.flag("V", 12, f"{self.card.op} of {n} words from '{self.loc:o} runs past "
                      "'77777")
        self.show_loc = self.loc
        self._track(self.loc, n)
        self.loc = (self.loc + n) & 0o77777
        if self.p2:
            self.obj.origin(self.loc)

    def op_BSZ(self, idx):
        n = self._count(idx, "BSZ")
        self.define_label()
        for _ in range(n):
            self.emit_data(0)
        del self.line_words[1:]

    # ------------------------------------------------------------ linkage
    def op_SUBR(self, idx):
        parts = self.card.operand.split(",") if self.card.operand else []
        if not parts or not parts[0]:
            self.flag("V", 12, f"{self.card.op} needs an entry name")
            return
        if len(parts) > 2:
            self.flag("F", 12, f"{self.card.op} takes name[,local]")
        name = parts[0][:EXT_LENGTH]
        local = (parts[1] if len(parts) > 1 and parts[1] else parts[0])[:SYMBOL_LENGTH]
        if self.pass_no == 1:
            self.entry_decls.append((name, local))
        else:
            self.obj.subprogram_name(name)
            sym = self.symtab.lookup(local)
            if sym is None or sym.kind == UNDEF:
                self.flag("U", 12, f"entry {name}: {local} is never defined")
            elif sym.multiple:
                self.flag("M", 12, f"entry {name}: {local} is defined more than once")
            elif sym.kind not in (LABEL, EQU):
                self.flag("E", 12, f"entry {name}: {local} is not a location")

    op_ENT = op_SUBR

    def op_EXT(self, idx):
        self.define_label()
        operand = self.card.operand
        if not operand:
            self.flag("V", 12, "EXT needs a symbol")
            return
        if "," in operand:
            self.flag("V", 12, "EXT declares one symbol per statement (nothing declared)")
            return
        if self.loc:
            self.flag("E", 6, "EXT after the location counter has moved: DAP-16 Mod 2 wants "
                      "its EXTs first (declared anyway)")
        self.define(operand[:SYMBOL_LENGTH], 0, False, EXT, ext=operand[:EXT_LENGTH])

    def op_COMN(self, idx):
        if not self.card.label:
            self.flag("L", 1, "COMN needs a label")
        n = self._count(idx, "COMN")
        self.common_base = (self.common_base - n) & 0o77777
        self.define(self.card.label, self.common_base, False, COMMON)
        self.show_obj = lst.fmt_word(self.common_base)

    def op_SETC(self, idx):
        self.define_label()
        if not self.card.operand:           # the original accepts it (base 0)
            self.common_base = 0
            return
        val, undef = self.expr(self.card.operand, undefined_flag="V")
        self.common_base = val.value & 0o77777

