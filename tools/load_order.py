"""Find the load order of the control program that needs the fewest sector-0 links.

    python3 -m tools.load_order            # search from DEFAULT_PROGRAM, print the best
    python3 -m tools.load_order --check    # exit 1 if one move or swap beats DEFAULT_PROGRAM

An instruction reaches its own sector or sector 0 directly; any other target costs a
word of the link table (dap_src/README.md, "Layout and the sector-0 map"), and those
words count in the program's 5,000.  Which targets a sector boundary cuts off depends
on the order the files are loaded in, so the order is searched: TTYX stays first (its
start is the program's), files without relocatable words (the ABS tables) stay where
they are, the others are moved one at a time to every other place and swapped in
pairs, keeping any change that needs fewer links, until none does.  Each file is
assembled once; an order costs one link (about 10 ms).  The result is a local optimum,
not a proof: ``--restarts`` adds searches from shuffled orders.
"""
from __future__ import annotations

import argparse
import random
import sys
from contextlib import contextmanager
from pathlib import Path

from assembler import linker
from assembler.build import assemble_each
from assembler.objtape_read import read_object_tape
from tools.boot import DEFAULT_PROGRAM, ROOT

INFEASIBLE = 10 ** 6


@contextmanager
def _links_may_overflow():
    """Count the links of an order whose table would run into loaded words: the
    table's words may overlap (only counted, never run), so that the search can
    leave such orders by fewer links.  A plain link() is used for the answer."""
    base = linker._Loader

    class Counting(base):
        def overlap(self, addr, word, who, prev, what):
            if linker.LINKS in (prev, who):
                self.img.words.setdefault(addr, word & 0xFFFF)
                return
            super().overlap(addr, word, who, prev, what)

    linker._Loader = Counting
    try:
        yield
    finally:
        linker._Loader = base


class Orders:
    """The files of a program, assembled once, linked in any order."""

    def __init__(self, paths, machine="ddp116"):
        self.paths = [Path(p) for p in paths]
        results = assemble_each([(str(p), p.read_text(encoding="latin-1"))
                                 for p in self.paths], machine)
        for p, r in zip(self.paths, results):
            if r.errors:
                raise SystemExit(f"{p}: {r.errors[0]}")
        self.tapes = {p: read_object_tape(bytes(r.object))   # parsed once
                      for p, r in zip(self.paths, results)}
        self.cache: dict[tuple, int] = {}

    def links(self, order) -> int:
        """Sector-0 links the order needs (INFEASIBLE if it does not link at all)."""
        key = tuple(order)
        if key not in self.cache:
            try:
                with _links_may_overflow():
                    image = linker.link([self.tapes[p] for p in order])
                self.cache[key] = len(image.links)
            except linker.LinkError:
                self.cache[key] = INFEASIBLE
        return self.cache[key]

    def fits(self, order) -> bool:
        """The order links as boot links it (the link table stays clear of loaded words)."""
        try:
            linker.link([self.tapes[p] for p in order])
            return True
        except linker.LinkError:
            return False

    def movable(self, order) -> list[int]:
        """Places that may change: not the first file, not one without relocatable words."""
        def size(p):
            sp = linker.link([self.tapes[p]], allow_unresolved=True).subprograms
            return sum(s.end - s.base for s in sp)
        return [i for i, p in enumerate(order) if i and size(p)]

    @staticmethod
    def neighbours(order, places):
        """Every order one move (a file taken out and put in elsewhere) or one swap
        away, among ``places``; the other files keep their places."""
        files = [order[i] for i in places]
        seen = set()
        for i in range(len(files)):
            for j in range(len(files)):
                if i == j:
                    continue
                moved = list(files)
                moved.insert(j, moved.pop(i))
                swapped = list(files)
                swapped[i], swapped[j] = swapped[j], swapped[i]
                for f in (moved, swapped):
                    if tuple(f) not in seen:
                        seen.add(tuple(f))
                        out = list(order)
                        for k, p in zip(places, f):
                            out[k] = p
                        yield out

    def better_neighbour(self, order):
        """(links, order) of the best order one move or swap away that links with
        fewer links than ``order``, or None."""
        best = self.links(order) if self.fits(order) else INFEASIBLE
        cands = sorted(((self.links(n), n) for n in
                        self.neighbours(order, self.movable(order))), key=lambda c: c[0])
        return next((c for c in cands if c[0] < best and self.fits(c[1])), None)

    def descend(self, order):
        """Steepest descent from ``order`` over single moves and swaps."""
        order = list(order)
        best = self.links(order) if self.fits(order) else INFEASIBLE
        while (better := self.better_neighbour(order)) is not None:
            best, order = better
        return best, order


def relative(order) -> list[str]:
    return [p.resolve().relative_to((ROOT / "dap_src").resolve()).as_posix() for p in order]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python3 -m tools.load_order", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true",
                    help="exit 1 if a single move or swap needs fewer links than DEFAULT_PROGRAM")
    ap.add_argument("--restarts", type=int, default=0,
                    help="also search from this many shuffled orders (seeded)")
    args = ap.parse_args(argv)
    orders = Orders(DEFAULT_PROGRAM)
    now = orders.links(DEFAULT_PROGRAM) if orders.fits(DEFAULT_PROGRAM) else INFEASIBLE
    print("DEFAULT_PROGRAM: " + (f"{now} links" if now < INFEASIBLE else "does not link"))
    if args.check:
        better = orders.better_neighbour(DEFAULT_PROGRAM)
        if better:
            print(f"{better[0]} links: " + ", ".join(relative(better[1])))
        return 1 if better else 0
    best, order = orders.descend(DEFAULT_PROGRAM)
    rng = random.Random(1967)
    for _ in range(args.restarts):
        start = list(DEFAULT_PROGRAM)
        places = orders.movable(start)
        picked = [start[i] for i in places]
        rng.shuffle(picked)
        for i, p in zip(places, picked):
            start[i] = p
        n, o = orders.descend(start)
        if n < best:
            best, order = n, o
    print(f"best found: {best} links")
    print(", ".join(f'"{r}"' for r in relative(order)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
