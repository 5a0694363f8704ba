/*
 * The schedule through the C ABI (sg_schedule_*): hand-made grids with lengths, angles,
 * areas and planarity worked out by hand, the two-call copy-outs, every error path, and the
 * schedule of a generated grid checked against its quality summary.
 *
 * Prints "N passed, M failed" and exits non-zero on any failure.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "springgrid.h"

static int passed, failed;

#define CHECK(cond)                                                                \
    do {                                                                           \
        if (cond) {                                                                \
            passed++;                                                              \
        } else {                                                                   \
            failed++;                                                              \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
        }                                                                          \
    } while (0)

#define NEAR(a, b) (fabs((a) - (b)) < 1e-12)

static int last_error_nonempty(void) {
    size_t needed = 0;
    return sg_last_error_message(NULL, 0, &needed) == SG_OK && needed > 1;
}

/* 3 x 3 nodes of unit squares; (1, 1.003) rectangles when stretch is set. */
static sg_grid *lattice(double dy) {
    double nodes[27];
    for (int i = 0; i < 9; i++) {
        nodes[3 * i] = i % 3;
        nodes[3 * i + 1] = (i / 3) * dy;
        nodes[3 * i + 2] = 0.0;
    }
    uint32_t cells[16] = {0, 1, 4, 3, 1, 2, 5, 4, 3, 4, 7, 6, 4, 5, 8, 7};
    sg_grid *g = NULL;
    if (sg_grid_new(nodes, 9, cells, 4, NULL, 0, &g) != SG_OK) return NULL;
    return g;
}

static void unit_square_grid(void) {
    sg_grid *g = lattice(1.0);
    CHECK(g != NULL);
    sg_schedule *s = NULL;
    CHECK(sg_schedule_new(g, NULL, NULL, 0, &s) == SG_OK);
    sg_schedule_summary sum;
    CHECK(sg_schedule_get_summary(s, &sum) == SG_OK);
    CHECK(sum.member_count == 12);
    CHECK(sum.length_min == 1.0 && sum.length_max == 1.0 && sum.length_cv == 0.0);
    CHECK(sum.tolerance_count == 2);
    CHECK(sum.valence_min == 2 && sum.valence_max == 4);
    CHECK(sum.angle_count == 16 && sum.angle_min == 90.0 && sum.angle_max == 90.0);
    CHECK(sum.area_total == 4.0 && sum.planarity_count == 4 && sum.planarity_max == 0.0);
    CHECK(sum.length_bins == 20 && sum.angle_bins == 36);

    size_t needed = 0;
    CHECK(sg_schedule_members(s, NULL, 0, &needed) == SG_OK && needed == 24);
    uint32_t members[24];
    CHECK(sg_schedule_members(s, members, 24, &needed) == SG_OK);
    CHECK(members[0] == 0 && members[1] == 1 && members[2] == 0 && members[3] == 3);
    uint32_t valence[9];
    CHECK(sg_schedule_node_valence(s, valence, 9, &needed) == SG_OK && needed == 9);
    CHECK(valence[0] == 2 && valence[1] == 3 && valence[4] == 4);
    double min_angle[9];
    CHECK(sg_schedule_node_min_angle(s, min_angle, 9, &needed) == SG_OK);
    CHECK(min_angle[4] == 90.0);
    size_t hist[20];
    CHECK(sg_schedule_length_histogram(s, hist, 20, &needed) == SG_OK && needed == 20);
    CHECK(hist[0] == 12);
    size_t distinct[2];
    CHECK(sg_schedule_distinct_lengths(s, distinct, 2, &needed) == SG_OK);
    CHECK(distinct[0] == 1 && distinct[1] == 1);
    double tol[2];
    CHECK(sg_schedule_tolerances(s, tol, 2, &needed) == SG_OK);
    CHECK(tol[0] == 0.001 && tol[1] == 0.005);
    size_t angles[36];
    CHECK(sg_schedule_angle_histogram(s, angles, 36, &needed) == SG_OK && angles[18] == 16);
    double area[4], planarity[4];
    CHECK(sg_schedule_cell_area(s, area, 4, &needed) == SG_OK && area[3] == 1.0);
    CHECK(sg_schedule_cell_planarity(s, planarity, 4, &needed) == SG_OK && planarity[0] == 0.0);

    /* Too small a buffer: SG_BUFFER_TOO_SMALL, `needed` still written. */
    double lengths[12];
    needed = 0;
    CHECK(sg_schedule_member_lengths(s, lengths, 11, &needed) == SG_BUFFER_TOO_SMALL);
    CHECK(needed == 12 && last_error_nonempty());
    CHECK(sg_schedule_member_lengths(s, lengths, 12, &needed) == SG_OK && lengths[11] == 1.0);
    sg_schedule_free(s);
    sg_grid_free(g);
}

