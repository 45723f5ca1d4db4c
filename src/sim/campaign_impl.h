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

/* as_study_prepare for a start from pa (Pa gauge): the least starting
 * pressure is searched only when the low-air interlock could refuse it.
 * One probe from pa less the margin and two search tolerances tells: when
 * the air does its part from there, the search's answer (within a
 * tolerance above the threshold, which is at or below that probe) lies
 * below pa less the margin, so the interlock passes the start whatever
 * the level is, and the sweep's or campaign's start is spared the dozen
 * starts of the search.  One receiver only (two: the full search).
 * 0, or -1 with a message. */
int study_prepare_at(as_scenario *sc, double pa, char *err, size_t errlen);

/* least_start.c: the search's own probe from pa (Pa gauge) on a copy of
 * sc: 1 when the start reaches fuel-on, 0 not, -1 an error. */
int least_probe(const as_scenario *sc, double pa, char *err, size_t errlen);

#endif
