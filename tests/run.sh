#!/bin/sh
# The test suite: every unit-test binary in BUILD/tests, every script
# transcript in tests/scripts, then the REPL tests in tests/repl, then the
# fuzz targets' kept findings (tests/fuzz-regress).
# Usage: sh tests/run.sh BUILD
#
# A script test NAME.air comes with NAME.out (stdout, exact), optionally
# NAME.err (stderr, exact; without it stderr must be empty), NAME.status
# (exit status, default 0), NAME.args (extra options, shell words, placed
# before -f) and NAME.stdin (fed to stdin; default /dev/null).  Each runs as
#   airstart -q [ARGS] -f NAME.air
# from inside tests/scripts with LC_ALL=C.  Prints one line per test and
# ends with "N passed, N failed"; exits 1 when anything failed.  A test
# that could not run here (tmux missing, a fuzz target with nothing to
# replay) prints "skip ..." and counts as neither; their number comes on
# the line before the last.
#
# Every test runs under a time limit (coreutils timeout, on the test's
# whole process group), so a test that hangs FAILs with its name instead of
# holding CI to its own limit: a unit binary, a script or a fuzz replay
# AIRSTART_TEST_TIMEOUT seconds (default 240), a dashboard or REPL test
# under tmux AIRSTART_TMUX_TIMEOUT (default 300).  Generous: the slowest
# unit binary (test_property) takes 16 s alone, 59 s on two cores under a
# load of 7, 15 s under the sanitizers.

