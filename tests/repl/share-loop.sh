#!/bin/sh
# share-loop.sh - one loop services the trainees: a trainee's command
# waits while the instructor's runs (here a `source -' typed at the
# terminal) and runs when it ends; a client that sends its lines and
# shuts its write side gets every answer, a flood beyond the queue
# refused line by line with a reply, none dropped; the trainee's line
# shown to the instructor with its control bytes escaped; refused with a
# reply while `watch --replay' plays.  The trainee
# is a raw socket client (python3; skipped without it).
. "$(dirname "$0")/lib.sh"
command -v python3 >/dev/null 2>&1 || { echo "python3 not installed"; exit 77; }

ssock=$tmp/share/s.sock
# client.py SOCK FILE DONE: send FILE's bytes, shut the write side,
# touch DONE, then print each text answer (a line per message) until
# the server closes
cat >"$tmp/client.py" <<'PY'
import socket, struct, sys
s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
s.connect(sys.argv[1])
s.sendall(open(sys.argv[2], "rb").read())
s.shutdown(socket.SHUT_WR)
open(sys.argv[3], "w").close()
buf = b""
while True:
    d = s.recv(65536)
    if not d:
        break
    buf += d
    while len(buf) >= 12:
        magic, ver, typ, n = struct.unpack("<IHHI", buf[:12])
        if len(buf) < 12 + n:
            break
        if typ in (2, 3):   # SHARE_TEXT, SHARE_BYE
            print("TEXT " + buf[12:12 + n].decode("utf-8", "replace").replace("\n", " | "))
        buf = buf[12 + n:]
PY
start_repl
wait_for 's> *$'
keys "share $ssock" Enter
wait_for 'a trainee joins with'

# a trainee's start sent while the instructor's `source -' runs: it waits
keys 'source -' Enter
keys 'echo MARK1' Enter
wait_for '^MARK1'
printf 'start\n' >"$tmp/in1"
python3 "$tmp/client.py" "$ssock" "$tmp/in1" "$tmp/sent1" >"$tmp/out1" 2>&1 &
n=0
until [ -e "$tmp/sent1" ]; do
	n=$((n + 1)); [ $n -gt 200 ] && fail "the client did not send"; sleep 0.05
done
# the line is in the socket: the next command's end sees it
keys 'echo MARK2' Enter
wait_for '^MARK2'
keys 'status' Enter
wait_for 'starter [0-9.]+ bar'
screen | grep -q "trainee 1 ran 'start'" &&
	fail "the trainee's start ran inside the instructor's source"
screen | grep -Eq 'CRANKING|RUNNING' && fail "the engine started inside the source"
# a flood meanwhile: 40 lines at once; the queue (16, the start above
# one of them) takes 15, the rest are refused with a reply each; 40
# answers, none silently dropped
i=0; : >"$tmp/in2"
while [ $i -lt 40 ]; do echo "alarms" >>"$tmp/in2"; i=$((i + 1)); done
python3 "$tmp/client.py" "$ssock" "$tmp/in2" "$tmp/sent2" >"$tmp/out2" 2>&1 &
n=0
until [ -e "$tmp/sent2" ]; do
	n=$((n + 1)); [ $n -gt 200 ] && fail "the client did not send"; sleep 0.05
done
keys 'echo MARK3' Enter
wait_for "trainee 2: 25 lines refused \(the queue is full\)"
keys C-d
wait_for "share: trainee 1 ran 'start': ok"
wait_for "share: trainee 2 left"
wait
grep -q '^TEXT .*start: bottle' "$tmp/out1" ||
	fail "the client that shut its side got no answer: $(cat "$tmp/out1")"
[ "$(grep -c '^TEXT alarms: refused: 16 commands wait already' "$tmp/out2")" = 25 ] ||
	fail "not 25 refusals: $(cat "$tmp/out2")"
[ "$(grep -c '^TEXT' "$tmp/out2")" = 40 ] || fail "not 40 answers: $(cat "$tmp/out2")"

# control bytes of a trainee's line reach the instructor escaped
printf '\033]0;PWNED\007\033[2Jinject leak 1\n' >"$tmp/in3"
python3 "$tmp/client.py" "$ssock" "$tmp/in3" "$tmp/sent3" >"$tmp/out3" 2>&1
wait_for "trainee 3: '\\\\x1b\]0;PWNED\\\\x07\\\\x1b\[2Jinject leak 1' refused"
keys 'quit' Enter

# while `watch --replay' plays a journal the trainee's line is refused
# with a reply (it would break the replay); the journal's start plays in
# real time, about 7 s
J=$tmp/j.jnl
start_repl
wait_for 's> *$'
keys "record $J" Enter
wait_for 'recording to'
keys 'start' Enter 'run' Enter
wait_for 'valve-closed'
keys 'record off' Enter
wait_for 'closed'
keys "share $ssock" Enter
wait_for 'a trainee joins with'
keys "watch --replay $J" Enter
wait_for 'REPLAY line'
printf 'status\n' >"$tmp/in4"
python3 "$tmp/client.py" "$ssock" "$tmp/in4" "$tmp/sent4" >"$tmp/out4" 2>&1
grep -q '^TEXT status: refused: the instructor is replaying a journal' "$tmp/out4" ||
	fail "a trainee's line during watch --replay: $(cat "$tmp/out4")"
wait_for 'identical|every one as recorded' 20
keys q
wait_for 'RUNNING 7.1s> *$'
keys 'quit' Enter
exit 0
