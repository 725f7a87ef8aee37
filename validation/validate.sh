#!/usr/bin/env bash
# make validate: the full-resolution validation runs, their plots and their numbers.
# Usage: validation/validate.sh path/to/undex
set -euo pipefail
undex=${1:-build/bin/undex}
py=/usr/bin/python3
out=runs/validation
mkdir -p "$out"
cd "$(dirname "$0")/.."

echo "== Sod shock tube (validation/sod)"
results=validation/sod/results.md
{
  echo "# Sod shock tube: results of the last \`make validate\`"
  echo
  echo "L1 = mean |ρ − ρ_exact| over the particles at t = 0.2 (exact: Toro 2009, §4)."
  echo
  echo "| run | particles | L1(ρ) | energy balance error | steps | wall s | pairs/s |"
  echo "|---|---|---|---|---|---|---|"
} > "$results.tmp"
for f in mls conservative; do
  for n in 400 800; do
    dir=$out/sod_${f}_$n
    "$undex" run cases/sod.toml -o "$dir" --quiet --threads 2 \
      --set particles.dx=$($py -c "print(1/$n)") --set solver.formulation=$f >/dev/null
    l1=$($py validation/sod/plot_sod.py "$dir" -o "$dir/sod.png" | awk -F'= ' '/L1/{print $NF}')
    $py - "$dir" "$l1" "1D $f dx=1/$n" >> "$results.tmp" <<'PY'
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
print(f"| {sys.argv[3]} | {s['particles']} | {float(sys.argv[2]):.4e} | "
      f"{s['conservation']['energy_balance_error']:.2e} | {s['steps']} | "
      f"{s['wall_seconds']:.2f} | {s['pairs_per_second']:.3e} |")
PY
  done
done
dir=$out/sod_strip
"$undex" run cases/sod_strip.toml -o "$dir" --quiet --threads 2 >/dev/null
l1=$($py validation/sod/plot_sod.py "$dir" "$out/sod_mls_400" -o validation/sod/sod_strip_vs_1d.png | awk -F'= ' '/L1/{print $NF; exit}')
$py - "$dir" "$l1" "2D strip mls dx=1/400" >> "$results.tmp" <<'PY'
import json, sys
s = json.load(open(sys.argv[1] + "/summary.json"))
print(f"| {sys.argv[3]} | {s['particles']} | {float(sys.argv[2]):.4e} | "
      f"{s['conservation']['energy_balance_error']:.2e} | {s['steps']} | "
      f"{s['wall_seconds']:.2f} | {s['pairs_per_second']:.3e} |")
PY
cp "$out/sod_mls_800/sod.png" validation/sod/sod_mls_800.png
cp "$out/sod_conservative_800/sod.png" validation/sod/sod_conservative_800.png
{
  echo
  echo "Plots: \`sod_mls_800.png\`, \`sod_conservative_800.png\`, \`sod_strip_vs_1d.png\`."
  echo "The pass/fail checks with their bounds are the tests in \`tests/validation/test_sod.cpp\`."
} >> "$results.tmp"
mv "$results.tmp" "$results"
cat "$results"
