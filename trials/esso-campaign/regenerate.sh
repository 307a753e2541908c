#!/usr/bin/env bash
# Regenerates the SYNTHETIC campaign trials/esso-campaign/ (README.md there) deterministically (fixed
# seeds): the nine records made by the harbour model of the Esso Osaka 3 m model with a rudder offset and
# AR(1) noise (bench/esso_osaka_scipy.py campaign), the standard-MMG start database filled from the
# particulars, reference predictions, the three leave-one-trial-out cross-validations and summary.txt.
# Run from anywhere after building shipfit:
#   trials/esso-campaign/regenerate.sh            (uses $SHIPFIT, else build/tools/shipfit)
# Needs /usr/bin/python3 with numpy and scipy (Debian python3-numpy python3-scipy). Takes about
# 14 minutes on two cores (the unguarded cross-validation alone about 8).
set -euo pipefail
cd "$(dirname "$0")/../.."
shipfit=${SHIPFIT:-build/tools/shipfit}
command -v "$shipfit" >/dev/null || { echo "regenerate.sh: no shipfit binary at $shipfit (set SHIPFIT)" >&2; exit 1; }
here=trials/esso-campaign
py=/usr/bin/python3
sigma=x=0.05,y=0.05,psi=0.3,u=0.005,v=0.005,r=0.1
runs=(turn+35 turn-35 turn+20 turn-20 zigzag+10 zigzag-10 zigzag+20 zigzag-20 random)

# ---- 1. the records (harbour model, actual rudder = recorded + 1 deg, AR(1) noise 0.95 per 0.1 s)
rm -rf "$here/records"
"$py" bench/esso_osaka_scipy.py campaign "$here/records" >"$here/campaign.txt"
trials=()
for r in "${runs[@]}"; do trials+=(--trial "$here/records/$r.csv"); done

# ---- 2. the start: a standard MMG set filled from the particulars of coefficients/esso-osaka.xml
cat >"$here/esso-mmg-start.xml" <<'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<!-- Esso Osaka 3 m model: its particulars only and an empty standard MMG set (model="mmg"), the start
     of the SYNTHETIC campaign of trials/esso-campaign (README.md there). `shipfit fill` estimates every
     MMG coefficient from these particulars (docs/filling.md, "MMG sets"): the result,
     esso-mmg-filled.xml, is a model of a DIFFERENT structure than the harbour model that made the
     records (coefficients/esso-osaka.xml, docs/harbour.md). Written by trials/esso-campaign/regenerate.sh. -->
<shipfit_database version="1">
  <ship id="esso-osaka-3m-mmg" name="Esso Osaka 3 m free-running model, particulars only (standard MMG start)">
    <source>Particulars as coefficients/esso-osaka.xml (Miyauchi et al. 2022, mmg-1p1r-simulator principal_particulars.csv; CC BY-NC 4.0 data). CB = displacement / (L B T) = 0.2450911014 / (3.0 x 0.48925 x 0.20114); H_R = sqrt(A_R Lambda) = sqrt(0.01063 x 1.539); k_zz left to the MMG default 0.25 L. The propeller's blade-area ratio and blade number are not given (fill assumes them).</source>
    <particulars>
      <particular name="L" value="3.0" unit="m"/>
      <particular name="B" value="0.48925" unit="m"/>
      <particular name="T" value="0.20114" unit="m"/>
      <particular name="displacement" value="0.2450911014" unit="m^3"/>
      <particular name="CB" value="0.830189" unit="-"/>
      <particular name="xG" value="0.09357" unit="m"/>
      <particular name="U0" value="0.3163" unit="m/s"/>
      <particular name="rho" value="998" unit="kg/m^3"/>
      <particular name="D_P" value="0.084" unit="m"/>
      <particular name="P_D" value="0.7151" unit="-"/>
      <particular name="H_R" value="0.127905" unit="m"/>
      <particular name="A_R" value="0.01063" unit="m^2"/>
      <particular name="rudder_aspect_ratio" value="1.539" unit="-"/>
      <particular name="rudder_max_deg" value="35" unit="deg"/>
      <particular name="rudder_rate_max_degps" value="20" unit="deg/s"/>
      <particular name="rudder_time_constant" value="0" unit="s"/>
      <particular name="rho_air" value="1.225" unit="kg/m^3"/>
      <particular name="A_T" value="0.13544" unit="m^2"/>
      <particular name="A_L" value="0.52038" unit="m^2"/>
    </particulars>
    <coefficient_set name="filled" model="mmg"/>
  </ship>
