/*
 * cmd-campaign.h - what `campaign' (cmd-campaign.c) shares with `size'
 * (cmd-size.c), whose every bisection step is a campaign: the campaign
 * options, how they are read and checked, and the lines on the rules
 * the starts met by.
 */
#ifndef AS_CLI_CMD_CAMPAIGN_H
#define AS_CLI_CMD_CAMPAIGN_H

#include "airstart/campaign.h"
#include "cli/cmd-opt.h"
#include "cli/ctx.h"

extern const cmd_opt camp_opt_angle, camp_opt_seed,
	camp_opt_keep_temperature, camp_opt_rest;

/* v is an option cmd_opt_read found: 1 when it was one of the campaign
 * options above (kept in o), else 0. */
int camp_option(const cmd_optval *v, as_campaign_opts *o);
/* CMD_OK, or CMD_ERROR reported for a --rest out of range. */
int camp_check_rest(cmd_ctx *ctx, const char *cmd, const as_campaign_opts *o);
/* The thermal rule between starts and the low-air interlock, a line
 * each; c the campaign run (NULL: before one, as size says it). */
void camp_rules(cmd_ctx *ctx, as_scenario *sc, const as_campaign_opts *o,
                const as_campaign *c);
/* Ctrl-C: what completed, said on a fresh line. */
void camp_interrupted(cmd_ctx *ctx, const char *cmd, const char *what);

#endif
