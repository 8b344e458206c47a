#!/usr/bin/env bash
# Sets up and builds GazeLab, then runs the whole test suite (GoogleTest for core, QtTest for the
# UI under Xvfb), and prints the benchmarks: the simulated lab's frame rate and the camera
# calibration's solve time against OpenCV's.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
"$here/scripts/setup.sh"
cd "$here/build"
# QtTests need a display: run everything under a private Xvfb.
xvfb-run -a -s "-screen 0 1600x1000x24" ctest --output-on-failure -j"$(nproc)" --timeout 900
"$here/build/app/gazelab-cli" bench sim
"$here/build/app/gazelab-cli" bench calibration
