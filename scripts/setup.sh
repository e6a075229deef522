#!/usr/bin/env bash
# Installs what uvs needs on a fresh Debian machine (run as root from the repository root):
# Debian packages, then a Python virtual environment with the build and test tools.
# Idempotent: each step checks first and does nothing when its work is already done.
set -euo pipefail

VENV="${VENV:-.venv}"
# Debian packages uvs builds against.
# fonts-dejavu-core: the TrueType font uvs-cli draws its plot labels with (no fontconfig needed).
# libopencv-dev, libopencv-contrib-dev (ArUco), clang, libclang-dev: uvs-vision's OpenCV 4.6 and
# the opencv crate's binding generator (it needs the clang binary as well as libclang).
# chromium: the headless browser the viewer's tests drive (tests/e2e/test_view.py).
APT_PACKAGES=(pkg-config python3-venv fonts-dejavu-core libopencv-dev libopencv-contrib-dev clang libclang-dev chromium)
PY_REQUIREMENTS=tests/python/requirements.txt

missing=()
for p in "${APT_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
    echo "setup: installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

for tool in cargo rustc python3; do
    command -v "$tool" >/dev/null || { echo "setup: '$tool' not found; install the Rust toolchain and Python 3.10+ first" >&2; exit 2; }
done
command -v cargo-clippy >/dev/null || rustup component add clippy
command -v rustfmt >/dev/null || rustup component add rustfmt

stamp="$VENV/.requirements.sha256"
want="$(sha256sum "$PY_REQUIREMENTS" | cut -d' ' -f1)"
if [[ ! -x "$VENV/bin/python" || ! -f "$stamp" || "$(cat "$stamp")" != "$want" ]]; then
    echo "setup: creating the Python environment in $VENV"
    python3 -m venv "$VENV"
    "$VENV/bin/pip" install -q --upgrade pip
    "$VENV/bin/pip" install -q -r "$PY_REQUIREMENTS"
    echo "$want" > "$stamp"
fi
