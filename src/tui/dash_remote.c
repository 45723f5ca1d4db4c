/*
 * dash_remote.c - a trainee's terminal joined to a shared session.  The
 * panel is the instructor's dashboard's own drawing (dash_draw) on a
 * column filled from each frame received: nothing is simulated here, so
 * the trainee sees exactly the session, as filtered by the instructor's
 * side.  Keys and command lines go to the session as text; its answers
 * show in the message line (several lines: in the event pane).  When the
 * instructor closes the session the terminal leaves at once, saying so.
 */
#include "tui/dash_remote.h"

#include <math.h>
#include <poll.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include <curses.h>

#include "cli/share_client.h"
#include "cli/share_proto.h"
#include "tui/dash_impl.h"
#include "view/estimate.h"

#define REMOTE_FRAME_MS 40       /* the screen is drawn 25 times a second */
#define REMOTE_MSG_S 5.0         /* a message stands this long */
#define REMOTE_WAIT_MS 5000      /* batch: longest wait for an answer */

static double
rm_wall(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void
rm_frame(dash *d, const share_frame *f, char *title, size_t tlen)
{
	dash_col *col = &d->col[0];

	snprintf(title, tlen, "%s", f->scenario);
	d->ctx->frozen = f->frozen;
	col->snap = f->snap;
	col->mk = f->mk;
	tui_state_of(&col->snap, &col->state);
	/* a plant: the plant view's rows, the chosen engine's trend
	 * gathered here from the frames (dash_plant.c) */
	d->pl_remote = f->plant;
	if (f->plant) {
		d->pl = f->pl;
		plant_view_trend(d, f->pl.sel, f->snap.started);
	} else {
		col->trend = f->trend;
	}
}

/* An answer of the session, or its news (what: "the answer", "from the
 * instructor"): one line in the message line, more in the event pane as
 * the `:' line's output shows (the message line says so). */
static void
rm_text(dash *d, const char *text, size_t len, const char *what)
{
	char *s = malloc(len + 1), *line, *save = NULL;
	int alarm;

	if (s == NULL)
		return;
	memcpy(s, text, len);
	s[len] = '\0';
	alarm = strstr(s, "not allowed") != NULL ||
	        strstr(s, "not a command") != NULL ||
	        strncmp(s, "error", 5) == 0;
	d->nout = 0;
	for (line = strtok_r(s, "\n", &save); line != NULL;
	     line = strtok_r(NULL, "\n", &save))
		if (d->nout < DASH_OUT_LINES)
			snprintf(d->out[d->nout++], sizeof d->out[0], "%s", line);
	if (d->nout > 1)
		dash_message(d, alarm, "%s: %d lines above (a key closes them)",
		             what, d->nout);
	else if (d->nout == 1)
		dash_message(d, alarm, "%s", d->out[0]);
	if (d->nout <= 1)
		d->nout = 0;
	free(s);
}

/* Everything that has arrived; -1 when the session is over (why in
 * msg). */
static int
rm_take(dash *d, share_client *c, char *title, size_t tlen, char *msg,
        size_t msglen)
{
	const void *p;
	size_t len;
	int t;

	while ((t = share_client_next(c, &p, &len, msg, msglen)) > 0) {
		if (t == SHARE_FRAME)
			rm_frame(d, p, title, tlen);
		else if (t == SHARE_TEXT || t == SHARE_NEWS)
			rm_text(d, p, len, t == SHARE_NEWS ? "from the instructor" :
			        "the answer");
	}
	return t;
}

/* Until q, a signal or the session's end: how it ended. */
static enum share_join_end
rm_loop(dash *d, share_client *c, char *title, size_t tlen, char *msg,
        size_t msglen)
{
	while (!d->leave && term_signal() == 0) {
		double now = rm_wall();
		int ch;

		if (rm_take(d, c, title, tlen, msg, msglen) < 0)
			return share_client_end(c);
		d->blink_on = fmod(now, 1.0) < 0.5;
		if (d->msg[0] != '\0' && now - d->msg_wall > REMOTE_MSG_S)
			d->msg[0] = '\0';
		dash_draw(d);
		d->frames++;
		term_timeout(REMOTE_FRAME_MS);
		ch = getch();
		while (ch != ERR && !d->leave) {
			dash_key(d, ch);
			term_timeout(0);
			ch = getch();
		}
	}
	msg[0] = '\0';               /* q: nothing to add */
	return SHARE_JOIN_LEFT;
}

int
tui_join(const char *path, char *msg, size_t msglen)
{
	share_client *c;
	as_scenario *sc;
	cmd_ctx *ctx = NULL;
	dash *d = NULL;
	char title[64] = "";
	int r = share_join_status(SHARE_JOIN_FAILED);

	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))
		return snprintf(msg, msglen, "join: the trainee's panel needs a "
		                "terminal"), r;
	if ((c = share_client_open(path, msg, msglen)) == NULL)
		return r;
	/* a panel: the answers leave out the events its pane lists (a failed
	 * send shows as the session's end in the loop) */
	{
		char why[256];

		(void)share_client_send(c, SHARE_PANEL_LINE, why, sizeof why);
	}
	/* a context for the panel's own needs (its title's fallback, the
	 * freeze flag); the session itself is the instructor's */
	sc = as_scenario_new_default(msg, msglen);
	ctx = calloc(1, sizeof *ctx);
	d = calloc(1, sizeof *d);
	if (sc == NULL || ctx == NULL || d == NULL) {
		as_scenario_free(sc);
		snprintf(msg, msglen, "join: out of memory");
		goto out;
	}
	ctx_init(ctx, sc, stdout, stderr);
	d->ctx = ctx;
	d->ncols = 1;
	d->speed = 3;
	d->trainee = 1;
	d->remote = c;
	d->title = title;
	d->col[0].est_bar = NAN;
	d->pl_shown = -1;
	view_marks_from(sc, &d->col[0].mk);
	if (term_open(&d->caps, msg, msglen) != 0)
		goto out;
	dash_message(d, 0, "joined %s: s start  ? keys  q leave", path);
	/* refused, another build, a bad frame: an error; closed by the
	 * instructor: said; the batch join ends by the same table */
	r = share_join_status(rm_loop(d, c, title, sizeof title, msg, msglen));
	term_close();