</shipfit_database>
EOF
"$shipfit" fill --ship "$here/esso-mmg-start.xml" --out "$here/esso-mmg-filled.xml" >"$here/fill.txt"
"$shipfit" check --ship "$here/esso-mmg-filled.xml" >"$here/check.txt"
"$shipfit" simulate --ship "$here/esso-mmg-filled.xml" --manoeuvre turn:35 --rpm self-propelled \
  --out "$here/filled-turn35.csv" --summary "$here/filled-turn35.json" >"$here/filled-turn35.txt"

# ---- 3. reference predictions of the same windows (no fit): the start, and the harbour model that made
# the records, fed the recorded rudder and the actual one (recorded + 1 deg, in a scratch copy)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
actual=()
for r in "${runs[@]}"; do
  awk -F, 'BEGIN { OFS = "," } /^#/ || /^t_s/ { print; next } { $8 = sprintf("%.2f", $8 + 1.0); print }' \
    "$here/records/$r.csv" >"$scratch/$r.csv"
  actual+=(--trial "$scratch/$r.csv")
done
"$shipfit" predict --ship "$here/esso-mmg-filled.xml" "${trials[@]}" --horizon 10,30,60 --report "$scratch/start.json" >/dev/null
"$shipfit" predict --ship coefficients/esso-osaka.xml "${trials[@]}" --horizon 10,30,60 --report "$scratch/harbour-recorded.json" >/dev/null
"$shipfit" predict --ship coefficients/esso-osaka.xml "${actual[@]}" --horizon 10,30,60 --report "$scratch/harbour-actual.json" >/dev/null
"$py" - "$scratch" "$here/reference.json" <<'EOF'
import json, sys
scratch, out = sys.argv[1], sys.argv[2]
labels = {"start": "esso-mmg-filled.xml (the start, recorded rudder)",
          "harbour-recorded": "coefficients/esso-osaka.xml (the model that made the records), recorded rudder",
          "harbour-actual": "coefficients/esso-osaka.xml, actual rudder (recorded + 1 deg): the noise floor"}
ref = {k: {"model": v, "horizons": json.load(open("%s/%s.json" % (scratch, k)))["horizons"]}
       for k, v in labels.items()}
with open(out, "w") as fh:
    json.dump(ref, fh, indent=2)
    fh.write("\n")
EOF

# ---- 4. leave-one-trial-out cross-validation
# (a) the default: physical bounds, the identifiable subset
"$shipfit" crossval --ship "$here/esso-mmg-filled.xml" --free auto "${trials[@]}" --initial-state prior \
  --sigma "$sigma" --horizon 10,30,60 --report "$here/cv-default.json" >"$here/cv-default.txt" 2>/dev/null
# (c) a hand-picked hull and rudder set with the physical bounds
"$shipfit" crossval --ship "$here/esso-mmg-filled.xml" --free Yv,Yr,Nv,Nr,Yvvv,Yvrr,Nvvr,Nrrr,R0,epsilon,gammaRneg,gammaRpos \
  "${trials[@]}" --initial-state prior --sigma "$sigma" --horizon 10,30,60 \
  --report "$here/cv-middle.json" >"$here/cv-middle.txt" 2>/dev/null
# (b) the unguarded: every coefficient of the filled set, no physical bounds
all=$("$py" -c 'import sys, xml.etree.ElementTree as E; print(",".join(c.get("name") for c in E.parse(sys.argv[1]).iter("coefficient")))' "$here/esso-mmg-filled.xml")
"$shipfit" crossval --ship "$here/esso-mmg-filled.xml" --no-default-bounds --free "$all" "${trials[@]}" --initial-state prior \
  --sigma "$sigma" --horizon 10,30,60 --report "$here/cv-unguarded.json" >"$here/cv-unguarded.txt" 2>/dev/null

