#!/bin/sh
# share.sh - the socket of a shared session: its directory made with
# mode 0700 (and refused when open to others, not the user's, or a
# link), the default path, the trainee's commands checked against the
# control room's list (a batch `airstart --join' with stdin not a
# terminal), `share off' removing the socket, and a connection from
# another user refused (as root only: setpriv runs one side as nobody;
# skipped with a message otherwise).
. "$(dirname "$0")/lib.sh"

# the default path, under XDG_RUNTIME_DIR or /tmp; gone when airstart is
mkdir -m 700 "$tmp/xdg"
out=$(env XDG_RUNTIME_DIR="$tmp/xdg" "$airstart" -c 'share' 2>&1)
echo "$out" | grep -Eq "^share: listening at $tmp/xdg/airstart/session-[0-9]+\.sock$" ||
	{ echo "default path under XDG_RUNTIME_DIR: $out"; exit 1; }
[ -e "$tmp/xdg/airstart" ] && { echo "the directory outlived airstart"; exit 1; }
out=$(env -u XDG_RUNTIME_DIR "$airstart" -c 'share' 2>&1)
echo "$out" | grep -Eq "^share: listening at /tmp/airstart-$(id -u)/session-[0-9]+\.sock$" ||
	{ echo "default path without XDG_RUNTIME_DIR: $out"; exit 1; }

# refused directories, each saying why
mkdir "$tmp/open" && chmod 755 "$tmp/open"
out=$("$airstart" -c "share $tmp/open/s.sock" 2>&1) && { echo "0755 accepted"; exit 1; }
echo "$out" | grep -q "has mode 0755: the group or others may open it" ||
	{ echo "0755: $out"; exit 1; }
mkdir "$tmp/real" && chmod 700 "$tmp/real" && ln -s "$tmp/real" "$tmp/link"
out=$("$airstart" -c "share $tmp/link/s.sock" 2>&1) && { echo "a link accepted"; exit 1; }
echo "$out" | grep -q "is not a directory (a link or a file)" ||
	{ echo "link: $out"; exit 1; }
if [ "$(id -u)" = 0 ]; then
	mkdir "$tmp/theirs" && chmod 700 "$tmp/theirs" && chown nobody "$tmp/theirs"
	out=$("$airstart" -c "share $tmp/theirs/s.sock" 2>&1) &&
		{ echo "another user's directory accepted"; exit 1; }
	echo "$out" | grep -q "belongs to uid [0-9]*, not to you" ||
		{ echo "not owned: $out"; exit 1; }
else
	out=$("$airstart" -c "share /tmp/s.sock" 2>&1) &&
		{ echo "/tmp accepted"; exit 1; }
	echo "$out" | grep -q "belongs to uid 0, not to you" ||
		{ echo "not owned: $out"; exit 1; }
fi

# the instructor at the prompt; a batch trainee's commands
ssock=$tmp/share/s.sock
start_repl
wait_for 's> *$'
keys "share $ssock" Enter
wait_for 'a trainee joins with'
[ "$(stat -c %a "$tmp/share")" = 700 ] || fail "directory mode $(stat -c %a "$tmp/share")"
[ -S "$ssock" ] || fail "no socket at $ssock"
[ "$(stat -c %a "$ssock")" = 600 ] || fail "socket mode $(stat -c %a "$ssock")"
out=$(printf 'status\ninject misfire 3\nset tank.pressure 10 bar\nview instructor\nst\nstart\nstop\n' |
	"$airstart" --join "$ssock" 2>&1) || fail "join exited $?: $out"
for want in "^t 0\.000 s  speed" \
	"^inject: not allowed from the trainee's view \(it has: start, stop, .*shutdown, interlocks, status, alarms, ack, score, engine\)" \
	"^set: not allowed from the trainee's view" \
	"^view: not allowed from the trainee's view" \
	"^st: not a command from the trainee's view" \
	"^ +0\.000 s  start  +start: bottle" \
	"^ +0\.000 s  stop  +"; do
	echo "$out" | grep -Eq -- "$want" || fail "the trainee's answers lack /$want/: $out"
done
wait_for "share: trainee 1 ran 'stop': ok"
wait_for "share: trainee 1: 'inject misfire 3' refused"
# a fault the instructor gives acts in the trainee's start: its answer
# has the start's events and never the fault's name
keys 'run' Enter
wait_for 'STOPPED'
keys 'inject leak 0.05' Enter
wait_for 'fault #1 prepared: leak'
out=$(printf 'start\nstop\n' | "$airstart" --join "$ssock" 2>&1) || fail "join exited $?: $out"
echo "$out" | grep -Eq '^ +0\.000 s  start  +start: bottle' ||
	fail "the trainee's start without its events: $out"
