#!/usr/bin/env bash
# Install everything pygl_soft's commands need on a fresh Debian 12 machine
# (run as root): Mesa's EGL and llvmpipe, a virtual environment, the package.
# Idempotent: a second run only checks.
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
# libglu1-mesa: the reference GLU (libGLU) that pygl_soft.GLU is compared with
# libglut3.12: freeglut 3.4.0, the reference for pygl_soft.glut's shapes and fonts (tests/test_glut_*.py)
for pkg in libegl1 libegl-mesa0 libgl1-mesa-dri libglu1-mesa libglut3.12 python3-venv; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || need+=("$pkg")
done
if [ ${#need[@]} -gt 0 ]; then
    if command -v python3 >/dev/null && python3 -c "import venv, ensurepip" 2>/dev/null; then
        # A Python with working venv (pyenv and the like) needs no python3-venv.
        need=("${need[@]/python3-venv}")
    fi
    pkgs=$(printf '%s ' "${need[@]}" | xargs)
    if [ -n "$pkgs" ]; then
        echo "setup: installing Debian packages: $pkgs"
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -qq
        apt-get install -y -qq $pkgs >/dev/null
    fi
fi

PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
    echo "setup: creating .venv"
    "$PY" -m venv .venv
fi
stamp=.venv/.pygl-soft-installed
if [ ! -f "$stamp" ] || [ pyproject.toml -nt "$stamp" ]; then
    echo "setup: installing pygl-soft and its test and reference dependencies"
    .venv/bin/python -m pip install -q --upgrade pip >/dev/null 2>&1 || true
    if ! .venv/bin/python -m pip install -q -e ".[test]" >.venv/pip.log 2>&1; then
        cat .venv/pip.log; echo "setup: pip install failed (log above)"; exit 1
    fi
    .venv/bin/python -c "import pygl_soft, numpy, moderngl, OpenGL, PIL, pytest, hypothesis"
    touch "$stamp"
fi
