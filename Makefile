# Tensegrity toolkit: plain Makefile.
#   make          build build/libtensegrity.a, build/libtgfab.a and build/tensegrity
#   make test     unit + end-to-end tests, normally and under ASan+UBSan
#   make demo     run the pipeline on a shipped example
#   make bench    benchmarks (prints figures; not part of the tests)
#   make deps     install missing Debian packages (apt-get, as root); run by the above
#   make format   clang-format every source file
#   make fuzz     every libFuzzer harness tests/fuzz/fuzz_*.c, FUZZ_SECONDS each (clang-14)
#   make valgrind memcheck on the unit tests and one end-to-end run (slow; not in make test)
# Variables: BUILD (output folder), SAN=1 (sanitizer build), OPT (optimisation flags),
# JOBS (make test's parallel jobs; default: the number of processors).

BUILD ?= build
OPT ?= -O2
JOBS ?= $(shell nproc 2>/dev/null || echo 1)
CC ?= gcc
CXX ?= g++

WARN := -Wall -Wextra -Werror
# The C++ shims (CGAL, tinygltf) are our code around a mountain of the libraries' templates.
# Under the sanitizers much of their compile is debug information (geom_cgal.cpp: 159 s
# at -g, 115 s at -g1 side by side, the same machine code), so there they get -g1: the
# line tables, which is what a sanitizer's report prints (function, file:line); only a
# debugger's view of their locals is lost. The normal build keeps -g.
ifeq ($(SAN),1)
CXXDEBUG := -g1
else
CXXDEBUG := -g
endif
CFLAGS_ALL := -std=c11 $(WARN) -D_DEFAULT_SOURCE -Isrc -Ifabrication -g $(OPT) -MMD -MP
CXXFLAGS_ALL := -std=c++17 $(WARN) -Isrc -Ifabrication $(CXXDEBUG) $(OPT) -MMD -MP -Wno-deprecated-declarations
ifeq ($(SAN),1)
SANFLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
CFLAGS_ALL += $(SANFLAGS)
CXXFLAGS_ALL += $(SANFLAGS)
LDSAN := $(SANFLAGS)
# tinygltf (nlohmann's JSON inside) compiles at -O0 in about 20 s against 45 at -O1, still
# sanitized, and runs milliseconds per glTF written. Not the CGAL shim: at -O0 its tree
# queries run twice as slow (asan test_connect 47 -> 93 s), more than the compile saves.
$(BUILD)/obj/fabrication/gltf_tiny.o: SHIMOPT := -O0
endif
CFLAGS_ALL += $(CFLAGS)
CXXFLAGS_ALL += $(CXXFLAGS)

# Cbc (src/ilp_cbc.c) and CGAL (src/geom_cgal.cpp: header-only, needs GMP/MPFR).
LIBS := -lhpdf -lglpk -lCbcSolver -lCbc -lCgl -lOsiClp -lClpSolver -lClp -lOsi -lCoinUtils \
        -lgmp -lmpfr -lcjson -llapacke -llapack -lblas -lm
EXTRA_LIBS ?=
LDLIBS_ALL = $(EXTRA_LIBS) $(LIBS) -lstdc++ -lpthread

