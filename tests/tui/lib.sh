# lib.sh - helpers for the dashboard tests: a tmux session per test on
# its own socket, polling capture-pane with a timeout (never a fixed long
# sleep).  Sourced by tests/tui/*.sh; $airstart is the binary under test.

tui_sock=airstart-test-$$
tui_fail=0

tmx() {
	tmux -L "$tui_sock" -f /dev/null "$@"
}

# say WORDS: a test's detail under its result line, on stderr
say() {
	echo "    $*" >&2
}

# tui_open NAME W H CMD: a detached session running CMD in a UTF-8 locale
tui_open() {
	# a server still leaving after its last session refuses new ones for a
	# moment ("server exited unexpectedly"): try again rather than fail
	n=0
	until tmx new-session -d -s "$1" -x "$2" -y "$3" \
		"env HOME=$tui_home LANG=C.UTF-8 LC_ALL= TERM=screen-256color $4" \
		2>/dev/null; do
		n=$((n + 1))
		[ $n -ge 50 ] && { echo "tmux would not start a session" >&2; return 1; }
		sleep 0.1
	done
}

tui_cap() {
	tmx capture-pane -p -t "$1"
}

# tui_wait NAME ERE [SECONDS]: until the pane matches ERE; 1 on timeout
tui_wait() {
	n=$(( ${3:-10} * 20 ))
	while [ "$n" -gt 0 ]; do
		if tui_cap "$1" | grep -Eq -- "$2"; then
			return 0
		fi
		sleep 0.05
		n=$((n - 1))
	done
	echo "    timeout waiting for /$2/; the pane:" >&2
	tui_cap "$1" | sed 's/^/    | /' >&2
	return 1
}

tui_check() {
	if [ "$1" = ok ]; then
		echo "ok tui $2"
	else
		echo "FAIL tui $2"
		tui_fail=1
	fi
}

tui_close() {
	tmx kill-server 2>/dev/null
	rm -rf "$tui_home"
}

tui_home=$(mktemp -d "${TMPDIR:-/tmp}/airstart-tui.XXXXXX") || exit 2
trap tui_close EXIT INT TERM
