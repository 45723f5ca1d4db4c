/*
 * lineinput.c - reading command lines: from a stream with a bounded buffer,
 * so that a runaway or binary input cannot make airstart swallow memory,
 * or through libedit at a terminal, with history and Tab completion.
 */
#include "cli/lineinput.h"

#include <errno.h>
#include <histedit.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <wchar.h>

#include "airstart/files.h"
#include "cli/complete.h"
#include "cli/ctx.h"

struct lineinput {
	FILE *in;
	FILE *prompt_out;
	char *buf;
	size_t cap;

	/* libedit; el NULL for a plain stream */
	EditLine *el;
	History *hist;
	FILE *out, *err;
	const cmd_ctx *ctx;
	char prompt[256];
	char histpath[1024];
	int hist_warned;
	lineinput_wait_fn wait;     /* lineinput_set_wait; NULL: none */
	void *wait_ud;
	mbstate_t mb;               /* li_getc's character so far */
};

static int li_keep(lineinput *li, const char *s, size_t n);
static void li_enter(lineinput *li, const char *s);

static char *
li_prompt(EditLine *el)
{
	lineinput *li = NULL;

	el_get(el, EL_CLIENTDATA, &li);
	return li != NULL ? li->prompt : "> ";
}

static void
li_warn(lineinput *li, const char *what)
{
	if (li->hist_warned++)
		return;
	fprintf(li->err, "airstart: warning: history %s %s: %s; going on "
	        "without it\n", what, li->histpath,
	        errno ? strerror(errno) : "failed");
}

/* Print the candidates in columns under the line, as a shell does. */
static void
li_list(lineinput *li, const complete_list *cl)
{
	size_t w = 0, l;
	int i, cols;

	for (i = 0; i < cl->n; i++) {
		l = strlen(cl->item[i]);
		w = l > w ? l : w;
	}
	cols = (int)(78 / (w + 2));
	if (cols < 1)
		cols = 1;
	fputc('\n', li->out);
	for (i = 0; i < cl->n; i++)
		fprintf(li->out, "%-*s%s", (int)w + 2, cl->item[i],
		        (i + 1) % cols == 0 || i + 1 == cl->n ? "\n" : "");
	fflush(li->out);
}

/*
 * Tab: one candidate is inserted whole with a space after it (not after a
 * directory); several are extended to their common part, and when that
 * adds nothing they are listed.
 */
static unsigned char
li_complete(EditLine *el, int ch)
{
	lineinput *li = NULL;
	const LineInfo *inf = el_line(el);
	complete_list cl;
	size_t have, common;
	char *add;
	unsigned char r = CC_REFRESH;

	(void)ch;
	el_get(el, EL_CLIENTDATA, &li);
	if (li == NULL || inf == NULL)
		return CC_ERROR;
	complete_line(li->ctx, inf->buffer,
	              (size_t)(inf->cursor - inf->buffer), &cl);
	if (cl.n == 0)
		return CC_ERROR;
	have = (size_t)(inf->cursor - inf->buffer) - cl.word_start;
	common = complete_common(&cl);
	if (common > have || cl.n == 1) {
		size_t n = common - have;
		int space = cl.n == 1 && cl.item[0][common - 1] != '/';

		add = malloc(n + 2);
		if (add != NULL) {
			memcpy(add, cl.item[0] + have, n);
			add[n] = ' ';
			add[n + space] = '\0';
			if (add[0] != '\0' && el_insertstr(el, add) != 0)
				r = CC_ERROR;
			free(add);
		}
	} else {
		li_list(li, &cl);
		r = CC_REDISPLAY;
	}
	complete_free(&cl);
	return r;
}

/*
 * libedit's read of a key when a wait is set: wait first (the socket is
 * serviced meanwhile), then read a byte at a time and put the bytes of a
 * multibyte character together, as libedit's own read does.  1 a
 * character, 0 end of input, -1 an error or a signal (the Ctrl-C check
 * in li_read_editline then abandons the line).
 */
static int
li_getc(EditLine *el, wchar_t *wc)
{
	lineinput *li = NULL;
	int fd;

	el_get(el, EL_CLIENTDATA, &li);
	if (li == NULL)
		return -1;
	fd = fileno(li->in);
	for (;;) {
		char b;
		ssize_t n;
		size_t r;

		if (li->wait != NULL && li->wait(li->wait_ud, fd) != 0)
			return -1;
		n = read(fd, &b, 1);
		if (n == 0)
			return 0;
		if (n < 0) {
			if (errno == EINTR && li->ctx != NULL &&
			    (li->ctx->interrupt == NULL || !*li->ctx->interrupt))
				continue;
			return -1;
		}
		r = mbrtowc(wc, &b, 1, &li->mb);
		if (r == (size_t)-2)
			continue;            /* more bytes of this character */
		if (r == (size_t)-1) {   /* not a character here: as a byte */
			memset(&li->mb, 0, sizeof li->mb);
			*wc = (wchar_t)(unsigned char)b;
		}
		return 1;
	}
}

