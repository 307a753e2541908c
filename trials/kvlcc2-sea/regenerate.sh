#!/usr/bin/env bash
# Regenerates the SYNTHETIC sea-trial set trials/kvlcc2-sea/ (README.md there) deterministically (fixed
# seeds): the truth database, the eight runs simulated by shipfit (raw lab CSV, NMEA 0183 log, truth),
# the imported trial CSVs and the import score. Run from anywhere after building shipfit:
#   trials/kvlcc2-sea/regenerate.sh            (uses $SHIPFIT, else build/tools/shipfit)
# Needs /usr/bin/python3 with numpy (Debian python3-numpy). Takes about 2 minutes.
set -euo pipefail
cd "$(dirname "$0")/../.."
shipfit=${SHIPFIT:-build/tools/shipfit}
command -v "$shipfit" >/dev/null || { echo "regenerate.sh: no shipfit binary at $shipfit (set SHIPFIT)" >&2; exit 1; }
here=trials/kvlcc2-sea
py=/usr/bin/python3

rm -rf "$here/raw" "$here/nmea" "$here/truth" "$here/imported"
"$py" "$here/generate.py" generate "$shipfit"
"$shipfit" check --ship "$here/truth.xml" >/dev/null

# ---- import: the lab's raw CSV (names and units of its logger) and the NMEA log of each run
map='t_s="t [s]",x_m="x_position_mid [m]",y_m="y_position_mid [m]",psi_deg="psi_hat [rad]",u_mps="u_hat [m/s]",v_mps="v_hat [m/s]",r_degps="r_hat [rad/s]",delta_deg="rudder_angle [deg]",n_rps="rpm [rpm]",wind_true_mps="wind_speed [m/s]",wind_true_dir_deg="wind_dir [deg]"'
origin=59.4321,10.5123   # the lake's reference point: the NMEA frame is the raw files' frame
mkdir -p "$here/imported"
nomargin=$(mktemp -d)
trap 'rm -rf "$nomargin"' EXIT
# name, cut (--from/--to relative to the execute, to leave out the seconds where the revolutions read 0)
runs=(
  "turn+35|--from -59.5"
  "turn-35|--to 109.8"
  "turn+20|"
  "turn-20|--from -64 --to 117.8"
  "zigzag+10|"
  "zigzag-10|--to 116"
  "zigzag+20|--from -34.5"
  "zigzag-20|"
)
for entry in "${runs[@]}"; do
  name=${entry%%|*}
  cut=${entry#*|}
  # shellcheck disable=SC2086  # $cut is a list of options
  "$shipfit" import --in "$here/raw/$name.csv" --map "$map" --execute auto $cut --freeze-margin 2 \
    --out "$here/imported/$name-raw.csv" >"$here/imported/$name-raw.log"
  # shellcheck disable=SC2086
  "$shipfit" import --in "$here/nmea/$name.nmea" --rate 10 --origin "$origin" --execute auto $cut --freeze-margin 2 \
    --out "$here/imported/$name-nmea.csv" >"$here/imported/$name-nmea.log"
  # the same without the margin, to score the freeze detection itself
  # shellcheck disable=SC2086
  "$shipfit" import --in "$here/raw/$name.csv" --map "$map" --execute auto $cut \
    --out "$nomargin/$name-raw.csv" >/dev/null
  # shellcheck disable=SC2086
  "$shipfit" import --in "$here/nmea/$name.nmea" --rate 10 --origin "$origin" --execute auto $cut \
    --out "$nomargin/$name-nmea.csv" >/dev/null
done
# the start of the tutorial and of trials/kvlcc2-sea-study.xml: the wind coefficients from the windage areas
"$shipfit" fill --ship "$here/start.xml" --only wind_cx,wind_cy,wind_cn --out "$here/start-wind.xml" >/dev/null
SEA_NOMARGIN_DIR="$nomargin" "$py" "$here/generate.py" score "$shipfit" | tee "$here/imported/score.txt"
echo "regenerated $here/{truth.xml,start-wind.xml,raw,nmea,truth,imported}"
