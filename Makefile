# The two commands (README): `make run` and `make test`. Both install the Debian packages
# they need (scripts/install-deps), configure and build in build/ (Release).
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: run test deps configure build build-cli bench sanitize fuzz format clean

deps:
	@bash scripts/install-deps

# Ninja schedules every compile of the tree at once (the Makefile generator waits for each
# target's dependencies); a build folder made before keeps the generator it was made with.
GENERATOR ?= $(if $(wildcard $(BUILD)/CMakeCache.txt),,-G Ninja)

configure: deps
	cmake -S . -B $(BUILD) $(GENERATOR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

# Everything the tests need (the library, the CLI, the tests).
build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The command line alone: what the main job needs.
build-cli: configure
	cmake --build $(BUILD) -j $(JOBS) --target photogonio_cli

run: build-cli
	mkdir -p out
	$(BUILD)/bin/photogonio demo --out out/demo --force

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 1200

bench: deps
	cmake -S . -B $(BUILD) $(GENERATOR) -DCMAKE_BUILD_TYPE=Release -DPHOTOGONIO_BUILD_BENCH=ON $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)
	bash scripts/run-benchmarks $(BUILD)

# The whole suite under ASan and UBSan in build-asan/. The bad-input catalogue runs in one process
# (its fixture built once); under ctest each case would build it again through the sanitized CLI.
sanitize:
	$(MAKE) build BUILD=build-asan CMAKE_FLAGS="-DPHOTOGONIO_SANITIZE=ON -DPHOTOGONIO_PCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo"
	cd build-asan && ctest --output-on-failure -j $(JOBS) --timeout 1800 -E '^Cases/BadInputCatalogue[.]'
	build-asan/tests/test_e2e --gtest_filter='Cases/BadInputCatalogue.*'

# libFuzzer on every parser: clang in build-fuzz/, each target run FUZZ_SECONDS from its corpus
# in fuzz/corpus/<target>/ (new inputs go to build-fuzz/corpus/, crashes to build-fuzz/crashes/).
FUZZ_SECONDS ?= 20
FUZZ_BUILD ?= build-fuzz
FUZZ_TARGETS = manifest setup sigmas sample_table model_json tiff merl reference_csv
fuzz: deps
	cmake -S . -B $(FUZZ_BUILD) $(if $(wildcard $(FUZZ_BUILD)/CMakeCache.txt),,-G Ninja) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
	  -DPHOTOGONIO_FUZZ=ON -DPHOTOGONIO_PCH=OFF -DPHOTOGONIO_BUILD_TESTS=OFF $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD) -j $(JOBS) $(addprefix --target fuzz_,$(FUZZ_TARGETS))
	mkdir -p $(FUZZ_BUILD)/crashes
	set -e; for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$t; \
	  ASAN_OPTIONS=allocator_may_return_null=1:detect_leaks=1 \
	  $(FUZZ_BUILD)/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 -timeout=10 \
	    -artifact_prefix=$(FUZZ_BUILD)/crashes/$$t- $(FUZZ_BUILD)/corpus/$$t fuzz/corpus/$$t; \
	done

format:
	clang-format -i $$(git ls-files '*.h' '*.cpp')

clean:
	rm -rf $(BUILD)
