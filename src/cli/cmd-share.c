/*
 * cmd-share.c - `share' opens the session to trainees' terminals on a
 * Unix-domain socket (src/cli/share.c) and `share off' closes it; `join'
 * makes this terminal a trainee's panel of another session.
 */
#include "cli/cmd.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "cli/share.h"
#include "tui/dash_remote.h"

static int share_exec(cmd_ctx *, int, char **);
static int join_exec(cmd_ctx *, int, char **);

const cmd_entry cmd_share_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"share", NULL, "exercises", 0, 1, "[PATH|off]",
	"let a trainee's terminal join this session (airstart --join PATH)",
	share_exec,
	NULL, NULL
};
const cmd_entry cmd_join_entry = {
	.flags = CMD_SANDBOX_REFUSED,
	"join", NULL, "exercises", 1, 1, "PATH",
	"this terminal becomes a trainee's panel of the session shared at PATH",
	join_exec,
	NULL, NULL
};

static int
share_exec(cmd_ctx *ctx, int argc, char **argv)
{
	char err[512];
	const char *path = share_path(ctx);

	if (argc == 2 && strcmp(argv[1], "off") == 0) {
		if (path == NULL) {
			ctx_printf(ctx, "share: the session is not shared\n");
			return CMD_OK;
		}
		snprintf(err, sizeof err, "%s", path);
		share_close(ctx, NULL);
		ctx_printf(ctx, "share: closed; %s removed\n", err);
		return CMD_OK;
	}
	if (path != NULL) {
		if (argc == 2)
			return ctx_error(ctx, "share: already shared at %s; "
			                 "'share off' first", path);
		ctx_printf(ctx, "share: %s, %d trainee%s joined (at most %d)\n",
		           path, share_trainees(ctx), share_trainees(ctx) == 1 ?
		           "" : "s", SHARE_MAX_TRAINEES);
		return CMD_OK;
	}
	if (share_open(ctx, argc == 2 ? argv[1] : NULL, err, sizeof err) != 0)
		return ctx_error(ctx, "%s", err);
	ctx_printf(ctx, "share: listening at %s\n", share_path(ctx));
	ctx_printf(ctx, "share: a trainee joins with: airstart --join %s\n",
	           share_path(ctx));
	return CMD_OK;
}

static int
join_exec(cmd_ctx *ctx, int argc, char **argv)
{
	char msg[512];

	(void)argc;
	if (share_path(ctx) != NULL)
		return ctx_error(ctx, "join: this session is shared itself; "
		                 "'share off' first");
	fflush(ctx->io.out);
	if (tui_join(argv[1], msg, sizeof msg) != 0)
		return ctx_error(ctx, "%s", msg);
	if (msg[0] != '\0')
		ctx_printf(ctx, "join: %s\n", msg);
	return CMD_OK;
}
