#!/bin/sh
# Self-test of tests/run.sh: feeds it fake unit-test binaries and fake
# dashboard scripts, one case at a time in a scratch tree, and checks the
# "N passed, N failed" line and the exit status against counts worked out
# by hand for each case.  Usage: sh tests/selftest-run.sh [RUN.SH]
run_sh=${1:-$(dirname "$0")/run.sh}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-selftest.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT INT TERM
bad=0

# a tmux that is only there for run.sh's `command -v tmux': the fake
# dashboard scripts never call it
mkdir -p "$tmp/bin"
printf '#!/bin/sh\nexit 0\n' >"$tmp/bin/tmux"
chmod +x "$tmp/bin/tmux"

# tree: a fresh scratch tree with run.sh and one REPL test, which passes
# (so each expected count below has one pass more than the case's own)
tree() {
	rm -rf "$tmp/top"
	mkdir -p "$tmp/top/tests/scripts" "$tmp/top/tests/tui" \
		"$tmp/top/tests/repl" "$tmp/top/scenarios" "$tmp/top/build/tests"
	cp "$run_sh" "$tmp/top/tests/run.sh"
	echo 'exit 0' >"$tmp/top/tests/repl/fine.sh"
}

# unit NAME BODY: a fake unit-test binary running the shell code BODY
unit() {
	printf '#!/bin/sh\n%s\n' "$2" >"$tmp/top/build/tests/$1"
	chmod +x "$tmp/top/build/tests/$1"
}

# repl NAME BODY: a fake REPL test script
repl() {
	printf '%s\n' "$2" >"$tmp/top/tests/repl/$1.sh"
}

# fuzz NAME: a fake fuzz replay binary that replays nothing and passes
fuzz() {
	mkdir -p "$tmp/top/build/fuzz-replay"
	printf '#!/bin/sh\necho "replayed $# inputs"\n' \
		>"$tmp/top/build/fuzz-replay/$1"
	chmod +x "$tmp/top/build/fuzz-replay/$1"
}

# has CASE PATTERN: the last run's log has a line matching PATTERN (grep
# -E): the test that failed is named
has() {
	if grep -qE "$2" "$tmp/log"; then
		echo "ok selftest-run: $1"
	else
		echo "FAIL selftest-run: $1: no line matching '$2' in"
		sed 's/^/    /' "$tmp/log"
		bad=1
	fi
}

# tui NAME BODY: a fake dashboard test script
tui() {
	printf '%s\n' "$2" >"$tmp/top/tests/tui/$1.sh"
}

# expect CASE PASSED FAILED: run run.sh on the tree; its last line must be
# "PASSED passed, FAILED failed" and it must exit 1 exactly when FAILED > 0
expect() {
	PATH=$tmp/bin:$PATH sh "$tmp/top/tests/run.sh" "$tmp/top/build" \
		>"$tmp/log" 2>&1
	rc=$?
	last=$(tail -1 "$tmp/log")
	want_rc=0
	[ "$3" -gt 0 ] && want_rc=1
	if [ "$last" = "$2 passed, $3 failed" ] && [ "$rc" -eq "$want_rc" ]; then
		echo "ok selftest-run: $1"
	else
		echo "FAIL selftest-run: $1: got \"$last\", exit $rc;" \
			"want \"$2 passed, $3 failed\", exit $want_rc"
		sed 's/^/    /' "$tmp/log"
		bad=1
	fi
}

summary='echo "[==========] 3 test(s) run."; echo "[  PASSED  ] 3 test(s)."'

tree
unit test_good "$summary"
expect "a cmocka binary with 3 cases passing" 4 0

tree
unit test_bad 'echo "[==========] 3 test(s) run."
echo "[  PASSED  ] 1 test(s)."
echo "[  FAILED  ] 2 test(s), listed below:"
exit 2'
expect "a cmocka binary with 2 of 3 cases failing" 2 2

tree
unit test_silent 'exit 0'
expect "a binary that prints nothing and exits 0" 1 1

tree
unit test_early 'echo "[ RUN      ] first_case"; exit 0'
expect "a binary that stops before the summary with exit 0" 1 1

tree
unit test_crash 'echo "[ RUN      ] first_case"; kill -SEGV $$'
expect "a binary killed by a signal before the summary" 1 1

tree
unit test_exit "$summary; exit 3"
expect "a summary of passes, then exit status 3" 4 1

tree
tui good 'echo "ok tui one"; echo "ok tui two"; exit 0'
expect "a dashboard script with two passes" 3 0

tree
tui onefail 'echo "ok tui one"; echo "FAIL tui two"; exit 1'
expect "a dashboard script with one FAIL line counts it once" 2 1

tree
tui twofail 'echo "FAIL tui one"; echo "FAIL tui two"; exit 1'
expect "a dashboard script with two FAIL lines" 1 2

tree
tui quietfail 'echo "ok tui one"; exit 3'
expect "a dashboard script exiting 3 without a FAIL line" 2 1

tree
tui empty 'exit 0'
expect "a dashboard script with no result" 1 1

tree
unit test_good "$summary"
unit test_silent 'exit 0'
tui onefail 'echo "ok tui one"; echo "FAIL tui two"; exit 1'
tui good 'echo "ok tui three"; exit 0'
expect "units and dashboard scripts together" 6 2

# Time limits, set short here (run.sh's are minutes): a test that hangs
# fails with its name and the limit, and the rest of the suite still runs.
export AIRSTART_TEST_TIMEOUT=1 AIRSTART_TMUX_TIMEOUT=1

tree
unit test_good "$summary"
unit test_hang 'echo "[ RUN      ] first_case"; sleep 600'
expect "a unit binary that hangs fails, the others run" 4 1
has "a unit binary that hangs fails by name" \
	'^FAIL test_hang \(1 of 1 failed; timed out after 1 s\)$'

tree
unit test_deaf "$summary"'
trap "" TERM; sleep 600'
expect "a unit binary that ignores the TERM is killed and fails" 4 1
has "a unit binary that ignores the TERM fails by name" \
	'^FAIL test_deaf .*timed out after 1 s'

tree
tui hang 'echo "ok tui one"; sleep 600'
expect "a dashboard script that hangs: its passes count, the hang fails" 2 1
has "a dashboard script that hangs fails by name" \
	'^FAIL tui/hang: timed out after 1 s$'

tree
repl hang 'sleep 600'
expect "a REPL test that hangs fails" 1 1
has "a REPL test that hangs fails by name" \
	'^FAIL repl/hang \(timed out after 1 s\)$'
unset AIRSTART_TEST_TIMEOUT AIRSTART_TMUX_TIMEOUT

# A fuzz target with no finding kept and no seed replays nothing: skipped,
# not a pass.
tree
fuzz units
expect "a fuzz target with nothing kept is not a pass" 1 0
has "a fuzz target with nothing kept says it is skipped" \
	'^skip fuzz-regress/units \(nothing kept\)$'

tree
fuzz units
mkdir -p "$tmp/top/tests/fuzz-regress/units"
echo x >"$tmp/top/tests/fuzz-regress/units/crash-1"
expect "a fuzz target with a finding kept passes when it replays" 2 0

exit $bad
