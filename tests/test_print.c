/* test_print.c: cut-sheets.pdf, labels.pdf and preview.glb (print.h) - page plans,
 * the 1:1 scale bar, label layouts, searchable text, glTF structure. The external
 * validators (qpdf, pdftotext, the Khronos glTF validator) run in tests/e2e/print.sh and
 * here where a property needs the plan's own numbers. */
#include "test_util.h"

#include "fab.h"
#include "gen.h"
#include "print.h"
#include "stability.h"
#include "tg_json.h"
#include "util.h"

static tg_fab_plan make_plan(int n_struts, double od)
{
    tg_structure s = {0};
    tg_error err = {0};
    assert_int_equal(tg_gen_prism(&s, n_struts, tg_gen_prism_stable_twist(n_struts), 1, 1, &err),
                     TG_OK);
    tg_stability r;
    tg_stability_options so = {0};
    so.seed = 1;
    assert_int_equal(tg_stability_check(&s, &so, &r, &err), TG_OK);
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    parts.tube_od = od;
    tg_fab_plan p;
    if (tg_fab_plan_build(&s, r.stress, 1, &parts, &p, &err)) fail_msg("plan: %s", err.msg);
    tg_stability_free(&r);
    tg_structure_free(&s);
    return p;
}

static void load_template(const char *path, tg_label_template *t)
{
    char *text = NULL;
    size_t len = 0;
    tg_error err = {0};
    if (tg_read_file(path, 0, &text, &len, &err) ||
        tg_label_template_parse(text, len, path, t, &err))
        fail_msg("%s: %s", path, err.msg);
    free(text);
}

static void test_label_templates(void **state)
{
    (void)state;
    tg_label_template a4, us;
    load_template("templates/labels/a4-3x8.json", &a4);
    load_template("templates/labels/letter-3x10.json", &us);
    tg_error err = {0};
    /* the shipped sizes */
    assert_int_equal(a4.rows * a4.columns, 24);
    assert_true(fabs(a4.label_w - 70) < 1e-9 && fabs(a4.label_h - 37) < 1e-9);
    assert_int_equal(us.rows * us.columns, 30);
    assert_true(fabs(us.label_w - 2.625 * 25.4) < 1e-9 && fabs(us.label_h - 25.4) < 1e-9);
    assert_true(fabs(us.page_w - 215.9) < 1e-9 && fabs(us.page_h - 279.4) < 1e-9);
    /* no label crosses a page edge or another label (checked pairwise here too) */
    const tg_label_template *ts[2] = {&a4, &us};
    for (int i = 0; i < 2; i++) {
        const tg_label_template *t = ts[i];
        assert_int_equal(tg_label_template_check(t, &err), TG_OK);
        int n = t->rows * t->columns;
        for (int k = 0; k < n; k++) {
            double x, y;
            tg_label_slot(t, k, &x, &y);
            assert_true(x >= -1e-9 && y >= -1e-9);
            assert_true(x + t->label_w <= t->page_w + 1e-9 && y + t->label_h <= t->page_h + 1e-9);
            for (int j = 0; j < k; j++) {
                double x2, y2;
                tg_label_slot(t, j, &x2, &y2);
                int apart = x + t->label_w <= x2 + 1e-9 || x2 + t->label_w <= x + 1e-9 ||
                            y + t->label_h <= y2 + 1e-9 || y2 + t->label_h <= y + 1e-9;
                assert_true(apart);
            }
        }
    }
    /* broken templates are refused with the reason */
    tg_label_template bad = a4;
    bad.margin_left = 1; /* 3 x 70 mm + 1 mm > 210 mm */
    assert_int_equal(tg_label_template_check(&bad, &err), TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "page edge"));
    bad = a4;
    bad.gap_y = -5;
    assert_int_equal(tg_label_template_check(&bad, &err), TG_ERR_INVALID);
    const char *overlap = "{\"page_width_mm\": 210, \"page_height_mm\": 297, \"margin_left_mm\": 0,"
                          "\"margin_top_mm\": 0, \"label_width_mm\": 70, \"label_height_mm\": 37,"
                          "\"rows\": 2, \"columns\": 2, \"gap_x_mm\": 0, \"gap_y_mm\": 0}";
    assert_int_equal(tg_label_template_parse(overlap, strlen(overlap), "ok", &bad, &err), TG_OK);
    bad.label_w = 80;
    bad.page_w = 400;
    bad.gap_x = -20;
    assert_int_equal(tg_label_template_check(&bad, &err), TG_ERR_INVALID);
    const char *missing = "{\"page_width_mm\": 210}";
    assert_int_equal(tg_label_template_parse(missing, strlen(missing), "m.json", &bad, &err),
                     TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "page_height"));
    /* fuzz finding (crashes/label_template/crash-infinite-label-width-1.61e308in.json):
     * 1.61e308 in is infinite in mm, and 0 * inf = NaN slot positions passed every check */
    const char *huge = "{\"page_width_in\": 8.5, \"page_height_in\": 22, \"margin_left_in\": 0,"
                       "\"margin_top_in\": 0.5, \"label_width_in\": 1.61e308,"
                       "\"label_height_in\": 1, \"rows\": 20, \"columns\": 1}";
    assert_int_equal(tg_label_template_parse(huge, strlen(huge), "h.json", &bad, &err),
                     TG_ERR_INVALID);
    assert_non_null(strstr(err.msg, "label_width_in"));
    assert_non_null(strstr(err.msg, "out of range"));
    bad = a4;
    bad.label_w = INFINITY;
    assert_int_equal(tg_label_template_check(&bad, &err), TG_ERR_INVALID);
    bad = a4;
    bad.gap_x = NAN;
    assert_int_equal(tg_label_template_check(&bad, &err), TG_ERR_INVALID);
}

