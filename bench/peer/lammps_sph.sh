#!/usr/bin/env bash
# The peer of undex's 3D speed box (cases/bench_box_3d.toml, issue #16): LAMMPS's SPH package
# on the same 43³ lattice, built from Debian's own source package and timed on 1 and 2 MPI
# ranks. `make bench` runs it from bench/run_bench.sh right after the box3d rows; it can run
# alone. docs/performance.md ("The 3D box against LAMMPS's SPH package") reads the figures.
#
#   bench/peer/lammps_sph.sh [RESULTS_DIR]      fetch and build if needed, then run
#   bench/peer/lammps_sph.sh build              fetch and build only
#     RESULTS_DIR defaults to bench/results; it gets peer.tsv (one row per rank count, or
#     one row with status "unavailable" and the reason; exit status 3 then) and
#     peer_pairs.tsv; the runs go to runs/bench/lammps_np<N>/.
#   PEER_DIR=build-peer   the cache (git ignores build-*/): src/ (Debian's source), build/ (lmp)
#   PEER_RANKS="1 2"      the rank counts, back to back
#   PEER_CHECK=1          one more, untimed run that counts LAMMPS's own pairs (see below)
#
# Debian's `lammps` binary lacks the SPH package (its debian/rules still says PKG_USER-SPH,
# a name this LAMMPS no longer reads), so the source package (`apt-get source lammps`, the
# suite of this machine; when apt has no deb-src entry, one is copied from the machine's own
# deb entry for that suite into /etc/apt/sources.list.d/undex-peer-src.sources) is built
# with cmake (nice -n 19, 2 jobs): the core and PKG_SPH only, MPI on (OpenMPI, as
# Debian builds it), no OpenMP, no FFT/JPEG/PNG/gzip, the release flags -O2 -DNDEBUG
# (Debian's optimisation level; undex builds -O3 -march=native). Nothing of LAMMPS is in the
# repository: the source and the build stay in PEER_DIR; a build that is there is reused.
# Root installs what is missing (cmake, g++, dpkg-dev, libopenmpi-dev, openmpi-bin, time).
#
# The input is ours, bench/peer/box_43.lmp, the shape of the package's example
# examples/PACKAGES/sph/shock_tube made periodic at 43³ (see its header).
#
# Pairs. undex's pairs/s (summary.json `pairs_per_second` = `neighbour_pairs` / `wall_seconds`)
# counts directed pairs: for every real particle i, every j != i within the kernel's support
# (mirror particles included), in each right-hand-side pass, one pass a step. The same count
# for LAMMPS: directed pairs i, j != i with |x_i - x_j| < h (the support radius of LAMMPS's
# kernels; periodic images included), per step, not the pairs within the skin. On the unit
# cubic lattice at h = 2.3 the offsets with |d|² < 5.29 are |d|² = 1, 2, 3, 4, 5: 6 + 12 + 8 +
# 6 + 24 = 56 (the next shell, |d|² = 6, is at 2.449). In the periodic box every particle is
# interior, so a step has 43³ × 56 = 4 452 392 directed pairs; 200 steps 8.904784e8. That is
# divided by LAMMPS's own loop time ("Loop time of T on P procs for 200 steps"), which leaves
# out its set-up; undex's wall includes its set-up. The particles move during the run (the
# shock compresses them, the rarefaction spreads them): PEER_CHECK=1 counts the true pairs
# within h at step 0 and step 200 with compute coord/atom in a separate run, so the lattice
# figure can be checked against them (peer_pairs.tsv: step, pairs).
# undex's box has the same 56: its lattice sits at (k + ½) dx, so the mirror images across a
# wall continue the lattice, and at h_factor 1.17 the support 2h = 2.34 dx holds the same
# five shells (2.236 < 2.34 < 2.449): walls and periodic images give every particle the
# same neighbours at the start.
set -euo pipefail
cd "$(dirname "$0")/../.."

peer=${PEER_DIR:-build-peer}
ranks=${PEER_RANKS:-1 2}
input=bench/peer/box_43.lmp
runs=runs/bench
lmp=$peer/build/lmp
readonly N_PARTICLES=79507 PAIRS_PER_PARTICLE=56 STEPS=200  # 43³, the lattice's count, the run

log() { echo "lammps_sph: $*" >&2; }

