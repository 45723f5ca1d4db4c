/*
 * gen_frames.c - what a real instructor's session sends a trainee, to
 * files: the seeds of the frame fuzz target and the frames of the
 * crafted-server test (tests/repl/join-bad-frame.sh).  A session on the
 * built-in scenario shares itself on a socket in a private folder (the
 * real server: its `share' command and share_poll), a raw connection
 * takes the bytes as they come while the session runs a start, and they
 * are written as they arrived:
 *   real-rest     the hello and the first frame (a plant at rest)
 *   real-start    everything through a start: frames as it runs, the
 *                 answers of the trainee's `status' and `ack all', an
 *                 exercise's briefing, the last word of `share off'
 *   real-msg-NN   the hello and each message of real-start alone
 * then each bad-NAME, the hello and the start's last frame with one
 * field made wrong as a hostile server would (the first line of each
 * says what the join must answer; see BAD below).  No curses, no
 * terminal.  Usage: gen-frames DIR
 */
#include <errno.h>
#include <math.h>
#include <poll.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <time.h>
#include <unistd.h>

#include "cli/ctx.h"
#include "cli/script.h"
#include "cli/share.h"
#include "cli/share_proto.h"

typedef struct rec {
	unsigned char *buf;
	size_t len, cap;
} rec;

static void
die(const char *what)
{
	fprintf(stderr, "gen-frames: %s: %s\n", what, strerror(errno));
	exit(1);
}

/* What the socket holds now, appended. */
static void
take(int fd, rec *r)
{
	struct pollfd pf = { fd, POLLIN, 0 };

	while (poll(&pf, 1, 0) > 0) {
		ssize_t n;

		if (r->cap - r->len < 65536) {
			r->cap = r->cap * 2 + 65536;
			if ((r->buf = realloc(r->buf, r->cap)) == NULL)
				die("out of memory");
		}
		if ((n = recv(fd, r->buf + r->len, r->cap - r->len, 0)) <= 0)
			return;
		r->len += (size_t)n;
	}
}

/* Polls of the server for ms of wall time (frames go out at most every
 * 50 ms), the bytes taken as they come. */
static void
serve(cmd_ctx *ctx, int fd, rec *r, int ms)
{
	struct timespec ts = { 0, 10 * 1000000L };

	for (int i = 0; i < ms / 10; i++) {
		(void)share_poll(ctx, SHARE_AT_COMMAND, NULL, 0);
		take(fd, r);
		nanosleep(&ts, NULL);
	}
}

static void
run(cmd_ctx *ctx, const char *line)
{
	char *text = NULL;

	(void)script_run_captured(ctx, line, &text);
	free(text);
}

static void
put(const char *dir, const char *name, const void *p, size_t n)
{
	char path[1024];
	FILE *fp;

	snprintf(path, sizeof path, "%s/%s", dir, name);
	if ((fp = fopen(path, "wb")) == NULL ||
	    (n > 0 && fwrite(p, 1, n, fp) != n) || fclose(fp) != 0)
		die(path);
}

/* Each message of r after the hello, as a seed of its own behind the
 * hello (real-msg-NN): a fuzzer mutates one frame at a time faster than
 * a whole start's stream. */
static void
put_each(const char *dir, const rec *r, const rec *hello)
{
	size_t at = hello->len;
	int no = 0;
	share_hdr h;

	while (at + sizeof h <= r->len) {
		char name[32];
		unsigned char *b;
		size_t n;

		memcpy(&h, r->buf + at, sizeof h);
		if (at + sizeof h + h.len > r->len)
			break;
		n = hello->len + sizeof h + h.len;
		if ((b = malloc(n)) == NULL)
			die("out of memory");
		memcpy(b, hello->buf, hello->len);
		memcpy(b + hello->len, r->buf + at, sizeof h + h.len);
		snprintf(name, sizeof name, "real-msg-%02d", ++no);
		put(dir, name, b, n);
		free(b);
		at += sizeof h + h.len;
	}
}

/* The offset of the last message of type in r (its header's), or -1. */
static long
last_of(const rec *r, int type)
{
	size_t at = 0;
	long found = -1;
	share_hdr h;

	while (at + sizeof h <= r->len) {
		memcpy(&h, r->buf + at, sizeof h);
		if (at + sizeof h + h.len > r->len)
			break;
		if (h.type == type)
			found = (long)at;
		at += sizeof h + h.len;
	}
	return found;
}

/* The hello and the frame f as a stream, its header's length len. */
static void
put_frame(const char *dir, const char *name, const rec *hello,
          const share_frame *f, size_t len, size_t sent)
{
	share_hdr h = { SHARE_MAGIC, SHARE_VERSION, SHARE_FRAME, (uint32_t)len };
	size_t n = hello->len + sizeof h + sent;
	unsigned char *b = malloc(n);

	if (b == NULL)
		die("out of memory");
	memcpy(b, hello->buf, hello->len);
	memcpy(b + hello->len, &h, sizeof h);
	memcpy(b + hello->len + sizeof h, f, sent);
	put(dir, name, b, n);
	free(b);
}

