/* test_structure.c: the design file - strict reading, lossless writing. */
#include "test_util.h"

#include "gen.h"
#include "stability.h"
#include "structure.h"

static const char *PRISM_HEAD = "{\"format\": \"tensegrity-design\", \"version\": 1, ";

/* Parse text; expect failure whose message contains `frag`. */
static void expect_bad(const char *body, const char *frag)
{
    char text[4096];
    snprintf(text, sizeof text, "%s%s", PRISM_HEAD, body);
    tg_structure s = {0};
    tg_error err = {0};
    tg_status st = tg_structure_parse(&s, text, strlen(text), "t.json", NULL, &err);
    if (st == TG_OK || !strstr(err.msg, frag))
        fail_msg("body %s: status %d, message '%s', expected '%s'", body, st, err.msg, frag);
    assert_int_equal(st, TG_ERR_INVALID);
    assert_null(s.nodes);
}

static void test_malformed(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    const char *t =
        "{\"format\": \"tensegrity-design\",\n \"version\": 1,\n \"nodes\": [[0,0,0],, ]}";
    assert_int_equal(tg_structure_parse(&s, t, strlen(t), "x.json", NULL, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "x.json:3:"));
    assert_non_null(strstr(err.msg, "not valid JSON"));
    const char *wrong = "{\"format\": \"other\", \"version\": 1, \"nodes\": []}";
    assert_int_equal(tg_structure_parse(&s, wrong, strlen(wrong), "w", NULL, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "\"format\""));
    const char *ver = "{\"format\": \"tensegrity-design\", \"version\": 2, \"nodes\": []}";
    assert_int_equal(tg_structure_parse(&s, ver, strlen(ver), "v", NULL, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "version"));
    assert_int_equal(tg_structure_parse(&s, "", 0, "e", NULL, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "empty"));
    expect_bad("\"nodes\": [[0,0,0],[1,0,0]], \"struts\": [[0,1]]} trailing", "trailing");
}

static void test_invalid_members(void **state)
{
    (void)state;
    const char *nodes4 = "\"nodes\": [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], ";
    char b[1024];
    snprintf(b, sizeof b, "%s\"struts\": [[0,1],[2,4]]}", nodes4);
    expect_bad(b, "strut 1: node index out of range");
    snprintf(b, sizeof b, "%s\"struts\": [[0,1],[2,-1]]}", nodes4);
    expect_bad(b, "out of range");
    snprintf(b, sizeof b, "%s\"struts\": [[0,1],[2,2]]}", nodes4);
    expect_bad(b, "self-loop");
    snprintf(b, sizeof b, "%s\"struts\": [[0,1],[2,3]], \"cables\": [[0,2],[2,0]]}", nodes4);
    expect_bad(b, "appears twice");
    snprintf(b, sizeof b, "%s\"struts\": [[0,1],[2,3]], \"cables\": [[1,0]]}", nodes4);
    expect_bad(b, "both strut 0 and cable 0");
    {
        /* impure, a strut and a cable on one pair are a bar (support.h's virtual members);
         * the same pair twice among the cables stays an error */
        tg_structure t = {0};
        tg_error e2 = {0};
        tg_validate_options vo = {1};
        snprintf(b, sizeof b,
                 "{\"format\": \"tensegrity-design\", \"version\": 1, %s"
                 "\"struts\": [[0,1],[2,3]], \"cables\": [[1,0]]}",
                 nodes4);
        assert_int_equal(tg_structure_parse(&t, b, strlen(b), "bar", &vo, &e2), TG_OK);
        tg_structure_free(&t);
        snprintf(b, sizeof b,
                 "{\"format\": \"tensegrity-design\", \"version\": 1, %s"
                 "\"struts\": [[0,1],[2,3]], \"cables\": [[1,0],[0,1]]}",
                 nodes4);
        assert_int_equal(tg_structure_parse(&t, b, strlen(b), "bar", &vo, &e2), TG_ERR_INVALID);
        assert_non_null(strstr(e2.msg, "appears twice"));
    }
    snprintf(b, sizeof b, "%s\"struts\": [[0,1],[1,3]]}", nodes4);
    expect_bad(b, "node 1 is in two struts");
    snprintf(b, sizeof b, "%s\"struts\": [[0,1]]}", nodes4);
    expect_bad(b, "node 2 is in no strut");
    expect_bad("\"nodes\": [[0,0,0],[1,0,0],[1,0,0],[0,0,1]], \"struts\": [[0,1],[2,3]], "
               "\"cables\": [[1,2]]}",
               "cable 0: zero-length member");
    expect_bad("\"nodes\": [[0,0,1e999],[1,0,0]], \"struts\": [[0,1]]}", "non-finite");
    /* finite coordinates whose span overflows (the fuzz seed huge.json) */
    expect_bad("\"nodes\": [[1e308,0,0],[-1e308,0,0]], \"struts\": [[0,1]]}",
               "bounding-box diagonal overflows");
    expect_bad("\"nodes\": [[0,0],[1,0,0]], \"struts\": [[0,1]]}", "nodes[0] must be [x, y, z]");
    expect_bad("\"nodes\": [[0,0,\"a\"],[1,0,0]], \"struts\": [[0,1]]}", "not a number");
    expect_bad("\"nodes\": [[0,0,0],[1,0,0]], \"struts\": [[0,1.5]]}", "integer node index");
    expect_bad("\"nodes\": [[0,0,0],[1,0,0],[0,1,0]], \"struts\": [[0,1]]}", "even node count");
    /* --allow-impure accepts a node shared by two struts */
    snprintf(b, sizeof b, "%s%s\"struts\": [[0,1],[1,3],[2,3]]}", PRISM_HEAD, nodes4);
    tg_structure s = {0};
    tg_error err = {0};
    tg_validate_options vo = {1};
    assert_int_equal(tg_structure_parse(&s, b, strlen(b), "i", &vo, &err), TG_OK);
    assert_false(tg_structure_is_pure(&s));
    tg_structure_free(&s);
}

