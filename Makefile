# The one entry point.  Everything generated goes under build/.
#
#   make            build common/ as a library and every stage to build/bin/NN_topic
#   make demo       install what is missing, build, render the gallery (build/gallery/)
#   make test       build and run every test; ends with "N passed, N failed, N skipped"
#   make refs       remake the reference images in tests/ref/
#   make charts     stage 11's error against time and samples per sampler (build/charts/, docs/)
#   make fuzz       run the NFF reader under libFuzzer (clang) for FUZZ_SECONDS
#   make clean
#
# The stages come from stages/stages.txt (number;topic;title;slide;builds_on).
# CI=1 turns warnings into errors.

BUILD   := build
# `make` alone builds everything: without this the first rule the stage loop
# below defines (build/bin/01_ray_casting) would be the default goal.
.DEFAULT_GOAL := all
CC      ?= cc
ifeq ($(origin CC),default)
CC      := cc
endif
CXX     ?= c++
PKG_CONFIG ?= pkg-config
SPD_DIR ?= ../shared/spd

PKGS      := stb liblzma
PKG_CFLAGS := $(shell $(PKG_CONFIG) --cflags $(PKGS) 2>/dev/null)
PKG_LIBS   := $(shell $(PKG_CONFIG) --libs $(PKGS) 2>/dev/null)
# tests/support/: headers only the tests include (accel_check.h), kept out of
# the lesson folders that exercises/ copies
TEST_CFLAGS := $(shell $(PKG_CONFIG) --cflags criterion 2>/dev/null) -Itests/support
TEST_LIBS   := $(shell $(PKG_CONFIG) --libs criterion 2>/dev/null)
# glTF: common/gltf.cc, the one C++ file, over Debian's shared libtinygltf
GLTF_CFLAGS := $(shell $(PKG_CONFIG) --cflags tinygltf 2>/dev/null)
GLTF_LIBS   := $(or $(shell $(PKG_CONFIG) --libs tinygltf 2>/dev/null),-ltinygltf)

OPT      ?= -O2
# stubs leave parameters and variables unused; a student's warnings are not
# errors (exercises, and the grader's builds: EXTRA_WARN='$(EX_WARN)')
EX_WARN  := -Wno-unused-parameter -Wno-unused-variable -Wno-unused-but-set-variable -Wno-unused-function
WARN     := -Wall -Wextra $(if $(CI),-Werror) $(EXTRA_WARN)
CPPFLAGS += -Icommon -Istages -D_POSIX_C_SOURCE=200809L -DRT_SCENE_DIR='"$(CURDIR)/scenes"'
CFLAGS   ?=
# -ffp-contract=off: no fused multiply-adds, so the last bit of a hit point
# (and the shadow-acne figure built on it) is the same on every platform
CFLAGS   += -std=c11 $(OPT) -g $(WARN) -ffp-contract=off -MMD -MP $(PKG_CFLAGS)
CXXFLAGS ?=
CXXFLAGS += -std=c++17 $(OPT) -g $(WARN) -ffp-contract=off -MMD -MP $(GLTF_CFLAGS)
# programs link with $(CC): libcommon's C++ part needs the C++ runtime
LDLIBS   += $(PKG_LIBS) $(GLTF_LIBS) -lstdc++ -lpthread -lm