# Debian packages the build and the runs need; missing ones are installed as root.
need_packages() {
  local missing=() p
  for p in cmake g++ make dpkg-dev libopenmpi-dev openmpi-bin time; do
    dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [[ ${#missing[@]} == 0 ]] && return 0
  [[ $(id -u) == 0 ]] || { log "missing Debian packages: ${missing[*]} (run as root)"; return 1; }
  log "installing ${missing[*]}"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
}

# A deb-src entry for this machine's suite, unless apt already has one.
need_deb_src() {
  if grep -rqsE '^(deb-src|Types:.*deb-src)' /etc/apt/sources.list /etc/apt/sources.list.d/; then return 0; fi
  [[ $(id -u) == 0 ]] || { log "no deb-src entry in /etc/apt and not root to add one"; return 1; }
  local suite
  suite=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
  [[ -n $suite ]] || { log "cannot tell the Debian suite from /etc/os-release"; return 1; }
  # The mirror this machine already uses for the suite's binary packages: its deb822 stanza
  # (Types: deb, Suites naming the suite) or its one-line `deb URI suite …` entry.
  local entry
  entry=$(awk -v suite="$suite" '
    function flush() { if (!done && deb && has && uris != "") { print "Types: deb-src"; print "URIs: " uris
                         print "Suites: " suite; print "Components: main"; if (key != "") print "Signed-By: " key
                         done = 1; exit }
                       deb = has = 0; uris = key = "" }
    /^[ \t]*$/ { flush(); next }
    /^Types:/ { for (k = 2; k <= NF; ++k) if ($k == "deb") deb = 1 }
    /^URIs:/ { uris = $2 }
    /^Suites:/ { for (k = 2; k <= NF; ++k) if ($k == suite) has = 1 }
    /^Signed-By:/ { key = $2 }
    END { flush() }' /etc/apt/sources.list.d/*.sources 2>/dev/null)
  if [[ -z $entry ]]; then
    entry=$(awk -v suite="$suite" '$1 == "deb" && $0 ~ (" " suite " ") {sub(/^deb/, "deb-src"); print; exit}' \
      /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null)
    [[ -n $entry ]] || { log "no deb entry for $suite in /etc/apt to copy as deb-src"; return 1; }
    log "adding a deb-src entry for $suite (/etc/apt/sources.list.d/undex-peer-src.list)"
    echo "$entry" >/etc/apt/sources.list.d/undex-peer-src.list
  else
    log "adding a deb-src entry for $suite (/etc/apt/sources.list.d/undex-peer-src.sources)"
    echo "$entry" >/etc/apt/sources.list.d/undex-peer-src.sources
  fi
  apt-get update -qq || { log "apt-get update failed"; return 1; }
}

# The unpacked source's top folder, or nothing.
src_dir() {
  local f
  for f in "$peer"/src/lammps-*/cmake/CMakeLists.txt; do
    [[ -f $f ]] && { dirname "$(dirname "$f")"; return 0; }
  done
}

# Debian's source package, unpacked into $peer/src/lammps-*/ (once).
fetch() {
  [[ -n $(src_dir) ]] && return 0
  need_deb_src || return 1
  mkdir -p "$peer/src"
  log "apt-get source lammps -> $peer/src/"
  (cd "$peer/src" && apt-get source -qq lammps >/dev/null) || { log "apt-get source lammps failed"; return 1; }
  [[ -n $(src_dir) ]] || { log "no cmake/CMakeLists.txt in $peer/src/lammps-*/"; return 1; }
}

build() {
  [[ -x $lmp ]] && return 0
  # Called from `build || …`, where set -e does not act: every step checks its own status.
  need_packages || return 1
  fetch || return 1
  local src start
  src=$(src_dir)
  start=$(date +%s)
  log "building LAMMPS (core + SPH) from $src into $peer/build/ (nice -n 19, -j2)"
  nice -n 19 cmake -S "$src/cmake" -B "$peer/build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" -DBUILD_MPI=on -DBUILD_OMP=off -DPKG_SPH=on \
    -DBUILD_SHARED_LIBS=off -DBUILD_TOOLS=off -DBUILD_DOC=off -DLAMMPS_EXCEPTIONS=off \
    -DWITH_JPEG=off -DWITH_PNG=off -DWITH_GZIP=off -DWITH_FFMPEG=off \
    >"$peer/cmake.log" 2>&1 || { log "cmake failed (see $peer/cmake.log)"; return 1; }
  nice -n 19 cmake --build "$peer/build" -j 2 --target lmp >"$peer/build.log" 2>&1 ||
    { log "build failed (see $peer/build.log)"; return 1; }
  echo "$(($(date +%s) - start))" >"$peer/build_seconds.txt"
  log "built $lmp in $(cat "$peer/build_seconds.txt") s"
}

# Directed pairs within h per particle on the unit cubic lattice: the offsets d != 0 with
# |d| < h (h read from the input's pair_coeff, so the count follows it).
pairs_per_particle() {
  local h
  h=$(awk '$1 == "pair_coeff" && $4 == "sph/rhosum" {print $5}' "$input")
  awk -v h="$h" 'BEGIN { r = int(h) + 1; n = 0
    for (i = -r; i <= r; ++i) for (j = -r; j <= r; ++j) for (k = -r; k <= r; ++k)
      if ((i || j || k) && i*i + j*j + k*k < h*h) ++n
    print n }'
}

header='ranks	particles	steps	loop_s	process_wall_s	pairs_per_step	pairs_per_s	peak_rss_mb	bytes_per_particle	load1	neighbour_builds	dangerous_builds	status	dir	note'

# peer.tsv with one row that says why there are no figures.
unavailable() {
  mkdir -p "$results"
  printf '%s\n%s\n' "$header" "-	-	-	-	-	-	-	-	-	-	-	-	unavailable	-	$1" >"$results/peer.tsv"
  log "no LAMMPS figures: $1"
  exit 3
}

# One run of the box on `np` ranks; appends its row to peer.tsv. Each rank runs under its
# own /usr/bin/time -v (time_rank.<k>), so peak RSS is LAMMPS's, not mpirun's; the outer
# time.txt gives the process wall time, MPI start-up included.
run_box() {
  local np=$1 check=${2:-0} dir load
  dir=$runs/lammps_np$np$([[ $check == 1 ]] && echo _check)
  rm -rf "$dir" && mkdir -p "$dir"
  load=$(cut -d' ' -f1 /proc/loadavg)
  printf '  %-11s %d rank(s), load %-5s ... ' "lammps$([[ $check == 1 ]] && echo _check)" "$np" "$load" >&2
  if ! OMP_NUM_THREADS=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
       /usr/bin/time -v -o "$dir/time.txt" \
       mpirun -np "$np" --bind-to core -x OMP_NUM_THREADS \
       sh -c 'exec /usr/bin/time -v -o "$0.${OMPI_COMM_WORLD_RANK:-0}" "$@"' "$dir/time_rank" \
       "$lmp" -in "$input" -var check "$check" -var steps "$STEPS" -log "$dir/log.lammps" -screen none \
       >"$dir/stdout.txt" 2>&1; then
    echo "failed (see $dir/stdout.txt)" >&2
    return 1
  fi
  # "Loop time of T on P procs for S steps with N atoms"
  local loop n
  loop=$(awk '/^Loop time of/ {print $4; exit}' "$dir/log.lammps")
  n=$(awk '/^Loop time of/ {print $(NF - 1); exit}' "$dir/log.lammps")
  [[ -n $loop ]] || { echo "no loop time in $dir/log.lammps" >&2; return 1; }
  echo "$loop s" >&2
  [[ $check == 1 ]] && return 0
  local rss_kb=0 f wall
  for f in "$dir"/time_rank.*; do
    rss_kb=$((rss_kb + $(awk -F': ' '/Maximum resident set size/ {print $2}' "$f")))
  done
  wall=$(awk '/Elapsed \(wall clock\)/ {n = split($NF, t, ":"); s = 0; for (k = 1; k <= n; ++k) s = 60 * s + t[k]; print s}' "$dir/time.txt")
  awk -v np="$np" -v n="$n" -v steps="$STEPS" -v loop="$loop" -v wall="$wall" -v ppp="$ppp" \
      -v rss_kb="$rss_kb" -v load="$load" -v dir="$dir" \
      -v builds="$(awk '/^Neighbor list builds/ {print $NF}' "$dir/log.lammps")" \
      -v dangerous="$(awk '/^Dangerous builds/ {print $NF}' "$dir/log.lammps")" \
      'BEGIN { pps = n * ppp
        printf "%d\t%d\t%d\t%s\t%s\t%d\t%.6g\t%.1f\t%.0f\t%s\t%s\t%s\tcompleted\t%s\t-\n", np, n, steps, loop, wall,
               pps, pps * steps / loop, rss_kb * 1024 / 1e6, rss_kb * 1024 / n, load, builds, dangerous, dir }' \
      >>"$results/peer.tsv"
}

case ${1:-} in
  fetch) fetch; exit ;;
  build) build; exit ;;
