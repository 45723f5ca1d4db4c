/*
 * snapshot.h - snapshots and backtrack points: the session value
 * (session.h) under a name, with what `snapshots' shows of it.
 *
 * A snapshot holds a session_dup of the context's session, and a restore
 * puts a session_dup of the snapshot's in its place, so whatever the
 * session holds is carried without a word here.  The trace file, the
 * interrupt flag, the exercise's sink and the checkpoint are the front
 * end's attachments: a restore keeps the ones in place and hangs them on
 * the restored simulation.
 */
#ifndef AS_CLI_SNAPSHOT_H
#define AS_CLI_SNAPSHOT_H

#include <time.h>
#include "cli/ctx.h"

#define SNAP_NAME_MAX 32
#define SNAP_BACKTRACK 12      /* automatic points kept, newest last */
#define SNAP_BACKTRACK_DT 10.0 /* s of simulated time between them */

typedef struct session_snap {
	char name[SNAP_NAME_MAX];
	double t;               /* s, the simulation's time; 0 before a start */
	int starts;             /* starts recorded when taken */
	as_seq_state state;
	time_t taken;           /* wall clock */
	cmd_session ses;        /* the session, owned */
} session_snap;

typedef struct snap_store {
	int n, cap;
	session_snap *named;    /* `snapshot NAME', in the order taken */
	int nback;              /* automatic backtrack points, oldest first */
	session_snap back[SNAP_BACKTRACK];
	double back_dt;         /* s; 0: automatic points off */
} snap_store;

/* Copy the session of ctx into *out; 0, or -1 (out of memory, *out
 * empty). */
int snap_take(const cmd_ctx *ctx, session_snap *out);
/* Make the session of ctx a copy of *in (which stays as it was), with the
 * trace, interrupt and backtrack attachments in place; 0 or -1. */
int snap_restore(cmd_ctx *ctx, const session_snap *in);
void snap_free(session_snap *s);

/* The store of ctx, created on first use (NULL: out of memory). */
snap_store *snap_store_get(cmd_ctx *ctx);
void snap_store_free(snap_store *st);
/* A named snapshot, or NULL. */
session_snap *snap_find(snap_store *st, const char *name);
/* Keep *s (taken) under its name, replacing one of the same name; 0, or
 * -1 out of memory (s freed). */
int snap_keep(snap_store *st, session_snap *s);

/* Hang the automatic backtrack checkpoint on sim (ctx_set_sim calls it). */
void snap_attach(cmd_ctx *ctx, as_sim *sim);

/* A snapshot to a file and back (the same build of airstart only); 0, or
 * -1 with the reason in err. */
int snap_write(const session_snap *s, const char *path, char *err,
               size_t errlen);
int snap_read(session_snap *out, const char *path, char *err,
              size_t errlen);

#endif
