/*
 * test_files.c - the writer every file goes through (airstart/files.h):
 * the target keeps its old content until commit, a discard leaves it and
 * no temporary, a replaced file keeps its mode, and the temporaries of a
 * dead process are cleared by the next writer while a live one's stay.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "airstart/files.h"

typedef struct fixture {
	char dir[64];
	char path[128];
} fixture;

static int
setup(void **state)
{
	fixture *f = calloc(1, sizeof *f);

	if (f == NULL)
		return -1;
	snprintf(f->dir, sizeof f->dir, "/tmp/airstart-files-XXXXXX");
	if (mkdtemp(f->dir) == NULL)
		return -1;
	snprintf(f->path, sizeof f->path, "%s/t.csv", f->dir);
	*state = f;
	return 0;
}

static int
teardown(void **state)
{
	fixture *f = *state;
	char cmd[128];

	snprintf(cmd, sizeof cmd, "rm -rf '%s'", f->dir);
	if (system(cmd) != 0)
		return -1;
	free(f);
	return 0;
}

static void
put(const char *path, const char *text)
{
	FILE *fp = fopen(path, "w");

	assert_non_null(fp);
	fputs(text, fp);
	assert_int_equal(fclose(fp), 0);
}

/* The whole file, in buf. */
static const char *
get(const char *path, char *buf, size_t len)
{
	FILE *fp = fopen(path, "r");
	size_t n;

	assert_non_null(fp);
	n = fread(buf, 1, len - 1, fp);
	buf[n] = '\0';
	fclose(fp);
	return buf;
}

/* The names in dir holding ".tmp." */
static int
temporaries(const char *dir)
{
	DIR *d = opendir(dir);
	struct dirent *e;
	int n = 0;

	assert_non_null(d);
	while ((e = readdir(d)) != NULL)
		n += strstr(e->d_name, ".tmp.") != NULL;
	closedir(d);
	return n;
}

static void
test_commit_and_discard(void **state)
{
	fixture *f = *state;
	char buf[256], err[256];
	as_file_out *w;

	put(f->path, "old\n");
	chmod(f->path, 0600);
	w = as_file_begin(f->path, err, sizeof err);
	assert_non_null(w);
	assert_false(as_file_through(w));
	fputs("new rows\n", as_file_stream(w));
	fflush(as_file_stream(w));
	/* in the middle of the write a reader sees the old file */
	assert_string_equal(get(f->path, buf, sizeof buf), "old\n");
	assert_int_equal(temporaries(f->dir), 1);
	assert_int_equal(as_file_commit(w, err, sizeof err), 0);
	assert_string_equal(get(f->path, buf, sizeof buf), "new rows\n");
	assert_int_equal(temporaries(f->dir), 0);
	struct stat st;
	assert_int_equal(stat(f->path, &st), 0);
	assert_int_equal(st.st_mode & 0777, 0600);

	/* given up: the old content, and nothing beside it */
	w = as_file_begin(f->path, err, sizeof err);
	assert_non_null(w);
	fputs("half", as_file_stream(w));
	as_file_discard(w);
	assert_string_equal(get(f->path, buf, sizeof buf), "new rows\n");
	assert_int_equal(temporaries(f->dir), 0);
}

static void
test_device_written_through(void **state)
{
	char err[256];
	as_file_out *w;

	(void)state;
	w = as_file_begin("/dev/null", err, sizeof err);
	assert_non_null(w);
	assert_true(as_file_through(w));
	fputs("gone", as_file_stream(w));
	assert_int_equal(as_file_commit(w, err, sizeof err), 0);
	struct stat st;
	assert_int_equal(stat("/dev/null", &st), 0);
	assert_true(S_ISCHR(st.st_mode));
	if (stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode)) {
		w = as_file_begin("/dev/full", err, sizeof err);
		assert_non_null(w);
		fputs("no room", as_file_stream(w));
		assert_int_equal(as_file_commit(w, err, sizeof err), -1);
		assert_string_equal(err, "/dev/full: cannot write: No space left "
		                    "on device");
	}
}

