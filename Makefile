# The two commands of the README: `make demo` and `make test`. Both install what is missing.
SHELL := /bin/bash
BUILD ?= build
JOBS ?= 2
EXAMPLES ?= $(wildcard examples/data/*.wkt)
SIZE ?= 0.25
MODELS ?= $(wildcard examples/data/models/*.wkt)
MODEL_SIZE ?= 0.125

FUZZ_SECONDS ?= 60
# Without UBSan's vptr check: CGAL 5.5's Arrangement_2 casts its DCEL faces to the derived Face
# type it never constructs (Arrangement_2_iterators.h), which that check stops at.
SANITIZE_FLAGS = -O1 -fsanitize=address,undefined,float-cast-overflow -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer

.PHONY: all deps build demo test doc benchmark fuzz sanitize clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# Each bundled example: OUT.off (mesh), OUT.vtk (ParaView), OUT.msh (Gmsh), OUT.svg (picture), OUT.json (report);
# each bundled model (examples/data/models/): OUT.msh, OUT.vtk, OUT.svg and OUT.json; the motor
# lamination as WKT and as DXF, with polylines and with true arcs.
demo: build
	@mkdir -p out
	@for f in $(EXAMPLES); do \
	  n=out/$$(basename $$f .wkt); \
	  $(BUILD)/bin/submap $$f --size $(SIZE) --output $$n.off --svg $$n.svg --report $$n.json --quiet && \
	  $(BUILD)/bin/submap $$f --size $(SIZE) --output $$n.vtk --quiet && \
	  $(BUILD)/bin/submap $$f --size $(SIZE) --output $$n.msh --quiet && \
	  echo "== $$f -> $$n.{off,vtk,msh,svg,json}" && python3 scripts/summarize_report.py $$n.json || exit 1; \
	done
	@for f in $(MODELS); do \
	  n=out/$$(basename $$f .wkt); \
	  $(BUILD)/bin/submap $$f --size $(MODEL_SIZE) --output $$n.msh --report $$n.json --svg $$n.svg && \
	  $(BUILD)/bin/submap $$f --size $(MODEL_SIZE) --output $$n.vtk --quiet && \
	  $(BUILD)/bin/submap $$f --size $(MODEL_SIZE) --output $${n}_extruded.msh --extrude 0.5 --layers 4 --quiet && \
	  $(BUILD)/bin/submap $$f --size $(MODEL_SIZE) --output $${n}_extruded.vtk --extrude 0.5 --layers 4 --quiet && \
	  echo "== $$f -> $$n.{msh,vtk,json,svg} (a model: one conforming mesh), $${n}_extruded.{msh,vtk} (hexahedra)" || exit 1; \
	done
	@python3 scripts/motor_lamination.py out/motor_lamination.wkt && \
	  $(BUILD)/bin/submap out/motor_lamination.wkt --size 0.5 --output out/motor_lamination.msh --report out/motor_lamination.json && \
	  $(BUILD)/bin/submap out/motor_lamination.wkt --size 0.5 --output out/motor_lamination_extruded.vtk --extrude 20 --layers 10 --quiet && \
	  echo "== scripts/motor_lamination.py -> out/motor_lamination.{wkt,msh,json}, out/motor_lamination_extruded.vtk (hexahedra)"
	@/usr/bin/python3 scripts/motor_lamination.py out/motor_lamination.dxf && \
	  $(BUILD)/bin/submap out/motor_lamination.dxf --size 0.5 --output out/motor_lamination_dxf.msh --svg out/motor_lamination_dxf.svg \
	    --report out/motor_lamination_dxf.json && \
	  echo "== the motor as DXF (a layer per region) -> out/motor_lamination_dxf.{msh,svg,json}"
	@/usr/bin/python3 scripts/motor_lamination.py out/motor_lamination_arcs.dxf --arcs && \
	  $(BUILD)/bin/submap out/motor_lamination_arcs.dxf --size 0.5 --output out/motor_lamination_arcs.msh --svg out/motor_lamination_arcs.svg \
	    --report out/motor_lamination_arcs.json && \
	  echo "== the motor with true arcs, as DXF -> out/motor_lamination_arcs.{msh,svg,json}"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The package documentation in CGAL's form (doc/Submap_2/: the manual, the concepts, the
# reference from the headers, the examples) as HTML in $(BUILD)/doc/html; a Doxygen warning fails.
doc:
	@bash scripts/install-deps.sh doc
	@mkdir -p $(BUILD)/doc
	cd doc/Submap_2 && SUBMAP_DOC_OUTPUT=$(abspath $(BUILD))/doc doxygen Doxyfile
	@echo "== $(BUILD)/doc/html/index.html"

# The libFuzzer harnesses of test/fuzz (clang, ASan, UBSan), FUZZ_SECONDS each, seeded from the
# corpus and the regressions; a finding is written to build-fuzz/findings/ and stops the run.
fuzz:
	@bash scripts/install-deps.sh fuzz
	CXX=clang++-14 cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DSUBMAP_2_BUILD_FUZZERS=ON \
	  -DSUBMAP_2_BUILD_TESTS=OFF -DSUBMAP_2_BUILD_BENCHMARKS=OFF -DSUBMAP_2_BUILD_EXAMPLES=OFF >/dev/null
	cmake --build build-fuzz -j $(JOBS) --target fuzz_read_wkt fuzz_read_dxf fuzz_submap
	@mkdir -p build-fuzz/findings
	@for h in fuzz_read_wkt fuzz_read_dxf fuzz_submap; do \
	  seeds="test/corpus/*.wkt"; dict=test/fuzz/wkt.dict; \
	  if [ $$h = fuzz_read_dxf ]; then seeds="test/fuzz/dxf/*.dxf"; dict=test/fuzz/dxf.dict; fi; \
	  mkdir -p build-fuzz/corpus/$$h && cp $$seeds test/fuzz/regressions/* build-fuzz/corpus/$$h/ 2>/dev/null; \
	  echo "== $$h, $(FUZZ_SECONDS) s"; \
	  build-fuzz/bin/$$h build-fuzz/corpus/$$h -dict=$$dict -max_total_time=$(FUZZ_SECONDS) \
	    -timeout=30 -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix=build-fuzz/findings/ 2>&1 \
	    | grep -E "^(stat::number_of_executed_units|stat::peak_rss_mb|==.*ERROR|SUMMARY|artifact_prefix|Test unit written)"; \
	  test $${PIPESTATUS[0]} -eq 0 || exit 1; \
	done

# The whole test suite built with ASan and UBSan (float-cast-overflow too), in build-sanitize/.
sanitize: deps
	cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="$(SANITIZE_FLAGS)" \
	  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DSUBMAP_2_BUILD_BENCHMARKS=OFF >/dev/null
	cmake --build build-sanitize -j $(JOBS)
	cd build-sanitize && SUBMAP_CORPUS_TIMEOUT=600 ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS)

benchmark: build
	$(BUILD)/bin/submap_benchmarks --benchmark_min_time=0.2

clean:
	rm -rf $(BUILD) build-fuzz build-sanitize out
