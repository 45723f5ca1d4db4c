/*
 * cmd.h - the command table: every command of the language with its name,
 * alias, arity, usage and one-line help, and the one place that resolves a
 * typed name and checks argument counts.
 *
 * Each command family lives in its own cmd-<family>.c and exports one const
 * cmd_entry per command; cmd.c lists them.  Help, completion and the man
 * page's command list all read this table, and the options of the
 * commands that take `--name' options (cmd-opt.h) hang from it.
 */
#ifndef AS_CLI_CMD_H
#define AS_CLI_CMD_H

#include "cli/complete.h"
#include "cli/ctx.h"

/* argv[0] is the command name as typed; argc counts it.  Returns an
 * enum cmd_status; on CMD_ERROR the command changed nothing. */
typedef int (*cmd_exec_fn)(cmd_ctx *ctx, int argc, char **argv);

/* A command's properties, in its entry (.flags), so that every gate
 * asks the table rather than keeping a list of names of its own. */
enum cmd_flags {
	/* a control room's command: a trainee's panel may run it in the
	 * instructor's session (share_frame.c); an exercise may allow more
	 * (`exercise allow CMD') */
	CMD_TRAINEE = 1u << 0,
	/* refused whatever its words in the fuzz targets' sandbox: it reads
	 * or writes files, waits on a terminal, a socket or stdin, or runs
	 * many starts (cmd-sandbox.c checks the words of the rest) */
	CMD_SANDBOX_REFUSED = 1u << 1
};

/* Written with .flags first, then the rest in order: an entry names its
 * properties on its first line, and one that leaves them out does not
 * compile (its name would land in flags). */
typedef struct cmd_entry {
	unsigned flags;         /* enum cmd_flags; 0: none */
	const char *name;
	const char *alias;      /* NULL or a second name kept for scripts */
	const char *group;      /* heading in `help' */
	int min_args, max_args; /* not counting the name; max -1: no limit */
	const char *args;       /* usage after the name: "FILE [INTERVAL]" */
	const char *help;       /* one line, lower case, no full stop */
	cmd_exec_fn exec;
	/* What Tab offers for the arguments (complete-args.c); NULL: the
	 * words args names for the first one (cpl_template). */
	complete_fn complete;
	/* Its `--name' options (cmd-opt.h), NULL-terminated; NULL: none.
	 * The command's parser, `help NAME', completion and the man page's
	 * check read them here. */
	const struct cmd_opt *const *opts;
} cmd_entry;

extern const cmd_entry cmd_load_entry, cmd_set_entry, cmd_show_entry,
	cmd_params_entry;
extern const cmd_entry cmd_start_entry, cmd_run_entry, cmd_stop_entry,
	cmd_status_entry, cmd_events_entry;
extern const cmd_entry cmd_report_entry, cmd_expect_entry,
	cmd_answers_entry;                              /* cmd-answers.c */
extern const cmd_entry cmd_trace_entry;
extern const cmd_entry cmd_plot_entry;                     /* cmd-plot.c */
extern const cmd_entry cmd_campaign_entry, cmd_compare_entry,
	cmd_size_entry, cmd_sweep_entry, cmd_sensitivity_entry;
extern const cmd_entry cmd_watch_entry;
extern const cmd_entry cmd_echo_entry, cmd_help_entry, cmd_version_entry,
	cmd_quit_entry, cmd_source_entry;
extern const cmd_entry cmd_save_entry, cmd_reset_entry, cmd_refill_entry,
	cmd_mode_entry, cmd_fuel_logic_entry, cmd_onerror_entry,
	cmd_runs_entry, cmd_step_entry;
extern const cmd_entry cmd_inject_entry, cmd_faults_entry, cmd_clear_entry;
extern const cmd_entry cmd_alarms_entry, cmd_ack_entry;   /* cmd-alarm.c */
extern const cmd_entry cmd_interlocks_entry, cmd_turning_gear_entry,
	cmd_purge_entry, cmd_shutdown_entry;
