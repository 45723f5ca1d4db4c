/*
 * share_impl.h - the shared session's server, between its socket half
 * (share.c) and its session half (share_frame.c: frames, the trainees'
 * commands).  One struct on the heap, owned by the cmd_ctx.
 */
#ifndef AS_CLI_SHARE_IMPL_H
#define AS_CLI_SHARE_IMPL_H

#include <sys/types.h>
#include <sys/un.h>

#include "airstart/campaign.h"
#include "cli/share.h"
#include "cli/share_proto.h"

#define SHARE_OUT_MAX (1024 * 1024) /* bytes queued to a trainee before
                                       it is dropped as too slow */
#define SHARE_FRAME_S 0.05          /* at most 20 frames a second */
#define SHARE_NOTES 16              /* news kept between two prints: a
                                       poll runs up to SHARE_RUN_POLL */
#define SHARE_QUEUE 16              /* trainees' lines waiting for the
                                       instructor's command to end */
#define SHARE_RUN_POLL 8            /* queued lines run at one poll */
#define SHARE_BEHIND_S 10.0         /* a trainee taking no frame this long
                                       is dropped */

typedef struct share_peer {
	int fd;                      /* -1: the slot is free */
	int no;                      /* "trainee N" */
	char in[SHARE_LINE_MAX + 1]; /* a command line coming in */
	size_t inlen;
	int overlong;                /* the line in[] is too long: dropped */
	int eof;                     /* its write side shut: it leaves once
	                                its lines are answered */
	int refused;                 /* lines refused this poll, for a note */
	int panel;                   /* a panel (SHARE_PANEL_LINE): it lists
	                                the events itself */
	unsigned char *out;          /* queued to send */
	size_t outlen, outoff, outcap;
	int need_frame;              /* joined: a frame even if unchanged */
	int need_brief;              /* joined: the exercise's briefing */
	double behind;               /* s, monotonic: since when a frame
	                                waits for the last to be taken;
	                                0: not behind */
} share_peer;

/* A trainee's line waiting its turn: it runs between the instructor's
 * commands, never inside one (a `source', an exercise's lines), where
 * the journal would not hold it. */
typedef struct share_wait {
	int slot, no;                /* the peer it came from (it may leave) */
	char line[SHARE_LINE_MAX + 1];
} share_wait;

typedef struct share_server {
	int lfd;
	char path[sizeof(((struct sockaddr_un *)0)->sun_path)];
	char dir[sizeof(((struct sockaddr_un *)0)->sun_path)];
	char name[sizeof(((struct sockaddr_un *)0)->sun_path)]; /* in dir */
	int dfd;                     /* dir, opened and checked: the socket
	                                is bound and removed through it */
	dev_t dir_dev;               /* dir as checked, so that share removes */
	ino_t dir_ino;               /* only the directory it made */
	int made_dir;                /* the directory was made by share */
	share_peer peer[SHARE_MAX_TRAINEES];
	int joined;                  /* trainees so far, for their numbers */
	int busy;                    /* in share_poll */
	int level;                   /* commands under way (cmd_execute's
	                                hooks); 1 at first: the `share' that
	                                opened it */
	int replaying;               /* of them, `replay's */
	share_wait queue[SHARE_QUEUE];
	int nqueue;
	double last_send;            /* s, monotonic */
	share_frame *frame, *sent;   /* built now, sent last */
	view_trend *trend;            /* fed by the engine's sample sink */
	/* the air figures (share_air.c): the count, the scenario it runs
	 * on (the session's without faults, a copy of air_of) and the plant
	 * it was made for */
	as_scenario *air_sc;
	const as_scenario *air_of;
	as_starts_left air;
	int air_have, air_rc, air_starts, air_purges;
	double air_pa, air_wall;     /* Pa; s, monotonic */
	as_sim *preview;             /* the state before any start */
	unsigned next_alarms;
	double low_air_bar;
	struct lineinput *waiting;   /* the prompt whose wait polls us */
	char note[SHARE_NOTES][200];
	int nnote;
	int ran;                     /* a trainee's command ran this poll */
	int ex_state;                /* the exercise as the news last saw it */
	char ex_title[128];
} share_server;

/* share_peer.c: a connection's queue sent as far as the socket takes it
 * (-1: the trainee is gone), a slot freed, a last word to a connection
 * then closed, new connections taken in, a trainee's input read and run
 * (-1: it left). */
int share_flush(share_peer *p);
void share_drop(share_peer *p);
void share_bye(int fd, const char *why);
void share_accept(share_server *sv);
int share_read(cmd_ctx *ctx, share_server *sv, share_peer *p, int at);

/* share_poll.c */
void share_note(share_server *sv, const char *fmt, ...) CTX_PRINTFLIKE(2, 3);
/* Queue a message to p; -1 when p is too far behind (dropped). */
int share_queue(share_peer *p, int type, const void *data, size_t len);
double share_wall(void);
/* line with its control bytes escaped (\xHH) into buf: what the
 * instructor's terminal is shown of a trainee's line. */
const char *share_shown(const char *line, char *buf, size_t len);

/* The prompt's wait (lineinput_set_wait): until fd is readable, the
 * socket serviced meanwhile; -1 on a Ctrl-C. */
int share_prompt_wait(void *ud, int fd);

/* share_frame.c */
/* Build sv->frame from the session; nonzero when it differs from the
 * frame sent last. */
int share_build(cmd_ctx *ctx, share_server *sv);
/* Run a trainee's line in the session; the reply (its output, or the
 * refusal) into reply. */
void share_run_line(cmd_ctx *ctx, share_server *sv, share_peer *p,
                    const char *line);
/* share_news.c: the exercise's briefing to a trainee who joined and to
 * all when one begins, its final score to all when it ends. */
void share_news(cmd_ctx *ctx, share_server *sv);
/* share_air.c: the starts left, the pressure they leave and the least
 * starting pressure into mk, the engine's count from plant (the panel's:
 * the start under way or the next one; NULL: a full plant) on
 * the session's scenario without its faults (counted again as the plant
 * moves); sv->preview, next_alarms and low_air_bar follow the scenario. */
void share_air(cmd_ctx *ctx, share_server *sv, const as_sim *plant,
               view_marks *mk);
/* Attach the trend's sample sink to ctx->ses.sim (again: a sim that is new
 * since the last poll has none); detach with on 0. */
void share_hook(cmd_ctx *ctx, share_server *sv, int on);

#endif
