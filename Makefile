# airstart - build, test, bench, install.
#
#   make            build build/airstart and build/libairstart.a
#   make run        build, then start airstart on the built-in scenario
#   make test       build and run the whole test suite (unit + scripts)
#   make bench      speed and accuracy of the engine (never part of test)
#   make calibrate  the starter catalogue against the thesis's targets
#   make memcheck   airstart under valgrind: no leak, no error (CI, after test)
#   make deps       check the Debian packages (installs them when root)
#   make fuzz       run each libFuzzer target FUZZ_S seconds (default 60),
#                   built with clang under ASan and UBSan in build-fuzz/
#   make install    PREFIX=/usr/local DESTDIR=
#   SAN=1           AddressSanitizer + UBSan build in build-san/
#   CLANG=1         the same build with clang in build-clang/ (CI builds
#                   it for clang's warnings: `make CLANG=1 all unit')
#   WERROR=1        warnings are errors (CI)

PREFIX ?= /usr/local
DESTDIR ?=
CC ?= cc
PKG_CONFIG ?= pkg-config

# (python3: the REPL tests craft files and fake servers with it)
DEB_PACKAGES = build-essential pkg-config libinih-dev libcmocka-dev \
               libedit-dev libncurses-dev mandoc tmux libxml2-utils python3 \
               librsvg2-dev
# only the targets that use them ask for these (CI installs every one), so
# that building and testing airstart needs no compiler besides gcc
MEMCHECK_PACKAGES = valgrind
BROWSER_PACKAGES = chromium
# the suite's real Slurm (tests/repl/slurm.sh, skipped without them here,
# required under CI) and its pandas reading of every study's CSV
# (tests/repl/csv_check.py, the csv module alone without it): .ci/run
# installs them
SUITE_EXTRA_PACKAGES = slurm-wlm munge python3-pandas
FUZZ_PACKAGES = clang libclang-rt-14-dev

ifeq ($(SAN),1)
B = build-san
SANFLAGS = -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
else ifeq ($(FUZZ),1)
# `make fuzz' builds here: every object carries libFuzzer's coverage
# counters (fuzzer-no-link); only the targets link libFuzzer's main
B = build-fuzz
CC = clang
OPT = -O1
SANFLAGS = -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
else ifeq ($(CLANG),1)
# the warnings of both compilers hold the code (DESIGN: clean with gcc and
# clang); clang's -Wformat-nonliteral, for one, is gcc's only at -Wformat=2
B = build-clang
CC = clang
SANFLAGS =
else
B = build
SANFLAGS =
endif

WARN = -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes \
       -Wmissing-prototypes -Wformat=2 -Wcast-qual -Wpointer-arith \
       -Wundef -Wvla
ifeq ($(WERROR),1)
WARN += -Werror
endif

OPT ?= -O2
CPPFLAGS += -Iinclude -Isrc -D_XOPEN_SOURCE=700
CFLAGS ?= $(OPT) -g
CFLAGS += -std=c11 $(WARN) $(SANFLAGS) -pthread -MMD -MP
LDFLAGS += $(SANFLAGS) -pthread

# The libraries' flags come from pkg-config through $(B)/config.mk, which
# is written after `make deps' (an order-only prerequisite) and included:
# make writes it, then reads the Makefile again.  Asking pkg-config while
# the Makefile is first read would, on a fresh machine, ask it before deps
# has installed anything and give empty flags.  It is `include', not
# `-include': make ignores a failed attempt to write a `-include'd file, and
# would go on to build with no flags after deps had failed.  Goals that
# need no flags skip it, so that `make clean' or `make deps' alone work
# before the packages are there.
NO_CONFIG_GOALS = clean deps check-layering fuzz
ifneq ($(or $(filter-out $(NO_CONFIG_GOALS),$(MAKECMDGOALS)),$(if $(MAKECMDGOALS),,all)),)
include $(B)/config.mk
ifneq ($(strip $(CONFIG_MISSING_DEB)),)
# asked again on the next make, once the packages are in
$(shell rm -f $(B)/config.mk)
$(error pkg-config finds no $(strip $(CONFIG_MISSING_PC)); install with: sudo apt-get install -y $(strip $(CONFIG_MISSING_DEB)))
endif
endif
LIB_LIBS += -lm
# plot --png/--pdf link librsvg (and cairo) into the front end
APP_LIBS += $(RSVG_LIBS)

