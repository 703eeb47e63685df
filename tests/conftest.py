"""Session-wide fixtures of the whole suite."""
from __future__ import annotations

import copy
import gc
import pickle
from pathlib import Path

import pytest

import assembler.build
import tools.boot


def _memo(real):
    """``build_image`` remembered by what it reads (each file's bytes, the machine
    model, the memory size): the suite boots the same program in-process dozens of
    times (``ddp116 boot``, ``profile``, ``plot`` through ``tools.cli.main``).  Each
    call gets its own copy of the image, as a fresh assembly would give it; a build
    that fails is not remembered (it raises its error each time)."""
    images = {}

    def build_image(paths, machine):
        try:
            key = (machine.model.name, len(machine.memory),
                   tuple((str(p), Path(p).read_bytes()) for p in paths))
        except OSError:
            return real(paths, machine)
        if key not in images:
            images[key] = real(paths, machine)
        return copy.deepcopy(images[key])
    return build_image


def _assembled(real):
    """``assemble`` as ``assembler.build`` calls it (``asm``, ``link``, ``boot`` and
    tools.load_order), remembered by its whole input: each file's name and text, the
    machine, the options.  The command-line tests assemble the program's sixteen files
    again and again; each call gets its own copy of the result (a pickle of it, made
    once: a third of the time of copy.deepcopy, a sixth of assembling again)."""
    results = {}

    def assemble(sources, machine, **options):
        key = (tuple(tuple(s) for s in sources), machine, tuple(sorted(options.items())))
        if key in results:
            return pickle.loads(results[key])
        result = real(sources, machine, **options)
        results[key] = pickle.dumps(result, pickle.HIGHEST_PROTOCOL)
        return result
    return assemble


@pytest.fixture(scope="session", autouse=True)
def assembled_once():
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(tools.boot, "build_image", _memo(tools.boot.build_image))
        mp.setattr(assembler.build, "assemble", _assembled(assembler.build.assemble))
        yield


def pytest_collection_finish(session):
    """What collection built (modules, numpy, the test items) lives to the end of the
    run: frozen out of the cyclic collector's way, so that its full collections, run
    as the tests make and drop machines, do not walk all of it again each time."""
    gc.collect()
    gc.freeze()
