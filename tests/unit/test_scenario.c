/*
 * test_scenario.c - scenario files: the built-in scenario against the table,
 * base inheritance and its errors, file:line messages, failed loads and sets
 * that change nothing, save -> load bit for bit, and the catalogue CSV.
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "airstart/params.h"
#include "airstart/scenario.h"
#include "sim/catalogue_csv.h"
#include "sim/embedded.h"
#include "sim/param_table.h"
#include "sim/scenario_impl.h"

#define GOOD_CSV \
	"# a small catalogue\n" \
	CAT_CSV_HEADER "\n" \
	"0,5,2000,0.5\n" \
	"100,5,1500,0.8\n" \
	"200,5,500,1.0\n" \
	"\n" \
	"0,30,9000,2.0\n" \
	"100,30,7000,3.0\n" \
	"200,30,3000,3.5\n"

typedef struct fixture {
	char dir[64];
	char path[256]; /* scratch for path() */
} fixture;

static int setup(void **state)
{
	fixture *f = calloc(1, sizeof *f);

	if (!f)
		return -1;
	snprintf(f->dir, sizeof f->dir, "/tmp/airstart-test-XXXXXX");
	if (!mkdtemp(f->dir)) {
		free(f);
		return -1;
	}
	*state = f;
	return 0;
}

/* Files of dir, and of its folders one level down. */
static void remove_tree(const char *dir, int depth)
{
	DIR *d = opendir(dir);
	struct dirent *e;

	while (d && (e = readdir(d)) != NULL) {
		char p[512];
		if (e->d_name[0] == '.')
			continue;
		snprintf(p, sizeof p, "%s/%s", dir, e->d_name);
		if (unlink(p) != 0 && depth > 0)
			remove_tree(p, depth - 1);
	}
	if (d)
		closedir(d);
	rmdir(dir);
}

static int teardown(void **state)
{
	fixture *f = *state;

	remove_tree(f->dir, 1);
	free(f);
	return 0;
}

static const char *path(fixture *f, const char *name)
{
	snprintf(f->path, sizeof f->path, "%s/%s", f->dir, name);
	return f->path;
}

static void put(fixture *f, const char *name, const char *text)
{
	FILE *fp = fopen(path(f, name), "w");

	assert_non_null(fp);
	fputs(text, fp);
	assert_int_equal(fclose(fp), 0);
}

/* Same bits in every parameter. */
static void assert_same_params(const as_params *a, const as_params *b)
{
	for (int i = 0; i < as_param_count(); i++) {
		const as_param_info *pi = as_param_at(i);
		double x = param_get(a, pi), y = param_get(b, pi);
		if (memcmp(&x, &y, sizeof x) != 0)
			fail_msg("%s: %.17g != %.17g", pi->name, x, y);
	}
	assert_string_equal(a->catalogue, b->catalogue);
}

static as_scenario *load_ok(const char *p)
{
	char err[1024] = "";
	as_scenario *sc = as_scenario_load(p, err, sizeof err);

	if (!sc)
		fail_msg("%s: %s", p, err);
	return sc;
}

static void load_fails(const char *p, const char *expect)
{
	char err[1024] = "";
	as_scenario *sc = as_scenario_load(p, err, sizeof err);

	if (sc) {
		as_scenario_free(sc);
		fail_msg("%s loaded; expected '%s'", p, expect);
	}
	if (!strstr(err, expect))
		fail_msg("message '%s' lacks '%s'", err, expect);
}

static void test_builtin_is_table(void **state)
{
	char err[512];
	as_params def;
	as_scenario *sc = as_scenario_new_default(err, sizeof err);

	(void)state;
	if (!sc)
		fail_msg("%s", err);
	params_defaults(&def);
	assert_same_params(&sc->p, &def);
	assert_string_equal(as_scenario_name(sc), "c26-33l9");
	assert_string_equal(sc->catalogue_path, "built-in:starter-catalogue.csv");
	assert_true(sc->cat.n_speed >= 2 && sc->cat.n_pressure >= 2);
	for (int i = 0; i < as_param_count(); i++)
		assert_int_equal(as_scenario_changed(sc, as_param_at(i)->name), 0);
	as_scenario_free(sc);
}

