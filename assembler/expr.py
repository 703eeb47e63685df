"""Variable-field expressions with DAP-16's rules.

Only binary/unary + and - exist; `*` is not an operator, and `/` and brackets
are symbol characters (the original takes `X/2` as the undefined symbol X/2).  A term is a decimal number, 'octal, $hex, `*` (location
counter), `**` (zero, "filled in at run time") or a symbol (4 significant
characters).  Relocation is counted: abs+-abs=abs, rel+-abs=rel, rel-rel=abs,
rel+rel is an R error; an external may not be combined with anything (E).
"""
from __future__ import annotations

from dataclasses import dataclass, field

SYMBOL_LENGTH = 4
OCTAL_DIGITS = frozenset("01234567")
DEC_DIGITS = frozenset("0123456789")
HEX_DIGITS = frozenset("0123456789ABCDEF")


@dataclass
class Value:
    """An expression's value: integer, relocatable or not, or an external."""

    value: int = 0
    rel: bool = False
    ext: str | None = None     # external name (6 chars) if the term is an EXT


@dataclass
class Evaluation:
    value: Value
    flags: str = ""                                      # DAP flag letters raised
    # (flag, text) in scan order; ("", name) marks a symbol reference
    messages: list[tuple[str, str]] = field(default_factory=list)
    undefined: list[str] = field(default_factory=list)   # symbols not (yet) defined
    symbols: list[str] = field(default_factory=list)     # every symbol referenced

    def flag(self, letter: str, text: str) -> None:
        if letter not in self.flags:
            self.flags += letter
        self.messages.append((letter, text))


def parse_number(term: str, ev: Evaluation) -> int | str | None:
    """Value of a numeric term; None if the term is a symbol.

    As the original: a bad digit after ' or $ gives one C per bad character and
    the rest of the term is then taken as a symbol (returned as a str); a
    decimal number above 32767 gives C and the value '100000.
    """
    first = term[0]
    if first in "'$":
        digits = term[1:]
        valid = OCTAL_DIGITS if first == "'" else HEX_DIGITS
        if not digits:
            ev.flag("A", f"{first!r} without digits")
            return 0
        bad = sum(1 for c in digits if c not in valid)
        if bad:
            for _ in range(bad):
                ev.flag("C", f"bad {'octal' if first == chr(39) else 'hexadecimal'} number "
                        f"{term!r}")
            return digits
        n = int(digits, 8 if first == "'" else 16)
        if n > 0o177777:
            ev.flag("C", f"constant {term} does not fit in 16 bits (truncated)")
            n &= 0o177777
        return n
    if all(c in DEC_DIGITS for c in term):
        n = int(term) if len(term) <= 6 else 32768      # int() of thousands of digits is slow
        if n > 32767:
            ev.flag("C", f"decimal constant {term} is above 32767 (DAP makes it '100000)")
            n = 0o100000
        return n
    return None


def evaluate(text: str, ctx) -> Evaluation:
    """Evaluate `text` (no blanks, no commas) against `ctx`, left to right.

    `ctx` provides `location` (int), `location_rel` (bool) and
    `lookup(name) -> Symbol | None`; a Symbol has `value`, `rel`, `ext`.
    Undefined symbols count as absolute 0 and are reported in `undefined`.
    Flags come in the order the original raises them (e.g. UFA for ``A*``).
    As observed: signs combine (``1+-2`` is -1), a trailing operator gives A,
    and a ``*`` after a term gives F and then acts as a minus (``X*2`` is X-2).
    """
    ev = Evaluation(Value())
    total = reloc = ext_terms = nterms = 0
    sign = 1
    expecting = True            # a term may start here
    i, n = 0, len(text)

    def add(sgn: int, term: str) -> None:
        nonlocal total, reloc, ext_terms, nterms
        nterms += 1
        if term == "*":
            total += sgn * ctx.location
            reloc += sgn if ctx.location_rel else 0
            return
        if term == "**":
            return
        num = parse_number(term, ev)
        if isinstance(num, int):
            total += sgn * num
            return
        if isinstance(num, str):
            term = num                   # bad number: DAP takes the rest as a symbol
        if "=" in term:
            ev.flag("F", f"{term!r} is not a term")
            return
        name = term[:SYMBOL_LENGTH]
        ev.symbols.append(name)
        ev.messages.append(("", name))   # keeps symbol flags (U, M) in scan order
        sym = ctx.lookup(name)
        if sym is None or not sym.defined:
            ev.undefined.append(name)
            return
        if sym.ext:
            ext_terms += 1
            ev.value.ext = sym.ext
            return
        total += sgn * sym.value
        if sym.rel:
            reloc += sgn

    while i < n:
        c = text[i]
        if c in "+-":
            if expecting:
                sign = -sign if c == "-" else sign
            else:
                sign = -1 if c == "-" else 1
                expecting = True
            i += 1
            continue
        if not expecting:               # a term right after a term (only after '*')
            ev.flag("F", f"junk after a term in {text!r}")
            ev.flag("A", f"expression {text!r} is incomplete")
            break
        if c == "*":
            term = "**" if text[i + 1:i + 2] == "*" else "*"
            i += len(term)
            add(sign, term)
            expecting = False
            continue
        j = i
        while j < n and text[j] not in "+-*":
            j += 1
        add(sign, text[i:j])
        i = j
        expecting = False
        if i < n and text[i] == "*":
            ev.flag("F", f"{text!r}: DAP has no '*' operator (it acts as '-')")
            sign, expecting = -1, True
            i += 1
    if expecting:
        ev.flag("A", f"expression {text!r} ends without a term" if text else "empty expression")
        reloc += sign                   # the original counts the missing term as relocatable
    if ext_terms and nterms > 1:
        ev.flag("E", "an external symbol cannot be combined with other terms")
        total = 0                       # DAP drops the offset
    if reloc not in (0, 1, -1):
        ev.flag("R", "relocatable terms do not cancel (e.g. REL+REL)")
    ev.value.value = total
    ev.value.rel = reloc >= 1
    return ev
