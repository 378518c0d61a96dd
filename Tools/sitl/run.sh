#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `make run`: flies the headline SITL scenario headless and prints the outcome.
# Usage: Tools/sitl/run.sh BUILD_DIR
set -u
build=${1:?usage: run.sh BUILD_DIR}
src=$(cd "$(dirname "$0")/../.." && pwd)
out="$build/rootfs/run"
mkdir -p "$out"
json="$out/headline.json"
echo "Flying test/sitl/scenarios/headline.rfa (lockstep, as fast as the CPU allows) ..."
"$build/bin/rfa" scenario "$src/test/sitl/scenarios/headline.rfa" --json "$json" --log-dir "$out" > "$out/headline.log" 2>&1
status=$?
/usr/bin/python3 - "$json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
w = r.get('windows', {})
f = r['failures'][0] if r['failures'] else None
print(f"result: {r['result']}   crashed: {r['crashed']}")
d = r.get('detection')
if f:
    print(f"failure: {f['unit']} {f['type']} on rotor {f['rotor']} at {f['time_s']:.2f} s")
if d:
    fdd = r.get('fdd_time_s')
    fdd_text = f"{fdd * 1000:.0f} ms after the failure" if fdd is not None else "not the injected failure"
    print(f"detected: rotor {d['rotor']} {d['type']} by the {d['detector'].replace('_', ' ')}, "
          f"{fdd_text} (paper: 184 ms while tracking)")
elif f:
    print("detected: nothing")
print(f"spin after the failure: max {r['max_spin_rad_s']:.1f} rad/s (paper: 11.0)")
print(f"min altitude after the failure: {r['min_altitude_m']:.2f} m")
for name in ('before_failure', 'after_failure'):
    if name in w:
        print(f"tracking RMSE {name.replace('_', ' ')}: {w[name]['rmse_m']:.3f} m (max {w[name]['max_error_m']:.3f} m)")
print(f"simulated {r['sim_time_s']:.1f} s in {r['wall_time_s']:.1f} s ({r['realtime_factor']:.1f}x real time)")
PY
echo "summary: $json"
echo "console output: $out/headline.log"
log=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1])).get("log") or "")' "$json")
if [ -n "$log" ]; then
	echo "flight log (ULog): $log"
	if /usr/bin/python3 "$src/Tools/plot/flight_report.py" "$log" -o "$out/report" > /dev/null; then
		echo "flight report: $out/report/index.html"
	else
		echo "flight report: failed (see above)"
		status=1
	fi
fi
exit $status
