/*
 * dash_impl.h - the dashboard's own state, shared by its loop (dash.c),
 * its keys (dash_keys.c) and its frame (dash_view.c).  One struct, on the
 * heap, owned by tui_dashboard: no globals.
 */
#ifndef AS_TUI_DASH_IMPL_H
#define AS_TUI_DASH_IMPL_H

#include "airstart/campaign.h"
#include "tui/dash.h"
#include "tui/term.h"
#include "view/plant_snap.h"
#include "view/trend.h"
#include "tui/tui.h"

#define DASH_LOG 32
#define DASH_OUT_LINES 256      /* an answer's last lines kept */
#define DASH_OUT_W 512          /* bytes of one of its lines */
#define DASH_HIST 32
#define DASH_HELP_PAGES 4

typedef struct dash_note {       /* an instructor action the engine
	                                    does not log */
	double t;
	char text[100];
} dash_note;

#define DASH_PAST 8            /* finished trends kept for the overlay */

/* One simulation on screen. */
typedef struct dash_col {
	as_scenario *sc;             /* compare: owned copy with the mode */
	char mode[32];               /* compare: the column's control.mode */
	as_sim *own;                 /* compare: owned start; NULL before */
	as_sim *preview;             /* the state before any start */
	const as_sim *seen;          /* the sim the notes are of */
	const as_sim *hooked;        /* the sim whose samples feed trend */
	long hooked_steps;           /* its steps and time when last seen */
	double hooked_t;
	double est_bar;              /* bottle pressure the starts-left
	                                estimate is from, bar; NAN: none */
	double est_wall;             /* s, monotonic: when it was made */
	view_marks mk;
	view_snap snap;
	tui_state state;
	view_trend trend;
	int nnote;
	dash_note note[DASH_LOG];
} dash_col;

typedef struct dash {
	cmd_ctx *ctx;
	term_caps caps;
	int ncols;                   /* 1: ctx->ses.sim; 2..4: compare */
	int no_faults;               /* compare columns without the prepared
	                                faults (watch compare --no-faults) */
	dash_col col[TUI_MAX_COLS];
	/* paused: ctx->frozen, the session's freeze (cmd-sequence.c) */
	int blink_on;                /* the blink phase: on for half of each
	                                second of wall time */
	int speed;                   /* index into dash_speeds */
	double max_chunk;            /* s simulated a frame at "max" */
	double wall_last;            /* s, monotonic */
	int help_page;               /* the `?' page shown next; 0: first */
	int menu;                    /* fault menu open */
	unsigned menu_cyl;           /* cylinders chosen in the menu */
	int in_cmd;                  /* `:' line being typed */
	char cmd[256];
	int cmdlen;
	char hist[DASH_HIST][256];
	int nhist, hpos;
	char msg[256];
	int msg_alarm;
	double msg_wall;             /* s, monotonic: when msg was set */
	int nout;                    /* lines of the last command's output */
	char out[DASH_OUT_LINES][DASH_OUT_W];
	int out_dropped;             /* its first lines, past DASH_OUT_LINES */
	int out_back;                /* rows the pane is scrolled back from
	                                the answer's end; 0: at its end */
	int out_rows, out_page;      /* its rows, and those shown, as the
	                                last frame wrapped them */
	int leave;
	int last_w, last_h;          /* screen size of the last frame */
	long frames;
	double busy;                 /* s spent outside getch */
	/* the finished starts' trends, oldest first, to lay one over the
	 * running start ('o'); single column only */
	int npast, starts_seen;
	int past_no[DASH_PAST];      /* the start's number in this watch */
	view_trend *past[DASH_PAST];
	int overlay;                 /* 1 + index into past; 0: none */
	int instr_off;               /* i: the instructor's panel hidden */
	/* watch --replay: a journal played back (dash_replay.c); NULL: the
	 * live dashboard */
	struct journal_replay *rp;
	char rp_file[512];
	double rp_credit;            /* s simulated the next commands may take */
	int rp_paused;
	char rp_result[300];         /* the message line once it has ended */
	/* the trainee's view (watch --trainee, a joined terminal;
	 * dash_trainee.c): no fault menu, no instructor's keys */
	int trainee;
	struct share_client *remote; /* joined: commands go there */
	const char *title;           /* scenario name; NULL: ctx->ses.sc's */
	/* a plant loaded (dash_plant.c): the plant view, a row per engine,
	 * or the chosen engine's full panel in column 0 */
	int pl_panel;                /* the engine's full panel is shown */
	int pl_first;                /* the first engine row on screen */
	int pl_shown;                /* the engine whose trend col[0] holds;
	                                -1: none */
	int pl_started;
	/* the chosen engine's starts left from the receivers (the engine
	 * library's count, dash_plant.c): for which engine, from what
	 * receivers' sum (bar), and the count (-1: unknown) */
	int pl_est_sel;
	double pl_est_key;
	as_starts_left pl_est;
	int pl_drawn;                /* the last frame was the plant view */
	int pl_help;                 /* the plant's key page (?) is shown */
	int pl_remote;               /* joined: the frames carry a plant */              /* ... and whether it was started */
	char pl_title[80];           /* the panel's title: engine, role */
	view_plant_snap pl;          /* this frame's plant */
} dash;