static void test_scale_bar_and_pieces(void **state)
{
    (void)state;
    for (int paper = 0; paper < 2; paper++) {
        double x0, x1, y;
        tg_fab_scale_bar((tg_fab_paper)paper, &x0, &x1, &y);
        assert_true(fabs((x1 - x0) - 100 * 72 / 25.4) < 1e-9);
        double w, h;
        tg_fab_paper_size((tg_fab_paper)paper, &w, &h);
        /* on the landscape page (width h, height w) */
        assert_true(x0 >= 0 && x1 <= h * 72 / 25.4 && y > 0 && y < w * 72 / 25.4);
    }
    tg_fab_parts parts;
    tg_fab_parts_default(&parts);
    assert_int_equal(tg_fab_template_pieces(&parts, TG_PAPER_A4), 1); /* 188.5 mm */
    parts.tube_od = 0.1;                                              /* 314.2 mm */
    assert_int_equal(tg_fab_template_pieces(&parts, TG_PAPER_A4), 2);
    parts.tube_od = 0.2; /* 628.3 mm over 273 mm pieces */
    assert_int_equal(tg_fab_template_pieces(&parts, TG_PAPER_A4), 3);
}

static char *read_all(const char *path)
{
    char *t = NULL;
    size_t n = 0;
    tg_error err = {0};
    if (tg_read_file(path, 0, &t, &n, &err)) fail_msg("%s", err.msg);
    return t;
}

static int count_pages(const unsigned char *pdf, size_t len)
{
    int n = 0;
    const char *key = "/Type /Page";
    size_t kl = strlen(key);
    for (size_t i = 0; i + kl < len; i++)
        if (!memcmp(pdf + i, key, kl) && pdf[i + kl] != 's') n++;
    return n;
}

static void write_bytes(const char *path, const unsigned char *b, size_t n)
{
    tg_error err = {0};
    assert_int_equal(tg_write_file_atomic(path, b, n, &err), TG_OK);
}

/* The PDF's text (pdftotext), malloc'd. */
static char *pdf_text(const char *pdf)
{
    char txt[512];
    snprintf(txt, sizeof txt, "%s.txt", pdf);
    if (tu_system("pdftotext -layout '%s' '%s' 2>/dev/null", pdf, txt) != 0)
        fail_msg("pdftotext failed on %s", pdf);
    return read_all(txt);
}