# ---------------------------------------------------------------- stages
# Build on every core unless -j is given (make -j1 to serialise).
ifeq ($(filter -j% j%,$(MAKEFLAGS)),)
MAKEFLAGS += -j$(shell nproc 2>/dev/null || echo 2)
endif
# STAGES is the catalogue's list; `make student-release STAGES=03-05` names
# stages in play instead, kept as RELEASE_STAGES so the list stays the catalogue's
RELEASE_STAGES := $(if $(filter command line,$(origin STAGES)),$(STAGES))
override STAGES := $(shell awk -F';' '/^[0-9]/ {print $$1 "_" $$2}' stages/stages.txt)
stage_num  = $(firstword $(subst _, ,$(1)))
stage_name = $(filter $(1)_%,$(STAGES))
# the stage folders whose lessons stage $(1) links: itself and its builds_on
stage_deps = $(foreach n,$(shell awk -F';' '$$1=="$(call stage_num,$(1))" {print $$5}' stages/stages.txt),$(call stage_name,$(n))) $(1)
# where a stage's sources are: stages/NN_topic, or SRCDIR_NN_topic=DIR (an
# exercise or a submission being graded, built against the other stages' solutions)
srcdir     = $(or $(SRCDIR_$(1)),stages/$(1))
lesson_src = $(filter-out %_test.c %/main.c,$(wildcard $(call srcdir,$(1))/*.c))
lesson_obj = $(patsubst %.c,$(BUILD)/obj/%.o,$(call lesson_src,$(1)))
deps_obj   = $(foreach d,$(call stage_deps,$(1)),$(call lesson_obj,$(d)))

COMMON_SRC := $(wildcard common/*.c)
COMMON_OBJ := $(patsubst %.c,$(BUILD)/obj/%.o,$(COMMON_SRC)) $(patsubst %.cc,$(BUILD)/obj/%.o,$(wildcard common/*.cc))
LIBCOMMON  := $(BUILD)/lib/libcommon.a

# BINDIR puts the stage programs elsewhere (the grader builds each submission's
# own, sharing every other object with the main build)
stage_bin = $(or $(BINDIR),$(BUILD)/bin)/$(1)
BINS := $(foreach s,$(STAGES),$(call stage_bin,$(s)))
TOOLS := $(BUILD)/bin/imgdiff $(BUILD)/bin/imgztest

# unit tests: every *_test.c beside a lesson, and tests/unit/*_test.c for common/
# (TESTDIR puts a stage's test programs elsewhere, as BINDIR does its program)
stage_testdir = $(or $(TESTDIR),$(BUILD)/tests)
# A submission or an exercise carries the stage's own tests unchanged: their
# objects are built once, from stages/, and shared by every grading.
test_src = $(or $(wildcard stages/$(1)/$(notdir $(2))),$(2))
UNIT_TESTS :=
define stage_rules
$(call stage_bin,$(1)): $(BUILD)/obj/$(call srcdir,$(1))/main.o $(call deps_obj,$(1)) $(LIBCOMMON)
	@mkdir -p $$(@D)
	$$(CC) $$(CFLAGS) -o $$@ $$^ $$(LDLIBS)
$(foreach t,$(wildcard $(call srcdir,$(1))/*_test.c),
UNIT_TESTS += $(stage_testdir)/$(1)_$(basename $(notdir $(t)))
$(stage_testdir)/$(1)_$(basename $(notdir $(t))): $(patsubst %.c,$(BUILD)/obj/%.o,$(call test_src,$(1),$(t))) $(call deps_obj,$(1)) $(LIBCOMMON)
	@mkdir -p $$(@D)
	$$(CC) $$(CFLAGS) -o $$@ $$^ $$(TEST_LIBS) $$(LDLIBS)
)
endef
$(foreach s,$(STAGES),$(eval $(call stage_rules,$(s))))

COMMON_TESTS := $(patsubst tests/unit/%.c,$(BUILD)/tests/common_%,$(wildcard tests/unit/*_test.c))
UNIT_TESTS += $(COMMON_TESTS)
$(BUILD)/tests/common_%: $(BUILD)/obj/tests/unit/%.o $(LIBCOMMON)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ $(TEST_LIBS) $(LDLIBS)

# ---------------------------------------------------------------- building
.PHONY: all demo test unit refs gallery fuzz clean deps
# keep objects that make sees as intermediate (the test objects)
.SECONDARY:
# A reduced tree (the autograder's zip, a student release) may lack stage 10 or
# the bench's sources (no rtbench, no mkmesh) and the exercise generator (no
# exercises/ to keep in sync): `all` is then what the tree has.
all: $(BINS) $(TOOLS) $(if $(and $(filter 10_kdtree,$(STAGES)),$(wildcard tools/rtbench.c)),$(BUILD)/bin/rtbench) \
     $(if $(wildcard tools/mkmesh.c),$(BUILD)/bin/mkmesh) $(if $(wildcard tools/make-exercises),$(BUILD)/exercises.stamp)

# make autograder EX=NN          Gradescope's zip for stage NN: BUILD/autograder/NN_topic.zip
# make student-release STAGES=03-05   the tree handed to students: BUILD/student-release/ + .tar.gz
.PHONY: autograder student-release
autograder:
	@test -n "$(EX)" || { echo "usage: make autograder EX=NN" >&2; exit 2; }
	@BUILD=$(BUILD) tools/autograder $(EX)
student-release:
	@test -n "$(RELEASE_STAGES)" || { echo "usage: make student-release STAGES=03-05 (or 3, or 01-05,07)" >&2; exit 2; }
	@BUILD=$(BUILD) tools/student-release $(RELEASE_STAGES)

# exercises/ is regenerated whenever a lesson changes, never over a student's
# own changes (tools/sync-exercises), and committed: a test fails until it is
ALL_LESSONS := $(foreach s,$(STAGES),$(wildcard stages/$(s)/*.[ch] stages/$(s)/EXERCISE.md)) stages/stages.txt tools/make-exercises
$(BUILD)/exercises.stamp: $(ALL_LESSONS)
	@tools/sync-exercises $(BUILD)
	@mkdir -p $(@D) && touch $@

$(LIBCOMMON): $(COMMON_OBJ)
	@mkdir -p $(@D)
	rm -f $@ && ar rcs $@ $^

$(BUILD)/obj/%_test.o: %_test.c
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(TEST_CFLAGS) -c -o $@ $<

$(BUILD)/obj/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

$(BUILD)/obj/%.o: %.cc
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(CXXFLAGS) -c -o $@ $<

$(BUILD)/bin/%: $(BUILD)/obj/tools/%.o $(LIBCOMMON)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)

# ---------------------------------------------------------------- exercises
# make exercise EX=NN        build exercises/NN_topic into build/ex/NN (other stages: solutions)
# make exercise-test EX=NN   run the lesson's unit tests on it
# EX=4 is EX=04
override EX := $(if $(EX),$(shell printf '%s' '$(EX)' | sed 's/^[0-9]$$/0&/'))
EX_STAGE = $(call stage_name,$(EX))
EX_MAKE  = $(MAKE) --no-print-directory BUILD=$(BUILD)/ex/$(EX) SRCDIR_$(EX_STAGE)=exercises/$(EX_STAGE) \
           CI= EXTRA_WARN='$(EX_WARN)'

.PHONY: exercise exercise-test exercises
exercise:
	@test -n "$(EX_STAGE)" || { echo "usage: make exercise EX=NN (one of: $(STAGES))" >&2; exit 2; }
	@$(EX_MAKE) $(BUILD)/ex/$(EX)/bin/$(EX_STAGE)
exercise-test:
	@test -n "$(EX_STAGE)" || { echo "usage: make exercise-test EX=NN (one of: $(STAGES))" >&2; exit 2; }
	@$(EX_MAKE) ex-unit-$(EX_STAGE)
ex-unit-%:
	@status=0; for t in $(filter $(BUILD)/tests/$*_%,$(UNIT_TESTS)); do \
	    echo "== $$t"; $(MAKE) --no-print-directory $$t >/dev/null && $$t || status=1; done; exit $$status
exercises:
	tools/make-exercises

# make grade EX=NN [SRC=lesson.c or folder]: the auto-grader (tools/grade)
.PHONY: grade
# A grade that ran exits 0 whatever the score (the table says it), so make adds
# no "Error 1" to a failing grade; it fails when the grader could not grade.
grade:
	@test -n "$(EX)" || { echo "usage: make grade EX=NN [SRC=path/to/lesson.c]" >&2; exit 2; }
	@BUILD='$(BUILD)' tools/grade '$(EX)' $(if $(SRC),'$(SRC)'); [ $$? -le 1 ]

# ---------------------------------------------------------------- jobs
deps:
	@tools/install-deps

demo: deps
	@$(MAKE) --no-print-directory all
	@tools/gallery $(BUILD)

unit: $(UNIT_TESTS)

test: all unit
	@SPD_DIR='$(SPD_DIR)' tests/run $(BUILD) $(UNIT_TESTS)

refs: all
	@tests/make-refs $(BUILD)

FUZZ_SECONDS ?= 60
fuzz: $(BUILD)/obj/common/gltf.o
	@mkdir -p $(BUILD)/fuzz/corpus
	clang -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -Icommon -D_POSIX_C_SOURCE=200809L \
	  $(PKG_CFLAGS) -o $(BUILD)/fuzz/nff_fuzz tools/fuzz_nff.c common/nff.c common/scene.c common/scene_gltf.c \
	  $(BUILD)/obj/common/gltf.o $(PKG_LIBS) $(GLTF_LIBS) -lstdc++ -lm
	cp -n scenes/*.nff tests/nff/*.nff $(BUILD)/fuzz/corpus/ 2>/dev/null || true
	$(BUILD)/fuzz/nff_fuzz -max_total_time=$(FUZZ_SECONDS) -max_len=4096 $(BUILD)/fuzz/corpus

# ---------------------------------------------------------------- rtbench and make bench
# build/bin/rtbench links every lesson of stages 01..10, as stage 10 does.
# With Embree 3 (pkg-config embree3, else a test link with -lembree3: Debian's
# libembree-dev has no .pc file) it also gets tools/rtbench_embree.c and runs
# --accel embree; without it, or with EMBREE=0, it builds all the same.
#   make bench          tools/install-deps bench (gnuplot-nox; libembree-dev if
#                       apt has it), then tools/bench: every structure over the
#                       SPD scenes (SPD_DIR), the stadium and mkmesh meshes of 1k
#                       to 1M triangles, primary and diffuse rays, one thread;
#                       writes build/bench/accel.csv, accel.png, accel-diffuse.png,
#                       build.png and accel.md (the README's tables; also printed)
#                       and checks that the structures agree; ~10 min on 2 cores
#   BENCH_QUICK=1       a subset in about a minute
EMBREE ?= auto
ifneq ($(EMBREE),0)
EMBREE_CFLAGS := $(shell $(PKG_CONFIG) --cflags embree3 2>/dev/null)
EMBREE_LIBS   := $(shell $(PKG_CONFIG) --libs embree3 2>/dev/null)
ifeq ($(EMBREE_LIBS),)
EMBREE_LIBS   := $(shell printf '\043include <embree3/rtcore.h>\nint main(void) { rtcReleaseDevice(rtcNewDevice(0)); return 0; }\n' | \
                   $(CC) -x c - -o /dev/null -lembree3 >/dev/null 2>&1 && echo -lembree3)
endif
endif
RTBENCH_OBJ := $(BUILD)/obj/tools/rtbench.o $(if $(EMBREE_LIBS),$(BUILD)/obj/tools/rtbench_embree.o)
$(BUILD)/obj/tools/rtbench.o: CPPFLAGS += $(if $(EMBREE_LIBS),-DRT_HAVE_EMBREE)
$(BUILD)/obj/tools/rtbench_embree.o: CPPFLAGS += -DRT_HAVE_EMBREE $(EMBREE_CFLAGS)
# rtbench is built again when Embree comes or goes (install-deps bench adds
# it): the file holds on or off and is rewritten when that changes (a rule
# would not do: .SECONDARY leaves a missing prerequisite missing)
EMBREE_STATE := $(BUILD)/obj/tools/embree.state
ifneq ($(shell cat $(EMBREE_STATE) 2>/dev/null),$(if $(EMBREE_LIBS),on,off))
$(shell mkdir -p $(dir $(EMBREE_STATE)) && echo $(if $(EMBREE_LIBS),on,off) >$(EMBREE_STATE))
endif
$(BUILD)/obj/tools/rtbench.o: $(EMBREE_STATE)
$(BUILD)/bin/rtbench: $(RTBENCH_OBJ) $(call deps_obj,10_kdtree) $(LIBCOMMON)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ $(EMBREE_LIBS) $(LDLIBS)
# build/bin/mkmesh: the pattern rule $(BUILD)/bin/% above

# install first, then build in a new make: rtbench finds Embree when it links
.PHONY: bench
bench:
	@tools/install-deps bench
	@$(MAKE) --no-print-directory $(BUILD)/bin/rtbench $(BUILD)/bin/mkmesh
	@BUILD='$(BUILD)' SPD_DIR='$(SPD_DIR)' BENCH_QUICK='$(BENCH_QUICK)' tools/bench
# ---------------------------------------------------------------- end of rtbench and make bench

# make charts: speed against accuracy of stage 11's samplers (tools/charts):
# error against spp and against render time, with and without --adaptive, on
# scenes/11_edges.nff and stage 11's default scene; build/charts/*.csv,
# charts.md (also printed) and the PNGs, which it copies into docs/ (the
# README shows them); ~4 min on 2 cores, less once the references are made
.PHONY: charts
charts:
	@tools/install-deps bench
	@$(MAKE) --no-print-directory $(BUILD)/bin/11_distributed
	@BUILD='$(BUILD)' tools/charts
	@for f in $(BUILD)/charts/11_edges_spp.png $(BUILD)/charts/11_edges_time.png \
	          $(BUILD)/charts/11_default_spp.png $(BUILD)/charts/11_default_time.png; do \
	    if [ -e "$$f" ]; then cp "$$f" docs/; else echo "charts: no $$f (no gnuplot?): docs/ left as it was" >&2; fi; \
	done

clean:
	rm -rf $(BUILD)

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)
