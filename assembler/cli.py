"""`ddp116 asm`: assemble DAP-16 source files from the command line.

Each FILE is its own program (DAP-16 assembled one card deck at a time); with
``--format obj`` their object tapes follow one another on the output tape, with
``slst`` or ``image`` they are linked by LDR-APM's rules (assembler/build.py).

Exit status 0 only when there are no errors; with errors the object/image is
not written (and a stale one of the same name is removed), so nothing can be
mistaken for good output.  The listing is always written when asked for,
because it is where DAP's flags are shown.  Outputs go through a temporary file
and a rename (tools/outfiles.py) and never replace an input file.
"""
from __future__ import annotations

import argparse
import os
import sys

from tools.outfiles import UserError, check_not_input, write_atomic

from .build import assemble_each, link_parts
from .linker import LinkError, write_map
from .objtape_read import ObjectTapeError
from .opcodes import MACHINES
from .slst import SlstError

FORMATS = ("obj", "slst", "image")
SUFFIX = {"obj": ".obj", "slst": ".slst", "image": ".img"}


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="ddp116 asm",
        description="Assemble DAP-16 Mod 2 source (card-image or backslash free form) into a "
                    "DAP-16 relocatable object tape, or link it into a self-loading tape or a "
                    "memory image.")
    p.add_argument("files", nargs="+", metavar="FILE",
                   help="source files; each is its own program (as each card deck was for "
                        "DAP-16), linked in the order given for slst/image")
    p.add_argument("-o", "--output", metavar="OUT",
                   help="output file (default: first FILE with .obj/.slst/.img)")
    p.add_argument("--listing", metavar="FILE", help="write the DAP-16 style listing here")
    p.add_argument("--format", choices=FORMATS, default="obj",
                   help="obj: DAP-16 object tape (default); slst: self-loading system tape; "
                        "image: loaded memory image (text)")
    p.add_argument("--machine", choices=MACHINES, default="ddp116",
                   help="instruction set to check against (default ddp116 = CF1)")
    p.add_argument("--origin", metavar="ADDR", default=None,
                   help="load origin for slst/image (octal with a leading ' or 0o, "
                        "else decimal; default '1000)")
    p.add_argument("--map", metavar="FILE",
                   help="with slst/image: write the load map (entries and labels) here")
    p.add_argument("--xref", action="store_true", help="add a cross reference to the listing")
    p.add_argument("--reloc-flags", action="store_true",
                   help="mark relocatable words with R after the object column of the listing "
                        "(not part of DAP's layout)")
    return p


def parse_address(text: str) -> int:
    t = text.strip()
    if t.startswith("'"):
        return int(t[1:], 8)
    if t.lower().startswith("0o"):
        return int(t[2:], 8)
    if t.lower().startswith("0x"):
        return int(t[2:], 16)
    return int(t, 10)


def link_output(fmt: str, image, go: bool) -> bytes:
    """The bytes of an image in ``fmt`` (slst: a self-loading tape that starts the
    program after loading when ``go`` and the image has a start address)."""
    from .linker import write_image
    from .slst import write_slst
    if fmt == "image":
        return write_image(image).encode("ascii")
    return write_slst(image, start=image.start if go else None,
                      memory_words=image.memory_words)


def _plural(n: int, word: str) -> str:
    return f"{n} {word}{'s' if n != 1 else ''}"


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv and argv[0] == "asm" and not os.path.exists("asm"):
        argv = argv[1:]
    args = _parser().parse_args(argv)
    try:
        return _run(args)
    except UserError as e:
        print(f"ddp116 asm: {e}", file=sys.stderr)
        return 2


def _outputs(args, out: str, inputs: list[str]) -> None:
    """Refuse, before any work, an output that would destroy an input."""
    try:
        check_not_input(out, inputs, "output")
    except UserError as e:
        raise UserError(f"{e}{'' if args.output else '; give -o'}") from None
    for option, name in (("listing", getattr(args, "listing", None)), ("map", args.map)):
        if name and name != "-":
            check_not_input(name, inputs + [out], option)