static void check_cut_sheets(const tg_fab_plan *p, tg_fab_paper paper, const char *dir)
{
    tg_fab_source src = {"prism.json", "prism", "super-stable", 0};
    unsigned char *pdf = NULL;
    size_t len = 0;
    tg_error err = {0};
    assert_int_equal(tg_fab_render_cut_sheets(p, &src, paper, &pdf, &len, &err), TG_OK);
    tg_fab_page_plan pages;
    tg_fab_page_plan_of(p, paper, &pages);
    assert_int_equal(count_pages(pdf, len), pages.total);
    assert_int_equal(pages.total, pages.cover + p->n_struts +
                                      2 * p->n_struts * pages.template_pieces + pages.cable_pages);
    char path[512];
    snprintf(path, sizeof path, "%s/cut-%d.pdf", dir, (int)paper);
    write_bytes(path, pdf, len);
    free(pdf);
    assert_int_equal(tu_system("qpdf --check '%s' >/dev/null 2>&1", path), 0);
    char *text = pdf_text(path);
    char want[64];
    for (int k = 0; k < p->n_struts; k++) {
        snprintf(want, sizeof want, "Strut %s", p->struts[k].label);
        if (!strstr(text, want)) fail_msg("'%s' not in the cut sheets", want);
        snprintf(want, sizeof want, "Cut length %.1f mm", p->struts[k].cut * 1000);
        if (!strstr(text, want)) fail_msg("'%s' not in the cut sheets", want);
        snprintf(want, sizeof want, "Drilling template %s end B", p->struts[k].label);
        if (!strstr(text, want)) fail_msg("'%s' not in the cut sheets", want);
    }
    for (int k = 0; k < p->n_cables; k++) {
        if (!strstr(text, p->cables[k].label))
            fail_msg("cable %s not in the cut sheets", p->cables[k].label);
        snprintf(want, sizeof want, "%.1f mm", p->cables[k].cut * 1000);
        if (!strstr(text, want))
            fail_msg("cut length '%s' of %s not in the cut sheets", want, p->cables[k].label);
    }
    assert_non_null(strstr(text, "this bar must measure exactly 100 mm"));
    free(text);
    /* the scale bar as drawn: decompress and read the stroke of the marked width */
    char q[600];
    snprintf(q, sizeof q, "%s.qdf", path);
    assert_int_equal(tu_system("qpdf --qdf --object-streams=disable '%s' '%s'", path, q), 0);
    char *raw = read_all(q);
    int bars = 0;
    char mark[32];
    snprintf(mark, sizeof mark, "\n%g w\n", TG_FAB_SCALE_BAR_WIDTH);
    for (char *s = strstr(raw, mark); s; s = strstr(s + 1, mark)) {
        double x0, y0, x1, y1;
        if (sscanf(s + strlen(mark), "%lf %lf m %lf %lf l", &x0, &y0, &x1, &y1) != 4)
            fail_msg("scale bar stroke not followed by a line");
        assert_true(fabs((x1 - x0) * 25.4 / 72 - 100) < 0.001);
        assert_true(fabs(y1 - y0) < 1e-9);
        bars++;
    }
    assert_int_equal(bars, pages.template_pages);
    free(raw);
}

static void test_cut_sheets(void **state)
{
    (void)state;
    char dir[] = "/tmp/tg_print_XXXXXX";
    assert_non_null(mkdtemp(dir));
    tg_fab_plan p = make_plan(4, 0.06);
    check_cut_sheets(&p, TG_PAPER_A4, dir);
    check_cut_sheets(&p, TG_PAPER_LETTER, dir);
    tg_fab_plan_free(&p);
    /* a wide tube: templates split over pages, still one bar per page */
    p = make_plan(3, 0.1);
    tg_fab_page_plan pages;
    tg_fab_page_plan_of(&p, TG_PAPER_A4, &pages);
    assert_int_equal(pages.template_pieces, 2);
    check_cut_sheets(&p, TG_PAPER_A4, dir);
    tg_fab_plan_free(&p);
    tu_system("rm -rf '%s'", dir);
}

static void test_labels_pdf(void **state)
{
    (void)state;
    char dir[] = "/tmp/tg_print_XXXXXX";
    assert_non_null(mkdtemp(dir));
    tg_fab_plan p = make_plan(5, 0.06);
    const char *files[2] = {"templates/labels/a4-3x8.json", "templates/labels/letter-3x10.json"};
    for (int i = 0; i < 2; i++) {
        tg_label_template t;
        load_template(files[i], &t);
        unsigned char *pdf = NULL;
        size_t len = 0;
        tg_error err = {0};
        assert_int_equal(tg_fab_render_labels(&p, &t, &pdf, &len, &err), TG_OK);
        int per = t.rows * t.columns, n = tg_fab_label_count(&p);
        assert_int_equal(n, 2 * 5 + 2 * 15);
        assert_int_equal(count_pages(pdf, len), (n + per - 1) / per);
        char path[512];
        snprintf(path, sizeof path, "%s/labels-%d.pdf", dir, i);
        write_bytes(path, pdf, len);
        free(pdf);
        assert_int_equal(tu_system("qpdf --check '%s' >/dev/null 2>&1", path), 0);
        char *text = pdf_text(path);
        char want[64];
        for (int k = 0; k < p.n_struts; k++)
            for (int e = 0; e < 2; e++) {
                snprintf(want, sizeof want, "%s-%c", p.struts[k].label, e ? 'B' : 'A');
                if (!strstr(text, want)) fail_msg("label %s missing", want);
            }
        for (int k = 0; k < p.n_cables; k++)
            for (int e = 0; e < 2; e++) {
                snprintf(want, sizeof want, "%s -> %s-%c", p.cables[k].label,
                         p.struts[p.cables[k].strut[e]].label, p.cables[k].end[e] ? 'B' : 'A');
                if (!strstr(text, want)) fail_msg("label '%s' missing", want);
            }
        free(text);
    }
    tg_fab_plan_free(&p);
    tu_system("rm -rf '%s'", dir);
}

