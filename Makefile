# The two commands of the README: `make demo` and `make test`. Both install what is missing.
BUILD ?= build
JOBS ?= 2
EXAMPLES ?= $(wildcard examples/data/*.wkt)
SIZE ?= 0.25

.PHONY: all deps build demo test benchmark clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# Each bundled example: OUT.off (mesh), OUT.vtk (ParaView), OUT.svg (picture), OUT.json (report).
demo: build
	@mkdir -p out
	@for f in $(EXAMPLES); do \
	  n=out/$$(basename $$f .wkt); \
	  $(BUILD)/bin/submap $$f --size $(SIZE) --output $$n.off --svg $$n.svg --report $$n.json --quiet && \
	  $(BUILD)/bin/submap $$f --size $(SIZE) --output $$n.vtk --quiet && \
	  echo "== $$f -> $$n.{off,vtk,svg,json}" && python3 scripts/summarize_report.py $$n.json || exit 1; \
	done

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

benchmark: build
	$(BUILD)/bin/submap_benchmarks --benchmark_min_time=0.2

clean:
	rm -rf $(BUILD) out
