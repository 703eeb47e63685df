"""The physical arm: seven servo loops, hand relays, operator's panel and breaker.

``ServoPlant`` implements ``interface.ArmPlant``.  Everything is vectorised over the
seven axes (buffer order SP EP WP SR X Y Z) and integrated on a fixed grid of
``PLANT_DT`` (1 ms) in machine time; inputs that arrive at time t take effect from the
first grid step after t (a zero-order hold), so the result depends only on the
sequence of (input, time) pairs, never on how often ``advance_to`` is called, and
never on the host clock.  While nothing moves the plant jumps over time at no cost.

Per axis, per step (all positions and errors in buffer counts):

    bridge      u  = D/A(buffer) - pot                       (10-bit D/A, ideal ladder)
    filter      two cascaded first-order sections, -3 dB at 20 cps (exact ZOH update)
    null det.   above = f > +dz, below = f < -dz              (dz = NULL_DEAD_ZONE)
    amplifier   Computer Control: d = clip(f/prop_band - EMF*v/vmax, -1, 1),
                d = 0 inside the dead band |f| < AMP_DEAD_BAND (stiction bias model);
                Manual: d = panel lever (0 inside LEVER_DEAD_BAND)
    limits      d > 0 at the upper end or d < 0 at the lower end -> d = 0
    breaker     I = sum(run*|d| + surge), surge += surge_amps*(rise of |d|), decays
                with surge_tau; I > 15 A trips: all drives 0 until reset_breaker()
    motor       v -> d*vmax with time constant MOTOR_TAU; pot += v dt (exact),
                clamped to the travel (the limb stops at the switch)

The constants are in ``constants.py`` and their reasons in docs/hardware.md.
"""
from __future__ import annotations

import csv
import math
from typing import Sequence

import numpy as np

from . import constants as C
from .kinematics import (HI_COUNTS, LO_COUNTS, RATE_COUNTS, counts_to_units,
                         forward_counts)
from .panel import Panel

_EPS = 1e-9


