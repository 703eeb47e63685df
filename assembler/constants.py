"""DAP-16's constant conversions (DEC, DBP, OCT, HEX, BCI, literals).

The conversions reproduce DAP-16 Mod 2 Rev C bit for bit as observed: integer,
B-scaled fixed point and floating point all *truncate the magnitude and then
negate* (no rounding); floats are sign, excess-128 exponent, 23-bit fraction
in [0.5, 1), negated as a whole 32-bit word.  Exact rationals are used so no
binary floating-point rounding can creep in.
"""
from __future__ import annotations

import re
from fractions import Fraction

BLANK_PAIR = 0o120240          # two blanks, DAP's value for a bad text literal

_DECIMAL = re.compile(
    r"([+-]?)(\d*\.?\d*)(?:E([+-]?\d+))?(?:B([+-]?\d+))?$", re.ASCII)
_DECIMAL_BE = re.compile(r"([+-]?)(\d*\.?\d*)B([+-]?\d+)E([+-]?\d+)$", re.ASCII)


def is_digits(text: str) -> bool:
    """Decimal digits 0-9 only (str.isdigit() also takes the Latin-1 superscripts,
    which int() then refuses)."""
    return text.isascii() and text.isdigit()


# Exponents beyond these cannot give a representable word whatever the mantissa (a
# card holds at most 61 digits; a float's exponent is 2**-128..2**127): the value is
# decided without the exact power, which for E99999999 would take minutes (choice:
# the word is 0, flagged C; a B scale so large that the value is below 1 gives 0)
MAX_E10 = 1000
MAX_BSCALE = 4000


class ConversionError(Exception):
    """Bad constant: `flag` holds the DAP letters (the original prints e.g. CVC for a
    bad octal digit), `words` the value DAP still emits."""

    def __init__(self, flag: str, message: str, words: list[int] | None = None):
        super().__init__(message)
        self.flag = flag
        self.words = words if words is not None else [0]


def char_code(ch: str) -> int:
    """DAP's character code: ASCII with bit 8 set."""
    return (ord(ch) & 0o177) | 0o200


def pack_chars(text: str) -> list[int]:
    """Two characters per word, first in the left byte (BCI, =A literals)."""
    if len(text) % 2:
        text += " "
    return [(char_code(text[i]) << 8) | char_code(text[i + 1]) for i in range(0, len(text), 2)]


def _float_words(x: Fraction) -> list[int]:
    if x == 0:
        return [0, 0]
    m = abs(x)
    e = m.numerator.bit_length() - m.denominator.bit_length()
    while m >= Fraction(2) ** e:       # want 2**(e-1) <= m < 2**e
        e += 1
    while m < Fraction(2) ** (e - 1):
        e -= 1
    frac23 = (m * Fraction(2) ** (23 - e)).__floor__()      # exact: no float on the way
    exp = e + 128
    pattern = ((exp & 0xFF) << 23) | frac23
    if x < 0:
        pattern = (-pattern) & 0xFFFFFFFF
    words = [pattern >> 16, pattern & 0xFFFF]
    if not 0 <= exp <= 255:
        # the original wraps the exponent field and flags C
        raise ConversionError("C", "floating-point exponent out of range", words)
    return words


def parse_decimal(item: str) -> tuple[str, list[int]]:
    """Convert one DEC item; returns (kind, words), kind in int/fixed/float."""
    m = _DECIMAL.match(item)
    if m:
        sign, mant, exp10, bscale = m.groups()
    else:
        m = _DECIMAL_BE.match(item)
        if not m:
            # DAP flags VC and still takes one word (two if it looked like a float)
            junk = [0, 0] if ("." in item or "E" in item) else [0]
            if item and (item.lstrip("+-")[:1].isalpha()):
                raise ConversionError("VC", f"{item!r}: symbols are not allowed in decimal "
                                      "constants", [0])
            raise ConversionError("VC", f"malformed decimal constant {item!r}", junk)
        sign, mant, bscale, exp10 = m.groups()
    if not mant or mant == ".":
        raise ConversionError("VC", f"malformed decimal constant {item!r}")
    is_float = bscale is None and ("." in mant or exp10 is not None)
    e10, b = _exponent(exp10, MAX_E10), _exponent(bscale, MAX_BSCALE)
    if abs(e10) > MAX_E10 or abs(b) > MAX_BSCALE:
        huge = e10 > MAX_E10 or b < -MAX_BSCALE
        if bscale is not None and not huge:
            return "fixed", [0]                     # far below one unit: truncates to 0
        raise ConversionError("C", f"{item}: exponent out of range",
                              [0, 0] if is_float else [0])
    x = Fraction(mant) * (Fraction(10) ** e10)
    negative = sign == "-"
    if bscale is not None:
        mag = (x * Fraction(2) ** (15 - b)).__floor__()
        if mag > 0o77777 and not (negative and mag == 0o100000):
            # the original keeps the top 15 bits (its value is normalised) and flags C
            mag >>= mag.bit_length() - 15
            raise ConversionError("C", f"{item} overflows the scaled word",
                                  [(-mag if negative else mag) & 0xFFFF])
        return "fixed", [(-mag if negative else mag) & 0xFFFF]
    if is_float:
        return "float", _float_words(-x if negative else x)
    n = int(mant)
    value = -n if negative else n
    if not -32768 <= value <= 32767:
        raise ConversionError("C", f"{item} is outside -32768..32767", [0o100000])
    return "int", [value & 0xFFFF]


