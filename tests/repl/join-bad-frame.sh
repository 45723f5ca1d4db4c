#!/bin/sh
# join-bad-frame.sh - a trainee joined to a hostile server: a small fake
# instructor (python3 on a unix socket) sends what gen-frames recorded of
# a real session, then each crafted frame of the issue (a trend index of
# 2147483646, 65 events of 64, 1000 axis marks of 48, a short and a cut
# frame, an unterminated name and event text, an unknown event kind and
# sequence state, a NaN, a huge and an out-of-order time).  The real
# stream joins and answers; each bad one ends the join, batch and at a
# terminal, with the field that was wrong and exit status 2, and no
# sanitizer report (make SAN=1).
. "$(dirname "$0")/lib.sh"

command -v python3 >/dev/null 2>&1 || { echo "python3 not installed"; exit 77; }
gen=$(dirname "$airstart")/fuzz/gen-frames
[ -x "$gen" ] || { echo "no $gen (make $(dirname "$airstart")/fuzz/gen-frames)"; exit 77; }
mkdir "$tmp/frames" && "$gen" "$tmp/frames" || { echo "gen-frames failed"; exit 1; }

cat >"$tmp/server.py" <<'EOF'
# serve one connection the bytes of a file, then wait for it to leave
# (with a third argument: shut the connection at once, mid-frame)
import os, socket, sys
path, data = sys.argv[1], open(sys.argv[2], 'rb').read()
s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
s.bind(path)
s.listen(1)
s.settimeout(30)
c, _ = s.accept()
c.settimeout(30)
try:
    c.sendall(data)
    if len(sys.argv) > 3:
        c.shutdown(socket.SHUT_WR)
    while c.recv(4096):
        pass
except OSError:
    pass
c.close()
s.close()
os.unlink(path)
EOF

# serve FILE: the fake instructor on $tmp/i.sock, in the background (a
# cut frame: the connection shut after it)
serve() {
	rm -f "$tmp/i.sock"
	case $1 in
	*-cut) python3 "$tmp/server.py" "$tmp/i.sock" "$tmp/frames/$1" shut & ;;
	*) python3 "$tmp/server.py" "$tmp/i.sock" "$tmp/frames/$1" & ;;
	esac
	n=0
	while [ ! -S "$tmp/i.sock" ] && [ $n -lt 200 ]; do sleep 0.05; n=$((n + 1)); done
	[ -S "$tmp/i.sock" ] || fail "the fake server did not listen"
}

san='runtime error|AddressSanitizer|LeakSanitizer|UndefinedBehavior'

# the real session's stream: joined, its answer printed, a clean end
serve real-start
out=$(printf 'status\n' | "$airstart" --join "$tmp/i.sock" 2>&1) ||
	fail "the recorded session refused ($?): $out"
echo "$out" | grep -Eq '^t 0\.000 s  speed' || fail "no answer from the recorded session: $out"
echo "$out" | grep -Eq "$san" && fail "sanitizer on the real stream: $out"
wait

# each crafted frame, by a batch trainee
while IFS='|' read -r file want; do
	serve "bad-$file"
	out=$(printf 'status\n' | "$airstart" --join "$tmp/i.sock" 2>&1)
	rc=$?
	wait
	[ $rc -eq 2 ] || fail "bad-$file: exit status $rc (2 wanted): $out"
	echo "$out" | grep -Eq "$san" && fail "bad-$file: sanitizer: $out"
	echo "$out" | grep -Eqx "airstart: the instructor's session sent a bad $want" ||
		fail "bad-$file: not /$want/: $out"
done <<'EOF'
trend-index|frame: trend bin count 2147483646 \(at most 2048\)
event-count|frame: event count 65 \(at most 64\)
mark-count|frame: axis mark count 1000 \(at most 48\)
short|frame: [0-9]+ bytes \(a frame is [0-9]+\)
cut|frame: cut short before its end
unterminated|frame: scenario name is not terminated within 64 bytes
event-text|frame: event 0 text is not terminated within 200 bytes
event-kind|frame: event 0 kind 1000 \(at most [0-9]+\)
state|frame: sequence state 77 \(at most [0-9]+\)
nan-time|frame: trend bin 0 time is not a finite number \(nan\)
huge-time|frame: trend bin [0-9]+ time 1e\+300 out of range \(at most 1e\+09 in size\)
trend-order|frame: trend bin 1 time [0-9.]+ s before the one before it \([0-9.]+ s\)
EOF

# the trainee's panel at a terminal, where the frames are drawn: the
# join ends with the message and status 2 (on main: a sanitizer report)
for file in event-count trend-index mark-count; do
	serve "bad-$file"
	session=$((session + 1))
	tmux -S "$sock" new-session -d -s "t$session" -x 100 -y 30 \
		"env HOME=$tmp LANG=C.UTF-8 TERM=xterm $airstart --join $tmp/i.sock 2>$tmp/err; echo \"exit \$?\"; cat $tmp/err; sleep 30"
	wait_for '^exit [0-9]+' 20
	screen | grep -q '^exit 2$' || fail "bad-$file at a terminal: not exit 2"
	screen | grep -q "the instructor's session sent a bad frame" ||
		fail "bad-$file at a terminal: no message"
	grep -Eq "$san" "$tmp/err" && fail "bad-$file at a terminal: sanitizer: $(cat "$tmp/err")"
	tmux -S "$sock" kill-session -t "t$session"
	wait
done
exit 0