static void
test_stale_temporaries(void **state)
{
	fixture *f = *state;
	char dead[200], live[200], other[200], err[256];
	as_file_out *w;

	/* a process number above any pid_max: no such process */
	snprintf(dead, sizeof dead, "%s.tmp.2147483600.AbCdEf", f->path);
	/* the parent (the test runner) lives */
	snprintf(live, sizeof live, "%s.tmp.%ld.AbCdEf", f->path,
	         (long)getppid());
	/* not one of t.csv's temporaries */
	snprintf(other, sizeof other, "%s/u.csv.tmp.2147483600.AbCdEf", f->dir);
	put(dead, "x");
	put(live, "x");
	put(other, "x");
	w = as_file_begin(f->path, err, sizeof err);
	assert_non_null(w);
	assert_int_equal(as_file_commit(w, err, sizeof err), 0);
	assert_int_equal(access(dead, F_OK), -1);
	assert_int_equal(access(live, F_OK), 0);
	assert_int_equal(access(other, F_OK), 0);
}

/* The one reader: a regular file opens and reads to its end; a FIFO
 * with no writer and a device are refused at once with their kind (the
 * FIFO's open does not block); a file over the limit by its size. */
static void
test_read_refuses_what_never_ends(void **state)
{
	fixture *f = *state;
	char err[600], fifo[160], line[64];
	FILE *fp;

	put(f->path, "one line\n");
	fp = as_file_read(f->path, 1024, err, sizeof err);
	assert_non_null(fp);
	assert_non_null(fgets(line, sizeof line, fp));
	assert_string_equal(line, "one line\n");
	assert_null(fgets(line, sizeof line, fp));
	fclose(fp);

	assert_null(as_file_read(f->path, 4, err, sizeof err));
	assert_non_null(strstr(err, "larger than"));

	snprintf(fifo, sizeof fifo, "%s/ff", f->dir);
	assert_int_equal(mkfifo(fifo, 0600), 0);
	assert_null(as_file_read(fifo, 0, err, sizeof err));
	assert_non_null(strstr(err, "a FIFO, not a regular file"));

	assert_null(as_file_read("/dev/zero", 0, err, sizeof err));
	assert_non_null(strstr(err, "/dev/zero: a device, not a regular file"));
	assert_null(as_file_read(f->dir, 0, err, sizeof err));
	assert_non_null(strstr(err, "a directory"));
}

/* The process's own standard output redirected to a file, named by its
 * descriptor's link: written through at the descriptor's offset, so what
 * was written before stays and nothing is renamed over the file. */
static void
test_own_output_written_through(void **state)
{
	fixture *f = *state;
	char err[600], text[128] = "";
	int keep = dup(STDOUT_FILENO), fd;
	as_file_out *w;
	FILE *fp;

	fflush(stdout);
	fd = open(f->path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
	assert_true(fd >= 0);
	assert_true(write(fd, "BEFORE\n", 7) == 7);
	dup2(fd, STDOUT_FILENO);
	close(fd);
	w = as_file_begin("/proc/self/fd/1", err, sizeof err);
	assert_non_null(w);
	assert_int_equal(as_file_through(w), 1);
	fputs("CONTENT\n", as_file_stream(w));
	assert_int_equal(as_file_commit(w, err, sizeof err), 0);
	assert_true(write(STDOUT_FILENO, "AFTER\n", 6) == 6);
	dup2(keep, STDOUT_FILENO);
	close(keep);
	fp = fopen(f->path, "r");
	assert_non_null(fp);
	assert_true(fread(text, 1, sizeof text - 1, fp) > 0);
	fclose(fp);
	assert_string_equal(text, "BEFORE\nCONTENT\nAFTER\n");
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_commit_and_discard, setup,
		                                teardown),
		cmocka_unit_test(test_device_written_through),
		cmocka_unit_test_setup_teardown(test_stale_temporaries, setup,
		                                teardown),
		cmocka_unit_test_setup_teardown(test_read_refuses_what_never_ends,
		                                setup, teardown),
		cmocka_unit_test_setup_teardown(test_own_output_written_through,
		                                setup, teardown),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
