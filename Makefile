# Thin entry points. Every target first installs the Debian packages it needs (skipped when
# all are present; with sudo when not root), then builds in build/ (Release).
BUILD    ?= build
JOBS     ?= 2
SEED     ?= 1
OUT      ?= out
APT_PACKAGES := cmake g++ make pkg-config \
  qt6-base-dev qt6-charts-dev qt6-svg-dev libqt6opengl6-dev libgl-dev \
  libeigen3-dev libbox2d-dev libopencv-dev libosmesa6-dev nlohmann-json3-dev libnanoflann-dev \
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth xdotool

.PHONY: deps build test run run-headless reproduce bench clean

deps:
	@missing=""; for p in $(APT_PACKAGES); do \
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

test: build
	cd $(BUILD) && ctest -j$(JOBS) --output-on-failure

# The teaching workstation on the default track (needs a display; `make run-headless` runs
# the quick reproduction instead).
run: build
	$(BUILD)/app/scaffold

run-headless: build
	$(BUILD)/app/scaffold reproduce --quick --seed $(SEED) --out $(OUT)/quick

reproduce: build
	$(BUILD)/app/scaffold reproduce --seed $(SEED) --jobs $(JOBS) --out $(OUT)/reproduce

bench: build
	$(BUILD)/tests/bench/scaffold_bench --benchmark_out=$(BUILD)/bench.json --benchmark_out_format=json

clean:
	rm -rf $(BUILD)
