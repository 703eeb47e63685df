"""DAP-16 Mod 2 relocatable object tape, byte for byte.

Framing: 150 NUL leader, blocks back to back, ETX DC3 DEL, 150 NUL trailer.
A block is SOH, its words as 4/6/6-bit "invisible" frames, DC3 DEL; the
last word makes the XOR of all words zero.  Only type-0 blocks are written,
in the order DAP writes them, so our tapes feed LDR-APM (and the linker)
exactly as DAP's would.
"""
from __future__ import annotations

SOH, ETX, DC3, DEL = 0o201, 0o203, 0o223, 0o377
LEADER = 150
MAX_ITEMS = 36             # data items per block (58 words in all)
MAX_NAMES = 18             # names per name block (54 words, as MAX_ITEMS items)

# type-0 subtypes
NAMES, DATA, SYMNUM, END, RELMODE, ABSMODE = 0o00, 0o04, 0o10, 0o14, 0o24, 0o30
CALL, ENTRY, EXD, LXD, SETB = 0o44, 0o50, 0o54, 0o60, 0o64

# 24-bit data item codes (low 3 bits)
ITEM_WORD, ITEM_MR_ABS, ITEM_MR_REL, ITEM_DAC = 0, 1, 3, 4

_SUBST = {0o005: 0o174, 0o012: 0o175, 0o021: 0o176, 0o023: 0o177}


def frame(v: int) -> int:
    """One tape frame for a 4- or 6-bit value: bit 6 in channel 8, device codes moved."""
    c = ((v & 0o40) << 2) | (v & 0o37)
    low = c & 0o177
    return (c & 0o200) | _SUBST.get(low, low)


_FRAMES = bytes(frame(v) for v in range(0o100))     # frame() of every 6-bit value


def word_frames(w: int) -> bytes:
    return bytes((_FRAMES[(w >> 12) & 0o17], _FRAMES[(w >> 6) & 0o77], _FRAMES[w & 0o77]))


def block_words(subtype: int, body: list[int]) -> list[int]:
    """Header, word count, body and checksum of one type-0 block."""
    words = [subtype << 6, (len(body) + 3) << 8] + [w & 0xFFFF for w in body]
    check = 0
    for w in words:
        check ^= w
    return words + [check]


def encode_block(words: list[int]) -> bytes:
    f = _FRAMES
    return bytes([SOH, *[f[v] for w in words for v in ((w >> 12) & 0o17, (w >> 6) & 0o77,
                                                       w & 0o77)], DC3, DEL])


def name_words(name: str) -> list[int]:
    """A 6-character external name, blank padded, two ASCII+200 characters per word."""
    s = name[:6].ljust(6)
    return [((ord(s[i]) | 0o200) << 8) | (ord(s[i + 1]) | 0o200) for i in (0, 2, 4)]


def mr_item(op6: int, address: int, rel: bool) -> int:
    """Memory-reference item: F,T,opcode; 15-bit address; code 1 (abs) or 3 (rel)."""
    return ((op6 & 0o77) << 18) | ((address & 0o77777) << 3) | (ITEM_MR_REL if rel else ITEM_MR_ABS)


def dac_item(indirect: bool, tag: bool, address: int, rel: bool) -> int:
    """Address constant: F, T, relocation flag, 15-bit address.  Address bits
    above 15 bits land in the F/T positions, as the loaded word merges them."""
    indirect = bool(indirect) or bool(address & 0o100000)
    return ((indirect << 23) | (bool(tag) << 22) | (rel << 19)
            | ((address & 0o77777) << 3) | ITEM_DAC)


def word_item(word: int) -> int:
    return (word & 0xFFFF) << 8


def pack_items(items: list[int]) -> list[int]:
    """24-bit items as a bit stream cut into 16-bit words (zero padded)."""
    words = []
    for i in range(0, len(items), 2):
        a = items[i]
        b = items[i + 1] if i + 1 < len(items) else 0
        bits = (a << 24) | b
        words += [(bits >> 32) & 0xFFFF, (bits >> 16) & 0xFFFF, bits & 0xFFFF]
    if len(items) % 2:
        words.pop()        # a lone item needs 1.5 words -> 2 words
    return words