void
lineinput_set_wait(lineinput *li, lineinput_wait_fn fn, void *ud)
{
	if (li == NULL || li->el == NULL)
		return;
	li->wait = fn;
	li->wait_ud = ud;
	memset(&li->mb, 0, sizeof li->mb);
	el_set(li->el, EL_GETCFN, fn != NULL ? li_getc : EL_BUILTIN_GETCFN);
}

void
lineinput_redraw(lineinput *li, const char *prompt)
{
	if (li == NULL || li->el == NULL)
		return;
	if (prompt != NULL)
		snprintf(li->prompt, sizeof li->prompt, "%s", prompt);
	el_set(li->el, EL_REFRESH);
}

lineinput *
lineinput_new(FILE *in, FILE *prompt_out)
{
	lineinput *li = calloc(1, sizeof *li);

	if (li == NULL)
		return NULL;
	li->in = in;
	li->prompt_out = prompt_out;
	return li;
}

lineinput *
lineinput_new_editline(FILE *in, FILE *out, FILE *err, const cmd_ctx *ctx,
                       const char *histpath)
{
	lineinput *li = lineinput_new(in, NULL);
	HistEvent ev;

	if (li == NULL)
		return NULL;
	li->out = out;
	li->err = err;
	li->ctx = ctx;
	li->el = el_init("airstart", in, out, err);
	li->hist = history_init();
	if (li->el == NULL || li->hist == NULL) {
		lineinput_free(li);
		return NULL;
	}
	history(li->hist, &ev, H_SETSIZE, 1000);
	history(li->hist, &ev, H_SETUNIQUE, 1);
	el_set(li->el, EL_CLIENTDATA, li);
	el_set(li->el, EL_PROMPT, li_prompt);
	el_set(li->el, EL_EDITOR, "emacs");
	el_set(li->el, EL_SIGNAL, 1);
	el_set(li->el, EL_HIST, history, li->hist);
	/* the wide call keeps these (static) names as they are: the narrow
	 * el_set copies them, and el_end never frees the copies (valgrind:
	 * 216 bytes definitely lost per session) */
	el_wset(li->el, EL_ADDFN, L"airstart-complete",
	        L"complete the word before the cursor", li_complete);
	el_set(li->el, EL_BIND, "^I", "airstart-complete", NULL);
	el_set(li->el, EL_BIND, "^R", "em-inc-search-prev", NULL);
	/* ~/.editrc last, so that a user's own bindings win */
	el_source(li->el, NULL);
	if (histpath != NULL) {
		snprintf(li->histpath, sizeof li->histpath, "%s", histpath);
		errno = 0;
		if (access(histpath, F_OK) == 0 &&
		    history(li->hist, &ev, H_LOAD, histpath) < 0)
			li_warn(li, "file");
	}
	return li;
}

void
lineinput_free(lineinput *li)
{
	if (li == NULL)
		return;
	if (li->el != NULL)
		el_end(li->el);
	if (li->hist != NULL)
		history_end(li->hist);
	free(li->buf);
	free(li);
}

static int
li_keep(lineinput *li, const char *s, size_t n)
{
	if (n + 1 > li->cap) {
		char *nb = realloc(li->buf, n + 1);

		if (nb == NULL)
			return LI_ERROR;
		li->buf = nb;
		li->cap = n + 1;
	}
	memcpy(li->buf, s, n);
	li->buf[n] = '\0';
	return LI_OK;
}

/* libedit writes the entries to a stream, the writer's temporary. */
typedef struct li_hist {
	History *hist;
} li_hist;

static int
li_save_fn(FILE *fp, const void *ud)
{
	const li_hist *h = ud;
	HistEvent ev;

	return history(h->hist, &ev, H_SAVE_FP, fp) < 0 ? -1 : 0;
}

/* The history file through a temporary beside it (airstart/files.h), so
 * that a session killed while saving leaves the history it had: libedit's
 * own H_SAVE writes the file in place. */
