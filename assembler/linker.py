"""Relocating linking loader for DAP-16 Mod 2 object tapes (what LDR-APM does).

``link(objects, origin='1000, memory_words=8192, libraries=())`` loads every
subprogram of every tape in ``objects``, then searches ``libraries`` for
subprograms whose names are outstanding calls, and returns an :class:`Image`.

Behaviour (``research/dap16.md`` 4.2, 8, 9.1):

* **Relocation.**  Each subprogram is loaded from the relocation pointer,
  which starts at ``origin``; after its End block the pointer becomes the
  loader location reached there (the final address-only block, so BSS space
  is included), rounded up to an even address -- in ABS mode too, so an
  absolute program ending at '4005 puts the next subprogram at '4006, and one
  whose last block is ABS at '200 puts it at '202 (all observed by running
  LDR-APM, see tests/assembler/test_link_ldrapm_oracle.py).  Overlapping
  another subprogram or the link table is a :class:`LinkError`.
* **Desectorizing.**  DAP emits MR instructions with a full 15-bit address.
  For each one the loader stores the 9-bit address with S = 0 if the target
  is in sector 0, with S = 1 if it is in the instruction's own sector, and
  otherwise plants an *intersector link word* (original F and T bits plus
  the 14-bit target) in the link table and loads ``op* link``.  The table
  starts at ``link_base`` ('100, sector 0), grows upward, and identical link
  words are shared (order = order of first need).  A SETB block moves the
  table; a table outside sector 0 is only reachable from its own sector
  (S = 1), a reference from elsewhere is a :class:`LinkError`.
  EXD/LXD blocks (or ``extended=True``) switch to extended desectorizing:
  15-bit link words (F + address), the instruction keeps its T bit.  SETB
  and EXD/LXD stay in force for the following subprograms, as in LDR-APM.
* **CALL / EXT / ENT.**  An entry block defines its name at the loader's
  current location.  A call block patches the word just loaded: flag 0 = an
  MR instruction (desectorized as above), flag 1 = an address constant (the
  14-bit address replaced, F and T kept).  References to names not yet
  defined wait and are patched when the entry appears, newest first (as
  LDR-APM's threaded chains do; it decides the order of their link words).
* **Library search.**  A library subprogram is loaded only if one of its
  names (from its name block) is an outstanding call (or a force-load block
  precedes it).  Unlike LDR-APM, which makes one pass per tape feed, the
  library list is scanned repeatedly until no more subprograms are needed,
  so library order does not matter (``single_pass=True`` gives LDR-APM's
  behaviour).  Library subprograms without a name block are never loaded.
  Every subprogram of ``objects`` is loaded (LDR-APM loads only the first
  program unconditionally; later ones need its force-load entry XX004).
* **Common.**  DAP-16 Mod 2 resolves COMN symbols to absolute addresses
  itself (growing down from the SETC base), so the object text carries no
  common blocks.  ``common_top``/``common_low`` (optional) declare the
  common area; loading any word into it is an error, and the map prints
  ``*COMN``.  Pre-Mod-2 common blocks (types 6/7) are rejected.

Unresolved calls raise :class:`LinkError` unless ``allow_unresolved``.

``write_map`` prints LDR-APM's map lines (``*LOW``, ``*START``, ``*HIGH`` =
max(highest loader location, relocation pointer), ``*COMN`` if declared,
``*BASE`` = next free link word when links were made or the table moved, one
line per entry name, ``NAME  addr**`` for unresolved names with their latest
reference, then ``LC`` or ``MR``), followed by ``#`` comment lines listing
the subprograms and the link table.

Image file format (``write_image``/``read_image``): text, octal numbers,
``#`` starts a comment::

    DDP116-IMAGE 1
    MEMORY 020000
    START 001000            (or START NONE)
    SYMBOL SUBA 001000      (one line per entry name)
    LABEL LOOP 001003       (every other label of the sources, when they were assembled
                            with the image: symbolic addresses in boot and the monitor)
    ORG 001000              (a contiguous run of words follows)
    005004 015006 011005 000000 000005 000000 000017
    ORG 000100
    002000
    END

Data lines hold up to 8 words; consecutive data lines continue the run.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from .objtape_read import Item, ObjectTape, ObjectTapeError, Subprogram, read_object_tape

__all__ = ["LinkError", "Image", "link", "write_map", "write_image", "read_image"]

SECTOR = 0o1000
LINKS = "*links*"


class LinkError(Exception):
    """Linking failed (undefined/duplicate names, overlaps, out of memory...)."""


@dataclass
class LoadedSubprogram:
    names: list[str]
    base: int
    end: int
    relocatable: bool
    tape: int            # index in the combined list (objects first, then libraries)
    source: str          # 'object' or 'library'


@dataclass
class Image:
    """A loaded memory image."""
    words: dict[int, int] = field(default_factory=dict)
    start: int | None = None
    symbols: dict[str, int] = field(default_factory=dict)
    labels: dict[str, int] = field(default_factory=dict)   # every known label (build.py)
    memory_words: int = 8192
    link_base: int = 0o100
    link_next: int = 0o100           # *BASE: next free link-table location
    links: dict[int, int] = field(default_factory=dict)   # link address -> link word
    subprograms: list[LoadedSubprogram] = field(default_factory=list)
    unresolved: dict[str, list[int]] = field(default_factory=dict)
    common_top: int | None = None
    common_low: int | None = None
    next_free: int | None = None     # LDR-APM's *HIGH: max(highest loader location, next base)
    warnings: list[str] = field(default_factory=list)

    # -- views
    def program_addresses(self):
        return sorted(a for a in self.words if a not in self.links)

    @property
    def low(self) -> int | None:
        a = self.program_addresses()
        return a[0] if a else None

    @property
    def high(self) -> int | None:
        a = self.program_addresses()
        return a[-1] if a else None

    def ranges(self) -> list[tuple[int, int]]:
        """Used address ranges as inclusive (first, last) pairs, ascending."""
        out: list[list[int]] = []
        for a in sorted(self.words):
            if out and a == out[-1][1] + 1:
                out[-1][1] = a
            else:
                out.append([a, a])
        return [tuple(r) for r in out]

    def to_list(self, fill: int = 0) -> list[int]:
        """Whole memory as a list of ``memory_words`` words."""
        mem = [fill] * self.memory_words
        for a, w in self.words.items():
            mem[a] = w
        return mem

    def __getitem__(self, addr: int) -> int:
        return self.words[addr]


# ---------------------------------------------------------------- the loader

class _Loader:
    def __init__(self, origin, memory_words, link_base, extended, common_low, common_top):
        if not 0 < memory_words <= 0o100000:
            raise LinkError(f"memory size {memory_words} out of range")
        self.img = Image(memory_words=memory_words, link_base=link_base,
                         link_next=link_base, common_top=common_top, common_low=common_low)
        self.next_base = origin
        self.owner: dict[int, str] = {}
        self.items: dict[int, Item] = {}        # original MR/DAC items per address
        self.pending: dict[str, list[tuple[int, int, str]]] = {}  # name -> [(loc, flag, who)]
        self.extended = extended
        self.extended_default = extended
        self.max_loc = 0
        self.link_at: dict[int, list[int]] = {}  # link word -> its addresses, table order

    # -- memory
    def _check_addr(self, addr, who, what):
        if not 0 <= addr < self.img.memory_words:
            raise LinkError(f"{who}: {what} {addr:06o} is outside memory "
                            f"(0-{self.img.memory_words - 1:06o})")

    def store(self, addr, word, who, what="word"):
        self._check_addr(addr, who, what)
        im = self.img
        if im.common_low is not None and im.common_top is not None and \
                im.common_low <= addr < im.common_top:
            raise LinkError(f"{who}: {what} at {addr:06o} overlaps common "
                            f"({im.common_low:06o}-{im.common_top - 1:06o})")
        prev = self.owner.get(addr)
        if prev is not None and prev != who:
            self.overlap(addr, word, who, prev, what)
            return
        self.owner[addr] = who
        im.words[addr] = word & 0xFFFF

    def overlap(self, addr, word, who, prev, what):
        """``who`` stores at ``addr``, which ``prev`` loaded: an error (tools.load_order
        counts such orders instead)."""
        raise LinkError(f"{who}: {what} at {addr:06o} overlaps "
                        f"{'the link table' if prev == LINKS else prev} (note: like LDR-APM, "
                        "each subprogram is loaded from the location the previous one's "
                        "End block left, rounded up to even)")

    # -- desectorizing
    def link_word(self, fbits, target):
        if self.extended:
            return (fbits & 0o100000) | (target & 0o77777)
        if target > 0o37777:
            raise LinkError(f"target {target:06o} needs a 15-bit address; use extended "
                            "desectorizing (EXD)")
        return (fbits & 0o140000) | target

    def get_link(self, loc, word, who):
        sec = loc // SECTOR
        for a in self.link_at.get(word, ()):          # the first in table order
            if a < SECTOR or a // SECTOR == sec:
                return a
        a = self.img.link_next
        if not (a < SECTOR or a // SECTOR == sec):
            raise LinkError(f"{who}: instruction at {loc:06o} needs an intersector link, but "
                            f"the link table ({a:06o}) is neither in sector 0 nor in the "
                            f"instruction's sector")
        if a // SECTOR != self.img.link_base // SECTOR and a % SECTOR == 0:
            raise LinkError(f"{who}: link table starting at {self.img.link_base:06o} is full "
                            f"(reached {a:06o})")
        self.store(a, word, LINKS, "link word")
        links = self.img.links
        old = links.get(a)
        links[a] = word
        if old is None:
            self.link_at.setdefault(word, []).append(a)
        else:                       # a table moved back by SETB: a link word replaced
            for w in (old, word):
                self.link_at[w] = [x for x, y in links.items() if y == w]
        self.img.link_next = a + 1
        return a

    def mr_word(self, loc, fbits, target, who):
        """Desectorized MR instruction at ``loc`` with F/T/opcode ``fbits``."""
        op = fbits & 0o176000
        target &= 0o77777
        if target < SECTOR:
            return op | target
        if target // SECTOR == loc // SECTOR:
            return op | 0o1000 | (target & 0o777)
        lw = self.link_word(fbits, target)
        la = self.get_link(loc, lw, who)
        keep_t = op & 0o040000 if self.extended else 0
        s = 0 if la < SECTOR else 0o1000
        return (op & 0o036000) | 0o100000 | keep_t | s | (la & 0o777)

    def dac_word(self, fbits, target):
        if self.extended:
            return (fbits & 0o100000) | (target & 0o77777)
        if target > 0o37777:
            raise LinkError(f"address constant {target:06o} needs 15 bits (use EXD)")
        return (fbits & 0o140000) | target

    def item_word(self, loc, item: Item, base, who):
        if item.code == 0:
            return item.word
        target = (item.address + (base if item.relocatable else 0)) & 0o77777
        if item.code in (1, 3):
            return self.mr_word(loc, item.word, target, who)
        return self.dac_word(item.word, target)

    # -- names
    def define(self, name, addr, who):
        if name in self.img.symbols:
            raise LinkError(f"{who}: entry {name} already defined at "
                            f"{self.img.symbols[name]:06o}")
        self.img.symbols[name] = addr
        # LDR-APM threads the references to an undefined name and, at the
        # definition, patches them newest first (observed: link words for
        # forward references appear in reverse order of reference)
        for loc, flag, pwho in reversed(self.pending.pop(name, [])):
            self.patch(loc, flag, addr, pwho)

    def patch(self, loc, flag, target, who):
        item = self.items.get(loc)
        old = self.img.words[loc]
        if flag == 0:
            fbits = item.word if item is not None and item.code in (1, 3) else old & 0o176000
            self.img.words[loc] = self.mr_word(loc, fbits, target, who)
        else:
            fbits = item.word if item is not None and item.code == 4 else old & 0o140000
            self.img.words[loc] = self.dac_word(fbits, target)

    def call(self, name, loc, flag, who, offset):
        if loc not in self.owner or self.owner[loc] != who:
            raise LinkError(f"{who}: call block for {name} (byte offset {offset}) does not "
                            f"follow a loaded word (location {loc:06o})")
        if name in self.img.symbols:
            self.patch(loc, flag, self.img.symbols[name], who)
        else:
            self.pending.setdefault(name, []).append((loc, flag, who))

    # -- one subprogram
    def load(self, sp: Subprogram, tape_no: int, source: str):
        who = f"{source} {tape_no} {sp.describe()}"
        if sp.legacy:
            b = sp.legacy[0]
            raise LinkError(f"{who}: block type {b.type} (pre-Mod-2 format) at byte offset "
                            f"{b.offset} is not supported")
        base = self.next_base
        rel = False
        loc = base
        start = None
        owner, words, size = self.owner, self.img.words, self.img.memory_words
        common = self.img.common_low is not None and self.img.common_top is not None
        # EXD/LXD and SETB are loader state: they carry over into later
        # subprograms (observed with LDR-APM)
        for b in sp.blocks:
            k = b.kind
            if k == "REL":
                rel = True
            elif k == "ABS":
                rel = False
            elif k == "DATA":
                loc = (b.address + base) & 0o77777 if rel else b.address
                for it in b.items:
                    # the word's place is taken first (a link it needs may not land on
                    # it); a free place in memory, outside common, the short way
                    if loc in owner or not 0 <= loc < size or common:
                        self._check_addr(loc, who, f"data word (block at byte offset {b.offset})")
                        self.store(loc, 0, who)
                    else:
                        owner[loc] = who
                        words[loc] = 0
                    if it.code:
                        self.items[loc] = it
                        w = self.item_word(loc, it, base, who)
                    else:
                        w = it.word
                    if owner.get(loc) == who:
                        words[loc] = w & 0xFFFF
                    else:
                        self.store(loc, w, who)
                    loc += 1
                self.max_loc = max(self.max_loc, loc)
            elif k == "ENTRY":
                self.define(b.name, loc, who)
            elif k == "CALL":
                self.call(b.name, loc - 1, b.flag, who, b.offset)
            elif k == "END":
                if rel or b.address:
                    start = (b.address + base) & 0o77777 if rel else b.address
            elif k == "SETB":
                self.img.link_base = self.img.link_next = b.address
            elif k == "EXD":
                self.extended = True
            elif k == "LXD":
                self.extended = False
        # LDR-APM puts the next subprogram at the loader location reached at this
        # End block (ABS or REL alike), rounded up to an even address (observed
        # by running LDR-APM: ending at rel 3 puts the next one at rel 4; a
        # program whose last block is ABS at '200 puts the next one at '202).
        self.next_base = (loc + 1) & ~1
        if start is not None and self.img.start is None:
            self.img.start = start
        self.img.subprograms.append(LoadedSubprogram(
            list(sp.names), base, loc, sp.relocatable, tape_no, source))

    def outstanding(self):
        return {n for n, refs in self.pending.items() if refs}


def _as_tape(obj, what, i) -> ObjectTape:
    if isinstance(obj, ObjectTape):
        return obj
    try:
        return read_object_tape(bytes(obj))
    except ObjectTapeError as e:
        raise LinkError(f"{what} {i}: {e}") from e


def link(objects: list[bytes], origin: int = 0o1000, memory_words: int = 8192,
         libraries: list[bytes] = (), *, link_base: int = 0o100, extended: bool = False,
         allow_unresolved: bool = False, common_low: int | None = None,
         common_top: int | None = None, single_pass: bool = False) -> Image:
    """Load ``objects`` (all subprograms) then search ``libraries``.

    ``objects``/``libraries``: object tape images (bytes) or parsed
    :class:`ObjectTape` objects.  Returns an :class:`Image`.

    ``origin``: first relocatable location ('1000 like LDR-APM with A = 0).
    ``link_base``: start of the intersector link table (LDR-APM's B register).
    ``extended``: extended desectorizing for the whole load (LDR-APM XX006).
    ``single_pass``: search each library tape once, in order, like one feed of
    the tape through LDR-APM (a subprogram needed only by a later one on the
    same tape stays unresolved); default: rescan until nothing more is needed.
    ``allow_unresolved``: return the image (``unresolved`` filled in, map says
    MR) instead of raising.
    """
    ld = _Loader(origin, memory_words, link_base, extended, common_low, common_top)
    obj_tapes = [_as_tape(o, "object", i) for i, o in enumerate(objects)]
    lib_tapes = [_as_tape(o, "library", i) for i, o in enumerate(libraries)]
    for i, t in enumerate(obj_tapes):
        for sp in t.subprograms:
            ld.load(sp, i, "object")
    loaded = set()
    progress = True
    passes = 0
    while progress and lib_tapes:
        progress = False
        if single_pass and passes:
            break
        passes += 1
        for i, t in enumerate(lib_tapes):
            for j, sp in enumerate(t.subprograms):
                if (i, j) in loaded:
                    continue
                need = ld.outstanding()
                if sp.force or any(n in need for n in sp.names):
                    loaded.add((i, j))
                    ld.load(sp, i, "library")
                    progress = True
    img = ld.img
    if img.subprograms:
        img.next_free = max(ld.next_base, ld.max_loc)
    img.unresolved = {n: [loc for loc, _, _ in refs] for n, refs in ld.pending.items() if refs}
    if img.unresolved and not allow_unresolved:
        desc = "; ".join(f"{n} (referenced at " + ", ".join(f"{a:06o}" for a in locs) + ")"
                         for n, locs in sorted(img.unresolved.items()))
        raise LinkError(f"unresolved external names: {desc}")
    for a in img.words:
        if 0 < a < 0o20:
            img.warnings.append(f"word loaded at {a:06o} (key-in loader area)")
    return img


# ---------------------------------------------------------------- outputs

def write_map(image: Image) -> str:
    """LDR-APM style memory map as text."""
    def o(v):
        return "------" if v is None else f"{v:06o}"
    lines = [f"*LOW   {o(image.low)}", f"*START {o(image.start)}", f"*HIGH  {o(image.next_free)}"]
    if image.common_top is not None:
        lines.append(f"*COMN  {o(image.common_top)}")
    if image.links or image.link_next != 0o100:
        lines.append(f"*BASE  {o(image.link_next)}")
    for name, addr in image.symbols.items():
        lines.append(f"{name:<6} {addr:06o}")
    for name in sorted(image.unresolved):
        # like LDR-APM: the most recent reference (head of its thread) and **
        lines.append(f"{name:<6} {image.unresolved[name][-1]:06o}**")
    lines.append("MR" if image.unresolved else "LC")
    labels = {n: a for n, a in image.labels.items() if image.symbols.get(n) != a}
    if labels:
        lines.append("")
        lines.append("# labels of the sources (name, address)")
        for name, addr in sorted(labels.items(), key=lambda na: (na[1], na[0])):
            lines.append(f"#  {name:<6} {addr:06o}")
    lines.append("")
    lines.append("# subprograms (base, end, names)")
    for sp in image.subprograms:
        lines.append(f"#  {sp.base:06o} {sp.end:06o} {'REL' if sp.relocatable else 'ABS'} "
                     f"{sp.source} {sp.tape}: {','.join(sp.names) or '(main)'}")
    if image.links:
        lines.append("# link table")
        for a in sorted(image.links):
            lines.append(f"#  {a:06o} {image.links[a]:06o}")
    return "\n".join(lines) + "\n"


IMAGE_MAGIC = "DDP116-IMAGE 1"


def write_image(image: Image) -> str:
    """Serialise an image in the text format described in the module doc."""
    out = [IMAGE_MAGIC, f"MEMORY {image.memory_words:06o}",
           "START NONE" if image.start is None else f"START {image.start:06o}"]
    for name, addr in image.symbols.items():
        out.append(f"SYMBOL {name} {addr:06o}")
    for name, addr in image.labels.items():
        if image.symbols.get(name) != addr:
            out.append(f"LABEL {name} {addr:06o}")
    for lo, hi in image.ranges():
        out.append(f"ORG {lo:06o}")
        for a in range(lo, hi + 1, 8):
            out.append(" ".join(f"{image.words[x]:06o}" for x in range(a, min(a + 8, hi + 1))))
    out.append("END")
    return "\n".join(out) + "\n"


def read_image(text: str) -> Image:
    """Parse the text written by :func:`write_image`.  Raises ValueError
    (with the line number) on malformed input."""
    img = Image()
    lines = text.splitlines()
    loc = None
    seen_magic = ended = False
    for n, raw in enumerate(lines, 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue

        def bad(msg):
            raise ValueError(f"image line {n}: {msg}: {raw!r}")

        def octal(s):
            if not s or s.strip("01234567"):        # int() would take -1, 0_0, +7
                bad(f"bad octal number {s!r}")
            return int(s, 8)
        if ended:
            bad("text after END")
        if not seen_magic:
            if line != IMAGE_MAGIC:
                bad(f"expected {IMAGE_MAGIC!r}")
            seen_magic = True
            continue
        f = line.split()
        key = f[0].upper()
        if key == "MEMORY" and len(f) == 2:
            img.memory_words = octal(f[1])
        elif key == "START" and len(f) == 2:
            img.start = None if f[1].upper() == "NONE" else octal(f[1])
        elif key == "SYMBOL" and len(f) == 3:
            img.symbols[f[1]] = octal(f[2])
        elif key == "LABEL" and len(f) == 3:
            img.labels[f[1]] = octal(f[2])
        elif key == "ORG" and len(f) == 2:
            loc = octal(f[1])
        elif key == "END" and len(f) == 1:
            ended = True
        elif f[0][0] in "01234567":
            if loc is None:
                bad("data before ORG")
            for s in f:
                v = octal(s)
                if v > 0xFFFF:
                    bad(f"word {s} exceeds 16 bits")
                if not 0 <= loc < img.memory_words:
                    bad(f"address {loc:06o} outside memory")
                img.words[loc] = v
                loc += 1
        else:
            bad("unknown line")
    if not seen_magic:
        raise ValueError("empty image file")
    if not ended:
        raise ValueError("image file has no END line (truncated?)")
    img.labels = {**img.labels, **img.symbols}
    return img
