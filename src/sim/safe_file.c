/*
 * safe_file.c - writing a file so that nothing is lost on failure: a
 * regular file is written beside its target under a temporary name,
 * flushed to disk and renamed over it, so a reader never sees half a file
 * and a failed write leaves the old one as it was.  A symbolic link is
 * followed (the rename is beside its target, the link stays); a FIFO or a
 * device is written through, never replaced.  The rules are in files.h.
 */
#include "airstart/files.h"

#include <dirent.h>
#include <errno.h>
#include <signal.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "sim/scenario_files.h"

/* The file a save writes: path itself, or the end of its chain of
 * symbolic links (which may not exist yet), so that the rename replaces
 * the target and never the link.  -1 with errno on a loop or a long path. */
static int save_target(const char *path, char *out, size_t len)
{
	char cur[AS_PATH_MAX], link[AS_PATH_MAX], dir[AS_PATH_MAX];
	struct stat st;

	if (strlen(path) >= sizeof cur) {
		errno = ENAMETOOLONG;
		return -1;
	}
	memcpy(cur, path, strlen(path) + 1);
	for (int hops = 0; hops < 32; hops++) {
		if (lstat(cur, &st) != 0 || !S_ISLNK(st.st_mode)) {
			if (strlen(cur) >= len) {
				errno = ENAMETOOLONG;
				return -1;
			}
			memcpy(out, cur, strlen(cur) + 1);
			return 0;
		}
		ssize_t n = readlink(cur, link, sizeof link - 1);
		if (n < 0)
			return -1;
		link[n] = '\0';
		sc_dir_part(cur, dir, sizeof dir);
		int k = link[0] == '/' || !dir[0] ?
		        snprintf(cur, sizeof cur, "%s", link) :
		        snprintf(cur, sizeof cur, "%s/%s", dir, link);
		if (k < 0 || (size_t)k >= sizeof cur) {
			errno = ENAMETOOLONG;
			return -1;
		}
	}
	errno = ELOOP;
	return -1;
}

struct as_file_out {
	FILE *fp;
	int through;                  /* a FIFO or a device, written in place */
	char path[AS_PATH_MAX];       /* as the caller named it, for messages */
	char target[AS_PATH_MAX];     /* the end of its links */
	char tmp[AS_PATH_MAX + 32];   /* the temporary beside target; "" when
	                                 through */
};

#define FIFO_WAIT_TRIES 100   /* of 10 ms */

/* The descriptor (1 or 2) of the process's own standard output or error
 * when path names the same open file (/dev/fd/1,
 * /proc/self/fd/2, or the file they were redirected to), else -1. */
static int own_stream(const char *path)
{
	struct stat st, own;

	if (stat(path, &st) != 0)
		return -1;
	for (int fd = STDOUT_FILENO; fd <= STDERR_FILENO; fd++)
		if (fstat(fd, &own) == 0 && own.st_dev == st.st_dev &&
		    own.st_ino == st.st_ino)
			return fd;
	return -1;
}

/* The writer's stream on its descriptor fd (taken: closed on failure):
 * the temporary's, or a file's written in place, appending where fd was
 * opened to append.  0, or -1 with the reason and errno. */
static int file_stream(as_file_out *f, int fd, char *err, size_t errlen)
{
	f->fp = fdopen(fd, (fcntl(fd, F_GETFL) & O_APPEND) ? "a" : "w");
	if (f->fp == NULL) {
		int e = errno;
		close(fd);
		snprintf(err, errlen, "%s: %s", f->path, strerror(e));
		errno = e;
		return -1;
	}
	return 0;
}

/* The process's own output is written through a copy of its descriptor:
 * the same offset and the same append flag, so what was printed before
 * and after stays (a reopen by name would start at byte 0 of a
 * redirected file, and a rename would replace it). */
static int begin_own(as_file_out *f, int own, char *err, size_t errlen)
{
	fflush(NULL);   /* what the session printed comes first */
	int fd = dup(own);

	if (fd < 0) {
		snprintf(err, errlen, "%s: %s", f->path, strerror(errno));
		return -1;
	}
	f->through = 1;
	return file_stream(f, fd, err, errlen);
}

/* A FIFO or a device is opened in place: its reader gets what is written.
 * A FIFO nobody reads is an error after a second (O_NONBLOCK), not a
 * hang.  It is opened by the name given: a descriptor's link in /proc
 * (pipe:[N]) names no file that a link chain could reach. */
