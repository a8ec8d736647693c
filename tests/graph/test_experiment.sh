#!/usr/bin/env bash
# pogo experiment heights at reduced size on the emulated graph it launches itself: one height flown, then the same
# command with a second height resumes (the first is not flown again); each flight has its own readable MCAP and its
# result; summary.md, the table and Fig. 10 are written; an e-stop during a third run ends it cleanly, with what was
# measured kept and the graph stopped.
# Usage: test_experiment.sh BIN_DIR DEPLOY_DIR
set -euo pipefail
bin="$1"
deploy="$2"
source "$(dirname "$0")/graph_lib.sh"

domain=$((30 + ($$ + 113) % 150))
export POGO_RUNS_DIR="$work/runs"
out="$work/experiment"
py() { python3 -c "$1"; }
experiment() { "$bin/pogo" experiment heights --launch "$deploy/emulator.yaml" --domain "$domain" --repeats 1 --duration 3 --out "$out" "$@"; }

# 1. One height.
experiment --heights 0.3 >"$work/run1.out" 2>"$work/run1.log" || fail "the first run failed: $(tail -5 "$work/run1.log")"
grep -q "\[1/1\] h0.30_r1: saving" "$work/run1.log" || fail "no progress line: $(cat "$work/run1.log")"

# 2. Resumed with a second height: 0.3 m is kept, 0.5 m flown.
experiment --heights 0.3,0.5 >"$work/run2.out" 2>"$work/run2.log" || fail "the resumed run failed: $(tail -5 "$work/run2.log")"
grep -q "2 flights planned, 1 already recorded" "$work/run2.log" || fail "the resumed run did not see the recorded flight: $(head -3 "$work/run2.log")"
grep -q "\[1/2\] h0.30_r1: flying" "$work/run2.log" && fail "the resumed run flew the recorded flight again"
grep -q "\[2/2\] h0.50_r1: saving" "$work/run2.log" || fail "the resumed run did not fly 0.5 m: $(cat "$work/run2.log")"
for f in h0.30_r1 h0.50_r1; do
  "$bin/pogo" info "$out/flights/$f.mcap" >"$work/$f.info" || fail "the recording of $f is not readable: $(cat "$work/$f.info")"
  grep -q "pogo/emulator/truth" "$work/$f.info" || fail "the recording of $f has no truth"
done
for f in summary.md saving_per_height.csv motor_power.png motor_power.csv; do [ -s "$out/$f" ] || fail "no $f"; done
grep -q "| 0.30 | 1 |" "$out/summary.md" && grep -q "| 0.50 | 1 |" "$out/summary.md" || fail "summary.md lacks a height: $(cat "$out/summary.md")"
grep -q "Against the paper (section VI-B)" "$out/summary.md" || fail "summary.md does not compare with the paper"
py "import json
for f in ['h0.30_r1', 'h0.50_r1']:
    d = json.load(open('$out/flights/%s.json' % f))
    assert d['energy_source'] == 'truth' and d['bounces'] >= 2 and abs(d['window_s'] - 3) < 0.1, d
    assert 0.0 < d['saving_j'] < 0.7 and len(d['hover_power_w']) >= 25 and len(d['bounce_power_w']) >= 25, d
    assert 3.5 < d['battery_min_loaded_v'] < d['battery_start_v'] <= 4.2, d
    print('%s: saving %.1f %%, %d bounces, %d hard stops' % (f, 100 * d['saving_j'], d['bounces'], d['hard_stops']))" \
  || fail "a flight's result is out of bounds"
grep -q "height 0.50 m: saving" "$work/run2.out" || fail "no per-height line: $(cat "$work/run2.out")"

# 3. An e-stop in the middle of a flight ends the experiment cleanly: exit 1, the reason, the flights so far kept.
experiment --heights 0.3,0.5,0.4 >"$work/run3.out" 2>"$work/run3.log" &
run3=$!
wait_for "the third run's flight" 60 grep -q "h0.40_r1: flying" "$work/run3.log"
sleep 2
"$bin/pogo" goal --mode estop --domain "$domain" --wait 15 >/dev/null || fail "the e-stop was not taken"
set +e
wait $run3
code=$?
set -e
[ "$code" -eq 1 ] || fail "the e-stopped experiment exited $code: $(tail -5 "$work/run3.log")"
grep -q "experiment: stopped: emergency stop by pogo goal" "$work/run3.log" || fail "the stop's reason is missing: $(tail -5 "$work/run3.log")"
grep -q "h0.40_r1: not flown" "$out/summary.md" || fail "summary.md does not say what was not measured"
[ -e "$out/flights/h0.40_r1.json" ] && fail "the e-stopped flight left a result"
grep -q "graph 'emulator' done" "$out/launch.log" || fail "the graph was not stopped: $(tail -3 "$out/launch.log")"
echo "experiment: resumed, recorded per flight, e-stop ended it cleanly"
