/*
 * files.h - how airstart writes a file: never half a file over a good one.
 *
 * A regular file (or a new one) is written under a temporary name beside
 * its target, TARGET.tmp.PID.XXXXXX, flushed, synced and renamed over it
 * when the writer commits, so a reader sees the old file or the new one,
 * never a part.  A symbolic link is followed to the end of its chain and
 * the target is replaced there; the link stays a link.  A FIFO or a device
 * is written in place (through), never replaced by a file; so is the
 * process's own standard output or error, by whatever name (/dev/stdout,
 * /dev/fd/1, /proc/self/fd/2, or the file it was redirected to), through
 * a copy of its descriptor: what the session printed before and after
 * stays, appended where the descriptor appends.  A writer that
 * is discarded, or fails, removes its temporary and leaves the old file as
 * it was; the temporaries of a process that was killed (kill -9, power
 * cut) are removed by the next writer of the same target on the machine,
 * once no process of that number lives.
 */
#ifndef AIRSTART_FILES_H
#define AIRSTART_FILES_H

#include <stdio.h>
#include <sys/types.h>

/* Writes the whole content to fp; 0, or -1 with errno set. */
typedef int (*as_write_fn)(FILE *fp, const void *ud);

/* Write path with fn at once: as_file_begin, fn, as_file_commit.  0, or -1
 * with "PATH: reason" in err and the old file intact. */
int as_file_write(const char *path, as_write_fn fn, const void *ud,
                  char *err, size_t errlen);

/* A file being written, for content that comes over time (a trace that
 * streams rows while a start runs, a sweep's CSV member by member). */
typedef struct as_file_out as_file_out;

/* Open path for writing as above: the stream goes to the temporary (or to
 * the FIFO or the device).  NULL with "PATH: reason" in err and errno
 * set. */
as_file_out *as_file_begin(const char *path, char *err, size_t errlen);
/* Where to write; the writer owns it (never fclose it). */
FILE *as_file_stream(const as_file_out *f);
/* 1: a FIFO or a device, written in place (nothing to keep or replace). */
int as_file_through(const as_file_out *f);
/* Flush, sync and rename over the target, and free f.  0, or -1 with
 * "PATH: cannot write: reason" in err, the temporary removed and the old
 * file as it was (a FIFO or device got what was written before). */
int as_file_commit(as_file_out *f, char *err, size_t errlen);
/* Give up: the temporary removed, the target as it was; frees f (NULL is
 * a no-op). */
void as_file_discard(as_file_out *f);

/* Reading a file to its end, the one way every reader opens what the user
 * names (scripts, journals, shards, snapshots, exercises): a regular file
 * of at most max bytes (0: any size).  A FIFO, a device (/dev/zero), a
 * socket or a directory is refused at once, never waited on nor read
 * without end.  The stream, or NULL with "PATH: reason" in err and errno
 * set (EINVAL not a file, EISDIR, EFBIG too large). */
#define AS_READ_MAX (256L << 20)   /* 256 MB: far past any file airstart
                                      writes */
FILE *as_file_read(const char *path, long max, char *err, size_t errlen);
/* What a path of mode m names when it is not a regular file ("a FIFO",
 * "a device", ...), for a refusal's message. */
const char *as_file_node_kind(mode_t m);

#endif
