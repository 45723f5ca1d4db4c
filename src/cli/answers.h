/*
 * answers.h - what the studies of a session answered, by name, for
 * `expect' (and for whatever else reads a study's figures by name).
 *
 * A study stores each figure it found as "STUDY.FIELD" with its unit
 * ("blackout.running", "rules.failed", "size.plant.volume_m3"), after
 * forgetting what its previous run stored, so a name always holds the
 * last run's figure.  The table is a plain value inside the session
 * (session.h): a copy of the session, a snapshot and a restore carry it
 * as they carry the campaigns.
 */
#ifndef AS_CLI_ANSWERS_H
#define AS_CLI_ANSWERS_H

#include <stddef.h>
#include <stdint.h>

#define ANSWERS_MAX 512
#define ANSWER_NAME_MAX 48
#define ANSWER_UNIT_MAX 16

typedef struct ses_answer {
	char name[ANSWER_NAME_MAX];
	char unit[ANSWER_UNIT_MAX];  /* as units.c spells it; "" a count */
	double value;                /* in unit; NaN: not reached */
} ses_answer;

typedef struct ses_answers {
	int64_t n;                   /* entries used (an int64: no padding) */
	ses_answer a[ANSWERS_MAX];
} ses_answers;

/* The studies that store answers, each with the command that makes them,
 * for the message of an `expect' that comes before the study. */
typedef struct answer_study {
	const char *prefix;          /* "blackout": names "blackout.*" */
	const char *command;         /* "blackout" */
} answer_study;
extern const answer_study answer_studies[];   /* ends with NULL prefix */

/* The study whose names name begins with ("size.plant.x": size.plant),
 * the longest prefix that fits, or NULL. */
const answer_study *answers_study_of(const char *name);

/* Drop every answer of study: the names under "study." that no longer
 * study owns (forgetting "size" drops "size.onoff.*" but keeps
 * "size.plant.*", which `size --plant' stored). */
void answers_forget(ses_answers *t, const char *study);

/* Store name = value unit, replacing an answer of that name.  0, or -1
 * when the name or unit is too long or the table is full. */
int answers_set(ses_answers *t, const char *name, double value,
                const char *unit);

/* The studies' prefixes as "blackout, rules, ...", for messages. */
void answers_studies_list(char *buf, size_t len);

/* The answer called name, or NULL. */
const ses_answer *answers_find(const ses_answers *t, const char *name);

/* A table read back from a file: the count in range, every name and
 * unit terminated and printable, every name in a known study, the
 * values a number or NaN.  0, or -1 with what is wrong. */
int answers_valid(const ses_answers *t, char *err, size_t errlen);

#endif
