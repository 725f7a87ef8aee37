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

echo "== Noh implosion (validation/noh)"
{
for g in cylindrical spherical; do
  for f in mls conservative; do
    dir=$out/noh_${g}_$f
    "$undex" run cases/noh_$g.toml -o "$dir" --quiet --threads 2 --set solver.formulation=$f >/dev/null
    $py validation/noh/plot_noh.py "$dir" -o "validation/noh/noh_${g}_$f.png"
  done
done
dir=$out/noh_cylinder_rz
"$undex" run cases/noh_cylinder_rz.toml -o "$dir" --quiet --threads 2 >/dev/null
$py validation/noh/plot_noh.py "$dir" --alpha 1 -o validation/noh/noh_cylinder_rz_mls.png
dir=$out/noh_axisymmetric
"$undex" run cases/noh_axisymmetric.toml -o "$dir" --quiet --threads 2 --set particles.dx=0.02 \
  --set solver.formulation=mls >/dev/null || true
$py validation/noh/plot_noh.py "$dir" --spherical-rz -o validation/noh/noh_sphere_rz_mls.png || true
} | tee validation/noh/results.txt

echo "== Planar water shock (validation/water_shock)"
for up in 200 500 1000; do
  for f in mls conservative; do
    dir=$out/water_shock_${up}_$f
    "$undex" run cases/water_shock.toml -o "$dir" --quiet --threads 2 \
      --set boundaries.xmin.velocity=$up --set solver.formulation=$f >/dev/null
  done
done
$py validation/water_shock/plot_water_shock.py $out/water_shock_{200,500,1000}_mls $out/water_shock_{200,500,1000}_conservative \
  -o validation/water_shock/water_shock.png | tee validation/water_shock/results.txt

echo "== Piston problem, paper Figs. 1-2 (validation/piston)"
"$undex" run cases/piston_cylindrical.toml -o $out/piston_cylindrical --quiet --threads 2 >/dev/null
"$undex" run cases/piston_cartesian.toml -o $out/piston_cartesian --quiet --threads 2 >/dev/null
$py validation/piston/plot_piston.py $out/piston_cylindrical $out/piston_cartesian -o validation/piston/piston \
  | tee validation/piston/results.txt

echo "== TNT slab, paper Figs. 3-4 (validation/tnt_slab)"
{
for f in mls conservative; do
  for n in 100 200 500 1000 2000; do
    dir=$out/tnt_${f}_$n
    "$undex" run cases/tnt_slab.toml -o "$dir" --quiet --threads 2 \
      --set particles.dx=$($py -c "print(0.1/$n)") --set solver.formulation=$f >/dev/null
    echo "-- $f N = $n"
    $py validation/tnt_slab/plot_tnt.py "$dir" -o "$dir/tnt.png" | grep -E "12.0 us|16.0 us|plateau"
  done
  cp "$out/tnt_${f}_1000/tnt.png" "validation/tnt_slab/tnt_${f}_1000.png"
  $py validation/tnt_slab/plot_tnt.py $out/tnt_${f}_{100,200,500,1000,2000} --times 4e-6,8e-6,12e-6 \
    -o "validation/tnt_slab/tnt_${f}_resolution.png" >/dev/null
done
} | tee validation/tnt_slab/results.txt
echo "The pass/fail checks with their bounds: tests/validation/test_tnt_slab.cpp (coarse series N = 100-1000)."

echo "== SEP cylinder in water, paper Figs. 5-6 (validation/sep_cylinder)"
{
dir=$out/sep_cylinder_full
"$undex" run cases/sep_cylinder.toml -o "$dir" --quiet --threads 2 >/dev/null
$py validation/sep_cylinder/plot_sep.py "$dir" -o validation/sep_cylinder/full
for iface in true false; do
  dir=$out/sep_cylinder_coarse_interface_$iface
  "$undex" run cases/sep_cylinder.toml -o "$dir" --quiet --threads 2 --set particles.dx=1e-3 \
    --set interface.enabled=$iface >/dev/null
  echo "-- coarse (dx = 1 mm), interface.enabled = $iface: mixing per snapshot"
  cat "$dir/diagnostics/mixing.csv"
done
} | tee validation/sep_cylinder/results.txt
