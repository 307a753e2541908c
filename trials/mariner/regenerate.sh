#!/usr/bin/env bash
# Regenerates the SYNTHETIC example trials of trials/mariner/ from the documented truth
# (trials/mariner/truth.xml: the Mariner with eight derivatives changed). Run from the repository
# root after building: trials/mariner/regenerate.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
shipfit=${SHIPFIT:-build/tools/shipfit}
noise="x=1,y=1,psi=0.1,u=0.02,v=0.02,r=0.01,delta=0.1"  # DGPS, gyro compass, log, rate gyro, rudder sensor
truth=trials/mariner/truth.xml
"$shipfit" simulate --ship "$truth" --manoeuvre turn:35 --duration 600 --tolerance 1e-10 --noise "$noise" --seed 11 \
  --out trials/mariner/turn35.csv >/dev/null
"$shipfit" simulate --ship "$truth" --manoeuvre turn:-35 --duration 600 --tolerance 1e-10 --noise "$noise" --seed 12 \
  --out trials/mariner/turn-35.csv >/dev/null
"$shipfit" simulate --ship "$truth" --manoeuvre zigzag:10/10 --tolerance 1e-10 --noise "$noise" --seed 13 \
  --out trials/mariner/zigzag10.csv >/dev/null
"$shipfit" simulate --ship "$truth" --manoeuvre zigzag:20/20 --tolerance 1e-10 --noise "$noise" --seed 14 \
  --out trials/mariner/zigzag20.csv >/dev/null
echo "regenerated trials/mariner/{turn35,turn-35,zigzag10,zigzag20}.csv"