extern const cmd_entry cmd_freeze_entry, cmd_snapshot_entry, cmd_restore_entry,
	cmd_snapshots_entry, cmd_backtrack_entry;   /* cmd-snapshot.c */
extern const cmd_entry cmd_record_entry, cmd_replay_entry; /* cmd-journal-record.c, -replay.c */
extern const cmd_entry cmd_debrief_entry;                  /* cmd-debrief.c */
extern const cmd_entry cmd_exercise_entry, cmd_score_entry,
	cmd_trainee_entry, cmd_view_entry;        /* cmd-exercise.c */
extern const cmd_entry cmd_remark_entry;          /* cmd-remark.c */
extern const cmd_entry cmd_plant_entry, cmd_engine_entry;  /* cmd-plant.c */
extern const cmd_entry cmd_blackout_entry;            /* cmd-blackout.c */
extern const cmd_entry cmd_rules_entry;                    /* cmd-rules.c */
/* The plant's forms of status, air and start (cmd-plant.c), which those
 * commands hand over to while a plant is loaded (ctx->ses.plant). */
int plant_cmd_status(cmd_ctx *ctx);
int plant_cmd_air(cmd_ctx *ctx);
int plant_cmd_start(cmd_ctx *ctx, const char *which);
int plant_cmd_run(cmd_ctx *ctx, int argc, char **argv);
int plant_cmd_step(cmd_ctx *ctx, int argc, char **argv); /* cmd-plant-seq.c */
/* What the plant's sequence made final since its n0-th event (each with
 * its engine's name), and its outcome once it has ended; the count now. */
void plant_seq_news(cmd_ctx *ctx, int n0);
int plant_seq_count(const cmd_ctx *ctx);
void plant_cpl_engines(cpl *c, const cmd_ctx *ctx, int all);
/* The simulation the single-engine reading commands (report, expect)
 * address: the plant's chosen engine's while a plant is loaded, else the
 * session's own (NULL before a start). */
const as_sim *cmd_addressed_sim(const cmd_ctx *ctx);
extern const cmd_entry cmd_share_entry, cmd_join_entry; /* cmd-share.c */
extern const cmd_entry cmd_arm_entry, cmd_disarm_entry,
	cmd_fire_entry;                           /* cmd-exfault.c */
/* `help exercise': a line per directive, NULL-terminated. */
extern const char *const cmd_exercise_help[];
extern const cmd_entry cmd_compressor_entry, cmd_air_entry,
	cmd_receiver_entry;   /* cmd-airplant.c */

/* `exercise allow COMMAND...' (share_frame.c): the exercise lets a joined
 * trainee run these too (kept in ctx->ses.ex, named as the table names them);
 * refused for an unknown command and for those that stay the
 * instructor's (files, the terminal, sockets, many starts:
 * CMD_SANDBOX_REFUSED; quit).  CMD_OK or reported. */
int share_exercise_allow(cmd_ctx *ctx, int argc, char **argv);

/* A simulation at rest for the next start or blow-through: on the bottle
 * and the interlock state ctx->ses.sim leaves (a full bottle when nothing has
 * drawn on it), the low-air level searched (cmd-sequence.c).  NULL with
 * the reason. */
/* Make sure there is a simulation: before the first start, one at rest
 * that time can run on (the air plant evolves).  CMD_OK or reported. */
int cmd_sim_at_rest(cmd_ctx *ctx);
/* Nonzero for a simulation nothing has happened to yet (no start, no
 * blow-through, no time run: the one `reset' leaves): the next start, or
 * time run, makes it again from the settings as they are then, so it is
 * the next start's bottle only through cmd_fresh_sim (cmd-airplant.c). */
int cmd_sim_untouched(const as_sim *sim);
as_sim *cmd_fresh_sim(cmd_ctx *ctx, char *err, size_t errlen);
/* The same simulation, for a reading of what the next start begins from
 * (status, the dashboard's gauges before it): not counted against the
 * fuzz sandbox's simulations. */
