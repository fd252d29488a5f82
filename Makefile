# Iris — physically based spectral rainbows for POV-Ray.
#
# Data flow: tablegen/ → build/tables/ (droplet tables, POV-Ray includes, df3 maps)
#            (common/: what tablegen and the compositor share: CIE data, band sets,
#            all-or-nothing output, interrupts, constants)
#            → POV-Ray band renders → compositor → out/.
#
#   make            build the tools            make test    every test (installs deps)
#   make tables     the default table set      make bench   speed figures (and make corpus:
#                                              POV-Ray's sample scenes with rain)
#   make clean      remove build/ and out/     make test SANITIZE=1   ASan + UBSan build

CC      ?= gcc
CXX     ?= g++
CFLAGS  ?= -O2
CFLAGS  += -std=c11 -Wall -Wextra -Werror -pthread
CXXFLAGS ?= -O2
CXXFLAGS += -std=c++17 -Wall -Wextra -Werror
LDLIBS  += -lm -pthread
OIIO_LIBS = $(shell pkg-config --libs OpenImageIO 2>/dev/null || echo -lOpenImageIO -lOpenImageIO_Util)
ifeq ($(SANITIZE),1)
CFLAGS  += -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1
CXXFLAGS += -fsanitize=address,undefined -fno-omit-frame-pointer -g -O1
LDFLAGS += -fsanitize=address,undefined
BUILD   ?= build/san
endif
BUILD   ?= build
BIN      = $(CURDIR)/$(BUILD)/bin
OBJ      = $(CURDIR)/$(BUILD)/obj
DATA_DIR = $(CURDIR)/data
# No binary holds this folder's path: the programs find Iris's files from their own
# (common/home.h), a checkout's by the way up from BUILD/bin, compiled in relative.
# Iris's version (VERSION): iris --version, the manual page, every image's metadata.
IRIS_VERSION := $(shell cat VERSION)
BIN_TO_ROOT = $(subst $(eval) ,/,$(patsubst %,..,$(subst /, ,$(BUILD)/bin)))
VALGRIND_BIN = $(CURDIR)/build/bin
export BIN VALGRIND_BIN

COMMON_SRC   = cie bands upsample outdir interrupt fail water fresnel sunlight home colour files spawn
COMMON_OBJ   = $(COMMON_SRC:%=$(OBJ)/common/%.o)
TABLEGEN_SRC = buckets droplet options tables raypath mie quad airy sizes wave sun orders spheroid dropshape populations section spheroid_wave
# tablegen takes the sunlight's colour into sRGB by the compositor's own rule (common/colour.c).
TABLEGEN_OBJ = $(TABLEGEN_SRC:%=$(OBJ)/tablegen/%.o) $(COMMON_OBJ)
# The tests and their suites are tests/manifest's (tests/manifest.sh reads it; tests/run.sh
# runs a suite from it): the C tests built here, and those built with ASan + UBSan too.
UNIT_TESTS   = $(addprefix $(BIN)/,$(shell tests/manifest.sh test unit))
SAN_TESTS    = $(addprefix $(CURDIR)/build/san/bin/,$(shell tests/manifest.sh san unit))
TEST_TOOLS   = $(BIN)/deltae $(BIN)/bowcheck $(BIN)/bandcmp $(BIN)/rainsplit $(BIN)/polcheck $(BIN)/sunbow $(BIN)/sdlnames