def _exponent(digits: str | None, limit: int) -> int:
    """An exponent or scale as a number; one past ``limit`` (signed) when larger."""
    if digits is None:
        return 0
    body = digits.lstrip("+-").lstrip("0")
    if len(body) > len(str(limit)) or int(body or 0) > limit:
        return -(limit + 1) if digits.startswith("-") else limit + 1
    return int(digits)


def dec_words(item: str) -> list[int]:
    """Words DEC generates for one item (1 for integer/fixed, 2 for float)."""
    return parse_decimal(item)[1]


def dbp_words(item: str) -> list[int]:
    """DBP as Rev C really behaves: DEC's word padded with a zero, or a float."""
    kind, words = parse_decimal(item)
    return words if kind == "float" else [words[0], 0]


def oct_word(item: str) -> int:
    neg = item.startswith("-")
    digits = item.lstrip("+-")
    if digits.startswith("'"):
        digits = digits[1:]
    if not digits or any(c not in "01234567" for c in digits):
        raise ConversionError("CVC", f"bad octal number {item!r}")
    n = int(digits, 8)
    if n > 0o177777:
        raise ConversionError("C", f"octal {item} does not fit in 16 bits", [n & 0xFFFF])
    return (-n if neg else n) & 0xFFFF


def hex_word(item: str) -> int:
    neg = item.startswith("-")
    digits = item.lstrip("+-")
    if digits.startswith("$"):
        digits = digits[1:]
    if not digits or any(c not in "0123456789ABCDEF" for c in digits):
        raise ConversionError("CVC", f"bad hexadecimal number {item!r}")
    n = int(digits, 16)
    if n > 0xFFFF:
        raise ConversionError("C", f"hex {item} does not fit in 16 bits", [n & 0xFFFF])
    return (-n if neg else n) & 0xFFFF


def literal_word(text: str) -> int:
    """The one word of a literal; `text` is what follows '='.

    Decimal (integer, B-scaled, or float keeping only its first word), 'octal,
    $hex, or A plus two characters.  Anything else is a symbolic literal, which
    DAP does not support (C, value two blanks).
    """
    if not text:
        return 0                    # a bare '=' is the literal 0 in the original
    if text[:1] == "A":
        return pack_chars(text[1:3].ljust(2))[0]
    if text[:1] == "'":
        return oct_word(text)
    if text[:1] == "$":
        return hex_word(text)
    if is_digits(text[:1]) or text[:1] in "+-.":
        return dec_words(text)[0]
    raise ConversionError("C", f"symbolic literal ={text} is not supported by DAP-16; "
                          "use a DAC constant", [BLANK_PAIR])


def bci_words(variable: str) -> tuple[list[int], int]:
    """BCI n,text from the raw variable field (column 12 on; the text ends at column 72).

    Returns (words, card column of the count).  Blanks in the text are data.
    """
    field_ = variable[:61]                                  # columns 12-72
    k = 0
    while k < len(field_) and is_digits(field_[k]):
        k += 1
    count, rest = field_[:k], field_[k + 1:]    # the original skips any separator
    if not count:
        raise ConversionError("V", "BCI needs n,text with a decimal count n", [])
    n = int(count)
    if n == 0:
        raise ConversionError("V", "BCI count must not be 0", [])
    if 2 * n > len(rest):
        raise ConversionError("V", f"BCI {n} needs {2 * n} characters; text must end by column "
                              "72 (nothing assembled)", [])
    return pack_chars(rest[:2 * n]), 12