/* The crafted frames: each the real one with one field made wrong. */
static void
put_bad(const char *dir, const rec *hello, const share_frame *good)
{
	share_frame *f = malloc(sizeof *f);
	size_t z = sizeof *f;

	if (f == NULL)
		die("out of memory");
#define BAD(name, change, len, sent) do { \
		memcpy(f, good, sizeof *f); \
		change; \
		put_frame(dir, "bad-" name, hello, f, len, sent); \
	} while (0)
	BAD("trend-index", f->trend.n = 2147483646, z, z);
	BAD("event-count", f->snap.nev = 65, z, z);
	BAD("mark-count", f->snap.nmark = 1000, z, z);
	BAD("short", (void)0, z - 100, z - 100);
	BAD("cut", (void)0, z, z / 2);
	BAD("unterminated", memset(f->scenario, 'A', sizeof f->scenario), z, z);
	BAD("event-text", memset(f->snap.ev[0].text, 'B',
	                         sizeof f->snap.ev[0].text), z, z);
	BAD("event-kind", f->snap.ev[0].kind = (as_event_kind)1000, z, z);
	BAD("nan-time", f->trend.t[0] = NAN, z, z);
	BAD("huge-time", f->trend.t[f->trend.n - 1] = 1e300, z, z);
	BAD("trend-order", f->trend.t[0] = f->trend.t[1] + 1, z, z);
	BAD("state", f->snap.s.state = (as_seq_state)77, z, z);
#undef BAD
	free(f);
}

int
main(int argc, char **argv)
{
	char err[512], path[64], tmpl[] = "/tmp/gen-frames.XXXXXX";
	struct sockaddr_un sa;
	rec r = { NULL, 0, 0 }, hello = { NULL, 0, 0 };
	share_frame *last;
	as_scenario *sc;
	cmd_ctx ctx;
	FILE *null = NULL;
	long at;
	int fd;

	if (argc != 2)
		return fprintf(stderr, "usage: gen-frames DIR\n"), 2;
	if ((sc = as_scenario_new_default(err, sizeof err)) == NULL)
		return fprintf(stderr, "gen-frames: %s\n", err), 1;
	if (mkdtemp(tmpl) == NULL || (null = fopen("/dev/null", "w")) == NULL)
		die("a private folder");
	ctx_init(&ctx, sc, null, null);
	snprintf(path, sizeof path, "%s/s.sock", tmpl);
	/* the instructor's command: its hooks count the commands under way,
	 * between which a trainee's lines run */
	snprintf(err, sizeof err, "share %s", path);
	run(&ctx, err);
	if (share_path(&ctx) == NULL)
		return fprintf(stderr, "gen-frames: cannot share at %s\n", path), 1;
	memset(&sa, 0, sizeof sa);
	sa.sun_family = AF_UNIX;
	snprintf(sa.sun_path, sizeof sa.sun_path, "%s", path);
	if ((fd = socket(AF_UNIX, SOCK_STREAM, 0)) < 0 ||
	    connect(fd, (struct sockaddr *)&sa, sizeof sa) != 0)
		die(path);
	serve(&ctx, fd, &r, 200);
	/* the hello, then the first frame: a plant at rest */
	if (last_of(&r, SHARE_FRAME) < 0)
		return fprintf(stderr, "gen-frames: no frame came\n"), 1;
	{
		share_hdr h;

		memcpy(&h, r.buf, sizeof h);
		hello.len = sizeof h + h.len;
		if ((hello.buf = malloc(hello.len)) == NULL)
			die("out of memory");
		memcpy(hello.buf, r.buf, hello.len);
	}
	put(argv[1], "real-rest", r.buf, r.len);
	/* a start as a trainee's panel sees it, with its answers */
	(void)!write(fd, SHARE_PANEL_LINE "\nstatus\n",
	             strlen(SHARE_PANEL_LINE "\nstatus\n"));
	serve(&ctx, fd, &r, 200);
	run(&ctx, "start");
	serve(&ctx, fd, &r, 100);
	for (int i = 0; i < 8; i++) {
		run(&ctx, "run 0.4 s");
		serve(&ctx, fd, &r, 60);
	}
	(void)!write(fd, "ack all\n", 8);
	serve(&ctx, fd, &r, 200);
	/* news unasked (an exercise's briefing), then the last word */
	run(&ctx, "exercise title Drill");
	serve(&ctx, fd, &r, 100);
	run(&ctx, "share off");
	take(fd, &r);
	put(argv[1], "real-start", r.buf, r.len);
	put_each(argv[1], &r, &hello);
	if ((at = last_of(&r, SHARE_FRAME)) < 0 || (last = malloc(sizeof *last))
	    == NULL)
		return fprintf(stderr, "gen-frames: no frame of the start\n"), 1;
	memcpy(last, r.buf + at + sizeof(share_hdr), sizeof *last);
	if (last->trend.n < 2 || last->snap.nev < 1)
		return fprintf(stderr, "gen-frames: the start's frame has %d "
		               "trend bins and %d events\n", last->trend.n,
		               last->snap.nev), 1;
	put_bad(argv[1], &hello, last);
	close(fd);
	ctx_free(&ctx);
	rmdir(tmpl);
	fclose(null);
	free(last);
	free(r.buf);
	free(hello.buf);
	return 0;
}