static void rectangles_at_two_tolerances(void) {
    /* 1.0 x 1.003 rectangles: 6 members of 1.0, 6 of 1.003; distinct 2 at 1 mm, 1 at 5 mm. */
    sg_grid *g = lattice(1.003);
    sg_schedule_options o = sg_schedule_options_default();
    o.length_bins = 3;
    double tolerances[3] = {0.0, 0.001, 0.005};
    sg_schedule *s = NULL;
    CHECK(sg_schedule_new(g, &o, tolerances, 3, &s) == SG_OK);
    size_t distinct[3], needed = 0;
    CHECK(sg_schedule_distinct_lengths(s, distinct, 3, &needed) == SG_OK && needed == 3);
    CHECK(distinct[0] == 2 && distinct[1] == 2 && distinct[2] == 1);
    size_t hist[3];
    CHECK(sg_schedule_length_histogram(s, hist, 3, &needed) == SG_OK);
    CHECK(hist[0] == 6 && hist[1] == 0 && hist[2] == 6);
    uint32_t groups[12];
    CHECK(sg_schedule_member_groups(s, 1, groups, 12, &needed) == SG_OK && needed == 12);
    /* Member 0 is 0-1 (along x, 1.0), member 1 is 0-3 (along y, 1.003). */
    CHECK(groups[0] == 0 && groups[1] == 1);
    CHECK(sg_schedule_member_groups(s, 2, groups, 12, &needed) == SG_OK && groups[1] == 0);
    CHECK(sg_schedule_member_groups(s, 3, groups, 12, &needed) == SG_INVALID_ARGUMENT);
    CHECK(last_error_nonempty());
    sg_schedule_free(s);
    sg_grid_free(g);
}

static void regular_triangle_and_skew_quad(void) {
    /* An equilateral triangle of side 2: three 60 degree corners, area sqrt(3). */
    double tri[9] = {0, 0, 0, 2, 0, 0, 1, sqrt(3.0), 0};
    uint32_t tri_cell[4] = {0, 1, 2, SG_NO_NODE};
    sg_grid *g = NULL;
    CHECK(sg_grid_new(tri, 3, tri_cell, 1, NULL, 0, &g) == SG_OK);
    sg_schedule *s = NULL;
    CHECK(sg_schedule_new(g, NULL, NULL, 0, &s) == SG_OK);
    sg_schedule_summary sum;
    sg_schedule_get_summary(s, &sum);
    CHECK(sum.member_count == 3 && NEAR(sum.length_mean, 2.0));
    CHECK(NEAR(sum.angle_min, 60.0) && NEAR(sum.angle_max, 60.0));
    CHECK(NEAR(sum.area_total, sqrt(3.0)));
    CHECK(sum.planarity_count == 0 && isnan(sum.planarity_max));
    double p;
    size_t needed;
    CHECK(sg_schedule_cell_planarity(s, &p, 1, &needed) == SG_OK && isnan(p));
    sg_schedule_free(s);
    sg_grid_free(g);

    /* The unit square with C lifted by 1: planarity (1/sqrt 6) / ((sqrt 3 + sqrt 2) / 2),
     * area sqrt(6)/2, a 60 degree corner at C. */
    double quad[12] = {0, 0, 0, 1, 0, 0, 1, 1, 1, 0, 1, 0};
    uint32_t quad_cell[4] = {0, 1, 2, 3};
    CHECK(sg_grid_new(quad, 4, quad_cell, 1, NULL, 0, &g) == SG_OK);
    CHECK(sg_schedule_new(g, NULL, NULL, 0, &s) == SG_OK);
    sg_schedule_get_summary(s, &sum);
    CHECK(NEAR(sum.planarity_max, (1.0 / sqrt(6.0)) / ((sqrt(3.0) + sqrt(2.0)) / 2.0)));
    CHECK(NEAR(sum.area_total, sqrt(6.0) / 2.0));
    double min_angle[4];
    CHECK(sg_schedule_node_min_angle(s, min_angle, 4, &needed) == SG_OK);
    CHECK(NEAR(min_angle[2], 60.0) && NEAR(min_angle[0], 90.0));
    sg_schedule_free(s);
    sg_grid_free(g);
}

