"""Files the ``ddp116`` commands write, and how a command ends on bad input.

One place for the rules every subcommand keeps (issue 13):

- an output never replaces or deletes one of the run's inputs (`check_not_input`);
- a whole-file output (object tape, image, listing, profile table) is written to a
  temporary file beside it and renamed into place, so after an error, Ctrl-C or
  SIGTERM it is either complete or not there (`write_atomic`);
- a running output (transcript, trajectory, punch) is written as it goes and flushed,
  so a run that is stopped keeps what it made; two runs cannot write one such file
  at once (`open_stream` locks it);
- a problem is one line naming the file or option, and a non-zero exit
  (`UserError`; `run_command` turns the rest -- OSError, undecodable text, Ctrl-C,
  SIGTERM -- into such a line, so no traceback reaches the user).
"""
from __future__ import annotations

import os
import signal
import sys
import tempfile
from pathlib import Path

EXIT_ERROR = 2          # bad input or option
EXIT_INTERRUPT = 130    # Ctrl-C (128 + SIGINT), as shells report it
EXIT_TERMINATED = 143   # SIGTERM (128 + SIGTERM)
EXIT_INTERNAL = 70      # a bug of ours (EX_SOFTWARE): still one line


class UserError(Exception):
    """A one-line complaint about the user's files or options."""


def same_file(a, b) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return Path(a).resolve() == Path(b).resolve()


def check_not_input(out, inputs, what: str = "output") -> None:
    """Refuse an output that is one of the inputs (which writing would destroy)."""
    for name in inputs:
        if name is not None and same_file(out, name):
            raise UserError(f"{what} {out} is also an input; refusing to write over it")


def write_atomic(path, data: bytes | str, inputs=(), what: str = "output",
                 encoding: str = "latin-1") -> None:
    """Write the whole file through a temporary one in the same folder and a rename."""
    path = Path(path)
    check_not_input(path, inputs, what)
    if isinstance(data, str):
        data = data.encode(encoding, "replace")
    if path.is_dir():
        raise UserError(f"{what} {path} is a directory")
    try:
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    except OSError as e:
        raise UserError(f"cannot write {what} {path}: {e.strerror}") from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        if path.exists():
            os.chmod(tmp, path.stat().st_mode & 0o777)
        else:
            os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except OSError as e:
        raise UserError(f"cannot write {what} {path}: {e.strerror}") from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def open_stream(path, inputs=(), what: str = "output", binary: bool = False,
                newline: str | None = None):
    """Open a file that is written while the run goes (line-buffered text, or unbuffered
    bytes), locked against a second run writing it at the same time."""
    import fcntl
    path = Path(path)
    check_not_input(path, inputs, what)
    if path.is_dir():
        raise UserError(f"{what} {path} is a directory")
    try:
        f = open(path, "ab" if binary else "a", buffering=0 if binary else 1,
                 **({} if binary else {"encoding": "utf-8", "newline": newline}))
    except OSError as e:
        raise UserError(f"cannot write {what} {path}: {e.strerror}") from None
    try:
        fcntl.flock(f.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        f.close()
        raise UserError(f"{what} {path} is being written by another run") from None
    f.truncate(0)
    return f


def read_text(path, what: str = "file") -> str:
    """A text input (script, image, source): one line for a missing, unreadable,
    directory or not-UTF-8 file."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except IsADirectoryError:
        raise UserError(f"{what} {path} is a directory") from None
    except OSError as e:
        raise UserError(f"cannot read {what} {path}: {e.strerror}") from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data[:e.start].count(b"\n") + 1
        raise UserError(f"{what} {path}, line {line}: not text (byte {data[e.start]:#04x})") \
            from None


class Terminated(BaseException):
    """SIGTERM, raised where the program is so that every ``finally`` runs."""


def _on_sigterm(signum, frame):
    raise Terminated()


def run_command(prog: str, function, argv) -> int:
    """Run one subcommand's main(argv) so that it ends in one line, never a traceback."""
    try:
        old = signal.signal(signal.SIGTERM, _on_sigterm)
    except ValueError:              # not the main thread (a test): leave SIGTERM alone
        old = None
    try:
        return function(argv) or 0
    except UserError as e:
        print(f"{prog}: {e}", file=sys.stderr)
        return EXIT_ERROR
    except KeyboardInterrupt:
        print(f"\n{prog}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPT
    except Terminated:
        print(f"\n{prog}: terminated", file=sys.stderr)
        return EXIT_TERMINATED
    except BrokenPipeError:
        # the reader of our output went away (| head): nothing more to say
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_ERROR
    except OSError as e:
        where = f": {e.filename}" if getattr(e, "filename", None) else ""
        print(f"{prog}: {e.strerror or e}{where}", file=sys.stderr)
        return EXIT_ERROR
    except RecursionError:
        print(f"{prog}: input nested too deeply", file=sys.stderr)
        return EXIT_ERROR
    except Exception as e:      # noqa: BLE001 - the last net: a bug, said in one line
        print(f"{prog}: internal error: {type(e).__name__}: {e} (please report)",
              file=sys.stderr)
        return EXIT_INTERNAL
    finally:
        if old is not None:
            signal.signal(signal.SIGTERM, old)
