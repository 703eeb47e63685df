"""Paper-tape frame codecs shared by the DAP-16 tool chain.

Two tape codes are used by Honeywell Series 16 software (see
``research/dap16.md`` 8.1 and ``research/series16-isa.md`` 16.2/16.3):

* **8/8** words: two frames per word, high byte first (key-in loader, the
  bootstrap and loader sections of a self-loading system tape).
* **4/6/6 "invisible" code**: three frames per 16-bit word carrying bits 1-4,
  5-10 and 11-16.  A 6-bit value ``v`` is punched as
  ``((v & 040) << 2) | (v & 037)`` (bit '40 in channel 8, the rest in
  channels 1-5), and afterwards the four device-control codes whose low 7 bits
  are '005, '012, '021, '023 are replaced by '174, '175, '176, '177 (channel 8
  kept).  Channels 6-7 are otherwise never punched, so SOH '201, DC3 '223 and
  ETX '203 can never occur inside the word stream.

  In object text the first frame of a word only ever carries 4 bits.  On a
  PAL-AP self-loading tape the first frame's channel 8 is a flag marking a
  *zero run* word (see :mod:`assembler.slst`).

Nothing here knows about block contents; :mod:`assembler.objtape_read` and
:mod:`assembler.slst` build on it.
"""

from __future__ import annotations

NUL = 0o000
SOH = 0o201
ETX = 0o203
DC3 = 0o223
DEL = 0o377

#: low 7 bits of a raw frame -> escape frame (low 7 bits)
_ESCAPE = {0o005: 0o174, 0o012: 0o175, 0o021: 0o176, 0o023: 0o177}
_UNESCAPE = {v: k for k, v in _ESCAPE.items()}


class FrameError(ValueError):
    """A frame or block on a tape is malformed.  ``offset`` is the byte offset
    into the tape image (0-based) of the offending frame, or None."""

    def __init__(self, message: str, offset: int | None = None):
        self.offset = offset
        if offset is not None:
            message = f"{message} (at byte offset {offset}, octal {offset:o})"
        super().__init__(message)


# ---------------------------------------------------------------- 6-bit frames

def encode6(v: int) -> int:
    """6-bit value -> one invisible-code frame."""
    if not 0 <= v <= 0o77:
        raise ValueError(f"6-bit value out of range: {v!r}")
    c = ((v & 0o40) << 2) | (v & 0o37)
    low7 = c & 0o177
    return (c & 0o200) | _ESCAPE.get(low7, low7)


def decode6(frame: int, offset: int | None = None, first: bool = False) -> int:
    """One invisible-code frame -> 6-bit value.

    With ``first=True`` the frame is the first of a word: only 4 data bits are
    allowed in channels 1-5 (channel 8 is returned as bit '40, which object text
    never uses and PAL-AP uses as the zero-run flag).  Raises FrameError if
    channels that must be blank are punched.
    """
    low7 = frame & 0o177
    if low7 in _UNESCAPE:
        low5 = _UNESCAPE[low7]
    else:
        if low7 & 0o140:
            raise FrameError(f"frame {frame:03o} punches channel 6/7 inside a word", offset)
        low5 = low7
    if first and low5 & 0o20:
        raise FrameError(f"first frame {frame:03o} of a word has more than 4 data bits", offset)
    return ((frame & 0o200) >> 2) | low5


def encode_word(word: int, flag: bool = False) -> bytes:
    """16-bit word -> three 4/6/6 frames.  ``flag`` punches channel 8 of the
    first frame (the PAL-AP zero-run marker)."""
    if not 0 <= word <= 0xFFFF:
        raise ValueError(f"word out of range: {word!r}")
    first = (word >> 12) & 0o17
    if flag:
        first |= 0o40
    return bytes((encode6(first), encode6((word >> 6) & 0o77), encode6(word & 0o77)))


def decode_word(data: bytes, pos: int) -> tuple[int, bool]:
    """Decode the three frames at ``data[pos:pos+3]`` -> (word, first-frame flag)."""
    if pos + 3 > len(data):
        raise FrameError("tape ends inside a word", min(pos, len(data)))
    a = decode6(data[pos], pos, first=True)
    b = decode6(data[pos + 1], pos + 1)
    c = decode6(data[pos + 2], pos + 2)
    return ((a & 0o17) << 12) | (b << 6) | c, bool(a & 0o40)