static int mark_key(void *user, const char *section, const char *name,
                    const char *value)
{
	char dotted[128];
	unsigned char *seen = user;
	const as_param_info *pi;

	(void)value;
	snprintf(dotted, sizeof dotted, "%s.%s", section, name);
	pi = as_param_find(dotted);
	if (pi)
		seen[pi - as_param_at(0)] = 1;
	return 1;
}

/* The nominal file lists every parameter, so it documents them all. */
static void test_builtin_lists_every_key(void **state)
{
	unsigned char seen[256] = { 0 };
	const char *text = NULL;

	(void)state;
	assert_true(as_param_count() <= 256);
	for (const as_embedded_file *e = as_embedded_files; e->name; e++)
		if (strcmp(e->name, "c26-33l9.ini") == 0)
			text = e->text;
	assert_non_null(text);
	assert_int_equal(ini_parse_string(text, mark_key, seen), 0);
	for (int i = 0; i < as_param_count(); i++)
		if (!seen[i])
			fail_msg("c26-33l9.ini lacks %s", as_param_at(i)->name);
}

static void test_base_inheritance(void **state)
{
	fixture *f = *state;
	char p[256];

	put(f, "cat.csv", GOOD_CSV);
	put(f, "base.ini", "[tank]\nvolume = 1.5   # m3\npressure = 30\n"
	    "[starter]\ncatalogue = cat.csv\n");
	put(f, "child.ini", "; derived\nbase = base.ini\n[tank]\n"
	    "pressure = 20 bar ; override\n[friction]\nscale = 0.8\n");
	snprintf(p, sizeof p, "%s", path(f, "child.ini"));
	as_scenario *sc = load_ok(p);
	assert_true(sc->p.tank_volume == 1.5);
	assert_true(sc->p.tank_pressure == 20e5);
	assert_true(sc->p.f_scale == 0.8);
	assert_true(sc->p.inertia == 390);
	assert_string_equal(as_scenario_name(sc), "child");
	assert_non_null(strstr(sc->catalogue_path, "/cat.csv"));
	assert_true(sc->cat.n_speed == 3 && sc->cat.n_pressure == 2);
	assert_int_equal(as_scenario_changed(sc, "tank.volume"), 1);
	assert_int_equal(as_scenario_changed(sc, "engine.inertia"), 0);
	as_scenario_free(sc);

	/* A compiled-in base is found by its name in any folder, and a base
	 * may sit in [scenario] with a name. */
	put(f, "named.ini", "[scenario]\nname = trial 1\nbase = c26-33l9.ini\n"
	    "[engine]\ncylinders = 6\n");
	sc = load_ok(path(f, "named.ini"));
	assert_string_equal(as_scenario_name(sc), "trial 1");
	assert_int_equal(sc->p.cylinders, 6);
	assert_string_equal(sc->catalogue_path, "built-in:starter-catalogue.csv");
	as_scenario_free(sc);

	/* A catalogue is found beside the file that named it, not beside the
	 * file that inherits it. */
	assert_int_equal(mkdir(path(f, "sub"), 0700), 0);
	put(f, "sub/cat.csv", GOOD_CSV);
	put(f, "sub/base.ini", "[starter]\ncatalogue = cat.csv\n");
	put(f, "top.ini", "base = sub/base.ini\n[tank]\nvolume = 2\n");
	sc = load_ok(path(f, "top.ini"));
	size_t n = strlen(sc->catalogue_path);
	assert_true(n > 12 && strcmp(sc->catalogue_path + n - 12, "/sub/cat.csv")
	            == 0);
	assert_true(sc->p.tank_volume == 2);
	as_scenario_free(sc);
}

