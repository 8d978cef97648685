# Two commands on a fresh machine: `make demo` and `make test`. Both install what is missing (Debian packages),
# configure and build; demo then applies the seed's example chain to the shipped sample image, test runs the suite.
BUILD ?= build
PRESET_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo
JOBS ?= $(shell nproc)
DEMO_OUT ?= $(BUILD)/demo/sample-seed-example.png

.PHONY: all setup configure build demo test gallery accuracy clean format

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

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

# Renders every effect on the shipped photo and HDR image into docs/gallery/ (contact sheets + one image each).
gallery: build
	bash cmake/gallery.sh $(BUILD)

# The work-precision report: every effect x TextureFormat x input against the float64 references, with GPU
# times (docs/accuracy.md's generated block, docs/accuracy.csv, docs/accuracy.png).
accuracy: build
	$(BUILD)/pp/ppfx accuracy --csv docs/accuracy.csv --markdown docs/accuracy.md --plot docs/accuracy.png

format:
	clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD)