static void errors(void) {
    sg_grid *g = lattice(1.0);
    sg_schedule *s = NULL;
    CHECK(sg_schedule_new(NULL, NULL, NULL, 0, &s) == SG_NULL_POINTER && s == NULL);
    CHECK(sg_schedule_new(g, NULL, NULL, 0, NULL) == SG_NULL_POINTER);
    CHECK(sg_schedule_new(g, NULL, NULL, 2, &s) == SG_NULL_POINTER);
    double bad[2] = {0.001, -1.0};
    CHECK(sg_schedule_new(g, NULL, bad, 2, &s) == SG_INVALID_ARGUMENT && s == NULL);
    CHECK(last_error_nonempty());
    bad[1] = NAN;
    CHECK(sg_schedule_new(g, NULL, bad, 2, &s) == SG_INVALID_ARGUMENT);
    sg_schedule_options o = sg_schedule_options_default();
    o.angle_bins = 0;
    CHECK(sg_schedule_new(g, &o, NULL, 0, &s) == SG_INVALID_ARGUMENT && s == NULL);
    /* No tolerances at all is allowed: an empty list. */
    CHECK(sg_schedule_new(g, NULL, bad, 0, &s) == SG_OK);
    sg_schedule_summary sum;
    CHECK(sg_schedule_get_summary(s, &sum) == SG_OK && sum.tolerance_count == 0);
    CHECK(sg_schedule_get_summary(s, NULL) == SG_NULL_POINTER);
    CHECK(sg_schedule_get_summary(NULL, &sum) == SG_NULL_POINTER);
    CHECK(sg_schedule_cell_area(s, NULL, 0, NULL) == SG_NULL_POINTER);
    CHECK(sg_schedule_cell_area(NULL, NULL, 0, &(size_t){0}) == SG_NULL_POINTER);
    sg_schedule_free(s);
    sg_schedule_free(NULL);
    sg_grid_free(g);
}

static void generated_grid(void) {
    sg_surface *surface = NULL;
    CHECK(sg_example_surface(SG_EXAMPLE_PATCH, 30, 20, &surface) == SG_OK);
    sg_generate_options options = sg_generate_options_default();
    options.size = SG_SIZE_EDGE_LENGTH;
    options.edge_length = 4.0;
    sg_grid_result *result = NULL;
    CHECK(sg_generate(surface, &options, NULL, NULL, &result) == SG_OK);
    sg_grid *g = NULL;
    CHECK(sg_grid_result_grid(result, &g) == SG_OK);
    sg_schedule *s = NULL;
    CHECK(sg_schedule_new(g, NULL, NULL, 0, &s) == SG_OK);
    sg_schedule_summary sum;
    sg_quality_summary q;
    sg_schedule_get_summary(s, &sum);
    sg_grid_result_get_summary(result, &q);
    CHECK(sum.member_count == q.edge_count && sum.node_count == q.node_count);
    CHECK(fabs(sum.length_mean - q.edge_length_mean) < 1e-12 * q.edge_length_mean);
    CHECK(sum.length_min == q.edge_length_min && sum.length_max == q.edge_length_max);
    size_t distinct[2], needed = 0, total = 0;
    sg_schedule_distinct_lengths(s, distinct, 2, &needed);
    CHECK(distinct[1] <= distinct[0] && distinct[0] <= sum.member_count);
    size_t *hist = malloc(sum.length_bins * sizeof *hist);
    CHECK(sg_schedule_length_histogram(s, hist, sum.length_bins, &needed) == SG_OK);
    for (size_t k = 0; k < sum.length_bins; k++) total += hist[k];
    CHECK(total == sum.member_count);
    free(hist);
    printf("patch, edge 4 m: %zu members, %.3f..%.3f m, distinct %zu at 1 mm, %zu at 5 mm, "
           "min angle %.1f deg\n",
           sum.member_count, sum.length_min, sum.length_max, distinct[0], distinct[1],
           sum.angle_min);
    sg_schedule_free(s);
    sg_grid_free(g);
    sg_grid_result_free(result);
    sg_surface_free(surface);
}

int main(void) {
    unit_square_grid();
    rectangles_at_two_tolerances();
    regular_triangle_and_skew_quad();
    errors();
    generated_grid();
    printf("test_schedule: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
