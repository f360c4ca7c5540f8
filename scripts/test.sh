#!/usr/bin/env bash
# Quick start 2: installs what is missing and runs every test (release profile: the physics
# tests integrate long manoeuvres).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
export CI=${CI:-true}                       # also keeps Rerun's analytics off
export XDG_RUNTIME_DIR="${XDG_RUNTIME_DIR:-$(mktemp -d)}"; chmod 700 "$XDG_RUNTIME_DIR"
export LIBGL_ALWAYS_SOFTWARE=1
cargo test --workspace --release "$@"
