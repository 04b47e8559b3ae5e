#!/usr/bin/python3
"""Markdown tables of the polydisperse ensembles (docs/validation.md, "Weak
polydispersity") from the JSON objects of `poly_ensemble_report.py --json`, one file per
ensemble, with the thesis's values (section 5.1) beside ours.

usage: /usr/bin/python3 scripts/poly_tables.py RESULT.json ...
Each file's "label" picks the thesis row (lin_p, lin_s, fric_p, fric_s, hertz_p, hertz_s,
lin_p_8x8, lin_p_v10, lin_p_v100 and the same with a _thesis_cut suffix).
"""
import json
import sys

# Thesis 5.1 (one packing each, sigma_zz / velocity signals): low-frequency speed by the
# cut-off method, transmitted band, band gaps, clapping contacts.
THESIS = {
    "lin_p": ("linear P", "174", "below ~8 kHz", "18-21 kHz", "~20"),
    "lin_s": ("linear S", "~125", "below ~8 kHz; S to ~35 kHz", "-", "-"),
    "fric_p": ("frictional P", "~200", "to ~12 kHz; spectrum to ~54 kHz", "-", "-"),
    "fric_s": ("frictional S", "-", "-", "-", "-"),
    "hertz_p": ("Hertz P", "156", "as linear", "-", "-"),
    "hertz_s": ("Hertz S", "106", "-", "-", "-"),
    "lin_p_8x8": ("linear P, 8x8 section", "174", "to ~8 kHz", "around 18 kHz", "-"),
    "lin_p_v10": ("linear P, pulse / 10", "slightly below 174", "same", "same", "-"),
    "lin_p_v100": ("linear P, pulse / 100", "slightly below 174", "same", "same", "2"),
}


def pm(s, digits=1, scale=1.0):
    if not s or s.get("n", 0) == 0:
        return "-"
    return f"{s['mean'] / scale:.{digits}f} ± {s['std'] / scale:.{digits}f}"


def gaps(o, f_max=40e3):
    parts = [f"{a / 1e3:.1f}-{b / 1e3:.1f}" if b > a else f"{a / 1e3:.1f}"
             for a, b in o["gaps"] if a <= f_max]
    return ", ".join(parts) or "none"


def thesis_row(label):
    base = label.replace("_thesis_cut", "")
    name, speed, band, gap, clap = THESIS.get(base, (base, "-", "-", "-", "-"))
    if label.endswith("_thesis_cut"):
        name += " (cut-off f > 3 kHz, k > 12/m)"
    return name, speed, band, gap, clap


def main(paths):
    results = [json.load(open(p)) for p in paths]
    print("| case | R | C | V cut-off, mean image [m/s] | V cut-off, per realization "
          "| the same, cut-off from the whole image | thesis V | fit [kHz] |")
    print("|---|---|---|---|---|---|---|---|")
    for o in results:
        name, speed, *_ = thesis_row(o["label"])
        each = o["per_realization"]
        print(f"| {name} | {o['realizations']} | {pm(o['coordination'], 3)} "
              f"| {o['cutoff_speed']:.1f} | {pm(each['cutoff_speed'])} "
              f"| {o['cutoff_speed_whole_image']:.1f}; {pm(each['cutoff_speed_whole_image'])} "
              f"| {speed} | {o['fit'][0] / 1e3:g}-{o['fit'][1] / 1e3:g} |")
    print()
    print("| case | band, far/near ≥ 0.1 [kHz] (mean image; per realization) | knee [kHz] "
          "(mean image; per realization) | thesis band | gaps < 40 kHz, mean image [kHz] "
          "| realizations with a gap in 18-21 kHz | thesis gaps |")
    print("|---|---|---|---|---|---|---|")
    for o in results:
        name, _, band, gap, _ = thesis_row(o["label"])
        g = o["gap_check"]
        print(f"| {name} | {o['band_edge'] / 1e3:.1f}; "
              f"{pm(o['per_realization']['band_edge'], 1, 1e3)} "
              f"| {o['knee'] / 1e3:.1f}; {pm(o['per_realization']['knee'], 1, 1e3)} "
              f"| {band} | {gaps(o)} | {g['realizations_with_gap']} of {g['of']} | {gap} |")
    print()
    print("| case | clapping events by the end (mean ± std; range) | mean events by "
          "0.1 / 0.5 ms | thesis (contacts) | "
          "first-lobe speed [m/s] | spectrum top, layer near [kHz] "
          "| deepest frequency above the band: f, layer |")
    print("|---|---|---|---|---|---|---|")
    for o in results:
        name, *_, clap = thesis_row(o["label"])
        c = o["clapping"]
        deep = o["deepest_above_band"]
        where = f"{deep['f'] / 1e3:.1f} kHz, {deep['depth']}" if deep["f"] else "-"
        early = " / ".join(f"{v:.1f}" for _, v in o["clapping_at"][:2])
        print(f"| {name} | {pm(c, 1)}; {c['min']:.0f}-{c['max']:.0f} | {early} | {clap} "
              f"| {pm(o['first_lobe_speed'])} | {o['spectrum_top'] / 1e3:.1f} | {where} |")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1:])
