/*
 * share_poll.c - servicing a shared session: once per call, new
 * trainees, their commands and a frame when the session changed (at most
 * SHARE_FRAME_S apart), and the news for the instructor; and the wait of
 * the prompt, which services the socket while no key comes.
 */
#include "cli/share_impl.h"

#include <errno.h>
#include <poll.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "cli/lineinput.h"

double
share_wall(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void
share_note(share_server *sv, const char *fmt, ...)
{
	va_list ap;

	if (sv->nnote == SHARE_NOTES) {
		memmove(sv->note[0], sv->note[1],
		        (SHARE_NOTES - 1) * sizeof sv->note[0]);
		sv->nnote--;
	}
	va_start(ap, fmt);
	vsnprintf(sv->note[sv->nnote++], sizeof sv->note[0], fmt, ap);
	va_end(ap);
}

static void
sh_deliver(cmd_ctx *ctx, share_server *sv, char *note, size_t notelen)
{
	for (int i = 0; i < sv->nnote; i++) {
		if (note != NULL)
			snprintf(note, notelen, "%s", sv->note[i]);
		else
			fprintf(ctx->io.err, "%s\n", sv->note[i]);
	}
	if (note == NULL)
		fflush(ctx->io.err);
	sv->nnote = 0;
}

/* The socket's work for now, without printing the news. */
static int
share_service(cmd_ctx *ctx)
{
	share_server *sv = ctx->share;
	double now;
	int i, changed = -1, queued = 0;

	if (sv == NULL)
		return 0;
	if (sv->busy)
		return SHARE_ON;
	sv->busy = 1;
	sv->ran = 0;
	share_accept(sv);
	for (i = 0; i < SHARE_MAX_TRAINEES; i++) {
		share_peer *p = &sv->peer[i];

		if (p->fd >= 0 && share_read(ctx, sv, p) != 0) {
			share_note(sv, "share: trainee %d left", p->no);
			share_drop(p);
		}
	}
	share_news(ctx, sv);
	share_hook(ctx, sv, 1);
	now = share_wall();
	for (i = 0; i < SHARE_MAX_TRAINEES; i++) {
		share_peer *p = &sv->peer[i];

		if (p->fd < 0)
			continue;
		if (p->outoff < p->outlen && p->behind == 0)
			p->behind = now;
		else if (p->outoff == p->outlen)
			p->behind = 0;
		if (p->outoff == p->outlen &&
		    (p->need_frame || now - sv->last_send >= SHARE_FRAME_S)) {
			if (changed < 0)
				changed = share_build(ctx, sv);
			if (changed || p->need_frame) {
				/* a trainee still taking the last frame skips
				 * this one: it gets the next */
				if (share_queue(p, SHARE_FRAME, sv->frame,
				                sizeof *sv->frame) == 0) {
					p->need_frame = 0;
					queued = 1;
				}
			}
		}
		if (share_flush(p) != 0) {
			share_note(sv, "share: trainee %d left", p->no);
			share_drop(p);
		} else if (p->outlen >= SHARE_OUT_MAX / 2 || (p->behind > 0 &&
		           now - p->behind > SHARE_BEHIND_S)) {
			share_note(sv, "share: trainee %d dropped (it took no frame "
			           "for %.0f s)", p->no, SHARE_BEHIND_S);
			share_drop(p);
		}
	}
	if (queued) {
		memcpy(sv->sent, sv->frame, sizeof *sv->frame);
		sv->last_send = now;
	}
	/* the prompt's wait, which polls us between keys; a prompt that
	 * is no longer ctx->input may be freed already: left alone (its wait
	 * does nothing once the session is not shared) */
	if (ctx->input != sv->waiting) {
		sv->waiting = ctx->input;
		lineinput_set_wait(sv->waiting, share_prompt_wait, ctx);
	}
	sv->busy = 0;
	return SHARE_ON | (sv->ran ? SHARE_RAN : 0);
}

int
share_poll(cmd_ctx *ctx, char *note, size_t notelen)
{
	int r = share_service(ctx);

	if (r != 0 && ctx->share->nnote > 0 && !ctx->share->busy) {
		sh_deliver(ctx, ctx->share, note, notelen);
		if (note != NULL)
			r |= SHARE_NOTE;
	}
	return r;
}

/*
 * The prompt waits on its terminal here while the session is shared:
 * the socket is serviced as it needs, and news is printed above the line
 * being typed, which is then drawn again.  A signal (Ctrl-C) returns -1
 * so that the prompt can abandon the line.
 */
int
share_prompt_wait(void *ud, int fd)
{
	cmd_ctx *ctx = ud;

	for (;;) {
		struct pollfd pf[2 + SHARE_MAX_TRAINEES];
		share_server *sv = ctx->share;
		int n = 0, r;

		pf[n].fd = fd;
		pf[n++].events = POLLIN;
		if (sv != NULL) {
			pf[n].fd = sv->lfd;
			pf[n++].events = POLLIN;
			for (int i = 0; i < SHARE_MAX_TRAINEES; i++)
				if (sv->peer[i].fd >= 0) {
					pf[n].fd = sv->peer[i].fd;
					pf[n++].events = (short)(POLLIN |
					    (sv->peer[i].outoff < sv->peer[i].outlen ?
					     POLLOUT : 0));
				}
		}
		/* a frame held back by the rate limit goes out within 0.1 s */
		r = poll(pf, (nfds_t)n, sv != NULL ? 100 : -1);
		if (r < 0 && errno == EINTR) {
			if (ctx->interrupt != NULL && *ctx->interrupt)
				return -1;
			continue;
		}
		if (sv != NULL && share_service(ctx) != 0 && sv->nnote > 0) {
			char prompt[256];

			fputs("\r\033[K", stdout);
			fflush(stdout);
			sh_deliver(ctx, sv, NULL, 0);
			ctx_prompt(ctx, prompt, sizeof prompt);
			lineinput_redraw(ctx->input, prompt);
		}
		if (r > 0 && (pf[0].revents & (POLLIN | POLLHUP | POLLERR)))
			return 0;
		if (r < 0)
			return 0;            /* let the read say what is wrong */
	}
}
