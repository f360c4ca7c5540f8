#!/usr/bin/env bash
# Installs the system packages tugsim needs on Debian/Ubuntu, only those that are missing:
#   pkg-config, libudev-dev      gamepad support (gilrs → libudev)
#   mesa-vulkan-drivers, libvulkan1, libegl1, libgl1-mesa-dri   software rendering (lavapipe/llvmpipe)
#   xvfb                         a virtual display for the windowed smoke test
#   fonts-dejavu-core            the font used by the plots
#   chromium                     headless rendering check of the exercise report (tests)
#   python3, python3-venv        the Python package's tests (a virtual environment with maturin,
#                                pytest, numpy, pandas, distributed; no python3-dev: the extension
#                                module does not link libpython)
#   gpsd, gpsd-clients           the NMEA output's test with a real consumer (gpsd on a loopback
#                                UDP source, read with gpspipe; the test starts and stops it)
#   python3-nmea2                the independent parser (pynmea2) the NMEA sentences are tested with
#   strace                       the check that a run without --nmea makes no network socket
set -euo pipefail
pkgs=(pkg-config libudev-dev mesa-vulkan-drivers libvulkan1 libegl1 libgl1-mesa-dri xvfb fonts-dejavu-core chromium python3 python3-venv gpsd gpsd-clients python3-nmea2 strace)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
if ! command -v apt-get >/dev/null 2>&1; then
  echo "tugsim needs these system packages: ${missing[*]} (no apt-get here: install them with your package manager)" >&2
  exit 0
fi
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else echo "run as root to install: ${missing[*]}" >&2; exit 1; fi
fi
echo "installing system packages: ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
