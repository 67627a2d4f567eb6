#!/bin/sh
# Benchmark of a report in headless Chromium (issue 14's goals: opens in < 2 s, animates at
# >= 30 frames/s): the time from navigation to the 3D view's first frame and the frames drawn with
# requestAnimationFrame during 3 s of playback, through tests/planner/report/browser_check.js
# --bench. A figure, not a test: run it when the machine is quiet (the load is printed with it).
#   tools/bench_report.sh [REPORT.html] [RUNS]   (default renders/pylon/report.html, 3 runs)
set -eu
cd "$(dirname "$0")/.."
report=${1:-renders/pylon/report.html}
runs=${2:-3}
chromium=${MANITOUR_CHROMIUM:-/usr/bin/chromium}
[ -f "$report" ] || { echo "bench_report: $report: not found (build/manitour demo --fast --no-compare writes renders/pylon/report.html)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
size=$(stat -c %s "$report")
echo "report $report: $(awk "BEGIN{printf \"%.2f\", $size / 1048576}") MB; load average: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores"
i=1
while [ "$i" -le "$runs" ]; do
  json=$(node tests/planner/report/browser_check.js "$chromium" "$report" "$out" --bench | tail -n 1)
  node -e '
    const r = JSON.parse(process.argv[1]);
    if (r.error) { console.log("run " + process.argv[2] + ": error: " + r.error); process.exit(1); }
    const f = (v, d) => v === null || v === undefined ? "-" : v.toFixed(d);
    console.log("run " + process.argv[2] + ": first frame " + f(r.first_frame_ms, 0) + " ms after navigation (DOMContentLoaded " +
                f(r.dom_content_loaded_ms, 0) + " ms, load " + f(r.load_event_ms, 0) + " ms); playback " + f(r.fps, 1) +
                " frames/s (" + r.frames + " frames in " + f(r.play_ms, 0) + " ms, median gap " + f(r.frame_gap_ms.median, 1) +
                " ms, worst " + f(r.frame_gap_ms.max, 1) + " ms); " + r.draw_calls + " draw calls, " + r.triangles + " triangles" +
                (r.console_errors.length ? "; console errors: " + JSON.stringify(r.console_errors) : ""));' "$json" "$i"
  i=$((i + 1))
done
