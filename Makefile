# Two commands on a fresh machine: `make demo` and `make test`. Both install what is missing (Debian packages),
# configure and build; demo then applies the seed's example chain to the shipped sample image, test runs the suite.
BUILD ?= build
PRESET_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo
JOBS ?= $(shell nproc)
DEMO_OUT ?= $(BUILD)/demo/sample-seed-example.png

.PHONY: all setup configure build demo test test-asan gallery accuracy bench bench-quick fuzz fuzz-ci clean format

all: build

setup:
	@bash cmake/setup-deps.sh

$(BUILD)/build.ninja: | setup
	cmake -S . -B $(BUILD) -G Ninja $(PRESET_FLAGS)

configure: $(BUILD)/build.ninja

build: setup configure
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@mkdir -p $(dir $(DEMO_OUT))
	$(BUILD)/pp/ppfx apply effects/SeedExample.pp -i tests/data/sample.png -o $(DEMO_OUT) --time 0.5 -q
	@echo "$(abspath $(DEMO_OUT))"

# The quick benchmark (label "bench") runs alone after the rest, and prints its table (-V).
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600 -LE bench
	cd $(BUILD) && ctest -L bench -V --timeout 600

# The whole suite (but the benchmark) under AddressSanitizer and UndefinedBehaviorSanitizer: clang, the
# asan-ubsan preset of CMakePresets.json, in build-asan/ (docs/robustness.md, "Sanitizers"). A sanitizer report
# makes the process exit 86, which no ppfx exit code means, so a test that checks exit codes sees it too.
test-asan: setup
	cmake --preset asan-ubsan
	cmake --build build-asan -j $(JOBS)
	ctest --preset asan-ubsan -j $(JOBS) --timeout 1800 -LE bench

# The libFuzzer targets (tests/fuzz/README.md; clang, ASan, UBSan, in build-fuzz/): every seed of
# tests/fuzz/corpus replayed once, then each target run for FUZZ_SECONDS; fails on any crash or sanitizer
# report. fuzz-ci is the gate for CI: the same with 20 s per target unless FUZZ_SECONDS says otherwise
# (FUZZ_SECONDS=0: the replay only).
fuzz: setup
	JOBS=$(JOBS) bash tests/fuzz/run.sh $(or $(FUZZ_SECONDS),60)

fuzz-ci: setup
	JOBS=$(JOBS) bash tests/fuzz/run.sh $(or $(FUZZ_SECONDS),20)

# Renders every effect on the shipped photo and HDR image into docs/gallery/ (contact sheets + one image each).
gallery: build
	bash cmake/gallery.sh $(BUILD)

# The work-precision report: every effect x TextureFormat x input against the float64 references, with GPU
# times (docs/accuracy.md's generated block, docs/accuracy.csv, docs/accuracy.png).
accuracy: build
	$(BUILD)/pp/ppfx accuracy --csv docs/accuracy.csv --markdown docs/accuracy.md --plot docs/accuracy.png

# ppfx against vips, ImageMagick, oiiotool, ffmpeg and pfstools on the same inputs, as ratios (docs/performance.md):
# installs the missing peers from Debian, builds ppfx, about 20 minutes on 2 cores. The report is printed and kept
# in $(BUILD)/bench/report.md (every measurement in report.json). bench-quick: small images, the installed peers
# only, under a minute; CTest runs the same (label "bench"). Neither fails on a timing.
bench: setup configure
	bash bench/peers.sh
	cmake --build $(BUILD) -j $(JOBS) --target ppfx
	python3 bench/bench.py --ppfx $(BUILD)/pp/ppfx --work $(BUILD)/bench \
	  --markdown $(BUILD)/bench/report.md --json $(BUILD)/bench/report.json

bench-quick: setup configure
	cmake --build $(BUILD) -j $(JOBS) --target ppfx
	python3 bench/bench.py --quick --ppfx $(BUILD)/pp/ppfx --work $(BUILD)/bench-quick

format:
	clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD)
