"""boot --trajectory records the motion only; ddp116 plot draws it with obstacles."""
import csv
import re

import pytest

from tools.cli import main

pytest.importorskip("matplotlib")       # tools/test installs it (the [plot] extra)

PIVOTS = ("shoulder", "elbow", "wrist", "hand")


@pytest.fixture(scope="module")
def trajectory(tmp_path_factory):
    path = tmp_path_factory.mktemp("plot") / "run.csv"
    assert main(["boot", "--speed", "max", "--keys", "A\nM A X 10.5 Y -3 T\nT 5\nV 7.5",
                 "--trajectory", str(path), "--transcript", str(path.with_suffix(".txt"))]) == 0
    return path


@pytest.mark.slow    # the run behind the trajectory: ~10 s
def test_the_trajectory_holds_only_the_motion(trajectory):
    rows = list(csv.DictReader(open(trajectory)))
    t = [float(r["t"]) for r in rows]
    # many seconds of typing at 10 characters a second, but rows only while it moved:
    # every row differs from the one before in more than its time
    assert t[-1] > 20 and len(rows) < 100 * (t[-1] - 20)
    for a, b in zip(rows, rows[1:]):
        assert {k: v for k, v in a.items() if k != "t"} != {k: v for k, v in b.items()
                                                            if k != "t"}
    assert float(rows[-1]["X_in"]) == pytest.approx(10.5, abs=0.1)   # within a count
    assert float(rows[-1]["HZ_in"]) == pytest.approx(-57 - 7.5, abs=0.1)


@pytest.mark.slow    # the run behind the trajectory: ~10 s
def test_plot_svg_has_both_views_of_every_pivot_and_the_obstacles(trajectory, tmp_path,
                                                                 capsys):
    boxes = tmp_path / "boxes.csv"
    boxes.write_text("NAME,LX,HX,LY,HY,Z\nTABL,-20,-5,-10,10,-70\n")
    svg = tmp_path / "path.svg"
    assert main(["plot", str(trajectory), "-o", str(svg), "--obstacle", "20,30,-10,10,-60",
                 "--obstacles", str(boxes)]) == 0
    assert capsys.readouterr().out.startswith(f"{svg}: side and top views of ")
    ids = set(re.findall(r'<g id="([a-z0-9]+-(?:side|top))"', svg.read_text()))
    assert ids == {f"{p}-{v}" for p in PIVOTS + ("obstacle1", "obstacle2")
                   for v in ("side", "top")}


@pytest.mark.slow    # the run behind the trajectory: ~10 s
def test_plot_png(trajectory, tmp_path):
    png = tmp_path / "path.png"
    assert main(["plot", str(trajectory), "-o", str(png)]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.slow
@pytest.mark.parametrize("args, message", [
    (["-o", "x.gif"], "the picture must end in .svg, .png or .pdf"),
    (["-o", "x.svg", "--obstacle", "1,2,3"], "LX,HX,LY,HY,Z in inches"),
])
def test_plot_bad_arguments(trajectory, tmp_path, capsys, args, message):
    try:
        rc = main(["plot", str(trajectory), *args])
    except SystemExit as e:
        rc = e.code
    assert rc == 2 and message in capsys.readouterr().err


def test_plot_of_a_file_that_is_no_trajectory(tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    bad.write_text("a,b\n1,2\n")
    assert main(["plot", str(bad), "-o", str(tmp_path / "x.svg")]) == 2
    assert capsys.readouterr().err == f"ddp116 plot: {bad}: not a trajectory CSV (no column t)\n"
