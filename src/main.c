/*
 * main.c - the airstart program: reads the options, sets up the command
 * context on the built-in or a given scenario, and picks what to read
 * commands from (-c text, a script file, or stdin with a prompt on a
 * terminal).
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "airstart/scenario.h"
#include "cli/ctx.h"
#include "cli/heap.h"
#include "cli/histfile.h"
#include "cli/lineinput.h"
#include "cli/script.h"
#include "tui/dash.h"
#include "tui/dash_remote.h"

#ifndef AS_VERSION
#define AS_VERSION "unknown"
#endif

typedef struct opts {
	const char *file;       /* -f FILE or the operand */
	const char *scenario;   /* --scenario FILE */
	const char **cmds;      /* every -c, in order */
	int ncmds;
	int keep_going, quiet;
	int dashboard;          /* --dashboard: `watch' before the REPL */
	const char *join;       /* --join PATH: a trainee's terminal */
} opts;

static void
usage(FILE *fp)
{
	fputs("usage: airstart [options] [FILE.air]\n"
	      "\n"
	      "Simulate the compressed-air start of a marine gas engine.\n"
	      "\n"
	      "  -f FILE          run the script FILE ('-': stdin), then exit;\n"
	      "                   'airstart FILE.air' is the same\n"
	      "  -c 'CMD; CMD'    run these commands (before FILE), then exit;\n"
	      "                   may be given more than once\n"
	      "  -k               keep going after a failed command or expect\n"
	      "  -q               quiet: no banner, no progress lines, no "
	      "event log\n"
	      "  --scenario FILE  load this scenario (INI) instead of the "
	      "built-in c26-33l9\n"
	      "  --help           show this help and exit\n"
	      "  --version        show the version and exit\n"
	      "  --dashboard      open the live dashboard ('watch') first;\n"
	      "                   q leaves it for the prompt\n"
	      "  --join PATH      a trainee's panel of the session shared at\n"
	      "                   PATH (its 'share'); without a terminal, the\n"
	      "                   lines of stdin are sent as commands; exits 2\n"
	      "                   when refused (another user's or another\n"
	      "                   build's session), 0 when it is closed\n"
	      "\n"
	      "Without FILE and -c, commands are read from stdin, with a "
	      "prompt on a terminal.\n"
	      "Scripts may start with '#!/usr/bin/env -S airstart -f'.\n"
	      "The commands: 'airstart -c help', 'help COMMAND', or "
	      "man airstart.\n"
	      "Exit status: 0 all commands and expects held, 1 an expect "
	      "failed,\n"
	      "2 a usage or input error or a failed command.\n", fp);
}

/* "airstart: what 'arg'" (arg may be NULL) and a pointer to --help. */
static int
bad_usage(const char *what, const char *arg)
{
	if (arg != NULL)
		fprintf(stderr, "airstart: %s '%s'\n", what, arg);
	else
		fprintf(stderr, "airstart: %s\n", what);
	fputs("Try 'airstart --help'.\n", stderr);
	return 2;
}

/*
 * Short options may be grouped (-kq) and take their argument attached or
 * as the next word (-fFILE, -f FILE), as getopt does; the long ones are
 * few enough to match by hand.  Returns -1 to go on, else an exit status.
 */
static int
parse_opts(int argc, char **argv, opts *o)
{
	int i;

	for (i = 1; i < argc; i++) {
		const char *a = argv[i];

		if (strcmp(a, "--help") == 0) {
			usage(stdout);
			return 0;
		}
		if (strcmp(a, "--dashboard") == 0) {
			o->dashboard = 1;
			continue;
		}
		if (strcmp(a, "--version") == 0) {
			printf("airstart %s\n", AS_VERSION);
			return 0;
		}
		if (strncmp(a, "--scenario", 10) == 0 &&
		    (a[10] == '=' || a[10] == '\0')) {
			if (a[10] == '=')
				o->scenario = a + 11;
			else if (++i < argc)
				o->scenario = argv[i];
			else
				return bad_usage("a FILE must follow", a);
			continue;
		}
		if (strncmp(a, "--join", 6) == 0 &&
		    (a[6] == '=' || a[6] == '\0')) {
			if (a[6] == '=')
				o->join = a + 7;
			else if (++i < argc)
				o->join = argv[i];
			else
				return bad_usage("a PATH must follow", a);
			continue;
		}
		if (strcmp(a, "--") == 0) {
			i++;
			break;
		}
		if (a[0] != '-' || a[1] == '\0')
			break;
		if (a[1] == '-')
			return bad_usage("unknown option", a);
		for (a++; *a != '\0'; a++) {
			const char *val;

			if (*a == 'k') {
				o->keep_going = 1;
				continue;
			}
			if (*a == 'q') {
				o->quiet = 1;
				continue;
			}
			if (*a != 'f' && *a != 'c') {
				char opt[3] = { '-', *a, '\0' };

				return bad_usage("unknown option", opt);
			}
			val = a[1] != '\0' ? a + 1 : i + 1 < argc ? argv[++i] :
			      NULL;
			if (val == NULL)
				return bad_usage(*a == 'f' ? "-f needs a FILE" :
				                 "-c needs commands", NULL);
			if (*a == 'c')
				o->cmds[o->ncmds++] = val;
			else if (o->file != NULL)
				return bad_usage("only one script file, not",
				                 val);
			else
				o->file = val;
			break;
		}
	}
	if (i < argc && o->file == NULL)
		o->file = argv[i++];
	if (i < argc)
		return bad_usage("unexpected argument", argv[i]);
	return -1;
}

