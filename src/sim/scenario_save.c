/*
 * scenario_save.c - writing a scenario back as a complete INI file: every
 * parameter, grouped by section, each under a comment with its help and
 * unit, each value in text that loads back to the same double.
 *
 * The file is written beside the target under a temporary name and renamed
 * over it, so a reader never sees half a scenario and a failed save leaves
 * the old file as it was.  A symbolic link is followed (the rename is beside
 * its target); a FIFO or a device is written through, never replaced.
 */
#include "airstart/scenario.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "sim/param_table.h"
#include "sim/scenario_files.h"
#include "sim/scenario_impl.h"

static size_t section_len(const char *name)
{
	const char *dot = strchr(name, '.');
	return dot ? (size_t)(dot - name) : 0;
}

/* The catalogue as it should be named in a saved file: an absolute path,
 * or the bare name of a compiled-in file (found again by its name). */
static const char *catalogue_text(const as_scenario *sc)
{
	size_t n = strlen(SC_BUILTIN_PREFIX);

	if (strncmp(sc->catalogue_path, SC_BUILTIN_PREFIX, n) == 0)
		return sc->catalogue_path + n;
	return sc->catalogue_path[0] ? sc->catalogue_path : sc->p.catalogue;
}

static void write_value(FILE *fp, const as_scenario *sc,
                        const as_param_info *pi)
{
	char v[80];
	const char *key = pi->name + section_len(pi->name) + 1;

	if (pi->qty == AS_QTY_FILE) {
		fprintf(fp, "%s = %s\n", key, catalogue_text(sc));
		return;
	}
	if (pi->qty == AS_QTY_CHOICE)
		param_format_si(pi, param_get(&sc->p, pi), v, sizeof v);
	else
		param_format_exact(pi, param_get(&sc->p, pi), v, sizeof v);
	fprintf(fp, "%s = %s\n", key, v);
}

/* The prepared faults in the words `inject' takes, under their ids. */
static void write_faults(FILE *fp, const as_scenario *sc)
{
	char text[512];

	fprintf(fp, "\n[faults]\n# prepared faults, ID = the words 'inject' "
	        "takes; each is re-armed at\n# its trigger in every start "
	        "(none when empty)\n");
	for (int i = 0; i < sc->nfaults; i++) {
		as_fault_format(&sc->faults[i], text, sizeof text);
		fprintf(fp, "%d = %s\n", sc->fault_id[i], text);
	}
}

static void write_all(FILE *fp, const as_scenario *sc)
{
	const char *prev = "";
	size_t prev_len = 0;

	fprintf(fp, "# airstart scenario '%s': every parameter, values in the "
	        "unit named\n# in the comment above them unless the value "
	        "names its own.\n", sc->name);
	for (int i = 0; i < as_param_count(); i++) {
		const as_param_info *pi = as_param_at(i);
		size_t n = section_len(pi->name);
		if (n != prev_len || strncmp(pi->name, prev, n) != 0) {
			fprintf(fp, "\n[%.*s]\n", (int)n, pi->name);
			prev = pi->name;
			prev_len = n;
		}
		if (pi->unit[0] && strcmp(pi->unit, "-") != 0)
			fprintf(fp, "# %s [%s]\n", pi->help, pi->unit);
		else
			fprintf(fp, "# %s\n", pi->help);
		write_value(fp, sc, pi);
	}
	write_faults(fp, sc);
}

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
static int write_flushed(FILE *fp, const as_scenario *sc, int sync)
{
	write_all(fp, sc);
	if (fflush(fp) != 0 || ferror(fp))
		return -1;
	return sync && fsync(fileno(fp)) != 0 ? -1 : 0;
}

#define FIFO_WAIT_TRIES 100   /* of 10 ms */

/* A FIFO or a device is written through, never replaced by a file: the
 * reader of the FIFO or the device gets the scenario.  A FIFO nobody reads
 * is an error after a second (O_NONBLOCK), not a hang. */
static int save_through(const as_scenario *sc, const char *path,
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
	int bad = write_flushed(fp, sc, 0);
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

int as_scenario_save(const as_scenario *sc, const char *path,
                     char *err, size_t errlen)
{
	char target[AS_PATH_MAX], tmp[AS_PATH_MAX + 16];
	struct stat st;
	mode_t mode = 0644;
	int n;

	if (!path || !path[0] || strlen(path) >= AS_PATH_MAX) {
		snprintf(err, errlen, "cannot save: no or too long a file name");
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
			return save_through(sc, path, target, err, errlen);
		mode = st.st_mode & 07777;   /* a replaced file keeps its mode */
	}
	n = snprintf(tmp, sizeof tmp, "%s.tmp.XXXXXX", target);
	if (n < 0 || (size_t)n >= sizeof tmp) {
		snprintf(err, errlen, "cannot save: no or too long a file name");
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
	int bad = write_flushed(fp, sc, 1);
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
