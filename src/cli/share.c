/*
 * share.c - the socket half of a shared session: the private directory,
 * the listening socket, accepting a trainee after checking who it is
 * (SO_PEERCRED: the same user only), and each trainee's queues, all
 * non-blocking so that the instructor never waits on a trainee.  What
 * goes out and what a trainee's command does is share_frame.c's.
 */
#define _GNU_SOURCE              /* struct ucred, accept4 */
#include "cli/share_impl.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <poll.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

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

void
share_default_path(char *buf, size_t len)
{
	const char *rt = getenv("XDG_RUNTIME_DIR");

	if (rt != NULL && rt[0] == '/')
		snprintf(buf, len, "%s/airstart/session-%ld.sock", rt,
		         (long)getpid());
	else
		snprintf(buf, len, "/tmp/airstart-%ld/session-%ld.sock",
		         (long)geteuid(), (long)getpid());
}

/*
 * The socket's directory keeps everyone else out: made with mode 0700
 * when missing (its parent must exist), else it must be a real directory
 * (not a link someone else planted), ours, and closed to the group and
 * others.  What is wrong is said, with what would be accepted.
 */
static int
sh_dir(share_server *sv, char *err, size_t errlen)
{
	struct stat st;
	char *slash;

	slash = strrchr(sv->dir, '/');
	if (slash == NULL)
		snprintf(sv->dir, sizeof sv->dir, ".");
	else if (slash == sv->dir)
		slash[1] = '\0';
	else
		*slash = '\0';
	if (lstat(sv->dir, &st) != 0 && errno == ENOENT) {
		if (mkdir(sv->dir, 0700) != 0)
			return snprintf(err, errlen, "share: cannot make the "
			                "directory '%s': %s", sv->dir,
			                strerror(errno)), -1;
		sv->made_dir = 1;
		if (lstat(sv->dir, &st) != 0)
			return snprintf(err, errlen, "share: '%s': %s", sv->dir,
			                strerror(errno)), -1;
	} else if (lstat(sv->dir, &st) != 0) {
		return snprintf(err, errlen, "share: '%s': %s", sv->dir,
		                strerror(errno)), -1;
	}
	if (!S_ISDIR(st.st_mode))
		return snprintf(err, errlen, "share: '%s' is not a directory "
		                "(a link or a file): the socket goes in a "
		                "directory of yours with mode 0700", sv->dir), -1;
	if (st.st_uid != geteuid())
		return snprintf(err, errlen, "share: the directory '%s' belongs "
		                "to uid %ld, not to you (uid %ld): the socket goes "
		                "in a directory of yours with mode 0700", sv->dir,
		                (long)st.st_uid, (long)geteuid()), -1;
	if ((st.st_mode & 077) != 0)
		return snprintf(err, errlen, "share: the directory '%s' has mode "
		                "%04o: the group or others may open it; the socket "
		                "needs a directory only you can open (chmod 700 "
		                "'%s', or another PATH)", sv->dir,
		                (unsigned)(st.st_mode & 07777), sv->dir), -1;
	return 0;
}

/* A socket left at path by a session that ended without removing it is
 * taken over; a live one, or anything else there, is not. */
static int
sh_stale(const struct sockaddr_un *sa, char *err, size_t errlen)
{
	struct stat st;
	int fd, r;

	if (lstat(sa->sun_path, &st) != 0)
		return 0;
	if (!S_ISSOCK(st.st_mode))
		return snprintf(err, errlen, "share: '%s' exists and is not a "
		                "socket; choose another PATH", sa->sun_path), -1;
	fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
	r = fd >= 0 ? connect(fd, (const struct sockaddr *)sa, sizeof *sa) : -1;
	if (fd >= 0)
		close(fd);
	if (r == 0)
		return snprintf(err, errlen, "share: '%s' is another session's "
		                "live socket; choose another PATH", sa->sun_path),
		       -1;
	unlink(sa->sun_path);
	return 0;
}

static void
sh_free(share_server *sv)
{
	if (sv == NULL)
		return;
	free(sv->frame);
	free(sv->sent);
	free(sv->trend);
	as_sim_free(sv->preview);
	free(sv);
}

