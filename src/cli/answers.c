/*
 * answers.c - the session's table of named study figures (answers.h).
 */
#include "cli/answers.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Every study that stores answers; a new one adds its line. */
const answer_study answer_studies[] = {
	{ "blackout", "blackout" },
	{ "rules", "rules" },
	{ "size.plant", "size --plant" },
	{ "size", "size" },
	{ "compare", "compare" },
	{ "campaign", "campaign" },
	{ "sweep", "sweep" },
	{ "sensitivity", "sensitivity" },
	{ NULL, NULL }
};

/* name begins with prefix and a dot */
static int
under(const char *name, const char *prefix)
{
	size_t n = strlen(prefix);

	return strncmp(name, prefix, n) == 0 && name[n] == '.';
}

const answer_study *
answers_study_of(const char *name)
{
	const answer_study *best = NULL;

	for (const answer_study *s = answer_studies; s->prefix; s++)
		if (under(name, s->prefix) &&
		    (best == NULL || strlen(s->prefix) > strlen(best->prefix)))
			best = s;
	return best;
}

/* name is study's own: under its prefix and not under a longer study's
 * (forgetting "size" keeps what "size --plant" stored as size.plant.*) */
static int
owned_by(const char *name, const char *study)
{
	const answer_study *s = answers_study_of(name);

	if (!under(name, study))
		return 0;
	return s == NULL || strlen(s->prefix) <= strlen(study);
}

void
answers_forget(ses_answers *t, const char *study)
{
	int64_t j = 0;

	for (int64_t i = 0; i < t->n; i++)
		if (!owned_by(t->a[i].name, study))
			t->a[j++] = t->a[i];
	/* the rest zeroed: a snapshot of the table holds no stale names */
	memset(&t->a[j], 0, (size_t)(t->n - j) * sizeof t->a[0]);
	t->n = j;
}

int
answers_set(ses_answers *t, const char *name, double value,
            const char *unit)
{
	ses_answer *a = NULL;

	if (strlen(name) >= ANSWER_NAME_MAX || strlen(unit) >= ANSWER_UNIT_MAX)
		return -1;
	for (int64_t i = 0; i < t->n && a == NULL; i++)
		if (strcmp(t->a[i].name, name) == 0)
			a = &t->a[i];
	if (a == NULL) {
		if (t->n >= ANSWERS_MAX)
			return -1;
		a = &t->a[t->n++];
	}
	memset(a, 0, sizeof *a);
	memcpy(a->name, name, strlen(name));
	memcpy(a->unit, unit, strlen(unit));
	a->value = value;
	return 0;
}

const ses_answer *
answers_find(const ses_answers *t, const char *name)
{
	for (int64_t i = 0; i < t->n; i++)
		if (strcmp(t->a[i].name, name) == 0)
			return &t->a[i];
	return NULL;
}

/* s holds a terminated string of printable characters within its size */
static int
printable(const char *s, size_t size)
{
	const char *end = memchr(s, '\0', size);

	if (end == NULL)
		return 0;
	for (; s < end; s++)
		if (*s < 0x21 || *s > 0x7e)
			return 0;
	return 1;
}

int
answers_valid(const ses_answers *t, char *err, size_t errlen)
{
	if (t->n < 0 || t->n > ANSWERS_MAX) {
		snprintf(err, errlen, "%lld answers (allowed 0 .. %d)",
		         (long long)t->n, ANSWERS_MAX);
		return -1;
	}
	for (int64_t i = 0; i < t->n; i++) {
		const ses_answer *a = &t->a[i];

		if (!printable(a->name, sizeof a->name) ||
		    (a->unit[0] && !printable(a->unit, sizeof a->unit)) ||
		    memchr(a->unit, '\0', sizeof a->unit) == NULL) {
			snprintf(err, errlen, "answer %lld: its name or unit is "
			         "unterminated or not printable", (long long)i + 1);
			return -1;
		}
		if (answers_study_of(a->name) == NULL) {
			snprintf(err, errlen, "answer %lld: '%s' belongs to no "
			         "study", (long long)i + 1, a->name);
			return -1;
		}
		if (isinf(a->value)) {
			snprintf(err, errlen, "answer %lld: %s is infinite "
			         "(allowed a number, or NaN: not reached)",
			         (long long)i + 1, a->name);
			return -1;
		}
	}
	return 0;
}

void
answers_studies_list(char *buf, size_t len)
{
	size_t used = 0;

	if (len == 0)
		return;
	buf[0] = '\0';
	for (const answer_study *s = answer_studies; s->prefix; s++) {
		int n = snprintf(buf + used, len - used, "%s%s",
		                 used ? ", " : "", s->prefix);

		if (n < 0 || (size_t)n >= len - used)
			return;
		used += (size_t)n;
	}
}
