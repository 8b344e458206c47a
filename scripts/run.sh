#!/usr/bin/env bash
# Sets up and builds GazeLab, then starts the workstation on the simulated lab. Where there is
# no display (or no GUI was built), it records a short headless demo session instead.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
"$here/scripts/setup.sh"
if [ -n "${DISPLAY:-}" ] && [ -x "$here/build/app/gazelab" ]; then
  exec "$here/build/app/gazelab" "$@"
fi
echo "run: no display; recording a 5 s headless demo of the simulated lab instead"
exec "$here/build/app/gazelab-cli" demo --seconds 5 "$@"