static void test_base_errors(void **state)
{
	fixture *f = *state;
	char a[256], b[256], expect[1100];

	snprintf(a, sizeof a, "%s", path(f, "a.ini"));
	snprintf(b, sizeof b, "%s", path(f, "b.ini"));
	put(f, "a.ini", "base = b.ini\n");
	put(f, "b.ini", "base = a.ini\n[tank]\nvolume = 1\n");
	snprintf(expect, sizeof expect, "%s:1: base cycle: %s -> %s -> %s", a, a,
	         b, a);
	load_fails(a, expect);

	for (int i = 0; i < 18; i++) {
		char name[32], text[64];
		snprintf(name, sizeof name, "d%d.ini", i);
		snprintf(text, sizeof text, "# level %d\nbase = d%d.ini\n", i, i + 1);
		put(f, name, text);
	}
	put(f, "d18.ini", "[tank]\nvolume = 1\n");
	load_fails(path(f, "d0.ini"), ":2: base chain deeper than 16 files");
	/* 16 files are fine */
	put(f, "d15.ini", "[tank]\nvolume = 2\n");
	as_scenario *sc = load_ok(path(f, "d0.ini"));
	assert_true(sc->p.tank_volume == 2);
	as_scenario_free(sc);

	put(f, "nobase.ini", "\nbase = missing.ini\n");
	load_fails(path(f, "nobase.ini"), "nobase.ini:2: base 'missing.ini': "
	           "cannot read");
	put(f, "twobase.ini", "base = a.ini\n[scenario]\nbase = b.ini\n");
	load_fails(path(f, "twobase.ini"), "twobase.ini:3: base given twice");
	load_fails(path(f, "does-not-exist.ini"), "cannot read");
}

static void test_line_errors(void **state)
{
	fixture *f = *state;

	put(f, "k.ini", "# comment\n[tank]\nvolum = 1\n");
	load_fails(path(f, "k.ini"), "k.ini:3: unknown key 'tank.volum'; did you "
	           "mean 'tank.volume'?");
	put(f, "s.ini", "[tnak]\n\nvolume = 1\n");
	load_fails(path(f, "s.ini"), "s.ini:3: unknown section [tnak] (key "
	           "'tnak.volume'); did you mean 'tank.volume'?");
	put(f, "r.ini", "[engine]\ninertia = 400\n[tank]\nvolume = 300 m3\n");
	load_fails(path(f, "r.ini"), "r.ini:4: tank.volume = 300 m3 is out of "
	           "range; allowed 0.001 .. 100 m3");
	put(f, "q.ini", "[tank]\nvolume = 30 bar\n");
	load_fails(path(f, "q.ini"), "q.ini:2: 30 bar is a pressure; tank.volume "
	           "is a volume: use m3");
	put(f, "n.ini", "[tank]\nvolume = 1,5\n");
	load_fails(path(f, "n.ini"), "n.ini:2: tank.volume: unknown unit ',5'");
	put(f, "e.ini", "[tank]\nvolume =\n");
	load_fails(path(f, "e.ini"), "e.ini:2: tank.volume: empty value");
	put(f, "d.ini", "[tank]\nvolume = 1\npressure = 2\n  volume = 2\n");
	load_fails(path(f, "d.ini"), "d.ini:4: tank.volume given twice");
	put(f, "x.ini", "[tank]\nvolume = 1\nthis is not ini\n");
	load_fails(path(f, "x.ini"), "x.ini:3: not an INI line");
	put(f, "t.ini", "volume = 1\n");
	load_fails(path(f, "t.ini"), "t.ini:1: key 'volume' outside any section");
	put(f, "m.ini", "[control]\nmode = fuzzy\n");
	load_fails(path(f, "m.ini"), "m.ini:2: control.mode: 'fuzzy' is not a "
	           "choice; use onoff, fixed, dual, pid, pid-aw, smc");
	put(f, "c.ini", "[starter]\ncatalogue = none.csv\n");
	load_fails(path(f, "c.ini"), "c.ini:2: starter.catalogue: cannot read");
	put(f, "bad.csv", CAT_CSV_HEADER "\n0,5,1,1\n");
	put(f, "b.ini", "[starter]\ncatalogue = bad.csv\n");
	load_fails(path(f, "b.ini"), "bad.csv:2: ");
}