static uint32_t le32(const unsigned char *b)
{
    return (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
}

static void test_glb(void **state)
{
    (void)state;
    tg_fab_plan p = make_plan(3, 0.06);
    unsigned char *glb = NULL;
    size_t len = 0;
    tg_error err = {0};
    assert_int_equal(tg_fab_render_glb(&p, &glb, &len, &err), TG_OK);
    /* GLB header: magic, version 2, total length; then the JSON chunk */
    assert_true(len > 20);
    assert_memory_equal(glb, "glTF", 4);
    assert_int_equal(le32(glb + 4), 2);
    assert_int_equal(le32(glb + 8), len);
    uint32_t jl = le32(glb + 12);
    assert_memory_equal(glb + 16, "JSON", 4);
    char *json = malloc(jl + 1);
    memcpy(json, glb + 20, jl);
    json[jl] = 0;
    cJSON *o = cJSON_Parse(json);
    assert_non_null(o);
    const cJSON *nodes = cJSON_GetObjectItem(o, "nodes");
    assert_int_equal(cJSON_GetArraySize(nodes), p.n_struts + p.n_cables + p.n_holes);
    for (int k = 0; k < p.n_struts; k++) {
        const cJSON *n = cJSON_GetArrayItem(nodes, k);
        assert_string_equal(cJSON_GetObjectItem(n, "name")->valuestring, p.struts[k].label);
        const cJSON *ex = cJSON_GetObjectItem(n, "extras");
        assert_string_equal(cJSON_GetObjectItem(ex, "role")->valuestring, "strut");
        assert_true(fabs(cJSON_GetObjectItem(ex, "cut_mm")->valuedouble - p.struts[k].cut * 1000) <
                    1e-6);
        /* a tube's scale: outer radius across, cut length along */
        const cJSON *sc = cJSON_GetObjectItem(n, "scale");
        assert_true(fabs(cJSON_GetArrayItem(sc, 0)->valuedouble - 0.03) < 1e-12);
        assert_true(fabs(cJSON_GetArrayItem(sc, 1)->valuedouble - p.struts[k].cut) < 1e-9);
        /* +Y up: the tube's translation is its end A with (x, z, -y) */
        const cJSON *tr = cJSON_GetObjectItem(n, "translation");
        assert_true(fabs(cJSON_GetArrayItem(tr, 1)->valuedouble - p.struts[k].end_pos[0][2]) <
                    1e-12);
        assert_true(fabs(cJSON_GetArrayItem(tr, 2)->valuedouble + p.struts[k].end_pos[0][1]) <
                    1e-12);
    }
    for (int k = 0; k < p.n_cables; k++) {
        const cJSON *n = cJSON_GetArrayItem(nodes, p.n_struts + k);
        assert_string_equal(cJSON_GetObjectItem(n, "name")->valuestring, p.cables[k].label);
        const cJSON *ex = cJSON_GetObjectItem(n, "extras");
        assert_string_equal(cJSON_GetObjectItem(ex, "group")->valuestring,
                            p.groups[p.cables[k].group].letter);
        assert_true(fabs(cJSON_GetObjectItem(ex, "tension_n")->valuedouble - p.cables[k].tension) <
                    1e-6);
    }
    const cJSON *mats = cJSON_GetObjectItem(o, "materials");
    assert_int_equal(cJSON_GetArraySize(mats), 4);
    assert_string_equal(cJSON_GetObjectItem(cJSON_GetArrayItem(mats, 2), "name")->valuestring,
                        "hazard");
    cJSON_Delete(o);
    free(json);
    free(glb);
    tg_fab_plan_free(&p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_label_templates),
        cmocka_unit_test(test_scale_bar_and_pieces),
        cmocka_unit_test(test_cut_sheets),
        cmocka_unit_test(test_labels_pdf),
        cmocka_unit_test(test_glb),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