static int begin_through(as_file_out *f, char *err, size_t errlen)
{
	int fd = open(f->path, O_WRONLY | O_NONBLOCK);

	/* a reader started just before the write may not have opened its end
	 * yet: give it a moment, never more */
	for (int i = 0; fd < 0 && errno == ENXIO && i < FIFO_WAIT_TRIES; i++) {
		struct timespec nap = { 0, 10 * 1000 * 1000 };
		nanosleep(&nap, NULL);
		fd = open(f->path, O_WRONLY | O_NONBLOCK);
	}
	if (fd < 0) {
		if (errno == ENXIO)
			snprintf(err, errlen, "%s: a FIFO that no process reads "
			         "(waited 1 s); start its reader first", f->path);
		else
			snprintf(err, errlen, "%s: %s", f->path, strerror(errno));
		return -1;
	}
	fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
	f->through = 1;
	return file_stream(f, fd, err, errlen);
}

/* The process number in a temporary's name "BASE.tmp.PID.XXXXXX", or 0
 * when name is not one of base's temporaries. */
static long stale_pid(const char *name, const char *base)
{
	size_t n = strlen(base);
	char *end;

	if (strncmp(name, base, n) != 0 || strncmp(name + n, ".tmp.", 5) != 0)
		return 0;
	long pid = strtol(name + n + 5, &end, 10);
	if (end == name + n + 5 || pid <= 0 || *end != '.' || strlen(end) != 7)
		return 0;
	return pid;
}

/* The temporaries of target that a process left when it was killed in
 * the middle of a write: removed once that process is gone.  A live one
 * (another session writing the same file) is left alone; so is anything
 * that is not a regular file. */
static void remove_stale(const char *target)
{
	char dir[AS_PATH_MAX], old[2 * AS_PATH_MAX + 2];
	const char *base = strrchr(target, '/');
	struct dirent *e;
	struct stat st;
	DIR *d;

	base = base != NULL ? base + 1 : target;
	sc_dir_part(target, dir, sizeof dir);
	if ((d = opendir(dir[0] ? dir : ".")) == NULL)
		return;
	while ((e = readdir(d)) != NULL) {
		long pid = stale_pid(e->d_name, base);

		if (pid == 0 || pid == (long)getpid() ||
		    kill((pid_t)pid, 0) == 0 || errno != ESRCH)
			continue;
		snprintf(old, sizeof old, "%s%s%s", dir, dir[0] ? "/" : "",
		         e->d_name);
		if (lstat(old, &st) == 0 && S_ISREG(st.st_mode))
			unlink(old);
	}
	closedir(d);
}

/* The temporary beside f->target, with the old file's mode. */
static int begin_temp(as_file_out *f, mode_t mode, char *err, size_t errlen)
{
	int n = snprintf(f->tmp, sizeof f->tmp, "%s.tmp.%ld.XXXXXX", f->target,
	                 (long)getpid());

	if (n < 0 || (size_t)n >= sizeof f->tmp) {
		snprintf(err, errlen, "cannot write: no or too long a file name");
		return -1;
	}
	remove_stale(f->target);
	int fd = mkstemp(f->tmp);
	if (fd < 0) {
		int e = errno;
		snprintf(err, errlen, "%s: cannot create a temporary file beside "
		         "it: %s", f->path, strerror(e));
		f->tmp[0] = '\0';
		errno = e;
		return -1;
	}
	fchmod(fd, mode);
	return file_stream(f, fd, err, errlen);
}

as_file_out *as_file_begin(const char *path, char *err, size_t errlen)
{
	struct stat st;
	mode_t mode = 0644;
	as_file_out *f;
	int st_ok;

	if (!path || !path[0] || strlen(path) >= AS_PATH_MAX) {
		snprintf(err, errlen, "cannot write: no or too long a file name");
		errno = ENAMETOOLONG;
		return NULL;
	}
	if ((f = calloc(1, sizeof *f)) == NULL) {
		snprintf(err, errlen, "%s: out of memory", path);
		return NULL;
	}
	memcpy(f->path, path, strlen(path) + 1);
	int own = own_stream(path);
	if (own >= 0) {
		if (begin_own(f, own, err, errlen) == 0)
			return f;
		int e = errno;
		free(f);
		errno = e;
		return NULL;
	}
	if (stat(path, &st) == 0 && !S_ISREG(st.st_mode) &&
	    !S_ISDIR(st.st_mode)) {
		if (begin_through(f, err, errlen) == 0)
			return f;
		int e = errno;
		as_file_discard(f);
		errno = e;
		return NULL;
	}
	if (save_target(path, f->target, sizeof f->target) < 0) {
		int e = errno;
		snprintf(err, errlen, "%s: cannot follow the link: %s", path,
		         strerror(e));
		free(f);
		errno = e;
		return NULL;
	}
	st_ok = stat(f->target, &st) == 0;
	if (st_ok && S_ISDIR(st.st_mode)) {
		snprintf(err, errlen, "%s: is a directory; give a file name", path);
		free(f);
		errno = EISDIR;
		return NULL;
	}
	if (st_ok && !S_ISREG(st.st_mode)) {
		if (begin_through(f, err, errlen) == 0)
			return f;
	} else {
		if (st_ok)
			mode = st.st_mode & 07777;   /* a replaced file keeps it */
		if (begin_temp(f, mode, err, errlen) == 0)
			return f;
	}
	int e = errno;
	as_file_discard(f);
	errno = e;
	return NULL;
}

