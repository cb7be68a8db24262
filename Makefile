# Tensegrity toolkit: plain Makefile.
#   make          build build/libtensegrity.a, build/libtgfab.a and build/tensegrity
#   make test     unit + end-to-end tests, normally and under ASan+UBSan
#   make demo     run the pipeline on a shipped example
#   make bench    benchmarks (prints figures; not part of the tests)
#   make deps     install missing Debian packages (apt-get, as root); run by the above
#   make format   clang-format every source file
# Variables: BUILD (output folder), SAN=1 (sanitizer build), OPT (optimisation flags).

BUILD ?= build
OPT ?= -O2
CC ?= gcc
CXX ?= g++

WARN := -Wall -Wextra -Werror
CFLAGS_ALL := -std=c11 $(WARN) -D_DEFAULT_SOURCE -Isrc -Ifabrication -g $(OPT) -MMD -MP
CXXFLAGS_ALL := -std=c++17 $(WARN) -Isrc -Ifabrication -g $(OPT) -MMD -MP -Wno-deprecated-declarations
ifeq ($(SAN),1)
SANFLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
CFLAGS_ALL += $(SANFLAGS)
CXXFLAGS_ALL += $(SANFLAGS)
LDSAN := $(SANFLAGS)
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

LIB_OBJ := $(LIB_C:%.c=$(BUILD)/obj/%.o) $(LIB_CXX:%.cpp=$(BUILD)/obj/%.o)
FAB_OBJ := $(FAB_C:%.c=$(BUILD)/obj/%.o) $(FAB_CXX:%.cpp=$(BUILD)/obj/%.o)
CLI_OBJ := $(CLI_C:%.c=$(BUILD)/obj/%.o)
TEST_BIN := $(TEST_C:tests/%.c=$(BUILD)/tests/%)

LIBTG := $(BUILD)/libtensegrity.a
LIBFAB := $(BUILD)/libtgfab.a
CLI := $(BUILD)/tensegrity
ALL_LIBS := $(if $(FAB_OBJ),$(LIBFAB)) $(LIBTG)

.PHONY: all deps test test-one bench demo format clean tests-bin
.DEFAULT_GOAL := all

all: deps
	@$(MAKE) --no-print-directory build-all

build-all: $(CLI) $(ALL_LIBS) $(TEST_BIN)

deps:
	@sh tools/deps.sh

$(BUILD)/obj/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) -c $< -o $@

$(BUILD)/obj/%.o: %.cpp
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS_ALL) -c $< -o $@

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

# The whole suite twice: a normal build and an ASan+UBSan build. One closing line.
test: deps
	@$(MAKE) --no-print-directory build-all
	@$(MAKE) --no-print-directory BUILD=build/asan SAN=1 OPT=-O1 build-all
	@sh tests/run.sh build build/asan

# One build only (quicker while developing): make test-one [BUILD=...]
test-one: build-all
	@sh tests/run.sh $(BUILD)

bench: all
	@for b in tests/bench*.sh; do [ -f "$$b" ] && sh "$$b" $(BUILD); done; true

demo: all
	@sh examples/demo.sh $(BUILD)

format:
	clang-format -i $(LIB_C) $(LIB_CXX) $(FAB_C) $(FAB_CXX) $(CLI_C) $(TEST_C) src/*.h src/cli/*.h

clean:
	rm -rf build/obj build/asan build/tests build/*.a build/tensegrity

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)
