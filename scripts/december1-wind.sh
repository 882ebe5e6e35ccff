#!/bin/sh
# December 1 1996 (report 6.4.2, 7.2, Tables 6.3, 7.1, 7.2): runs 2c-2g of the report with moorspec's
# spectral solver: swell Hs 0.12 m, Tm01 13.0 s, direction 192 deg; wind 11.6 m/s at 10 m, 273 deg
# (240, 295 deg for 2f, 2g), Harris-DNV or API gusts; water level +1.3 m, laden (S125PER is the loaded
# ship). Prints the breast-line groups (forward 3-5, aft 12-14) per run. Usage:
#   scripts/december1-wind.sh [path/to/moorspec]
set -e
MOORSPEC=${1:-build/moorspec}
DIR=$(mktemp -d)
sea() {  # name spectrum wind_direction (spectrum "off": no wind)
  if [ "$2" = off ]; then wind=""; else
    wind=", \"wind\": {\"speed_m_s\": 11.6, \"direction_deg\": $3, \"height_m\": 10, \"spectrum\": \"$2\"}"; fi
  printf '{"name": "December 1, run %s", "spectrum": "jonswap", "hs_m": 0.12, "tm01_s": 13.0, "gamma": 3.3, "direction_deg": 192%s}\n' "$1" "$wind" > "$DIR/$1.json"
  "$MOORSPEC" response designs/withnell-bay/design.json --sea "$DIR/$1.json" --water-level 1.3 --loading 100 --json > "$DIR/$1.out.json"
}
sea 2c off 0
sea 2d harris 273
sea 2e api 273
sea 2f harris 240
sea 2g harris 295
sea 2d-npd npd 273
python3 - "$DIR" <<'PY'
import json, sys
d = sys.argv[1]
groups = {"breast fwd": [3, 4, 5], "breast aft": [12, 13, 14]}
print("run      group        mean_t  std_wf_kN std_wind_kN  max10min_t  max3h_t  wind-only max10min_t max3h_t")
for run in ["2c", "2d", "2e", "2f", "2g", "2d-npd"]:
    j = json.load(open(f"{d}/{run}.out.json"))
    lines = {l["id"]: l for l in j["lines"]}
    for g, ids in groups.items():
        ls = [lines[i] for i in ids]
        mx = lambda k: max(l[k] for l in ls)
        print(f"{run:8s} {g:11s} {mx('mean_t'):7.2f} {mx('std_wave_frequency_kN'):9.2f} {mx('std_wind_kN'):10.2f} "
              f"{mx('mean_max_10min_t'):11.2f} {mx('max_3h_t'):8.2f} {mx('mean_max_10min_wind_t'):14.2f} {mx('max_3h_wind_t'):8.2f}")
    if run == "2d":
        print("  mean wind load:", {k: round(v, 1) for k, v in j["environment"]["mean_wind_load"].items()})
PY
rm -r "$DIR"
