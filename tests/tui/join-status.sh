#!/bin/sh
# join-status.sh - `airstart --join' ends with one status for one kind of
# end, at a terminal (the panel, under tmux) and in a batch (stdin not a
# terminal): a server that is another build (its hello's sizes differ)
# exits 2 on both (the panel exited 0 on main), a refusal at the door 2,
# the instructor's closing 0.  The server is a stand-in (python3) that
# sends one hello or one last word to each connection.
# Usage: sh tests/tui/join-status.sh BUILD/airstart
airstart=$1
. "$(dirname "$0")/lib.sh"

command -v python3 >/dev/null 2>&1 || { echo "skip tui join-status: no python3"; exit 0; }
mkdir -m 700 "$tui_home/s"
# serve KIND SOCKET: each connection gets KIND's message, then the
# socket stays open until the trainee leaves
serve() {
	python3 - "$1" "$2" <<'PY' &
import os, socket, struct, sys
kind, path = sys.argv[1], sys.argv[2]
def msg(t, payload):
    return struct.pack("=IHHI", 0x52485341, 2, t, len(payload)) + payload
if kind == "build":
    out = msg(1, struct.pack("=IIII32s", 1, 2, 3, 4, b"airstart 0.0-other"))
elif kind == "refused":
    out = msg(4, b"refused: the session already has 4 trainees")
else:
    out = msg(4, b"session closed by the instructor")
s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
s.bind(path)
s.listen(4)
s.settimeout(30)
for _ in range(2):
    c, _ = s.accept()
    c.sendall(out)
    if kind != "build":
        c.close()
        continue
    c.settimeout(10)
    try:
        while c.recv(4096):
            pass
    except OSError:
        pass
    c.close()
s.close()
os.unlink(path)
PY
	n=0
	until [ -S "$2" ]; do
		n=$((n + 1)); [ $n -gt 100 ] && { echo "    the stand-in server did not listen" >&2; return 1; }
		sleep 0.05
	done
}

w=0
for case in "build 2 is another build" "refused 2 refused: the session already has 4" \
	"closed 0 session closed by the instructor"; do
	set -- $case
	kind=$1 want=$2
	shift 2
	said=$*
	sk=$tui_home/s/$kind.sock
	r=ok
	serve "$kind" "$sk" || r=fail
	w=$((w + 1))
	tui_open "j$w" 80 24 "sh -c '$airstart --join $sk; echo JOIN-EXIT \$?; sleep 30'" || r=fail
	tui_wait "j$w" "JOIN-EXIT [0-9]" || r=fail
	got=$(tui_cap "j$w" | sed -n 's/^JOIN-EXIT //p')
	[ "$got" = "$want" ] || { r=fail; echo "    the panel exited $got, expected $want" >&2; }
	tui_cap "j$w" | grep -q "$said" || { r=fail; echo "    the panel did not say: $said" >&2; }
	tui_check $r "the panel's join ends with status $want when the server's end is: $kind"
	r=ok
	out=$(echo status | "$airstart" --join "$sk" 2>&1); got=$?
	[ "$got" = "$want" ] || { r=fail; echo "    the batch join exited $got, expected $want: $out" >&2; }
	echo "$out" | grep -q "$said" || { r=fail; echo "    the batch join did not say: $said: $out" >&2; }
	tui_check $r "the batch join ends with status $want when the server's end is: $kind"
	wait
done
exit $tui_fail
