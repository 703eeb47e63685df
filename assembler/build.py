"""Several source files, several programs: assemble each FILE as DAP-16 did each card
deck (its own program, its own object tape) and load them with LDR-APM's rules.

This is the one place where ``asm --format slst|image``, ``link`` and ``boot`` turn
sources and object tapes into a memory image, so the three cannot disagree.  Object
tapes carry only entry names; the labels of the sources assembled here are kept with
the image (``Image.labels``) for symbolic addresses, the load map and ``.img`` files.
"""
from __future__ import annotations

from .assemble import Result, assemble
from .linker import Image, link
from .symbols import LABEL


def assemble_each(sources: list[tuple[str, str]], machine: str, **options) -> list[Result]:
    """One :class:`Result` per (name, text), each assembled as its own program."""
    return [assemble([src], machine=machine, **options) for src in sources]


def link_parts(parts: list, **link_options) -> Image:
    """Link assembled programs (:class:`Result`) and object tapes (bytes), in order.

    Every label of an assembled program is entered in ``image.labels`` at its loaded
    address; a name defined in several programs keeps its first address (entry names
    are in ``image.symbols`` and always win)."""
    tapes = [p.object if isinstance(p, Result) else p for p in parts]
    image = link(tapes, **link_options)
    labels: dict[str, int] = {}
    for sp in image.subprograms:
        part = parts[sp.tape] if sp.source == "object" else None
        if not isinstance(part, Result):
            continue
        for sym in part.symbols.values():
            if sym.kind == LABEL and sym.defined and sym.name not in labels:
                labels[sym.name] = ((sp.base + sym.value) if sym.rel else sym.value) & 0x7FFF
    labels.update(image.symbols)
    image.labels = labels
    return image
