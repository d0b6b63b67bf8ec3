# Thin entry points. Every target first installs the Debian packages it needs (skipped when
# all are present; with sudo when not root), then builds in build/ (Release).
BUILD    ?= build
JOBS     ?= 2
SEED     ?= 1
OUT      ?= out
APT_PACKAGES := cmake g++ make pkg-config \
  qt6-base-dev qt6-charts-dev qt6-svg-dev libqt6opengl6-dev libgl-dev \
  libeigen3-dev libbox2d-dev libopencv-dev libosmesa6-dev nlohmann-json3-dev libnanoflann-dev \
  libgtest-dev libgmock-dev libbenchmark-dev libsimdjson-dev libhdf5-dev python3-h5py python3-numpy xvfb xauth xdotool clang libclang-rt-14-dev parallel python3 time

.PHONY: sweep docs-reproduction deps build test sanitize fuzz fuzz-build fuzz-smoke hostile soak run run-headless reproduce screenshots bench clean

# Packages only some targets need (target-specific: `bench` sets them for its prerequisites).
MORE_PACKAGES :=

deps:
	@missing=""; for p in $(APT_PACKAGES) $(MORE_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  if [ "$$(id -u)" -eq 0 ]; then SUDO=""; else SUDO="sudo"; fi; \
	  $$SUDO apt-get update && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y --no-install-recommends $$missing; \
	fi

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j$(JOBS)

FUZZ_SECONDS ?= 300
SOAK_RUNS    ?= 500

# Every test: the Release build's ctest (unit, integration, gui), then the AddressSanitizer +
# UBSan build of the core, sim and CLI tests, then each fuzz target briefly.
test: build
	cd $(BUILD) && ctest -j$(JOBS) --output-on-failure
	$(MAKE) --no-print-directory sanitize
	$(MAKE) --no-print-directory fuzz-smoke

# The sanitizer run leaves out what only repeats the Release run at sanitizer speed: the
# reproduction and sweep tests (whole protocols) and the linear-time guards (timeouts on
# inputs whose parsing the other loader tests already run under the sanitizers).
sanitize: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Release -DSCAFFOLD_SANITIZE=ON -DSCAFFOLD_BUILD_UI=OFF -DSCAFFOLD_BUILD_BENCH=OFF
	cmake --build build-asan -j$(JOBS)
	cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  ctest -j$(JOBS) --output-on-failure -E 'Reproduce|reproduce_quick_clean|Cloning|Sweep\.|SweepMethods|LinearTime'

fuzz-build: deps
	cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None
	cmake --build build-fuzz -j$(JOBS)

# Each fuzz target for FUZZ_SECONDS (default 300), starting from the seed corpus in tests/fuzz.
fuzz: fuzz-build
	@for t in session track csv study; do \
	  mkdir -p build-fuzz/corpus-$$t && cp -n tests/fuzz/corpus/$$t/* build-fuzz/corpus-$$t/; \
	  echo "fuzzing $$t for $(FUZZ_SECONDS) s"; \
	  build-fuzz/$${t}_fuzz -max_total_time=$(FUZZ_SECONDS) -max_len=20000 -rss_limit_mb=2048 -timeout=2 \
	    -dict=tests/fuzz/$$t.dict -artifact_prefix=build-fuzz/crash-$$t- build-fuzz/corpus-$$t || exit 1; \
	done

fuzz-smoke:
	$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=10

# The hostile corpus (docs/reliability.md): special files, pathological shapes, a full tmpfs
# (as root), kill -9 during every kind of save; about 20 minutes. Not part of `make test`.
HOSTILE_ROUNDS ?= 10
hostile: build
	python3 tests/hostile/hostile.py --binary $(BUILD)/app/scaffold --work $(BUILD)/hostile \
	  --rounds $(HOSTILE_ROUNDS) --json $(BUILD)/hostile.json

# Soak: SOAK_RUNS full-track practice runs with the scripted teacher (docs/reliability.md).
soak: build
	$(BUILD)/app/scaffold soak --runs $(SOAK_RUNS) --out $(OUT)/soak.csv

# The teaching workstation on the default track (needs a display; `make run-headless` runs
# the quick reproduction instead).
run: build
	@echo "Where to start: File > Open example (a taught robot to correct), or pick a course and Demonstrate (Ctrl+D). F1 lists the keys."
	$(BUILD)/app/scaffold

run-headless: build
	$(BUILD)/app/scaffold reproduce --quick --seed $(SEED) --out $(OUT)/quick

reproduce: build
	$(BUILD)/app/scaffold reproduce --seed $(SEED) --jobs $(JOBS) --out $(OUT)/reproduce

# The protocol over seeds 1-10 (docs/sweeps.md).
SEEDS ?= 1-10
sweep: build
	$(BUILD)/app/scaffold sweep --seeds $(SEEDS) --jobs $(JOBS) --out $(OUT)/sweep

# docs/reproduction/: the sweep's summary and its seed-1 reproduction (docs/reproduction.md).
docs-reproduction: sweep
	cp $(OUT)/sweep/sweep.json $(OUT)/sweep/sweep.md $(OUT)/sweep/sweep_spread.png $(OUT)/sweep/sweep_spread.svg docs/reproduction/
	cp $(OUT)/sweep/seed-1/report.md $(OUT)/sweep/seed-1/results.json $(OUT)/sweep/seed-1/learning_curve.csv \
	  $(OUT)/sweep/seed-1/fig*.png $(OUT)/sweep/seed-1/fig*.svg docs/reproduction/

# The images in docs/, headless (no display: offscreen Qt, OSMesa): the reproduction report's
# figures (PNG and SVG, docs/figures.md) from a fresh full reproduction, and the user guide's
# screenshots of its session.
SHOTS := docs/user-guide
screenshots: build
	$(BUILD)/app/scaffold reproduce --seed $(SEED) --jobs $(JOBS) --out $(OUT)/reproduce
	cp $(OUT)/reproduce/report.md $(OUT)/reproduce/results.json $(OUT)/reproduce/learning_curve.csv \
	  $(OUT)/reproduce/fig*.png $(OUT)/reproduce/fig*.svg docs/reproduction/
	mkdir -p $(SHOTS)
	@set -e; S=$(OUT)/reproduce/session.json; E=$(BUILD)/resources/sessions/example.json; \
	B="env -u DISPLAY -u WAYLAND_DISPLAY $(BUILD)/app/scaffold"; \
	$$B screenshot $$E --out $(SHOTS)/main.png --size 1600x1000; \
	$$B screenshot $$E --out $(SHOTS)/main-900x600.png --size 900x600; \
	$$B screenshot $$E --out $(SHOTS)/support-map.png --support-map 1.5; \
	$$B screenshot $$S --out $(SHOTS)/evaluate.png --view evaluate --runs 20; \
	$$B screenshot $$S --out $(SHOTS)/learning-curve.png --view learning; \
	$$B screenshot $$S --out $(SHOTS)/selection.png --view selection; \
	$$B screenshot $$S --out $(SHOTS)/camera.png --view camera; \
	$$B render $$S --out $(SHOTS)/render-selection.png --colour selection; \
	cp $(SHOTS)/main.png docs/workstation.png

# BM_PolicyStep, BM_Evaluate50 and BM_Evaluate use the session of a full reproduction (made
# first if missing). The JSON goes to $(BUILD)/bench.json, the cost curves (one SVG per
# BM_<name>/<n> family, tools/plot_bench.py) to $(BUILD)/bench/. BENCH_FILTER selects (a regex).
BENCH_FILTER ?= .
bench: MORE_PACKAGES := python3-matplotlib
bench: build
	@[ -f $(OUT)/reproduce/session.json ] || $(BUILD)/app/scaffold reproduce --seed $(SEED) --jobs $(JOBS) --out $(OUT)/reproduce
	SCAFFOLD_BENCH_SESSION=$(OUT)/reproduce/session.json $(BUILD)/tests/bench/scaffold_bench \
	  --benchmark_filter='$(BENCH_FILTER)' --benchmark_out=$(BUILD)/bench.json --benchmark_out_format=json
	/usr/bin/python3 tools/plot_bench.py $(BUILD)/bench.json $(BUILD)/bench

clean:
	rm -rf $(BUILD)
