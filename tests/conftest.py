"""Session-wide fixtures of the whole suite."""
from __future__ import annotations

import gc
import inspect
import pickle
from pathlib import Path

import pytest

import assembler.assemble
import assembler.build
import tools.boot


def _remembered(real, key_of):
    """``real`` remembered by ``key_of`` of its arguments (None: not remembered).  Each
    call gets its own copy of the result, as a fresh call would give it (a pickle of
    it, made once: a third of the time of copy.deepcopy); a call that raises is not
    remembered (it raises its error each time)."""
    kept = {}

    def remembered(*args, **kwargs):
        key = key_of(*args, **kwargs)
        if key is None:
            return real(*args, **kwargs)
        if key in kept:
            return pickle.loads(kept[key])
        result = real(*args, **kwargs)
        kept[key] = pickle.dumps(result, pickle.HIGHEST_PROTOCOL)
        return result
    return remembered


def _image_key(paths, machine):
    """``build_image`` by what it reads (each file's bytes, the machine model, the
    memory size): the suite boots the same program in-process dozens of times
    (``ddp116 boot``, ``profile``, ``plot`` through ``tools.cli.main``)."""
    try:
        return (machine.model.name, len(machine.memory),
                tuple((str(p), Path(p).read_bytes()) for p in paths))
    except OSError:
        return None


#: assemble()'s options and their defaults: an option given with its default value is
#: the same assembly as one left out (``asm`` gives them all, ``boot`` none)
_DEFAULTS = {name: p.default for name, p in
             inspect.signature(assembler.assemble.assemble).parameters.items()
             if p.kind is p.KEYWORD_ONLY}


def _assembly_key(sources, machine, **options):
    """``assemble`` as ``assembler.build`` calls it (``asm``, ``link``, ``boot`` and
    tools.load_order) by its whole input: each file's name and text, the machine, the
    options.  The command-line tests assemble the program's sixteen files again and
    again (a copy takes a sixth of the time of assembling again)."""
    given = tuple(sorted((k, v) for k, v in options.items()
                         if not (k in _DEFAULTS and type(v) is type(_DEFAULTS[k])
                                 and v == _DEFAULTS[k])))
    return tuple(tuple(s) for s in sources), machine, given


@pytest.fixture(scope="session", autouse=True)
def assembled_once():
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(tools.boot, "build_image",
                   _remembered(tools.boot.build_image, _image_key))
        mp.setattr(assembler.build, "assemble",
                   _remembered(assembler.build.assemble, _assembly_key))
        yield


#: the cyclic collector's thresholds for the test run (Python's: 700, 10, 10).  A
#: machine is a web of closures with lists of 16K-128K words (memory, block tables)
#: that every collection of its generation walks; most machines are dropped within
#: a test, so collecting the youngest generation after 5,000 allocations, not 700,
#: finds more of them already dead, and fewer live ones are walked again in the older
#: generations (whole suite: 11.4 -> 7.4 s in the collector, peak memory 345 -> 369 MB)
GC_THRESHOLDS = (5000, 20, 10)


def pytest_collection_finish(session):
    """What collection built (modules, numpy, the test items) lives to the end of the
    run: frozen out of the cyclic collector's way, so that its full collections, run
    as the tests make and drop machines, do not walk all of it again each time."""
    gc.collect()
    gc.freeze()
    gc.set_threshold(*GC_THRESHOLDS)
