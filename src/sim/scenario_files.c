/*
 * scenario_files.c - locating and reading the files a scenario names: on
 * disk relative to the naming file's folder, or, when not there, the
 * compiled-in copy of the same file name (so `base = c26-33l9.ini' works in
 * any folder); and loading the starter catalogue found that way.
 */
#ifndef _XOPEN_SOURCE
#define _XOPEN_SOURCE 700 /* realpath */
#endif
#include "sim/scenario_files.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "airstart/files.h"
#include "sim/catalogue_csv.h"
#include "sim/embedded.h"

#define TEXT_MAX (4L * 1024 * 1024)

static const char *file_name(const char *path)
{
	const char *slash = strrchr(path, '/');
	return slash ? slash + 1 : path;
}

const char *sc_embedded_text(const char *name)
{
	for (const as_embedded_file *f = as_embedded_files; f->name; f++)
		if (strcmp(f->name, file_name(name)) == 0)
			return f->text;
	return NULL;
}

void sc_dir_part(const char *path, char *out, size_t len)
{
	const char *slash = strrchr(path, '/');
	size_t n = slash ? (size_t)(slash - path) : 0;

	if (slash && n == 0)
		n = 1; /* "/x.ini": the root */
	if (n >= len)
		n = len - 1;
	memcpy(out, path, n);
	out[n] = '\0';
}

static int join(const char *dir, const char *name, char *out, size_t len)
{
	int n;

	if (name[0] == '/' || dir[0] == '\0')
		n = snprintf(out, len, "%s", name);
	else if (dir[strlen(dir) - 1] == '/')
		n = snprintf(out, len, "%s%s", dir, name);
	else
		n = snprintf(out, len, "%s/%s", dir, name);
	return n < 0 || (size_t)n >= len ? -1 : 0;
}

/* Whole file into a malloc'd string; NULL with errno set on failure, or
 * with *kind naming what the path is when it is not a regular file (a
 * FIFO with no writer would block the load for ever, a directory reads
 * as EISDIR half way). */
static char *read_all(const char *path, const char **kind)
{
	struct stat st;
	char *buf = NULL;
	long n = 0, cap = 0;
	int c, fd;
	FILE *fp;

	*kind = NULL;
	fd = open(path, O_RDONLY | O_NONBLOCK);
	if (fd < 0)
		return NULL;
	if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
		int e = errno;
		if (fstat(fd, &st) == 0)
			*kind = as_file_node_kind(st.st_mode);
		close(fd);
		errno = e;
		return NULL;
	}
	fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
	fp = fdopen(fd, "rb");
	if (!fp) {
		int e = errno;
		close(fd);
		errno = e;
		return NULL;
	}
	while ((c = getc(fp)) != EOF) {
		if (n + 1 >= cap) {
			cap = cap ? cap * 2 : 4096;
			char *nb = cap > TEXT_MAX + 1 ? NULL : realloc(buf, (size_t)cap);
			if (!nb) {
				free(buf);
				fclose(fp);
				errno = EFBIG;
				return NULL;
			}
			buf = nb;
		}
		buf[n++] = (char)c;
	}
	int bad = ferror(fp);
	fclose(fp);
	if (bad) {
		free(buf);
		errno = EIO;
		return NULL;
	}
	if (!buf && !(buf = malloc(1)))
		return NULL;
	buf[n] = '\0';
	return buf;
}

static int open_embedded(const char *name, sc_source *src)
{
	const char *text = sc_embedded_text(name);

	if (!text)
		return -1;
	snprintf(src->path, sizeof src->path, "%s", file_name(name));
	snprintf(src->id, sizeof src->id, "%s%s", SC_BUILTIN_PREFIX,
	         file_name(name));
	src->dir[0] = '\0';
	src->embedded = 1;
	src->owned = NULL;
	src->text = text;
	return 0;
}

int sc_source_open(const char *dir, int parent_embedded, const char *name,
                   sc_source *src, char *err, size_t errlen)
{
	char real[PATH_MAX];

	memset(src, 0, sizeof *src);
	if (parent_embedded && name[0] != '/') {
		if (open_embedded(name, src) == 0)
			return 0;
		snprintf(err, errlen, "no compiled-in file '%s'", name);
		return -1;
	}
	if (join(dir, name, src->path, sizeof src->path) < 0) {
		snprintf(err, errlen, "path of '%s' too long", name);
		return -1;
	}
	const char *kind;
	src->owned = read_all(src->path, &kind);
	if (!src->owned) {
		int e = errno;
		if (kind) {
			snprintf(err, errlen, "cannot read '%s': it is %s; give a "
			         "file", src->path, kind);
			return -1;
		}
		if (e == ENOENT && open_embedded(name, src) == 0)
			return 0;
		snprintf(err, errlen, "cannot read '%s': %s", src->path,
		         strerror(e));
		return -1;
	}
	src->text = src->owned;
	if (!realpath(src->path, real) || strlen(real) >= sizeof src->id)
		memcpy(real, src->path, strlen(src->path) + 1);
	memcpy(src->id, real, strlen(real) + 1);
	sc_dir_part(src->path, src->dir, sizeof src->dir);
	return 0;
}

void sc_source_free(sc_source *src)
{
	if (!src)
		return;
	free(src->owned);
	src->owned = NULL;
	src->text = NULL;
}

int sc_catalogue_load(const char *dir, int embedded, const char *name,
                      as_catalogue *cat, char *where,
                      char *err, size_t errlen)
{
	sc_source src;

	if (sc_source_open(dir, embedded, name, &src, err, errlen) < 0)
		return -1;
	int rc = cat_csv_parse(src.text, src.path, cat, err, errlen) < 0 ? -2 : 0;
	if (rc == 0)
		memcpy(where, src.id, AS_PATH_MAX);
	sc_source_free(&src);
	return rc;
}
