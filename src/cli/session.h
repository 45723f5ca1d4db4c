/*
 * session.h - the session as one value: what a snapshot, a backtrack point
 * and a restore copy, and what every command reads and changes.
 *
 * The session is the scenario as it stands and as it was loaded, the
 * simulation (engine, air plant, controller, faults, alarms, interlocks,
 * event log, random generator: as_sim_dup's value, its immutable model
 * shared), how much of its log has been shown, the starts recorded (their
 * chunks shared), the campaigns `expect' reads, and the exercise with its
 * assessment.  Nothing of the front end is here: the output channel
 * (outchan.h) and the attachments (trace, interrupt, journal, snapshots,
 * plots, share, input, sandbox) stay in the command context, so a copy
 * of the session is taken with one call and cannot leave a field behind.
 */
#ifndef AS_CLI_SESSION_H
#define AS_CLI_SESSION_H

#include "airstart/scenario.h"
#include "airstart/sim.h"
#include "cli/answers.h"
#include "cli/exercise.h"

/* A campaign's count, kept for `expect campaign.NAME' (cmd-campaign.c
 * records, cmd-report.c reads). */
#define CTX_CAMPAIGNS 16
typedef struct ctx_campaign {
	char key[48];           /* "onoff.time": its mode and fuel logic */
	int starts_ok, starts;
	double air_used_kg;     /* all its starts */
} ctx_campaign;

struct runs_list;
struct as_plant;

typedef struct cmd_session {
	/* the owned parts first, then the plain ones, in an order that
	 * leaves no padding: snapshot_file.c checks that the fields it
	 * writes are the whole struct, so a new one cannot miss the file */
	as_scenario *sc;        /* current scenario, owned; never NULL in a
	                           command context */
	as_scenario *loaded;    /* the scenario as last loaded, for `reset';
	                           owned, may be NULL (out of memory) */
	as_sim *sim;            /* current start, owned; NULL before the first */
	struct runs_list *runs; /* the starts of this session (runs.c) */
	struct as_plant *plant; /* the plant loaded by `plant FILE', owned;
	                           NULL: none (the single engine alone) */
	long plant_sel;         /* the plant's engine `engine NAME' chose
	                           (index); a long: no padding */
	int events_shown;       /* events of sim already printed by `run' */
	int ncampaigns;         /* campaigns kept, 0: none yet */
	/* the last campaign that ran to its end ([0]), then the last of each
	 * mode and fuel logic */
	ctx_campaign campaigns[CTX_CAMPAIGNS];
	cmd_exercise ex;        /* the exercise and its assessment: one
	                           plain value */
	ses_answers answers;    /* what the studies answered, by name, for
	                           `expect' (answers.h); a plain value */
} cmd_session;

/* *out a copy of *in that owns its own: the scenarios copied, the
 * simulation as_sim_dup'd (sharing its model), the start records sharing
 * their chunks, every plain field as it is.  0, or -1 out of memory with
 * *out empty (zero). */
int session_dup(const cmd_session *in, cmd_session *out);
/* Free what *s owns and leave it empty (zero); NULL or empty allowed. */
void session_free(cmd_session *s);

#endif
