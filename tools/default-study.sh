#!/usr/bin/env bash
# The default a320 study, run by tools/quickstart.sh with the build directory as $1.
# Current stage: the fully coupled reference mission of cases/a320 (`aerocosim mission`): Mission.fmu stepped
# 100 times (Simpson's mean drag, second order), a trimmed aeroelastic point (Aerodynamics + Structure + Trim) at
# every communication point; prints trip fuel, block time, range, the segment table, the sample points and
# the Breguet ranges (n = 2, 6), and writes them with the time history and the profile SVG to out/a320-mission/.
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
cd "$(dirname "$0")/.."
"$build/master/aerocosim" mission cases/a320 --fmu-dir "$build/fmus"