# make render runs build/bin/iris with these variables as its options (iris --help, the
# README's table): the block below is printed by `build/bin/iris --make-vars` and
# `--make-args`, and tests/cli/options.sh fails when it differs.
# BEGIN iris options
SCENE ?= scenes/rainbow.pov
W ?= 640
H ?= 480
AA ?= 0.3
OUT ?= out
NAME ?=
DECLARES ?=
MODE ?= fast
STEP ?= 15
PACK ?= 3
EV ?= 0
TONEMAP ?= filmic
ILLUMINANT ?= d65
SS ?= 1
POLARIZER ?=
EXTINCTION ?= 0
STOKES ?= 0
RAIN_ONLY ?= 0
RAIN_OUT ?= 0
FOOTPRINT ?= pixel
TABLES ?=
JOBS ?=
BANDS ?=
CACHE_DIR ?=
CACHE_MAX ?= 4096
REPORT ?=
FRAMES ?=
CLOCK ?=
SUBSET ?=
CYCLIC ?= 0
FARM ?= local
FARM_OPTS ?=
MOVIE ?= 0
FPS ?= 24
unexport SCENE W H AA OUT NAME DECLARES MODE STEP PACK EV TONEMAP ILLUMINANT SS POLARIZER EXTINCTION STOKES RAIN_ONLY RAIN_OUT FOOTPRINT TABLES JOBS BANDS CACHE_DIR CACHE_MAX REPORT FRAMES CLOCK SUBSET CYCLIC FARM FARM_OPTS MOVIE FPS
export IRIS_ARG_SCENE := $(value SCENE)
export IRIS_ARG_W := $(value W)
export IRIS_ARG_H := $(value H)
export IRIS_ARG_AA := $(value AA)
export IRIS_ARG_OUT := $(value OUT)
export IRIS_ARG_NAME := $(value NAME)
export IRIS_ARG_DECLARES := $(value DECLARES)
export IRIS_ARG_MODE := $(value MODE)
export IRIS_ARG_STEP := $(value STEP)
export IRIS_ARG_PACK := $(value PACK)
export IRIS_ARG_EV := $(value EV)
export IRIS_ARG_TONEMAP := $(value TONEMAP)
export IRIS_ARG_ILLUMINANT := $(value ILLUMINANT)
export IRIS_ARG_SS := $(value SS)
export IRIS_ARG_POLARIZER := $(value POLARIZER)
export IRIS_ARG_EXTINCTION := $(value EXTINCTION)
export IRIS_ARG_STOKES := $(value STOKES)
export IRIS_ARG_RAIN_ONLY := $(value RAIN_ONLY)
export IRIS_ARG_RAIN_OUT := $(value RAIN_OUT)
export IRIS_ARG_FOOTPRINT := $(value FOOTPRINT)
export IRIS_ARG_TABLES := $(value TABLES)
export IRIS_ARG_JOBS := $(value JOBS)
export IRIS_ARG_BANDS := $(value BANDS)
export IRIS_ARG_CACHE_DIR := $(value CACHE_DIR)
export IRIS_ARG_CACHE_MAX := $(value CACHE_MAX)
export IRIS_ARG_REPORT := $(value REPORT)
export IRIS_ARG_FRAMES := $(value FRAMES)
export IRIS_ARG_CLOCK := $(value CLOCK)
export IRIS_ARG_SUBSET := $(value SUBSET)
export IRIS_ARG_CYCLIC := $(value CYCLIC)
export IRIS_ARG_FARM := $(value FARM)
export IRIS_ARG_FARM_OPTS := $(value FARM_OPTS)
export IRIS_ARG_MOVIE := $(value MOVIE)
export IRIS_ARG_FPS := $(value FPS)
IRIS_ARGS = \
	--scene="$$IRIS_ARG_SCENE" \
	--width="$$IRIS_ARG_W" \
	--height="$$IRIS_ARG_H" \
	--antialias="$$IRIS_ARG_AA" \
	--out="$$IRIS_ARG_OUT" \
	--name="$$IRIS_ARG_NAME" \
	--mode="$$IRIS_ARG_MODE" \
	--step="$$IRIS_ARG_STEP" \
	--pack="$$IRIS_ARG_PACK" \
	--ev="$$IRIS_ARG_EV" \
	--tonemap="$$IRIS_ARG_TONEMAP" \
	--illuminant="$$IRIS_ARG_ILLUMINANT" \
	--ss="$$IRIS_ARG_SS" \
	--polarizer="$$IRIS_ARG_POLARIZER" \
	--extinction="$$IRIS_ARG_EXTINCTION" \
	--stokes="$$IRIS_ARG_STOKES" \
	--rain-only="$$IRIS_ARG_RAIN_ONLY" \
	--rain-out="$$IRIS_ARG_RAIN_OUT" \
	--footprint="$$IRIS_ARG_FOOTPRINT" \
	--tables="$$IRIS_ARG_TABLES" \
	--jobs="$$IRIS_ARG_JOBS" \
	--bands-dir="$$IRIS_ARG_BANDS" \
	--cache-dir="$$IRIS_ARG_CACHE_DIR" \
	--cache-max="$$IRIS_ARG_CACHE_MAX" \
	--report="$$IRIS_ARG_REPORT" \
	--frames="$$IRIS_ARG_FRAMES" \
	--clock="$$IRIS_ARG_CLOCK" \
	--subset="$$IRIS_ARG_SUBSET" \
	--cyclic="$$IRIS_ARG_CYCLIC" \
	--farm="$$IRIS_ARG_FARM" \
	--farm-opts="$$IRIS_ARG_FARM_OPTS" \
	--movie="$$IRIS_ARG_MOVIE" \
	--fps="$$IRIS_ARG_FPS" \
	--declares="$$IRIS_ARG_DECLARES"
