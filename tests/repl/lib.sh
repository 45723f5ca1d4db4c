# lib.sh - what the REPL tests share: a private tmux server, a temporary
# HOME, and waiting for text on the screen by polling (never fixed sleeps).
# Sourced by each test with $airstart set; a test exits 0 (pass), 77
# (skipped) or 1 (failed, with the screen shown).

command -v tmux >/dev/null 2>&1 || { echo "tmux not installed"; exit 77; }
tmp=$(mktemp -d "${TMPDIR:-/tmp}/airstart-repl.XXXXXX") || exit 1
sock=$tmp/tmux.sock
trap 'tmux -S "$sock" kill-server 2>/dev/null; rm -rf "$tmp"' EXIT INT TERM

# start_repl [ARGS]: airstart at a 100x30 terminal, HOME and state in $tmp.
# Each start is a new session, and the previous one is killed only after
# it: killing a server's last session makes the server exit, and a new
# session started on its socket meanwhile fails ("server exited
# unexpectedly"), which made these tests flaky on a loaded machine.
session=0
start_repl() {
	old=t$session
	session=$((session + 1))
	tmux -S "$sock" new-session -d -s "t$session" -x 100 -y 30 \
		"env HOME=$tmp XDG_STATE_HOME=${XDG_STATE:-$tmp/state} LANG=C.UTF-8 TERM=xterm $airstart $*; sleep 30"
	tmux -S "$sock" kill-session -t "$old" 2>/dev/null
}

keys() { tmux -S "$sock" send-keys -t "t$session" "$@"; }
screen() { tmux -S "$sock" capture-pane -p -t "t$session"; }

# wait_for REGEX [SECONDS]: poll the screen until a line matches
wait_for() {
	n=0
	lim=$(( ${2:-10} * 20 ))
	while [ $n -lt $lim ]; do
		screen | grep -Eq -- "$1" && return 0
		sleep 0.05
		n=$((n + 1))
	done
	echo "timed out waiting for: $1"
	echo "--- screen:"
	screen
	exit 1
}

fail() {
	echo "$*"
	echo "--- screen:"
	screen
	exit 1
}