build=${1:-build}
top=$(cd "$(dirname "$0")/.." && pwd) || exit 2
# under SAN=1: system libraries' process-lifetime caches are no leak of
# ours (tests/lsan.supp says which); ignored by a build without LSan
export LSAN_OPTIONS="suppressions=$top/tests/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
case $build in
/*) ;;
*) build=$top/$build ;;
esac
airstart=$build/airstart
passed=0
failed=0
skipped=0
limit=${AIRSTART_TEST_TIMEOUT:-240}
tmux_limit=${AIRSTART_TMUX_TIMEOUT:-300}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-test.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM

# limited SECONDS CMD...: CMD under the time limit.  Its status is CMD's,
# or 124 when the limit ended it (137 when it ignored the TERM and was
# killed 10 s later).  Without timeout (not coreutils) tests run unlimited.
if command -v timeout >/dev/null 2>&1; then
	limited() {
		timeout -k 10 "$@"
	}
else
	limited() {
		shift
		"$@"
	}
fi

# timed_out STATUS: did the limit end the test?
timed_out() {
	[ "$1" -eq 124 ] || [ "$1" -eq 137 ]
}

# Unit tests, all cmocka: count cmocka's cases.  A binary that ends
# without cmocka's "[  PASSED  ]" summary line did not run its cases to the
# end (it crashed, exited early or is not a cmocka test), so it fails even
# with exit status 0.
for t in "$build"/tests/test_*; do
	[ -x "$t" ] || continue
	name=$(basename "$t")
	limited "$limit" "$t" >"$tmp/unit.out" 2>&1
	rc=$?
	p=$(sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' "$tmp/unit.out" | tail -1)
	f=$(sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' "$tmp/unit.out" | tail -1)
	why=""
	if timed_out "$rc"; then
		why="timed out after $limit s"
		p=${p:-0}
		f=${f:-0}
		[ "$f" -eq 0 ] && f=1
	elif [ -z "$p" ]; then
		why="no cmocka summary, exit status $rc"
		p=0
	elif [ "$rc" -ne 0 ] && [ -z "$f" ]; then
		why="exit status $rc"
	fi
	f=${f:-0}
	[ -n "$why" ] && [ "$f" -eq 0 ] && f=1
	passed=$((passed + p))
	failed=$((failed + f))
	if [ "$f" -eq 0 ]; then
		echo "ok $name ($p)"
	else
		echo "FAIL $name ($f of $((p + f)) failed${why:+; $why})"
		sed 's/^/    /' "$tmp/unit.out"
	fi
done

# Script tests.
cd "$top/tests/scripts" || exit 2
for air in *.air; do
	[ -f "$air" ] || continue
	name=${air%.air}
	want_status=0
	[ -f "$name.status" ] && want_status=$(cat "$name.status")
	set --
	[ -f "$name.args" ] && eval "set -- $(cat "$name.args")"
	input=/dev/null
	[ -f "$name.stdin" ] && input=$name.stdin
	LC_ALL=C limited "$limit" "$airstart" -q "$@" -f "$air" <"$input" \
		>"$tmp/out" 2>"$tmp/err"
	status=$?
	ok=1
	msg=""
	if timed_out "$status"; then
		ok=0
		msg="    timed out after $limit s
"
	fi
	if [ -f "$name.out" ]; then
		diff -u "$name.out" "$tmp/out" >"$tmp/diff.out" || ok=0
	else
		ok=0
		msg="$msg    missing $name.out
"
	fi
	if [ -f "$name.err" ]; then
		diff -u "$name.err" "$tmp/err" >"$tmp/diff.err" || ok=0
	else
		: >"$tmp/empty"
		diff -u "$tmp/empty" "$tmp/err" >"$tmp/diff.err" || ok=0
	fi
	if [ "$status" != "$want_status" ]; then
		ok=0
		msg="$msg    exit status $status, expected $want_status
"
	fi
	if [ $ok -eq 1 ]; then
		echo "ok $name"
		passed=$((passed + 1))
	else
		echo "FAIL $name"
		printf '%s' "$msg"
		cat "$tmp/diff.out" "$tmp/diff.err" 2>/dev/null | sed 's/^/    /'
		failed=$((failed + 1))
	fi
	rm -f "$tmp/diff.out" "$tmp/diff.err"
done

# Shipped scenario scripts (validation runs, thesis tests) check themselves
# with expect: each must exit 0.
cd "$top/scenarios" || exit 2
for air in *.air; do
	[ -f "$air" ] || continue
	LC_ALL=C limited "$limit" "$airstart" -q -f "$air" >"$tmp/out" \
		2>"$tmp/err"
	rc=$?
	if [ "$rc" -eq 0 ]; then
		echo "ok scenarios/$air"
		passed=$((passed + 1))
	elif timed_out "$rc"; then
		echo "FAIL scenarios/$air (timed out after $limit s)"
		failed=$((failed + 1))
	else
		echo "FAIL scenarios/$air (exit status $rc)"
		sed 's/^/    /' "$tmp/err"
		failed=$((failed + 1))
	fi
done

# Shipped exercises (scenarios/exercises/*.air) play their scripted correct
# run and check their score with expect: each must exit 0.  They run in the
# scratch folder, where their results file goes.
for air in "$top"/scenarios/exercises/*.air; do
	[ -f "$air" ] || continue
	name=exercises/$(basename "$air")
	(cd "$tmp" && LC_ALL=C limited "$limit" "$airstart" -q -f "$air" \
	    >"$tmp/out" 2>"$tmp/err")
	rc=$?
	if [ "$rc" -eq 0 ] && grep -q '^score: ' "$tmp/out"; then
		echo "ok scenarios/$name"
		passed=$((passed + 1))
	else
		timed_out "$rc" && echo "    timed out after $limit s" >>"$tmp/err"
		echo "FAIL scenarios/$name"
		sed 's/^/    /' "$tmp/err"
		failed=$((failed + 1))
	fi
done

# Dashboard tests: each tests/tui/*.sh drives the binary in tmux, prints
# "ok tui ..." / "FAIL tui ..." lines and exits 0 when all passed.  Each
# line counts once; a script that fails without a FAIL line, or prints no
# result at all, counts one failure more.
if command -v tmux >/dev/null 2>&1; then
	for t in "$top"/tests/tui/*.sh; do
		[ -f "$t" ] || continue
		name=$(basename "$t" .sh)
		case $name in lib | lib-*) continue ;; esac   # sourced, not tests
		limited "$tmux_limit" sh "$t" "$airstart" >"$tmp/tui.out" 2>&1
		rc=$?
		cat "$tmp/tui.out"
		p=$(grep -c '^ok ' "$tmp/tui.out")
		f=$(grep -c '^FAIL ' "$tmp/tui.out")
		if timed_out "$rc"; then
			# what it printed before it hung counts; the hang fails
			echo "FAIL tui/$name: timed out after $tmux_limit s"
			f=$((f + 1))
		elif [ "$f" -eq 0 ] && [ "$rc" -ne 0 ]; then
			echo "FAIL tui/$name: exit status $rc"
			f=1
		elif [ "$f" -eq 0 ] && [ "$p" -eq 0 ]; then
			echo "FAIL tui/$name: no test result"
			f=1
		fi
		passed=$((passed + p))
		failed=$((failed + f))
	done
else
	echo "skip tui: tmux is not installed"
	skipped=$((skipped + 1))
fi

# REPL tests (tests/repl/*.sh): the real binary at a terminal under tmux,
# or fed through a FIFO; then the browser tests (tests/browser/*.sh, the
# HTML report in headless Chromium), each given the binary in $airstart.
# Exit 0 passes, 77 skips (tmux or chromium missing), else fails.
for t in "$top"/tests/repl/*.sh "$top"/tests/browser/*.sh; do
	[ -f "$t" ] || continue
	name=$(basename "$(dirname "$t")")/$(basename "$t" .sh)
	case $name in */lib | */lib-*) continue ;; esac   # sourced, not tests
	airstart=$airstart limited "$tmux_limit" sh "$t" >"$tmp/repl.out" 2>&1
	rc=$?
	if [ "$rc" -eq 0 ]; then
		echo "ok $name"
		passed=$((passed + 1))
	elif timed_out "$rc"; then
		echo "FAIL $name (timed out after $tmux_limit s)"
		sed 's/^/    /' "$tmp/repl.out"
		failed=$((failed + 1))
	elif [ "$rc" -eq 77 ]; then
		echo "skip $name: $(head -1 "$tmp/repl.out")"
		skipped=$((skipped + 1))
	else
		echo "FAIL $name"
		sed 's/^/    /' "$tmp/repl.out"
		failed=$((failed + 1))
	fi
