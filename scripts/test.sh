#!/usr/bin/env bash
# Quick start 2: installs what is missing and runs every test (release profile: the physics
# tests integrate long manoeuvres), then the Python package's: its extension built into the
# virtual environment target/py-venv (made once, reused) and checked by pytest against the CLI.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
export CI=${CI:-true}                       # also keeps Rerun's analytics off
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"; chmod 700 "$XDG_RUNTIME_DIR"
export LIBGL_ALWAYS_SOFTWARE=1
cargo test --workspace --release "$@"

venv=target/py-venv
if ! "$venv/bin/python" -c "" 2>/dev/null; then
  rm -rf "$venv"
  python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install -q --disable-pip-version-check -r py/requirements-test.txt
# The cdylib is built in the shared target/ (release profile), reusing the compiled workspace.
VIRTUAL_ENV="$PWD/$venv" "$venv/bin/maturin" develop --release --quiet -m py/Cargo.toml
"$venv/bin/python" -m pytest py/tests -q