class ObjectWriter:
    """Collects blocks in DAP's order; `tape()` gives the punched bytes."""

    def __init__(self) -> None:
        self.blocks: list[list[int]] = []
        self._pending_names: list[str] = []
        self._addr: int | None = None        # load address of the open data block
        self._items: list[int] = []
        self.loader_location = 0             # where the loader will put the next word
        self._origin: int | None = None      # set by ORG/BSS, not yet written

    # -- block emission -------------------------------------------------
    def _emit_names(self) -> None:
        """At most MAX_NAMES names a block, as a data block's 54 words (the
        original splits 19 SUBRs into 18 + 1: dap_src/manip/manio.dap)."""
        names, self._pending_names = self._pending_names, []
        for i in range(0, len(names), MAX_NAMES):
            self.blocks.append(block_words(NAMES, [w for n in names[i:i + MAX_NAMES]
                                                   for w in name_words(n)]))

    def _emit(self, subtype: int, body: list[int]) -> None:
        self._emit_names()
        if subtype != DATA or len(body) > 1:
            self._emit_origin()
        self.blocks.append(block_words(subtype, body))

    def _emit_origin(self) -> None:
        """An origin set by ORG/BSS and not yet used by data goes out as an
        address-only block before the next other block (as the original does)."""
        if self._origin is not None:
            loc, self._origin = self._origin, None
            self._emit_names()
            self.blocks.append(block_words(DATA, [loc]))
            self.loader_location = loc

    def subprogram_name(self, name: str) -> None:
        """SUBR/ENT: DAP closes the data block and collects the name; consecutive
        SUBRs share one name block, written before the next block of any kind."""
        self.flush()
        self._pending_names.append(name)

    def flush(self) -> None:
        """Close the open data block (ORG, BSS, mode change, before a call...)."""
        if self._addr is not None and self._items:
            self._emit(DATA, [self._addr] + pack_items(self._items))
            self.loader_location = (self._addr + len(self._items)) & 0o77777
        self._addr, self._items = None, []

    def origin(self, location: int) -> None:
        """ORG/BSS/BES moved the location counter: close the data block; the new
        origin is written when data follows (in its block) or before anything else."""
        self.flush()
        self._emit_origin()          # an unused earlier origin is written first
        self._origin = location & 0o77777

    def item(self, location: int, item: int) -> None:
        """Append one data item for `location` (a new block if not contiguous)."""
        if (self._addr is None or self._addr + len(self._items) != location
                or len(self._items) >= MAX_ITEMS):
            self.flush()
            self._addr = location & 0o77777
            self._origin = None
        self._items.append(item)

    def mode(self, relocatable: bool) -> None:
        self.flush()
        self._emit(RELMODE if relocatable else ABSMODE, [])

    def address(self, location: int) -> None:
        """Address-only data block: sets the loader's location."""
        self.flush()
        self._emit_origin()
        self._emit(DATA, [location & 0o77777])
        self.loader_location = location & 0o77777

    def call(self, name: str, address_constant: bool) -> None:
        """Call block for the word just loaded: flag 0 = MR instruction, 1 = DAC/XAC."""
        self.flush()
        self._emit(CALL, name_words(name) + [1 if address_constant else 0])

    def entry(self, name: str, location: int) -> None:
        self.address(location)
        self._emit(ENTRY, name_words(name))

    def setb(self, address: int) -> None:
        self.flush()
        self._emit(SETB, [address & 0o77777])

    def extended(self, enter: bool) -> None:
        self.flush()
        self._emit(EXD if enter else LXD, [])

    def end(self, start: int, end_location: int, switch_to_abs: bool,
            always_address: bool) -> None:
        """End of program: an address-only block with the first free location
        (when the loader is not already there, or `always_address`), ABS mode if
        the start address is absolute, then the End block."""
        self.flush()
        # two independent reasons, and the original writes the block twice when both
        # hold: a pending origin (BSS last), and a non-empty symbol table
        self._emit_origin()
        if always_address:
            self.address(end_location)
        if switch_to_abs:
            self._emit(ABSMODE, [])
        self._emit(END, [start & 0o77777])

    def tape(self) -> bytes:
        self.flush()
        self._emit_names()
        body = b"".join(encode_block(b) for b in self.blocks)
        return bytes(LEADER) + body + bytes((ETX, DC3, DEL)) + bytes(LEADER)