int
share_open(cmd_ctx *ctx, const char *path, char *err, size_t errlen)
{
	struct sockaddr_un sa;
	share_server *sv;
	char def[sizeof sa.sun_path];
	int i;

	if (path == NULL) {
		share_default_path(def, sizeof def);
		path = def;
	}
	if (strlen(path) >= sizeof sa.sun_path)
		return snprintf(err, errlen, "share: a socket path of at most %zu "
		                "bytes", sizeof sa.sun_path - 1), -1;
	sv = calloc(1, sizeof *sv);
	if (sv == NULL || (sv->frame = calloc(1, sizeof *sv->frame)) == NULL ||
	    (sv->sent = calloc(1, sizeof *sv->sent)) == NULL ||
	    (sv->trend = calloc(1, sizeof *sv->trend)) == NULL) {
		sh_free(sv);
		return snprintf(err, errlen, "share: out of memory"), -1;
	}
	sv->lfd = -1;
	for (i = 0; i < SHARE_MAX_TRAINEES; i++)
		sv->peer[i].fd = -1;
	snprintf(sv->path, sizeof sv->path, "%s", path);
	snprintf(sv->dir, sizeof sv->dir, "%s", path);
	memset(&sa, 0, sizeof sa);
	sa.sun_family = AF_UNIX;
	memcpy(sa.sun_path, path, strlen(path) + 1);
	if (sh_dir(sv, err, errlen) != 0 || sh_stale(&sa, err, errlen) != 0) {
		sh_free(sv);
		return -1;
	}
	sv->lfd = socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
	if (sv->lfd < 0 || bind(sv->lfd, (struct sockaddr *)&sa, sizeof sa) != 0 ||
	    chmod(path, 0600) != 0 || listen(sv->lfd, SHARE_MAX_TRAINEES) != 0) {
		snprintf(err, errlen, "share: cannot listen at '%s': %s", path,
		         strerror(errno));
		if (sv->lfd >= 0) {
			close(sv->lfd);
			unlink(path);
		}
		if (sv->made_dir)
			rmdir(sv->dir);
		sh_free(sv);
		return -1;
	}
	trend_clear(sv->trend);
	sv->est_bar = NAN;
	ctx->share = sv;
	share_hook(ctx, sv, 1);
	return 0;
}

/* Whatever p's queue holds, as far as the socket takes it now. */
static int
sh_flush(share_peer *p)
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

static void
sh_drop(share_peer *p)
{
	if (p->fd >= 0)
		close(p->fd);
	free(p->out);
	memset(p, 0, sizeof *p);
	p->fd = -1;
}

/* One last word to a connection, as far as the socket takes it. */
static void
sh_bye(int fd, const char *why)
{
	share_peer tmp;

	memset(&tmp, 0, sizeof tmp);
	tmp.fd = fd;
	if (share_queue(&tmp, SHARE_BYE, why, strlen(why)) == 0)
		(void)sh_flush(&tmp);
	free(tmp.out);
	close(fd);
}

/* New connections: the same user only (the kernel says who connected),
 * and at most SHARE_MAX_TRAINEES. */
static void
sh_accept(share_server *sv)
{
	int fd, i;

	while ((fd = accept4(sv->lfd, NULL, NULL,
	                     SOCK_NONBLOCK | SOCK_CLOEXEC)) >= 0) {
		struct ucred cr;
		socklen_t cl = sizeof cr;
		share_hello h;
		char why[160];

		if (getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &cr, &cl) != 0 ||
		    cr.uid != geteuid()) {
			snprintf(why, sizeof why, "refused: this session belongs to "
			         "uid %ld; a trainee's terminal must be the same "
			         "user's", (long)geteuid());
			sh_bye(fd, why);
			share_note(sv, "share: refused a connection from uid %ld "
			           "(not yours)", (long)cr.uid);
			continue;
		}
		for (i = 0; i < SHARE_MAX_TRAINEES && sv->peer[i].fd >= 0; i++)
			;
		if (i == SHARE_MAX_TRAINEES) {
			snprintf(why, sizeof why, "refused: the session already has "
			         "%d trainees", SHARE_MAX_TRAINEES);
			sh_bye(fd, why);
			share_note(sv, "share: refused a fifth trainee");
			continue;
		}
		sv->peer[i].fd = fd;
		sv->peer[i].no = ++sv->joined;
		sv->peer[i].need_frame = 1;
		memset(&h, 0, sizeof h);
		h.frame_size = sizeof(share_frame);
		h.snap_size = sizeof(tui_snap);
		h.marks_size = sizeof(tui_marks);
		h.trend_size = sizeof(trend_buf);
		snprintf(h.program, sizeof h.program, "airstart %s", AS_VERSION);
		(void)share_queue(&sv->peer[i], SHARE_HELLO, &h, sizeof h);
		share_note(sv, "share: trainee %d joined", sv->peer[i].no);
	}
}

