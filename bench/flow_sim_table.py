#!/usr/bin/env python3
"""Endpoint error of SIFT Flow (with and without the shore mask) and OpenCV's flows on simulated
pairs: two surveys of the same simulated lake weeks apart (rivage-cli simulate), frames matched
by boat pose, true flow from rivage-cli truth-flow. Scored pixels: those with a known true match
(shore surfaces visible in both frames). The shore mask is drawn as the paper does, from 3D
points (the simulator's truth/points.csv stands in for SLAM landmarks): discs of radius 28 px at
each point seen by the frame, leaving out points below the water level and farther than 150 m.

  bench/flow_sim_table.py SIM_DIR SURVEY_A SURVEY_B [--pairs N] [--cli build/bin/rivage-cli]
"""
import argparse
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import zlib


def read_csv(path):
    rows = []
    for line in open(path):
        if line.startswith("%") or not line.strip():
            continue
        rows.append(line.strip().split(","))
    return rows


def image_path(survey, seq):
    return os.path.join(survey, "%04d" % (seq // 1000), "%04d.jpg" % (seq % 1000))


def write_png(path, w, h, pixels):
    rows = b"".join(b"\x00" + bytes(pixels[y * w:(y + 1) * w]) for y in range(h))
    def chunk(k, b): return struct.pack(">I", len(b)) + k + b + struct.pack(">I", zlib.crc32(k + b))
    open(path, "wb").write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 0, 0, 0, 0))
                           + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def shore_mask(survey, seq, w=704, h=480, radius=28, max_depth=150.0):
    water = 0.0
    for line in open(os.path.join(survey, "truth", "scene.txt")):
        if line.startswith("water_level_z"):
            water = float(line.split()[1])
    pix = bytearray(w * h)
    for r in read_csv(os.path.join(survey, "truth", "points.csv")):
        if int(r[0]) != seq:
            continue
        u, v, z, depth = float(r[1]), float(r[2]), float(r[5]), float(r[6])
        if z < water or depth > max_depth:
            continue
        cx, cy = int(round(u)), int(round(v))
        for y in range(max(0, cy - radius), min(h, cy + radius + 1)):
            dx = int(math.sqrt(max(0, radius * radius - (y - cy) ** 2)))
            for x in range(max(0, cx - dx), min(w, cx + dx + 1)):
                pix[y * w + x] = 255
    return pix


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("sim")
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--pairs", type=int, default=6)
    ap.add_argument("--cli", default="build/bin/rivage-cli")
    args = ap.parse_args()
    sa, sb = os.path.join(args.sim, args.a), os.path.join(args.sim, args.b)
    pa = [(int(r[0]), float(r[9]), float(r[10]), float(r[11])) for r in read_csv(os.path.join(sa, "truth", "poses.csv"))]
    pb = [(int(r[0]), float(r[9]), float(r[10]), float(r[11])) for r in read_csv(os.path.join(sb, "truth", "poses.csv"))]
    # Pairs: frames of A with a frame of B within 1.5 m and 6 degrees, spread over the survey.
    cands = []
    for seq, x, y, yaw in pa:
        best = min(pb, key=lambda q: math.hypot(q[1] - x, q[2] - y) + 5 * abs(math.remainder(q[3] - yaw, 2 * math.pi)))
        d = math.hypot(best[1] - x, best[2] - y)
        if d < 1.5 and abs(math.remainder(best[3] - yaw, 2 * math.pi)) < math.radians(6):
            cands.append((seq, best[0], d))
    step = max(1, len(cands) // args.pairs)
    pairs = cands[::step][:args.pairs]
    tmp = tempfile.mkdtemp(prefix="rivage-flow-sim.")
    totals = {}
    for seq_a, seq_b, dist in pairs:
        truth = os.path.join(tmp, "truth.flo")
        subprocess.run([args.cli, "truth-flow", sa, str(seq_a), sb, str(seq_b), "--out", truth], check=True,
                       stdout=subprocess.DEVNULL)
        mask = os.path.join(tmp, "mask.png")
        write_png(mask, 704, 480, shore_mask(sa, seq_a))
        for variant, extra in (("", []), ("+mask", ["--mask", mask])):
            out = os.path.join(tmp, "out")
            subprocess.run([args.cli, "register", image_path(sa, seq_a), image_path(sb, seq_b), "--out", out, "--bench",
                            "--runs", "1", "--truth-flo", truth] + extra, check=True, stdout=subprocess.DEVNULL)
            rep = json.load(open(os.path.join(out, "report.json")))
            for row in rep["bench"]:
                if variant and not row["method"].startswith("rivage"):
                    continue  # OpenCV's flows take no mask
                key = row["method"] + variant
                t = totals.setdefault(key, {"median": [], "w3": 0.0, "px": 0, "s": []})
                t["median"].append(row["median_epe"])
                t["w3"] += row["within_3px"] * row["pixels"]
                t["px"] += row["pixels"]
                t["s"].append(row["seconds"])
        print("pair %s/%d -> %s/%d (%.2f m apart) done" % (args.a, seq_a, args.b, seq_b, dist), file=sys.stderr)
    print("| method | median EPE per pair (px) | median of those | shore pixels within 3 px (all pairs) | time (s, mean) |")
    print("| --- | --- | --- | --- | --- |")
    for key, t in totals.items():
        med = sorted(t["median"])[len(t["median"]) // 2]
        print("| %s | %s | %.2f | %.1f %% | %.3f |" % (key, " ".join("%.1f" % m for m in t["median"]), med,
                                                     100 * t["w3"] / max(1, t["px"]), sum(t["s"]) / len(t["s"])))
    print("scored shore pixels: %d" % next(iter(totals.values()))["px"])
    print("pairs: " + ", ".join("%d->%d" % (a, b) for a, b, _ in pairs))


if __name__ == "__main__":
    main()
