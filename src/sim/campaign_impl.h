/*
 * campaign_impl.h - what the campaign files (campaign.c, compare.c,
 * sizing.c, sweep*.c) share and front ends do not see.
 */
#ifndef AS_SIM_CAMPAIGN_IMPL_H
#define AS_SIM_CAMPAIGN_IMPL_H

#include <stddef.h>
#include "airstart/campaign.h"

/* Set a numeric parameter to an SI value exactly (the text it goes
 * through reads back as the same double).  0, or -1 with the scenario's
 * message (out of range, not numeric). */
int campaign_set_number(as_scenario *sc, const char *name, double si,
                        char *err, size_t errlen);

/* as_start_once drawing on bottle b (NULL: full), with o's interrupt
 * flag attached and its thermal rule between starts (keep_temperature,
 * rest_s) for out->left, the bottle it leaves.  The start is asked of the
 * one predicate (as_sim_try_start): chk (NULL: not wanted) says what it
 * said, and after a rest whether the next start could be made.  0 (a
 * refused start leaves out zeroed, out->m.started 0), -1 with a message,
 * or AS_CAMPAIGN_INTERRUPTED (out then holds no finished start). */
int campaign_start(const as_scenario *sc, const as_bottle *b,
                   const as_campaign_opts *o, as_start_result *out,
                   as_start_check *chk, char *err, size_t errlen);

#endif
