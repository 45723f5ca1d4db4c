/*
 * exercise.h - an exercise in the session: its header (title, objectives,
 * the instructor's prepared faults under names, the scoring rules), the
 * trainee, and the assessment fed from the current simulation.
 *
 * cmd_exercise is one plain value inside cmd_ctx (no pointers), so that a
 * snapshot copies it with the session and a restore puts it back; a
 * restore that replaces ctx->ses.sim through ctx_set_sim restores ctx->ses.ex
 * after it (ctx_set_sim starts the feed of a new simulation afresh).
 */
#ifndef AS_CLI_EXERCISE_H
#define AS_CLI_EXERCISE_H

#include "airstart/assess.h"
#include "airstart/plant.h"
#include "airstart/sim.h"

#define EX_FAULTS 8
#define EX_OBJECTIVES 6
#define EX_BLOWS 8              /* blow-throughs the record keeps (the
                                   first; the rest only counted) */
#define EX_REMARKS 10
#define EX_REMARK_LEN 160
#define EX_RESULTS_DEFAULT "airstart-results.csv"
#define EX_ALLOW 8              /* commands allowed to a trainee besides
                                   a control room's */

enum ex_state {
	EX_NONE = 0,   /* no exercise */
	EX_HEADER,     /* header directives read, scoring not yet armed */
	EX_RUNNING,    /* `exercise begin': scored */
	EX_ENDED       /* `exercise end' or the time limit: score final */
};

/* A prepared fault of the exercise, under the instructor's name. */
typedef struct ex_fault {
	char name[16];          /* "F1" */
	as_fault f;             /* as prepared, with its trigger */
	int id;                 /* its prepared-fault id; 0: disarmed */
	int revealed;           /* it has acted: the trainee may see it */
} ex_fault;

/* A blow-through of the session, for the debrief and the assessment
 * record: figures from its own simulation, refreshed after every command
 * while it is the current one. */
enum ex_blow_state { EX_BLOW_UNDER_WAY = 0, EX_BLOW_DONE, EX_BLOW_SHORT };

typedef struct ex_blow {
	int after_start;        /* the starts made before it (0: none) */
	int required;           /* a re-purge was pending when it was given */
	int scored;             /* given while the exercise was scored */
	int state;              /* enum ex_blow_state */
	double t_s;             /* s it has run, by its own clock */
	double revs;            /* rev the shaft turned */
	double gas_from_lel;    /* %LEL in the manifold at its begin (NAN:
	                           not seen at its begin) */
	double gas_lel;         /* %LEL now (at its end, once ended) */
	double bottle_from_bar, bottle_bar;  /* gauge */
	double air_kg;          /* air it took */
	char end[120];          /* its blow-end event's words (cut to 119
	                           characters); "" under way */
} ex_blow;

/* `remark TEXT': the instructor's remark, with when it was made. */
typedef struct ex_remark {
	int start;              /* the starts made so far (0: none) */
	int blow;               /* the current simulation is blow-through
	                           N (1, 2, ...); 0: it is a start's */
	double t_s;             /* s of the current start or blow-through;
	                           NAN: no simulation yet */
	double elapsed_s;       /* s of the exercise scored so far; NAN:
	                           not being scored */
	char text[EX_REMARK_LEN + 1];
} ex_remark;

/* What the session keeps of blow-throughs and remarks: plain data, part
 * of the exercise value (a snapshot copies it), and not cleared by a new
 * exercise, except the remarks, which are the exercise's. */
typedef struct ex_log {
	ex_blow blow[EX_BLOWS];
	int nblows;             /* kept */
	int blows_total;        /* given */
	int blow_cur;           /* blow[] of ctx->ses.sim; -1: it is none */
	int sim_seen;           /* ctx->ses.sim was looked at (blow_cur holds) */
	int repurge_was;        /* a re-purge pending after the last command */
	ex_remark remark[EX_REMARKS];
	int nremarks;
} ex_log;

/* What the assessment has seen of a plant's engines (`exercise plant'):
 * each engine's events fed, whether it ran after them, and its clock's
 * offset on the plant's (an engine made afresh at a later button has a
 * clock of its own, its events counted again from its first). */
