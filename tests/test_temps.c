/* test_temps.c: temporaries beside outputs (util.h): named after their process, and
 * removed by a later write only when that process is gone and they hold only files. */
#include "test_util.h"

#include <sys/stat.h>

#include "util.h"

static void touch(const char *dir, const char *name)
{
    char p[4096];
    snprintf(p, sizeof p, "%s/%s", dir, name);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs("x", f);
    fclose(f);
}

static int exists(const char *dir, const char *name)
{
    char p[4096];
    struct stat sb;
    snprintf(p, sizeof p, "%s/%s", dir, name);
    return lstat(p, &sb) == 0;
}

static void test_stale_temps(void **state)
{
    (void)state;
    char dir[] = "/tmp/tg_temps_XXXXXX";
    assert_non_null(mkdtemp(dir));
    char live[64], p[4300];
    /* the parent process is alive: its temporary is in use */
    snprintf(live, sizeof live, "out.json.tmp.%ld.abcdef", (long)getppid());
    touch(dir, live);
    touch(dir, "out.json.tmp.999999999.abcdef");   /* no such process: stale */
    touch(dir, "out.json.tmp.notes");              /* not a temporary of ours */
    touch(dir, "other.json.tmp.999999999.abcdef"); /* another output's */
    snprintf(p, sizeof p, "%s/out.json.old.999999999.qwerty", dir);
    assert_int_equal(mkdir(p, 0777), 0);
    touch(p, "fabrication.json"); /* a stale folder of files: removed */
    snprintf(p, sizeof p, "%s/out.json.old.999999998.qwerty", dir);
    assert_int_equal(mkdir(p, 0777), 0);
    snprintf(p, sizeof p, "%s/out.json.old.999999998.qwerty/sub", dir);
    assert_int_equal(mkdir(p, 0777), 0); /* holds a folder: not ours, kept */
    char out[4096];
    snprintf(out, sizeof out, "%s/out.json", dir);
    assert_int_equal(tg_remove_stale_temps(out), 2);
    assert_true(exists(dir, live));
    assert_false(exists(dir, "out.json.tmp.999999999.abcdef"));
    assert_true(exists(dir, "out.json.tmp.notes"));
    assert_true(exists(dir, "other.json.tmp.999999999.abcdef"));
    assert_false(exists(dir, "out.json.old.999999999.qwerty"));
    assert_true(exists(dir, "out.json.old.999999998.qwerty/sub"));
    /* a successful atomic write leaves exactly its file */
    tg_error err = {0};
    assert_int_equal(tg_write_file_atomic(out, "{}", 2, &err), TG_OK);
    assert_true(exists(dir, "out.json"));
    /* the template names the process */
    char t[4200];
    tg_temp_template(t, out, "tmp");
    snprintf(p, sizeof p, "%s.tmp.%ld.XXXXXX", out, (long)getpid());
    assert_string_equal(t, p);
    char cmd[4200];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_stale_temps),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