out:
	if (ctx != NULL && ctx->ses.sc != NULL)
		ctx_free(ctx);
	free(ctx);
	free(d);
	share_client_free(c);
	return r;
}

/* Until a message of type want (or the end); its payload printed when
 * it is text.  0, or -1 with why in msg and in *end. */
static int
rm_batch_wait(share_client *c, int want, FILE *out, char *msg, size_t msglen,
              enum share_join_end *end)
{
	struct pollfd pf = { share_client_fd(c), POLLIN, 0 };

	for (;;) {
		const void *p;
		size_t len;
		int t = share_client_next(c, &p, &len, msg, msglen);

		if (t < 0)
			return *end = share_client_end(c), -1;
		if (t == SHARE_TEXT || t == SHARE_NEWS)
			fprintf(out, "%.*s\n", (int)len, (const char *)p);
		if (t == want)
			return 0;
		if (t == 0 && poll(&pf, 1, REMOTE_WAIT_MS) == 0) {
			*end = SHARE_JOIN_FAILED;
			return snprintf(msg, msglen, "the instructor's session did "
			                "not answer within %d s", REMOTE_WAIT_MS / 1000),
			       -1;
		}
	}
}

int
tui_join_batch(const char *path, FILE *in, FILE *out, FILE *err)
{
	char msg[512], line[SHARE_LINE_MAX + 2];
	share_client *c = share_client_open(path, msg, sizeof msg);
	enum share_join_end end = SHARE_JOIN_LEFT;
	int over, st;

	if (c == NULL) {
		fprintf(err, "airstart: %s\n", msg);
		return share_join_status(SHARE_JOIN_FAILED);
	}
	over = rm_batch_wait(c, SHARE_HELLO, out, msg, sizeof msg, &end) != 0;
	while (!over && fgets(line, sizeof line, in) != NULL) {
		line[strcspn(line, "\r\n")] = '\0';
		if (line[0] == '\0')
			continue;
		if (share_client_send(c, line, msg, sizeof msg) != 0) {
			end = share_client_end(c);
			over = 1;
		} else {
			over = rm_batch_wait(c, SHARE_TEXT, out, msg, sizeof msg,
			                     &end) != 0;
		}
	}
	fflush(out);
	/* the same table as the terminal's panel: the instructor closing the
	 * session is a clean end, said on the output */
	st = share_join_status(end);
	if (over)
		fprintf(st == 0 ? out : err, "%s%s\n", st ? "airstart: " : "",
		        msg);
	share_client_free(c);
	return st;
}