esac

results=${1:-bench/results}
build || unavailable "LAMMPS with the SPH package could not be fetched or built; lammps_sph.sh's messages and $peer/*.log say why"
ppp=$(pairs_per_particle)
[[ $ppp == "$PAIRS_PER_PARTICLE" ]] || log "note: $ppp pairs per particle at the input's h (the header says $PAIRS_PER_PARTICLE)"
log "$N_PARTICLES particles x $ppp directed pairs within h = $((N_PARTICLES * ppp)) pairs a step (periodic: every particle interior)"
mkdir -p "$results" "$runs"
echo "$header" >"$results/peer.tsv"
for np in $ranks; do
  run_box "$np" || printf '%s\t-\t-\t-\t-\t-\t-\t-\t-\t-\t-\t-\tfailed\t%s\tsee stdout.txt there\n' \
    "$np" "$runs/lammps_np$np" >>"$results/peer.tsv"
done
# The true pairs within h at the first and the last step, against the lattice's count.
if [[ ${PEER_CHECK:-1} != 0 ]]; then
  np=${ranks##* }
  if run_box "$np" 1; then
    awk '/^Step/ {for (k = 1; k <= NF; ++k) if ($k == "c_pairs") c = k; on = 1; next}
         /^Loop time/ {on = 0} on && c && $1 ~ /^[0-9]+$/ {printf "%s\t%s\n", $1, $c}' \
      "$runs/lammps_np${np}_check/log.lammps" | { echo "step	pairs_within_h"; cat; } >"$results/peer_pairs.tsv"
  fi
fi
column -t -s $'\t' "$results/peer.tsv" >&2