done

# Fuzz regressions: each fuzz target (fuzz/fuzz_NAME.c), built without
# libFuzzer as BUILD/fuzz-replay/NAME, is fed the inputs its fuzzing found
# once (tests/fuzz-regress/NAME/, fixed since) and the seeds it starts
# from; it aborts or crashes on a finding that came back.
for t in "$build"/fuzz-replay/*; do
	[ -x "$t" ] || continue
	name=$(basename "$t")
	set -- "$top/tests/fuzz-regress/$name"
	[ -d "$1" ] || set --
	case $name in
	scenario) set -- "$@" "$top/scenarios/c26-33l9.ini" "$top/tests/scripts/designs" ;;
	catalogue) set -- "$@" "$top/scenarios/starter-catalogue.csv" ;;
	script) set -- "$@" "$top/scenarios/validation-24.9bar.air" ;;
	esac
	# a target with no finding kept and no seed has nothing to replay:
	# it tested nothing, so it is skipped, not passed
	if [ $# -eq 0 ]; then
		echo "skip fuzz-regress/$name (nothing kept)"
		skipped=$((skipped + 1))
		continue
	fi
	(cd "$tmp" && limited "$limit" "$t" "$@") >"$tmp/fz.out" 2>&1
	rc=$?
	if [ "$rc" -eq 0 ]; then
		echo "ok fuzz-regress/$name ($(sed -n 's/^replayed //p' "$tmp/fz.out"))"
		passed=$((passed + 1))
	elif timed_out "$rc"; then
		echo "FAIL fuzz-regress/$name (timed out after $limit s)"
		failed=$((failed + 1))
	else
		echo "FAIL fuzz-regress/$name"
		tail -n 30 "$tmp/fz.out" | sed 's/^/    /'
		failed=$((failed + 1))
	fi
done

# the last line stays "N passed, N failed" (tools/ci-fresh-build.sh reads it)
[ "$skipped" -gt 0 ] && echo "$skipped skipped (counted neither passed nor failed)"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