# END iris options
# Each variable (SCENE any path: spaces, quotes, $, non-ASCII letters; or a scene's name
# in scenes/, e.g. SCENE=fogbow) reaches iris through the environment, unexpanded and
# unsplit: nothing in a setting runs (make's $(shell ...) and the shell's `...` alike).

.PHONY: install uninstall deb man all tables test check bench corpus clean deps render movie figures fuzz fuzz-targets

# libFuzzer targets (clang): every parser Iris owns. make fuzz runs each FUZZ_SECONDS.
FUZZ_SECONDS ?= 60
FUZZ     = $(CURDIR)/build/fuzz
FUZZ_CC  = clang -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
FUZZ_TARGETS = options compositor_cli rain_options bandset cie view compose phase \
               driver_cmdline driver_ini sceneinfo record strace
fuzz_options_SRC = tablegen/options.c tablegen/sizes.c tablegen/dropshape.c common/fail.c common/sunlight.c common/cie.c common/bands.c common/home.c
fuzz_compositor_cli_SRC = compositor/cli.c compositor/working.c common/fail.c common/home.c common/colour.c
fuzz_rain_options_SRC = tablegen/rain_options.c
fuzz_bandset_SRC = compositor/bandset.c compositor/csv.c common/bands.c common/fail.c
fuzz_cie_SRC     = common/cie.c common/bands.c common/fail.c
fuzz_view_SRC    = common/view.c
fuzz_compose_SRC = compositor/compose.c compositor/csv.c common/upsample.c common/fail.c
fuzz_phase_SRC   = compositor/phase.c compositor/csv.c common/fail.c
fuzz_driver_cmdline_SRC = driver/args.c driver/opt.c
fuzz_driver_ini_SRC = driver/args.c driver/opt.c
fuzz_sceneinfo_SRC = driver/sceneinfo.c
fuzz_record_SRC  = driver/record.c driver/strace.c driver/hash.c common/files.c
fuzz_record_LIBS = -lcrypto -pthread
fuzz_strace_SRC  = driver/strace.c driver/hash.c common/files.c
fuzz_strace_LIBS = -lcrypto -pthread
.SECONDEXPANSION:
$(FUZZ)/fuzz_%: fuzz/fuzz_%.c $$(fuzz_%_SRC) fuzz/*.h common/*.h tablegen/*.h compositor/*.h driver/*.h
	@mkdir -p $(@D)
	$(FUZZ_CC) -o $@ $< $(fuzz_$*_SRC) -lm $(fuzz_$*_LIBS)
all: $(BIN)/tablegen $(BIN)/raingen $(BIN)/compositor $(BIN)/iris_image_io.so $(BIN)/radialcut $(BIN)/iris $(BIN)/iris_exec

deps:
	@scripts/deps.sh

$(OBJ)/common/%.o: common/%.c common/*.h | $(OBJ)/common
	$(CC) $(CFLAGS) -DIRIS_BIN_TO_ROOT='"$(BIN_TO_ROOT)"' -c -o $@ $<

$(OBJ)/tablegen/%.o: tablegen/%.c tablegen/*.h common/*.h VERSION | $(OBJ)/tablegen
	$(CC) $(CFLAGS) -DIRIS_VERSION='"$(IRIS_VERSION)"' -c -o $@ $<

$(BIN)/tablegen: $(TABLEGEN_OBJ) $(OBJ)/tablegen/main.o | $(BIN)
	$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(BIN)/raingen: $(OBJ)/tablegen/raingen.o $(OBJ)/tablegen/rain_options.o $(OBJ)/common/outdir.o $(OBJ)/common/interrupt.o | $(BIN)
	$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(BIN)/test_tablegen: tests/unit/test_tablegen.c tests/lib/*.h $(TABLEGEN_OBJ) | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(TABLEGEN_OBJ) $(LDLIBS)

$(BIN)/test_spheroid: tests/unit/test_spheroid.c tests/lib/*.h $(TABLEGEN_OBJ) | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(TABLEGEN_OBJ) $(LDLIBS)

$(BIN)/test_mie: tests/unit/test_mie.c tests/lib/*.h $(TABLEGEN_OBJ) | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(TABLEGEN_OBJ) $(LDLIBS)

$(BIN)/test_wave: tests/unit/test_wave.c tests/lib/*.h $(TABLEGEN_OBJ) | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(TABLEGEN_OBJ) $(LDLIBS)

$(BIN)/test_section: tests/unit/test_section.c tests/lib/*.h $(TABLEGEN_OBJ) | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(TABLEGEN_OBJ) $(LDLIBS)

$(BIN)/test_glory: tests/unit/test_glory.c tests/lib/*.h $(TABLEGEN_OBJ) | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(TABLEGEN_OBJ) $(LDLIBS)

COMPOSITOR_SRC = composite bandset csv compose phase phiset rain cli working bowview tint
COMPOSITOR_OBJ = $(COMPOSITOR_SRC:%=$(OBJ)/compositor/%.o) $(OBJ)/common/image_io.o \
                 $(addprefix $(OBJ)/common/,cie.o bands.o upsample.o interrupt.o fail.o water.o fresnel.o sunlight.o home.o colour.o)

# The compositor program's own steps (main.c names them), linked into it alone: stage.c
# tells readlog.c which files it wrote, and readlog.c needs fopen and open wrapped.
COMPOSITOR_STEPS = $(addprefix $(OBJ)/compositor/,status.o illum.o load.o probe.o mix.o polar.o stage.o output.o \
                     main.o readlog.o)

$(OBJ)/compositor/%.o: compositor/%.c compositor/*.h common/*.h | $(OBJ)/compositor
	$(CC) $(CFLAGS) -c -o $@ $<
$(OBJ)/compositor/output.o: compositor/output.c compositor/*.h common/*.h VERSION | $(OBJ)/compositor
	$(CC) $(CFLAGS) -DIRIS_VERSION='"$(IRIS_VERSION)"' -c -o $@ $<

$(OBJ)/common/image_io.o: common/image_io.cpp common/image_io.h | $(OBJ)/common
	$(CXX) $(CXXFLAGS) -c -o $@ $<

# The compositor opens OpenImageIO (the plugin iris_image_io.so beside it) only when it
# reads or writes an image: linking it would cost 0.4 s and 130 MiB before main.
# Iris's own EXR and PNG files it reads and writes itself (image_native.c: OpenEXR's C
# library OpenEXRCore and libpng, a few libraries, not OpenImageIO's 260).
NATIVE_CFLAGS = $(shell pkg-config --cflags-only-I OpenEXR libpng16 2>/dev/null || echo -I/usr/include/OpenEXR)
NATIVE_LIBS   = -lOpenEXRCore-3_1 -lpng16 -lz
$(OBJ)/common/image_native.o: common/image_native.c common/*.h | $(OBJ)/common
	$(CC) $(CFLAGS) $(NATIVE_CFLAGS) -c -o $@ $<
COMPOSITOR_CORE = $(filter-out $(OBJ)/common/image_io.o,$(COMPOSITOR_OBJ)) $(OBJ)/common/image_dl.o \
                  $(OBJ)/common/image_native.o
# The compositor's own fopen and open wrapped (readlog.c): it lists every file it read.
$(BIN)/compositor: $(COMPOSITOR_CORE) $(COMPOSITOR_STEPS) $(BIN)/iris_image_io.so | $(BIN)
	$(CC) $(LDFLAGS) -Wl,--wrap=fopen,--wrap=open -o $@ $(COMPOSITOR_CORE) $(COMPOSITOR_STEPS) $(LDLIBS) -ldl \
	    $(NATIVE_LIBS)

$(OBJ)/common/image_io.pic.o: common/image_io.cpp common/image_io.h | $(OBJ)/common
	$(CXX) $(CXXFLAGS) -fPIC -c -o $@ $<

$(BIN)/iris_image_io.so: $(OBJ)/common/image_io.pic.o | $(BIN)
	$(CXX) $(LDFLAGS) -shared -o $@ $< $(OIIO_LIBS)

$(BIN)/radialcut: figures/radialcut.c $(OBJ)/common/image_io.o $(OBJ)/common/view.o | $(BIN)
	@mkdir -p $(OBJ)/figures
	$(CC) $(CFLAGS) -c -o $(OBJ)/figures/radialcut.o $<
	$(CXX) $(LDFLAGS) -o $@ $(OBJ)/figures/radialcut.o $(OBJ)/common/image_io.o $(OBJ)/common/view.o $(OIIO_LIBS) $(LDLIBS)

# image_native.c against OpenImageIO: the same pixels written and read, bit for bit.
$(BIN)/test_image_native: tests/unit/test_image_native.c tests/lib/*.h $(OBJ)/common/image_native.o $(OBJ)/common/image_io.o | $(BIN)
	$(CC) $(CFLAGS) -c -o $(OBJ)/compositor/test_image_native.o $<
	$(CXX) $(LDFLAGS) -o $@ $(OBJ)/compositor/test_image_native.o $(OBJ)/common/image_native.o $(OBJ)/common/image_io.o $(OIIO_LIBS) $(NATIVE_LIBS) $(LDLIBS)

# The direct sun's spectrum (common/sunlight.c) against published values, and the table set's.
$(BIN)/test_sunlight: tests/unit/test_sunlight.c tests/lib/*.h $(COMMON_OBJ) | $(BIN)
	$(CC) $(CFLAGS) -DIRIS_DATA_DIR='"$(DATA_DIR)"' $(LDFLAGS) -o $@ $< $(COMMON_OBJ) $(LDLIBS)

# The compositor's own code without OpenImageIO, so valgrind can run it on any CPU.
RAIN_OBJ = $(addprefix $(OBJ)/compositor/,phase.o phiset.o compose.o csv.o rain.o bandset.o composite.o working.o bowview.o) \
           $(addprefix $(OBJ)/common/,upsample.o cie.o bands.o fail.o colour.o)
$(BIN)/test_rain: tests/unit/test_rain.c tests/lib/*.h $(RAIN_OBJ) | $(BIN)
	$(CC) $(CFLAGS) -DIRIS_DATA_DIR='"$(DATA_DIR)"' $(LDFLAGS) -o $@ $< $(RAIN_OBJ) $(LDLIBS)

# Test tools that read images (and camera views: common/view.c).
$(BIN)/%: tests/tools/%.c tests/lib/*.h $(COMPOSITOR_OBJ) $(OBJ)/common/view.o | $(BIN)
	$(CC) $(CFLAGS) -DIRIS_DATA_DIR='"$(DATA_DIR)"' -c -o $(OBJ)/compositor/$*.o $<
	$(CXX) $(LDFLAGS) -o $@ $(OBJ)/compositor/$*.o $(COMPOSITOR_OBJ) $(OBJ)/common/view.o $(OIIO_LIBS) $(LDLIBS)
# The compositor's unit test, with the compositor's code and OpenImageIO.
$(BIN)/test_compositor: tests/unit/test_compositor.c tests/lib/*.h $(COMPOSITOR_OBJ) $(OBJ)/common/view.o | $(BIN)
	$(CC) $(CFLAGS) -DIRIS_DATA_DIR='"$(DATA_DIR)"' -c -o $(OBJ)/compositor/test_compositor.o $<
	$(CXX) $(LDFLAGS) -o $@ $(OBJ)/compositor/test_compositor.o $(COMPOSITOR_OBJ) $(OBJ)/common/view.o $(OIIO_LIBS) $(LDLIBS)

# driver/: iris, the render's driver (plan, cache, locks, passes, compositing). Its unit
# tests link only the modules they test.
DRIVER_SRC  = opt args hash strace record povlog sceneinfo util plan frame run anim tables sunprobe farm_submit farm_task farm_cmd setup place cache
DRIVER_OBJ  = $(DRIVER_SRC:%=$(OBJ)/driver/%.o) $(OBJ)/common/image_dl.o $(OBJ)/common/image_native.o \
              $(OBJ)/common/fail.o $(OBJ)/common/home.o $(OBJ)/common/files.o $(OBJ)/common/spawn.o $(OBJ)/common/buf.o
DRIVER_LIBS = $(shell pkg-config --libs libcrypto libcjson 2>/dev/null || echo -lcrypto -lcjson)
$(OBJ)/driver/%.o: driver/%.c driver/*.h common/*.h | $(OBJ)/driver
	$(CC) $(CFLAGS) -c -o $@ $<
$(OBJ)/driver/opt.o: driver/opt.c driver/*.h VERSION | $(OBJ)/driver
	$(CC) $(CFLAGS) -DIRIS_VERSION='"$(IRIS_VERSION)"' -c -o $@ $<
# strace's child, which becomes POV-Ray with the parent-death signal set (driver/exec_child.c).
$(BIN)/iris_exec: driver/exec_child.c | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $<
$(BIN)/iris: $(DRIVER_OBJ) $(OBJ)/driver/main.o $(BIN)/iris_image_io.so | $(BIN)
	$(CC) $(LDFLAGS) -o $@ $(DRIVER_OBJ) $(OBJ)/driver/main.o $(DRIVER_LIBS) $(LDLIBS) -ldl $(NATIVE_LIBS)
$(BIN)/test_driver_args: tests/unit/test_driver_args.c tests/lib/*.h $(OBJ)/driver/opt.o $(OBJ)/driver/args.o | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(OBJ)/driver/opt.o $(OBJ)/driver/args.o $(LDLIBS)
RECORD_OBJ  = $(addprefix $(OBJ)/driver/,record.o strace.o hash.o) $(OBJ)/common/files.o
$(BIN)/test_driver_record: tests/unit/test_driver_record.c tests/lib/*.h $(RECORD_OBJ) | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(RECORD_OBJ) $(DRIVER_LIBS) $(LDLIBS)
$(BIN)/test_driver_plan: tests/unit/test_driver_plan.c tests/lib/*.h $(addprefix $(OBJ)/driver/,plan.o sceneinfo.o util.o args.o opt.o) $(RECORD_OBJ) $(OBJ)/common/buf.o | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(addprefix $(OBJ)/driver/,plan.o sceneinfo.o util.o args.o opt.o) $(RECORD_OBJ) $(OBJ)/common/buf.o $(DRIVER_LIBS) $(LDLIBS)
$(BIN)/test_driver_farm: tests/unit/test_driver_farm.c tests/lib/*.h $(DRIVER_OBJ) | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(DRIVER_OBJ) $(DRIVER_LIBS) $(LDLIBS) -ldl $(NATIVE_LIBS)
$(BIN)/test_driver_log: tests/unit/test_driver_log.c tests/lib/*.h $(OBJ)/driver/povlog.o $(OBJ)/driver/sceneinfo.o $(OBJ)/common/buf.o | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(OBJ)/driver/povlog.o $(OBJ)/driver/sceneinfo.o $(OBJ)/common/buf.o $(LDLIBS)

$(OBJ)/driver $(OBJ)/common $(OBJ)/tablegen $(OBJ)/compositor $(OBJ)/tests $(BIN):
	mkdir -p $@

# Whether a table set is out of date is decided in one place, by content: iris's tables.c
# (tablegen's and raingen's binaries, data/, the options), for make tables and make render.
tables: $(BIN)/tablegen $(BIN)/raingen $(BIN)/iris
	@$(BIN)/iris --make-tables >/dev/null

# make render: iris, with make's variables as its options; iris picks the scene's table set
# (its sidecar SCENE.tables, or the default set for STEP), plans, renders and composites.
render: deps
	@$(MAKE) --no-print-directory all
	@exec $(BIN)/iris $(IRIS_ARGS)

# make movie: make render of an animation (FRAMES=...), then its frames as an MP4 (ffmpeg).
movie:
	@scripts/deps.sh movie
	@$(MAKE) --no-print-directory render MOVIE=1

figures: deps
	@$(MAKE) --no-print-directory all tables
	@scripts/figures.sh

test:
	@scripts/deps.sh test
	@$(MAKE) --no-print-directory all tables $(UNIT_TESTS) $(TEST_TOOLS) $(FUZZ_TARGETS:%=$(FUZZ)/fuzz_%)
	@$(MAKE) --no-print-directory SANITIZE=1 BUILD=build/san all $(SAN_TESTS)
	@$(MAKE) --no-print-directory SANITIZE=0 BUILD=build all   # valgrind needs plain builds
	@tests/run.sh test

check:
	@scripts/deps.sh test
	@$(MAKE) --no-print-directory all tables $(UNIT_TESTS) $(TEST_TOOLS)
	@tests/run.sh check

bench: all corpus
	@scripts/bench.sh

# make corpus: POV-Ray's own sample scenes (Debian's povray-examples) with rain added by one
# automatic wrapper, rendered by iris (scripts/corpus.sh; its table in build/corpus/).
corpus: all tables $(BIN)/deltae $(BIN)/bowcheck
	@scripts/corpus.sh

# the targets' names (tests/render/reliability.sh runs each briefly)
fuzz-targets:
	@echo $(FUZZ_TARGETS)

fuzz: deps $(FUZZ_TARGETS:%=$(FUZZ)/fuzz_%)
	@FUZZ=$(FUZZ) FUZZ_SECONDS=$(FUZZ_SECONDS) scripts/fuzz.sh $(FUZZ_TARGETS)

# ---- installing: GNU's directory variables, DESTDIR for staging (a package's tree) ----
# bin/iris; libexec/iris/ the programs iris runs; share/iris/ iris.inc (and its iris_internal.inc), data/, scenes/ and
# the default table set (tables/); the manual page; share/doc/iris/. The installed iris finds
# them from its own path (common/home.h): the tree can be moved whole.
PREFIX      ?= /usr/local
prefix      ?= $(PREFIX)
bindir      ?= $(prefix)/bin
libexecdir  ?= $(prefix)/libexec
datarootdir ?= $(prefix)/share
mandir      ?= $(datarootdir)/man
docdir      ?= $(datarootdir)/doc/iris
INSTALL     ?= install
LIBEXEC_PROGS = tablegen raingen compositor iris_exec
SHARE_DIR    = $(DESTDIR)$(datarootdir)/iris

# iris(1), from the option table (driver/opt.c) as --help is.
man: $(BUILD)/man/iris.1
$(BUILD)/man/iris.1: $(BIN)/iris
	@mkdir -p $(@D)
	$(BIN)/iris --man > $@.tmp && mv $@.tmp $@

# the default table set, made by the programs installed (their key: tables.c): BUILD/tables
install: all man
	@$(BIN)/iris --make-tables - - $(CURDIR)/$(BUILD) >/dev/null
	$(INSTALL) -d $(DESTDIR)$(bindir) $(DESTDIR)$(libexecdir)/iris $(SHARE_DIR)/data $(SHARE_DIR)/scenes \
	    $(SHARE_DIR)/tables $(DESTDIR)$(mandir)/man1 $(DESTDIR)$(docdir)
	$(INSTALL) -m 755 $(BIN)/iris $(DESTDIR)$(bindir)/iris
	$(INSTALL) -m 755 $(LIBEXEC_PROGS:%=$(BIN)/%) $(DESTDIR)$(libexecdir)/iris/
	$(INSTALL) -m 644 $(BIN)/iris_image_io.so $(DESTDIR)$(libexecdir)/iris/
	$(INSTALL) -m 755 scripts/movie.sh $(DESTDIR)$(libexecdir)/iris/
	$(INSTALL) -m 644 povinc/iris.inc povinc/iris_internal.inc $(SHARE_DIR)/
	$(INSTALL) -m 644 data/*.csv data/README.md $(SHARE_DIR)/data/
	$(INSTALL) -m 644 scenes/*.pov scenes/*.tables $(SHARE_DIR)/scenes/
	$(INSTALL) -m 644 $(BUILD)/tables/* $(BUILD)/tables/.tables-key $(SHARE_DIR)/tables/
	gzip -9n < $(BUILD)/man/iris.1 > $(DESTDIR)$(mandir)/man1/iris.1.gz
	$(INSTALL) -d $(DESTDIR)$(docdir)/docs/figures
	$(INSTALL) -m 644 README.md $(DESTDIR)$(docdir)/
	$(INSTALL) -m 644 docs/*.md docs/*.png $(DESTDIR)$(docdir)/docs/
	$(INSTALL) -m 644 docs/figures/*.png $(DESTDIR)$(docdir)/docs/figures/

uninstall:
	rm -f $(DESTDIR)$(bindir)/iris $(DESTDIR)$(mandir)/man1/iris.1.gz
	rm -rf $(DESTDIR)$(libexecdir)/iris $(SHARE_DIR) $(DESTDIR)$(docdir)

# make deb: a Debian package of the installed tree (scripts/deb.sh: dpkg-deb, its
# dependencies from dpkg-shlibdeps and the tools iris runs), build/iris_VERSION_ARCH.deb.
deb:
	@scripts/deps.sh deb
	@BUILD=$(BUILD) VERSION=$(IRIS_VERSION) scripts/deb.sh

clean:
	rm -rf build out
