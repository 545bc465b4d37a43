# The README's two commands. Each installs what is missing, builds, then runs.
#   make report   render the canonical suite, compare with references, write the report
#   make test     run every test with ctest
JOBS ?= $(shell nproc)
BUILD := build

.PHONY: deps build report test test-sanitizers build-sanitizers clean format

deps:
	@bash tools/install-deps.sh

# A build folder that another CMake generator configured is configured anew (the presets use
# Ninja): CMake refuses to switch generators in place.
define fresh_if_other_generator
	@if [ -f $(1)/CMakeCache.txt ] && ! grep -qx 'CMAKE_GENERATOR:INTERNAL=Ninja' $(1)/CMakeCache.txt; then \
		rm -rf $(1)/CMakeCache.txt $(1)/CMakeFiles; fi
endef

build: deps
	$(call fresh_if_other_generator,$(BUILD))
	@cmake --preset default >/dev/null
	@cmake --build --preset default -j $(JOBS)

report: build
	$(BUILD)/bin/crosscheck report --out out/report

test: build
	ctest --preset default -j $(JOBS)

format:
	@git ls-files '*.cpp' '*.h' | xargs clang-format -i

clean:
	rm -rf $(BUILD) out

# Unit tests under AddressSanitizer + UndefinedBehaviorSanitizer, and short fuzz runs (the loader,
# OBJ and .glb meshes, environment maps, MERL tables; tests/fuzz.cmake),
# from one clang build of what those tests run (the GoogleTest executables here are the ones
# tests/CMakeLists.txt registers with crosscheck_gtests).
SANITIZER_TARGETS := crosscheck engine_tests harness_tests image_io_tests stability_tests \
	scene_loader_fuzzer obj_mesh_fuzzer glb_mesh_fuzzer environment_map_fuzzer merl_table_fuzzer

build-sanitizers: deps
	$(call fresh_if_other_generator,build-asan)
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j $(JOBS) --target $(SANITIZER_TARGETS)

test-sanitizers: build-sanitizers
	ctest --preset asan -j $(JOBS)