def _run(args) -> int:
    out = args.output or os.path.splitext(args.files[0])[0] + SUFFIX[args.format]
    _outputs(args, out, args.files)
    origin = None
    if args.origin is not None:
        try:
            origin = parse_address(args.origin)
        except ValueError:
            print(f"ddp116 asm: bad --origin {args.origin!r}", file=sys.stderr)
            return 2
    sources = []
    for name in args.files:
        try:
            with open(name, encoding="latin-1") as f:
                sources.append((name, f.read()))
        except OSError as e:
            print(f"ddp116 asm: cannot read {name}: {e.strerror}", file=sys.stderr)
            return 2
    results = assemble_each(sources, args.machine, cross_reference=args.xref,
                            reloc_flags=args.reloc_flags)
    for r in results:
        for d in r.diagnostics:
            print(d, file=sys.stderr)
    if args.listing:
        write_atomic(args.listing, "".join(r.listing for r in results), what="listing")
    errors = sum(len(r.errors) for r in results)
    flags = sum(r.flag_count for r in results)
    warnings = sum(len(r.warnings) for r in results)
    size = sum(r.size for r in results)
    if errors:
        if os.path.isfile(out):
            os.remove(out)          # stale output of an earlier run (never an input: checked)
        print(f"ddp116 asm: {_plural(errors, 'error')} ({_plural(flags, 'DAP flag')}); "
              f"{out} not written", file=sys.stderr)
        return 1
    if args.format == "obj":
        # one object tape per program, one after the other, as LDR-APM reads them
        data = b"".join(r.object for r in results)
        image = None
    else:
        try:
            kwargs = {} if origin is None else {"origin": origin}
            image = link_parts(results, **kwargs)
        except LinkError as e:
            print(f"ddp116 asm: link failed: {e}", file=sys.stderr)
            return 1
        try:
            data = link_output(args.format, image, image.start is not None)
        except SlstError as e:
            print(f"ddp116 asm: {e}", file=sys.stderr)
            return 1
    if args.map and image is None:
        print("ddp116 asm: --map needs --format slst or image", file=sys.stderr)
        return 2
    write_atomic(out, data)
    if args.map:
        write_atomic(args.map, write_map(image), what="map")
    print(f"{out}: {size} words ({size:o} octal), {_plural(warnings, 'warning')}")
    return 0


def _link_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="ddp116 link",
        description="Load DAP-16 object tapes (punched by ddp116 asm or by the original "
                    "DAP-16) by LDR-APM's rules into a self-loading tape or a memory image, "
                    "with a load map.")
    p.add_argument("objects", nargs="+", metavar="OBJ", help="object tapes, loaded in order")
    p.add_argument("-o", "--output", metavar="OUT",
                   help="output file (default: first OBJ with .slst/.img)")
    p.add_argument("--format", choices=("slst", "image"), default="slst",
                   help="slst: self-loading system tape (default); image: memory image (text)")
    p.add_argument("--map", metavar="FILE", help="write the load map here ('-': standard output)")
    p.add_argument("--origin", metavar="ADDR", default=None,
                   help="first relocatable location (default '1000)")
    p.add_argument("--memory", metavar="WORDS", default="8192",
                   help="memory size the program must fit (default 8192; 16K, 32K ...)")
    return p


def link_main(argv: list[str]) -> int:
    args = _link_parser().parse_args(argv)
    try:
        return _link(args)
    except UserError as e:
        print(f"ddp116 link: {e}", file=sys.stderr)
        return 2


def _link(args) -> int:
    out = args.output or os.path.splitext(args.objects[0])[0] + SUFFIX[args.format]
    _outputs(args, out, args.objects)
    options = {}
    try:
        if args.origin is not None:
            options["origin"] = parse_address(args.origin)
        options["memory_words"] = parse_words(args.memory)
    except ValueError as e:
        print(f"ddp116 link: {e}", file=sys.stderr)
        return 2
    tapes = []
    for name in args.objects:
        try:
            with open(name, "rb") as f:
                tapes.append(f.read())
        except OSError as e:
            print(f"ddp116 link: cannot read {name}: {e.strerror}", file=sys.stderr)
            return 2
    try:
        image = link_parts(tapes, **options)
        data = link_output(args.format, image, image.start is not None)
    except (LinkError, ObjectTapeError, SlstError) as e:
        print(f"ddp116 link: {e}", file=sys.stderr)
        return 1
    write_atomic(out, data)
    if args.map == "-":
        sys.stdout.write(write_map(image))
    elif args.map:
        write_atomic(args.map, write_map(image), what="map")
    size = len(image.program_addresses())
    print(f"{out}: {size} words ({size:o} octal), start "
          f"{'none' if image.start is None else format(image.start, '06o')}")
    return 0


def parse_words(text: str) -> int:
    """A memory size in words: 8192, '20000, 8K (K = 1024, as SIMH and h16 write it)."""
    t = text.strip()
    try:
        if t[-1:].upper() == "K":
            return int(t[:-1], 10) * 1024
        return parse_address(t)
    except ValueError:
        raise ValueError(f"memory size {text!r}: words (8192) or K (8K, 32K)") from None


if __name__ == "__main__":
    sys.exit(main())
