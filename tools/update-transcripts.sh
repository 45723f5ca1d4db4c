#!/bin/sh
# Rewrite the golden transcripts of tests/scripts (NAME.out, and NAME.err
# where one exists or stderr is not empty) from the binary, for a change
# that moves the model's numbers on purpose.  Read `git diff tests/scripts'
# afterwards: every changed line must be one the change meant to move.
# Usage: sh tools/update-transcripts.sh [BUILD] [NAME ...]
build=${1:-build}
[ $# -gt 0 ] && shift
top=$(cd "$(dirname "$0")/.." && pwd) || exit 2
case $build in /*) ;; *) build=$top/$build ;; esac
cd "$top/tests/scripts" || exit 2
if [ $# -eq 0 ]; then
	set -- $(ls *.air | sed 's/\.air$//')
fi
for name in "$@"; do
	set --
	[ -f "$name.args" ] && eval "set -- $(cat "$name.args")"
	input=/dev/null
	[ -f "$name.stdin" ] && input=$name.stdin
	LC_ALL=C "$build/airstart" -q "$@" -f "$name.air" <"$input" \
		>"$name.out" 2>"$name.err.new"
	if [ -s "$name.err.new" ] || [ -f "$name.err" ]; then
		mv "$name.err.new" "$name.err"
	else
		rm -f "$name.err.new"
	fi
done
