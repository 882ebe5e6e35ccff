#!/usr/bin/env python3
"""Builds designs/withnell-bay/campaign-1996.json from the report's parsed appendix tables
(../shared/reference/report-appendix-tables.json: Appendix F measured, Appendix G TERMSIM) and
Tables 6.2/6.3 of the report (typed in below, with their source on every field).

Usage: python3 scripts/make_campaign_1996.py ../shared/reference/report-appendix-tables.json \
           designs/withnell-bay/campaign-1996.json
tests/validation/test_campaign.cpp checks the result against the same tables."""
import json
import sys

GROUPS = {"head": [1, 2], "breast fwd": [3, 4, 5], "spring fwd": [6, 7, 8], "spring aft": [9, 10, 11],
          "breast aft": [12, 13, 14], "stern": [15, 16]}

# Table 6.3 (TERMSIM inputs) per run: water level [m AHD], hyd file, wind (speed, dir), current
# (speed, dir), waves [(label, Hs, Tm, direction)], softer tails flag, shoaling note.
def run(no, wl, hyd, wind, cur, waves, soft=False, note=None):
    r = {"run": no, "water_level_m": wl, "hyd_file": hyd,
         "wind": None if wind is None else {"speed_m_s": wind[0], "direction_deg": wind[1], "spectrum": wind[2]},
         "current": None if cur is None else {"speed_m_s": cur[0], "direction_deg": cur[1]},
         "waves": [{"label": w[0], "hs_m": w[1], "tm_s": w[2], "direction_deg": w[3]} for w in waves],
         "softer_tails": soft}
    if note: r["note"] = note
    return r

def two(label, hs, tm, d1, d2):
    # Report 6.4.4: two equal spectra with the total energy, Hs_i = Hs / sqrt(2), at d1 and d2.
    return [(label + " 1", round(hs / 2 ** 0.5, 4), tm, d1), (label + " 2", round(hs / 2 ** 0.5, 4), tm, d2)]

