#!/bin/sh
# share-race.sh - the socket's directory swapped for a link while `share'
# checks it and binds: in a parent anyone may write (mode 0777, no sticky
# bit) an attacker can rename the checked directory away and put a link
# to a directory of theirs in its place between the check and the bind.
# A swapper exchanges the directory and a link to "evil" atomically
# (renameat2 RENAME_EXCHANGE, in a tight loop) while one session opens
# and closes a share thousands of times, each at a new socket name; no
# socket may ever be bound in "evil" (main: a few in every thousand).
# Then the trainee's side: a session of another user is refused by the
# client itself, before it reads a byte (as root only: setpriv runs the
# server as nobody; skipped with a message otherwise).
. "$(dirname "$0")/lib.sh"

command -v python3 >/dev/null 2>&1 || { echo "python3 not installed"; exit 77; }
p=$tmp/pub
mkdir "$p" && chmod 777 "$p" && mkdir -m 700 "$p/d" "$p/evil" &&
	ln -s evil "$p/lnk" || exit 1
tries=${SHARE_RACE_TRIES:-4000}
i=0
while [ $i -lt "$tries" ]; do
	echo "share $p/d/s$i.sock"
	echo "share off"
	i=$((i + 1))
done >"$tmp/race.as"

python3 - "$p" "$tmp/swapping" <<'PY' &
import ctypes, os, sys
libc = ctypes.CDLL(None, use_errno=True)
d, l = (os.path.join(sys.argv[1], n).encode() for n in ("d", "lnk"))
AT_FDCWD, RENAME_EXCHANGE = -100, 2
open(sys.argv[2], "w").close()
for _ in range(20000000):
    if libc.renameat2(AT_FDCWD, d, AT_FDCWD, l, RENAME_EXCHANGE) != 0:
        sys.exit("renameat2: " + os.strerror(ctypes.get_errno()))
    if os.path.exists(sys.argv[2] + ".stop"):
        break
PY
swapper=$!
n=0
until [ -e "$tmp/swapping" ]; do
	n=$((n + 1)); [ $n -gt 200 ] && { echo "the swapper did not start"; exit 1; }
	sleep 0.05
done
"$airstart" -q -k -f "$tmp/race.as" >"$tmp/race.out" 2>&1
touch "$tmp/swapping.stop"
wait $swapper || { echo "the swapper failed"; exit 1; }

ok=$(grep -c '^share: listening at' "$tmp/race.out")
escaped=$(ls "$p/evil" | wc -l)
# the swapper leaves the directory under either name
[ -d "$p/d" ] && [ ! -L "$p/d" ] && real=$p/d || real=$p/lnk
left=$(find "$real" -mindepth 1 | wc -l)
echo "share-race: $tries tries, $ok bound, $escaped in the attacker's directory"
[ "$escaped" -eq 0 ] || { echo "sockets bound in the attacker's directory, e.g.:"; ls "$p/evil" | head -n 5; exit 1; }
[ "$ok" -gt 0 ] || { echo "no share succeeded:"; tail -n 5 "$tmp/race.out"; exit 1; }
[ "$left" -eq 0 ] || { echo "sockets left behind in the real directory:"; ls "$real"; exit 1; }
# every refusal says why (the link seen in its place)
bad=$(grep -v -e '^share: listening at' -e '^share: a trainee joins with' \
	-e '^share: closed;' -e "is not a directory (a link or a file)" \
	-e '^share: the session is not shared$' "$tmp/race.out" | head -n 3)
[ -z "$bad" ] || { echo "unexpected output: $bad"; exit 1; }

# a session of another user: the trainee refuses it
if [ "$(id -u)" != 0 ] || ! command -v setpriv >/dev/null 2>&1; then
	echo "(a server of another user not tested: needs root and setpriv)"
	exit 0
fi
nd=$(mktemp -d /tmp/airstart-nobody.XXXXXX) && chown nobody "$nd" && chmod 700 "$nd"
trap 'tmux -S "$sock" kill-server 2>/dev/null; rm -rf "$tmp" "$nd"' EXIT INT TERM
if ! setpriv --reuid=nobody --regid=nogroup --clear-groups test -x "$airstart"; then
	echo "(a server of another user not tested: nobody cannot run $airstart)"
	exit 0
fi
tmux -S "$sock" new-session -d -s n -x 100 -y 30 \
	"setpriv --reuid=nobody --regid=nogroup --clear-groups env HOME=$nd LANG=C.UTF-8 TERM=xterm $airstart; sleep 30"
session=n
sc() { tmux -S "$sock" capture-pane -p -t n; }
n=0
until sc | grep -Eq 's> *$'; do
	n=$((n + 1)); [ $n -gt 200 ] && { echo "nobody's REPL did not start"; exit 1; }
	sleep 0.05
done
tmux -S "$sock" send-keys -t n "share $nd/s.sock" Enter
n=0
until [ -S "$nd/s.sock" ]; do
	n=$((n + 1)); [ $n -gt 200 ] && { echo "nobody's share did not listen"; exit 1; }
	sleep 0.05
done
out=$(echo status | "$airstart" --join "$nd/s.sock" 2>&1); rc=$?
[ "$rc" -eq 2 ] || { echo "a server of another user: exit $rc: $out"; exit 1; }
echo "$out" | grep -q "join: refused: the session at '$nd/s.sock' belongs to uid $(id -u nobody), not to you (uid 0)" ||
	{ echo "the trainee did not refuse a server of another user: $out"; exit 1; }
tmux -S "$sock" send-keys -t n quit Enter
exit 0
