"""`pip install` gives a program that boots: build the wheel, install it into a fresh
virtual environment and boot the default program from a folder far from the checkout."""
import shutil
import subprocess
import sys
import sysconfig
import tomllib
import zipfile
from pathlib import Path

import numpy
import pytest

from tools.boot import ROOT


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    out = tmp_path_factory.mktemp("wheel")
    # a copy of the checkout: no stale build/ folder can slip old files into the wheel
    tree = out / "src"
    shutil.copytree(ROOT, tree, ignore=shutil.ignore_patterns(
        ".git", ".venv", "build", "*.egg-info", "__pycache__", ".pytest_cache"))
    # the build backend pyproject.toml names, called as a front end (pip wheel
    # --no-build-isolation) calls it, without pip's own start-up around it
    backend = tomllib.loads((tree / "pyproject.toml").read_text())["build-system"][
        "build-backend"]
    subprocess.run([sys.executable, "-c", f"import sys, {backend} as b; "
                    "print(b.build_wheel(sys.argv[1]))", str(out)],
                   check=True, capture_output=True, cwd=tree)
    (found,) = out.glob("ddp116-*.whl")
    return found


def test_the_wheel_holds_the_dap_sources_and_the_demo(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    from tools.boot import DEFAULT_PROGRAM
    for p in DEFAULT_PROGRAM:
        assert "dap_src/" + p.relative_to(ROOT / "dap_src").as_posix() in names
    assert "dap_src/demo/hello.dap" in names


def test_an_installed_ddp116_boots_the_default_program(wheel, tmp_path):
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    py = venv / "bin" / "python"
    site = Path(subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_path("
                                "'purelib'))"], check=True, capture_output=True,
                               text=True).stdout.strip())
    # numpy from this environment (no registry needed); nothing else of it
    (site / "numpy_from_test.pth").write_text(str(Path(numpy.__file__).parents[1]) + "\n")
    # --no-compile: the boot below compiles what it imports (pip would compile it all)
    subprocess.run([sys.executable, "-m", "pip", "--python", str(py), "install", "--quiet",
                    "--no-deps", "--no-index", "--no-compile", str(wheel)], check=True,
                   capture_output=True)
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    where = subprocess.run([str(py), "-c", "import dap_src, tools; print(dap_src.__file__, "
                            "tools.__file__)"], check=True, capture_output=True, text=True,
                           cwd=elsewhere).stdout
    assert str(ROOT) not in where and str(site) in where
    run = subprocess.run([str(venv / "bin" / "ddp116"), "boot", "--speed", "max",
                          "--keys", "T 5"], capture_output=True, text=True, cwd=elsewhere,
                         stdin=subprocess.DEVNULL, timeout=120)
    assert run.returncode == 0, run.stderr
    assert run.stdout == ("\nMANIPULATOR TTY EXEC\n> T 5\nSP 0.00  EP 0.00  WP 0.00  SR 0.00\n"
                          "X 0.00  Y 0.00  Z 0.00\n> \n")
    assert sysconfig.get_path("purelib") != str(site)