RUNS = {
 "oct09": [run("1", -0.5, "S125PAR", (6.9, 285, "Harris"), None, [("swell", 0.08, 13.4, 195)],
               note="theta_sea 260 deg in Table 6.3 without a sea Hs: not modelled")],
 "dec01": [run("2a", 1.3, "S125PER", (11.6, 273, "Harris"), None, []),
           run("2b", 1.3, "S125PER", (11.6, 273, "API"), None, []),
           run("2c", 1.3, "S125PER", None, None, [("swell", 0.12, 13.0, 192)]),
           run("2d", 1.3, "S125PER", (11.6, 273, "Harris"), None, [("swell", 0.12, 13.0, 192)]),
           run("2e", 1.3, "S125PER", (11.6, 273, "API"), None, [("swell", 0.12, 13.0, 192)]),
           run("2f", 1.3, "S125PER", (11.6, 240, "Harris"), None, [("swell", 0.12, 13.0, 192)]),
           run("2g", 1.3, "S125PER", (11.6, 295, "Harris"), None, [("swell", 0.12, 13.0, 192)])],
 "jul15a": [run("3a-1", -0.4, "NWSandp", (6.1, 170, "Harris"), (0.3, 120), [("swell", 0.19, 12.0, 193)],
                note="sea state direction 179 deg (Table 6.3); its Hs/Tp are not tabulated"),
            run("3a-2", -0.4, "NWSandp", (6.1, 170, "Harris"), (0.3, 120), [("swell", 0.17, 12.0, 198)],
                note="channel-parallel 198 deg, shoaling 0.9")],
 "jul15b": [run("3b-1", 0.9, "NWSandp", (5.7, 173, "Harris"), (0.5, 120), [("swell", 0.21, 11.5, 191)]),
            run("3b-2", 0.9, "NWSandp", (5.7, 173, "Harris"), (0.5, 120), [("swell", 0.19, 11.5, 198)]),
            run("3b-3", 0.9, "NWSandp", (5.7, 173, "constant"), (0.5, 120), [])],
 "jul21": [run("4a-1", -1.3, "NWSandp", None, (0.4, 300), [("swell", 0.24, 15.7, 183)]),
           run("4a-2", -1.3, "NWSandp", None, (0.4, 300), [("swell", 0.24, 15.7, 194)]),
           run("4a-3", -1.3, "NWSandp", None, (0.4, 300), [("swell", 0.24, 15.7, 205)]),
           run("4a-4", -1.3, "NWSandp", None, (0.4, 300), two("swell", 0.24, 15.7, 177, 189)),
           run("4a-5", -1.3, "NWSandp", None, (0.4, 300), two("swell", 0.24, 15.7, 172, 194)),
           run("4a-6", -1.3, "NWSandp", None, (0.4, 300), two("swell", 0.24, 15.7, 166, 200)),
           run("4a-7", -1.3, "NWSandp", None, (0.4, 300), two("swell", 0.24, 15.7, 161, 205)),
           run("4a-8", -1.3, "NWSandp", None, (0.4, 300), [("swell", 0.22, 15.7, 198)])],
 "jul22": [run("4b-1", -1.1, "S125PAR", None, (0.2, 120), [("swell", 0.27, 14.0, 189)]),
           run("4b-2", -1.1, "S125PAR", None, (0.2, 120), [("swell", 0.27, 14.0, 197)]),
           run("4b-3", -1.1, "S125PAR", None, (0.2, 120), [("swell", 0.27, 14.0, 197)], soft=True),
           run("4b-4", -1.1, "S125PAR", None, (0.2, 120), two("swell", 0.27, 14.0, 184, 194), soft=True),
           run("4b-5", -1.1, "S125PAR", None, (0.2, 120), two("swell", 0.27, 14.0, 179, 199), soft=True),
           run("4b-6", -1.1, "S125PAR", None, (0.2, 120), two("swell", 0.27, 14.0, 173, 205), soft=True),
           run("4b-7", -1.1, "S125PAR", None, (0.2, 120), two("swell", 0.27, 14.0, 169, 209), soft=True),
           run("4b-8", -1.1, "S125PAR", None, (0.2, 120), [("swell", 0.24, 14.0, 198)], soft=True)],
 "jul28": [run("4c-1", 1.0, "NWSandp", (2.0, 75, "Harris"), None, [("swell", 0.24, 14.5, 188)]),
           run("4c-2", 1.0, "NWSandp", (2.0, 75, "Harris"), None, two("swell", 0.24, 14.5, 178, 198)),
           run("4c-3", 1.0, "S125PAR", (2.0, 75, "Harris"), None, [("swell", 0.24, 14.5, 188)]),
           run("4c-4", 1.0, "S125PER", (2.0, 75, "Harris"), None, [("swell", 0.24, 14.5, 188)]),
           run("4c-5", 1.0, "S125PER", (2.0, 75, "Harris"), None, two("swell", 0.24, 14.5, 182, 194)),
           run("4c-6", 1.0, "NWSandp", (2.0, 75, "Harris"), None, [("swell", 0.22, 14.5, 198)]),
           run("4c-7", 1.0, "S125PER", (2.0, 75, "Harris"), None, [("swell", 0.22, 14.5, 198)])],
 "aug01": [run("4d-1", 1.6, "S125PER", (5.6, 321, "Harris"), (0.2, 300), [("swell", 0.31, 14.4, 192)]),
           run("4d-2", 1.6, "S125PER", (5.6, 321, "Harris"), (0.2, 300), two("swell", 0.31, 14.4, 187, 197)),
           run("4d-3", 1.6, "S125PER", (5.6, 321, "Harris"), (0.2, 300), two("swell", 0.31, 14.4, 181, 203)),
           run("4d-4", 1.6, "S125PER", (5.6, 321, "Harris"), (0.2, 300), [("swell", 0.28, 14.4, 198)]),
           run("4d-5", 1.6, "NWSandp", (5.6, 321, "Harris"), (0.2, 300), [("swell", 0.28, 14.4, 198)])],
 "aug02": [run("4e-1", 1.8, "S125PER", (7.4, 80, "Harris"), (0.2, 120), two("swell", 0.31, 14.0, 172, 198)),
           run("4e-2", 1.8, "S125PER", (7.4, 80, "Harris"), (0.2, 120), [("swell", 0.28, 14.0, 198)])],
 "jul19": [run("4f-1", -0.5, "S125PAR", (4.0, 80, "Harris"), (0.4, 120), two("swell", 0.30, 14.0, 177, 201)),
           run("4f-2", -0.5, "S125PAR", (4.0, 80, "Harris"), (0.4, 120), [("swell", 0.27, 14.0, 198)])],
}
REFERENCE_RUN = {"oct09": "1", "dec01": "2c", "jul15a": "3a-1", "jul15b": "3b-1", "jul21": "4a-1",
                 "jul22": "4b-1", "jul28": "4c-1", "aug01": "4d-1", "aug02": "4e-1", "jul19": "4f-1"}

