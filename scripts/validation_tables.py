#!/usr/bin/env python3
"""Markdown tables from `moorspec validate CAMPAIGN --json` (used for docs/validation-withnell-bay.md).
Usage: build/moorspec validate designs/withnell-bay/campaign-1996.json --json > out.json
       python3 scripts/validation_tables.py out.json"""
import json
import sys

r = json.load(open(sys.argv[1]))

def f(v, d=2):
    return "-" if v is None else ("%.*f" % (d, v))

print("### Periods\n")
print("| period | category | loading % | water level m | status | reason |")
print("|---|---|---|---|---|---|")
for p in r["periods"]:
    print("| %s | %s | %s | %s | %s | %s |" % (p["id"], p["category"], f(p["loading_pct"], 0), f(p["water_level_m"]),
                                            p["status"], p["reason"]))
print("\n### 10-min mean maxima per group [t]: measured / moorspec baseline (diff %) / TERMSIM reference run / moorspec on TERMSIM's inputs\n")
groups = [g["group"] for g in r["periods"][0]["groups"]]
print("| period | " + " | ".join(groups) + " |")
print("|---|" + "---|" * len(groups))
for p in r["periods"]:
    if p["status"] == "skipped":
        continue
    cells = []
    for g in p["groups"]:
        m = g["max_10min"]
        cells.append("%s / %s (%s) / %s / %s" % (f(m["measured_t"]), f(m["predicted_t"]), f(m["difference_pct"], 0),
                                              f(m["termsim_t"]), f(m["moorspec_on_termsim_inputs_t"])))
    print("| %s (%s) | " % (p["id"], p["status"]) + " | ".join(cells) + " |")

def errs(title, e):
    print("\n%s\n" % title)
    print("| | n | mean abs % | bias % | RMS ln |")
    print("|---|---|---|---|---|")
    o = e["overall"]
    print("| overall | %d | %s | %s | %s |" % (o["count"], f(o["mean_abs_pct"], 1), f(o["bias_pct"], 1), f(o["rms_log_ratio"], 3)))
    for k, v in e["per_group"].items():
        print("| %s | %d | %s | %s | %s |" % (k, v["count"], f(v["mean_abs_pct"], 1), f(v["bias_pct"], 1), f(v["rms_log_ratio"], 3)))
    for k, v in e["per_loading"].items():
        print("| loading %s | %d | %s | %s | %s |" % (k, v["count"], f(v["mean_abs_pct"], 1), f(v["bias_pct"], 1), f(v["rms_log_ratio"], 3)))

errs("### Errors of the moorspec baseline (10-min mean maxima, diagnosed periods)", r["errors_baseline"]["max_10min"])
errs("### Errors of the moorspec baseline (3-h maxima)", r["errors_baseline"]["max_3h"])
errs("### Errors of TERMSIM's reference runs on the same periods (10-min mean maxima)", r["errors_termsim"]["max_10min"])
print("\n### Diagnosis (%d %s sign flips)\n" % (r["diagnosis_method"]["sign_flips"], "exact" if r["diagnosis_method"]["exact"] else "random"))
print("| rank | cause | explained variance % | family-wise p | CV gain % | estimate +- jackknife se | at range bound | significant |")
print("|---|---|---|---|---|---|---|---|")
for i, d in enumerate(r["diagnosis"]):
    print("| %d | %s | %.1f | %.3f | %.1f | %s = %.3f +- %.3f | %s | %s |" % (
        i + 1, d["cause"], 100 * d["explained_variance"], d["p_value"], d["cross_validated_gain_pct"], d["parameter"],
        d["estimate"], d["uncertainty"], "yes" if d["at_range_bound"] else "", "yes" if d["significant"] else "no"))
for c in r["confounded"]:
    print("\ncannot be told apart: %s (sensitivity correlation %.2f)" % (" and ".join(c["causes"]), c["sensitivity_correlation"]))
print("\nextension: %s\n" % r["extension"]["decision"])
print("gain: in-sample %.1f %%, cross-validated %.1f %%" % (r["gain"]["in_sample_pct"], r["gain"]["cross_validated_pct"]))
print("\nperformance: %.1f s wall, %d response analyses" % (r["performance"]["wall_time_s"], r["performance"]["response_analyses"]))
print("\nwarnings:\n")
for w in r["warnings"]:
    print("- " + w)
