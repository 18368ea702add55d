#!/usr/bin/env python3
"""compare_quality_fit.py PAIRS.csv [--check CM CP EP]

Fits the thresholds of compare's quality guess (core/compare/quality.h) on the rows that
build/bench/compare_calibration wrote: a grid search over (misaligned_max_consistency,
precise_min_consistency, precise_max_energy) for the highest mean per-class recall (classes
are unbalanced), then prints the confusion matrix (truth rows, guess columns) and the shares
by truth per survey gap. --check scores given thresholds instead of fitting."""
import csv
import sys

CLASSES = ("precise", "coarse", "misaligned")


def guess(row, cm, cp, ep):
    c, e = row["consistency"], row["normalized_energy"]
    if c < cm:
        return "misaligned"
    if c >= cp and e <= ep:
        return "precise"
    return "coarse"


def score(rows, cm, cp, ep):
    recall = []
    for k in CLASSES:
        of = [r for r in rows if r["truth"] == k]
        if of:
            recall.append(sum(guess(r, cm, cp, ep) == k for r in of) / len(of))
    return sum(recall) / len(recall)


def main():
    rows = []
    with open(sys.argv[1]) as f:
        for r in csv.DictReader(f):
            for k in ("consistency", "normalized_energy", "truth_within_3px"):
                r[k] = float(r[k])
            r["days"] = int(r["days"])
            rows.append(r)
    if "--check" in sys.argv:
        i = sys.argv.index("--check")
        best = tuple(float(v) for v in sys.argv[i + 1:i + 4])
    else:
        best, best_score = None, -1
        for cm in [x / 100 for x in range(2, 31)]:
            for cp in [x / 100 for x in range(int(cm * 100), 61)]:
                # Energies per pixel of the release's descriptor (SIFT Flow's default since
                # 2026-12-23) reach 2500 on these pairs; Lowe's stayed under 2000.
                for ep in list(range(1000, 3001, 100)) + [1e9]:
                    s = score(rows, cm, cp, ep)
                    if s > best_score + 1e-12:
                        best, best_score = (cm, cp, ep), s
    cm, cp, ep = best
    print(f"{len(rows)} pairs; thresholds: misaligned_max_consistency {cm:.2f}, "
          f"precise_min_consistency {cp:.2f}, precise_max_energy {ep:g}")
    print(f"mean per-class recall {score(rows, cm, cp, ep):.3f}, agreement "
          f"{sum(guess(r, cm, cp, ep) == r['truth'] for r in rows) / len(rows):.3f}")
    print("| truth \\ guess | " + " | ".join(CLASSES) + " | pairs |")
    print("| --- | --- | --- | --- | --- |")
    for t in CLASSES:
        of = [r for r in rows if r["truth"] == t]
        print(f"| {t} | " + " | ".join(str(sum(guess(r, cm, cp, ep) == g for r in of))
                                      for g in CLASSES) + f" | {len(of)} |")
    print("\n| surveys | days apart | pairs | precise | coarse | misaligned (truth) | guess agrees |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    keys = sorted({(r["a_survey"], r["b_survey"], r["days"]) for r in rows}, key=lambda k: abs(k[2]))
    for a, b, d in keys:
        of = [r for r in rows if (r["a_survey"], r["b_survey"]) == (a, b)]
        n = len(of)
        share = {k: sum(r["truth"] == k for r in of) / n for k in CLASSES}
        agree = sum(guess(r, cm, cp, ep) == r["truth"] for r in of) / n
        print(f"| {a} → {b} | {d} | {n} | {share['precise']:.0%} | {share['coarse']:.0%} | "
              f"{share['misaligned']:.0%} | {agree:.0%} |")


if __name__ == "__main__":
    main()