# ---- 5. summary.txt: verdicts, pooled MSEs, per fold: convergence, 60 s MSEs, at bound, outside the
# physical ranges of docs/identification.md ("Fitting real records")
"$py" - "$here" <<'EOF'
import json, math, os, sys
here = sys.argv[1]
INF = math.inf
RANGES = {"Yv": (-INF, 0), "Nr": (-INF, 0), "R0": (0, INF), "mx": (0, INF), "my": (0, INF),
          "Jz": (0, INF), "tP": (0, 1), "wP0": (0, 1), "tR": (0, 1), "aH": (0, 1), "k0": (0, INF),
          "xP": (-1, 0), "xH": (-1, 0), "xR": (-1, 0), "lR": (-INF, 0), "gammaRneg": (0, 1), "gammaRpos": (0, 1),
          "epsilon": (0, INF), "kappa": (0, INF), "falpha": (0, INF)}
out = []
ref = json.load(open(os.path.join(here, "reference.json")))
out.append("== reference predictions of the same windows (no fit), endpoint MSE")
for k, v in ref.items():
    out.append("%-17s " % k + "  ".join("%gs: %.4g m^2 (%d windows, %d diverged)" % (
        h["horizon_s"], h["endpoint_mse_m2"], h["windows"], h["diverged"]) for h in v["horizons"])
        + "   " + v["model"])
out.append("")
for label in ("default", "middle", "unguarded"):
    d = json.load(open(os.path.join(here, "cv-%s.json" % label)))
    out.append("== cv-%s.json" % label)
    out.append("verdict: " + d["verdict"])
    for kind in ("start", "fitted"):
        out.append("pooled %-6s " % kind + "  ".join(
            "%gs: MSE %.4g m^2 (%d windows, %d diverged)" % (h["horizon_s"], h["endpoint_mse_m2"],
                                                            h["windows"], h["diverged"])
            for h in d[kind]))
    hz = d["verdict_horizon_s"]
    out.append("fold  held out    conv  %ds start  %ds fitted  diverged  free  at bound   outside physical range"
               % (hz, hz))
    for f in d["folds"]:
        hs = [h for h in f["start"] if h["horizon_s"] == hz][0]
        hf = [h for h in f["fitted"] if h["horizon_s"] == hz][0]
        bad = ["%s=%.4g" % (c["name"], c["value"]) for c in f["coefficients"]
               if not (RANGES.get(c["name"], (-INF, INF))[0] <= c["value"] <= RANGES.get(c["name"], (-INF, INF))[1])]
        out.append("%-5d %-11s %-5s %9.4g  %10.4g  %8d  %4d  %-10s %s" % (
            f["fold"], os.path.basename(f["held_out"][0])[:-4], "yes" if f["converged"] else "no",
            hs["endpoint_mse_m2"], hf["endpoint_mse_m2"], sum(h["diverged"] for h in f["fitted"]),
            len(f["free"]), ",".join(f["at_bound"]) or "-", " ".join(bad) or "-"))
    vals = {}
    for f in d["folds"]:
        for c in f["coefficients"]:
            vals.setdefault(c["name"], [c["start"]]).append(c["value"])
    out.append("coefficient   start        fitted min .. max over the folds it was free in")
    for n, v in vals.items():
        out.append("  %-10s %11.4g  %11.4g .. %-11.4g (%d folds)" % (n, v[0], min(v[1:]), max(v[1:]), len(v) - 1))
    out.append("")
text = "\n".join(out)
print(text)
open(os.path.join(here, "summary.txt"), "w").write(text + "\n")
EOF
echo "regenerated $here/{records,esso-mmg-start.xml,esso-mmg-filled.xml,reference.json,cv-*.json,cv-*.txt,summary.txt}"
