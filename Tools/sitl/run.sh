#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `make run`: flies the headline SITL scenario headless, twice: against the exact plant (the
# controller's own model) and against a typical airframe (SIM_UNCERTAINTY 1, seed 1: parameter
# spreads and unmodelled effects), and prints the outcome of both side by side.
# Usage: Tools/sitl/run.sh BUILD_DIR
set -u
build=${1:?usage: run.sh BUILD_DIR}
src=$(cd "$(dirname "$0")/../.." && pwd)
out="$build/rootfs/run"
mkdir -p "$out"
status=0
echo "Flying test/sitl/scenarios/headline.rfa (lockstep, as fast as the CPU allows), exact plant and SIM_UNCERTAINTY 1 ..."
for variant in exact uncertain; do
	uncertainty=0
	[ "$variant" = uncertain ] && uncertainty=1
	mkdir -p "$out/$variant"
	"$build/bin/rfa" scenario "$src/test/sitl/scenarios/headline.rfa" --set "SIM_UNCERTAINTY=$uncertainty" \
		--json "$out/headline_$variant.json" --log-dir "$out/$variant" > "$out/headline_$variant.log" 2>&1
	scenario_status=$?
	# A bad scenario or a broken run (exit 2, no summary) is a failure of `make run` either way.
	[ "$scenario_status" -ge 2 ] || [ ! -s "$out/headline_$variant.json" ] && status=1
done
/usr/bin/python3 - "$out/headline_exact.json" "$out/headline_uncertain.json" <<'PY' || status=1
import json, sys
runs = [json.load(open(path)) for path in sys.argv[1:]]

def detection(r):
    d = r.get('detection')
    if not d:
        return 'nothing'
    fdd = r.get('fdd_time_s')
    return f"rotor {d['rotor']} {d['type']}, " + (f"{fdd * 1000:.0f} ms" if fdd is not None else 'not the injected failure')

def window(r, name, key):
    w = r.get('windows', {}).get(name)
    return f"{w[key]:.3f} m" if w else '-'

rows = [
    ('result', lambda r: f"{r['result']}{' (CRASHED)' if r['crashed'] else ''}", ''),
    ('failure', lambda r: ', '.join(f"{f['unit']} {f['type']} on rotor {f['rotor']} at {f['time_s']:.2f} s"
                                    for f in r['failures']) or 'none', ''),
    ('detected', detection, 'paper: 184 ms while tracking'),
    ('spin after the failure', lambda r: f"{r['max_spin_rad_s']:.1f} rad/s", 'paper: 11.0'),
    ('altitude lost to the failure', lambda r: f"{r['altitude_drop_m']:.3f} m", 'paper, hovering: 0.55'),
    ('tracking RMSE before the failure', lambda r: window(r, 'before_failure', 'rmse_m'), ''),
    ('tracking RMSE after the failure', lambda r: window(r, 'after_failure', 'rmse_m'), 'paper, real flight: 0.14'),
    ('max error after the failure', lambda r: window(r, 'after_failure', 'max_error_m'), ''),
    ('simulated', lambda r: f"{r['sim_time_s']:.1f} s in {r['wall_time_s']:.1f} s", ''),
]
print(f"{'':34} {'exact model':38} {'SIM_UNCERTAINTY 1 (seed 1)':38}")
for label, value, paper in rows:
    print(f"{label:34} {value(runs[0]):38} {value(runs[1]):38} {paper}")
# The headline is the exact plant's flight; the typical airframe's is reported beside it.
sys.exit(0 if runs[0]['result'] == 'success' else 1)
PY
for variant in exact uncertain; do
	json="$out/headline_$variant.json"
	echo "$variant: summary $json, console output $out/headline_$variant.log"
	log=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1])).get("log") or "")' "$json" 2>/dev/null)
	if [ -n "$log" ]; then
		echo "  flight log (ULog): $log"
		if /usr/bin/python3 "$src/Tools/plot/flight_report.py" "$log" -o "$out/report_$variant" > /dev/null; then
			echo "  flight report: $out/report_$variant/index.html"
		else
			echo "  flight report: failed (see above)"
			status=1
		fi
	fi
done
exit $status
