/*
 * share_peer.c - a shared session's connections: accepting a trainee
 * after checking who it is (SO_PEERCRED: the same user only, and at most
 * SHARE_MAX_TRAINEES), each one's queue of messages sent as far as the
 * socket takes them, and the command lines coming in.  Never blocking:
 * the instructor does not wait on a trainee, and a send to one that is
 * gone cannot raise SIGPIPE (MSG_NOSIGNAL).
 */
#define _GNU_SOURCE              /* accept4 */
#include "cli/share_impl.h"
#include "cli/share_client.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

/* Whatever p's queue holds, as far as the socket takes it now. */
int
share_flush(share_peer *p)
{
	while (p->outoff < p->outlen) {
		ssize_t n = send(p->fd, p->out + p->outoff, p->outlen - p->outoff,
		                 MSG_NOSIGNAL | MSG_DONTWAIT);

		if (n > 0) {
			p->outoff += (size_t)n;
		} else if (n < 0 && errno == EINTR) {
			continue;
		} else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
			return 0;
		} else {
			return -1;           /* the trainee is gone */
		}
	}
	p->outoff = p->outlen = 0;
	return 0;
}

int
share_queue(share_peer *p, int type, const void *data, size_t len)
{
	share_hdr h = { SHARE_MAGIC, SHARE_VERSION, (uint16_t)type,
	                (uint32_t)len };
	size_t need = sizeof h + len;

	if (p->outoff > 0 && p->outoff == p->outlen)
		p->outoff = p->outlen = 0;
	if (p->outlen + need > SHARE_OUT_MAX)
		return -1;
	if (p->outlen + need > p->outcap) {
		size_t cap = p->outlen + need + 65536;
		unsigned char *nb = realloc(p->out, cap);

		if (nb == NULL)
			return -1;
		p->out = nb;
		p->outcap = cap;
	}
	memcpy(p->out + p->outlen, &h, sizeof h);
	memcpy(p->out + p->outlen + sizeof h, data, len);
	p->outlen += need;
	return 0;
}

void
share_drop(share_peer *p)
{
	if (p->fd >= 0)
		close(p->fd);
	free(p->out);
	memset(p, 0, sizeof *p);
	p->fd = -1;
}

/* One last word to a connection, as far as the socket takes it. */
void
share_bye(int fd, const char *why)
{
	share_peer tmp;

	memset(&tmp, 0, sizeof tmp);
	tmp.fd = fd;
	if (share_queue(&tmp, SHARE_BYE, why, strlen(why)) == 0)
		(void)share_flush(&tmp);
	free(tmp.out);
	close(fd);
}

/* New connections: the same user only (the kernel says who connected),
 * and at most SHARE_MAX_TRAINEES. */
void
share_accept(share_server *sv)
{
	int fd, i;

	while ((fd = accept4(sv->lfd, NULL, NULL,
	                     SOCK_NONBLOCK | SOCK_CLOEXEC)) >= 0) {
		long uid = share_peer_uid(fd);
		share_hello h;
		char why[160];

		if (uid != (long)geteuid()) {
			snprintf(why, sizeof why, "refused: this session belongs to "
			         "uid %ld; a trainee's terminal must be the same "
			         "user's", (long)geteuid());
			share_bye(fd, why);
			share_note(sv, "share: refused a connection from uid %ld "
			           "(not yours)", uid);
			continue;
		}
		for (i = 0; i < SHARE_MAX_TRAINEES && sv->peer[i].fd >= 0; i++)
			;
		if (i == SHARE_MAX_TRAINEES) {
			snprintf(why, sizeof why, "refused: the session already has "
			         "%d trainees", SHARE_MAX_TRAINEES);
			share_bye(fd, why);
			share_note(sv, "share: refused a fifth trainee");
			continue;
		}
		sv->peer[i].fd = fd;
		sv->peer[i].no = ++sv->joined;
		sv->peer[i].need_frame = 1;
		sv->peer[i].need_brief = 1;
		memset(&h, 0, sizeof h);
		h.frame_size = sizeof(share_frame);
		h.snap_size = sizeof(view_snap);
		h.marks_size = sizeof(view_marks);
		h.trend_size = sizeof(view_trend);
		snprintf(h.program, sizeof h.program, "airstart %s", AS_VERSION);
		(void)share_queue(&sv->peer[i], SHARE_HELLO, &h, sizeof h);
		share_note(sv, "share: trainee %d joined", sv->peer[i].no);
	}
}

/* A whole line from p: a panel's word taken, an empty line passed over;
 * anything else waits its turn in the queue, or is refused with a reply
 * (a journal being replayed, the queue full). */
static void
sh_line(share_server *sv, share_peer *p, int at)
{
	const char *why = NULL;
	char m[SHARE_LINE_MAX + 160], full[96];

	if (p->overlong)
		why = "a command line of at most 511 bytes";
	else if (strcmp(p->in, SHARE_PANEL_LINE) == 0)
		p->panel = 1;
	else if (p->in[strspn(p->in, " \t\r")] == '\0')
		;                        /* nothing to run */
	else if (at == SHARE_AT_REPLAY || sv->replaying > 0)
		why = "refused: the instructor is replaying a journal; send it "
		      "again when the replay ends";
	else if (sv->nqueue == SHARE_QUEUE)
		why = (snprintf(full, sizeof full, "refused: %d commands wait "
		                "already in the instructor's session; send it "
		                "again", SHARE_QUEUE), full);
	else {
		share_wait *w = &sv->queue[sv->nqueue++];

		w->slot = (int)(p - sv->peer);
		w->no = p->no;
		memcpy(w->line, p->in, p->inlen + 1);
	}
	if (why != NULL && !p->overlong) {
		snprintf(m, sizeof m, "%s: %s", p->in, why);
		why = m;
		p->refused++;
	}
	if (why != NULL)
		(void)share_queue(p, SHARE_TEXT, why, strlen(why));
	p->inlen = 0;
	p->overlong = 0;
}

/* What a trainee sent, cut into lines (sh_line); 0, or -1 when it is
 * gone.  A trainee that shut its write side stays until its lines are
 * answered (p->eof); a last line without its newline counts. */
int
share_read(cmd_ctx *ctx, share_server *sv, share_peer *p, int at)
{
	char buf[1024];

	(void)ctx;
	while (!p->eof) {
		ssize_t n = recv(p->fd, buf, sizeof buf, MSG_DONTWAIT);

		if (n == 0) {
			p->eof = 1;
			if (p->inlen > 0 || p->overlong) {
				p->in[p->inlen] = '\0';
				sh_line(sv, p, at);
			}
			break;
		}
		if (n < 0)
			return errno == EAGAIN || errno == EWOULDBLOCK ||
			       errno == EINTR ? 0 : -1;
		for (ssize_t i = 0; i < n; i++) {
			if (buf[i] != '\n') {
				if (p->inlen < SHARE_LINE_MAX)
					p->in[p->inlen++] = buf[i];
				else
					p->overlong = 1;
				continue;
			}
			p->in[p->inlen] = '\0';
			sh_line(sv, p, at);
		}
	}
	return 0;
}