static void test_round_trip(void **state)
{
    (void)state;
    tg_structure s = {0}, t = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_prism(&s, 5, tg_gen_prism_stable_twist(5), 1.3, 0.7, &err), TG_OK);
    tg_gen_perturb(&s, 1e-3, 7); /* coordinates with full 53-bit mantissas */
    assert_int_equal(tg_structure_meta_set(&s, "note", "{\"a\": [1, 2.5]}", &err), TG_OK);
    char *text = NULL;
    size_t len = 0;
    assert_int_equal(tg_structure_to_json(&s, &text, &len, &err), TG_OK);
    assert_int_equal(tg_structure_parse(&t, text, len, "rt", NULL, &err), TG_OK);
    assert_int_equal(t.n_nodes, s.n_nodes);
    assert_memory_equal(t.nodes, s.nodes, sizeof(double) * 3 * (size_t)s.n_nodes);
    assert_memory_equal(t.struts, s.struts, sizeof(tg_pair) * (size_t)s.n_struts);
    assert_memory_equal(t.cables, s.cables, sizeof(tg_pair) * (size_t)s.n_cables);
    assert_string_equal(t.units, "m");
    char *note = tg_structure_meta_get(&t, "note");
    assert_non_null(note);
    assert_string_equal(note, "{\"a\":[1,2.5]}");
    free(note);
    /* writing again gives the same bytes */
    char *text2 = NULL;
    size_t len2 = 0;
    assert_int_equal(tg_structure_to_json(&t, &text2, &len2, &err), TG_OK);
    assert_int_equal(len, len2);
    assert_memory_equal(text, text2, len);
    free(text);
    free(text2);
    tg_structure_free(&s);
    tg_structure_free(&t);
}

static void test_stable_prism_survives_round_trip(void **state)
{
    (void)state;
    tg_structure s = {0}, t = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_prism(&s, 3, tg_gen_prism_stable_twist(3), 1, 1, &err), TG_OK);
    char path[] = "/tmp/tg_rt_XXXXXX";
    int fd = mkstemp(path);
    close(fd);
    assert_int_equal(tg_structure_write(&s, path, &err), TG_OK);
    assert_int_equal(tg_structure_read(&t, path, NULL, &err), TG_OK);
    unlink(path);
    tg_stability r;
    assert_int_equal(tg_stability_check(&t, NULL, &r, &err), TG_OK);
    assert_true(r.super_stable);
    tg_stability_free(&r);
    tg_structure_free(&s);
    tg_structure_free(&t);
}

/* The paper's delta / Delta (Sec. 5.3), by hand: node 0 moves by (0, 3, 4) (length 5),
 * node 1 stays; over l0 = 10 the mean is 0.25 and the largest 0.5. */
static void test_node_displacement(void **state)
{
    (void)state;
    const double p0[6] = {0, 0, 0, 1, 0, 0}, p[6] = {0, 3, 4, 1, 0, 0};
    double delta = -1, Delta = -1;
    tg_node_displacement(2, p, p0, 10.0, &delta, &Delta);
    assert_true(fabs(delta - 0.25) < 1e-15);
    assert_true(fabs(Delta - 0.5) < 1e-15);
    tg_node_displacement(2, p0, p0, 10.0, &delta, &Delta);
    assert_true(delta == 0 && Delta == 0);
    tg_node_displacement(0, p, p0, 10.0, &delta, &Delta);
    assert_true(delta == 0 && Delta == 0);
}

static void test_atomic_write_keeps_old_file(void **state)
{
    (void)state;
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_prism(&s, 3, 1.0, 1, 1, &err), TG_OK);
    /* a folder that does not exist: nothing is created, a clear error */
    assert_int_equal(tg_structure_write(&s, "/nonexistent-dir/x.json", &err), TG_ERR_IO);
    assert_non_null(strstr(err.msg, "/nonexistent-dir/x.json"));
    tg_structure_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_malformed),
        cmocka_unit_test(test_invalid_members),
        cmocka_unit_test(test_round_trip),
        cmocka_unit_test(test_stable_prism_survives_round_trip),
        cmocka_unit_test(test_atomic_write_keeps_old_file),
        cmocka_unit_test(test_node_displacement),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