SWELL_GAMMA_NOTE = "JONSWAP gamma 3.3 assumed (6.2.1: best-fit JONSWAP, gamma not stated); Tm read as Tm01"

def swell(hs, tm, d, spread, src):
    return {"label": "swell", "hs_m": hs, "tm_s": tm, "spectrum": "jonswap", "gamma": 3.3,
            "direction_deg": d, "spreading_deg": spread, "source": src + "; " + SWELL_GAMMA_NOTE}

# Periods: (id, category, Appendix F index or None, date, time, intervals, loading %, loading source,
# water level, waves, wind, current, notes)
PERIODS = [
 ("oct09", "tide", 0, "1996-10-09", "01:00-04:20", 100, "assumed: TERMSIM used the loaded S125PAR file (Table 6.3)", -0.5,
  [swell(0.08, 13.4, 195, None, "Appendix F header (Hs, direction), Table 6.3 (Tm)")],
  {"speed_m_s": 6.9, "direction_deg": 285, "source": "Table 6.3"}, None,
  "tide period: maxima and minima are measured from the overall mean after removing the tide (5.3.2), not from the interval average"),
 ("dec01", "wind", 1, "1996-12-01", "23:40-01:50", 100, "assumed: TERMSIM used the loaded S125PER file (Table 6.3)", 1.3,
  [swell(0.12, 13.0, 192, None, "Appendix F header (Hs, direction), Table 6.3 (Tm)")],
  {"speed_m_s": 11.6, "direction_deg": 273, "source": "Appendix F header, Table 6.3"}, None,
  "wind period (11.6 m/s offshore): wind loads are not in the model yet"),
 ("jul15a", "sea", 2, "1996-07-15", "17:20-19:40", 0, "assumed: TERMSIM used the ballast NWSandp file (Table 6.3)", -0.4,
  [{"label": "sea", "hs_m": 1.1, "tp_s": 6.3, "spectrum": "jonswap", "gamma": 3.3, "direction_deg": 179,
    "spreading_deg": None, "source": "6.4.3 (Hs 1.1 m, Tp 6.3 s), Table 6.3 (theta_sea 179); gamma 3.3 assumed"},
   swell(0.19, 12.0, 193, None, "Appendix F header, Table 6.3")],
  {"speed_m_s": 6.1, "direction_deg": 170, "source": "Table 6.3"}, {"speed_m_s": 0.3, "direction_deg": 120, "source": "Table 6.3 (estimated)"},
  "sea-state period (short waves)"),
 ("jul15b", "sea", 3, "1996-07-15", "19:50-21:30", 0, "assumed: TERMSIM used the ballast NWSandp file (Table 6.3)", 0.9,
  [{"label": "sea", "hs_m": 1.19, "tp_s": 6.3, "spectrum": "jonswap", "gamma": 3.3, "direction_deg": 182,
    "spreading_deg": None, "source": "Appendix F header (total 1.21 m, swell 0.22 m: sea sqrt(1.21^2 - 0.22^2)), 6.4.3 (Tp), Table 6.3 (theta_sea 182)"},
   swell(0.22, 11.5, 191, None, "Appendix F header (Hs), Table 6.3 (Tm, direction)")],
  {"speed_m_s": 5.7, "direction_deg": 173, "source": "Table 6.3"}, {"speed_m_s": 0.5, "direction_deg": 120, "source": "Table 6.3 (estimated)"},
  "sea-state period (short waves)"),
 ("jul21", "swell", 4, "1996-07-21", "17:40-19:30", 0, "Table 6.2", -1.3,
  [swell(0.24, 15.7, 183, 33, "Table 6.2")], None, {"speed_m_s": 0.4, "direction_deg": 300, "source": "Table 6.3 (estimated)"}, None),
 ("jul22", "swell", 5, "1996-07-22", "07:50-10:50", 100, "Table 6.2", -1.1,
  [swell(0.26, 14.0, 189, 30, "Table 6.2")], None, {"speed_m_s": 0.2, "direction_deg": 120, "source": "Table 6.3 (estimated)"}, None),
 ("jul28", "swell", 6, "1996-07-28", "07:00-10:00", 40, "Table 6.2", 1.0,
  [swell(0.24, 14.5, 188, 30, "Table 6.2")], {"speed_m_s": 2.0, "direction_deg": 75, "source": "Table 6.3"}, None, None),
 ("aug01", "swell", 7, "1996-08-01", "23:50-02:10", 30, "Table 6.2", 1.6,
  [swell(0.31, 14.4, 192, 34, "Table 6.2")], {"speed_m_s": 5.6, "direction_deg": 321, "source": "Table 6.3"},
  {"speed_m_s": 0.2, "direction_deg": 300, "source": "Table 6.3 (estimated)"}, None),
 ("aug02", "swell", None, "1996-08-02", "11:00-12:50", 100, "Table 6.2", 1.8,
  [swell(0.31, 14.0, 185, 39, "Table 6.2")], {"speed_m_s": 7.4, "direction_deg": 80, "source": "Table 6.3"},
  {"speed_m_s": 0.2, "direction_deg": 120, "source": "Table 6.3 (estimated)"}, None),
 ("jul19", "swell", None, "1996-07-19", "07:10-10:30", 80, "Table 6.2", -0.5,
  [swell(0.30, 14.0, 189, 30, "Table 6.2")], {"speed_m_s": 4.0, "direction_deg": 80, "source": "Table 6.3"},
  {"speed_m_s": 0.4, "direction_deg": 120, "source": "Table 6.3 (estimated)"}, None),
]

