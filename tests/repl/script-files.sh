#!/bin/sh
# A script that cannot be run is an input error, exit 2, with a message
# naming it, whichever way it was given (-f FILE, the FILE.air operand,
# `source' inside -c); a directory is named as one.  Needs no terminal.
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-files.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT INT TERM
bad=0

# try WANT_STATUS REGEX ARGS...: run airstart, check its status and stderr
# (REGEX empty: stderr must be empty)
try() {
	want=$1 re=$2
	shift 2
	"$airstart" "$@" </dev/null >"$tmp/out" 2>"$tmp/err"
	rc=$?
	if [ "$rc" != "$want" ]; then
		echo "airstart $*: exit $rc, want $want"
		bad=1
	fi
	if { [ -z "$re" ] && [ -s "$tmp/err" ]; } ||
	   { [ -n "$re" ] && ! grep -Eq -- "$re" "$tmp/err"; }; then
		echo "airstart $*: stderr does not match '$re':"
		sed 's/^/    /' "$tmp/err"
		bad=1
	fi
}

try 2 "cannot open $tmp/none\.air: No such file or directory" \
	-q -f "$tmp/none.air"
try 2 "cannot open $tmp/none\.air: No such file or directory" "$tmp/none.air"
try 2 "^-c:1: cannot open $tmp/none\.air" -q -c "source $tmp/none.air"
try 2 "cannot run $tmp: it is a directory" -q -f "$tmp"
# an expect that fails after the missing file must not hide it either
try 2 "cannot open" -q -k -c 'echo x' -f "$tmp/none.air"
# a script that can be read still exits 0
printf 'echo fine\n' >"$tmp/ok.air"
try 0 '' -q -f "$tmp/ok.air"
# an unreadable file (meaningless as root, who reads everything)
if [ "$(id -u)" != 0 ]; then
	printf 'echo secret\n' >"$tmp/locked.air"
	chmod 000 "$tmp/locked.air"
	try 2 "cannot open $tmp/locked\.air: Permission denied" \
		-q -f "$tmp/locked.air"
fi
exit $bad
