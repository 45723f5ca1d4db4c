/*
 * dash_front.c - the dashboard lent to the command language as operations
 * (cli/front.h): `watch' and `join' call these through ctx->front, which
 * main.c sets, so src/cli never names src/tui.
 */
#include "tui/dash.h"
#include "tui/dash_remote.h"

const cmd_front tui_front = {
	.dashboard = tui_dashboard,
	.replay = tui_replay,
	.join = tui_join,
};
