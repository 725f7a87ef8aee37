# The two commands of the README: `make run` and `make test`.
# Both install missing Debian packages first (when run as root), then configure and build.

PRESET   ?= release
BUILD    := build
JOBS     ?= $(shell nproc)
UNDEX    := $(BUILD)/bin/undex
PYTHON   := /usr/bin/python3
CASE     ?= cases/sep_cylinder.toml
CASE_NAME = $(basename $(notdir $(CASE)))
# The main job runs the SEP case's coarse variant (dx = 1 mm); SET adds --set overrides.
SET      ?= $(if $(filter sep_cylinder,$(CASE_NAME)),--set particles.dx=1e-3,)

# Debian packages the build, the tests and the plots need.
DEB_PACKAGES := cmake g++ make pkg-config libtomlplusplus-dev libcli11-dev libfmt-dev \
                nlohmann-json3-dev libhdf5-dev libssl-dev libvtk9-dev libgtest-dev libbenchmark-dev python3-matplotlib python3-numpy python3-vtk9 time

# `make fuzz`: clang 14 and libFuzzer's runtime besides; FUZZ_SECONDS per target, FUZZ_SEED the
# order of the inputs (0: libFuzzer's random one; docs/testing.md).
FUZZ_DEB_PACKAGES := clang-14 libclang-rt-14-dev libomp-14-dev
FUZZ_SECONDS ?= 60
FUZZ_SEED ?= 0
FUZZ_TARGETS := fuzz_case_reader fuzz_checkpoint_edits fuzz_checkpoint_bytes fuzz_checkpoint_seeds

.PHONY: all deps configure build run test validate bench fuzz clean

all: build

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "make: installing $$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing >/dev/null || exit 1; \
	  else \
	    echo "make: missing Debian packages: $$missing (run as root, or: sudo apt-get install $$missing)"; exit 1; \
	  fi; \
	fi

configure: deps
	@cmake --preset $(PRESET) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The main job: the coarse SEP charge in water (CASE=cases/<other>.toml runs another case).
run: build
	@mkdir -p runs
	$(UNDEX) run $(CASE) $(SET) -o runs/$(CASE_NAME)
	@case "$(CASE_NAME)" in \
	  sep_cylinder) $(PYTHON) validation/sep_cylinder/plot_sep.py runs/$(CASE_NAME) -o runs/$(CASE_NAME) ;; \
	  sod|sod_strip) $(PYTHON) validation/sod/plot_sod.py runs/$(CASE_NAME) -o runs/$(CASE_NAME)/sod.png ;; \
	  tnt_slab) $(PYTHON) validation/tnt_slab/plot_tnt.py runs/$(CASE_NAME) -o runs/$(CASE_NAME)/tnt.png ;; \
	  noh_*) $(PYTHON) validation/noh/plot_noh.py runs/$(CASE_NAME) -o runs/$(CASE_NAME)/noh.png ;; \
	esac
	@echo "make: outputs of $(CASE_NAME) are in runs/$(CASE_NAME)/ (summary.json, snapshots/, diagnostics/, undex.log, *.png)"

# CI builds with -Werror (the ci preset shares the release build directory).
test: PRESET = ci
test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The fast tests (ctest label `fast`, tests/CMakeLists.txt) built with AddressSanitizer and
# UBSan into build-sanitize/ (docs/testing.md). Any finding aborts its process, so a test that
# runs undex as a child sees SIGABRT, never an exit status undex itself gives; leaks are
# reported at each process's exit, but for libhdf5's own on damaged files (fuzz/lsan.supp).
SANITIZE_ENV := LSAN_OPTIONS=suppressions=$(CURDIR)/fuzz/lsan.supp:print_suppressions=0 \
                ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1 \
                UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1:suppressions=$(CURDIR)/fuzz/ubsan.supp
.PHONY: sanitize
sanitize: deps
	@cmake --preset sanitize >/dev/null
	@cmake --build build-sanitize -j $(JOBS) --target undex undex_tests
	@$(SANITIZE_ENV) ctest --test-dir build-sanitize --output-on-failure -j $(JOBS) -L "^fast$$"

# Every validation case at full resolution: validation/report.md (one line per check) and
# the figures; exits non-zero when a bounded check fails (the report says which).
validate: build
	@$(UNDEX) validate; status=$$?; echo "make: the validation report is validation/report.md"; exit $$status

# Micro-benchmarks, then end-to-end runs on 1 and 2 threads (docs/performance.md). The
# bench binary is outside the default build; BENCH_QUICK=1 skips the full SEP run and 1e6 sizes.
bench: configure
	@cmake --build $(BUILD) -j $(JOBS) --target undex undex_bench
	@bash bench/run_bench.sh $(UNDEX) $(BUILD)/bin/undex_bench bench/results
	@echo "make: the benchmark table is bench/results/bench.md (bench.csv and scaling.png beside it; docs/performance.md explains them)"

# Each libFuzzer target of fuzz/ for FUZZ_SECONDS (build-fuzz/, clang with ASan and UBSan);
# the corpus grows in build-fuzz/corpus/, findings land in build-fuzz/findings/.
fuzz: DEB_PACKAGES += $(FUZZ_DEB_PACKAGES)
fuzz: deps
	@cmake --preset fuzz >/dev/null
	@cmake --build build-fuzz -j $(JOBS) --target $(FUZZ_TARGETS)
	@bash fuzz/run.sh build-fuzz $(FUZZ_SECONDS) $(FUZZ_SEED)

clean:
	rm -rf $(BUILD) build-debug build-sanitize build-fuzz