extern const double dash_speeds[];   /* 0.1 .. 10, then 0: as fast */
extern const int dash_nspeeds;

/* dash.c */
as_sim *dash_sim(dash *d, int c);    /* the start shown in column c */
/* The open fault menu's line, from its table (dash_keys.c): the widest
 * form that fits width columns. */
int dash_menu_line(const dash *d, char *buf, size_t len, int width);
void dash_overlay_next(dash *d);     /* 'o': the next finished start */
/* The trend about to be cleared for a new start, kept for the overlay
 * (o). */
void dash_keep_past(dash *d, const dash_col *col);
void dash_refresh_marks(dash *d, int estimate);
void dash_note_add(dash_col *col, double t, const char *fmt, ...)
	CTX_PRINTFLIKE(3, 4);
void dash_message(dash *d, int alarm, const char *fmt, ...)
	CTX_PRINTFLIKE(3, 4);
void dash_snapshot(dash *d);
void dash_step_rev(dash *d);
void dash_reset(dash *d);
int dash_start(dash *d);
void dash_stop(dash *d);
void dash_hook(dash *d);

/* dash_keys.c: one key; returns nonzero when it changed anything. */
int dash_key(dash *d, int ch);
/* Run one command line through the REPL's parser and dispatcher, its
 * output captured into the message area; its status (CMD_OK...). */
int dash_command(dash *d, const char *line);
/* A command's output text (cut up in place) into the pane's lines. */
void dash_capture(dash *d, char *text);

/* dash_replay.c: one frame of the playback (dt wall seconds); the j key
 * (to the next event, paused); the keys it takes (nonzero) before the
 * live dashboard's. */
void dash_replay_frame(dash *d, double dt);
void dash_replay_jump(dash *d);
int dash_replay_key(dash *d, int ch);

/* dash_trainee.c: the trainee's key or command line, when it is not the
 * instructor's (nonzero: handled) */
int dash_trainee_key(dash *d, int ch);
int dash_trainee_command(dash *d, const char *line);
void dash_trainee_footer(const dash *d, double t, char *buf, size_t len);

/* dash_view.c */
void dash_draw(dash *d);
/* The last command's answer in r (the event pane's OUTPUT). */
void dash_view_output(dash *d, tui_rect r);
/* The message line in m and the footer in f. */
void dash_view_bottom(dash *d, tui_rect m, tui_rect f);

/* dash_plant.c: a plant is loaded and the live single view shows it */
int dash_plant_on(const dash *d);
void plant_view_marks(dash *d);        /* col[0]'s marks: the engine's */
void plant_view_snapshot(dash *d);
/* col[0]'s trend from its snapshot, engine i's (started or not) */
void plant_view_trend(dash *d, int i, int started);
int plant_view_run(dash *d, double dt); /* the clock: CMD_OK or not */
int plant_view_start(dash *d);         /* the chosen engine's button */
int plant_view_key(dash *d, int ch);   /* nonzero: handled (keys.c) */
void plant_view_draw(dash *d);         /* the plant view's frame */
void plant_view_footer(const dash *d, double t, char *buf, size_t len);
/* The engine chosen (the session's, or a joined terminal's frames'). */
int plant_view_sel(const dash *d);
/* dash_plant_keys.c: the frame is plant_view_draw's, the plant's rows
 * or its key page (?), which plant_view_help_draw draws on w x h. */
int plant_view_drawn(const dash *d);
void plant_view_help_draw(dash *d, int w, int h);
/* The fault menu's c: the chosen engine's faults cleared, through the
 * REPL's `clear ID' (journaled); all: every fault of the plant (C). */
void plant_view_clear_faults(dash *d, int all);
/* dash.c: one command line for the clock, its output shown only when
 * it fails (as `run until T' in the single view) */
int dash_clock_cmd(dash *d, int argc, char **argv);

#endif
