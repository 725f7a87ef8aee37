#!/usr/bin/env bash
# `make bench`: the micro-benchmarks (bench/bench_*.cpp), then end-to-end runs of the TNT
# slab, the SEP charge and the 3D box on 1 and 2 threads (and the box's peer, LAMMPS's SPH
# package, on 1 and 2 ranks), then the table, the speed-ups and the scaling plot
# (bench/report.py). docs/performance.md explains what is measured and how.
#
#   bench/run_bench.sh [UNDEX] [UNDEX_BENCH] [RESULTS_DIR]
#     defaults: build/bin/undex build/bin/undex_bench bench/results
#   BENCH_QUICK=1   skip the full SEP case (dx = 0.5 mm) and the 1e6-particle micro sizes
#   BENCH_MICRO=0   skip the micro-benchmarks (reuse RESULTS_DIR/micro.csv if there)
#   BENCH_E2E=0     skip the end-to-end runs (reuse the runs in runs/bench/ if there)
#   BENCH_PEER=0    skip LAMMPS's SPH package on the 3D box (bench/peer/lammps_sph.sh)
#   BENCH_REPETITIONS=K   repeat each micro-benchmark K times, keep the fastest (default 1)
#   OMP_* variables pass through to every run (bench.md records them)
#
# Run outputs go to runs/bench/<name>_t<threads>/ (summary.json, time.txt, the case's
# usual outputs; LAMMPS's in runs/bench/lammps_np<N>/); the results to RESULTS_DIR: micro.csv
# (Google Benchmark's CSV), e2e.tsv (the runs' list), peer.tsv and peer_pairs.tsv (LAMMPS's
# figures), bench.csv, bench.md, scaling.png.
set -euo pipefail
cd "$(dirname "$0")/.."

undex=${1:-build/bin/undex}
micro=${2:-build/bin/undex_bench}
results=${3:-bench/results}
runs=runs/bench
py=/usr/bin/python3  # matplotlib comes from Debian's python3-matplotlib
quick=${BENCH_QUICK:-0}

for f in "$undex" "$micro"; do
  [[ -x $f ]] || { echo "run_bench: $f is not built (make bench builds it)" >&2; exit 1; }
done
[[ -x /usr/bin/time ]] || { echo "run_bench: /usr/bin/time is missing (Debian package 'time')" >&2; exit 1; }
mkdir -p "$results" "$runs"

load1() { cut -d' ' -f1 /proc/loadavg; }
load_start=$(cut -d' ' -f1-3 /proc/loadavg)
echo "run_bench: $(nproc) cores, load average $load_start at the start$([[ $quick == 1 ]] && echo ', quick')"

if [[ ${BENCH_MICRO:-1} != 0 ]]; then
  args=(--benchmark_repetitions="${BENCH_REPETITIONS:-1}")
  [[ $quick == 1 ]] && args+=(--benchmark_filter='-/N:1000000/')
  echo "== micro-benchmarks -> $results/micro.csv"
  "$micro" "${args[@]}" --benchmark_out="$results/micro.csv" --benchmark_out_format=csv \
    --benchmark_counters_tabular=true
fi

# One end-to-end run: name, threads, repeats, case file, --set overrides... Each repeat
# goes to its own folder; the report keeps the fastest (the least disturbed on a shared machine).
e2e() {
  local name=$1 threads=$2 repeats=$3 case=$4
  shift 4
  local sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  for ((r = 1; r <= repeats; ++r)); do
    local dir=$runs/${name}_t${threads}_r$r load
    rm -rf "$dir" && mkdir -p "$dir"
    load=$(load1)
    printf '  %-11s %d thread(s), run %d/%d, load %-5s ... ' "$name" "$threads" "$r" "$repeats" "$load"
    if ! /usr/bin/time -v -o "$dir/time.txt" "$undex" run "$case" "${sets[@]}" -o "$dir" --threads "$threads" \
         --quiet >"$dir/stdout.txt" 2>&1; then
      echo "failed (see $dir/stdout.txt)"
      return 1
    fi
    echo "$(grep -o '"wall_seconds": [0-9.e+-]*' "$dir/summary.json" | cut -d' ' -f2) s"
    printf '%s\t%s\t%s\t%s\n' "$name" "$threads" "$dir" "$load" >>"$results/e2e.tsv"
  done
}

if [[ ${BENCH_E2E:-1} != 0 ]]; then
  echo "== end-to-end runs -> $runs/"
  printf 'name\tthreads\tdir\tload1\n' >"$results/e2e.tsv"
  # 1 and 2 threads back to back, so that both see the same machine. The TNT slab (N = 1000,
  # about a second) is repeated; its loops are below the parallel threshold (2048 particles,
  # src/core/parallel.hpp), so it runs serially on either count.
  # The rows without _ind use global steps (the explosive cases' own is individual).
  for t in 1 2; do e2e tnt_slab "$t" 3 cases/tnt_slab.toml particles.dx=1e-4 solver.time_stepping=global; done
  # The SEP case in its own formulation (conservative MLS) and in the paper's MLS form.
  for t in 1 2; do e2e sep_coarse "$t" 1 cases/sep_cylinder.toml particles.dx=1e-3 solver.time_stepping=global; done
  e2e sep_coarse_mls 2 1 cases/sep_cylinder.toml particles.dx=1e-3 solver.formulation=mls solver.time_stepping=global
  # Individual (block) time steps against the global step, on the same cases.
  for t in 1 2; do e2e sep_coarse_ind "$t" 1 cases/sep_cylinder.toml particles.dx=1e-3 solver.time_stepping=individual; done
  # The 3D box (cases/bench_box_3d.toml): 79 507 particles, ~56 neighbours, 200 global steps,
  # in both pair forms; docs/performance.md sets its pairs/s beside LAMMPS's SPH package.
  for t in 1 2; do e2e box3d "$t" 1 cases/bench_box_3d.toml; done
  for t in 1 2; do e2e box3d_mls "$t" 1 cases/bench_box_3d.toml solver.formulation=mls_conservative; done
  # Its peer, right after: LAMMPS's SPH package on the same lattice, 1 and 2 MPI ranks
  # (bench/peer/lammps_sph.sh builds it from Debian's source the first time, into build-peer/).
  # A peer that cannot be had is said in peer.tsv and bench.md; the bench carries on.
  if [[ ${BENCH_PEER:-1} != 0 ]]; then
    bench/peer/lammps_sph.sh "$results" ||
      echo "run_bench: no LAMMPS figures (bench/peer/lammps_sph.sh said why above); carrying on"
  else
    printf 'status\tnote\nskipped\tBENCH_PEER=0\n' >"$results/peer.tsv"
  fi
  for m in global individual; do
    e2e "tnt_charge$([[ $m == individual ]] && echo _ind)" 2 1 cases/tnt_charge_in_water.toml solver.time_stepping=$m
  done
  if [[ $quick != 1 ]]; then
    for t in 1 2; do e2e sep_full "$t" 1 cases/sep_cylinder.toml solver.time_stepping=global; done  # its own dx = 0.5 mm
    e2e sep_full_mls 2 1 cases/sep_cylinder.toml solver.formulation=mls solver.time_stepping=global
    for t in 1 2; do e2e sep_full_ind "$t" 1 cases/sep_cylinder.toml solver.time_stepping=individual; done
  fi
fi

echo "== report"
quick_flag=()
[[ $quick == 1 ]] && quick_flag=(--quick)
"$py" bench/report.py --results "$results" --load-start "$load_start" --load-end "$(cut -d' ' -f1-3 /proc/loadavg)" \
  "${quick_flag[@]}"