static void test_set_changes_nothing_on_error(void **state)
{
	char err[512], buf[64];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);
	as_params before;

	(void)state;
	assert_non_null(sc);
	before = sc->p;
	assert_int_equal(as_scenario_set(sc, "tank.volume", "300 m3", err,
	                                 sizeof err), -1);
	assert_string_equal(err, "tank.volume = 300 m3 is out of range; allowed "
	                    "0.001 .. 100 m3");
	assert_int_equal(as_scenario_set(sc, "tank.volum", "1", err, sizeof err),
	                 -1);
	assert_string_equal(err, "unknown parameter 'tank.volum'; did you mean "
	                    "'tank.volume'?");
	assert_int_equal(as_scenario_set(sc, "starter.catalogue", "/nonexistent/x.csv",
	                                 err, sizeof err), -1);
	assert_same_params(&sc->p, &before);
	assert_int_equal(as_scenario_format(sc, "tank.volume", buf, sizeof buf), 0);
	assert_string_equal(buf, "0.5 m3");
	assert_int_equal(as_scenario_format(sc, "tank.nothing", buf, sizeof buf),
	                 -1);
	assert_int_equal(as_scenario_set(sc, "tank.pressure", "435 psi", err,
	                                 sizeof err), 0);
	assert_int_equal(as_scenario_format(sc, "tank.pressure", buf, sizeof buf), 0);
	assert_string_equal(buf, "29.992194225282372 bar");
	/* for people, 435 psi x 0.0689476 bar/psi = 29.99221 bar to six
	 * significant digits, not every digit of the double */
	assert_int_equal(as_scenario_show(sc, "tank.pressure", buf, sizeof buf), 0);
	assert_string_equal(buf, "29.9922 bar");
	assert_int_equal(as_scenario_set(sc, "fuel.on_speed", "8.38 rad/s", err,
	                                 sizeof err), 0);
	/* 8.38 x 30 / pi = 80.02311 rpm */
	assert_int_equal(as_scenario_show(sc, "fuel.on_speed", buf, sizeof buf), 0);
	assert_string_equal(buf, "80.0231 rpm");
	assert_int_equal(as_scenario_set(sc, "fuel.on_speed", "80 rpm", err,
	                                 sizeof err), 0);
	assert_int_equal(as_scenario_show(sc, "fuel.on_speed", buf, sizeof buf), 0);
	assert_string_equal(buf, "80 rpm");
	assert_int_equal(as_scenario_show(sc, "control.seed", buf, sizeof buf), 0);
	assert_string_equal(buf, "1");
	assert_int_equal(as_scenario_show(sc, "tank.nothing", buf, sizeof buf),
	                 -1);

	as_scenario *d = as_scenario_dup(sc);
	assert_same_params(&d->p, &sc->p);
	as_scenario_free(d);
	as_scenario_free(NULL);
	as_scenario_free(sc);
}

static void test_save_round_trip(void **state)
{
	static const char *const sets[][2] = {
		{ "tank.pressure", "2490001.123 Pa" },
		{ "tank.temperature", "20.1 degC" },
		{ "fuel.on_speed", "80.3 rpm" },
		{ "engine.ivc", "8.7 rad" },
		{ "fuel.lel", "0.0123 -" },
		{ "governor.kp", "0.013 1/rpm" },
		{ "control.mode", "pid" },
		{ "fuel.logic", "crank" },
		{ "engine.cylinders", "6" },
		{ "pipe.diameter", "1.4 in" }, /* not a unit: stays 36 mm */
		{ "air.p_atm", "14.7 psia" },
		{ "starter.gear_ratio", "23.6" },
		{ "solver.rtol", "3e-7" },
	};
	fixture *f = *state;
	char err[512], out[256];
	as_scenario *sc = as_scenario_new_default(err, sizeof err);

	assert_non_null(sc);
	for (size_t i = 0; i < sizeof sets / sizeof sets[0]; i++) {
		int rc = as_scenario_set(sc, sets[i][0], sets[i][1], err, sizeof err);
		assert_int_equal(rc, strcmp(sets[i][0], "pipe.diameter") ? 0 : -1);
	}
	snprintf(out, sizeof out, "%s", path(f, "saved.ini"));
	assert_int_equal(as_scenario_save(sc, out, err, sizeof err), 0);
	as_scenario *back = load_ok(out);
	assert_same_params(&back->p, &sc->p);
	assert_string_equal(back->catalogue_path, sc->catalogue_path);
	as_scenario_free(back);

	/* a catalogue from disk is saved by its absolute path */
	put(f, "own.csv", GOOD_CSV);
	assert_int_equal(as_scenario_set(sc, "starter.catalogue", path(f, "own.csv"),
	                                 err, sizeof err), 0);
	assert_int_equal(sc->cat.n_speed, 3);
	assert_int_equal(as_scenario_save(sc, out, err, sizeof err), 0);
	back = load_ok(out);
	assert_string_equal(back->catalogue_path, sc->catalogue_path);
	assert_true(back->cat.torque[5] == 3000);
	as_scenario_free(back);

	/* no temporary left behind; a save that cannot happen says why */
	DIR *d = opendir(f->dir);
	struct dirent *e;
	while ((e = readdir(d)) != NULL)
		assert_null(strstr(e->d_name, ".tmp."));
	closedir(d);
	assert_int_equal(as_scenario_save(sc, "/nonexistent-dir/x.ini", err,
	                                  sizeof err), -1);
	assert_non_null(strstr(err, "/nonexistent-dir/x.ini"));
	as_scenario_free(sc);
}

