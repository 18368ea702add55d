#!/usr/bin/env bash
# Coarse-alignment speed on two surveys (docs/benchmarks.md, "Coarse alignment"): each method
# once with an empty feature cache (cold: every image decoded) and once more reading the cache
# (warm), printing the report's times, the pairs scored and the share the window skips.
#   bench/align_bench.sh SURVEY_A SURVEY_B [METHODS]     (from the repository root, after a build)
set -euo pipefail
a=$1; b=$2; methods=${3:-gps slam orb siftflow seqslam}
cli=${RIVAGE_BUILD:-build}/bin/rivage-cli
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
echo "nproc $(nproc), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-9s %-5s %8s %8s %8s %8s %8s %9s %9s %8s\n' method cache wall_s cpu_s time_s feat_s matrix_s pairs scored skipped
for m in $methods; do
  for pass in cold warm; do
    out=$work/$m-$pass
    # wall and CPU (user + system) of the whole command: on a shared machine the CPU time is
    # the figure that does not depend on the other sessions' load.
    /usr/bin/time -o "$work/time" -f '%e %U %S' \
      "$cli" align "$a" "$b" --method "$m" --cache-dir "$work/cache" --quiet --out "$out" >/dev/null
    python3 - "$out/report.json" "$m" "$pass" "$(cat "$work/time")" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
wall, user, system = (float(x) for x in sys.argv[4].split())
print('%-9s %-5s %8.2f %8.2f %8.2f %8.2f %8.2f %9d %9d %7.1f%%' % (sys.argv[2], sys.argv[3], wall, user + system,
      r['time_s'], r['features_s'], r['matrix_s'], r['pairs_total'], r['pairs_scored'], 100 * r['window_skipped']))
PY
    case $m in gps|slam) break ;; esac   # no features to cache
  done
done