static void
li_save(lineinput *li)
{
	li_hist h = { li->hist };
	char err[1200];

	errno = 0;
	if (as_file_write(li->histpath, li_save_fn, &h, err, sizeof err) == 0 ||
	    li->hist_warned++)
		return;
	fprintf(li->err, "airstart: warning: history file not saved: %s; "
	        "going on without it\n", err);
}

/* A new newest entry, saved at once.  Entries keep the newline el_gets
 * returns with a line, as every entry of an existing history file has. */
static void
li_enter(lineinput *li, const char *s)
{
	HistEvent ev;

	history(li->hist, &ev, H_ENTER, s);
	if (li->histpath[0] != '\0' && !li->hist_warned)
		li_save(li);
}

int
lineinput_history_add(lineinput *li, const char *line)
{
	size_t n = strlen(line);
	char *s;

	if (li == NULL || li->hist == NULL || n == 0)
		return -1;
	s = malloc(n + 2);
	if (s == NULL)
		return -1;
	memcpy(s, line, n);
	s[n] = '\n';
	s[n + (line[n - 1] != '\n')] = '\0';
	li_enter(li, s);
	free(s);
	return 0;
}

/* H_FIRST is the newest entry, H_NEXT steps to older ones.  Copied out
 * (never into li->buf: the line being run may still live there). */
int
lineinput_history_get(lineinput *li, int n, char *buf, size_t len)
{
	HistEvent ev;
	size_t k;

	if (li == NULL || li->hist == NULL || n < 0 || len == 0 ||
	    history(li->hist, &ev, H_FIRST) < 0)
		return -1;
	while (n-- > 0)
		if (history(li->hist, &ev, H_NEXT) < 0)
			return -1;
	k = strcspn(ev.str, "\n");
	if (k >= len)
		k = len - 1;
	memcpy(buf, ev.str, k);
	buf[k] = '\0';
	return 0;
}

/* One line from libedit; a Ctrl-C abandons what was typed. */
static int
li_read_editline(lineinput *li, const char *prompt, char **line, size_t *len)
{
	as_interrupt_flag *intr = li->ctx != NULL ? li->ctx->interrupt :
	                              NULL;
	const char *s;
	int count = 0;
	size_t n;

	snprintf(li->prompt, sizeof li->prompt, "%s", prompt ? prompt : "");
	if (intr != NULL)
		*intr = 0;   /* a Ctrl-C that stopped the last command is spent */
	for (;;) {
		s = el_gets(li->el, &count);
		if (intr != NULL && *intr) {
			*intr = 0;
			fputc('\n', li->out);
			el_reset(li->el);
			continue;
		}
		break;
	}
	if (s == NULL || count <= 0)
		return LI_EOF;
	n = (size_t)count;
	if (n > 0 && s[n - 1] == '\n')
		n--;
	if (n > LINEINPUT_MAX)
		return LI_TOOLONG;
	if (n > 0)
		li_enter(li, s);
	if (li_keep(li, s, n) != LI_OK)
		return LI_ERROR;
	*line = li->buf;
	*len = n;
	return LI_OK;
}

/*
 * The buffer grows as a line needs it up to LINEINPUT_MAX; the rest of a
 * longer line is read and dropped so that the next call starts on the next
 * line, and the caller can say which line was refused.
 */
int
lineinput_read(lineinput *li, const char *prompt, char **line, size_t *len)
{
	size_t n = 0;
	int c, toolong = 0;

	if (li->el != NULL)
		return li_read_editline(li, prompt, line, len);
	if (li->prompt_out != NULL && prompt != NULL) {
		fputs(prompt, li->prompt_out);
		fflush(li->prompt_out);
	}
	while ((c = getc(li->in)) != EOF && c != '\n') {
		if (toolong)
			continue;
		if (n >= LINEINPUT_MAX) {
			toolong = 1;
			continue;
		}
		if (n + 1 >= li->cap) {
			size_t cap = li->cap ? li->cap * 2 : 256;
			char *nb = realloc(li->buf, cap);

			if (nb == NULL)
				return LI_ERROR;
			li->buf = nb;
			li->cap = cap;
		}
		li->buf[n++] = (char)c;
	}
	if (c == EOF && ferror(li->in))
		return LI_ERROR;
	if (c == EOF && n == 0 && !toolong)
		return LI_EOF;
	if (toolong)
		return LI_TOOLONG;
	if (n > 0 && li->buf[n - 1] == '\r')
		n--;
	if (li->buf == NULL) {
		li->buf = malloc(1);
		if (li->buf == NULL)
			return LI_ERROR;
		li->cap = 1;
	}
	li->buf[n] = '\0';
	*line = li->buf;
	*len = n;
	return LI_OK;
}