/* A value set accepts, a start accepts: valve.delay against the control
 * sample time is checked at set, at load (FILE:LINE of the later of the
 * two lines) and at as_sim_new.  The bound is ACT_MAX_PENDING - 1 = 255
 * samples: 0.254 s fits 1 ms samples, 0.256 s does not. */
static void test_cross_checks(void **state)
{
	fixture *f = *state;
	char err[1024] = "";
	as_scenario *sc = as_scenario_new_default(err, sizeof err);

	assert_non_null(sc);
	assert_int_equal(as_scenario_set(sc, "control.sample_time", "1 ms", err,
	                                 sizeof err), 0);
	assert_int_equal(as_scenario_set(sc, "valve.delay", "0.254 s", err,
	                                 sizeof err), 0);
	assert_int_equal(as_scenario_set(sc, "valve.delay", "0.256 s", err,
	                                 sizeof err), -1);
	assert_non_null(strstr(err, "valve.delay 0.256 s is 256 samples of "
	                       "control.sample_time 1 ms"));
	assert_non_null(strstr(err, "allowed valve.delay below 0.255 s"));
	assert_non_null(strstr(err, "control.sample_time above 1.004 ms"));
	assert_true(sc->p.valve_delay == 0.254);   /* unchanged */
	/* the other parameter of the pair is refused the same way */
	assert_int_equal(as_scenario_set(sc, "control.sample_time", "0.99 ms",
	                                 err, sizeof err), -1);
	assert_int_equal(as_scenario_set(sc, "control.sample_time", "2 ms",
	                                 err, sizeof err), 0);
	as_scenario_free(sc);

	put(f, "pair.ini", "[valve]\ndelay = 1 s\n\n[control]\n"
	    "sample_time = 2 ms\n");
	load_fails(path(f, "pair.ini"), "pair.ini:5: valve.delay 1 s is 500 "
	           "samples of control.sample_time 2 ms");
	put(f, "base.ini", "[control]\nsample_time = 1 ms\n");
	put(f, "top.ini", "base = base.ini\n[valve]\ndelay = 0.5 s\n");
	load_fails(path(f, "top.ini"), "top.ini:3: valve.delay 0.5 s");
	put(f, "fine.ini", "[valve]\ndelay = 0.5 s\n[control]\n"
	    "sample_time = 2 ms\n");
	sc = load_ok(path(f, "fine.ini"));
	as_scenario_free(sc);
}

/* save never replaces what is not a regular file: a link is followed (the
 * target is replaced, the link stays), a FIFO with no reader is an error at
 * once (not a hang) and stays a FIFO, a directory is refused.  load says
 * what a path is when it is not a file. */
