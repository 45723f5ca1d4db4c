/*
 * class_rules_ini.c - reading a [rules] section over a rule set, in the
 * scenario format's conventions: FILE:LINE messages, "did you mean" for
 * an unknown key, ` # comments', each key once per file.
 *
 * The set is built on a copy and handed over only when every line was
 * good, so a failed load changes nothing.  In a plant file the other
 * sections are the plant loader's and are skipped here.
 */
#include "airstart/rules.h"

#include <ini.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "airstart/words.h"
#include "sim/class_rules_impl.h"
#include "sim/ini_text.h"

#define RULES_SECTION "rules"
#define FILE_MAX (1L << 20)

typedef struct rules_pass {
	as_rules r;
	unsigned flags;
	ini_place at;        /* the place in the text, the first error */
	int seen[2 * AS_RULE_COUNT_ + 1];  /* line a key was given on */
} rules_pass;

/* fgets for inih: a line per call, leading blanks and ` # comment' off
 * (inih would read an indented line as the last value's continuation). */
static char *pass_reader(char *str, int num, void *stream)
{
	return ini_place_next(&((rules_pass *)stream)->at, str, num);
}

/* The slot of key in seen[]: 2 id (+1 for its source), the last: name. */
static int seen_slot(const char *key)
{
	int is_source;

	if (strcmp(key, "name") == 0)
		return 2 * AS_RULE_COUNT_;
	int id = rules_find(key, &is_source);
	return id < 0 ? -1 : 2 * id + is_source;
}

static int pass_handler(void *user, const char *section, const char *name,
                        const char *value)
{
	rules_pass *ps = user;
	char msg[300];

	if (ps->at.err_line)
		return 0;
	if (strcmp(section, RULES_SECTION) != 0) {
		if (!(ps->flags & AS_RULES_ONLY))
			return 1;
		if (section[0] == '\0')
			return ini_place_fail(&ps->at, "key '%s' outside any section; a rules "
			                 "file has its keys under [rules]", name);
		return ini_place_fail(&ps->at, "unknown section [%s]; a rules file has "
		                 "[rules] only%s", section,
		                 as_edit_distance(section, RULES_SECTION) <= 2 ?
		                 " (did you mean [rules]?)" : "");
	}
	int slot = seen_slot(name);
	if (slot >= 0 && ps->seen[slot])
		return ini_place_fail(&ps->at, "%s given twice in this file (first on line "
		                 "%d); give each key once", name, ps->seen[slot]);
	if (as_rules_set(&ps->r, name, value, msg, sizeof msg) < 0)
		return ini_place_fail(&ps->at, "%s", msg);
	ps->seen[slot] = ps->at.line;
	return 1;
}

static int load_fail(char *err, size_t errlen, const char *path, int line,
                     const char *msg)
{
	if (line > 0)
		snprintf(err, errlen, "%s:%d: %s", path, line, msg);
	else
		snprintf(err, errlen, "%s: %s", path, msg);
	return -1;
}

/* The line the multi-engine clip was last set on, for its message. */
static int clip_line(const rules_pass *ps)
{
	int a = ps->seen[2 * AS_RULE_MULTI_MIN];
	int b = ps->seen[2 * AS_RULE_MULTI_MAX];

	return a > b ? a : b;
}

int as_rules_load_text(as_rules *r, const char *path, const char *text,
                       unsigned flags, char *err, size_t errlen)
{
	rules_pass *ps = calloc(1, sizeof *ps);
	char msg[300];
	int rc = 0;

	if (!ps)
		return load_fail(err, errlen, path, 0, "out of memory");
	ps->r = *r;
	ps->flags = flags;
	ps->at.pos = text ? text : "";
	int e = ini_parse_stream(pass_reader, ps, pass_handler, ps);
	if (e > 0 && (!ps->at.err_line || e < ps->at.err_line))
		rc = load_fail(err, errlen, path, e, "not an INI line; use "
		               "[section], key = value or a # comment");
	else if (ps->at.err_line)
		rc = load_fail(err, errlen, path, ps->at.err_line, ps->at.msg);
	else if (e != 0)
		rc = load_fail(err, errlen, path, 0, "cannot parse");
	else if (rules_validate(&ps->r, msg, sizeof msg) < 0)
		rc = load_fail(err, errlen, path, clip_line(ps), msg);
	if (rc == 0)
		*r = ps->r;
	free(ps);
	return rc;
}

int as_rules_load_file(as_rules *r, const char *path, unsigned flags,
                       char *err, size_t errlen)
{
	FILE *fp = fopen(path, "rb");
	char *text;
	long n;

	if (!fp)
		return load_fail(err, errlen, path, 0, "cannot open");
	if (fseek(fp, 0, SEEK_END) != 0 || (n = ftell(fp)) < 0 ||
	    n > FILE_MAX || fseek(fp, 0, SEEK_SET) != 0) {
		fclose(fp);
		return load_fail(err, errlen, path, 0, "cannot read (at most 1 "
		                 "MiB)");
	}
	text = malloc((size_t)n + 1);
	if (!text || fread(text, 1, (size_t)n, fp) != (size_t)n) {
		free(text);
		fclose(fp);
		return load_fail(err, errlen, path, 0, "cannot read");
	}
	fclose(fp);
	text[n] = '\0';
	if (memchr(text, '\0', (size_t)n)) {
		free(text);
		return load_fail(err, errlen, path, 0, "not a text file");
	}
	int rc = as_rules_load_text(r, path, text, flags, err, errlen);
	free(text);
	return rc;
}
