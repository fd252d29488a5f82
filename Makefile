# Iris — physically based spectral rainbows for POV-Ray.
#
# Data flow: tablegen/ → build/tables/ (droplet tables, POV-Ray includes, df3 maps)
#            → POV-Ray band renders → compositor → out/.
#
#   make            build the tools            make test    every test (installs deps)
#   make tables     the default table set      make bench   speed figures
#   make clean      remove build/ and out/     make test SANITIZE=1   ASan + UBSan build

CC      ?= gcc
CFLAGS  ?= -O2
CFLAGS  += -std=c11 -Wall -Wextra -Werror -pthread
LDLIBS  += -lm -pthread
ifeq ($(SANITIZE),1)
CFLAGS  += -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1
LDFLAGS += -fsanitize=address,undefined
BUILD   ?= build/san
endif
BUILD   ?= build
BIN      = $(CURDIR)/$(BUILD)/bin
OBJ      = $(CURDIR)/$(BUILD)/obj
TABLES   = $(CURDIR)/$(BUILD)/tables
DATA_DIR = $(CURDIR)/data
export BIN TABLES

TABLEGEN_SRC = water fresnel buckets droplet bands options outdir tables
TABLEGEN_OBJ = $(TABLEGEN_SRC:%=$(OBJ)/tablegen/%.o)
UNIT_TESTS   = $(BIN)/test_tablegen
SHELL_TESTS  = tests/tablegen_cli.sh tests/pov_tables.sh

.PHONY: all tables test bench clean deps
all: $(BIN)/tablegen

deps:
	@scripts/deps.sh

$(OBJ)/tablegen/%.o: tablegen/%.c tablegen/*.h | $(OBJ)/tablegen
	$(CC) $(CFLAGS) -DIRIS_DATA_DIR='"$(DATA_DIR)"' -c -o $@ $<

$(BIN)/tablegen: $(TABLEGEN_OBJ) $(OBJ)/tablegen/main.o | $(BIN)
	$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)

$(BIN)/test_tablegen: tests/test_tablegen.c tests/*.h $(TABLEGEN_OBJ) | $(BIN)
	$(CC) $(CFLAGS) $(LDFLAGS) -o $@ $< $(TABLEGEN_OBJ) $(LDLIBS)

$(OBJ)/tablegen $(BIN):
	mkdir -p $@

tables: $(TABLES)/iris_bands.inc
$(TABLES)/iris_bands.inc: $(BIN)/tablegen
	$(BIN)/tablegen --out $(TABLES)

test: deps
	@$(MAKE) --no-print-directory all tables $(UNIT_TESTS)
	@tests/run.sh $(UNIT_TESTS) $(SHELL_TESTS)

bench: all
	@scripts/bench.sh

clean:
	rm -rf build out