static void test_save_load_nodes(void **state)
{
	fixture *f = *state;
	char err[1024] = "", target[256], link[256];
	struct stat st;
	as_scenario *sc = as_scenario_new_default(err, sizeof err);

	assert_non_null(sc);
	snprintf(target, sizeof target, "%s", path(f, "target.ini"));
	snprintf(link, sizeof link, "%s", path(f, "link.ini"));
	assert_int_equal(symlink("target.ini", link), 0);
	assert_int_equal(as_scenario_set(sc, "tank.volume", "2 m3", err,
	                                 sizeof err), 0);
	assert_int_equal(as_scenario_save(sc, link, err, sizeof err), 0);
	assert_int_equal(lstat(link, &st), 0);
	assert_true(S_ISLNK(st.st_mode));
	as_scenario *back = load_ok(target);
	assert_true(back->p.tank_volume == 2);
	as_scenario_free(back);

	assert_int_equal(mkfifo(path(f, "fifo"), 0600), 0);
	assert_int_equal(as_scenario_save(sc, path(f, "fifo"), err, sizeof err),
	                 -1);
	assert_non_null(strstr(err, "a FIFO that no process reads"));
	assert_int_equal(lstat(path(f, "fifo"), &st), 0);
	assert_true(S_ISFIFO(st.st_mode));
	load_fails(path(f, "fifo"), "it is a FIFO");

	assert_int_equal(mkdir(path(f, "dir.ini"), 0700), 0);
	assert_int_equal(as_scenario_save(sc, path(f, "dir.ini"), err,
	                                  sizeof err), -1);
	assert_non_null(strstr(err, "is a directory"));
	load_fails(path(f, "dir.ini"), "it is a directory");
	as_scenario_free(sc);
}

static void csv_fails(const char *text, const char *expect)
{
	char err[512] = "";
	as_catalogue *c = calloc(1, sizeof *c);

	assert_non_null(c);
	c->n_speed = 77;
	assert_int_equal(cat_csv_parse(text, "t.csv", c, err, sizeof err), -1);
	assert_int_equal(c->n_speed, 77); /* untouched */
	free(c);
	if (!strstr(err, expect))
		fail_msg("message '%s' lacks '%s'", err, expect);
}

static void test_catalogue_csv(void **state)
{
	char err[512];
	as_catalogue *c = calloc(1, sizeof *c);

	(void)state;
	assert_non_null(c);
	assert_int_equal(cat_csv_parse(GOOD_CSV, "t.csv", c, err, sizeof err), 0);
	assert_int_equal(c->n_speed, 3);
	assert_int_equal(c->n_pressure, 2);
	assert_true(fabs(c->speed[1] - 100 * 2 * 3.14159265358979 / 60) < 1e-12);
	assert_true(c->pressure[0] == 5e5 && c->pressure[1] == 30e5);
	assert_true(c->torque[0 * 3 + 2] == 500 && c->torque[1 * 3 + 0] == 9000);
	assert_true(c->flow[1 * 3 + 2] == 3.5);
	free(c);

	csv_fails("", "t.csv:1: empty catalogue");
	csv_fails("# only a comment\n", "t.csv:1: empty catalogue");
	csv_fails("speed,pressure\n", "t.csv:1: header 'speed,pressure' is wrong; "
	          "expected '" CAT_CSV_HEADER "'");
	csv_fails(CAT_CSV_HEADER "\n", "no data rows");
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n100,5,1\n",
	          "t.csv:3: ragged row: 3 fields, expected 4");
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n100,5,1,1,1\n",
	          "t.csv:3: ragged row: 5 fields, expected 4");
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n100,5,x,1\n",
	          "t.csv:3: field 3 (torque_Nm) 'x' is not a number");
	csv_fails(CAT_CSV_HEADER "\n# c\n0,5,1,1\n100,5,1,1\n50,5,1,1\n",
	          "t.csv:5: speed 50 rpm after 100 rpm; speeds must ascend");
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n100,5,1,1\n0,30,1,1\n100,30,1,1\n"
	          "0,20,1,1\n100,20,1,1\n",
	          "t.csv:6: pressure 20 bar after 30 bar; pressure groups must "
	          "ascend");
	/* a missing node inside a group, and at the end of one */
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n100,5,1,1\n200,5,1,1\n0,30,1,1\n"
	          "200,30,1,1\n",
	          "t.csv:6: speed 200 rpm where the first group has 100 rpm");
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n100,5,1,1\n200,5,1,1\n0,10,1,1\n"
	          "100,10,1,1\n0,30,1,1\n100,30,1,1\n200,30,1,1\n",
	          "t.csv:7: the group at 10 bar ends early: missing speed 200 rpm");
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n100,5,1,1\n0,30,1,1\n",
	          "t.csv:4: the group at 30 bar ends early: missing speed 100 rpm");
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n100,5,1,1\n0,30,1,1\n100,30,1,1\n"
	          "200,30,1,1\n", "t.csv:6: the group at 30 bar has more than");
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n0,30,1,1\n", "t.csv:3: the group at "
	          "5 bar has 1 speed; need at least 2");
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n100,5,1,1\n", "t.csv:3: only one "
	          "pressure");
	csv_fails(CAT_CSV_HEADER "\n0,5,-1,1\n", "t.csv:2: torque -1 Nm is "
	          "negative");
	csv_fails(CAT_CSV_HEADER "\n0,5,1,-0.5\n", "t.csv:2: air flow -0.5 kg/s");
	csv_fails(CAT_CSV_HEADER "\n0,0,1,1\n", "t.csv:2: pressure 0 bar is not "
	          "above 0");
	/* finite but past any starter: a node of 1e42 N m ran a start's
	 * crank angle past the crank table's index (a snapshot fuzz finding;
	 * a CSV reached it the same way) */
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n100,5,1e42,1\n0,30,1,1\n"
	          "100,30,1,1\n", "at most 1e+07 N m and 1000 kg/s (node 2)");
	csv_fails(CAT_CSV_HEADER "\n0,5,1,1\n100,5,1,1\n0,30,1,1\n"
	          "100,30,1,5000\n", "(node 4)");
}