as_sim *cmd_next_sim(cmd_ctx *ctx, char *err, size_t errlen);
/* CMD_OK, or the error that the engine as it stands (ctx->ses.sim) refuses
 * `what' with: a start or blow-through under way, the shaft turning
 * (cmd-interlock.c).  The rest of the interlocks are the fresh
 * simulation's, which has the scenario's settings as they are now. */
int cmd_engine_busy(cmd_ctx *ctx, const char *what);

/* One item of a `help' list: head in a column col wide after two spaces,
 * then text wrapped to 76 columns under itself (cmd-misc.c). */
void cmd_help_item(cmd_ctx *ctx, int col, const char *head,
                   const char *text);

/* `help inject' after its usage: a line per fault word of the library
 * (as_fault_word_at), then the triggers (cmd-fault.c). */
void cmd_fault_help(cmd_ctx *ctx);

/* The scenario a command that runs its own starts (campaign, compare,
 * size, sweep, watch compare) works on (cmd-fault.c): ctx->ses.sc, or with
 * no_faults a copy without the prepared faults, returned in *own too (the
 * caller frees it; NULL when no copy was made).  NULL: out of memory,
 * reported. */
const as_scenario *cmd_fault_scenario(cmd_ctx *ctx, const char *cmd,
                                      int no_faults, as_scenario **own);
/* The line naming the faults sc runs with ("faults: #1 misfire 2" or
 * "faults: none"), on the output, or on the error stream for CSV output so
 * that the CSV stays as machines read it. */
void cmd_faults_line(cmd_ctx *ctx, const as_scenario *sc, int no_faults,
                     int csv);

/* After `save': warn on the error stream about what the file does not
 * hold (cmd-fault.c): faults of the start alone, and the state the
 * prepared ones have in a start under way. */
void cmd_faults_save_warnings(cmd_ctx *ctx);

/* Print the events of ctx->ses.sim not yet shown (cmd-sequence.c). */
void cmd_print_new_events(cmd_ctx *ctx);

int cmd_count(void);
const cmd_entry *cmd_at(int i);

/*
 * The work around every command that is not the command's own: the
 * journal records it, the start records and the exercise's assessment
 * take what it did, a shared session is serviced.  Each registers in
 * cmd.c's table of hooks, run in its order: every hook's before (the
 * command resolved and its arguments checked), the command, then every
 * hook's after with its status.  cmd_execute knows none of them by name.
 */
typedef void (*cmd_hook_fn)(cmd_ctx *ctx, int argc, char **argv, int st);
typedef struct cmd_hook {
	const char *name;       /* "journal" */
	cmd_hook_fn before;     /* NULL: none; st is CMD_OK */
	cmd_hook_fn after;      /* NULL: none */
} cmd_hook;
int cmd_hook_count(void);
const cmd_hook *cmd_hook_at(int i);

/* The command a name means, quietly: exact name or alias, else a unique
 * prefix of one; NULL for none or several.  The one resolution of names:
 * cmd_find, the trainee's gate and `exercise allow' use it. */
const cmd_entry *cmd_lookup(const char *name);

/* The same, reporting an unknown (with a suggestion) or ambiguous name
 * (listing the commands it begins) and returning NULL. */
const cmd_entry *cmd_find(cmd_ctx *ctx, const char *name);

/* Resolve argv[0], check the argument count and run the command. */
int cmd_execute(cmd_ctx *ctx, int argc, char **argv);

/* With ctx->sandbox.on: CMD_OK when ce may run with these words, else
 * the refusal, reported (cmd-sandbox.c). */
int cmd_sandbox_check(cmd_ctx *ctx, const cmd_entry *ce, int argc,
                      char **argv);

/* Report `usage: NAME ARGS' for ce; returns CMD_ERROR. */
int cmd_usage(cmd_ctx *ctx, const cmd_entry *ce);

/* Join argv[from..argc-1] with single spaces into buf; -1 when it does not
 * fit (buf then holds a truncated copy). */
int cmd_join(int argc, char **argv, int from, char *buf, size_t len);

#endif
