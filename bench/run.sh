#!/usr/bin/env bash
# Builds (if needed) and runs lawgen's benchmarks, then the peers that are installed, and writes
# a Markdown table of the numbers and ratios measured in this run to stdout. The benchmarks' own
# output goes to stderr.
#
#   bench/run.sh [BUILD_DIR]      (default: build, as the default preset makes it)
#
# Environment: BENCH_MIN_TIME (CPU seconds per repetition, default 0.5), BENCH_REPETITIONS
# (default 5; the table shows the median, the repetitions of a binary's benchmarks interleaved at
# random so that a burst of other load does not fall on one side of a ratio only).
# Peers: scipy's RK45 (python3-scipy) on the same scenario, after its final state is checked
# against lawsim's; skipped with a message when absent. Octave's ode45, which issue 12 also
# compares with, has no peer script yet.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
min_time=${BENCH_MIN_TIME:-0.5}
repetitions=${BENCH_REPETITIONS:-5}
binaries=(bench_law_O2 bench_law_O3_native bench_loop)

missing=0
for b in "${binaries[@]}"; do [[ -x $build/bench/$b ]] || missing=1; done
[[ -x $build/runtime/lawsim ]] || missing=1
if ((missing)); then
  echo "run.sh: building the benchmarks and lawsim in $build" >&2
  if [[ ! -f $build/CMakeCache.txt ]]; then
    (cd "$root" && cmake --preset default >&2)
  fi
  cmake --build "$build" --target "${binaries[@]}" lawsim >&2
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for b in "${binaries[@]}"; do
  echo "run.sh: $b" >&2
  "$build/bench/$b" --benchmark_min_time="$min_time" --benchmark_repetitions="$repetitions" \
    --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
    --benchmark_out="$work/$b.json" --benchmark_out_format=json \
    | tee "$work/$b.txt" >&2
done

# The scenario through lawsim, as a user runs it: its final state for the peers' check.
"$build/runtime/lawsim" --law pvtol.flat_bs --ic 1,0.5,0,0.3,0,0.5 --set g=9.81 --set eps=0.5 \
  --set c1=1 --set c2=1 --set c3=1 --set c4=1 --set d1=1 --set d2=1 --set d3=1 --set d4=1 \
  --t-end 20 --method dopri5 --rtol 1e-8 --atol 1e-10 --json > "$work/lawsim.json"

# The first python3 with scipy: the one on PATH may be another installation than Debian's.
scipy_python=""
for p in python3 /usr/bin/python3; do
  if command -v "$p" >/dev/null && "$p" -c 'import scipy' 2>/dev/null; then
    scipy_python=$p
    break
  fi
done
peer_note=""
if [[ -n $scipy_python ]]; then
  echo "run.sh: scipy RK45 on the scenario ($scipy_python)" >&2
  if ! "$scipy_python" "$root/bench/scipy_scenario.py" "$work/lawsim.json" > "$work/scipy.txt"; then
    echo "run.sh: scipy's run does not agree with lawsim's; not timed" >&2
    : > "$work/scipy.txt"
  fi
else
  peer_note="scipy: not installed (python3-scipy), skipped"
  echo "run.sh: $peer_note" >&2
fi
if command -v octave >/dev/null; then
  echo "run.sh: Octave is installed, but there is no Octave peer in bench/ yet: not timed" >&2
else
  echo "run.sh: Octave: not installed, skipped" >&2
fi

python3 - "$work" "$peer_note" <<'PY'
import json, os, re, sys

work, peer_note = sys.argv[1], sys.argv[2]

def load(binary):
    with open(os.path.join(work, binary + ".json"), encoding="utf-8") as f:
        data = json.load(f)
    medians = {}
    for b in data["benchmarks"]:
        name = b.get("run_name", b["name"])
        if b.get("aggregate_name", "median") == "median":
            medians[name] = b
        elif b.get("aggregate_name") == "cv":
            spread.append((b["cpu_time"], name))
    return data, medians

def seconds(b, key="cpu_time"):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
    return b[key] * scale

rows = []
spread = []  # (coefficient of variation of the CPU time over the repetitions, benchmark)
for binary, label in (("bench_law_O2", "-O2"), ("bench_law_O3_native", "-O3 -march=native")):
    _, m = load(binary)
    for scalar in ("double", "float"):
        gen = seconds(m[f"law/generated/{scalar}"]) * 1e9
        gen_prep = seconds(m[f"law/generated_prepared/{scalar}"]) * 1e9
        hand = seconds(m[f"law/hand/{scalar}"]) * 1e9
        prep = seconds(m[f"law/hand_prepared/{scalar}"]) * 1e9
        rows.append((f"one law call, {label}, {scalar}", f"eval {gen:.1f} ns; eval_prepared {gen_prep:.1f} ns",
                     f"hand-written {hand:.1f} ns; with gains prepared {prep:.1f} ns",
                     f"{gen / hand:.2f}x / {gen_prep / prep:.2f}x the time"))

data, m = load("bench_loop")
rk4_l, rk4_h = m["rk4/lawgen"], m["rk4/hand"]
rows.append(("fixed-step RK4 h = 1e-3, 20 s", f"{rk4_l['steps_per_s'] / 1e6:.2f} M steps/s",
             f"hand-written loop {rk4_h['steps_per_s'] / 1e6:.2f} M steps/s",
             f"{seconds(rk4_l) / seconds(rk4_h):.2f}x the time"))
d5 = m["dopri5/lawgen"]
d5_us = seconds(d5) * 1e6
scipy_cell, ratio_cell = peer_note or "scipy: disagreed with lawsim, not timed", "-"
try:
    with open(os.path.join(work, "scipy.txt"), encoding="utf-8") as f:
        fields = dict(kv.split("=") for kv in f.read().split())
    ms = float(fields["scipy_rk45_ms"])
    scipy_cell = f"scipy RK45 {ms:.1f} ms ({fields['steps']} steps, {fields['nfev']} evaluations, final states {fields['gap']} apart)"
    ratio_cell = f"{ms * 1e3 / d5_us:.0f}x faster than scipy"
except (OSError, KeyError, ValueError):
    pass
rows.append(("one scenario, dopri5 rtol 1e-8, 20 s, in process",
             f"{d5_us:.0f} us ({int(d5['steps'])} steps, {int(d5['rhs_evals'])} evaluations)", scipy_cell, ratio_cell))
g_l, g_h = m["grid/lawgen"], m["grid/hand"]
rows.append(("region grid, sampled 1 kHz, 20 s", f"{g_l['traj_per_cpu_s']:.1f} trajectories per CPU-second",
             f"hand-written hold + one RK4 step per period {g_h['traj_per_cpu_s']:.1f}",
             f"{seconds(g_l) / seconds(g_h):.2f}x the time"))

ctx = data["context"]
print(f"Measured {ctx['date']} on {ctx['host_name']}: {ctx['num_cpus']} CPUs at {ctx['mhz_per_cpu']} MHz, "
      f"load average {', '.join(f'{x:.2f}' for x in ctx.get('load_avg', []))}; medians of the repetitions, CPU time "
      f"(scipy: the median of 5 runs, CPU time).")
if spread:
    cv, name = max(spread)
    print(f"The CPU time of a benchmark varied by up to {cv * 100:.0f} % (coefficient of variation) between "
          f"repetitions ({name}).")
print()
print("| work | lawgen | reference | lawgen vs reference |")
print("|---|---|---|---|")
for r in rows:
    print("| " + " | ".join(r) + " |")
PY
