"""The DAP library session of tests/dap/harness.py with the arm attached.

``ArmSession`` is a ``harness.Session`` whose machine has the GPI on '40 and a
ServoPlant behind it (``tools.arm.attach_arm``), and whose library is the
arithmetic and teletype library plus the installation tables, the manipulator
I/O routines and the hand position control (grid tables, hand.dap)::

    s = ArmSession(initial_counts=[...])
    s.put("FMV", words)                   # any library label (entry name)
    r = s.call("FBUF")                    # JST FBUF, run to the driver's HLT
    s.get("OBUF", 7)
    s.gpi.reports, s.plant.peak_current

The plant remembers its peak breaker current, and every
``OTA '40`` that reached a buffer can be logged with its machine time
(``log_outputs``).
"""
from __future__ import annotations

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "dap"))

import harness  # noqa: E402
from manipulator_model.plant import ServoPlant  # noqa: E402
from gpi_device import GPI  # noqa: E402
from gpi_device.gpi import GPI_ADDRESS  # noqa: E402
from tools.arm import attach_arm  # noqa: E402

#: the library, the tables and the manipulator routines, in the order that needs the
#: fewest intersector links (the sector-0 link table must stay below the work areas:
#: dap_src/README.md's map)
LIBS = ("tables/install.dap", "manip/obst.dap", "manip/manio.dap", "lib/tty.dap",
        "manip/hand.dap", "tables/grid.dap", "lib/arith.dap")


class MeteredPlant(ServoPlant):
    """A ServoPlant that remembers every buffer change it was handed (time, axis,
    value); the peak breaker current is the plant's own ``peak_current``."""

    def __init__(self, *a, **kw):
        super().__init__(*a, **kw)
        self.buffer_log: list[tuple[float, int, int]] = []

    def set_buffer(self, axis, value, t=None):
        self.buffer_log.append((t, axis, value))
        return super().set_buffer(axis, value, t)


def signed(w: int) -> int:
    return harness.signed(w)


class ArmSession(harness.Session):
    def __init__(self, initial_counts=None, initial_buffers="track", **plant_kw):
        super().__init__(LIBS)
        self.plant = MeteredPlant(initial_counts=initial_counts, **plant_kw)
        if initial_buffers == "track":
            self.gpi, _ = attach_arm(self.machine, plant=self.plant)
        else:                             # buffers not (yet) tracking the pots
            self.gpi = self.machine.bus.attach(
                GPI(self.plant, initial_buffers=initial_buffers), GPI_ADDRESS)
        self._first = self.program("IMVR", args=(), data=())
        self.load(self._first)            # library words in memory from now on
        self.symbols = dict(self._first.image.symbols)

    def addr(self, name: str) -> int:
        return self.symbols[name]

    def put(self, name: str, words) -> None:
        self.machine.deposit(self.addr(name), [int(w) & 0xFFFF for w in words])

    def get(self, name: str, count: int = 1) -> list[int]:
        return self.machine.examine(self.addr(name), count)

    def get_signed(self, name: str, count: int = 1) -> list[int]:
        return [signed(w) for w in self.get(name, count)]

    def common(self, pointer: str, count: int) -> list[int]:
        """Signed words of a common work area reached through an (indexed) address
        word of the program, e.g. ``common("GTTA", 375)``: the grid time table."""
        base = self.get(pointer)[0] & 0o37777
        return [signed(w) for w in self.machine.examine(base, count)]

    def idle(self, seconds: float) -> None:
        """Let machine time pass with the CPU in a ``JMP *`` loop at '70 (sector 0,
        below the link table): the arm and the logic run on their own."""
        m = self.machine
        saved = m.memory[0o70]
        m.memory[0o70] = 0o002070
        m.cpu.p = 0o70
        m.cpu.run(m.cpu.cycles + m.clock.us(seconds * 1e6))
        m.memory[0o70] = saved

    @property
    def seconds(self) -> float:
        return self.machine.seconds

    def ocp_log(self):
        """From now on record every OCP on '40 as (function, machine seconds)."""
        log = []
        inner = self.gpi.ocp

        def ocp(fn, dev):
            log.append((fn, self.machine.clock.seconds()))
            return inner(fn, dev)
        self.gpi.ocp = ocp
        return log

    def rules(self) -> list[int]:
        return [r.rule for r in self.gpi.reports]
