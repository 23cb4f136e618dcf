#!/usr/bin/env bash
# The default a320 study, run by tools/quickstart.sh with the build directory as $1.
# Current stage: Trim.fmu flown through `aerocosim simulate` at a mid-cruise state (FL350, Mach 0.78,
# 71 t: OWE 42,100 kg + payload 20,000 kg + fuel 8,900 kg), lift equal to the weight, drag and thrust
# of a cruise L/D of 17.5; it prints mass, CG and the residuals an un-trimmed aerodynamic state leaves.
set -euo pipefail
build=${1:-build}
"$build/master/aerocosim" simulate "$build/fmus/Trim.fmu" --stop-time 1 --step 1 \
  --start payload=20000 --start fuel=8900 --start lift=696272 --start drag=39787 \
  --start thrust=39787 --start alpha=0.035 --start m_ref=-150000
