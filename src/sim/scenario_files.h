/*
 * scenario_files.h - finding the files a scenario names (base scenarios,
 * starter catalogues) on disk or among the compiled-in ones, shared by the
 * scenario loader and saver.
 */
#ifndef AS_SIM_SCENARIO_FILES_H
#define AS_SIM_SCENARIO_FILES_H

#include <stddef.h>
#include "model/catalogue.h"
#include "model/params.h"

/* One text file, read whole. */
typedef struct sc_source {
	char path[AS_PATH_MAX]; /* as shown in messages (and opened) */
	char id[AS_PATH_MAX];   /* realpath, or "built-in:NAME": for cycles */
	char dir[AS_PATH_MAX];  /* folder its relative names resolve in */
	int embedded;           /* compiled in: relative names are too */
	char *owned;            /* malloc'd text of a disk file, else NULL */
	const char *text;
} sc_source;

/* Find `name' as a file named by a scenario whose folder is dir (a file of
 * the compiled-in scenario when parent_embedded): an absolute name or one
 * relative to dir on disk, else the compiled-in file of the same file name;
 * relative names of compiled-in files are compiled-in only.  Returns 0 with
 * *src filled (free with sc_source_free), or -1 with a message. */
int sc_source_open(const char *dir, int parent_embedded, const char *name,
                   sc_source *src, char *err, size_t errlen);
void sc_source_free(sc_source *src);

/* The folder part of path: "" when it has none, so joining keeps it
 * relative to the working directory. */
void sc_dir_part(const char *path, char *out, size_t len);

/* The compiled-in file named `name' (file name only), or NULL. */
const char *sc_embedded_text(const char *name);

/* Read the catalogue CSV `name' (found as sc_source_open finds it) into
 * *cat, and say where it came from in where[AS_PATH_MAX]: its real path or
 * "built-in:NAME".  0; -1: not found (message without a location); -2: the
 * CSV is wrong (message with its FILE:LINE).  *cat unchanged on failure. */
int sc_catalogue_load(const char *dir, int embedded, const char *name,
                      as_catalogue *cat, char *where, char *err, size_t errlen);

#define SC_BUILTIN_PREFIX "built-in:"

#endif
