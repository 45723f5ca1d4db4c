/*
 * cmd-ensemble.h - `--ensemble N [--ensemble-seed S]' for campaign, size
 * and sweep: the options read where each command reads its own, and the
 * ensemble's run and its spread printed here, so that the commands' own
 * files only hand over.
 */
#ifndef AS_CLI_CMD_ENSEMBLE_H
#define AS_CLI_CMD_ENSEMBLE_H

#include "airstart/campaign.h"
#include "cli/cmd-opt.h"
#include "cli/ctx.h"
#include "cli/study-csv.h"

typedef struct cmd_ens {
	long members;          /* 0: no ensemble */
	long seed;             /* --ensemble-seed, default 1 */
	int seed_given;
} cmd_ens;

void cmd_ens_init(cmd_ens *e);
/* v is an option cmd_opt_read found: when it is --ensemble or
 * --ensemble-seed (cmd_opt_ensemble, cmd_opt_ensemble_seed), keep its
 * value in e and return 1; else 0. */
int cmd_ens_take(cmd_ens *e, const cmd_optval *v);
/* After the options: CMD_OK, or CMD_ERROR for a seed without members. */
int cmd_ens_check(cmd_ctx *ctx, const char *cmd, const cmd_ens *e);

/* The ensemble's campaign from the session's scenario (its faults unless
 * no_faults), as text and the tables so asks for (a row per member; the
 * summary a row per count of starts).  CMD_OK or CMD_ERROR. */
int cmd_ens_campaign(cmd_ctx *ctx, const cmd_ens *e,
                     const as_campaign_opts *o, int no_faults,
                     study_out *so);
/* The ensemble's sizing for each mode (nmodes 0: the scenario's), as
 * text and the tables so asks for (a row per mode and member; the
 * summary a row per mode). */
int cmd_ens_size(cmd_ctx *ctx, const cmd_ens *e, const as_size_opts *o,
                 const char *const *modes, int nmodes, int no_faults,
                 study_out *so);
/* The ensemble's sweep: sw as the sweep command built it; csv NULL, "-"
 * or a file for every member's runs. */
int cmd_ens_sweep(cmd_ctx *ctx, const cmd_ens *e, as_sweep *sw,
                  const char *csv, int campaign, long seed, int no_faults);

/* A sweep's CSV cut short by Ctrl-C, the one way of `sweep --csv FILE'
 * and `sweep --ensemble N --csv FILE' (cmd-sweep.c): the rows that
 * completed go to FILE.partial and FILE is kept (cmd_sweep_csv_path: the
 * file to write, csv itself when the sweep is whole or csv is "-"); once
 * written (st CMD_OK), cmd_sweep_csv_cut says where they are and returns
 * the status, CMD_SWEEP_INTERRUPTED when cut, else st. */
#define CMD_SWEEP_INTERRUPTED 130   /* 128 + SIGINT */
const char *cmd_sweep_csv_path(const char *csv, int cut, char *buf,
                               size_t len);
int cmd_sweep_csv_cut(cmd_ctx *ctx, const char *csv, const char *path,
                      int cut, int st);

#endif