LIB_C := $(sort $(wildcard src/*.c))
LIB_CXX := $(sort $(wildcard src/*.cpp))
FAB_C := $(sort $(wildcard fabrication/*.c))
FAB_CXX := $(sort $(wildcard fabrication/*.cpp))
CLI_C := $(sort $(wildcard src/cli/*.c))
TEST_C := $(sort $(wildcard tests/test_*.c))

# The C++ shims first: make builds prerequisites in this order, and they are the longest
# compiles by far (geom_cgal.cpp alone is most of a build), so started first they overlap
# the C files instead of running alone at the end (longest first).
LIB_OBJ := $(LIB_CXX:%.cpp=$(BUILD)/obj/%.o) $(LIB_C:%.c=$(BUILD)/obj/%.o)
FAB_OBJ := $(FAB_CXX:%.cpp=$(BUILD)/obj/%.o) $(FAB_C:%.c=$(BUILD)/obj/%.o)
CLI_OBJ := $(CLI_C:%.c=$(BUILD)/obj/%.o)
TEST_BIN := $(TEST_C:tests/%.c=$(BUILD)/tests/%)
# Fuzz harnesses: tests/fuzz/fuzz_NAME.c with its seed corpus tests/fuzz/corpus/NAME/ and
# the crashes found so far in tests/fuzz/crashes/NAME/. Every build also links each
# harness with the plain-C replay driver (tests/fuzz/replay.c) as $(BUILD)/tests/replay_NAME,
# which tests/e2e/fuzz_replay.sh runs over corpus and crashes.
FUZZ_C := $(sort $(wildcard tests/fuzz/fuzz_*.c))
FUZZ_NAMES := $(FUZZ_C:tests/fuzz/fuzz_%.c=%)
REPLAY_BIN := $(FUZZ_NAMES:%=$(BUILD)/tests/replay_%)

LIBTG := $(BUILD)/libtensegrity.a
LIBFAB := $(BUILD)/libtgfab.a
CLI := $(BUILD)/tensegrity
ALL_LIBS := $(if $(FAB_OBJ),$(LIBFAB)) $(LIBTG)

.PHONY: all deps test test-builds test-build-plain test-build-asan test-one bench demo format clean tests-bin fuzz fuzz-build fuzz-libs valgrind
.DEFAULT_GOAL := all

all: deps
	@$(MAKE) --no-print-directory build-all

# The libraries first, geom_cgal.cpp's first, for the order above (the CLI's files are small).
build-all: $(LIBTG) $(ALL_LIBS) $(CLI) $(TEST_BIN) $(REPLAY_BIN)

deps:
	@sh tools/deps.sh

$(BUILD)/obj/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -c $< -o $@

$(BUILD)/obj/%.o: %.cpp
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS_ALL) $(SHIMOPT) -c $< -o $@

$(LIBTG): $(LIB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

$(LIBFAB): $(FAB_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

$(CLI): $(CLI_OBJ) $(ALL_LIBS)
	$(CC) $(LDSAN) -o $@ $(CLI_OBJ) $(ALL_LIBS) $(LDLIBS_ALL)

$(BUILD)/tests/%: tests/%.c $(ALL_LIBS) tests/test_util.h
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -Isrc -Ifabrication -o $@ $< $(ALL_LIBS) -lcmocka $(LDLIBS_ALL)

$(BUILD)/tests/replay_%: tests/fuzz/fuzz_%.c tests/fuzz/replay.c $(wildcard tests/fuzz/*.h) $(ALL_LIBS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -o $@ tests/fuzz/replay.c $< $(ALL_LIBS) $(LDLIBS_ALL)

# The whole suite twice: a normal build and an ASan+UBSan build. One closing line.
# Both builds side by side, then both suites (tests/run.sh runs TEST_JOBS at a time), so
# that make test uses every core (2 here).
test: deps
	@$(MAKE) --no-print-directory -j$(JOBS) test-builds
	@sh tests/run.sh build build/asan

test-builds: test-build-plain test-build-asan
test-build-plain:
	@$(MAKE) --no-print-directory build-all
test-build-asan:
	@$(MAKE) --no-print-directory BUILD=build/asan SAN=1 OPT=-O1 build-all

# One build only (quicker while developing): make test-one [BUILD=...]
test-one: build-all
	@sh tests/run.sh $(BUILD)

# memcheck on the unit tests and one end-to-end run; slow, so not part of make test.
valgrind: all
	@sh tests/valgrind.sh $(BUILD)

bench: all
	@sh tests/bench.sh $(BUILD)

demo: all
	@sh examples/demo.sh $(BUILD)

# ---- fuzzing (clang-14 libFuzzer; Debian clang-14 + libclang-rt-14-dev) ---------------
# make fuzz [FUZZ_SECONDS=N] [FUZZ=name ...]: build the library with clang and
# -fsanitize=fuzzer-no-link,address,undefined into build/fuzz/, link every harness with
# -fsanitize=fuzzer,address,undefined, and run each in turn (one process, one core) for N
# seconds on a scratch copy of its corpus (build/fuzz/corpus/NAME/, which keeps what the
# fuzzer learnt between runs), with the dictionary tests/fuzz/NAME.dict when there is one.
# Crash, leak and timeout inputs go to tests/fuzz/crashes/NAME/; minimise one with
# build/fuzz/fuzz_NAME -minimize_crash=1 FILE and commit it there.
FUZZ_SECONDS ?= 60
FUZZ ?= $(FUZZ_NAMES)
FUZZ_CC ?= clang-14
FUZZ_CXX ?= clang++-14
FUZZ_BUILD := build/fuzz
FUZZ_SAN := -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
FUZZ_FLAGS ?= -timeout=10 -rss_limit_mb=2048 -max_len=8192

fuzz-libs: deps
	@$(MAKE) --no-print-directory BUILD=$(FUZZ_BUILD) CC=$(FUZZ_CC) CXX=$(FUZZ_CXX) OPT=-O1 \
	    CFLAGS="$(FUZZ_SAN)" CXXFLAGS="$(FUZZ_SAN)" $(FUZZ_BUILD)/libtensegrity.a $(FUZZ_BUILD)/libtgfab.a

$(FUZZ_BUILD)/fuzz_%: tests/fuzz/fuzz_%.c $(wildcard tests/fuzz/*.h) $(FUZZ_BUILD)/libtensegrity.a $(FUZZ_BUILD)/libtgfab.a
	$(FUZZ_CC) -std=c11 $(WARN) -D_DEFAULT_SOURCE -Isrc -Ifabrication -g -O1 \
	    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fsanitize-link-c++-runtime \
	    -fno-omit-frame-pointer -o $@ $< \
	    $(FUZZ_BUILD)/libtgfab.a $(FUZZ_BUILD)/libtensegrity.a $(LDLIBS_ALL)

fuzz-build: fuzz-libs
	@$(MAKE) --no-print-directory $(FUZZ:%=$(FUZZ_BUILD)/fuzz_%)

fuzz: fuzz-build
	@failed=""; for n in $(FUZZ); do \
	    mkdir -p $(FUZZ_BUILD)/corpus/$$n tests/fuzz/crashes/$$n; \
	    cp -n tests/fuzz/corpus/$$n/* $(FUZZ_BUILD)/corpus/$$n/ 2>/dev/null; \
	    echo "fuzz $$n: $(FUZZ_SECONDS) s"; \
	    dict=""; [ -f tests/fuzz/$$n.dict ] && dict="-dict=tests/fuzz/$$n.dict"; \
	    $(FUZZ_BUILD)/fuzz_$$n $(FUZZ_FLAGS) $$dict -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
	        -artifact_prefix=tests/fuzz/crashes/$$n/ $(FUZZ_BUILD)/corpus/$$n \
	        > $(FUZZ_BUILD)/$$n.log 2>&1; rc=$$?; \
	    execs=$$(sed -n 's/^stat::number_of_executed_units: *//p' $(FUZZ_BUILD)/$$n.log); \
	    echo "fuzz $$n: $${execs:-?} executions, exit $$rc, corpus $$(ls $(FUZZ_BUILD)/corpus/$$n | wc -l) inputs (log $(FUZZ_BUILD)/$$n.log)"; \
	    if [ $$rc -ne 0 ]; then failed="$$failed $$n"; grep -m3 'ERROR\|SUMMARY\|Test unit written' $(FUZZ_BUILD)/$$n.log; fi; \
	done; \
	if [ -n "$$failed" ]; then echo "fuzz: findings in:$$failed (inputs in tests/fuzz/crashes/)"; exit 1; fi; \
	echo "fuzz: no findings"

format:
	clang-format -i $(LIB_C) $(LIB_CXX) $(FAB_C) $(FAB_CXX) $(CLI_C) $(TEST_C) src/*.h src/cli/*.h

clean:
	rm -rf build/obj build/asan build/tests build/*.a build/tensegrity

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)
