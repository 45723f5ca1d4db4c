/*
 * safe_file.c - writing a file so that nothing is lost on failure: a
 * regular file is written beside its target under a temporary name,
 * flushed to disk and renamed over it, so a reader never sees half a file
 * and a failed write leaves the old one as it was.  A symbolic link is
 * followed (the rename is beside its target, the link stays); a FIFO or a
 * device is written through, never replaced.
 */
#include "airstart/files.h"

#include <errno.h>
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

/* Everything to fp, flushed; 0, or -1 with errno. */
static int write_flushed(FILE *fp, as_write_fn fn, const void *ud, int sync)
{
	if (fn(fp, ud) != 0)
		return -1;
	if (fflush(fp) != 0 || ferror(fp))
		return -1;
	return sync && fsync(fileno(fp)) != 0 ? -1 : 0;
}

#define FIFO_WAIT_TRIES 100   /* of 10 ms */

/* A FIFO or a device is written through, never replaced by a file: the
 * reader of the FIFO or the device gets what is written.  A FIFO nobody reads
 * is an error after a second (O_NONBLOCK), not a hang. */
static int save_through(as_write_fn fn, const void *ud, const char *path,
                        const char *target, char *err, size_t errlen)
{
	int fd = open(target, O_WRONLY | O_NONBLOCK);
	FILE *fp;

	/* a reader started just before the save may not have opened its end
	 * yet: give it a moment, never more */
	for (int i = 0; fd < 0 && errno == ENXIO && i < FIFO_WAIT_TRIES; i++) {
		struct timespec nap = { 0, 10 * 1000 * 1000 };
		nanosleep(&nap, NULL);
		fd = open(target, O_WRONLY | O_NONBLOCK);
	}
	if (fd < 0) {
		if (errno == ENXIO)
			snprintf(err, errlen, "%s: a FIFO that no process reads "
			         "(waited 1 s); start its reader first", path);
		else
			snprintf(err, errlen, "%s: %s", path, strerror(errno));
		return -1;
	}
	fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
	fp = fdopen(fd, "w");
	if (!fp) {
		int e = errno;
		close(fd);
		snprintf(err, errlen, "%s: %s", path, strerror(e));
		return -1;
	}
	int bad = write_flushed(fp, fn, ud, 0);
	int e = errno;
	if (fclose(fp) != 0 && !bad) {
		bad = 1;
		e = errno;
	}
	if (bad) {
		snprintf(err, errlen, "%s: cannot write: %s", path, strerror(e));
		return -1;
	}
	return 0;
}

int as_file_write(const char *path, as_write_fn fn, const void *ud,
                  char *err, size_t errlen)
{
	char target[AS_PATH_MAX], tmp[AS_PATH_MAX + 16];
	struct stat st;
	mode_t mode = 0644;
	int n;

	if (!path || !path[0] || strlen(path) >= AS_PATH_MAX) {
		snprintf(err, errlen, "cannot write: no or too long a file name");
		return -1;
	}
	if (save_target(path, target, sizeof target) < 0) {
		snprintf(err, errlen, "%s: cannot follow the link: %s", path,
		         strerror(errno));
		return -1;
	}
	if (stat(target, &st) == 0) {
		if (S_ISDIR(st.st_mode)) {
			snprintf(err, errlen, "%s: is a directory; give a file "
			         "name", path);
			return -1;
		}
		if (!S_ISREG(st.st_mode))
			return save_through(fn, ud, path, target, err, errlen);
		mode = st.st_mode & 07777;   /* a replaced file keeps its mode */
	}
	n = snprintf(tmp, sizeof tmp, "%s.tmp.XXXXXX", target);
	if (n < 0 || (size_t)n >= sizeof tmp) {
		snprintf(err, errlen, "cannot write: no or too long a file name");
		return -1;
	}
	int fd = mkstemp(tmp);
	if (fd < 0) {
		snprintf(err, errlen, "%s: cannot create a temporary file beside "
		         "it: %s", path, strerror(errno));
		return -1;
	}
	fchmod(fd, mode);
	FILE *fp = fdopen(fd, "w");
	if (!fp) {
		int e = errno;
		close(fd);
		unlink(tmp);
		snprintf(err, errlen, "%s: %s", path, strerror(e));
		return -1;
	}
	int bad = write_flushed(fp, fn, ud, 1);
	int e = errno;
	if (fclose(fp) != 0 && !bad) {
		bad = 1;
		e = errno;
	}
	if (!bad && rename(tmp, target) != 0) {
		bad = 1;
		e = errno;
	}
	if (bad) {
		unlink(tmp);
		snprintf(err, errlen, "%s: cannot write: %s", path, strerror(e));
		return -1;
	}
	return 0;
}