VERSION := 0.1.0

LIB_SRC := $(wildcard src/model/*.c src/control/*.c src/sim/*.c)
# src/plot is a pure plotting library (data in, text or SVG out) that the
# front end links; the engine library never sees it
PLOT_SRC := $(wildcard src/plot/*.c)
# src/view is the curses-free view layer (the panel's snapshot, the trend
# buffers, the starts-left estimate, the lamps) that both the command
# language's trainee server (src/cli) and the dashboard (src/tui) read
VIEW_SRC := $(wildcard src/view/*.c)
APP_SRC := $(wildcard src/cli/*.c src/tui/*.c) $(VIEW_SRC) $(PLOT_SRC) src/main.c
UNIT_SRC := $(wildcard tests/unit/test_*.c)

LIB_OBJ := $(LIB_SRC:%.c=$(B)/%.o) $(B)/gen/embedded.o
APP_OBJ := $(APP_SRC:%.c=$(B)/%.o)
PLOT_OBJ := $(PLOT_SRC:%.c=$(B)/%.o)
VIEW_OBJ := $(VIEW_SRC:%.c=$(B)/%.o)
UNIT_BIN := $(UNIT_SRC:tests/unit/%.c=$(B)/tests/%)

EMBED := scenarios/c26-33l9.ini scenarios/starter-catalogue.csv

.PHONY: all run test test-browser unit scripts bench calibrate deps deps-suite install clean check-layering man lint-man \
	memcheck fuzz fuzz-run fuzz-build check-long

all: $(B)/airstart $(B)/airstart.1

$(B)/config.mk: Makefile tools/config.sh | deps
	@mkdir -p $(@D)
	sh tools/config.sh "$(PKG_CONFIG)" > $@.tmp && mv $@.tmp $@

$(B)/libairstart.a: $(LIB_OBJ)
	@mkdir -p $(@D)
	$(AR) rcs $@ $^

$(B)/airstart: $(APP_OBJ) $(B)/libairstart.a
	$(CC) $(LDFLAGS) -o $@ $(APP_OBJ) $(B)/libairstart.a $(APP_LIBS) $(TUI_LIBS) $(LIB_LIBS)

$(B)/%.o: %.c
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -DAS_VERSION='"$(VERSION)"' $(CFLAGS) $(LIB_CFLAGS) -c -o $@ $<

# front-end objects see the libedit headers; the library's never do
$(B)/src/cli/%.o $(B)/src/main.o: CFLAGS += $(APP_CFLAGS)
# glib's and cairo's headers as system headers: their warnings are not ours
$(B)/src/cli/plot-raster.o: CFLAGS += $(patsubst -I%,-isystem %,$(RSVG_CFLAGS))

# The nominal scenario and its catalogue are compiled in so that `airstart'
# with no arguments is ready to start; tools/embed.sh turns them into C.
$(B)/gen/embedded.c: tools/embed.sh $(EMBED)
	@mkdir -p $(@D)
	sh tools/embed.sh $(EMBED) > $@

# the files are longer than the 4095 characters C11 promises for a literal;
# gcc and clang take any length
$(B)/gen/embedded.o: $(B)/gen/embedded.c
	$(CC) $(CPPFLAGS) $(CFLAGS) -Wno-overlength-strings -c -o $@ $<

$(B)/tests/%: tests/unit/%.c $(B)/libairstart.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(TEST_CFLAGS) -o $@ $< $(B)/libairstart.a \
		$(LDFLAGS) $(LIB_LIBS) $(TEST_LIBS)

# The plot tests link the plotting library alone (and the engine library
# for the tests that make their data from a start).
PLOT_TEST_BIN := $(filter-out $(B)/tests/test_plot_cli,$(filter $(B)/tests/test_plot%,$(UNIT_BIN)))
$(PLOT_TEST_BIN): $(B)/tests/%: tests/unit/%.c $(PLOT_OBJ) $(B)/libairstart.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(TEST_CFLAGS) -o $@ $< $(PLOT_OBJ) \
		$(B)/libairstart.a $(LDFLAGS) $(LIB_LIBS) $(TEST_LIBS)

# The command language's objects (src/cli, the view layer and the plotting
# library: not main.o, not the dashboard, so no curses), for the tests and
# fuzz targets that link them:
# set before the first rule that names them, as a rule's prerequisites
# are read when the rule is (a test binary would not be linked again
# after a change to one of them).
FRONT_OBJ = $(filter-out $(B)/src/main.o $(B)/src/tui/%,$(APP_OBJ))

# The figures `plot' builds and the pieces of the report page are tested
# on a session's data, through the front end's objects, as completion is.
$(B)/tests/test_plot_cli $(B)/tests/test_report_html $(B)/tests/test_registry \
$(B)/tests/test_runs $(B)/tests/test_front $(B)/tests/test_session_value \
$(B)/tests/test_rules_fmt $(B)/tests/test_share_uid \
$(B)/tests/test_share_decode $(B)/tests/test_answers $(B)/tests/test_csv_put \
$(B)/tests/test_bk_event: $(B)/tests/%: tests/unit/%.c $(FRONT_OBJ) $(B)/libairstart.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(TEST_CFLAGS) -o $@ $< $(FRONT_OBJ) \
		$(B)/libairstart.a $(LDFLAGS) $(APP_LIBS) $(LIB_LIBS) $(TEST_LIBS)

# Completion is tested through the function libedit calls, so this test
# links the front end's objects (all but main.o) as well as the library.
$(B)/tests/test_complete: tests/unit/test_complete.c $(FRONT_OBJ) $(B)/libairstart.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(TEST_CFLAGS) -o $@ $< $(FRONT_OBJ) \
		$(B)/libairstart.a $(LDFLAGS) $(APP_LIBS) $(LIB_LIBS) $(TEST_LIBS)

# The gauge test links the dashboard's widgets (not its loop, which needs
# the command language) and the view layer they lay out.
TUI_WIDGET_OBJ := $(filter-out $(B)/src/tui/dash%,$(filter $(B)/src/tui/%,$(APP_OBJ)))
$(B)/src/tui/%.o: CFLAGS += $(TUI_CFLAGS)

$(B)/tests/test_gauge: tests/unit/test_gauge.c $(TUI_WIDGET_OBJ) $(VIEW_OBJ) $(B)/libairstart.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(TEST_CFLAGS) -o $@ $< $(TUI_WIDGET_OBJ) $(VIEW_OBJ) \
		$(B)/libairstart.a $(LDFLAGS) $(TUI_LIBS) $(LIB_LIBS) $(TEST_LIBS)

# The plant view's snapshot (the view layer, no curses) on the library.
$(B)/tests/test_plant_snap: tests/unit/test_plant_snap.c $(VIEW_OBJ) $(B)/libairstart.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(TEST_CFLAGS) -o $@ $< $(VIEW_OBJ) \
		$(B)/libairstart.a $(LDFLAGS) $(LIB_LIBS) $(TEST_LIBS)

# The man page's parameter list is generated from the parameter table.
$(B)/gen-man-params: tools/gen-man-params.c $(B)/libairstart.a
	$(CC) $(CPPFLAGS) $(CFLAGS) -o $@ $< $(B)/libairstart.a $(LDFLAGS) $(LIB_LIBS)

$(B)/airstart.1: man/airstart.1.in $(B)/gen-man-params
	$(B)/gen-man-params man/airstart.1.in > $@.tmp && mv $@.tmp $@

man: $(B)/airstart.1

lint-man: $(B)/airstart.1
	mandoc -Tlint -W warning $(B)/airstart.1

run: all
	./$(B)/airstart

# Fuzzing (README, "Fuzzing").  fuzz/fuzz_NAME.c is one target each; with
# FUZZ=1 they link libFuzzer in build-fuzz/fuzz/, otherwise replay_main.c
# in $(B)/fuzz-replay/, which `make test' runs on the findings kept under
# tests/fuzz-regress/NAME/.  The dictionary comes from the program's tables
# (fuzz/gen_dict.c), the seeds from scenarios/ and tests/
# (tools/fuzz-corpus.sh).
FUZZ_S ?= 60
# empty: a seed of libFuzzer's own each run; N: the same mutations each run
# (CI's short step, tools/fuzz-run.sh)
FUZZ_SEED ?=
FUZZ_TARGETS := scenario catalogue units cmdline script frame share_line \
	journal shard exercise snap
FUZZ_COMMON_OBJ := $(B)/fuzz/fuzz_util.o
FUZZ_BIN := $(FUZZ_TARGETS:%=$(B)/fuzz/fuzz_%)
FUZZ_REPLAY_BIN := $(FUZZ_TARGETS:%=$(B)/fuzz-replay/%)

$(B)/fuzz/%.o: CFLAGS += $(APP_CFLAGS)

$(FUZZ_BIN): $(B)/fuzz/fuzz_%: $(B)/fuzz/fuzz_%.o $(FUZZ_COMMON_OBJ) $(FRONT_OBJ) $(B)/libairstart.a
	$(CC) $(LDFLAGS) -fsanitize=fuzzer -o $@ $^ $(APP_LIBS) $(LIB_LIBS)

$(FUZZ_REPLAY_BIN): $(B)/fuzz-replay/%: $(B)/fuzz/fuzz_%.o $(B)/fuzz/replay_main.o $(FUZZ_COMMON_OBJ) $(FRONT_OBJ) $(B)/libairstart.a
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $^ $(APP_LIBS) $(LIB_LIBS)

$(B)/fuzz/gen-dict: $(B)/fuzz/gen_dict.o $(FRONT_OBJ) $(B)/libairstart.a
	$(CC) $(LDFLAGS) -o $@ $^ $(APP_LIBS) $(LIB_LIBS)

# what a real session sends a trainee, to files: the frame target's seeds
# and the crafted-server test's frames (tests/repl/join-bad-frame.sh)
$(B)/fuzz/gen-frames: $(B)/fuzz/gen_frames.o $(FRONT_OBJ) $(B)/libairstart.a
	$(CC) $(LDFLAGS) -o $@ $^ $(APP_LIBS) $(LIB_LIBS)

$(B)/airstart.dict: fuzz/syntax.dict $(B)/fuzz/gen-dict
	{ cat fuzz/syntax.dict && ASAN_OPTIONS=detect_leaks=0 $(B)/fuzz/gen-dict; } > $@.tmp && mv $@.tmp $@

fuzz-build: $(FUZZ_BIN) $(B)/airstart.dict $(B)/fuzz/gen-frames

# a sub-make, so that build-fuzz has its own flags and config.mk; the
# build in FUZZ_JOBS jobs even under a plain `make fuzz' (a first build
# with clang's sanitizers is most of a short run), the targets one by one
FUZZ_JOBS ?= 2
fuzz:
	@sh tools/deps.sh $(FUZZ_PACKAGES)
	@$(MAKE) --no-print-directory FUZZ=1 -j$(FUZZ_JOBS) fuzz-build
	@$(MAKE) --no-print-directory FUZZ=1 fuzz-run

fuzz-run: fuzz-build
	sh tools/fuzz-corpus.sh $(B)/corpus $(FUZZ_TARGETS)
	FUZZ_SEED=$(FUZZ_SEED) sh tools/fuzz-run.sh $(B) $(FUZZ_S) $(FUZZ_TARGETS)

unit: $(UNIT_BIN)

# deps has run already, to write $(B)/config.mk
# (the fuzz dictionary's generator is built too: it reads the program's
# tables, and would otherwise break unseen until the next make fuzz)
test: all unit check-layering $(FUZZ_REPLAY_BIN) $(B)/fuzz/gen-dict $(B)/fuzz/gen-frames
	sh tests/selftest-run.sh
	sh tests/run.sh $(B)

# The HTML report in a real browser (tests/browser/report.sh): headless
# Chromium must load it without a console message, lay out every figure
# and fit 1280 px; its screenshots go to $(B)/report-1280*.png.  `make test'
# runs it too where chromium is installed (CI=true: it must be).
test-browser: all
	@sh tools/deps.sh $(BROWSER_PACKAGES)
	sh tests/browser/report.sh $(B)/airstart

# A REPL session through a pipe, a script, a campaign, a compare, a sweep
# on two threads and a dashboard session under tmux, each under valgrind's
# memcheck; one line per job with its error count and lost bytes.
memcheck: all
	@sh tools/deps.sh $(MEMCHECK_PACKAGES)
	sh tools/memcheck.sh $(B)/airstart

# What the suite uses where it is installed (a real Slurm, pandas)
deps-suite:
	@sh tools/deps.sh $(SUITE_EXTRA_PACKAGES)

# The randomized property test at length (README, "Invariants"): the
# normal test run draws 1000 scenarios, this 100000 (about a quarter of an
# hour on one core); SEED=N draws another set.
SEED ?= 11
check-long: $(B)/tests/test_property
	./$(B)/tests/test_property 100000 $(SEED)

bench: all $(B)/bench $(B)/bench_plot
	./$(B)/bench
	./$(B)/bench_plot
	sh tools/bench-lesson.sh $(B)/airstart
	sh tools/bench-dash.sh $(B)/airstart

# The starter catalogue's generator and calibration (README, "Calibration"):
#   make calibrate ARGS='free_rpm=185 tank.volume=0.5'
#   build/gen-catalogue > scenarios/starter-catalogue.csv
calibrate: $(B)/calibrate
	./$(B)/calibrate $(ARGS)

$(B)/calibrate $(B)/gen-catalogue: $(B)/%: tools/%.c tools/starter_model.h $(B)/libairstart.a
	$(CC) $(CPPFLAGS) $(CFLAGS) -o $@ $< $(B)/libairstart.a $(LDFLAGS) $(LIB_LIBS)

# plot hist and cdf of 10^5 starts, through the front end's objects
$(B)/bench_plot: tools/bench_plot.c $(FRONT_OBJ) $(B)/libairstart.a
	$(CC) $(CPPFLAGS) $(CFLAGS) $(APP_CFLAGS) -o $@ $< $(FRONT_OBJ) \
		$(B)/libairstart.a $(LDFLAGS) $(APP_LIBS) $(LIB_LIBS)

$(B)/bench: tools/bench.c tools/bench_plant.c tools/bench.h $(B)/libairstart.a
	$(CC) $(CPPFLAGS) -I. $(CFLAGS) -o $@ tools/bench.c tools/bench_plant.c \
		$(B)/libairstart.a $(LDFLAGS) $(LIB_LIBS)

deps:
	@sh tools/deps.sh $(DEB_PACKAGES) $(if $(filter 1,$(CLANG)),clang)

# The engine library must stay free of terminal code and process exits.
check-layering:
	@sh tools/check-layering.sh

install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/man/man1 \
		$(DESTDIR)$(PREFIX)/share/airstart/scenarios
	install -m 755 $(B)/airstart $(DESTDIR)$(PREFIX)/bin/airstart
	install -m 644 $(B)/airstart.1 $(DESTDIR)$(PREFIX)/share/man/man1/airstart.1
	install -m 644 scenarios/* $(DESTDIR)$(PREFIX)/share/airstart/scenarios/

clean:
	rm -rf build build-san build-fuzz build-clang

-include $(shell find $(B) -name '*.d' 2>/dev/null)
