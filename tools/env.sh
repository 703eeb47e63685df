#!/usr/bin/env bash
# Create (once) the project virtual environment and install the project into it.
# Sourced by tools/ddp116 and tools/test so that both work on a fresh clone.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
VENV="$ROOT/.venv"
STAMP="$VENV/.installed-$(sha1sum "$ROOT/pyproject.toml" | cut -c1-12)"
if [ ! -f "$STAMP" ]; then
  echo "[setup] creating $VENV and installing ddp116 with numpy, pytest, ruff and matplotlib (once)..." >&2
  python3 -m venv "$VENV"
  LOG="$VENV/install.log"
  # pip upgraded only where it is older than 21.3 (editable installs from pyproject.toml);
  # packages not byte-compiled at install: the first run compiles what it imports, no more.
  PIP=("$VENV/bin/python" -m pip --disable-pip-version-check)
  if ! { "$VENV/bin/python" -c 'import sys, pip; sys.exit(tuple(map(int, pip.__version__.split(".")[:2])) < (21, 3))' ||
         "${PIP[@]}" install --upgrade pip; } >"$LOG" 2>&1 ||
     ! "${PIP[@]}" install --no-compile -e "$ROOT[test,plot]" >>"$LOG" 2>&1; then
    cat "$LOG" >&2
    echo "[setup] installation failed; the log above is also in $LOG" >&2
    exit 1
  fi
  touch "$STAMP"
  echo "[setup] done" >&2
fi