class ServoPlant:
    """The Case manipulator behind the control logic (implements ArmPlant)."""

    def __init__(self, panel: Panel | None = None,
                 initial_counts: Sequence[float] | None = None,
                 dt: float = C.PLANT_DT, computer_control: bool = False,
                 grip: float = C.GRIP_REST, rotation: float = C.ROTATION_REST,
                 hand_length: float | None = None) -> None:
        self.panel = panel if panel is not None else Panel()
        self.dt = float(dt)
        self.hand_length = C.GEOMETRY.N if hand_length is None else float(hand_length)
        pos = np.array(C.REST_COUNTS if initial_counts is None else initial_counts,
                       dtype=float)
        if pos.shape != (C.N_AXES,):
            raise ValueError("initial_counts needs one value per axis")
        # The state is kept per axis in lists of floats: a step works axis by axis
        # and leaves an axis at rest alone (same IEEE arithmetic as vectors would).
        pos = np.clip(pos, LO_COUNTS, HI_COUNTS)
        self._pos = pos.tolist()
        self._vel = [0.0] * C.N_AXES
        # The buffers start equal to the nearest count: no error at power-on.
        self._buffer = np.clip(np.rint(pos), 0, C.MAX_COUNT).tolist()
        u = [b - q for b, q in zip(self._buffer, self._pos)]
        self._f1 = list(u)
        self._f2 = list(u)
        self._drive = [0.0] * C.N_AXES
        self._surge = [0.0] * C.N_AXES
        self._current = 0.0
        self._computer = bool(computer_control)
        self._hand_bits = 0
        self.grip = float(grip)
        self.rotation = float(rotation)
        self._grip_dir = 0
        self._rot_dir = 0
        self._tripped = False
        self.trip_time: float | None = None
        self.trip_count = 0
        self._n = 0  # grid steps done: time = n * dt
        self._t_last = 0.0
        self._quiet = False
        # called when an operator's input (lever, hand switch, breaker) may set a
        # plant at rest moving again: the control logic's ticks start again
        self.on_disturb = None
        self._null = tuple((f > C.NULL_DEAD_ZONE, f < -C.NULL_DEAD_ZONE) for f in self._f2)
        # per-axis constants
        self._vmax = RATE_COUNTS.tolist()
        self._lo = LO_COUNTS.tolist()
        self._hi = HI_COUNTS.tolist()
        self._amp_db = [a.amp_dead_band for a in C.AXIS_TABLE]
        self._dz = [a.dead_zone for a in C.AXIS_TABLE]
        self._inv_prop = [1.0 / a.prop_band for a in C.AXIS_TABLE]
        self._emf_per_v = [C.EMF_FEEDBACK / v for v in self._vmax]
        self._hi_sw = [h - _EPS for h in self._hi]
        self._lo_sw = [lo + _EPS for lo in self._lo]
        self._stick = [C.STICTION_SPEED * v for v in self._vmax]
        # exact discretisation factors
        tau = C.FILTER_TAU
        self._fa = math.exp(-self.dt / tau)
        self._fb = (self.dt / tau) * self._fa
        self._ma = math.exp(-self.dt / C.MOTOR_TAU)
        self._mb = C.MOTOR_TAU * (1.0 - self._ma)  # integral of the decaying part
        self._sa = math.exp(-self.dt / C.BREAKER.surge_tau)
        # recorder
        self._rec_file = None
        self._rec_writer = None
        self._rec_every = 0
        self._rec_last = None        # the last row written, less its time

    # ------------------------------------------------------------------ ArmPlant
    def advance_to(self, t: float) -> None:
        """Integrate up to machine time t (the last grid point <= t)."""
        self._check_time(t)
        target = int(math.floor(t / self.dt + 1e-6))
        wrote = False
        while self._n < target:
            if self._quiet and self._still_quiet():
                # Nothing can change until an input does: jump (the recorder keeps
                # the state the arm came to rest in, once).
                if self._rec_writer is not None:
                    wrote = self._write_row() or wrote
                self._n = target
                break
            self._step()
            self._n += 1
            if self._rec_writer is not None and self._n % self._rec_every == 0:
                wrote = self._write_row() or wrote
        if wrote:
            self._rec_file.flush()

    def set_buffer(self, axis: int, counts: int, t: float) -> None:
        c = int(counts)
        if not 0 <= c <= C.MAX_COUNT:
            raise ValueError(f"buffer value {counts} outside 0..{C.MAX_COUNT}")
        self.advance_to(t)
        self._buffer[C.axis_index(axis)] = float(c)
        self._quiet = False

    def set_computer_control(self, on: bool, t: float) -> None:
        self.advance_to(t)
        self._computer = bool(on)
        self._quiet = False

    def set_hand(self, bits: int, t: float) -> None:
        self.advance_to(t)
        self._hand_bits = int(bits) & C.HAND_WORD_MASK
        self._quiet = False

    def null_lines(self) -> tuple[tuple[bool, bool], ...]:
        return self._null

    def pot_counts(self) -> list[float]:
        return list(self._pos)

    @property
    def breaker_tripped(self) -> bool:
        return self._tripped

    @property
    def at_rest(self) -> bool:
        """Nothing in the plant can change until an input does: no step is taken
        while it holds, and the null lines stay as they are."""
        return self._quiet and self._still_quiet()

    def _disturbed(self) -> None:
        self._quiet = False
        if self.on_disturb is not None:
            self.on_disturb()

    # ------------------------------------------------------------- extensions
    def reset_breaker(self, t: float | None = None) -> None:
        """Close the breaker again (operator action).  Motors whose drive is non-zero
        start again at once, with their surges: reset it in Manual mode with the
        levers neutral, or it may trip again."""
        if t is not None:
            self.advance_to(t)
        if not self._tripped:
            return
        self._tripped = False
        self._surge[:] = [0.0] * C.N_AXES
        self._drive[:] = [0.0] * C.N_AXES
        self._disturbed()

    def set_lever(self, axis: int | str, value: float, t: float | None = None) -> None:
        """Move a panel rate lever at machine time t (default: the plant's time)."""
        if t is not None:
            self.advance_to(t)
        self.panel.set_lever(axis, value)
        self._disturbed()

    def set_panel_hand(self, grip: int = 0, rotate: int = 0,
                       t: float | None = None) -> None:
        """Panel hand switches (grip +1 open / -1 close, rotate +1 CCW / -1 CW)."""
        if t is not None:
            self.advance_to(t)
        self.panel.set_grip(grip)
        self.panel.set_rotate(rotate)
        self._disturbed()

    @staticmethod
    def rest_position() -> tuple[int, ...]:
        """Buffer counts of the rest position (constants.REST_COUNTS)."""
        return C.REST_COUNTS

    @property
    def time(self) -> float:
        """Machine time of the plant's state (a multiple of dt)."""
        return self._n * self.dt

    @property
    def computer_control(self) -> bool:
        return self._computer

    @property
    def buffers(self) -> list[int]:
        return [int(b) for b in self._buffer]

    def _pos_array(self) -> np.ndarray:
        return np.array(self._pos)

    @property
    def current(self) -> float:
        """Motor supply current through the breaker, amperes (last step)."""
        return self._current

    def error_status_word(self) -> int:
        """The null lines as the error status word (constants.ERROR_BITS)."""
        return C.error_status_word(self.null_lines())

    def filtered_error(self) -> list[float]:
        """Per axis the active filter's output (counts of error, set point minus
        position) that the null detector and the amplifier see."""
        return list(self._f2)

    def limit_switches(self) -> list[tuple[bool, bool]]:
        """Per axis (at lower limit, at upper limit)."""
        return [(p <= lo + _EPS, p >= hi - _EPS)
                for p, lo, hi in zip(self._pos, self._lo, self._hi)]

    def units(self) -> np.ndarray:
        """Axis positions in engineering units (degrees / inches)."""
        return counts_to_units(self._pos_array())

    def hand_variables(self) -> np.ndarray:
        """HX HY HZ (in), W R (deg) of the present position."""
        return forward_counts(self._pos_array(), n=self.hand_length)

    def state(self) -> dict:
        """Snapshot of everything observable."""
        units = self.units()
        hv = self.hand_variables()
        return {
            "time": self.time,
            "counts": self.pot_counts(),
            "units": {a.name: float(units[a.index]) for a in C.AXIS_TABLE},
            "velocity_counts": list(self._vel),
            "buffers": self.buffers,
            "drive": list(self._drive),
            "null_lines": list(self.null_lines()),
            "error_status": self.error_status_word(),
            "hand": {k: float(v) for k, v in zip(("HX", "HY", "HZ", "W", "R"), hv)},
            "below_floor": bool(hv[2] < C.GEOMETRY.floor_z),
            "grip": self.grip,
            "rotation": self.rotation,
            "hand_bits": self._hand_bits,
            "computer_control": self._computer,
            "breaker_tripped": self._tripped,
            "breaker_current": self._current,
            "trip_time": self.trip_time,
            "limit_switches": self.limit_switches(),
            "panel": [float(v) for v in self.panel.levers],
        }

    # ---------------------------------------------------------------- recorder
    CSV_COLUMNS = (["t"] + [f"{a}_counts" for a in C.AXES]
                   + [f"{a.name}_{a.unit}" for a in C.AXIS_TABLE]
                   + [f"{a}_buffer" for a in C.AXES]
                   + ["HX_in", "HY_in", "HZ_in", "W_deg", "R_deg",
                      "grip_in", "rotation_deg", "breaker_tripped", "computer_control"])

    def record(self, csv_path, interval: float = 0.01) -> None:
        """Record the trajectory to a CSV file (a path, or a text file already open with
        newline=''), one row every ``interval`` seconds of machine time (a multiple of
        dt) while anything changes, starting with the present state; a row equal to the
        previous one but for the time is not written."""
        self.stop_recording()
        k = max(1, int(round(interval / self.dt)))
        self._rec_file = (csv_path if hasattr(csv_path, "write")
                          else open(csv_path, "w", newline=""))
        self._rec_writer = csv.writer(self._rec_file)
        self._rec_writer.writerow(self.CSV_COLUMNS)
        self._rec_every = k
        self._rec_last = None
        self._write_row()
        self._rec_file.flush()

    def stop_recording(self) -> None:
        if self._rec_file is not None:
            self._rec_file.close()
        self._rec_file = None
        self._rec_writer = None

    close = stop_recording

    def _write_row(self) -> bool:
        """Write a row if anything changed since the last one (so the file holds only
        the motion, however long the arm stands still); True if written."""
        units = counts_to_units(self._pos_array())
        hv = forward_counts(self._pos_array(), n=self.hand_length)
        row = ([f"{self.time:.6f}"] + [f"{p:.4f}" for p in self._pos]
               + [f"{u:.4f}" for u in units] + [str(int(b)) for b in self._buffer]
               + [f"{h:.4f}" for h in hv]
               + [f"{self.grip:.4f}", f"{self.rotation:.4f}",
                  int(self._tripped), int(self._computer)])
        if row[1:] == self._rec_last:
            return False
        self._rec_last = row[1:]
        self._rec_writer.writerow(row)
        return True

    # ---------------------------------------------------------------- internals
    def _check_time(self, t: float) -> None:
        if t < self._t_last - 1e-12:
            raise ValueError(f"time went backwards: {t} < {self._t_last}")
        self._t_last = t

    def _hand_dirs(self) -> tuple[int, int]:
        if self._tripped:
            return 0, 0
        if self._computer:
            b = self._hand_bits
            g = (1 if b & C.HAND_OPEN else 0) - (1 if b & C.HAND_CLOSE else 0)
            r = (1 if b & C.HAND_CCW else 0) - (1 if b & C.HAND_CW else 0)
            return g, r
        return self.panel.grip, self.panel.rotate

    def _drive_of(self, i: int, f: float, levers) -> float:
        """The amplifier's output for axis i with filter output f (and the limits)."""
        if self._tripped:
            return 0.0
        if self._computer:
            d = f * self._inv_prop[i] - self._vel[i] * self._emf_per_v[i]
            d = d if d >= -1.0 else -1.0
            d = d if d <= 1.0 else 1.0
            d *= 1.0 if abs(f) >= self._amp_db[i] else 0.0   # dead band: SCRs not fired
        else:
            lv = levers[i]
            d = lv if lv >= -1.0 else -1.0
            d = d if d <= 1.0 else 1.0
            d *= 1.0 if abs(lv) >= C.LEVER_DEAD_BAND else 0.0
        # limit switches in series with the motor: block motion out of range only
        p = self._pos[i]
        if (p >= self._hi_sw[i] and d > 0) or (p <= self._lo_sw[i] and d < 0):
            d *= 0.0
        return d

    def _still_quiet(self) -> bool:
        """Re-check after a jump could be disturbed by direct panel changes."""
        if not self._computer and not self._tripped:
            if (np.abs(self.panel.levers) >= C.LEVER_DEAD_BAND).any():
                return False
            if self.panel.grip or self.panel.rotate:
                return False
        return True

    def _step(self) -> None:
        """One grid step of dt.  An axis whose filter has settled on its bridge
        error, with no speed, surge or drive, and whose amplifier gives no drive,
        is left as it is: the full update would give it back unchanged."""
        dt = self.dt
        fa, fb = self._fa, self._fb
        pos, vel, buf = self._pos, self._vel, self._buffer
        F1, F2, drive, surge = self._f1, self._f2, self._drive, self._surge
        levers = None if self._computer else self.panel.levers.tolist()
        br = C.BREAKER
        sa, samps, run_amps = self._sa, br.surge_amps, br.run_amps
        moving = []
        amps = [0.0] * C.N_AXES
        for i in range(C.N_AXES):
            # bridge and active filter (exact update for a constant input over dt)
            u = buf[i] - pos[i]
            f1, f2 = F1[i], F2[i]
            if f1 == u and f2 == u and vel[i] == 0.0 and surge[i] == 0.0 \
                    and drive[i] == 0.0 and self._drive_of(i, u, levers) == 0.0:
                continue
            f2 = u + (f2 - u) * fa + (f1 - u) * fb
            F1[i] = u + (f1 - u) * fa
            F2[i] = f2
            # amplifier and limit switches
            d = self._drive_of(i, f2, levers)
            # breaker: running current plus turn-on surges
            prev = drive[i]
            ad = abs(d)
            if d * prev < 0.0:
                rise = ad
            else:
                rise = ad - abs(prev)
                rise = rise if rise >= 0.0 else 0.0
            surge[i] = surge[i] * sa + samps * rise
            amps[i] = run_amps * ad + surge[i]
            drive[i] = d
            moving.append(i)
        self._current = sum(amps)
        if self._current > br.trip_amps and not self._tripped:
            self._tripped = True
            self.trip_time = (self._n + 1) * dt
            self.trip_count += 1
            for i in moving:
                drive[i] = 0.0
        ma, mb = self._ma, self._mb
        dz = self._dz
        for i in moving:
            # motor: first-order speed response, exact position integral
            d = drive[i]
            vt = d * self._vmax[i]
            dv = vel[i] - vt
            p = pos[i] + vt * dt + dv * mb
            v = vt + dv * ma
            # the limb stops at the end of travel
            if p > self._hi[i]:
                p = self._hi[i]
                if v > 0:
                    v = 0.0
            elif p < self._lo[i]:
                p = self._lo[i]
                if v < 0:
                    v = 0.0
            # stiction: an unpowered motor that has slowed to a crawl stops dead
            if d == 0.0 and abs(v) < self._stick[i]:
                v = 0.0
            pos[i] = p
            vel[i] = v
        # hand relay motors (open loop, fixed speed)
        g, r = self._hand_dirs()
        self._grip_dir, self._rot_dir = g, r
        if g:
            self.grip = min(C.HAND.grip_max, max(0.0, self.grip + g * C.HAND.grip_rate * dt))
        if r:
            self.rotation += r * C.HAND.rotation_rate * dt
        if moving:
            self._null = tuple((f > z, f < -z) for f, z in zip(F2, dz))
        # at rest?  settle tiny residues so that rest is exactly rest
        self._quiet = False
        if r or any(drive) or any(vel):
            return
        for i in range(C.N_AXES):
            if surge[i] < _EPS:
                surge[i] = 0.0
        settled = True
        for i in range(C.N_AXES):
            u = buf[i] - pos[i]
            if abs(F1[i] - u) < _EPS and abs(F2[i] - u) < _EPS:
                F1[i] = F2[i] = u
            else:
                settled = False
        grip_stuck = (g == 0) or (g > 0 and self.grip >= C.HAND.grip_max) or \
                     (g < 0 and self.grip <= 0.0)
        self._quiet = bool(settled and not any(surge) and grip_stuck
                           and not any(self._drive_of(i, F2[i], levers)
                                       for i in range(C.N_AXES)))
