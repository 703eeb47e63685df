"""Task tapes of the automatic mode: the block format of docs/tape.md (the one
description; the DAP PUNCH and AUTO Exec are tested equal to it) and the readable
task files of ``ddp116 tape``.

    blocks = parse_task(text, "task.txt")      # TaskError(line, message)
    data = tape_bytes(blocks)
    for b in read_tape(data): ...              # TapeError(offset, message)
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

START = 0o201          # start code
BLANK = 0o000          # leader, trailer, and the delete frame of a live block
DELETED = 0o377        # the delete frame punched over
LEADER = 20            # blank frames before and after the blocks (tape make)
MAX_WORDS = 7          # the longest block (manipulator variables)

#: one LSB in operator units: inches / seconds B8, angles B2 revolutions in degrees
UNITS = {"in": Fraction(1, 128), "s": Fraction(1, 128), "deg": Fraction(360, 8192)}
#: decimals that always suffice for a value to convert back to its word
DECIMALS = {"in": 3, "s": 3, "deg": 2}


@dataclass(frozen=True)
class Kind:
    name: str                  # task-file keyword
    flag: int
    fields: tuple = ()         # (letter, unit) in the order of the tape's words
    text_order: str = ""       # letters in the order the task file lists them

    @property
    def count(self) -> int:
        return len(self.fields)


HAND_FIELDS = (("X", "in"), ("Y", "in"), ("Z", "in"), ("W", "deg"), ("R", "deg"))
KINDS = (
    Kind("hand", 1, HAND_FIELDS, "XYZWR"),
    Kind("manip", 2, (("S", "deg"), ("E", "deg"), ("W", "deg"), ("R", "deg"),
                      ("X", "in"), ("Y", "in"), ("Z", "in")), "XYZWRSE"),
    Kind("origin", 3, HAND_FIELDS[:3], "XYZ"),
    Kind("relhand", 4, HAND_FIELDS, "XYZWR"),
    Kind("grip", 5, (("code", None), ("T", "s"))),
    Kind("vector", 6, (("DIST", "in"),)),
    Kind("wait", 7, (("T", "s"),)),
    Kind("tty", 8),
    Kind("ignore", 9),
)
BY_NAME = {k.name: k for k in KINDS}
BY_FLAG = {k.flag: k for k in KINDS}
ONE_SECOND = 128       # the grip time when none is given (IGRIP's default)


@dataclass
class Block:
    kind: Kind
    words: tuple
    deleted: bool = False
    checksum_ok: bool = True
    number: int = 0            # 1, 2, ... from the start of the tape
    offset: int = 0            # frame of its start code


class TaskError(ValueError):
    def __init__(self, line: int, message: str):
        super().__init__(message)
        self.line = line


class TapeError(ValueError):
    def __init__(self, offset: int, message: str):
        super().__init__(message)
        self.offset = offset


# ---- frames ---------------------------------------------------------------------

def checksum(flag: int, words) -> int:
    """The word that makes flag + count + words + checksum = 0 (mod 2**16)."""
    return -(flag + len(words) + sum(words)) & 0xFFFF


def block_bytes(block: Block) -> bytes:
    out = bytearray((START, block.kind.flag, len(block.words)))
    for w in (*block.words, checksum(block.kind.flag, block.words)):
        out += bytes(((w >> 8) & 0o377, w & 0o377))
    out.append(DELETED if block.deleted else BLANK)
    return bytes(out)


def tape_bytes(blocks) -> bytes:
    return (bytes(LEADER) + b"".join(block_bytes(b) for b in blocks) + bytes(LEADER))


def read_tape(data: bytes):
    """Yield the blocks of a tape image in order; TapeError at the first frame that
    does not fit the format (torn or foreign tape), after the blocks before it."""
    pos, number = 0, 0
    while True:
        while pos < len(data) and data[pos] == BLANK:
            pos += 1
        if pos >= len(data):
            return
        start = pos
        if data[pos] != START:
            raise TapeError(pos, f"frame '{data[pos]:03o} where a block's start code "
                            f"'{START:03o} or a blank was expected: not a task tape")
        number += 1

        def need(n, what):
            if pos + n > len(data):
                raise TapeError(len(data), f"tape ends inside block {number} (started "
                                f"at frame {start}) in its {what}")
        need(3, "flag and count")
        flag, count = data[pos + 1], data[pos + 2]
        kind = BY_FLAG.get(flag)
        if kind is None:
            raise TapeError(pos + 1, f"block {number}: flag {flag} is not one of 1-9")
        if count != kind.count:
            raise TapeError(pos + 2, f"block {number}: count {count}, a {kind.name} "
                            f"block has {kind.count}")
        pos += 3
        need(2 * count + 3, "data, checksum and delete frame")
        words = tuple((data[pos + 2 * i] << 8) | data[pos + 2 * i + 1] for i in range(count))
        pos += 2 * count
        cs = (data[pos] << 8) | data[pos + 1]
        deleted = data[pos + 2] != BLANK
        pos += 3
        yield Block(kind, words, deleted, cs == checksum(flag, words), number, start)


# ---- values ---------------------------------------------------------------------

NUMBER = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)\Z")


def round_half_away(x: Fraction) -> int:
    n = (abs(x) * 2 + 1) // 2
    return int(n if x >= 0 else -n)


def to_word(text: str, unit: str) -> int:
    if not NUMBER.match(text):
        raise ValueError(f"{text!r} is not a number (forms: 2 -2 2.0 .2 +0.2)")
    w = round_half_away(Fraction(text) / UNITS[unit])
    if not -32767 <= w <= 32767:
        top = float(32767 * UNITS[unit])
        raise ValueError(f"{text} is out of range (at most {top:.2f} {unit} either way)")
    return w & 0xFFFF


def signed(w: int) -> int:
    return w - 0x10000 if w & 0x8000 else w


def to_text(word: int, unit: str) -> str:
    """The shortest decimal that converts back to ``word``."""
    exact = signed(word) * UNITS[unit]
    for d in range(DECIMALS[unit] + 1):
        text = f"{float(exact):.{d}f}"
        if text.startswith("-") and float(text) == 0:
            text = text[1:]
        try:
            if to_word(text, unit) == word:
                return text
        except ValueError:          # rounded beyond the range: more decimals
            pass
    raise AssertionError("DECIMALS too small")    # pragma: no cover


# ---- task files -------------------------------------------------------------------

def parse_line(line: str) -> Block | None:
    """One task-file line -> Block (None for a blank or comment line); ValueError."""
    items = line.split("#", 1)[0].split()
    if not items:
        return None
    deleted = items[0].lower() == "deleted"
    if deleted:
        items = items[1:]
        if not items:
            raise ValueError("'deleted' needs a block after it")
    name, args = items[0].lower(), items[1:]
    kind = BY_NAME.get(name)
    if kind is None:
        raise ValueError(f"unknown block {items[0]!r} (one of {', '.join(BY_NAME)})")
    if kind.text_order:
        words = _axis_words(kind, args)
    elif kind.name == "grip":
        words = _grip_words(args)
    elif kind.fields:
        if len(args) != 1:
            raise ValueError(f"{name} takes one number")
        words = (_value(args[0], kind.fields[0][1], nonneg=name == "wait"),)
    else:
        if args:
            raise ValueError(f"{name} takes no values")
        words = ()
    return Block(kind, words, deleted)


def _value(text, unit, nonneg=False):
    w = to_word(text, unit)
    if nonneg and w & 0x8000:
        raise ValueError(f"{text}: a time must not be negative")
    return w


def _axis_words(kind: Kind, args):
    given = {}
    if len(args) % 2:
        raise ValueError(f"{kind.name}: axis letters and values in pairs "
                         f"({' '.join(kind.text_order)})")
    units = dict(kind.fields)
    for letter, value in zip(args[::2], args[1::2]):
        letter = letter.upper()
        if letter not in units:
            raise ValueError(f"{kind.name}: no axis {letter!r} (axes "
                             f"{' '.join(kind.text_order)})")
        if letter in given:
            raise ValueError(f"{kind.name}: {letter} given twice")
        given[letter] = _value(value, units[letter])
    missing = [c for c in kind.text_order if c not in given]
    if missing:
        raise ValueError(f"{kind.name}: missing {' '.join(missing)}")
    return tuple(given[letter] for letter, _ in kind.fields)


def _grip_words(args):
    timed = bool(args) and args[0].upper() == "T"
    rest = args[1:] if timed else args
    if len(rest) != (2 if timed else 1):
        raise ValueError("grip takes a code 0-8, or T, a code and a time in seconds")
    if rest[0] not in tuple("012345678"):
        raise ValueError(f"grip code {rest[0]!r}: one of 0-8")
    time = _value(rest[1], "s", nonneg=True) if timed else ONE_SECOND
    return (int(rest[0]), time)


def parse_task(text: str, name: str = "task") -> list[Block]:
    blocks = []
    for n, line in enumerate(text.splitlines(), 1):
        try:
            b = parse_line(line)
        except ValueError as e:
            raise TaskError(n, str(e)) from None
        if b is not None:
            blocks.append(b)
    return blocks


def format_block(b: Block) -> str:
    """The task-file line of a block (what parse_line reads back to the same words)."""
    k = b.kind
    if k.text_order:
        index = {letter: i for i, (letter, _) in enumerate(k.fields)}
        parts = [f"{c} {to_text(b.words[index[c]], k.fields[index[c]][1])}"
                 for c in k.text_order]
        body = f"{k.name} " + " ".join(parts)
    elif k.name == "grip":
        code, time = b.words
        body = (f"grip {code}" if time == ONE_SECOND
                else f"grip T {code} {to_text(time, 's')}")
        if not 0 <= code <= 8:
            body = f"grip {code}"
    elif k.fields:
        body = f"{k.name} {to_text(b.words[0], k.fields[0][1])}"
    else:
        body = k.name
    return ("deleted " if b.deleted else "") + body


def describe(b: Block) -> str:
    status = "checksum ok" if b.checksum_ok else "CHECKSUM BAD"
    return (f"# block {b.number}, flag {b.kind.flag}, {status}"
            f"{', deleted (ignored)' if b.deleted else ''}")
