# Thin wrapper over the CMake presets. `make demo`, `make test`; PRESET=debug|asan for the others.
PRESET ?= release
BUILD  := build/$(PRESET)
JOBS   ?= $(shell nproc)
DEMO_OUT ?= out/demo

FUZZ_SECONDS ?= 600

.PHONY: all configure build build-cli demo test package docs fuzz soak bundle gpu-bench clean

all: build

# Extra CMake cache settings; `make test` (CI) adds -DSHADOWFIT_WERROR=ON: warnings are errors there.
CMAKE_FLAGS ?=

configure:
	cmake --preset $(PRESET) $(CMAKE_FLAGS) >/dev/null

build: configure
	cmake --build --preset $(PRESET) -j $(JOBS)

# What the demo runs, and nothing else (the test suite is `make test`'s).
build-cli: configure
	cmake --build --preset $(PRESET) -j $(JOBS) --target shadowfit_cli

# The main job: ten frames along the default scene's camera path (wide view to close-up and back),
# sun light, the thesis' fit to the visible shadowed pixels inside four 1024^2 layers (the memory
# of one 2048^2 map) with 5x5 PCF, the fitted layers drawn as an inset.
demo: build-cli
	$(BUILD)/shadowfit render --scene default --light sun --size 1280x720 \
	  --technique fit-shadowed@4x1024/pcf5 --frames 10 --fps 0.5 --inset --out $(DEMO_OUT)

# The docs' links, the suite (every shader it compiles is kept for glslangValidator), the API
# reference (whose documentation errors fail), then the core as an engine gets it: installed with that reference,
# the example built out of tree with find_package and checked against the testbed.
test: CMAKE_FLAGS += -DSHADOWFIT_WERROR=ON
test: build
	python3 scripts/check_docs_links.py
	rm -rf $(BUILD)/glsl
	SHADOWFIT_DUMP_SHADERS=$(CURDIR)/$(BUILD)/glsl ctest --preset $(PRESET) -j $(JOBS)
	bash scripts/check_glsl.sh $(BUILD)/glsl
	$(MAKE) --no-print-directory docs
	bash scripts/check_engine_example.sh $(BUILD)

# The Debian package of the core (libshadowfit-dev: headers, static library, GLSL, CMake and
# pkg-config files) in $(BUILD)/package; install it with dpkg -i.
package: build docs
	cd $(BUILD) && cpack -G DEB -B $(CURDIR)/$(BUILD)/package

# The API reference of the public headers (Doxygen) in $(BUILD)/docs/html; warnings are errors. Also
# built by `build` wherever Doxygen is installed, and installed with the library.
docs: configure
	cmake --build --preset $(PRESET) --target shadowfit_docs

# The loaders' libFuzzer targets (clang, ASan + UBSan), FUZZ_SECONDS each: glTF on the seed corpus
# fuzz/corpus (new inputs collect in build/fuzz/work, findings in build/fuzz/crash-* etc.), scene
# JSON on fuzz/scene_corpus, OBJ cages on fuzz/obj_corpus (findings build/fuzz/scene-*, obj-*).
fuzz:
	cmake --preset fuzz >/dev/null
	cmake --build --preset fuzz -j $(JOBS)
	mkdir -p build/fuzz/work
	build/fuzz/fuzz_gltf_loader -max_total_time=$(FUZZ_SECONDS) -dict=fuzz/gltf.dict -rss_limit_mb=2048 \
	  -timeout=10 -print_final_stats=1 -artifact_prefix=build/fuzz/ build/fuzz/work fuzz/corpus
	mkdir -p build/fuzz/scene-work
	build/fuzz/fuzz_scene_file -max_total_time=$(FUZZ_SECONDS) -dict=fuzz/scene.dict -rss_limit_mb=2048 \
	  -timeout=10 -print_final_stats=1 -artifact_prefix=build/fuzz/scene- build/fuzz/scene-work fuzz/scene_corpus
	mkdir -p build/fuzz/obj-work
	build/fuzz/fuzz_obj_loader -max_total_time=$(FUZZ_SECONDS) -dict=fuzz/obj.dict -rss_limit_mb=2048 \
	  -timeout=10 -print_final_stats=1 -artifact_prefix=build/fuzz/obj- build/fuzz/obj-work fuzz/obj_corpus

# Long runs that must hold their memory flat (scripts/soak.sh; SOAK_FRAMES=10000 by default).
soak: build
	bash scripts/soak.sh $(BUILD)

# A self-contained Release binary + libraries for machines without packages (see bench/gpu.sh).
bundle: build
	bash bench/make_bundle.sh $(BUILD) bundle

gpu-bench: bundle
	bash bench/gpu.sh

clean:
	rm -rf build