/* The one process-global: set by SIGINT, read by the engine between steps
 * (as_sim_set_interrupt) and cleared before each command. */
static as_interrupt_flag interrupted;

static void
on_sigint(int sig)
{
	(void)sig;
	interrupted = 1;
}

/* Ctrl-C interrupts the command, not airstart, when commands come from
 * stdin; a script file keeps the default (Ctrl-C ends it). */
static void
catch_sigint(cmd_ctx *ctx)
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_sigint;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = SA_RESTART;
	if (sigaction(SIGINT, &sa, NULL) == 0)
		ctx->interrupt = &interrupted;
}

/* libedit with the history file, or the plain reader if it cannot start. */
static lineinput *
open_terminal(cmd_ctx *ctx)
{
	char path[1024], err[512];
	const char *hp = path;
	lineinput *li;

	if (histfile_path(path, sizeof path, err, sizeof err) != 0) {
		fprintf(stderr, "airstart: warning: no history: %s\n", err);
		hp = NULL;
	}
	li = lineinput_new_editline(stdin, stdout, stderr, ctx, hp);
	return li != NULL ? li : lineinput_new(stdin, stdout);
}

static int
run_stdin(cmd_ctx *ctx)
{
	int tty = isatty(STDIN_FILENO);
	lineinput *li;

	catch_sigint(ctx);
	li = ctx->input != NULL ? ctx->input :
	     tty ? open_terminal(ctx) : lineinput_new(stdin, NULL);
	ctx->input = NULL;
	if (li == NULL) {
		fputs("airstart: out of memory\n", stderr);
		return 2;
	}
	if (!tty) {
		lineinput_free(li);
		return script_run_file(ctx, "-");
	}
	ctx->io.interactive = 1;
	ctx->input = li;   /* `watch' shares the prompt's history */
	if (!ctx->io.quiet)
		ctx_printf(ctx, "airstart %s - %s; 'help' lists the commands, "
		           "'quit' leaves\n", AS_VERSION,
		           as_scenario_name(ctx->ses.sc));
	script_run(ctx, li, NULL);
	if (!ctx->quit)
		ctx_printf(ctx, "\n");
	ctx->input = NULL;
	lineinput_free(li);
	return 0;
}

/* --join PATH: this terminal a trainee's panel of a shared session (or
 * without a terminal, stdin's lines sent as commands); nothing else. */
static int
join_main(const char *path)
{
	char msg[512];
	int st;

	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))
		return tui_join_batch(path, stdin, stdout, stderr);
	/* the status is the join's own (share_join_status), as the batch's */
	if ((st = tui_join(path, msg, sizeof msg)) != 0)
		fprintf(stderr, "airstart: %s\n", msg);
	else if (msg[0] != '\0')
		printf("airstart: %s\n", msg);
	return st;
}

int
main(int argc, char **argv)
{
	opts o;
	cmd_ctx ctx;
	as_scenario *sc;
	char err[512];
	int st, i;

	(void)heap_keep_freed();   /* before the first allocation (heap.h) */
	memset(&o, 0, sizeof o);
	o.cmds = calloc((size_t)argc, sizeof *o.cmds);
	if (o.cmds == NULL)
		return 2;
	st = parse_opts(argc, argv, &o);
	if (st < 0 && o.join != NULL) {
		free(o.cmds);
		return join_main(o.join);
	}
	if (st >= 0) {
		free(o.cmds);
		return st;
	}
	sc = o.scenario != NULL ? as_scenario_load(o.scenario, err, sizeof err)
	                        : as_scenario_new_default(err, sizeof err);
	if (sc == NULL) {
		fprintf(stderr, "airstart: %s\n", err);
		free(o.cmds);
		return 2;
	}
	ctx_init(&ctx, sc, stdout, stderr);
	ctx.front = &tui_front;     /* `watch' and `join' reach the dashboard */
	ctx.io.quiet = o.quiet;
	ctx.onerror = o.keep_going ? CTX_ONERROR_CONTINUE : CTX_ONERROR_STOP;

	for (i = 0; i < o.ncmds && !ctx.quit; i++) {
		st = script_run_string(&ctx, o.cmds[i], "-c");
		if (st != 0 && ctx.onerror == CTX_ONERROR_STOP)
			break;
	}
	if (o.ncmds == 0 && o.file == NULL && o.dashboard) {
		/* the prompt's reader first: the dashboard's `:' line shares
		 * its history, and the REPL after `q' goes on with it */
		if (isatty(STDIN_FILENO) && isatty(STDOUT_FILENO))
			ctx.input = open_terminal(&ctx);
		script_run_string(&ctx, "watch", "--dashboard");
	}
	if (o.ncmds == 0 && o.file == NULL)
		st = ctx.quit ? ctx.status : run_stdin(&ctx);
	else if (o.file != NULL && !ctx.quit &&
	         (ctx.status == 0 || ctx.onerror == CTX_ONERROR_CONTINUE))
		script_run_file(&ctx, o.file);
	if (o.ncmds > 0 || o.file != NULL)
		st = ctx.status;
	/* A trace left open is closed here, where a lost row can still be
	 * reported and change the exit status. */
	ctx.io.source = NULL;
	if (trace_close(&ctx) != 0 && st < 2)
		st = 2;

	lineinput_free(ctx.input);   /* `:quit' in the dashboard: no REPL */
	ctx.input = NULL;
	ctx_free(&ctx);
	if (fflush(stdout) != 0 || ferror(stdout)) {
		fputs("airstart: error writing output\n", stderr);
		st = 2;
	}
	free(o.cmds);
	return st;
}
