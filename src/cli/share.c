/*
 * share.c - a shared session's socket, its place and its life: the
 * private directory, the listening socket, a stale one taken over, and
 * closing it all again.  Its connections are share_peer.c's, its
 * servicing share_poll.c's, what goes out share_frame.c's.
 */
#include "cli/share_impl.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/lineinput.h"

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
 * others.  It is checked through the descriptor it is opened as (never
 * following a link), and the socket is bound, its mode set and later
 * removed through that descriptor too (sh_at): a directory swapped for
 * a link after the check cannot take the socket elsewhere.  What is
 * wrong is said, with what would be accepted.
 */
static int
sh_dir(share_server *sv, char *err, size_t errlen)
{
	struct stat st;
	char *slash;
	int fd;

	slash = strrchr(sv->dir, '/');
	snprintf(sv->name, sizeof sv->name, "%s", slash ? slash + 1 : sv->dir);
	if (slash == NULL)
		snprintf(sv->dir, sizeof sv->dir, ".");
	else if (slash == sv->dir)
		slash[1] = '\0';
	else
		*slash = '\0';
	if (sv->name[0] == '\0')
		return snprintf(err, errlen, "share: '%s' names a directory; the "
		                "socket needs a file name in it", sv->path), -1;
	if (mkdir(sv->dir, 0700) == 0)
		sv->made_dir = 1;
	else if (errno != EEXIST)
		return snprintf(err, errlen, "share: cannot make the directory "
		                "'%s': %s", sv->dir, strerror(errno)), -1;
	fd = open(sv->dir, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
	if (fd < 0 && (errno == ELOOP || errno == ENOTDIR))
		return snprintf(err, errlen, "share: '%s' is not a directory "
		                "(a link or a file): the socket goes in a "
		                "directory of yours with mode 0700", sv->dir), -1;
	if (fd < 0 || fstat(fd, &st) != 0) {
		snprintf(err, errlen, "share: '%s': %s", sv->dir, strerror(errno));
		if (fd >= 0)
			close(fd);
		return -1;
	}
	sv->dfd = fd;
	sv->dir_dev = st.st_dev;
	sv->dir_ino = st.st_ino;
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

/* The socket's address through the directory's descriptor: the
 * descriptor's own name under /proc (Linux has no bindat or connectat;
 * the kernel resolves that name to the directory opened, whatever its
 * path now names).  -1 when it does not fit an address. */
static int
sh_at(const share_server *sv, struct sockaddr_un *sa, char *err,
      size_t errlen)
{
	int n;

	memset(sa, 0, sizeof *sa);
	sa->sun_family = AF_UNIX;
	n = snprintf(sa->sun_path, sizeof sa->sun_path, "/proc/self/fd/%d/%s",
	             sv->dfd, sv->name);
	if (n > 0 && (size_t)n < sizeof sa->sun_path)
		return 0;
	return snprintf(err, errlen, "share: the socket's name '%s' is too "
	                "long (at most %zu bytes in a directory)", sv->name,
	                sizeof sa->sun_path - (size_t)(n - (int)strlen(sv->name))
	                - 1), -1;
}

/* A socket left at the path by a session that ended without removing it
 * is taken over; a live one, or anything else there, is not. */
static int
sh_stale(const share_server *sv, const struct sockaddr_un *sa, char *err,
         size_t errlen)
{
	struct stat st;
	int fd, r;

	if (fstatat(sv->dfd, sv->name, &st, AT_SYMLINK_NOFOLLOW) != 0)
		return 0;
	if (!S_ISSOCK(st.st_mode))
		return snprintf(err, errlen, "share: '%s' exists and is not a "
		                "socket; choose another PATH", sv->path), -1;
	fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
	r = fd >= 0 ? connect(fd, (const struct sockaddr *)sa, sizeof *sa) : -1;
	if (fd >= 0)
		close(fd);
	if (r == 0)
		return snprintf(err, errlen, "share: '%s' is another session's "
		                "live socket; choose another PATH", sv->path), -1;
	unlinkat(sv->dfd, sv->name, 0);
	return 0;
}

/* The directory share made is removed when it is still the one made (a
 * directory put in its place is not ours to remove); failing, harmlessly,
 * when others use it. */
static void
sh_rmdir(const share_server *sv)
{
	struct stat st;

	if (sv->made_dir && lstat(sv->dir, &st) == 0 && S_ISDIR(st.st_mode) &&
	    st.st_dev == sv->dir_dev && st.st_ino == sv->dir_ino)
		rmdir(sv->dir);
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
	as_scenario_free(sv->air_sc);
	if (sv->dfd >= 0)
		close(sv->dfd);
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
	sv->dfd = -1;
	sv->level = 1;               /* the `share' running now */
	for (i = 0; i < SHARE_MAX_TRAINEES; i++)
		sv->peer[i].fd = -1;
	snprintf(sv->path, sizeof sv->path, "%s", path);
	snprintf(sv->dir, sizeof sv->dir, "%s", path);
	if (sh_dir(sv, err, errlen) != 0 || sh_at(sv, &sa, err, errlen) != 0 ||
	    sh_stale(sv, &sa, err, errlen) != 0) {
		sh_rmdir(sv);
		sh_free(sv);
		return -1;
	}
	sv->lfd = socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
	if (sv->lfd < 0 || bind(sv->lfd, (struct sockaddr *)&sa, sizeof sa) != 0 ||
	    fchmodat(sv->dfd, sv->name, 0600, 0) != 0 ||
	    listen(sv->lfd, SHARE_MAX_TRAINEES) != 0) {
		snprintf(err, errlen, "share: cannot listen at '%s': %s", path,
		         strerror(errno));
		if (sv->lfd >= 0) {
			close(sv->lfd);
			unlinkat(sv->dfd, sv->name, 0);
		}
		sh_rmdir(sv);
		sh_free(sv);
		return -1;
	}
	view_trend_clear(sv->trend);
	ctx->share = sv;
	share_hook(ctx, sv, 1);
	return 0;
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
	/* a line still waiting is answered, not dropped */
	for (int q = 0; q < sv->nqueue; q++) {
		share_peer *p = &sv->peer[sv->queue[q].slot];
		char m[SHARE_LINE_MAX + 64];

		if (p->fd < 0 || p->no != sv->queue[q].no)
			continue;
		snprintf(m, sizeof m, "%s: not run: the session closed",
		         sv->queue[q].line);
		(void)share_queue(p, SHARE_TEXT, m, strlen(m));
	}
	sv->nqueue = 0;
	for (int i = 0; i < SHARE_MAX_TRAINEES; i++)
		if (sv->peer[i].fd >= 0) {
			int fd = sv->peer[i].fd;

			(void)share_flush(&sv->peer[i]);
			sv->peer[i].fd = -1;
			share_drop(&sv->peer[i]);
			share_bye(fd, why != NULL ? why :
			       "session closed by the instructor");
		}
	close(sv->lfd);
	unlinkat(sv->dfd, sv->name, 0);
	sh_rmdir(sv);
	if (sv->waiting != NULL && sv->waiting == ctx->input)
		lineinput_set_wait(sv->waiting, NULL, NULL);
	share_hook(ctx, sv, 0);
	ctx->share = NULL;
	sh_free(sv);
}
