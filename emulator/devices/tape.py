"""Paper tape images: one 8-bit frame per byte (the .ptp format)."""
from __future__ import annotations

#: Frames on a reel of paper tape (about 2,500 m at 10 frames an inch): the longest tape
#: the reader takes and the punch punches (choice).  Bounds the reading of a file such
#: as /dev/zero, which never ends.
REEL_FRAMES = 1_000_000


class TapeError(ValueError):
    """A file that cannot be a tape (one line naming it)."""


def read_tape_file(path, limit: int = REEL_FRAMES) -> bytes:
    """The frames of a tape file, at most ``limit`` of them (TapeError beyond)."""
    try:
        with open(path, "rb") as f:
            data = f.read(limit + 1)
    except IsADirectoryError:
        raise TapeError(f"{path} is a directory, not a tape") from None
    except OSError as e:
        raise TapeError(f"cannot read tape {path}: {e.strerror}") from None
    except ValueError as e:                       # e.g. a NUL in the name
        raise TapeError(f"cannot read tape {path!r}: {e}") from None
    if len(data) > limit:
        raise TapeError(f"{path} is longer than a reel of tape ({limit:,} frames)")
    return data


class TapeImage:
    """A tape in the reader: frames and a read position."""

    def __init__(self, frames: bytes = b"", name: str = ""):
        self.frames = bytes(frames)
        self.pos = 0
        self.name = name

    @classmethod
    def from_file(cls, path, ascii_mode: bool = False) -> "TapeImage":
        data = read_tape_file(path)
        if ascii_mode:
            data = ascii_to_tape(data)
        return cls(data, str(path))

    @property
    def at_end(self) -> bool:
        return self.pos >= len(self.frames)

    def read(self) -> int | None:
        if self.pos >= len(self.frames):
            return None
        ch = self.frames[self.pos]
        self.pos += 1
        return ch


def ascii_to_tape(text: bytes) -> bytes:
    """Host text to the ASR tape convention DAP-16 reads: bit 8 set; each line ends
    CR, X-OFF, RUBOUT and LF; the file ends EOM, X-OFF, RUBOUT (dap16.md 2.4)."""
    out = bytearray()
    for line in text.decode("ascii", "replace").splitlines():
        for ch in line.upper():
            out.append((ord(ch) & 0o177) | 0o200)
        out += bytes((0o215, 0o223, 0o377, 0o212))
    out += bytes((0o203, 0o223, 0o377))
    return bytes(out)
