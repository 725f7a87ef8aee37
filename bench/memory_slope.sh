#!/usr/bin/env bash
# The bytes per particle that `undex info` and the set-up's memory check use
# (src/sim/memory_budget.cpp, bytesPerParticle): the peak resident set of `undex run`
# (/usr/bin/time -v) on a box [0, 1]^D of ideal gas in two states, walls on every face,
# 5 steps, no snapshots, the final checkpoint written, 2 threads, at two particle counts per
# dimension; prints, per dimension and mode, the slope between them against the lattice
# sites and mirror particles that `undex info` estimates (what the check multiplies).
#
#   bench/memory_slope.sh [UNDEX]      (default build/bin/undex; runs in runs/memory_slope/)
set -euo pipefail
cd "$(dirname "$0")/.."
undex=${1:-build/bin/undex}
dir=runs/memory_slope
mkdir -p "$dir"

box() {  # dimension dx -> case text
  local d=$1 dx=$2 type lo hi mid lo2 walls
  case $d in
    1) type=planar; lo="[0.0]"; hi="[1.0]"; mid="[0.5]"; lo2="[0.5]"; walls='xmin = "wall"
xmax = "wall"' ;;
    2) type=cartesian-2d; lo="[0.0, 0.0]"; hi="[1.0, 1.0]"; mid="[0.5, 1.0]"; lo2="[0.5, 0.0]"; walls='xmin = "wall"
xmax = "wall"
ymin = "wall"
ymax = "wall"' ;;
    3) type=cartesian-3d; lo="[0.0, 0.0, 0.0]"; hi="[1.0, 1.0, 1.0]"; mid="[0.5, 1.0, 1.0]"; lo2="[0.5, 0.0, 0.0]"; walls='xmin = "wall"
xmax = "wall"
ymin = "wall"
ymax = "wall"
zmin = "wall"
zmax = "wall"' ;;
  esac
  cat <<CASE
name = "memory_box_${d}d"
[geometry]
type = "$type"
min = $lo
max = $hi
[time]
end = 1.0
max_steps = 5
[output]
formats = []
interval = 1.0
[particles]
dx = $dx
h_factor = 1.6
[materials.gas]
eos = "ideal-gas"
gamma = 1.4
[materials.gas.viscosity]
alpha = 1.0
beta = 2.0
eta = 0.01
[[regions]]
material = "gas"
min = $lo
max = $mid
density = 1.0
pressure = 1.0
[[regions]]
material = "gas"
min = $lo2
max = $hi
density = 0.25
pressure = 0.25
[boundaries]
$walls
CASE
}

# dimension: the two dx
sizes=("1 1e-5 1e-6" "2 3e-3 1e-3" "3 1.25e-2 9e-3")
modes=("mls global" "mls individual" "mls_conservative global" "mls_conservative individual")
printf 'dimension\tformulation\tstepping\tparticles_small\trss_small_kib\tparticles_large\trss_large_kib\tbytes_per_particle\n'
for s in "${sizes[@]}"; do
  read -r d dxs dxl <<<"$s"
  for m in "${modes[@]}"; do
    read -r form step <<<"$m"
    row=()
    for dx in $dxs $dxl; do
      out=$dir/${d}d_${form}_${step}_$dx
      box "$d" "$dx" >"$dir/box_${d}d.toml"
      /usr/bin/time -v -o "$out.time" "$undex" run "$dir/box_${d}d.toml" --set solver.formulation="$form" \
        --set solver.time_stepping="$step" -o "$out" --overwrite --threads 2 --quiet >/dev/null
      rss=$(awk -F': ' '/Maximum resident/{print $2}' "$out.time")
      # Lattice sites and mirror particles as `undex info` estimates them, the count the
      # memory check multiplies by bytesPerParticle.
      n=$("$undex" info "$dir/box_${d}d.toml" | sed -n 's/.*~\([0-9.e+]*\) lattice sites and ~\([0-9.e+]*\) mirror.*/\1 \2/p' |
          awk '{printf "%d", $1 + $2}')
      row+=("$n" "$rss")
    done
    slope=$(awk -v a="${row[0]}" -v ra="${row[1]}" -v b="${row[2]}" -v rb="${row[3]}" \
            'BEGIN { printf "%d", (rb - ra) * 1024 / (b - a) + 0.5 }')
    printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$d" "$form" "$step" "${row[0]}" "${row[1]}" "${row[2]}" "${row[3]}" "$slope"
  done
done
