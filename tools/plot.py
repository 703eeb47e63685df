"""ddp116 plot: draw a trajectory recorded with boot --trajectory FILE.csv.

Side view (X horizontal, Z up) and top view (X, Y) of the paths of the shoulder, elbow
and wrist pivots and of the hand, the way the report's Figures 3-17, 3-19 and 3-22 show
a motion, with the obstacles of the run as boxes (sides parallel to X and Y, from the
floor up to their top, as the F command takes them).  The output's suffix chooses the
format (.svg, .png, .pdf).  Needs matplotlib: pip install 'ddp116[plot]'.
"""
from __future__ import annotations

import argparse
import csv
import os
import sys
from pathlib import Path

import numpy as np

from manipulator_model import constants as C
from manipulator_model.kinematics import elbow_position, wrist_position

#: the columns of the axes in a trajectory CSV (the plant's recorder writes them)
AXIS_COLUMNS = [f"{a.name}_{a.unit}" for a in C.AXIS_TABLE]
HAND_COLUMNS = ["HX_in", "HY_in", "HZ_in"]
OBSTACLE_FIELDS = ("LX", "HX", "LY", "HY", "Z")


class PlotError(Exception):
    pass


def _regular(path: Path) -> None:
    """A CSV is read whole: refuse what never ends (/dev/zero, a pipe)."""
    if path.exists() and not path.is_file():
        raise PlotError(f"cannot read {path}: not a regular file")


def _read_rows(path: Path, what: str) -> list[dict]:
    """The rows of a CSV with a header line, or one PlotError saying what is wrong."""
    _regular(path)
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as e:
        raise PlotError(f"cannot read {path}: {e.strerror}") from None
    except (csv.Error, UnicodeDecodeError) as e:
        raise PlotError(f"{path}: not {what} ({e})") from None


def read_trajectory(path: Path) -> dict[str, np.ndarray]:
    """Points (n, 3) of the shoulder, elbow, wrist and hand, and the times (n,)."""
    rows = _read_rows(path, "a trajectory CSV")
    if not rows:
        raise PlotError(f"{path}: no rows (was anything recorded?)")
    missing = [c for c in ["t"] + AXIS_COLUMNS + HAND_COLUMNS if c not in rows[0]]
    if missing:
        raise PlotError(f"{path}: not a trajectory CSV (no column {missing[0]})")
    try:
        mv = np.array([[float(r[c]) for c in AXIS_COLUMNS] for r in rows])
        hand = np.array([[float(r[c]) for c in HAND_COLUMNS] for r in rows])
        t = np.array([float(r["t"]) for r in rows])
    except (TypeError, ValueError) as e:
        raise PlotError(f"{path}: a number is malformed ({e})") from None
    g = C.GEOMETRY
    shoulder = np.stack([g.MX0 + mv[:, 4], g.MY0 + mv[:, 5], g.MZ0 + mv[:, 6]], axis=1)
    return {"t": t, "shoulder": shoulder, "elbow": elbow_position(mv),
            "wrist": wrist_position(mv), "hand": hand}


def parse_obstacle(text: str) -> tuple[float, ...]:
    """LX,HX,LY,HY,Z (inches): the box from the floor up to Z."""
    parts = text.replace(" ", "").split(",")
    try:
        box = tuple(float(p) for p in parts)
    except ValueError:
        box = ()
    if len(box) != 5 or box[0] >= box[1] or box[2] >= box[3]:
        raise argparse.ArgumentTypeError(
            f"obstacle {text!r}: LX,HX,LY,HY,Z in inches with LX < HX and LY < HY")
    return box


def read_obstacles(path: Path) -> list[tuple[float, ...]]:
    """A CSV with the columns LX HX LY HY Z (a NAME column may come first)."""
    rows = _read_rows(path, "an obstacle CSV")
    boxes = []
    for n, r in enumerate(rows, 2):
        try:
            boxes.append(parse_obstacle(",".join(r[k] for k in OBSTACLE_FIELDS)))
        except (KeyError, TypeError, argparse.ArgumentTypeError):
            raise PlotError(f"{path}:{n}: need columns {' '.join(OBSTACLE_FIELDS)} "
                            "with LX < HX and LY < HY") from None
    return boxes