def minutes(span):
    a, b = span.split("-")
    ta = int(a[:2]) * 60 + int(a[3:])
    tb = int(b[:2]) * 60 + int(b[3:])
    return (tb - ta) % (24 * 60)

def line_stats(stats, termsim=False):
    out = []
    for k in range(1, 17):
        s = stats["mooring leg %d" % k]
        e = {"id": k}
        for key in ("overall_mean", "avg_mean", "avg_std", "min_mean", "min_std", "max_mean", "max_std"):
            if key in s:
                e[key + "_t"] = s[key]
        e["max_3h_t"] = s["max3h"]
        if termsim:
            e["pretension_t"] = s.get("pretension")
            e["std_t"] = s.get("std")
        out.append(e)
    return out

def main(tables_path, out_path):
    t = json.load(open(tables_path))
    sim = {s["header"]["No."]: s for s in t["simulated"]}
    sim_key = {"1": "1", "3a-1": "3a-1"}
    periods = []
    for pid, cat, fidx, date, time, load, load_src, wl, waves, wind, cur, note in PERIODS:
        p = {"id": pid, "category": cat, "date": date, "time": time,
             "intervals": minutes(time) // 10,
             "intervals_source": "time span / 10 min (the report does not state how many intervals it dropped for winch adjustments)",
             "loading_pct": load, "loading_source": load_src, "water_level_m": wl,
             "water_level_source": "Table 6.3 (TERMSIM input, m AHD)",
             "waves": waves, "wind": wind, "current": cur,
             "maxima_reference": "overall_mean" if cat == "tide" else "interval_average"}
        if note: p["note"] = note
        if cat == "wind": p["dominant_load"] = "wind"
        if fidx is None:
            p["lines"] = None
            p["lines_source"] = "no Appendix F table for this period in the reference material"
        else:
            p["lines"] = line_stats(t["measured"][fidx]["stats"])
            p["lines_source"] = "Appendix F table %d (%s %s)" % (fidx + 1, t["measured"][fidx]["header"]["date"], t["measured"][fidx]["header"]["time"])
        runs = []
        for r in RUNS[pid]:
            rr = dict(r)
            s = sim.get(r["run"])
            rr["lines"] = line_stats(s["stats"], termsim=True) if s else None
            rr["lines_source"] = ("Appendix G run " + r["run"]) if s else "no Appendix G table in the reference material"
            runs.append(rr)
        p["termsim"] = {"reference_run": REFERENCE_RUN[pid], "runs": runs,
                        "inputs_source": "Table 6.3; two-direction runs split Hs as Hs/sqrt(2) per direction (6.4.4)"}
        periods.append(p)
    campaign = {
        "name": "Withnell Bay LNG jetty, Northwest class 125,000 m3 carrier, 1996 line-force campaign",
        "design": "design.json",
        "hydro": None,
        "force_unit": "t",
        "line_groups": [{"name": n, "lines": l} for n, l in GROUPS.items()],
        "source": "moored-lng-carrier-report: Appendix F (measured), Appendix G (TERMSIM), Tables 6.2, 6.3; built by scripts/make_campaign_1996.py",
        "periods": periods,
    }
    with open(out_path, "w") as f:
        json.dump(campaign, f, indent=1)
        f.write("\n")

if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