/* as_scenario_same_at: every parameter the same in two copies; one set
 * differs at its own index only, and a value set back is the same again
 * (the list of changed settings after a start reads this). */
static void
test_same_at_finds_the_one_changed(void **state)
{
	char err[256];
	as_scenario *a = as_scenario_new_default(err, sizeof err);
	as_scenario *b = as_scenario_dup(a);
	int n = as_param_count(), differ = 0, at = -1;

	(void)state;
	assert_non_null(b);
	for (int i = 0; i < n; i++)
		assert_true(as_scenario_same_at(a, b, i));
	assert_false(as_scenario_same_at(a, b, -1));
	assert_false(as_scenario_same_at(a, b, n));
	assert_int_equal(as_scenario_set(b, "engine.inertia", "391 kgm2", err,
	                                 sizeof err), 0);
	for (int i = 0; i < n; i++)
		if (!as_scenario_same_at(a, b, i)) {
			differ++;
			at = i;
		}
	assert_int_equal(differ, 1);
	assert_string_equal(as_param_at(at)->name, "engine.inertia");
	assert_int_equal(as_scenario_set(b, "engine.inertia", "390 kgm2", err,
	                                 sizeof err), 0);
	assert_true(as_scenario_same_at(a, b, at));
	as_scenario_free(a);
	as_scenario_free(b);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_builtin_is_table),
		cmocka_unit_test(test_same_at_finds_the_one_changed),
		cmocka_unit_test(test_builtin_lists_every_key),
		cmocka_unit_test_setup_teardown(test_base_inheritance, setup, teardown),
		cmocka_unit_test_setup_teardown(test_base_errors, setup, teardown),
		cmocka_unit_test_setup_teardown(test_line_errors, setup, teardown),
		cmocka_unit_test(test_set_changes_nothing_on_error),
		cmocka_unit_test_setup_teardown(test_save_round_trip, setup, teardown),
		cmocka_unit_test_setup_teardown(test_cross_checks, setup, teardown),
		cmocka_unit_test_setup_teardown(test_save_load_nodes, setup,
		                                teardown),
		cmocka_unit_test(test_catalogue_csv),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