def draw(track: dict, obstacles, out: Path, title: str) -> None:
    import matplotlib
    matplotlib.use("Agg")
    from matplotlib import pyplot as plt
    from matplotlib.patches import Rectangle
    fig, (side, top) = plt.subplots(1, 2, figsize=(11, 5))
    floor = C.GEOMETRY.floor_z
    styles = {"shoulder": "-", "elbow": "--", "wrist": "-.", "hand": "-"}
    for name, style in styles.items():
        p = track[name]
        width = 2.0 if name == "hand" else 1.2
        side.plot(p[:, 0], p[:, 2], style, lw=width, gid=f"{name}-side",
                  label=f"{name} pivot" if name != "hand" else "hand")
        top.plot(p[:, 0], p[:, 1], style, lw=width, gid=f"{name}-top")
        for ax, (i, j) in ((side, (0, 2)), (top, (0, 1))):
            ax.plot(p[0, i], p[0, j], "o", ms=4, color="grey")
            ax.plot(p[-1, i], p[-1, j], "s", ms=4, color="black")
    for n, (lx, hx, ly, hy, z) in enumerate(obstacles, 1):
        side.add_patch(Rectangle((lx, floor), hx - lx, z - floor, alpha=0.3,
                                 color="tab:red", gid=f"obstacle{n}-side"))
        top.add_patch(Rectangle((lx, ly), hx - lx, hy - ly, alpha=0.3,
                                color="tab:red", gid=f"obstacle{n}-top"))
    side.axhline(floor, color="brown", lw=0.8)
    side.set(title="side view", xlabel="X (in)", ylabel="Z (in)", aspect="equal", adjustable="datalim")
    top.set(title="top view", xlabel="X (in)", ylabel="Y (in)", aspect="equal", adjustable="datalim")
    for ax in (side, top):
        ax.grid(True, lw=0.3)
        ax.autoscale_view()
    side.legend(loc="best", fontsize="small")
    t = track["t"]
    fig.suptitle(f"{title}: {t[0]:.2f} s to {t[-1]:.2f} s, {len(t)} samples"
                 + (f", {len(obstacles)} obstacle{'s' if len(obstacles) != 1 else ''}"
                    if obstacles else ""))
    fig.tight_layout()
    # through a temporary file and a rename: a failed or stopped run leaves no half picture
    tmp = out.with_name(f".{out.name}.tmp{out.suffix}")
    try:
        fig.savefig(tmp)
        os.replace(tmp, out)
    finally:
        plt.close(fig)
        if tmp.exists():
            tmp.unlink()


def build_parser():
    p = argparse.ArgumentParser(prog="ddp116 plot", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trajectory", metavar="TRAJECTORY.csv", help="from boot --trajectory")
    p.add_argument("-o", "--output", required=True, metavar="PATH",
                   help="picture to write: .svg, .png or .pdf")
    p.add_argument("--obstacle", action="append", type=parse_obstacle, default=[],
                   metavar="LX,HX,LY,HY,Z", help="an obstacle box (inches); may be repeated")
    p.add_argument("--obstacles", metavar="FILE.csv",
                   help="obstacle boxes, columns LX HX LY HY Z (one row each)")
    return p


def main(argv) -> int:
    args = build_parser().parse_args(argv)
    out = Path(args.output)
    if out.suffix.lower() not in (".svg", ".png", ".pdf"):
        print(f"ddp116 plot: {out}: the picture must end in .svg, .png or .pdf",
              file=sys.stderr)
        return 2
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        print("ddp116 plot: needs matplotlib (pip install 'ddp116[plot]')", file=sys.stderr)
        return 2
    try:
        track = read_trajectory(Path(args.trajectory))
        obstacles = list(args.obstacle)
        if args.obstacles:
            obstacles += read_obstacles(Path(args.obstacles))
        draw(track, obstacles, out, Path(args.trajectory).name)
    except PlotError as e:
        print(f"ddp116 plot: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"ddp116 plot: cannot write {out}: {e.strerror}", file=sys.stderr)
        return 2
    print(f"{out}: side and top views of {len(track['t'])} samples")
    return 0