# ---------------------------------------------------------------- 8/8 words

def encode_88(words) -> bytes:
    """Words -> 8/8 frames (high byte first)."""
    out = bytearray()
    for w in words:
        if not 0 <= w <= 0xFFFF:
            raise ValueError(f"word out of range: {w!r}")
        out += bytes(((w >> 8) & 0xFF, w & 0xFF))
    return bytes(out)


def decode_88(data: bytes, pos: int) -> int:
    if pos + 2 > len(data):
        raise FrameError("tape ends inside an 8/8 word", min(pos, len(data)))
    return (data[pos] << 8) | data[pos + 1]


# ---------------------------------------------------------------- blocks

def encode_block(words, flags=None) -> bytes:
    """SOH, words in 4/6/6 code, DC3, DEL.  ``flags`` (optional, parallel to
    words) sets the first-frame channel-8 flag per word."""
    out = bytearray([SOH])
    for i, w in enumerate(words):
        out += encode_word(w, bool(flags[i]) if flags is not None else False)
    out += bytes((DC3, DEL))
    return bytes(out)


def _decoded(frame: int) -> int:
    try:
        return decode6(frame)
    except FrameError:
        return -1


#: decode6() of every frame, -1 where it raises (a word's later frames)
_DECODED = [_decoded(f) for f in range(256)]


def read_block_words(data: bytes, pos: int) -> tuple[list[tuple[int, bool, int]], int]:
    """Read a block's words starting at the frame *after* SOH.

    Returns ([(word, flag, byte_offset), ...], position after the DEL).
    The word stream ends at a DC3 in first-frame position, which must be
    followed by DEL.
    """
    words = []
    n = len(data)
    d6 = _DECODED
    while True:
        if pos + 2 < n:                 # a whole good word: the short way
            f1, f2 = data[pos + 1], data[pos + 2]
            a, b, c = d6[data[pos]], d6[f1], d6[f2]
            if a >= 0 and not a & 0o20 and b >= 0 and c >= 0 and DC3 not in (
                    data[pos], f1, f2):
                words.append((((a & 0o17) << 12) | (b << 6) | c, bool(a & 0o40), pos))
                pos += 3
                continue
        if pos >= len(data):
            raise FrameError("tape ends inside a block (no DC3 DEL)", pos)
        f = data[pos]
        if f == DC3:
            if pos + 1 >= len(data) or data[pos + 1] != DEL:
                raise FrameError("DC3 ending a block is not followed by DEL", pos + 1)
            return words, pos + 2
        for k in (1, 2):
            if pos + k < len(data) and data[pos + k] == DC3:
                raise FrameError("DC3 in the middle of a word", pos + k)
        w, flag = decode_word(data, pos)
        words.append((w, flag, pos))
        pos += 3


def xor_checksum(words) -> int:
    """Object-text checksum word: makes the XOR of the whole block zero."""
    c = 0
    for w in words:
        c ^= w
    return c & 0xFFFF


def ror16(x: int) -> int:
    return ((x >> 1) | ((x & 1) << 15)) & 0xFFFF


# ---------------------------------------------------------------- characters

def pack_name(name: str) -> list[int]:
    """Subprogram/entry name -> 3 words, 2 characters each, ASCII with bit 8
    set, blank padded to 6 characters."""
    name = name.upper()
    if not 1 <= len(name) <= 6:
        raise ValueError(f"name must have 1-6 characters: {name!r}")
    s = name.ljust(6)
    words = []
    for i in range(0, 6, 2):
        hi, lo = (ord(s[i]) | 0o200) & 0xFF, (ord(s[i + 1]) | 0o200) & 0xFF
        words.append((hi << 8) | lo)
    return words


def unpack_name(words) -> str:
    chars = []
    for w in words:
        chars.append(chr((w >> 8) & 0o177))
        chars.append(chr(w & 0o177))
    return "".join(chars).rstrip(" \0")
