#!/usr/bin/env python3
"""Period spacing of the default databases below 12 s (issue 13 item 3; docs/default-database.md 5b).

  study_period_spacing.py compare MOORSPEC OLD_HYDRO_DIR NEW_HYDRO_DIR [STEM]
      the same sea states on two database directories (e.g. the 34-period hydro/ of git history
      against the 42-period one): the change is the coarser grid's interpolation error.
  study_period_spacing.py leave-one-out MOORSPEC HYDRO_DIR [STEM]
      the peak period's row removed (interpolated over twice the stored step) against the full one.

Run from the source tree. Prints Markdown tables: line std change (range over the lines) and the
largest motion std change."""
import json, os, shutil, subprocess, sys, tempfile

SEA = ["--hs", "1", "--gamma", "3.3", "--water-level", "0", "--loading", "100",
       "--spreading", "cos2s:10:15", "--no-drift", "--json"]


def response(exe, db, tp, direction):
    out = subprocess.run([exe, "response", "designs/withnell-bay/design.json", "--hydro", db, "--tp", str(tp),
                          "--direction", str(direction)] + SEA, capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def changes(a, b):
    """Line std range and the largest motion std change of a relative to b [%]."""
    lines = [100 * (la["std_kN"] - lb["std_kN"]) / lb["std_kN"] for la, lb in zip(a["lines"], b["lines"])]
    motions = {k: 100 * (a["motions"][k]["std"] - b["motions"][k]["std"]) / b["motions"][k]["std"] for k in b["motions"]}
    worst = max(motions.items(), key=lambda kv: abs(kv[1]))
    return f"{min(lines):+.2f} … {max(lines):+.2f} % | {worst[0]} {worst[1]:+.2f} %"


def copy_without_period(stem, out, period_s):
    for ext in [".1", ".2", ".3", ".8", ".frc", ".hst", ".json"]:
        if not os.path.exists(stem + ext):
            continue
        if ext in (".1", ".2", ".3", ".8"):
            with open(stem + ext) as f, open(out + ext, "w") as g:
                g.writelines(l for l in f if not (l.split() and abs(float(l.split()[0]) - period_s) < 1e-9))
        else:
            shutil.copy(stem + ext, out + ext)


def main(argv):
    mode, exe = argv[1], argv[2]
    print("| Tp or removed row [s] | direction [deg] | line std change, range over the lines | largest motion std change |")
    print("|---|---|---|---|")
    if mode == "compare":
        old, new = argv[3], argv[4]
        stem = argv[5] if len(argv) > 5 else "nw-laden-t10.95-h16.5"
        for tp in [7.0, 8.0, 9.0, 10.0, 11.0]:
            for d in [162, 120, 90]:
                print(f"| {tp:g} | {d} | " + changes(response(exe, f"{old}/{stem}", tp, d), response(exe, f"{new}/{stem}", tp, d)) + " |")
    elif mode == "leave-one-out":
        hydro = argv[3]
        stem = argv[4] if len(argv) > 4 else "nw-laden-t10.95-h16.5"
        with tempfile.TemporaryDirectory() as tmp:
            for tp in [8.0, 9.0, 10.0, 11.0]:
                cut = os.path.join(tmp, f"{stem}-no{tp:g}")
                copy_without_period(f"{hydro}/{stem}", cut, tp)
                for d in [162, 120, 90]:
                    print(f"| {tp:g} ({tp - 0.5:g} → {tp + 0.5:g}) | {d} | " +
                          changes(response(exe, cut, tp, d), response(exe, f"{hydro}/{stem}", tp, d)) + " |")
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(sys.argv)
