# The two commands of the README: `make demo` and `make test`. Both install what is missing.
BUILD ?= build
JOBS ?= 2
EXAMPLE ?= examples/data/letter_E.wkt
SIZE ?= 0.25

.PHONY: all deps build demo test benchmark clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@mkdir -p out
	$(BUILD)/bin/submap $(EXAMPLE) --size $(SIZE) --output out/demo.vtk --svg out/demo.svg --report out/demo.json
	$(BUILD)/bin/submap $(EXAMPLE) --size $(SIZE) --output out/demo.off --quiet
	@python3 scripts/summarize_report.py out/demo.json
	@echo "wrote out/demo.off, out/demo.vtk (ParaView), out/demo.svg (picture), out/demo.json (report)"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

benchmark: build
	$(BUILD)/bin/submap_benchmarks --benchmark_min_time=0.2

clean:
	rm -rf $(BUILD) out
