/*
 * term.c - curses set-up and tear-down, and every path back to a usable
 * terminal.  The only mutable global state of the dashboard lives here:
 * whether curses is open, the signal that asked us to leave, and the
 * signal dispositions to put back.
 *
 * Only LC_CTYPE follows the environment: numbers are printed by the same
 * printf everywhere, and a decimal comma must never appear in them.
 */
#include "tui/term.h"

#include <curses.h>
#include <langinfo.h>
#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static volatile sig_atomic_t term_is_open;
static volatile sig_atomic_t term_pending;
static SCREEN *term_screen;
static int term_atexit_done;

static const int term_soft_sigs[] = { SIGINT, SIGTERM };
static const int term_crash_sigs[] = { SIGSEGV, SIGBUS, SIGFPE, SIGABRT };
static struct sigaction term_old_soft[2], term_old_crash[4];

static void
term_on_soft(int sig)
{
	term_pending = sig;
}

/* A crash: put the terminal back first so the message is readable, then
 * die of the same signal.  endwin is not async-signal-safe; htop does the
 * same because the alternative is a terminal left in raw mode. */
static void
term_on_crash(int sig)
{
	if (term_is_open) {
		term_is_open = 0;
		endwin();
	}
	signal(sig, SIG_DFL);
	raise(sig);
}

static void
term_at_exit(void)
{
	term_close();
}

static void
term_signals(int install)
{
	struct sigaction sa;
	size_t i;

	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	for (i = 0; i < 2; i++) {
		if (install) {
			sa.sa_handler = term_on_soft;
			sigaction(term_soft_sigs[i], &sa, &term_old_soft[i]);
		} else {
			sigaction(term_soft_sigs[i], &term_old_soft[i], NULL);
		}
	}
	for (i = 0; i < 4; i++) {
		if (install) {
			sa.sa_handler = term_on_crash;
			sigaction(term_crash_sigs[i], &sa, &term_old_crash[i]);
		} else {
			sigaction(term_crash_sigs[i], &term_old_crash[i], NULL);
		}
	}
}

static void
term_colours(term_caps *caps)
{
	const char *nc = getenv("NO_COLOR");

	caps->colour = has_colors() && (nc == NULL || nc[0] == '\0');
	if (!caps->colour || start_color() != OK) {
		caps->colour = 0;
		return;
	}
	use_default_colors();
	init_pair(1, COLOR_GREEN, -1);
	init_pair(2, COLOR_YELLOW, -1);
	init_pair(3, COLOR_RED, -1);
	init_pair(4, COLOR_WHITE, COLOR_BLUE);
	init_pair(5, COLOR_CYAN, -1);
	init_pair(6, COLOR_GREEN, -1);
	init_pair(7, COLOR_MAGENTA, -1);
	init_pair(8, COLOR_YELLOW, -1);
	init_pair(9, COLOR_CYAN, -1);
}

int
term_open(term_caps *caps, char *err, size_t errlen)
{
	const char *cs;

	memset(caps, 0, sizeof *caps);
	if (term_is_open) {
		snprintf(err, errlen, "the dashboard is already open");
		return -1;
	}
	if (!isatty(STDOUT_FILENO) || !isatty(STDIN_FILENO)) {
		snprintf(err, errlen, "the dashboard needs a terminal");
		return -1;
	}
	setlocale(LC_CTYPE, "");
	cs = nl_langinfo(CODESET);
	caps->utf8 = cs != NULL && strcmp(cs, "UTF-8") == 0;
	fflush(stdout);
	term_screen = newterm(NULL, stdout, stdin);
	if (term_screen == NULL) {
		snprintf(err, errlen, "cannot open the terminal (TERM=%s)",
		         getenv("TERM") ? getenv("TERM") : "unset");
		return -1;
	}
	term_is_open = 1;
	term_pending = 0;
	if (!term_atexit_done && atexit(term_at_exit) == 0)
		term_atexit_done = 1;
	term_signals(1);
	cbreak();
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	curs_set(0);
	set_escdelay(25);
	timeout(40);
	term_colours(caps);
	return 0;
}

void
term_close(void)
{
	int sig = term_pending;

	if (!term_is_open)
		return;
	curs_set(1);
	endwin();
	term_is_open = 0;
	delscreen(term_screen);
	term_screen = NULL;
	term_signals(0);
	term_pending = 0;
	fflush(stdout);
	if (sig == SIGTERM)
		raise(SIGTERM);
}

int
term_signal(void)
{
	return term_pending;
}

void
term_timeout(int ms)
{
	timeout(ms);
}

int
term_attr(const term_caps *caps, int role)
{
	static const int mono[TR_ROLES] = {
		A_NORMAL, A_NORMAL, A_BOLD, A_REVERSE | A_BOLD, A_REVERSE,
		A_DIM, A_BOLD, A_NORMAL, A_BOLD, A_UNDERLINE, A_DIM
	};
	static const int pair[TR_ROLES] = { 0, 1, 2, 3, 4, 0, 0, 5, 7, 8, 6 };

	if (role < 0 || role >= TR_ROLES)
		return A_NORMAL;
	if (!caps->colour)
		return mono[role];
	if (role == TR_ALARM)
		return (int)(COLOR_PAIR(3) | A_BOLD);
	if (role == TR_DIM)
		return A_DIM;
	if (role == TR_MARK)
		return A_BOLD;
	return (int)COLOR_PAIR(pair[role]);
}