FILE *as_file_stream(const as_file_out *f)
{
	return f->fp;
}

int as_file_through(const as_file_out *f)
{
	return f->through;
}

/* The rename is on disk too: the folder's entry synced (best effort: not
 * every file system lets a folder be opened or synced). */
static void sync_dir(const char *target)
{
	char dir[AS_PATH_MAX];
	int fd;

	sc_dir_part(target, dir, sizeof dir);
	if ((fd = open(dir[0] ? dir : ".", O_RDONLY)) < 0)
		return;
	fsync(fd);
	close(fd);
}

int as_file_commit(as_file_out *f, char *err, size_t errlen)
{
	int bad = fflush(f->fp) != 0 || ferror(f->fp);
	int e = errno;

	/* a device (/dev/null, a terminal) need not sync: only a file's
	 * content must be on disk before it takes the old one's name */
	if (!bad && !f->through && fsync(fileno(f->fp)) != 0) {
		bad = 1;
		e = errno;
	}
	if (fclose(f->fp) != 0 && !bad) {
		bad = 1;
		e = errno;
	}
	f->fp = NULL;
	if (!bad && !f->through && rename(f->tmp, f->target) != 0) {
		bad = 1;
		e = errno;
	}
	if (!bad && !f->through) {
		f->tmp[0] = '\0';
		sync_dir(f->target);
	}
	if (bad)
		snprintf(err, errlen, "%s: cannot write: %s", f->path,
		         strerror(e));
	as_file_discard(f);
	return bad ? -1 : 0;
}

void as_file_discard(as_file_out *f)
{
	if (f == NULL)
		return;
	if (f->fp != NULL)
		fclose(f->fp);
	if (f->tmp[0] != '\0')
		unlink(f->tmp);
	free(f);
}

int as_file_write(const char *path, as_write_fn fn, const void *ud,
                  char *err, size_t errlen)
{
	as_file_out *f = as_file_begin(path, err, errlen);

	if (f == NULL)
		return -1;
	if (fn(f->fp, ud) != 0) {
		snprintf(err, errlen, "%s: cannot write: %s", path,
		         strerror(errno));
		as_file_discard(f);
		return -1;
	}
	return as_file_commit(f, err, errlen);
}

const char *as_file_node_kind(mode_t m)
{
	if (S_ISDIR(m))
		return "a directory";
	if (S_ISFIFO(m))
		return "a FIFO";
	if (S_ISCHR(m) || S_ISBLK(m))
		return "a device";
	if (S_ISSOCK(m))
		return "a socket";
	return "not a regular file";
}

FILE *as_file_read(const char *path, long max, char *err, size_t errlen)
{
	struct stat st;
	FILE *fp;
	int fd, e;

	if (!path || !path[0]) {
		snprintf(err, errlen, "no file name");
		errno = ENOENT;
		return NULL;
	}
	/* O_NONBLOCK: a FIFO with no writer opens at once (and is refused
	 * below) instead of blocking the session for ever */
	if ((fd = open(path, O_RDONLY | O_NONBLOCK)) < 0) {
		e = errno;
		snprintf(err, errlen, "%s: %s", path, strerror(e));
		errno = e;
		return NULL;
	}
	if (fstat(fd, &st) != 0) {
		e = errno;
		snprintf(err, errlen, "%s: %s", path, strerror(e));
		goto refuse;
	}
	if (!S_ISREG(st.st_mode)) {
		e = S_ISDIR(st.st_mode) ? EISDIR : EINVAL;
		snprintf(err, errlen, "%s: %s, not a regular file: only a file "
		         "is read (a FIFO or a device may never end)", path,
		         as_file_node_kind(st.st_mode));
		goto refuse;
	}
	if (max > 0 && st.st_size > max) {
		e = EFBIG;
		snprintf(err, errlen, "%s: %lld bytes, larger than the %ld kB "
		         "read at most", path, (long long)st.st_size, max >> 10);
		goto refuse;
	}
	fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
	if ((fp = fdopen(fd, "rb")) == NULL) {
		e = errno;
		snprintf(err, errlen, "%s: %s", path, strerror(e));
		goto refuse;
	}
	return fp;
refuse:
	close(fd);
	errno = e;
	return NULL;
}
