#!/bin/sh
# memcheck.sh - airstart under valgrind's memcheck: a REPL session driven
# through a pipe, a script, a campaign, a compare, a sweep on two threads
# and a dashboard session under tmux.  A job passes when valgrind finds no
# error and no block definitely or indirectly lost (memory still reachable
# at exit, which ncurses and libedit keep by design, is not a leak).
# Prints one line per job with valgrind's figures, then "memcheck: N
# passed, N failed"; exits 1 when a job failed (its log is shown).
# Usage: sh tools/memcheck.sh BUILD/airstart     (make memcheck)
airstart=${1:-build/airstart}
case $airstart in
/*) ;;
*) airstart=$(pwd)/$airstart ;;
esac
top=$(cd "$(dirname "$0")/.." && pwd) || exit 2
command -v valgrind >/dev/null 2>&1 || {
	echo "memcheck: valgrind is not installed (apt-get install valgrind)"
	exit 1
}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-memcheck.XXXXXX") || exit 2
sock=airstart-memcheck-$$
trap 'tmux -L "$sock" kill-server 2>/dev/null; rm -rf "$tmp"' EXIT INT TERM
export HOME=$tmp XDG_STATE_HOME=$tmp/state LC_ALL=C
passed=0
failed=0

# 99: valgrind's own verdict, apart from airstart's statuses (0, 1, 2)
vg() {
	log=$1
	shift
	valgrind --error-exitcode=99 --leak-check=full \
		--show-leak-kinds=definite,indirect \
		--errors-for-leak-kinds=definite,indirect \
		--track-origins=yes --log-file="$log" "$@"
}

# bytes KIND LOG: the bytes valgrind reports as KIND lost (0 when none)
bytes() {
	b=$(sed -n "s/.*$1 lost: \([0-9,]*\) bytes.*/\1/p" "$2" | tr -d , | tail -1)
	echo "${b:-0}"
}

# verdict NAME LOG STATUS EXPECTED: the job's line; STATUS is airstart's
# exit status under valgrind, EXPECTED the one it must give
verdict() {
	errs=$(sed -n 's/.*ERROR SUMMARY: \([0-9,]*\) error.*/\1/p' "$2" | tr -d , | tail -1)
	def=$(bytes definitely "$2")
	ind=$(bytes indirectly "$2")
	line="$1: ERROR SUMMARY: ${errs:-?} errors; definitely lost: $def bytes; indirectly lost: $ind bytes; exit $3"
	if [ "${errs:-1}" -eq 0 ] && [ "$def" -eq 0 ] && [ "$ind" -eq 0 ] &&
		[ "$3" -eq "$4" ]; then
		echo "ok memcheck $line"
		passed=$((passed + 1))
	else
		echo "FAIL memcheck $line (expected exit $4)"
		sed 's/^/    /' "$2"
		failed=$((failed + 1))
	fi
}

cd "$tmp" || exit 2

# a REPL session through a pipe (no terminal: the plain line reader)
printf '%s\n' 'record j.jnl' 'set tank.pressure 20 bar' 'start' 'run' 'report' 'events' \
	'save s.ini' 'trace t.csv 50 ms' 'load s.ini' 'reset' 'start' 'run 1 s' \
	'trace off' 'plot speed' 'snapshot a' 'restore a' 'record off' 'help run' 'quit' |
	vg repl.log "$airstart" -q >out 2>&1
verdict repl-pipe repl.log $? 0

# a script file with its checks
vg script.log "$airstart" -q -f "$top/scenarios/validation-14.9bar.air" >out 2>&1
verdict script script.log $? 0

# a campaign from a small bottle: a few starts
vg campaign.log "$airstart" -q -c 'set tank.volume 0.5 m3; campaign --max 4 --csv -' >out 2>&1
verdict campaign campaign.log $? 0

# a compare of two modes over a few revolutions
vg compare.log "$airstart" -q -c 'compare onoff pid --revs 6' >out 2>&1
verdict compare compare.log $? 0

# a sweep on two threads, written to a CSV
vg sweep.log "$airstart" -q -c 'sweep tank.pressure=15..30/4 --threads 2 --csv sw.csv' >out 2>&1
verdict sweep sweep.log $? 0

# the dashboard at a terminal (tmux): a start at the panel, its end, back
# to the REPL (libedit) and out.  valgrind makes it slow: long waits.
tmx() { tmux -L "$sock" -f /dev/null "$@"; }
# until_pane ERE SECONDS
until_pane() {
	n=$(($2 * 10))
	while [ $n -gt 0 ]; do
		tmx capture-pane -p -t mc 2>/dev/null | grep -Eq -- "$1" && return 0
		sleep 0.1
		n=$((n - 1))
	done
	echo "    memcheck: timeout waiting for /$1/ in the dashboard; the pane:"
	tmx capture-pane -p -t mc 2>/dev/null | sed 's/^/    | /'
	return 1
}
dash=ok
tmx new-session -d -s mc -x 100 -y 30 "env HOME=$tmp LANG=C.UTF-8 LC_ALL= TERM=screen-256color valgrind --error-exitcode=99 --leak-check=full --show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect --track-origins=yes --log-file=$tmp/dash.log $airstart --dashboard; echo \$? >$tmp/dash.rc; sleep 2" ||
	dash=fail
until_pane 'READY' 180 || dash=fail
tmx send-keys -t mc + + + + + s
until_pane 'RUNNING|SUCCESS|success' 300 || dash=fail
tmx send-keys -t mc q
until_pane 's> *$' 120 || dash=fail
tmx send-keys -t mc 'quit' Enter
n=0
while [ ! -s "$tmp/dash.rc" ] && [ $n -lt 1200 ]; do
	sleep 0.1
	n=$((n + 1))
done
if [ "$dash" = ok ] && [ -s "$tmp/dash.rc" ]; then
	verdict dashboard dash.log "$(cat "$tmp/dash.rc")" 0
else
	echo "FAIL memcheck dashboard: the session did not run to its end"
	[ -f dash.log ] && sed 's/^/    /' dash.log
	failed=$((failed + 1))
fi

echo "memcheck: $passed passed, $failed failed"
[ $failed -eq 0 ]
