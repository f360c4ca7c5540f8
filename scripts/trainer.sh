#!/usr/bin/env bash
# Quick start 1: installs what is missing, builds, and opens the trainer on the default escort
# scenario. With no display it says so and runs the scenario headless.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh
exec cargo run --release -q -- "$@"
