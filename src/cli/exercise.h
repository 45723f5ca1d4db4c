/*
 * exercise.h - an exercise in the session: its header (title, objectives,
 * the instructor's prepared faults under names, the scoring rules), the
 * trainee, and the assessment fed from the current simulation.
 *
 * cmd_exercise is one plain value inside cmd_ctx (no pointers), so that a
 * snapshot copies it with the session and a restore puts it back; a
 * restore that replaces ctx->sim through ctx_set_sim restores ctx->ex
 * after it (ctx_set_sim starts the feed of a new simulation afresh).
 */
#ifndef AS_CLI_EXERCISE_H
#define AS_CLI_EXERCISE_H

#include "airstart/assess.h"
#include "airstart/sim.h"

#define EX_FAULTS 8
#define EX_OBJECTIVES 6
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
	int events_fed;         /* events of ctx->sim the assessment saw */
	as_assess as;
} cmd_exercise;

struct cmd_ctx;

/* No exercise; the results file the default one. */
void exercise_init(cmd_exercise *ex);
/* A new current simulation (from ctx_set_sim): feed the assessment
 * from it. */
void exercise_attach(struct cmd_ctx *ctx, as_sim *sim);
/* After every command: the events and alarm acknowledgements it made are
 * assessed, and the time limit ends the exercise. */
void exercise_after_command(struct cmd_ctx *ctx);
/* The start button is pressed on fresh (interlocks as they are): the
 * assessment counts a refusal or a start without the required purge. */
void exercise_start_attempt(struct cmd_ctx *ctx, const as_sim *fresh);
/* The start button is pressed on the engine as it stands (ctx->sim) and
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

#endif
