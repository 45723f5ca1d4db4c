/*
 * fuzz_share_line.c - the instructor's end of a shared session: the
 * input is what a trainee sends (command lines, each ended by a newline;
 * seeds: the trainees' lines of the tests and the commands a control
 * room has).  A session in the sandbox context (fz_ctx_open) shares
 * itself on a socket in the target's private folder (the real server,
 * its `share' command), one connection sends the input and shuts its write side,
 * and the server's polls cut it into lines, queue them, refuse what
 * they must, and run the rest through the trainee's gate and the
 * command table, answering each; the answers are read and thrown away.
 */
#include "fuzz.h"

#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include "cli/script.h"
#include "cli/share.h"

#define FZ_LINE_SAMPLES 1500     /* 15 s of simulated time: a whole start */
#define FZ_LINE_SIMS 4
#define FZ_LINE_MAX 65536        /* bytes sent: within a socket's buffer */
#define FZ_LINE_POLLS 64         /* the server's polls at most */

/* The answers that have come, read and dropped. */
static void
fz_drain(int fd)
{
	char buf[65536];
	struct pollfd pf = { fd, POLLIN, 0 };

	while (poll(&pf, 1, 0) > 0 && recv(fd, buf, sizeof buf, 0) > 0)
		;
}

static int
fz_connect(const char *path)
{
	struct sockaddr_un sa;
	int fd = socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);

	memset(&sa, 0, sizeof sa);
	sa.sun_family = AF_UNIX;
	snprintf(sa.sun_path, sizeof sa.sun_path, "%s", path);
	if (fd >= 0 && connect(fd, (struct sockaddr *)&sa, sizeof sa) != 0) {
		close(fd);
		fd = -1;
	}
	return fd;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *dir = fz_tmpdir();
	char cmd[600], *said = NULL;
	const char *path;
	cmd_ctx ctx;
	int fd;

	if (dir == NULL || size > FZ_LINE_MAX ||
	    fz_ctx_open(&ctx, FZ_LINE_SAMPLES, FZ_LINE_SIMS) != 0)
		return 0;
	/* opened by the command, as the instructor opens it (its hooks
	 * count the commands under way, between which lines run); the
	 * sandbox refuses `share' itself, so it is off for that one line */
	snprintf(cmd, sizeof cmd, "share %s/s.sock", dir);
	ctx.sandbox.on = 0;
	(void)script_run_captured(&ctx, cmd, &said);
	free(said);
	ctx.sandbox.on = 1;
	if ((path = share_path(&ctx)) == NULL) {
		fz_ctx_close(&ctx);
		return 0;
	}
	if ((fd = fz_connect(path)) >= 0) {
		if (size > 0)
			(void)!send(fd, data, size, MSG_NOSIGNAL);
		shutdown(fd, SHUT_WR);
		/* until every line is answered and the trainee has left */
		for (int i = 0; i < FZ_LINE_POLLS; i++) {
			(void)share_poll(&ctx, SHARE_AT_COMMAND, NULL, 0);
			fz_drain(fd);
			if (share_trainees(&ctx) == 0)
				break;       /* the first poll took it in */
		}
		close(fd);
	}
	fz_ctx_close(&ctx);         /* closes the socket, removes it */
	return 0;
}