typedef struct ex_plant_feed {
	int fed[AS_PLANT_MAX_ENGINES];
	int running[AS_PLANT_MAX_ENGINES];
	double t0[AS_PLANT_MAX_ENGINES];   /* s */
	int gas_seen[AS_PLANT_MAX_ENGINES]; /* its gas watch's note judged */
} ex_plant_feed;

typedef struct cmd_exercise {
	int state;              /* enum ex_state */
	int loading;            /* `exercise FILE' reads the header: its
	                           `exercise begin' stops the reading */
	int stop;               /* that begin was read */
	char file[256];
	char title[128];
	char objective[EX_OBJECTIVES][128];
	int nobjectives;
	char trainee[64];       /* `trainee NAME'; "" unnamed */
	char results[256];      /* CSV appended at the end; "" none */
	ex_fault fault[EX_FAULTS];
	int nfaults;
	char allow[EX_ALLOW][24]; /* `exercise allow': command names */
	int nallow;
	int events_fed;         /* events of ctx->ses.sim the assessment saw */
	char plant[256];        /* `exercise plant FILE': the plant file as
	                           loaded; "" the single engine */
	ex_plant_feed pf;       /* the plant as the assessment saw it */
	as_assess as;
	ex_log log;             /* the session's blow-throughs, the remarks */
} cmd_exercise;

struct cmd_ctx;

/* 0 when every count, index, state and text of ex (a snapshot read
 * back) lies within its bounds, the assessment's too; else -1 with what
 * is wrong.  The prepared faults' own values are not checked here. */
int exercise_valid(const cmd_exercise *ex, char *err, size_t errlen);
/* No exercise; the results file the default one. */
void exercise_init(cmd_exercise *ex);
/* A new current simulation (from ctx_set_sim): feed the assessment
 * from it. */
void exercise_attach(struct cmd_ctx *ctx, as_sim *sim);
/* After every command: the events and alarm acknowledgements it made are
 * assessed, and the time limit ends the exercise. */
void exercise_after_command(struct cmd_ctx *ctx);
/* With a plant loaded, after every command: its engines' new events, gas
 * and alarms and its figures assessed (exercise-plant.c). */
void exercise_feed_plant(struct cmd_ctx *ctx);
/* `exercise begin' with a plant loaded: what its engines did so far is
 * not scored, the plant's figures are observed from now. */
void exercise_plant_begin(struct cmd_ctx *ctx);
/* The start button is pressed on fresh (interlocks as they are): the
 * assessment counts a refusal or a start without the required purge. */
void exercise_start_attempt(struct cmd_ctx *ctx, const as_sim *fresh);
/* The start button is pressed on the engine as it stands (ctx->ses.sim) and
 * refused: the turning interlock counts (the shaft turning, a start or
 * blow-through not under way); pressing it during a start does not. */
void exercise_start_busy(struct cmd_ctx *ctx);
/* Nonzero when prepared fault id is an exercise's fault the trainee's
 * view hides (not yet acted). */
int exercise_fault_hidden(const struct cmd_ctx *ctx, int id);
/* Print the score and its breakdown. */
void exercise_print_score(struct cmd_ctx *ctx);
/* End the exercise (why: "exercise end", "time limit"): score printed,
 * CSV line appended.  CMD_OK or CMD_ERROR (the CSV could not be
 * written: reported). */
int exercise_finish(struct cmd_ctx *ctx, const char *why);
/* `expect score|penalty OP N': the value, or -1 when no exercise. */
int exercise_value(const struct cmd_ctx *ctx, const char *name, double *v);
/* Start a new exercise's value in ex: the trainee, the results file and
 * the session's blow-throughs stay; the remarks go with the old one. */
void exercise_renew(cmd_exercise *ex);
/* A remark now; 0, or -1 with the reason (the record is full). */
int exercise_remark(struct cmd_ctx *ctx, const char *text, char *err,
                    size_t errlen);
/* Blow-through i's description ("done after 5.75 rev, ...; required")
 * for the debrief and the report. */
void exercise_blow_words(const ex_blow *b, char *buf, size_t len);
/* After every command: a new blow-through recorded, the current one's
 * figures refreshed (exercise-log.c). */
void exercise_log_after_command(struct cmd_ctx *ctx);
/* "at 12.345 s of start 2 (exercise 45.6 s)" for remark r. */
void exercise_remark_when(const ex_remark *r, char *buf, size_t len);

#endif
