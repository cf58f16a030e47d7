#!/usr/bin/env bash
# Latency of RealtimeLoop under load (docs/performance.md, "Latency under load"): 250 and 500 Hz,
# with and without a CPU stressor (stress-ng, one worker per core), with and without SCHED_FIFO,
# timer slack lowered to 1 ns in every run. One JSON line per run into OUT (default
# out/bench/rt_load.jsonl). Needs root (or CAP_SYS_NICE) for SCHED_FIFO; a refusal is recorded.
#
#   benchmarks/rt_load.sh [BINARY] [SECONDS] [OUT]
set -euo pipefail
BIN=${1:-build/bench/benchmarks/antisway_rt_load}
SECONDS_PER_RUN=${2:-60}
OUT=${3:-out/bench/rt_load.jsonl}
mkdir -p "$(dirname "$OUT")"
: > "$OUT"
command -v stress-ng >/dev/null || { echo "rt_load.sh: stress-ng missing (apt-get install stress-ng)" >&2; exit 1; }
for stress in none cpu; do
  for fifo in 0 80; do
    for rate in 250 500; do
      pid=""
      if [ "$stress" = cpu ]; then
        stress-ng --cpu "$(nproc)" --timeout "$((SECONDS_PER_RUN + 5))s" --quiet & pid=$!
        sleep 1
      fi
      label="${rate}Hz stress=${stress} fifo=${fifo}"
      "$BIN" --rate "$rate" --seconds "$SECONDS_PER_RUN" --fifo "$fifo" --slack-ns 1 --label "$label" \
        --load "$(cut -d' ' -f1 /proc/loadavg)" | tee -a "$OUT"
      if [ -n "$pid" ]; then kill "$pid" 2>/dev/null || true; wait "$pid" 2>/dev/null || true; fi
    done
  done
done