echo "$out" | grep -Eiq 'fault|leak' && fail "the trainee's answer names the fault: $out"
keys 'clear all' Enter
wait_for 'fault #1 cleared|cleared'

# the emergency stop is the trainee's, its reset at rest, the interlocks
# readable; an exercise allows more (`exercise allow'), never what stays
# the instructor's
keys 'run' Enter
wait_for "trainee 2 left"
out=$(printf 'shutdown\ninterlocks\nshutdown reset\nevents\n' |
	"$airstart" --join "$ssock" 2>&1) || fail "join exited $?: $out"
for want in "shutdown +emergency stop: shutdown latched" \
	"^shutdown +BLOCKS +latched" \
	"shutdown by the emergency stop reset: starts allowed again" \
	"^events: not allowed from the trainee's view"; do
	echo "$out" | grep -Eq -- "$want" || fail "the trainee's answers lack /$want/: $out"
done
keys 'exercise allow events' Enter 'exercise allow quit' Enter
wait_for "exercise allow: 'quit' stays the instructor's"
out=$(printf 'events\nquit\n' | "$airstart" --join "$ssock" 2>&1) ||
	fail "join exited $?: $out"
echo "$out" | grep -Eq '^events: not allowed' && fail "exercise allow events: $out"
echo "$out" | grep -Eq '^ +0\.000 s  start ' || fail "events, allowed: $out"
echo "$out" | grep -Eq '^BRIEFING: \(untitled\)' || fail "no briefing on joining: $out"
echo "$out" | grep -Eq '^  you may also run: events$' || fail "the briefing lacks what it allows: $out"
echo "$out" | grep -Eiq 'fault|leak' && fail "the trainee's events name the fault: $out"
echo "$out" | grep -Eq "^quit: not allowed from the trainee's view \(it has: .*status, events, alarms, ack, score, engine\)" ||
	fail "quit from an exercise's trainee: $out"
keys 'show tank.pressure' Enter
wait_for '^tank\.pressure +24\.9 bar'
keys 'share' Enter
wait_for "share: $ssock, 0 trainees joined"
keys 'share off' Enter
wait_for "share: closed; $ssock removed"
[ -e "$ssock" ] && fail "the socket is still there after 'share off'"
out=$(echo status | "$airstart" --join "$ssock" 2>&1) && fail "joined a closed session"
echo "$out" | grep -q "cannot connect to '$ssock'" || fail "closed: $out"

# another user: refused by the kernel's word on who connected
if [ "$(id -u)" != 0 ] || ! command -v setpriv >/dev/null 2>&1; then
	echo "(another user's connection not tested: needs root and setpriv)"
	exit 0
fi
nd=$(mktemp -d /tmp/airstart-nobody.XXXXXX) && chown nobody "$nd" && chmod 700 "$nd"
# nobody must reach the binary; a build under a private folder cannot
if ! setpriv --reuid=nobody --regid=nogroup --clear-groups \
	test -x "$airstart"; then
	rm -rf "$nd"
	echo "(another user's connection not tested: nobody cannot run $airstart)"
	exit 0
fi
start_repl_as_nobody() {
	tmux -S "$sock2" new-session -d -s n -x 100 -y 30 \
		"setpriv --reuid=nobody --regid=nogroup --clear-groups env HOME=$nd LANG=C.UTF-8 TERM=xterm $airstart; sleep 30"
}
sock2=$tmp/tmux2.sock
start_repl_as_nobody
n=0
until tmux -S "$sock2" capture-pane -p -t n | grep -Eq 's> *$'; do
	n=$((n + 1)); [ $n -gt 200 ] && { echo "nobody's REPL did not start"; exit 1; }
	sleep 0.05
done
tmux -S "$sock2" send-keys -t n "share $nd/s.sock" Enter
n=0
until [ -S "$nd/s.sock" ]; do
	n=$((n + 1)); [ $n -gt 200 ] && { echo "nobody's share did not listen"; exit 1; }
	sleep 0.05
done
out=$(echo status | "$airstart" --join "$nd/s.sock" 2>&1) &&
	{ echo "root joined nobody's session"; exit 1; }
echo "$out" | grep -q "join: refused: the session at '$nd/s.sock' belongs to uid $(id -u nobody)" ||
	{ echo "another user: $out"; exit 1; }
n=0
until tmux -S "$sock2" capture-pane -p -t n | grep -q 'refused a connection from uid 0'; do
	n=$((n + 1)); [ $n -gt 200 ] && { echo "nobody's session did not say"; exit 1; }
	sleep 0.05
done
tmux -S "$sock2" send-keys -t n quit Enter
tmux -S "$sock2" kill-server 2>/dev/null
rm -rf "$nd"
exit 0
