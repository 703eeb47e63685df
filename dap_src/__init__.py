"""The DAP-16 sources of the control program and the demo, shipped as package data so
that an installed ``ddp116 boot`` finds them where pip put them (importlib.resources)."""
from importlib.resources import files
from pathlib import Path


def source(relative: str) -> Path:
    """The file ``relative`` (e.g. ``exec/ttyx.dap``) of this package, on disk."""
    return Path(str(files(__name__).joinpath(relative)))
