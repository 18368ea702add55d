#!/usr/bin/env python3
"""The ideal coarse alignment of two simulated surveys, for measuring later steps alone.

For each frame of A, the frame of B whose true boat position (truth/poses.csv) is nearest;
the score is that distance in metres. Writes alignment.csv (docs/data-formats.md) on stdout.
usage: truth_alignment.py SURVEY_A SURVEY_B > DIR/alignment.csv
"""
import csv
import math
import sys


def true_positions(survey):
    with open(survey + "/truth/poses.csv") as f:
        rows = list(csv.reader(f))
    col = {name.lstrip("%"): i for i, name in enumerate(rows[0])}
    return [(int(r[col["seq"]]), float(r[col["boat_x"]]), float(r[col["boat_y"]])) for r in rows[1:]]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    a, b = true_positions(sys.argv[1]), true_positions(sys.argv[2])
    print("a_seq,b_seq,score")
    for seq, x, y in a:
        best = min(b, key=lambda p: (p[1] - x) ** 2 + (p[2] - y) ** 2)
        print("%d,%d,%.3f" % (seq, best[0], math.hypot(best[1] - x, best[2] - y)))


if __name__ == "__main__":
    main()
