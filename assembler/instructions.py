"""Machine instructions and address fields (mixed into the Assembler).

Memory-reference words go to the object with their full 15-bit address; the
loader (not DAP) chooses sector bits and links, so nothing here desectorizes.
"""
from __future__ import annotations

from . import listing as lst
from . import objtape as ot
from .constants import ConversionError, literal_word
from .opcodes import GENERIC, MR, OPCODES, SHIFT, SKIP


def _mr_word(op6: int, address: int) -> int:
    """The word as loaded when the target is in sector 0 or the instruction's sector."""
    word = (op6 << 10) | (address & 0o777)
    return word | 0o1000 if address & 0o77000 else word


class MachineOps:
    def _unknown_op(self) -> None:
        """What the original does with an unknown or missing operation (and a blank
        line): assemble a PZE word, address from the variable field if any."""
        self.define_label()
        self._machine_op(OPCODES["PZE"], address_optional=True)

    # ---------------------------------------------------------- operands
    def _split_operand(self) -> tuple[str, list[str], bool]:
        """(address text, extra comma fields, is literal) from the variable field."""
        v = self.card.variable
        if v[:2] == "=A":
            text = v[:4]
            rest = v[4:].split(" ", 1)[0]
            return text, rest.split(",")[1:] if rest else [], True
        field_ = v.split(" ", 1)[0]
        parts = field_.split(",")
        return parts[0], parts[1:], field_.startswith("=")

    def _tag(self, extra: list[str]) -> int:
        if not extra:
            return 0
        t = extra[0]
        tag = 0
        if t == "1":
            tag = 1
        elif t != "":
            self.flag("T", 12, f"index tag {t!r}: the only index register is 1")
        if len(extra) > 1:
            self.flag("F", 12, "more than one index field")
        return tag

    def _literal(self, text: str) -> tuple[int, bool]:
        if self.pass_no == 1 and self.first_literal is None:
            self.first_literal = self.stmt_index
        try:
            w = literal_word(text[1:])
        except ConversionError as e:
            self._conversion_flags(e)
            w = e.words[0]
        if w not in self.pool:
            self.pool[w] = len(self.pool)
        if self.pass_no == 1:
            self.order.literal(self.pool_no, w, shared=self.card.op != "DAC")
            return 0, False
        if self.pool_no < len(self.pools):
            base, rel, values = self.pools[self.pool_no]
            offsets = self.pool_offsets.get(self.pool_no)
            if offsets is None:             # a dict, not values.index: pools can be long
                offsets = self.pool_offsets[self.pool_no] = {}
                for k, v in enumerate(values):
                    offsets.setdefault(v, k)
            if w in offsets:
                return base + offsets[w], rel
        self.flag("P", 12, "literal pool differs between passes")
        return 0, False

    def _address(self, empty_ok: bool = False, wide: bool = False):
        """Parse `[=lit | expr][,1]` -> (address, relocatable, external, tag)."""
        if not self.card.operand:
            if not empty_ok:
                self.flag("A", 12, f"{self.card.op} needs an address in column 12")
            return 0, False, None, 0
        text, extra, literal = self._split_operand()
        if literal:
            addr, rel = self._literal(text)
            return addr, rel, None, self._tag(extra)
        if not text:
            self.flag("F", 12, "missing address before ','")
            return 0, False, None, self._tag(extra)
        val, _ = self.expr(text, address=True)
        return val.value & (0o177777 if wide else 0o77777), val.rel, val.ext, self._tag(extra)

    # ------------------------------------------------------ machine ops
    def _machine_op(self, opc, address_optional: bool = False) -> None:
        card = self.card
        if opc.cls == MR:
            addr, rel, ext, tag = self._address(empty_ok=address_optional)
            if tag and opc.mnemonic in ("LDX", "STX"):
                # the original flags it but keeps the tag bit (STX ,1 becomes LDX)
                self.flag("T", 12, f"{opc.mnemonic} cannot be indexed (the tag bit is part of "
                          "its opcode)")
            op6 = opc.op6 | (card.indirect << 5) | (tag << 4)
            if self.load_mode and not ext and addr >= 0o1000 and (addr >> 9) != (self.loc >> 9):
                self.flag("S", 12, f"LOAD mode: address {addr:05o} is neither in sector 0 nor "
                          "in the current sector")
            self.emit(_mr_word(op6, addr), ot.mr_item(op6, addr, rel), "mr",
                      lst.fmt_mr(card.indirect, tag, opc.op6, addr), address=addr,
                      address_rel=rel, external=ext)
            if ext and self.p2:
                self.calls.append((ext, self.loc - 1, False))
                self.obj.call(ext, False)
            return
        if card.indirect:
            self.flag("I", 9, f"'*' (indirect) is not allowed on {opc.mnemonic}")
        if opc.cls in (GENERIC, SKIP):
            if card.operand:
                self.flag("A", 12, f"{opc.mnemonic} takes no operand")
            self.emit_data(opc.value)
            return
        if not card.operand:
            self.flag("A", 12, f"{opc.mnemonic} needs an operand in column 12")
            n = 0
        else:
            val, _ = self.expr(card.operand.split(",")[0])
            if val.rel:
                self.flag("R", 12, "a relocatable value cannot be a shift count or device")
            if val.ext:
                self.flag("E", 12, "an external symbol cannot be a shift count or device")
            n = val.value
        if opc.cls == SHIFT:
            word = opc.value | (-n & 0o77)
            self.emit(word, ot.word_item(word), "word", lst.fmt_shift(word))
        else:
            word = (opc.value + n) & 0xFFFF
            self.emit(word, ot.word_item(word), "word", lst.fmt_io(word, n))