/* What a trainee sent: whole lines run, at most a few a poll so that a
 * flood cannot hold the instructor up; 0, or -1 when it left. */
static int
sh_read(cmd_ctx *ctx, share_server *sv, share_peer *p)
{
	char buf[1024];
	int lines = 0;

	for (;;) {
		ssize_t n = recv(p->fd, buf, sizeof buf, MSG_DONTWAIT);

		if (n == 0)
			return -1;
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
			if (p->overlong) {
				const char *m = "a command line of at most 511 bytes";

				(void)share_queue(p, SHARE_TEXT, m, strlen(m));
			} else if (p->inlen > 0 && lines++ < 8) {
				share_run_line(ctx, sv, p, p->in);
			}
			p->inlen = 0;
			p->overlong = 0;
		}
	}
}

static void
sh_deliver(cmd_ctx *ctx, share_server *sv, char *note, size_t notelen)
{
	for (int i = 0; i < sv->nnote; i++) {
		if (note != NULL)
			snprintf(note, notelen, "%s", sv->note[i]);
		else
			fprintf(ctx->err, "%s\n", sv->note[i]);
	}
	if (note == NULL)
		fflush(ctx->err);
	sv->nnote = 0;
}

/* The socket's work for now, without printing the news. */
static int
sh_service(cmd_ctx *ctx)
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
	sh_accept(sv);
	for (i = 0; i < SHARE_MAX_TRAINEES; i++) {
		share_peer *p = &sv->peer[i];

		if (p->fd >= 0 && sh_read(ctx, sv, p) != 0) {
			share_note(sv, "share: trainee %d left", p->no);
			sh_drop(p);
		}
	}
	share_hook(ctx, sv, 1);
	now = share_wall();
	for (i = 0; i < SHARE_MAX_TRAINEES; i++) {
		share_peer *p = &sv->peer[i];

		if (p->fd < 0)
			continue;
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
		if (sh_flush(p) != 0 || p->outlen >= SHARE_OUT_MAX / 2) {
			share_note(sv, "share: trainee %d %s", p->no,
			           p->outlen >= SHARE_OUT_MAX / 2 ?
			           "dropped (too slow to take the frames)" : "left");
			sh_drop(p);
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
	int r = sh_service(ctx);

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
		if (sv != NULL && sh_service(ctx) != 0 && sv->nnote > 0) {
			fputs("\r\033[K", stdout);
			fflush(stdout);
			sh_deliver(ctx, sv, NULL, 0);
			lineinput_redraw(ctx->input);
		}
		if (r > 0 && (pf[0].revents & (POLLIN | POLLHUP | POLLERR)))
			return 0;
		if (r < 0)
			return 0;            /* let the read say what is wrong */
	}
}

const char *
share_path(const cmd_ctx *ctx)
{
	return ctx->share != NULL ? ctx->share->path : NULL;
}

int
share_trainees(const cmd_ctx *ctx)
{
	int n = 0;

	for (int i = 0; ctx->share != NULL && i < SHARE_MAX_TRAINEES; i++)
		n += ctx->share->peer[i].fd >= 0;
	return n;
}

void
share_close(cmd_ctx *ctx, const char *why)
{
	share_server *sv = ctx->share;

	if (sv == NULL)
		return;
	for (int i = 0; i < SHARE_MAX_TRAINEES; i++)
		if (sv->peer[i].fd >= 0) {
			int fd = sv->peer[i].fd;

			(void)sh_flush(&sv->peer[i]);
			sv->peer[i].fd = -1;
			sh_drop(&sv->peer[i]);
			sh_bye(fd, why != NULL ? why :
			       "session closed by the instructor");
		}
	close(sv->lfd);
	unlink(sv->path);
	if (sv->made_dir)
		rmdir(sv->dir);     /* fails, harmlessly, when others use it */
	if (sv->waiting != NULL && sv->waiting == ctx->input)
		lineinput_set_wait(sv->waiting, NULL, NULL);
	share_hook(ctx, sv, 0);
	ctx->share = NULL;
	sh_free(sv);
}
