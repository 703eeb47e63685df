"""ddp116 tape: make, list and edit task tapes for the AUTO Exec (docs/tape.md).

    ddp116 tape make TASK.txt -o TASK.ptp    one block a line: hand X 10 Y -3 ...
    ddp116 tape list TASK.ptp                every block, in the form make reads
    ddp116 tape ignore TASK.ptp N            delete block N (punch over its frame)
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

from tools import tasktape as tt


def build_parser():
    p = argparse.ArgumentParser(prog="ddp116 tape", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    m = sub.add_parser("make", help="punch a tape from a task file")
    m.add_argument("task")
    m.add_argument("-o", "--output", help="tape file (default: TASK with .ptp)")
    ls = sub.add_parser("list", help="list the blocks of a tape")
    ls.add_argument("tape")
    ig = sub.add_parser("ignore", help="delete block N of a tape the 1967 way")
    ig.add_argument("tape")
    ig.add_argument("number", help="block number, 1 = the first")
    return p


class Failure(Exception):
    """A one-line message for the user, starting with the file it is about
    (FILE:LINE: or FILE: frame N:); the command exits 1."""


def write_atomically(path: Path, data: bytes) -> None:
    """The old file stays whole until the new one is complete."""
    fd, tmp = tempfile.mkstemp(dir=path.parent or ".", prefix=f".{path.name}.")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def read_file(path: Path, mode="rb"):
    try:
        return path.read_bytes() if mode == "rb" else path.read_text()
    except FileNotFoundError:
        raise Failure(f"{path}: no such file") from None
    except IsADirectoryError:
        raise Failure(f"{path}: is a directory") from None
    except UnicodeDecodeError as e:
        raise Failure(f"{path}: not a text file ({e.reason} at byte {e.start})") from None
    except OSError as e:
        raise Failure(f"{path}: {e.strerror}") from None


def make(args) -> None:
    src = Path(args.task)
    try:
        blocks = tt.parse_task(read_file(src, "r"))
    except tt.TaskError as e:
        raise Failure(f"{src}:{e.line}: {e}") from None
    out = Path(args.output) if args.output else src.with_suffix(".ptp")
    if out.resolve() == src.resolve():
        raise Failure(f"{out}: the tape would overwrite its task file")
    try:
        write_atomically(out, tt.tape_bytes(blocks))
    except OSError as e:
        raise Failure(f"{out}: {e.strerror}") from None
    print(f"{out}: {len(blocks)} blocks")


def list_tape(args) -> None:
    path = Path(args.tape)
    data = read_file(path)
    blocks = []
    try:
        for b in tt.read_tape(data):
            blocks.append(b)
    except tt.TapeError as e:
        width = _width(blocks)
        for b in blocks:
            print(f"{tt.format_block(b):<{width}}  {tt.describe(b)}")
        raise Failure(f"{path}: frame {e.offset}: {e}") from None
    width = _width(blocks)
    for b in blocks:
        print(f"{tt.format_block(b):<{width}}  {tt.describe(b)}")
    if not blocks:
        print(f"# {path}: no blocks")


def _width(blocks):
    return max((len(tt.format_block(b)) for b in blocks), default=0)


def ignore(args) -> None:
    path = Path(args.tape)
    data = bytearray(read_file(path))
    try:
        n = int(args.number)
    except ValueError:
        raise Failure(f"{path}: block number {args.number!r}: a whole number, 1 = the first") from None
    try:
        blocks = list(tt.read_tape(bytes(data)))
    except tt.TapeError as e:
        raise Failure(f"{path}: frame {e.offset}: {e}") from None
    if not 1 <= n <= len(blocks):
        raise Failure(f"{path}: no block {n} (the tape has {len(blocks)})")
    b = blocks[n - 1]
    frame = b.offset + 3 + 2 * len(b.words) + 2
    if b.deleted:
        print(f"{path}: block {n} was already deleted")
        return
    data[frame] = tt.DELETED
    try:
        write_atomically(path, bytes(data))
    except OSError as e:
        raise Failure(f"{path}: {e.strerror}") from None
    print(f"{path}: block {n} deleted (frame {frame} punched over)")


def main(argv) -> int:
    args = build_parser().parse_args(argv)
    try:
        {"make": make, "list": list_tape, "ignore": ignore}[args.cmd](args)
    except Failure as e:
        sys.stdout.flush()
        print(e, file=sys.stderr)       # every message starts with its file
        return 1
    except BrokenPipeError:             # e.g. piped into head
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    except KeyboardInterrupt:
        print(f"ddp116 tape {args.cmd}: interrupted", file=sys.stderr)
        return 130
    return 0
