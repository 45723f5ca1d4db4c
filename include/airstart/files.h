/*
 * files.h - how the engine library writes a file: never half a file over
 * a good one.
 */
#ifndef AIRSTART_FILES_H
#define AIRSTART_FILES_H

#include <stdio.h>

/* Writes the whole content to fp; 0, or -1 with errno set. */
typedef int (*as_write_fn)(FILE *fp, const void *ud);

/* Write path with fn: a regular file (or a new one) through a temporary
 * file beside it, flushed, synced and renamed over it, keeping the old
 * file's mode; a symbolic link is followed; a FIFO or a device is written
 * through.  0, or -1 with "PATH: reason" in err and the old file intact. */
int as_file_write(const char *path, as_write_fn fn, const void *ud,
                  char *err, size_t errlen);

#endif
