#!/usr/bin/env python3
"""Cross-season accuracy: SIFT Flow (Rivage's default and options, and the original release) and
OpenCV's DIS and DeepFlow on nearest-pose frame pairs of two simulated surveys months apart
(the demo's January and July: 140106 and 140715), scored against rivage-cli truth-flow on the
pixels whose true match is known. Prints within 3 px and median EPE per pair and method.

  bench/flow_season_table.py SURVEYS_DIR [--a 140106] [--b 140715] [--pairs 8]
      [--cli build/bin/rivage-cli] [--resize build/bench/resize_image]
      [--original /tmp/siftflow-original/siftflow_ref] [--shared ../shared]
      [--variant NAME=OPTIONS ...]

Each image is first written as PNG (resize_image at its own size) so that both programs read
the same pixels. A method "succeeds" on a pair when at least half its scored pixels are within
3 px (the truth class "precise" of docs/compare.md).
"""
import argparse
import json
import math
import os
import shlex
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from flow_sim_table import image_path, read_csv  # noqa: E402


def poses(survey):
    return [(int(r[0]), float(r[9]), float(r[10]), float(r[11]))
            for r in read_csv(os.path.join(survey, "truth", "poses.csv"))]


def nearest_pairs(sa, sb, count):
    """Frames of A with B's frame nearest by boat pose (within 1.5 m and 6 degrees), spread
    evenly over A's survey."""
    pb = poses(sb)
    cands = []
    for seq, x, y, yaw in poses(sa):
        best = min(pb, key=lambda q: math.hypot(q[1] - x, q[2] - y) + 5 * abs(math.remainder(q[3] - yaw, 2 * math.pi)))
        d = math.hypot(best[1] - x, best[2] - y)
        if d < 1.5 and abs(math.remainder(best[3] - yaw, 2 * math.pi)) < math.radians(6):
            cands.append((seq, best[0], d))
    step = max(1, len(cands) // count)
    return cands[step // 2::step][:count]


def score(shared, flo, truth):
    out = subprocess.run([sys.executable, os.path.join(shared, "checks", "flow_eval.py"), flo, "--flo", truth],
                         check=True, capture_output=True, text=True).stdout
    d = json.loads(out)
    return d["within_3px"], d["median_epe"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("surveys")
    ap.add_argument("--a", default="140106")
    ap.add_argument("--b", default="140715")
    ap.add_argument("--pairs", type=int, default=8)
    ap.add_argument("--cli", default="build/bin/rivage-cli")
    ap.add_argument("--resize", default="build/bench/resize_image")
    ap.add_argument("--original", default="/tmp/siftflow-original/siftflow_ref")
    ap.add_argument("--shared", default=os.environ.get("SHARED", "../shared"))
    ap.add_argument("--variant", action="append", default=[],
                    help="NAME=OPTIONS: another register run (forward flow only), e.g. "
                         "'no-multigrid=--no-multigrid'")
    args = ap.parse_args()
    sa, sb = os.path.join(args.surveys, args.a), os.path.join(args.surveys, args.b)
    pairs = nearest_pairs(sa, sb, args.pairs)
    tmp = tempfile.mkdtemp(prefix="rivage-season.")
    variants = [v.split("=", 1) for v in args.variant]
    results = {}  # method -> list of (within_3px, median_epe) per pair
    for seq_a, seq_b, dist in pairs:
        truth, a_png, b_png = (os.path.join(tmp, n) for n in ("truth.flo", "a.png", "b.png"))
        subprocess.run([args.cli, "truth-flow", sa, str(seq_a), sb, str(seq_b), "--out", truth], check=True,
                       stdout=subprocess.DEVNULL)
        for src, dst in ((image_path(sa, seq_a), a_png), (image_path(sb, seq_b), b_png)):
            subprocess.run([args.resize, src, dst, "352x240"], check=True)
        out = os.path.join(tmp, "reg")
        # Rivage's default (both flows, as compare runs it), with OpenCV's flows beside it.
        subprocess.run([args.cli, "register", a_png, b_png, "--out", out, "--bench", "--runs", "1",
                        "--truth-flo", truth], check=True, stdout=subprocess.DEVNULL)
        rep = json.load(open(os.path.join(out, "report.json")))
        for row in rep["bench"]:
            name = {"rivage-siftflow+fb-check": "rivage default", "opencv-dis-medium": "opencv DIS (medium)",
                    "opencv-deepflow": "opencv DeepFlow"}.get(row["method"])
            if name:
                results.setdefault(name, []).append((row["within_3px"], row["median_epe"]))
        for name, opts in variants:
            subprocess.run([args.cli, "register", a_png, b_png, "--out", out, "--quiet", "--no-consistency"]
                           + shlex.split(opts), check=True, stdout=subprocess.DEVNULL)
            results.setdefault("rivage " + name, []).append(score(args.shared, os.path.join(out, "flow.flo"), truth))
        if os.path.exists(args.original):
            prefix = os.path.join(tmp, "ref")
            subprocess.run([args.original, "--quiet", "--out", prefix, a_png, b_png], check=True,
                           stdout=subprocess.DEVNULL)
            results.setdefault("original release", []).append(score(args.shared, prefix + ".flo", truth))
        print("pair %s/%d -> %s/%d (%.2f m apart) done" % (args.a, seq_a, args.b, seq_b, dist), file=sys.stderr)
    names = list(results)
    print("pairs (A seq -> B seq): " + ", ".join("%d->%d" % (a, b) for a, b, _ in pairs))
    print()
    print("| method | " + " | ".join("%d→%d" % (a, b) for a, b, _ in pairs) + " | sum of within 3 px | succeeds |")
    print("| --- |" + " --- |" * (len(pairs) + 2))
    for name in names:
        r = results[name]
        print("| %s | %s | %.2f | %d of %d |" % (name, " | ".join("%.3f (%.1f px)" % (w, e) for w, e in r),
                                                sum(w for w, _ in r), sum(w >= 0.5 for w, _ in r), len(r)))
    if "original release" in results:
        ref = results["original release"]
        print()
        for name in names:
            if not name.startswith("rivage"):
                continue
            r = results[name]
            worse = ["%d→%d %.3f < %.3f" % (pairs[i][0], pairs[i][1], r[i][0], ref[i][0])
                     for i in range(len(r)) if r[i][0] < ref[i][0]]
            lost = sum(ref[i][0] >= 0.5 and r[i][0] < 0.5 for i in range(len(r)))
            print("%s: below the original on %d pair(s)%s; original succeeds and it fails on %d" % (
                name, len(worse), (": " + ", ".join(worse)) if worse else "", lost))


if __name__ == "__main__":
    main()
