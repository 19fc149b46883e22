# frate: the two commands a new user types are `make demo` and `make test`.
BUILD ?= build
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
DEBIAN_PACKAGES = cmake g++ make pkg-config python3 libeigen3-dev libfmt-dev libcli11-dev \
  nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev libplplot-dev \
  plplot-driver-cairo libtomlplusplus-dev libopenmpi-dev openmpi-bin libfftw3-dev \
  libliquid-dev
DEMO_OUT ?= demo-out

.PHONY: all build build-all deps test demo bench fuzz clean

all: build

# install the Debian packages that are missing (needs root or sudo)
deps:
	@missing=""; for p in $(DEBIAN_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  SUDO=""; [ "$$(id -u)" = 0 ] || SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

CCACHE := $(shell command -v ccache 2>/dev/null)

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(if $(CCACHE),-DCMAKE_CXX_COMPILER_LAUNCHER=$(CCACHE))

# build/frate alone
build: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target frate

# the command, the tests and the benchmarks
build-all: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build-all
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: deps build
	$(BUILD)/frate run examples/fradx1.nml --out $(DEMO_OUT) --quiet
	@echo
	@echo "The FRATX1 example ran. Its outputs are in $(DEMO_OUT)/:"
	@ls -1 $(DEMO_OUT) | sed 's/^/  /'
	@echo "  listing.txt is the classic printout; plots/ holds one PNG and SVG per plot group."

bench: build-all
	$(BUILD)/frate_bench

fuzz:
	cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DFRATE_BUILD_TESTS=OFF -DFRATE_BUILD_BENCH=OFF
	cmake --build build-fuzz --target fuzz_namelist -j $(JOBS)
	mkdir -p build-fuzz/corpus && cp examples/*.nml tests/decks/*.nml build-fuzz/corpus/
	./build-fuzz/fuzz_namelist -max_total_time=60 build-fuzz/corpus

clean:
	rm -rf $(BUILD) build-fuzz $(DEMO_OUT)
