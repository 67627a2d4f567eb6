#!/bin/sh
# Benchmark of a report in headless Chromium (issue 14's goals: opens in < 2 s, animates at
# >= 30 frames/s): the time from navigation to the 3D view's first frame and the frames drawn with
# requestAnimationFrame during 3 s of playback, through tests/planner/report/browser_check.js
# --bench. A figure, not a test: run it when the machine is quiet (the load is printed with it).
# Each run is measured twice: "cold", a fresh headless Chromium whose first WebGL context starts
# SwiftShader (~2 s on 2 cores, whatever the page), and "warm", a browser already running (a
# WebGL context made in about:blank first), as when a user opens the report in their browser.
#   tools/bench_report.sh [REPORT.html] [RUNS]   (default renders/pylon/report.html, 3 runs)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
report=${1:-$root/renders/pylon/report.html}
runs=${2:-3}
chromium=${MANITOUR_CHROMIUM:-/usr/bin/chromium}
[ -f "$report" ] || { echo "bench_report: $report: not found (build/manitour demo --fast --no-compare writes renders/pylon/report.html)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
size=$(stat -c %s "$report")
echo "report $report: $(awk "BEGIN{printf \"%.2f\", $size / 1048576}") MB; load average: $(cut -d' ' -f1-3 /proc/loadavg); $(nproc) cores"
i=1
while [ "$i" -le "$runs" ]; do
  for mode in cold warm; do
    flag=
    [ "$mode" = warm ] && flag=--warm
    json=$(node "$root/tests/planner/report/browser_check.js" "$chromium" "$report" "$out" --bench $flag | tail -n 1)
    node -e '
      const [json, run, mode] = process.argv.slice(1), r = JSON.parse(json);
      if (r.error) { console.log("run " + run + ", " + mode + ": error: " + r.error); process.exit(1); }
      const f = (v, d) => v === null || v === undefined ? "-" : v.toFixed(d);
      console.log("run " + run + ", " + mode + ": first frame " + f(r.first_frame_ms, 0) +
                  " ms after navigation (with lines and labels " + f(r.complete_frame_ms, 0) +
                  " ms; DOMContentLoaded " + f(r.dom_content_loaded_ms, 0) + " ms, load " +
                  f(r.load_event_ms, 0) + " ms); playback " + f(r.fps, 1) + " frames/s (" + r.frames +
                  " frames in " + f(r.play_ms, 0) + " ms, median gap " + f(r.frame_gap_ms.median, 1) +
                  " ms, worst " + f(r.frame_gap_ms.max, 1) + " ms); " + r.draw_calls + " draw calls, " +
                  r.triangles + " triangles, " + r.programs + " shader programs, antialias " + r.antialias +
                  (r.console_errors.length ? "; console errors: " + JSON.stringify(r.console_errors) : ""));
    ' "$json" "$i" "$mode"
  done
  i=$((i + 1))
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
