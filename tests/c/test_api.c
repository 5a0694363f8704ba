/*
 * Drives every function of libspringgrid's C ABI, including every error path: NULL
 * pointers, zero lengths, NaN and inf coordinates, out-of-range indices, inconsistent
 * counts, too-small buffers, free functions given NULL, cancellation from the callback at the
 * first and at a later call, and two threads sharing one surface.
 *
 * Usage: test_api [DUMP_FILE]. With DUMP_FILE, writes what sg_generate gave on the patch
 * example (see dump_generate) for the Rust test c_dump_matches_rust_api to compare.
 *
 * Prints "N passed, M failed" and exits non-zero on any failure.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "springgrid.h"

static int passed, failed;

#define CHECK(cond)                                                             \
    do {                                                                        \
        if (cond) {                                                             \
            passed++;                                                           \
        } else {                                                                \
            failed++;                                                           \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
        }                                                                       \
    } while (0)

/* The status, and that the last error message is non-empty when it is not SG_OK. */
#define EXPECT(call, status)                                                    \
    do {                                                                        \
        sg_status got_ = (call);                                                \
        if (got_ == (status) && (got_ == SG_OK || last_error()[0] != '\0')) {   \
            passed++;                                                           \
        } else {                                                                \
            failed++;                                                           \
            fprintf(stderr, "%s:%d: %s gave %s, expected %s (%s)\n", __FILE__,  \
                    __LINE__, #call, sg_status_name(got_), #status, last_error()); \
        }                                                                       \
    } while (0)

static const char *last_error(void) {
    static char buf[1024];
    size_t needed = 0;
    if (sg_last_error_message(NULL, 0, &needed) != SG_OK || needed > sizeof buf) {
        return "(unreadable)";
    }
    if (sg_last_error_message(buf, sizeof buf, &needed) != SG_OK) {
        return "(unreadable)";
    }
    return buf;
}

static int error_contains(const char *text) { return strstr(last_error(), text) != NULL; }

/* A (w+1) x (h+1) vertex grid over [0, w] x [0, h] with a gentle bump, 2 w h triangles. */
typedef struct {
    double *positions;
    uint32_t *triangles;
    size_t vertex_count, triangle_count;
} mesh;

static mesh square_mesh(uint32_t w, uint32_t h) {
    mesh m;
    m.vertex_count = (size_t)(w + 1) * (h + 1);
    m.triangle_count = (size_t)2 * w * h;
    m.positions = malloc(3 * m.vertex_count * sizeof(double));
    m.triangles = malloc(3 * m.triangle_count * sizeof(uint32_t));
    for (uint32_t j = 0; j <= h; j++) {
        for (uint32_t i = 0; i <= w; i++) {
            double *p = m.positions + 3 * (j * (w + 1) + i);
            p[0] = i;
            p[1] = j;
            p[2] = 0.05 * sin(0.7 * i) * cos(0.5 * j);
        }
    }
    size_t t = 0;
    for (uint32_t j = 0; j < h; j++) {
        for (uint32_t i = 0; i < w; i++) {
            uint32_t a = j * (w + 1) + i, b = a + 1, c = a + w + 2, d = a + w + 1;
            uint32_t tri[6] = {a, b, c, a, c, d};
            memcpy(m.triangles + 3 * t, tri, sizeof tri);
            t += 2;
        }
    }
    return m;
}

static void mesh_free(mesh *m) {
    free(m->positions);
    free(m->triangles);
}

/* The sentinel a failed call must leave in an out-parameter. */
#define UNTOUCHED ((void *)0x1)

static void test_version(void) {
    CHECK(strcmp(sg_version(), SPRINGGRID_VERSION) == 0);
    CHECK(sg_abi_version() == SG_ABI_VERSION);
    CHECK(SPRINGGRID_ABI_VERSION == SG_ABI_VERSION);
    char composed[64];
    snprintf(composed, sizeof composed, "%d.%d.%d", SPRINGGRID_VERSION_MAJOR,
             SPRINGGRID_VERSION_MINOR, SPRINGGRID_VERSION_PATCH);
    CHECK(strcmp(composed, SPRINGGRID_VERSION) == 0);
    CHECK(strcmp(sg_status_name(SG_OK), "SG_OK") == 0);
    CHECK(strcmp(sg_status_name(SG_PANIC), "SG_PANIC") == 0);
    CHECK(strcmp(sg_status_name(99), "SG_UNKNOWN_STATUS") == 0);
    /* The fixed numbers. */
    CHECK(SG_OK == 0 && SG_NULL_POINTER == 1 && SG_INVALID_ARGUMENT == 2 &&
          SG_INVALID_GEOMETRY == 3 && SG_BUFFER_TOO_SMALL == 4 && SG_CANCELLED == 5 &&
          SG_FAILED == 6 && SG_PANIC == 7);
}

static void test_last_error(void) {
    size_t needed = 0;
    CHECK(sg_last_error_message(NULL, 0, &needed) == SG_OK && needed == 1);
    CHECK(sg_last_error_message(NULL, 0, NULL) == SG_NULL_POINTER);
    EXPECT(sg_surface_new(NULL, 0, NULL, 0, NULL), SG_NULL_POINTER);
    CHECK(sg_last_error_message(NULL, 0, &needed) == SG_OK && needed > 1);
    char small[4] = {'x', 'x', 'x', 'x'};
    size_t needed2 = 0;
    CHECK(sg_last_error_message(small, sizeof small, &needed2) == SG_BUFFER_TOO_SMALL);
    CHECK(needed2 == needed && small[0] == 'x' && small[3] == 'x');
    char *full = malloc(needed);
    CHECK(sg_last_error_message(full, needed, &needed2) == SG_OK);
    CHECK(full[needed - 1] == '\0' && strlen(full) == needed - 1 && strstr(full, "NULL"));
    free(full);
}

static void test_surface(void) {
    mesh m = square_mesh(6, 4);
    sg_surface *s = UNTOUCHED;

    /* NULL pointers, even with zero counts. */
    EXPECT(sg_surface_new(NULL, m.vertex_count, m.triangles, m.triangle_count, &s), SG_NULL_POINTER);
    EXPECT(sg_surface_new(m.positions, m.vertex_count, NULL, m.triangle_count, &s), SG_NULL_POINTER);
    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, m.triangle_count, NULL), SG_NULL_POINTER);
    EXPECT(sg_surface_new(NULL, 0, NULL, 0, &s), SG_NULL_POINTER);
    /* Zero lengths: an empty mesh is invalid geometry. */
    EXPECT(sg_surface_new(m.positions, 0, m.triangles, 0, &s), SG_INVALID_GEOMETRY);
    CHECK(error_contains("empty"));
    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, 0, &s), SG_INVALID_GEOMETRY);
    /* Overflowing counts. */
    EXPECT(sg_surface_new(m.positions, SIZE_MAX, m.triangles, m.triangle_count, &s), SG_INVALID_ARGUMENT);
    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, SIZE_MAX / 2, &s), SG_INVALID_ARGUMENT);
    /* NaN and inf coordinates. */
    double saved = m.positions[7];
    m.positions[7] = NAN;
    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, m.triangle_count, &s), SG_INVALID_GEOMETRY);
    CHECK(error_contains("vertex 2") && error_contains("NaN"));
    m.positions[7] = INFINITY;
    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, m.triangle_count, &s), SG_INVALID_GEOMETRY);
    m.positions[7] = saved;
    /* Out-of-range and repeated indices, inconsistent counts. */
    uint32_t saved_t = m.triangles[4];
    m.triangles[4] = (uint32_t)m.vertex_count;
    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, m.triangle_count, &s), SG_INVALID_GEOMETRY);
    CHECK(error_contains("triangle 1"));
    m.triangles[4] = m.triangles[3];
    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, m.triangle_count, &s), SG_INVALID_GEOMETRY);
    m.triangles[4] = saved_t;
    EXPECT(sg_surface_new(m.positions, m.vertex_count - 5, m.triangles, m.triangle_count, &s), SG_INVALID_GEOMETRY);
    /* Flipped triangle. */
    uint32_t t0 = m.triangles[9];
    m.triangles[9] = m.triangles[10];
    m.triangles[10] = t0;
    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, m.triangle_count, &s), SG_INVALID_GEOMETRY);
    CHECK(error_contains("oriented"));
    m.triangles[10] = m.triangles[9];
    m.triangles[9] = t0;
    CHECK(s == UNTOUCHED);

    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, m.triangle_count, &s), SG_OK);
    CHECK(s != UNTOUCHED && s != NULL);
    CHECK(sg_surface_vertex_count(s) == m.vertex_count);
    CHECK(sg_surface_triangle_count(s) == m.triangle_count);
    CHECK(sg_surface_boundary_loop_count(s) == 1);
    CHECK(sg_surface_vertex_count(NULL) == 0 && sg_surface_triangle_count(NULL) == 0 &&
          sg_surface_boundary_loop_count(NULL) == 0);

    /* Two-call copy-out. */
    size_t needed = 0;
    EXPECT(sg_surface_positions(s, NULL, 0, &needed), SG_OK);
    CHECK(needed == 3 * m.vertex_count);
    double *pos = malloc(needed * sizeof(double));
    pos[0] = -1.0;
    EXPECT(sg_surface_positions(s, pos, needed - 1, &needed), SG_BUFFER_TOO_SMALL);
    CHECK(pos[0] == -1.0 && needed == 3 * m.vertex_count);
    EXPECT(sg_surface_positions(s, pos, needed, NULL), SG_NULL_POINTER);
    EXPECT(sg_surface_positions(NULL, pos, needed, &needed), SG_NULL_POINTER);
    EXPECT(sg_surface_positions(s, pos, needed, &needed), SG_OK);
    CHECK(memcmp(pos, m.positions, needed * sizeof(double)) == 0);
    free(pos);
    EXPECT(sg_surface_triangles(s, NULL, 0, &needed), SG_OK);
    CHECK(needed == 3 * m.triangle_count);
    uint32_t *tri = malloc(needed * sizeof(uint32_t));
    EXPECT(sg_surface_triangles(s, tri, 1, &needed), SG_BUFFER_TOO_SMALL);
    EXPECT(sg_surface_triangles(s, tri, needed, &needed), SG_OK);
    CHECK(memcmp(tri, m.triangles, needed * sizeof(uint32_t)) == 0);
    free(tri);

    /* Corners: detected, given, off the boundary, repeated. */
    uint32_t corners[4] = {7, 7, 7, 7};
    EXPECT(sg_surface_patch_corners(s, NULL, corners), SG_OK);
    uint32_t want[4] = {0, 6, 34, 28};
    int found = 0;
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) found += corners[i] == want[j];
    CHECK(found == 4);
    sg_corners given = {true, {6, 34, 28, 0}};
    EXPECT(sg_surface_patch_corners(s, &given, corners), SG_OK);
    CHECK(corners[0] == 6 && corners[1] == 34 && corners[2] == 28 && corners[3] == 0);
    given.vertices[1] = 8; /* interior */
    EXPECT(sg_surface_patch_corners(s, &given, corners), SG_INVALID_ARGUMENT);
    CHECK(error_contains("not on the boundary"));
    given.vertices[1] = 6;
    EXPECT(sg_surface_patch_corners(s, &given, corners), SG_INVALID_ARGUMENT);
    CHECK(corners[0] == 6);
    EXPECT(sg_surface_patch_corners(NULL, NULL, corners), SG_NULL_POINTER);
    EXPECT(sg_surface_patch_corners(s, NULL, NULL), SG_NULL_POINTER);
    sg_surface_free(s);
    mesh_free(&m);

    /* A mesh with a hole has two boundary loops: no four-sided patch, but a ring. */
    mesh h = square_mesh(3, 3);
    memmove(h.triangles + 3 * 8, h.triangles + 3 * 10, 3 * 8 * sizeof(uint32_t));
    EXPECT(sg_surface_new(h.positions, h.vertex_count, h.triangles, h.triangle_count - 2, &s), SG_OK);
    CHECK(sg_surface_boundary_loop_count(s) == 2);
    EXPECT(sg_surface_patch_corners(s, NULL, corners), SG_INVALID_GEOMETRY);
    sg_generate_options o = sg_generate_options_default();
    o.topology = SG_TOPOLOGY_PATCH;
    sg_grid_result *r = UNTOUCHED;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_GEOMETRY);
    CHECK(r == UNTOUCHED && error_contains("boundary loop"));
    o.topology = 9;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("topology"));
    o.topology = SG_TOPOLOGY_AUTO;
    o.n = 8;
    o.m = 1;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    sg_generate_report rep;
    EXPECT(sg_grid_result_get_report(r, &rep), SG_OK);
    CHECK(rep.topology == SG_TOPOLOGY_RING && rep.n == 8 && isnan(rep.lscm_angle_distortion));
    CHECK(sg_grid_result_node_count(r) == 3 * 8 && sg_grid_result_cell_count(r) == 2 * 2 * 8);
    sg_grid_result_free(r);
    sg_surface_free(s);
    mesh_free(&h);
}

static void test_examples(void) {
    sg_surface *s = UNTOUCHED;
    EXPECT(sg_example_surface(99, 0, 0, &s), SG_INVALID_ARGUMENT);
    EXPECT(sg_example_surface(SG_EXAMPLE_PATCH, SG_EXAMPLE_MAX_RESOLUTION + 1, 10, &s), SG_INVALID_ARGUMENT);
    EXPECT(sg_example_surface(SG_EXAMPLE_PATCH, 10, 10, NULL), SG_NULL_POINTER);
    CHECK(s == UNTOUCHED);
    sg_example_info info;
    EXPECT(sg_example_get_info(SG_EXAMPLE_PATCH, 12, 8, NULL), SG_NULL_POINTER);
    EXPECT(sg_example_get_info(SG_EXAMPLE_COUNT, 12, 8, &info), SG_INVALID_ARGUMENT);
    EXPECT(sg_example_get_info(SG_EXAMPLE_PATCH, 12, 8, &info), SG_OK);
    CHECK(info.default_nu == 90 && info.default_nv == 60 && info.default_edge_length == 1.2);
    CHECK(info.corners[0] == 0 && info.corners[1] == 12 && info.corners[2] == 8 * 13 + 12 &&
          info.corners[3] == 8 * 13);
    EXPECT(sg_example_get_info(SG_EXAMPLE_WAIST, 0, 0, &info), SG_OK);
    CHECK(info.default_nu == 100 && info.default_nv == 40 && info.default_edge_length == 1.0);
    EXPECT(sg_example_surface(SG_EXAMPLE_WAIST, 20, 8, &s), SG_OK);
    CHECK(sg_surface_vertex_count(s) == 21 * 9 && sg_surface_triangle_count(s) == 2 * 20 * 8);
    uint32_t corners[4];
    EXPECT(sg_example_get_info(SG_EXAMPLE_WAIST, 20, 8, &info), SG_OK);
    sg_corners given = {true, {info.corners[0], info.corners[1], info.corners[2], info.corners[3]}};
    EXPECT(sg_surface_patch_corners(s, &given, corners), SG_OK);
    CHECK(memcmp(corners, info.corners, sizeof corners) == 0);
    sg_surface_free(s);
}

static void test_lscm_initial_connect(void) {
    sg_surface *s = NULL;
    EXPECT(sg_example_surface(SG_EXAMPLE_PATCH, 24, 16, &s), SG_OK);
    size_t nv = sg_surface_vertex_count(s);

    sg_parameterization *p = UNTOUCHED;
    EXPECT(sg_lscm(NULL, NULL, &p), SG_NULL_POINTER);
    EXPECT(sg_lscm(s, NULL, NULL), SG_NULL_POINTER);
    sg_lscm_options lo = sg_lscm_options_default();
    CHECK(!lo.pins_given);
    lo.pins_given = true;
    lo.pins[0] = 0;
    lo.pins[1] = (uint32_t)nv;
    EXPECT(sg_lscm(s, &lo, &p), SG_INVALID_ARGUMENT);
    lo.pins[1] = 0;
    EXPECT(sg_lscm(s, &lo, &p), SG_INVALID_ARGUMENT);
    CHECK(p == UNTOUCHED);
    lo.pins[1] = 24;
    EXPECT(sg_lscm(s, &lo, &p), SG_OK);
    uint32_t pins[2] = {9, 9};
    EXPECT(sg_parameterization_pins(p, pins), SG_OK);
    CHECK(pins[0] == 0 && pins[1] == 24);
    EXPECT(sg_parameterization_pins(NULL, pins), SG_NULL_POINTER);
    EXPECT(sg_parameterization_pins(p, NULL), SG_NULL_POINTER);
    sg_parameterization_free(p);
    EXPECT(sg_lscm(s, NULL, &p), SG_OK);
    size_t needed = 0;
    EXPECT(sg_parameterization_uv(p, NULL, 0, &needed), SG_OK);
    CHECK(needed == 2 * nv);
    double *uv = malloc(needed * sizeof(double));
    EXPECT(sg_parameterization_uv(p, uv, needed - 1, &needed), SG_BUFFER_TOO_SMALL);
    EXPECT(sg_parameterization_uv(NULL, uv, needed, &needed), SG_NULL_POINTER);
    EXPECT(sg_parameterization_uv(p, uv, needed, &needed), SG_OK);

    double dmax = -1, dmean = -1;
    EXPECT(sg_angle_distortion(s, uv, nv, &dmax, &dmean), SG_OK);
    CHECK(dmax >= 0 && dmax < 0.5 && dmean >= 0 && dmean <= dmax);
    EXPECT(sg_angle_distortion(s, uv, nv - 1, &dmax, &dmean), SG_INVALID_ARGUMENT);
    EXPECT(sg_angle_distortion(s, NULL, nv, &dmax, &dmean), SG_NULL_POINTER);
    EXPECT(sg_angle_distortion(s, uv, nv, NULL, &dmean), SG_NULL_POINTER);
    double u0 = uv[3];
    uv[3] = NAN;
    EXPECT(sg_angle_distortion(s, uv, nv, &dmax, &dmean), SG_INVALID_ARGUMENT);

    /* The initial grid. */
    sg_initial_grid_options io = sg_initial_grid_options_default();
    CHECK(io.n == 20 && io.m == 20 && io.rho == 0.1 && io.line_pair == SG_LINE_PAIR_FIRST && !io.corners.given);
    io.n = 10;
    io.m = 6;
    sg_initial_grid *ig = UNTOUCHED;
    EXPECT(sg_initial_grid_new(s, uv, nv, &io, &ig), SG_INVALID_ARGUMENT); /* NaN uv */
    uv[3] = u0;
    EXPECT(sg_initial_grid_new(s, uv, nv - 1, &io, &ig), SG_INVALID_ARGUMENT);
    EXPECT(sg_initial_grid_new(s, NULL, nv, &io, &ig), SG_NULL_POINTER);
    EXPECT(sg_initial_grid_new(NULL, uv, nv, &io, &ig), SG_NULL_POINTER);
    EXPECT(sg_initial_grid_new(s, uv, nv, &io, NULL), SG_NULL_POINTER);
    io.n = 0;
    EXPECT(sg_initial_grid_new(s, uv, nv, &io, &ig), SG_INVALID_ARGUMENT);
    io.n = 10;
    io.rho = 0.5;
    EXPECT(sg_initial_grid_new(s, uv, nv, &io, &ig), SG_INVALID_ARGUMENT);
    CHECK(error_contains("rho"));
    io.rho = 0.1;
    io.line_pair = SG_LINE_PAIR_AUTO;
    EXPECT(sg_initial_grid_new(s, uv, nv, &io, &ig), SG_INVALID_ARGUMENT);
    io.line_pair = SG_LINE_PAIR_FIRST;
    io.corners.given = true;
    io.corners.vertices[0] = 0;
    io.corners.vertices[1] = 24;
    io.corners.vertices[2] = 26; /* interior */
    io.corners.vertices[3] = 16 * 25;
    EXPECT(sg_initial_grid_new(s, uv, nv, &io, &ig), SG_INVALID_ARGUMENT);
    CHECK(ig == UNTOUCHED);
    io.corners.vertices[2] = 16 * 25 + 24;
    EXPECT(sg_initial_grid_new(s, uv, nv, &io, &ig), SG_OK);
    size_t rows = sg_initial_grid_rows(ig), cols = sg_initial_grid_cols(ig);
    CHECK(rows == 8 && cols == 12);
    CHECK(sg_initial_grid_rows(NULL) == 0 && sg_initial_grid_cols(NULL) == 0);
    EXPECT(sg_initial_grid_positions(ig, NULL, 0, &needed), SG_OK);
    CHECK(needed == 3 * rows * cols);
    double *matrix = malloc(needed * sizeof(double));
    EXPECT(sg_initial_grid_positions(ig, matrix, 3, &needed), SG_BUFFER_TOO_SMALL);
    EXPECT(sg_initial_grid_positions(ig, matrix, needed, &needed), SG_OK);
    double sides_len[4];
    for (uint32_t k = 0; k < 4; k++) {
        EXPECT(sg_initial_grid_side(ig, k, NULL, 0, &needed), SG_OK);
        CHECK(needed >= 6 && needed % 3 == 0);
        sides_len[k] = (double)needed;
    }
    CHECK(sides_len[0] == sides_len[2] && sides_len[1] == sides_len[3]);
    EXPECT(sg_initial_grid_side(ig, 4, NULL, 0, &needed), SG_INVALID_ARGUMENT);
    EXPECT(sg_initial_grid_side(NULL, 0, NULL, 0, &needed), SG_NULL_POINTER);

    /* Connection into each pattern. */
    sg_connect_options co = sg_connect_options_default();
    CHECK(co.pattern == SG_PATTERN_M4 && co.phase == SG_PHASE_RISING);
    sg_grid *g = UNTOUCHED;
    EXPECT(sg_connect(matrix, 1, rows * cols, false, &co, &g), SG_INVALID_ARGUMENT);
    EXPECT(sg_connect(matrix, SIZE_MAX, 3, false, &co, &g), SG_INVALID_ARGUMENT);
    EXPECT(sg_connect(NULL, rows, cols, false, &co, &g), SG_NULL_POINTER);
    EXPECT(sg_connect(matrix, rows, cols, false, &co, NULL), SG_NULL_POINTER);
    co.pattern = 9;
    EXPECT(sg_connect(matrix, rows, cols, false, &co, &g), SG_INVALID_ARGUMENT);
    co.pattern = SG_PATTERN_M2;
    EXPECT(sg_connect(matrix, rows, cols - 1, true, &co, &g), SG_INVALID_ARGUMENT); /* odd ring */
    co.pattern = SG_PATTERN_M4;
    co.phase = SG_PHASE_AUTO;
    EXPECT(sg_connect(matrix, rows, cols, false, &co, &g), SG_INVALID_ARGUMENT);
    co.phase = SG_PHASE_RISING;
    double m5 = matrix[5];
    matrix[5] = -INFINITY;
    EXPECT(sg_connect(matrix, rows, cols, false, &co, &g), SG_INVALID_ARGUMENT);
    matrix[5] = m5;
    CHECK(g == UNTOUCHED);
    uint32_t patterns[4] = {SG_PATTERN_M1, SG_PATTERN_M2, SG_PATTERN_M3, SG_PATTERN_M4};
    for (int k = 0; k < 4; k++) {
        co.pattern = patterns[k];
        EXPECT(sg_connect(matrix, rows, cols, false, &co, &g), SG_OK);
        size_t cells = sg_grid_cell_count(g), nodes = sg_grid_node_count(g);
        uint32_t *c = malloc(4 * cells * sizeof(uint32_t));
        EXPECT(sg_grid_cells(g, c, 4 * cells, &needed), SG_OK);
        size_t tris = 0;
        for (size_t i = 0; i < cells; i++) tris += c[4 * i + 3] == SG_NO_NODE;
        if (k == 0) CHECK(cells == (rows - 1) * (cols - 1) && tris == 0 && nodes == rows * cols);
        if (k == 1) CHECK(nodes < rows * cols && tris > 0 && tris < cells);
        if (k >= 2) CHECK(cells == 2 * (rows - 1) * (cols - 1) && tris == cells);
        EXPECT(sg_grid_matrix_nodes(g, NULL, 0, &needed), SG_OK);
        CHECK(needed == 2 * nodes);
        CHECK(sg_grid_line_count(g) > 0);
        free(c);
        sg_grid_free(g);
    }
    free(matrix);
    free(uv);
    sg_initial_grid_free(ig);
    sg_parameterization_free(p);
    sg_surface_free(s);
}

static void test_grid_and_quality(void) {
    /* A 3 x 3 node square lattice: four unit squares around one ideal interior vertex. */
    double nodes[27];
    for (int i = 0; i < 9; i++) {
        nodes[3 * i] = i % 3;
        nodes[3 * i + 1] = i / 3;
        nodes[3 * i + 2] = 0;
    }
    uint32_t cells[16] = {0, 1, 4, 3, 1, 2, 5, 4, 3, 4, 7, 6, 4, 5, 8, 7};
    uint32_t lines[6] = {3, 4, 5, 1, 4, 7};
    sg_grid *g = UNTOUCHED;
    EXPECT(sg_grid_new(NULL, 9, cells, 4, NULL, 0, &g), SG_NULL_POINTER);
    EXPECT(sg_grid_new(nodes, 9, NULL, 4, NULL, 0, &g), SG_NULL_POINTER);
    EXPECT(sg_grid_new(nodes, 9, cells, 4, NULL, 2, &g), SG_NULL_POINTER);
    EXPECT(sg_grid_new(nodes, 9, cells, 4, lines, 2, NULL), SG_NULL_POINTER);
    EXPECT(sg_grid_new(nodes, 8, cells, 4, NULL, 0, &g), SG_INVALID_ARGUMENT); /* cell names node 8 */
    CHECK(error_contains("names node 8"));
    EXPECT(sg_grid_new(nodes, 9, cells, 4, lines, 2, &g), SG_OK);
    sg_grid_free(g);
    g = UNTOUCHED;
    EXPECT(sg_grid_new(nodes, SIZE_MAX, cells, 4, NULL, 0, &g), SG_INVALID_ARGUMENT);
    EXPECT(sg_grid_new(nodes, 9, cells, SIZE_MAX, NULL, 0, &g), SG_INVALID_ARGUMENT);
    cells[1] = SG_NO_NODE;
    EXPECT(sg_grid_new(nodes, 9, cells, 4, NULL, 0, &g), SG_INVALID_ARGUMENT);
    cells[1] = 1;
    cells[3] = 9;
    EXPECT(sg_grid_new(nodes, 9, cells, 4, NULL, 0, &g), SG_INVALID_ARGUMENT);
    cells[3] = 3;
    lines[5] = 12;
    EXPECT(sg_grid_new(nodes, 9, cells, 4, lines, 2, &g), SG_INVALID_ARGUMENT);
    lines[5] = 7;
    double y1 = nodes[4];
    nodes[4] = NAN;
    EXPECT(sg_grid_new(nodes, 9, cells, 4, lines, 2, &g), SG_INVALID_ARGUMENT);
    nodes[4] = y1;
    CHECK(g == UNTOUCHED);
    EXPECT(sg_grid_new(nodes, 9, cells, 4, lines, 2, &g), SG_OK);
    CHECK(sg_grid_node_count(g) == 9 && sg_grid_cell_count(g) == 4 && sg_grid_line_count(g) == 2);
    CHECK(sg_grid_node_count(NULL) == 0 && sg_grid_cell_count(NULL) == 0 && sg_grid_line_count(NULL) == 0);
    size_t needed = 0;
    double nodes_out[27];
    uint32_t cells_out[16], lines_out[6];
    EXPECT(sg_grid_nodes(g, nodes_out, 26, &needed), SG_BUFFER_TOO_SMALL);
    EXPECT(sg_grid_nodes(g, nodes_out, 27, &needed), SG_OK);
    CHECK(memcmp(nodes_out, nodes, sizeof nodes) == 0);
    EXPECT(sg_grid_cells(g, cells_out, 16, &needed), SG_OK);
    CHECK(memcmp(cells_out, cells, sizeof cells) == 0);
    EXPECT(sg_grid_lines(g, lines_out, 6, &needed), SG_OK);
    CHECK(memcmp(lines_out, lines, sizeof lines) == 0);
    EXPECT(sg_grid_lines(g, lines_out, 6, NULL), SG_NULL_POINTER);
    EXPECT(sg_grid_matrix_nodes(g, NULL, 0, &needed), SG_OK);
    CHECK(needed == 0);
    EXPECT(sg_grid_nodes(NULL, nodes_out, 27, &needed), SG_NULL_POINTER);

    sg_quality *q = UNTOUCHED;
    EXPECT(sg_evaluate(NULL, &q), SG_NULL_POINTER);
    EXPECT(sg_evaluate(g, NULL), SG_NULL_POINTER);
    CHECK(q == UNTOUCHED);
    EXPECT(sg_evaluate(g, &q), SG_OK);
    sg_quality_summary sum;
    EXPECT(sg_quality_get_summary(q, &sum), SG_OK);
    CHECK(sum.q_mean == 1.0 && sum.q_min == 1.0 && sum.interior_vertices == 1 &&
          sum.regular_vertices == 1 && sum.delta_mean == 0.0 && sum.quad_count == 4 &&
          sum.boundary_vertices == 8 && sum.edge_count == 12 && sum.edge_length_mean == 1.0);
    EXPECT(sg_quality_get_summary(NULL, &sum), SG_NULL_POINTER);
    EXPECT(sg_quality_get_summary(q, NULL), SG_NULL_POINTER);
    double qs[4], delta[9];
    EXPECT(sg_quality_cell_q(q, qs, 3, &needed), SG_BUFFER_TOO_SMALL);
    EXPECT(sg_quality_cell_q(q, qs, 4, &needed), SG_OK);
    CHECK(qs[0] == 1.0 && qs[3] == 1.0);
    EXPECT(sg_quality_vertex_delta(q, NULL, 0, &needed), SG_OK);
    CHECK(needed == 9);
    EXPECT(sg_quality_vertex_delta(q, delta, 9, &needed), SG_OK);
    int none = 0;
    for (int i = 0; i < 9; i++) none += isnan(delta[i]);
    CHECK(none == 8 && delta[4] == 0.0); /* NaN = no fluency index (boundary) */
    EXPECT(sg_quality_vertex_delta(NULL, delta, 9, &needed), SG_NULL_POINTER);
    sg_quality_free(q);
    sg_grid_free(g);

    /* An empty grid (zero counts, non-NULL arrays) has no statistics: NaN. */
    EXPECT(sg_grid_new(nodes, 0, cells, 0, NULL, 0, &g), SG_OK);
    EXPECT(sg_evaluate(g, &q), SG_OK);
    EXPECT(sg_quality_get_summary(q, &sum), SG_OK);
    CHECK(sum.cell_count == 0 && isnan(sum.q_mean) && isnan(sum.delta_mean) && isnan(sum.edge_length_mean));
    sg_quality_free(q);
    sg_grid_free(g);

    /* A mixed grid: two triangles and a quad. */
    double mixed_nodes[18] = {0, 0, 0, 1, 0, 0, 2, 0, 0, 0, 1, 0, 1, 1, 0, 2, 1, 0};
    uint32_t mixed_cells[12] = {0, 1, 4, SG_NO_NODE, 0, 4, 3, SG_NO_NODE, 1, 2, 5, 4};
    EXPECT(sg_grid_new(mixed_nodes, 6, mixed_cells, 3, NULL, 0, &g), SG_OK);
    EXPECT(sg_evaluate(g, &q), SG_OK);
    EXPECT(sg_quality_get_summary(q, &sum), SG_OK);
    CHECK(sum.triangle_count == 2 && sum.quad_count == 1 && fabs(sum.q_min - sqrt(3.0) / 2) < 1e-12);
    sg_quality_free(q);
    sg_grid_free(g);
}

typedef struct {
    int calls;
    int cancel_at_call; /* 1-based; 0 never */
    uint32_t last_stage;
    size_t last_iteration;
    int stages_in_order;
    int residual_ok;
} progress_log;

static bool on_progress(void *user_data, uint32_t stage, size_t iteration, double residual) {
    progress_log *log = user_data;
    log->calls++;
    if (stage < log->last_stage) log->stages_in_order = 0;
    if (stage > SG_STAGE_QUALITY) log->stages_in_order = 0;
    if (iteration == 0 ? residual != 0.0 : !(residual >= 0.0)) log->residual_ok = 0;
    log->last_stage = stage;
    log->last_iteration = iteration;
    return log->calls != log->cancel_at_call;
}

static progress_log new_log(int cancel_at_call) {
    progress_log log = {0, cancel_at_call, 0, 0, 1, 1};
    return log;
}

static void test_relax(void) {
    sg_surface *s = NULL;
    EXPECT(sg_example_surface(SG_EXAMPLE_PATCH, 24, 16, &s), SG_OK);
    sg_parameterization *p = NULL;
    EXPECT(sg_lscm(s, NULL, &p), SG_OK);
    size_t nv = sg_surface_vertex_count(s), needed = 0;
    double *uv = malloc(2 * nv * sizeof(double));
    EXPECT(sg_parameterization_uv(p, uv, 2 * nv, &needed), SG_OK);
    sg_initial_grid_options io = sg_initial_grid_options_default();
    io.n = 10;
    io.m = 6;
    sg_initial_grid *ig = NULL;
    EXPECT(sg_initial_grid_new(s, uv, nv, &io, &ig), SG_OK);
    size_t rows = sg_initial_grid_rows(ig), cols = sg_initial_grid_cols(ig), n = rows * cols;
    double *matrix = malloc(3 * n * sizeof(double));
    EXPECT(sg_initial_grid_positions(ig, matrix, 3 * n, &needed), SG_OK);
    sg_grid *g = NULL;
    EXPECT(sg_connect(matrix, rows, cols, false, NULL, &g), SG_OK);

    /* Constraints: the four sides as curves, boundary nodes on them, corners at points. */
    size_t counts[4], total = 0;
    for (uint32_t k = 0; k < 4; k++) {
        EXPECT(sg_initial_grid_side(ig, k, NULL, 0, &needed), SG_OK);
        counts[k] = needed / 3;
        total += needed;
    }
    double *curve_points = malloc(total * sizeof(double));
    size_t at = 0;
    for (uint32_t k = 0; k < 4; k++) {
        EXPECT(sg_initial_grid_side(ig, k, curve_points + at, total - at, &needed), SG_OK);
        at += needed;
    }
    size_t gn = sg_grid_node_count(g);
    CHECK(gn == n);
    uint32_t *rc = malloc(2 * gn * sizeof(uint32_t));
    EXPECT(sg_grid_matrix_nodes(g, rc, 2 * gn, &needed), SG_OK);
    uint32_t *node_curve = malloc(gn * sizeof(uint32_t));
    uint32_t point_nodes[4];
    double point_targets[12];
    size_t points = 0;
    for (size_t i = 0; i < gn; i++) {
        uint32_t r = rc[2 * i], c = rc[2 * i + 1];
        node_curve[i] = r == 0 ? 0 : r == rows - 1 ? 2 : c == 0 ? 3 : c == cols - 1 ? 1 : SG_NO_NODE;
        if ((r == 0 || r == rows - 1) && (c == 0 || c == cols - 1)) {
            point_nodes[points] = (uint32_t)i;
            memcpy(point_targets + 3 * points, matrix + 3 * (r * cols + c), 3 * sizeof(double));
            points++;
        }
    }
    CHECK(points == 4);
    sg_constraints con = {curve_points, counts, 4, node_curve, gn, point_nodes, point_targets, points};

    sg_relax_options ro = sg_relax_options_default();
    CHECK(ro.max_iterations == 10000 && ro.tolerance == 1e-4 && ro.mass == 0 && ro.time_step == 0 &&
          ro.strict.surface && ro.strict.curves && ro.strict.points);
    sg_spring_coefficients k = sg_spring_coefficients_default();
    CHECK(k.k_g == 280 && k.k_f == 280 && k.k_v == 280 && k.k_s == 3000 && k.k_c == 3000 &&
          k.k_p == 9000 && k.drag == 27 && k.f_g == 0.8 && k.k_fair == 100);
    CHECK(memcmp(&k, &ro.coefficients, sizeof k) == 0);
    ro.max_iterations = 60;

    sg_grid *out = UNTOUCHED;
    sg_relax_report rep = {12345, 0, false, 0, 0, false};
    EXPECT(sg_relax(NULL, g, &con, &ro, NULL, NULL, &out, &rep), SG_NULL_POINTER);
    EXPECT(sg_relax(s, NULL, &con, &ro, NULL, NULL, &out, &rep), SG_NULL_POINTER);
    EXPECT(sg_relax(s, g, &con, &ro, NULL, NULL, NULL, &rep), SG_NULL_POINTER);
    /* Inconsistent counts and indices in the constraints. */
    con.node_curve_count = gn - 1;
    EXPECT(sg_relax(s, g, &con, &ro, NULL, NULL, &out, &rep), SG_INVALID_ARGUMENT);
    con.node_curve_count = gn;
    node_curve[5] = 9;
    EXPECT(sg_relax(s, g, &con, &ro, NULL, NULL, &out, &rep), SG_INVALID_ARGUMENT);
    CHECK(error_contains("curve 9"));
    node_curve[5] = 0;
    counts[1] = 1;
    EXPECT(sg_relax(s, g, &con, &ro, NULL, NULL, &out, &rep), SG_INVALID_ARGUMENT);
    counts[1] = counts[3];
    uint32_t pn = point_nodes[2];
    point_nodes[2] = (uint32_t)gn;
    EXPECT(sg_relax(s, g, &con, &ro, NULL, NULL, &out, &rep), SG_INVALID_ARGUMENT);
    point_nodes[2] = pn;
    double pt = point_targets[4];
    point_targets[4] = NAN;
    EXPECT(sg_relax(s, g, &con, &ro, NULL, NULL, &out, &rep), SG_INVALID_ARGUMENT);
    point_targets[4] = pt;
    double cp = curve_points[2];
    curve_points[2] = INFINITY;
    EXPECT(sg_relax(s, g, &con, &ro, NULL, NULL, &out, &rep), SG_INVALID_ARGUMENT);
    curve_points[2] = cp;
    con.curve_points = NULL;
    EXPECT(sg_relax(s, g, &con, &ro, NULL, NULL, &out, &rep), SG_NULL_POINTER);
    con.curve_points = curve_points;
    /* Options out of range. */
    ro.coefficients.k_g = NAN;
    EXPECT(sg_relax(s, g, &con, &ro, NULL, NULL, &out, &rep), SG_INVALID_ARGUMENT);
    ro.coefficients.k_g = 280;
    ro.mass = -1;
    EXPECT(sg_relax(s, g, &con, &ro, NULL, NULL, &out, &rep), SG_INVALID_ARGUMENT);
    ro.mass = 0;
    CHECK(out == UNTOUCHED && rep.iterations == 12345);

    /* Cancel at the first call (stage start) and at a later step. */
    progress_log log = new_log(1);
    EXPECT(sg_relax(s, g, &con, &ro, on_progress, &log, &out, &rep), SG_CANCELLED);
    CHECK(log.calls == 1 && log.last_stage == SG_STAGE_RELAXATION && log.last_iteration == 0);
    log = new_log(6);
    EXPECT(sg_relax(s, g, &con, &ro, on_progress, &log, &out, &rep), SG_CANCELLED);
    CHECK(log.calls == 6 && log.last_iteration == 5 && log.residual_ok);
    CHECK(out == UNTOUCHED && rep.iterations == 12345);

    log = new_log(0);
    EXPECT(sg_relax(s, g, &con, &ro, on_progress, &log, &out, &rep), SG_OK);
    CHECK(out != UNTOUCHED && rep.iterations >= 1 && rep.iterations <= 60);
    CHECK((size_t)log.calls == rep.iterations + 1 && rep.mass > 0 && rep.time_step > 0);
    CHECK(rep.converged == (rep.residual < ro.tolerance));
    CHECK(sg_grid_node_count(out) == gn && sg_grid_cell_count(out) == sg_grid_cell_count(g));
    /* Corners stay on their points; the input grid is unchanged. */
    double *relaxed = malloc(3 * gn * sizeof(double));
    EXPECT(sg_grid_nodes(out, relaxed, 3 * gn, &needed), SG_OK);
    CHECK(memcmp(relaxed + 3 * point_nodes[0], point_targets, 3 * sizeof(double)) == 0);
    double *before = malloc(3 * gn * sizeof(double));
    EXPECT(sg_grid_nodes(g, before, 3 * gn, &needed), SG_OK);
    CHECK(memcmp(before, matrix, 3 * gn * sizeof(double)) == 0);
    sg_quality *q0 = NULL, *q1 = NULL;
    sg_quality_summary s0, s1;
    EXPECT(sg_evaluate(g, &q0), SG_OK);
    EXPECT(sg_evaluate(out, &q1), SG_OK);
    EXPECT(sg_quality_get_summary(q0, &s0), SG_OK);
    EXPECT(sg_quality_get_summary(q1, &s1), SG_OK);
    CHECK(s1.q_mean > s0.q_mean && s1.singular_vertices == 0);
    sg_quality_free(q0);
    sg_quality_free(q1);
    sg_grid_free(out);

    /* No constraints, no report, no callback. */
    out = NULL;
    EXPECT(sg_relax(s, g, NULL, &ro, NULL, NULL, &out, NULL), SG_OK);
    CHECK(out != NULL);
    sg_grid_free(out);

    /* A grid that breaks the invariants (a cell repeating a node). */
    double tri_nodes[9] = {0, 0, 9, 3, 0, 9, 1, 2, 9};
    uint32_t bad_cells[4] = {0, 1, 1, SG_NO_NODE};
    sg_grid *bad = NULL;
    EXPECT(sg_grid_new(tri_nodes, 3, bad_cells, 1, NULL, 0, &bad), SG_OK);
    out = UNTOUCHED;
    EXPECT(sg_relax(s, bad, NULL, NULL, NULL, NULL, &out, NULL), SG_INVALID_ARGUMENT);
    CHECK(error_contains("repeats node") && out == UNTOUCHED);
    sg_grid_free(bad);

    free(before);
    free(relaxed);
    free(node_curve);
    free(rc);
    free(curve_points);
    sg_grid_free(g);
    free(matrix);
    free(uv);
    sg_initial_grid_free(ig);
    sg_parameterization_free(p);
    sg_surface_free(s);
}

static uint64_t bits(double x) {
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

/* Copies everything out of a result; the caller frees the arrays. */
typedef struct {
    double *nodes, *q, *delta;
    uint32_t *cells;
    size_t node_count, cell_count;
    sg_quality_summary summary;
    sg_generate_report report;
} result_copy;

static result_copy copy_result(const sg_grid_result *r) {
    result_copy c;
    size_t needed = 0;
    c.node_count = sg_grid_result_node_count(r);
    c.cell_count = sg_grid_result_cell_count(r);
    c.nodes = malloc(3 * c.node_count * sizeof(double));
    c.cells = malloc(4 * c.cell_count * sizeof(uint32_t));
    c.q = malloc(c.cell_count * sizeof(double));
    c.delta = malloc(c.node_count * sizeof(double));
    CHECK(sg_grid_result_nodes(r, c.nodes, 3 * c.node_count, &needed) == SG_OK);
    CHECK(sg_grid_result_cells(r, c.cells, 4 * c.cell_count, &needed) == SG_OK);
    CHECK(sg_grid_result_cell_q(r, c.q, c.cell_count, &needed) == SG_OK);
    CHECK(sg_grid_result_vertex_delta(r, c.delta, c.node_count, &needed) == SG_OK);
    CHECK(sg_grid_result_get_summary(r, &c.summary) == SG_OK);
    CHECK(sg_grid_result_get_report(r, &c.report) == SG_OK);
    return c;
}

static void copy_free(result_copy *c) {
    free(c->nodes);
    free(c->cells);
    free(c->q);
    free(c->delta);
}

static int copies_equal(const result_copy *a, const result_copy *b) {
    return a->node_count == b->node_count && a->cell_count == b->cell_count &&
           memcmp(a->nodes, b->nodes, 3 * a->node_count * sizeof(double)) == 0 &&
           memcmp(a->cells, b->cells, 4 * a->cell_count * sizeof(uint32_t)) == 0 &&
           memcmp(a->q, b->q, a->cell_count * sizeof(double)) == 0 &&
           memcmp(a->delta, b->delta, a->node_count * sizeof(double)) == 0;
}

/* Must match ffi/src/tests/c_dump.rs: the patch at 30 x 20, edge length 3, other defaults. */
static void dump_generate(const char *path) {
    sg_surface *s = NULL;
    EXPECT(sg_example_surface(SG_EXAMPLE_PATCH, 30, 20, &s), SG_OK);
    sg_generate_options o = sg_generate_options_default();
    o.size = SG_SIZE_EDGE_LENGTH;
    o.edge_length = 3.0;
    sg_grid_result *r = NULL;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    result_copy c = copy_result(r);
    FILE *f = fopen(path, "w");
    CHECK(f != NULL);
    if (f) {
        fprintf(f, "nodes %zu\n", c.node_count);
        for (size_t i = 0; i < c.node_count; i++)
            fprintf(f, "%016llx %016llx %016llx\n", (unsigned long long)bits(c.nodes[3 * i]),
                    (unsigned long long)bits(c.nodes[3 * i + 1]),
                    (unsigned long long)bits(c.nodes[3 * i + 2]));
        fprintf(f, "cells %zu\n", c.cell_count);
        for (size_t i = 0; i < c.cell_count; i++)
            fprintf(f, "%u %u %u %u\n", c.cells[4 * i], c.cells[4 * i + 1], c.cells[4 * i + 2],
                    c.cells[4 * i + 3]);
        fprintf(f, "q %zu\n", c.cell_count);
        for (size_t i = 0; i < c.cell_count; i++)
            fprintf(f, "%016llx\n", (unsigned long long)bits(c.q[i]));
        fprintf(f, "delta %zu\n", c.node_count);
        for (size_t i = 0; i < c.node_count; i++) {
            if (isnan(c.delta[i]))
                fprintf(f, "none\n");
            else
                fprintf(f, "%016llx\n", (unsigned long long)bits(c.delta[i]));
        }
        fprintf(f, "summary %016llx %016llx %016llx %016llx %zu\n",
                (unsigned long long)bits(c.summary.q_mean),
                (unsigned long long)bits(c.summary.q_std),
                (unsigned long long)bits(c.summary.delta_mean),
                (unsigned long long)bits(c.summary.edge_length_mean), c.summary.singular_vertices);
        fprintf(f, "iterations %zu %016llx %zu %016llx\n", c.report.node_adjustment.iterations,
                (unsigned long long)bits(c.report.node_adjustment.residual),
                c.report.relaxation.iterations,
                (unsigned long long)bits(c.report.relaxation.residual));
        fclose(f);
    }
    copy_free(&c);
    sg_grid_result_free(r);
    sg_surface_free(s);
}

typedef struct {
    const sg_surface *surface;
    result_copy copy;
    sg_status status;
    int error_isolated;
} thread_job;

static void *run_job(void *arg) {
    thread_job *job = arg;
    /* An error on this thread must not show on the other. */
    sg_surface_new(NULL, 0, NULL, 0, NULL);
    sg_generate_options o = sg_generate_options_default();
    o.size = SG_SIZE_EDGE_LENGTH;
    o.edge_length = 4.0;
    sg_grid_result *r = NULL;
    job->status = sg_generate(job->surface, &o, NULL, NULL, &r);
    if (job->status == SG_OK) {
        job->copy = copy_result(r);
        sg_grid_result_free(r);
    }
    job->error_isolated = error_contains("out is NULL");
    return NULL;
}

/* The solver choice: an unknown value is refused naming the field; the projective solver
 * runs the patch example end to end and reports how each relaxation ended. */
static void test_solver(void) {
    sg_relax_options ro = sg_relax_options_default();
    CHECK(ro.solver == SG_SOLVER_MULTILEVEL);
    sg_surface *s = NULL;
    EXPECT(sg_example_surface(SG_EXAMPLE_PATCH, 30, 20, &s), SG_OK);
    sg_generate_options o = sg_generate_options_default();
    CHECK(o.node_adjustment.solver == SG_SOLVER_VERLET && o.relaxation.solver == SG_SOLVER_MULTILEVEL);
    o.n = 8;
    o.m = 6;
    sg_grid_result *r = UNTOUCHED;
    sg_generate_options bad = o;
    bad.relaxation.solver = 3;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(error_contains("relaxation.solver") && error_contains("SG_SOLVER_PROJECTIVE"));
    bad = o;
    bad.node_adjustment.solver = UINT32_MAX;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(error_contains("node_adjustment.solver"));
    CHECK(r == UNTOUCHED);

    sg_generate_report verlet, projective;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    EXPECT(sg_grid_result_get_report(r, &verlet), SG_OK);
    sg_grid_result_free(r);
    o.node_adjustment.solver = SG_SOLVER_PROJECTIVE;
    o.relaxation.solver = SG_SOLVER_PROJECTIVE;
    r = UNTOUCHED;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    CHECK(r != UNTOUCHED && r != NULL);
    EXPECT(sg_grid_result_get_report(r, &projective), SG_OK);
    CHECK(projective.relaxation.iterations > 0 && projective.node_adjustment.iterations > 0);
    CHECK(isfinite(projective.relaxation.residual));
    /* The report is consistent: a run that stopped on its residual did not hit the guard. */
    CHECK(!(projective.relaxation.converged && projective.relaxation.hit_step_limit));
    CHECK(!(verlet.relaxation.converged && verlet.relaxation.hit_step_limit));
    /* The choice reached the library: the two solvers take different step counts. */
    CHECK(projective.node_adjustment.iterations != verlet.node_adjustment.iterations ||
          projective.relaxation.iterations != verlet.relaxation.iterations);
    sg_grid_result_free(r);
    sg_surface_free(s);
}

static void test_generate(void) {
    sg_surface *s = NULL;
    EXPECT(sg_example_surface(SG_EXAMPLE_PATCH, 30, 20, &s), SG_OK);
    sg_generate_options o = sg_generate_options_default();
    CHECK(o.size == SG_SIZE_COUNTS && o.n == 20 && o.m == 20 && o.pattern == SG_PATTERN_M4 &&
          o.phase == SG_PHASE_AUTO && o.line_pair == SG_LINE_PAIR_AUTO && o.rho == 0.1 &&
          !o.corners.given && !o.lscm.pins_given && o.node_adjustment.max_iterations == 100 &&
          o.relaxation.max_iterations == 10000 && o.lines == SG_LINES_BLENDED && !o.size_control);
    o.n = 8;
    o.m = 6;
    sg_grid_result *r = UNTOUCHED;
    EXPECT(sg_generate(NULL, &o, NULL, NULL, &r), SG_NULL_POINTER);
    EXPECT(sg_generate(s, &o, NULL, NULL, NULL), SG_NULL_POINTER);
    sg_generate_options bad = o;
    bad.size = 5;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad = o;
    bad.n = 0;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad.n = 6000;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad = o;
    bad.size = SG_SIZE_EDGE_LENGTH;
    bad.edge_length = NAN;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad.edge_length = -1;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad = o;
    bad.pattern = 0;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad = o;
    bad.phase = 3;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad = o;
    bad.line_pair = 3;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad = o;
    bad.rho = 0.3;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad = o;
    bad.lines = 7;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(error_contains("SG_LINES_STRAIGHT"));
    bad = o;
    bad.corners.given = true;
    bad.corners.vertices[0] = 0;
    bad.corners.vertices[1] = 30;
    bad.corners.vertices[2] = 40; /* interior */
    bad.corners.vertices[3] = 600;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad = o;
    bad.relaxation.coefficients.drag = -INFINITY;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad = o;
    bad.lscm.pins_given = true;
    bad.lscm.pins[0] = bad.lscm.pins[1] = 3;
    EXPECT(sg_generate(s, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED);

    /* Cancel at the first call and at a later relaxation step. */
    progress_log log = new_log(1);
    EXPECT(sg_generate(s, &o, on_progress, &log, &r), SG_CANCELLED);
    CHECK(log.calls == 1 && log.last_stage == SG_STAGE_PARAMETERIZATION && r == UNTOUCHED);
    log = new_log(0);
    EXPECT(sg_generate(s, &o, on_progress, &log, &r), SG_OK);
    int total_calls = log.calls;
    CHECK(log.stages_in_order && log.residual_ok && log.last_stage == SG_STAGE_QUALITY);
    sg_grid_result_free(r);
    log = new_log(total_calls - 3); /* inside the final relaxation */
    r = UNTOUCHED;
    EXPECT(sg_generate(s, &o, on_progress, &log, &r), SG_CANCELLED);
    CHECK(log.last_stage == SG_STAGE_RELAXATION && log.last_iteration > 1 && r == UNTOUCHED);
    CHECK(error_contains("cancelled"));

    /* Size control and straight lines run too, on the same node count. */
    {
        sg_generate_options sc = o;
        sc.size_control = true;
        sc.lines = SG_LINES_STRAIGHT;
        sg_grid_result *rs = NULL;
        EXPECT(sg_generate(s, &sc, NULL, NULL, &rs), SG_OK);
        CHECK(sg_grid_result_node_count(rs) == 8 * 10);
        sg_grid_result_free(rs);
    }

    /* A full run and its getters. */
    o.pattern = SG_PATTERN_M1;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    size_t nodes = sg_grid_result_node_count(r), cells = sg_grid_result_cell_count(r), needed = 0;
    CHECK(nodes == 8 * 10 && cells == 7 * 9);
    CHECK(sg_grid_result_node_count(NULL) == 0 && sg_grid_result_cell_count(NULL) == 0);
    double *buf = malloc(3 * nodes * sizeof(double));
    uint32_t *ibuf = malloc(4 * cells * sizeof(uint32_t));
    buf[0] = 42;
    EXPECT(sg_grid_result_nodes(r, buf, 3 * nodes - 1, &needed), SG_BUFFER_TOO_SMALL);
    CHECK(buf[0] == 42 && needed == 3 * nodes);
    EXPECT(sg_grid_result_nodes(NULL, buf, 3 * nodes, &needed), SG_NULL_POINTER);
    EXPECT(sg_grid_result_nodes(r, buf, 3 * nodes, NULL), SG_NULL_POINTER);
    EXPECT(sg_grid_result_cells(r, ibuf, 4 * cells - 1, &needed), SG_BUFFER_TOO_SMALL);
    EXPECT(sg_grid_result_cells(r, ibuf, 4 * cells, &needed), SG_OK);
    CHECK(ibuf[3] != SG_NO_NODE);
    EXPECT(sg_grid_result_cell_q(r, buf, cells - 1, &needed), SG_BUFFER_TOO_SMALL);
    EXPECT(sg_grid_result_cell_q(r, NULL, 0, &needed), SG_OK);
    CHECK(needed == cells);
    EXPECT(sg_grid_result_vertex_delta(r, buf, nodes - 1, &needed), SG_BUFFER_TOO_SMALL);
    EXPECT(sg_grid_result_vertex_delta(r, buf, nodes, &needed), SG_OK);
    size_t with_delta = 0;
    for (size_t i = 0; i < nodes; i++) with_delta += !isnan(buf[i]);
    EXPECT(sg_grid_result_lines(r, NULL, 0, &needed), SG_OK);
    CHECK(needed == 3 * 2 * 6 * 8);
    EXPECT(sg_grid_result_lines(r, ibuf, 2, &needed), SG_BUFFER_TOO_SMALL);
    sg_quality_summary sum;
    EXPECT(sg_grid_result_get_summary(r, &sum), SG_OK);
    CHECK(sum.regular_vertices == with_delta && sum.quad_count == cells && sum.q_mean > 0.9 &&
          sum.singular_vertices == 0);
    EXPECT(sg_grid_result_get_summary(r, NULL), SG_NULL_POINTER);
    EXPECT(sg_grid_result_get_summary(NULL, &sum), SG_NULL_POINTER);
    sg_generate_report rep;
    EXPECT(sg_grid_result_get_report(r, &rep), SG_OK);
    CHECK(rep.n == 8 && rep.m == 6 && rep.pattern == SG_PATTERN_M1 &&
          (rep.line_pair == SG_LINE_PAIR_FIRST || rep.line_pair == SG_LINE_PAIR_SECOND) &&
          (rep.phase == SG_PHASE_RISING || rep.phase == SG_PHASE_FALLING) &&
          rep.node_adjustment.iterations >= 1 && rep.node_adjustment.iterations <= 100 &&
          rep.relaxation.iterations >= 1 && rep.relaxation.iterations <= 300 &&
          rep.lscm_angle_distortion >= 0);
    EXPECT(sg_grid_result_get_report(NULL, &rep), SG_NULL_POINTER);
    /* The result's grid evaluates to the same numbers. */
    sg_grid *g = UNTOUCHED;
    EXPECT(sg_grid_result_grid(NULL, &g), SG_NULL_POINTER);
    EXPECT(sg_grid_result_grid(r, NULL), SG_NULL_POINTER);
    EXPECT(sg_grid_result_grid(r, &g), SG_OK);
    sg_quality *q = NULL;
    sg_quality_summary sum2;
    EXPECT(sg_evaluate(g, &q), SG_OK);
    EXPECT(sg_quality_get_summary(q, &sum2), SG_OK);
    CHECK(memcmp(&sum, &sum2, sizeof sum) == 0);
    EXPECT(sg_grid_matrix_nodes(g, NULL, 0, &needed), SG_OK);
    CHECK(needed == 2 * nodes);
    sg_quality_free(q);
    sg_grid_free(g);
    free(buf);
    free(ibuf);
    sg_grid_result_free(r);

    /* The same surface from arrays gives the same result, bit for bit. */
    size_t np = 0, nt = 0;
    EXPECT(sg_surface_positions(s, NULL, 0, &np), SG_OK);
    EXPECT(sg_surface_triangles(s, NULL, 0, &nt), SG_OK);
    double *positions = malloc(np * sizeof(double));
    uint32_t *triangles = malloc(nt * sizeof(uint32_t));
    EXPECT(sg_surface_positions(s, positions, np, &np), SG_OK);
    EXPECT(sg_surface_triangles(s, triangles, nt, &nt), SG_OK);
    sg_surface *s2 = NULL;
    EXPECT(sg_surface_new(positions, np / 3, triangles, nt / 3, &s2), SG_OK);
    free(positions);
    free(triangles);
    o = sg_generate_options_default();
    o.size = SG_SIZE_EDGE_LENGTH;
    o.edge_length = 4.0;
    sg_grid_result *r1 = NULL, *r2 = NULL;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r1), SG_OK);
    EXPECT(sg_generate(s2, &o, NULL, NULL, &r2), SG_OK);
    result_copy c1 = copy_result(r1), c2 = copy_result(r2);
    CHECK(copies_equal(&c1, &c2));
    sg_grid_result_free(r1);
    sg_grid_result_free(r2);
    sg_surface_free(s2);

    /* Two threads share one surface; their errors stay their own. */
    sg_surface_new(NULL, 0, NULL, 0, &s2); /* main thread's last error: "positions is NULL" */
    thread_job jobs[2] = {{s, {0}, SG_FAILED, 0}, {s, {0}, SG_FAILED, 0}};
    pthread_t threads[2];
    for (int i = 0; i < 2; i++) CHECK(pthread_create(&threads[i], NULL, run_job, &jobs[i]) == 0);
    for (int i = 0; i < 2; i++) CHECK(pthread_join(threads[i], NULL) == 0);
    CHECK(error_contains("positions is NULL"));
    for (int i = 0; i < 2; i++) {
        CHECK(jobs[i].status == SG_OK && jobs[i].error_isolated);
        if (jobs[i].status == SG_OK) {
            CHECK(copies_equal(&jobs[i].copy, &c1));
            copy_free(&jobs[i].copy);
        }
    }
    copy_free(&c1);
    copy_free(&c2);
    sg_surface_free(s);
}

/* ABI 2: rings, trims, anchors, the filtering kernel. */
static bool cancel_at_filtering(void *user_data, uint32_t stage, size_t iteration, double residual) {
    (void)iteration;
    (void)residual;
    int *seen = user_data;
    if (stage == SG_STAGE_FILTERING) {
        (*seen)++;
        return false;
    }
    return true;
}

static void test_rings_trims_anchors(void) {
    /* The Sun Valley ring. */
    sg_surface *s = UNTOUCHED;
    EXPECT(sg_example_surface(SG_EXAMPLE_SUNVALLEY, 80, 20, &s), SG_OK);
    CHECK(sg_surface_boundary_loop_count(s) == 2);
    sg_generate_options o = sg_generate_options_default();
    o.size = SG_SIZE_EDGE_LENGTH;
    o.edge_length = 5.0;
    sg_grid_result *r = UNTOUCHED;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    sg_generate_report rep;
    sg_quality_summary q;
    EXPECT(sg_grid_result_get_report(r, &rep), SG_OK);
    EXPECT(sg_grid_result_get_summary(r, &q), SG_OK);
    CHECK(rep.topology == SG_TOPOLOGY_RING);
    CHECK(q.q_mean > 0.98 && q.singular_vertices == 0);
    sg_grid_result_free(r);
    o.ring_grid_edge = -1.0;
    r = UNTOUCHED;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("ring_grid_edge"));
    sg_surface_free(s);

    /* Seven boundary curves grouped into four sides; three-sided by detection. */
    EXPECT(sg_example_surface(SG_EXAMPLE_SEVEN_SIDED, 0, 0, &s), SG_OK);
    o = sg_generate_options_default();
    CHECK(o.sides.counts[0] == 0 && o.sides.first == 0);
    o.size = SG_SIZE_EDGE_LENGTH;
    o.edge_length = 3.0;
    o.sides.counts[0] = 2;
    o.sides.counts[1] = 1;
    o.sides.counts[2] = 2;
    o.sides.counts[3] = 2;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    EXPECT(sg_grid_result_get_summary(r, &q), SG_OK);
    CHECK(q.q_mean > 0.97);
    sg_grid_result_free(r);
    o.sides.counts[3] = 3;
    r = UNTOUCHED;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("adding up to 7"));
    sg_surface_free(s);
    EXPECT(sg_example_surface(SG_EXAMPLE_THREE_SIDED, 40, 0, &s), SG_OK);
    o = sg_generate_options_default();
    o.size = SG_SIZE_EDGE_LENGTH;
    o.edge_length = 3.0;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    EXPECT(sg_grid_result_get_report(r, &rep), SG_OK);
    EXPECT(sg_grid_result_get_summary(r, &q), SG_OK);
    CHECK(rep.topology == SG_TOPOLOGY_THREE_SIDED && q.q_mean > 0.98 && q.singular_vertices == 0);
    sg_example_info info;
    EXPECT(sg_example_get_info(SG_EXAMPLE_THREE_SIDED, 0, 0, &info), SG_OK);
    CHECK(info.corners[0] == SG_NO_NODE);
    sg_grid_result_free(r);
    sg_surface_free(s);

    /* A 12 x 8 plate with a round hole of radius 2 at (6, 4) and an anchor. */
    mesh m = square_mesh(24, 16);
    for (size_t v = 0; v < m.vertex_count; v++) {
        m.positions[3 * v] *= 0.5;
        m.positions[3 * v + 1] *= 0.5;
    }
    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, m.triangle_count, &s), SG_OK);
    enum { K = 48 };
    double circle[3 * K];
    for (int k = 0; k < K; k++) {
        double a = 2.0 * 3.14159265358979 * k / K;
        double x = 6.0 + 2.0 * cos(a), y = 4.0 + 2.0 * sin(a);
        circle[3 * k] = x;
        circle[3 * k + 1] = y;
        circle[3 * k + 2] = 0.05 * sin(0.7 * 2 * x) * cos(0.5 * 2 * y);
    }
    uint32_t sizes[1] = {K};
    uint32_t kinds[1] = {SG_TRIM_HOLE};
    double anchor[3] = {2.02, 2.03, 0.05 * sin(0.7 * 4.04) * cos(0.5 * 4.06)};
    sg_grid_inputs in = sg_grid_inputs_default();
    CHECK(in.trim_loop_count == 0 && in.anchor_count == 0 && in.tolerance == 0.0);
    in.trim_points = circle;
    in.trim_point_count = K;
    in.trim_loop_sizes = sizes;
    in.trim_kinds = kinds;
    in.trim_loop_count = 1;
    in.anchor_points = anchor;
    in.anchor_count = 1;
    o = sg_generate_options_default();
    o.size = SG_SIZE_EDGE_LENGTH;
    o.edge_length = 0.5;
    EXPECT(sg_generate_with(s, &o, &in, NULL, NULL, &r), SG_OK);
    size_t n = sg_grid_result_node_count(r), needed = 0;
    double *nodes = malloc(3 * n * sizeof(double));
    EXPECT(sg_grid_result_nodes(r, nodes, 3 * n, &needed), SG_OK);
    int inside = 0, anchored = 0;
    for (size_t i = 0; i < n; i++) {
        double dx = nodes[3 * i] - 6.0, dy = nodes[3 * i + 1] - 4.0;
        if (sqrt(dx * dx + dy * dy) < 2.0 - 0.01) inside++;
        double ax = nodes[3 * i] - anchor[0], ay = nodes[3 * i + 1] - anchor[1];
        if (sqrt(ax * ax + ay * ay) < 1e-3) anchored++;
    }
    CHECK(inside == 0);
    CHECK(anchored == 1);
    EXPECT(sg_grid_result_get_summary(r, &q), SG_OK);
    CHECK(q.q_min > 0.3 && q.q_mean > 0.95);
    free(nodes);
    sg_grid_result_free(r);
    /* NULL inputs are the same as none. */
    EXPECT(sg_generate_with(s, &o, NULL, NULL, NULL, &r), SG_OK);
    CHECK(sg_grid_result_cell_count(r) > 0);
    sg_grid_result_free(r);
    /* Cancel at the filtering stage. */
    int seen = 0;
    r = UNTOUCHED;
    EXPECT(sg_generate_with(s, &o, &in, cancel_at_filtering, &seen, &r), SG_CANCELLED);
    CHECK(seen == 1 && r == UNTOUCHED);

    /* Every input error, *out untouched. */
    sg_grid_inputs bad = in;
    bad.trim_points = NULL;
    EXPECT(sg_generate_with(s, &o, &bad, NULL, NULL, &r), SG_NULL_POINTER);
    bad = in;
    bad.trim_loop_sizes = NULL;
    EXPECT(sg_generate_with(s, &o, &bad, NULL, NULL, &r), SG_NULL_POINTER);
    bad = in;
    bad.anchor_points = NULL;
    EXPECT(sg_generate_with(s, &o, &bad, NULL, NULL, &r), SG_NULL_POINTER);
    bad = in;
    bad.trim_point_count = K - 1;
    EXPECT(sg_generate_with(s, &o, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(error_contains("add up"));
    uint32_t tiny[2] = {2, K - 2};
    bad = in;
    bad.trim_loop_sizes = tiny;
    bad.trim_loop_count = 2;
    bad.trim_kinds = NULL;
    EXPECT(sg_generate_with(s, &o, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(error_contains("at least 3"));
    uint32_t odd_kind[1] = {7};
    bad = in;
    bad.trim_kinds = odd_kind;
    EXPECT(sg_generate_with(s, &o, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(error_contains("kind 7"));
    double saved = circle[4];
    circle[4] = NAN;
    EXPECT(sg_generate_with(s, &o, &in, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    circle[4] = INFINITY;
    EXPECT(sg_generate_with(s, &o, &in, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    circle[4] = saved + 5.0;
    EXPECT(sg_generate_with(s, &o, &in, NULL, NULL, &r), SG_INVALID_GEOMETRY);
    CHECK(error_contains("leaves the surface"));
    circle[4] = saved;
    /* A figure eight: swap two opposite points. */
    double eight[3 * 4] = {4, 2, 0, 8, 6, 0, 8, 2, 0, 4, 6, 0};
    uint32_t four[1] = {4};
    bad = in;
    bad.trim_points = eight;
    bad.trim_point_count = 4;
    bad.trim_loop_sizes = four;
    bad.tolerance = 1.0;
    EXPECT(sg_generate_with(s, &o, &bad, NULL, NULL, &r), SG_INVALID_GEOMETRY);
    CHECK(error_contains("cross"));
    bad = in;
    bad.tolerance = -1.0;
    EXPECT(sg_generate_with(s, &o, &bad, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    bad = in;
    double far[3] = {2, 2, 40};
    bad.anchor_points = far;
    EXPECT(sg_generate_with(s, &o, &bad, NULL, NULL, &r), SG_INVALID_GEOMETRY);
    CHECK(error_contains("from the surface"));
    /* An outline that keeps everything but a sliver: nothing wrong. A hole over everything. */
    double all[3 * 4] = {-1, -1, 0, 13, -1, 0, 13, 9, 0, -1, 9, 0};
    bad = in;
    bad.trim_points = all;
    bad.trim_point_count = 4;
    bad.trim_loop_sizes = four;
    bad.tolerance = 10.0;
    EXPECT(sg_generate_with(s, &o, &bad, NULL, NULL, &r), SG_INVALID_GEOMETRY);
    CHECK(error_contains("cells were removed"));
    CHECK(r == UNTOUCHED);
    EXPECT(sg_generate_with(NULL, &o, &in, NULL, NULL, &r), SG_NULL_POINTER);
    EXPECT(sg_generate_with(s, &o, &in, NULL, NULL, NULL), SG_NULL_POINTER);
    sg_surface_free(s);
    mesh_free(&m);

    /* The filtering kernel in its own plane: 4 x 4 unit quads, a square hole over the middle
     * four cells' centre region. */
    double gn[3 * 25];
    double uv[2 * 25];
    for (int j = 0; j < 5; j++) {
        for (int i = 0; i < 5; i++) {
            int v = 5 * j + i;
            gn[3 * v] = i;
            gn[3 * v + 1] = j;
            gn[3 * v + 2] = 0;
            uv[2 * v] = i;
            uv[2 * v + 1] = j;
        }
    }
    uint32_t cells[4 * 16];
    for (int j = 0; j < 4; j++) {
        for (int i = 0; i < 4; i++) {
            uint32_t a = 5 * j + i;
            uint32_t c[4] = {a, a + 1, a + 6, a + 5};
            memcpy(cells + 4 * (4 * j + i), c, sizeof c);
        }
    }
    sg_grid *g = NULL;
    EXPECT(sg_grid_new(gn, 25, cells, 16, NULL, 0, &g), SG_OK);
    /* The hole covers cells (1,1), (2,1), (1,2), (2,2) wholly: [1, 3] x [1, 3], a bit more. */
    double hole[2 * 4] = {0.9, 0.9, 3.1, 0.9, 3.1, 3.1, 0.9, 3.1};
    sg_filter_result *fr = UNTOUCHED;
    EXPECT(sg_filter(g, uv, 25, hole, 4, four, NULL, 1, 0.0, NULL, &fr), SG_OK);
    sg_grid *kept = NULL;
    EXPECT(sg_filter_result_grid(fr, &kept), SG_OK);
    CHECK(sg_grid_cell_count(kept) == 12);
    CHECK(sg_grid_node_count(kept) == 25 - 1);
    uint32_t origin[25], loops[25];
    EXPECT(sg_filter_result_node_origin(fr, NULL, 0, &needed), SG_OK);
    CHECK(needed == 24);
    EXPECT(sg_filter_result_node_origin(fr, origin, 3, &needed), SG_BUFFER_TOO_SMALL);
    EXPECT(sg_filter_result_node_origin(fr, origin, 25, &needed), SG_OK);
    CHECK(origin[0] == 0 && origin[12] == 13); /* node 12, the centre, is gone */
    EXPECT(sg_filter_result_trim_loops(fr, loops, 25, &needed), SG_OK);
    int on_trim = 0;
    for (size_t i = 0; i < needed; i++) on_trim += loops[i] == 0;
    CHECK(on_trim == 8);
    CHECK(loops[0] == SG_NO_NODE);
    double ratios[16];
    EXPECT(sg_filter_result_ratios(fr, ratios, 16, &needed), SG_OK);
    CHECK(needed == 16 && fabs(ratios[0] - 99.0) < 1e-9 && ratios[5] == 0.0);
    sg_grid_free(kept);
    sg_filter_result_free(fr);
    /* No loops keeps everything. */
    EXPECT(sg_filter(g, uv, 25, NULL, 0, NULL, NULL, 0, 0.0, NULL, &fr), SG_OK);
    EXPECT(sg_filter_result_grid(fr, &kept), SG_OK);
    CHECK(sg_grid_cell_count(kept) == 16 && sg_grid_node_count(kept) == 25);
    sg_grid_free(kept);
    sg_filter_result_free(fr);
    fr = UNTOUCHED;
    EXPECT(sg_filter(g, uv, 25, NULL, 4, four, NULL, 1, 0.0, NULL, &fr), SG_NULL_POINTER);
    EXPECT(sg_filter(g, uv, 25, hole, 4, NULL, NULL, 1, 0.0, NULL, &fr), SG_NULL_POINTER);
    EXPECT(sg_filter(NULL, uv, 25, hole, 4, four, NULL, 1, 0.0, NULL, &fr), SG_NULL_POINTER);
    EXPECT(sg_filter(g, NULL, 25, hole, 4, four, NULL, 1, 0.0, NULL, &fr), SG_NULL_POINTER);
    EXPECT(sg_filter(g, uv, 24, hole, 4, four, NULL, 1, 0.0, NULL, &fr), SG_INVALID_ARGUMENT);
    CHECK(error_contains("node_count"));
    EXPECT(sg_filter(g, uv, 25, hole, 3, four, NULL, 1, 0.0, NULL, &fr), SG_INVALID_ARGUMENT);
    EXPECT(sg_filter(g, uv, 25, hole, 4, four, NULL, 1, -2.0, NULL, &fr), SG_INVALID_ARGUMENT);
    EXPECT(sg_filter(g, uv, 25, hole, 4, four, odd_kind, 1, 0.0, NULL, &fr), SG_INVALID_ARGUMENT);
    double nan_uv[2 * 25];
    memcpy(nan_uv, uv, sizeof uv);
    nan_uv[7] = NAN;
    EXPECT(sg_filter(g, nan_uv, 25, hole, 4, four, NULL, 1, 0.0, NULL, &fr), SG_INVALID_ARGUMENT);
    double cross[2 * 4] = {0.9, 0.9, 3.1, 3.1, 3.1, 0.9, 0.9, 3.1};
    EXPECT(sg_filter(g, uv, 25, cross, 4, four, NULL, 1, 0.0, NULL, &fr), SG_INVALID_GEOMETRY);
    sg_filter_options fo = sg_filter_options_default();
    CHECK(fabs(fo.remove_at_most - 1.0 / 3.0) < 1e-15 && fo.keep_above == 3.0 && fo.triangle_keep_above == 1.0);
    CHECK(fo.remove_ears && fo.cut_corners && isinf(fo.ear_keep_above));
    fo.keep_above = 0.1;
    EXPECT(sg_filter(g, uv, 25, hole, 4, four, NULL, 1, 0.0, &fo, &fr), SG_INVALID_ARGUMENT);
    EXPECT(sg_filter(g, uv, 25, hole, 4, four, NULL, 1, 0.0, NULL, NULL), SG_NULL_POINTER);
    CHECK(fr == UNTOUCHED);
    EXPECT(sg_filter_result_grid(NULL, &kept), SG_NULL_POINTER);
    EXPECT(sg_filter_result_ratios(NULL, ratios, 16, &needed), SG_NULL_POINTER);
    sg_grid_free(g);
}


/* Issue 12: every bad input refused cleanly, never SG_PANIC, never a NaN success. */

/* Copies a surface's arrays out, scaled by `scale`. */
static mesh surface_arrays(const sg_surface *s, double scale) {
    mesh m;
    size_t needed = 0;
    m.vertex_count = sg_surface_vertex_count(s);
    m.triangle_count = sg_surface_triangle_count(s);
    m.positions = malloc(3 * m.vertex_count * sizeof(double));
    m.triangles = malloc(3 * m.triangle_count * sizeof(uint32_t));
    CHECK(sg_surface_positions(s, m.positions, 3 * m.vertex_count, &needed) == SG_OK);
    CHECK(sg_surface_triangles(s, m.triangles, 3 * m.triangle_count, &needed) == SG_OK);
    for (size_t i = 0; i < 3 * m.vertex_count; i++) m.positions[i] *= scale;
    return m;
}

static int all_finite(const sg_grid_result *r) {
    size_t needed = 0;
    if (sg_grid_result_nodes(r, NULL, 0, &needed) != SG_OK || needed == 0) return 0;
    double *p = malloc(needed * sizeof(double));
    int ok = sg_grid_result_nodes(r, p, needed, &needed) == SG_OK;
    for (size_t i = 0; ok && i < needed; i++) ok = isfinite(p[i]);
    free(p);
    return ok;
}

static double seconds(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static void test_counts_checked_before_reading(void) {
    sg_surface *s = NULL;
    EXPECT(sg_example_surface(SG_EXAMPLE_PATCH, 12, 8, &s), SG_OK);
    size_t nv = sg_surface_vertex_count(s), needed = 0;
    sg_parameterization *p = NULL;
    EXPECT(sg_lscm(s, NULL, &p), SG_OK);
    double *uv = malloc(2 * nv * sizeof(double));
    EXPECT(sg_parameterization_uv(p, uv, 2 * nv, &needed), SG_OK);
    sg_initial_grid *ig = UNTOUCHED;
    /* A count far beyond the array: refused before the array is read (it aborted the host on
     * a 34 GB allocation, reading past the caller's buffer). */
    EXPECT(sg_initial_grid_new(s, uv, (size_t)1 << 31, NULL, &ig), SG_INVALID_ARGUMENT);
    CHECK(ig == UNTOUCHED && error_contains("uv_count"));
    EXPECT(sg_initial_grid_new(s, uv, nv + 1, NULL, &ig), SG_INVALID_ARGUMENT);
    EXPECT(sg_initial_grid_new(s, uv, SIZE_MAX, NULL, &ig), SG_INVALID_ARGUMENT);
    double dmax = -1, dmean = -1;
    EXPECT(sg_angle_distortion(s, uv, (size_t)1 << 31, &dmax, &dmean), SG_INVALID_ARGUMENT);
    CHECK(dmax == -1 && error_contains("uv_count"));
    /* n or m near SIZE_MAX: refused before allocating (it was SG_PANIC). */
    sg_initial_grid_options io = sg_initial_grid_options_default();
    size_t huge[3] = {SIZE_MAX, SIZE_MAX / 2, SIZE_MAX - 1};
    for (int k = 0; k < 3; k++) {
        io = sg_initial_grid_options_default();
        io.n = huge[k];
        EXPECT(sg_initial_grid_new(s, uv, nv, &io, &ig), SG_INVALID_ARGUMENT);
        CHECK(error_contains("SG_MAX_COUNT"));
        io = sg_initial_grid_options_default();
        io.m = huge[k];
        EXPECT(sg_initial_grid_new(s, uv, nv, &io, &ig), SG_INVALID_ARGUMENT);
    }
    io = sg_initial_grid_options_default();
    io.n = SG_MAX_COUNT;
    io.m = SG_MAX_COUNT;
    EXPECT(sg_initial_grid_new(s, uv, nv, &io, &ig), SG_INVALID_ARGUMENT);
    CHECK(error_contains("nodes") && error_contains("SG_DEFAULT_MAX_NODES"));
    io = sg_initial_grid_options_default();
    io.rho = NAN;
    EXPECT(sg_initial_grid_new(s, uv, nv, &io, &ig), SG_INVALID_ARGUMENT);
    CHECK(ig == UNTOUCHED && error_contains("rho"));
    sg_parameterization_free(p);
    free(uv);

    /* Trims whose sizes do not add up to a huge point count: refused before reading. */
    double tri[3 * 3] = {10, 10, 0, 20, 10, 0, 15, 20, 0};
    uint32_t three[1] = {3};
    sg_grid_inputs in = sg_grid_inputs_default();
    in.trim_points = tri;
    in.trim_point_count = (size_t)1 << 31;
    in.trim_loop_sizes = three;
    in.trim_loop_count = 1;
    sg_grid_result *r = UNTOUCHED;
    EXPECT(sg_generate_with(s, NULL, &in, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("add up"));
    uint32_t many[2] = {UINT32_MAX, UINT32_MAX};
    in.trim_point_count = 3;
    in.trim_loop_sizes = many;
    in.trim_loop_count = 2;
    EXPECT(sg_generate_with(s, NULL, &in, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED);

    /* The filter's loops likewise, and sg_relax's node_curve. */
    sg_grid_result *ok = NULL;
    sg_generate_options o = sg_generate_options_default();
    o.n = 4;
    o.m = 4;
    EXPECT(sg_generate(s, &o, NULL, NULL, &ok), SG_OK);
    sg_grid *g = NULL;
    EXPECT(sg_grid_result_grid(ok, &g), SG_OK);
    size_t gn = sg_grid_node_count(g);
    double *guv = calloc(2 * gn, sizeof(double));
    double square[2 * 4] = {0, 0, 1, 0, 1, 1, 0, 1};
    uint32_t four[1] = {4};
    sg_filter_result *fr = UNTOUCHED;
    EXPECT(sg_filter(g, guv, gn, square, (size_t)1 << 31, four, NULL, 1, 0.0, NULL, &fr),
           SG_INVALID_ARGUMENT);
    CHECK(fr == UNTOUCHED && error_contains("add up"));
    uint32_t *nc = malloc(gn * sizeof(uint32_t));
    for (size_t i = 0; i < gn; i++) nc[i] = SG_NO_NODE;
    sg_constraints c;
    memset(&c, 0, sizeof c);
    c.node_curve = nc;
    c.node_curve_count = (size_t)1 << 31;
    sg_grid *relaxed = UNTOUCHED;
    EXPECT(sg_relax(s, g, &c, NULL, NULL, NULL, &relaxed, NULL), SG_INVALID_ARGUMENT);
    CHECK(relaxed == UNTOUCHED && error_contains("node_curve_count"));
    free(nc);
    free(guv);
    sg_grid_free(g);
    sg_grid_result_free(ok);
    sg_surface_free(s);
}

static void test_options_refused(void) {
    sg_surface *s = NULL;
    EXPECT(sg_example_surface(SG_EXAMPLE_PATCH, 12, 8, &s), SG_OK);
    sg_grid_result *r = UNTOUCHED;
    sg_generate_options o = sg_generate_options_default();
    CHECK(o.max_nodes == SG_DEFAULT_MAX_NODES && SG_DEFAULT_MAX_NODES == 1000000);
    /* Planar quads: off by default; refused for a triangle pattern and a bad tolerance. */
    CHECK(o.planar == 0.0);
    CHECK(o.uniform == false); /* ABI 5; test_uniform */
    o.pattern = SG_PATTERN_M4;
    o.planar = 0.001;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("planar") && error_contains("M1 or M2"));
    o.pattern = SG_PATTERN_M1;
    o.planar = -1.0;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("planarity tolerance"));
    o = sg_generate_options_default();
    /* f_g must be below 1 (Eq. 2); 1.0, 1.5 and 10 were accepted. */
    double bad_fg[5] = {1.0, 1.5, 10.0, 0.0, NAN};
    for (int k = 0; k < 5; k++) {
        o = sg_generate_options_default();
        o.relaxation.coefficients.f_g = bad_fg[k];
        EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
        CHECK(r == UNTOUCHED && error_contains("f_g"));
    }
    o = sg_generate_options_default();
    o.node_adjustment.max_iterations = SIZE_MAX;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("SG_MAX_ITERATIONS"));
    o = sg_generate_options_default();
    o.relaxation.max_iterations = SG_MAX_ITERATIONS + 1;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    /* NaN and infinite inputs are refused, naming the field. */
    o = sg_generate_options_default();
    o.rho = NAN;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(error_contains("rho"));
    o = sg_generate_options_default();
    o.size = SG_SIZE_EDGE_LENGTH;
    o.edge_length = NAN;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(error_contains("edge length"));
    o.edge_length = INFINITY;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    o = sg_generate_options_default();
    o.relaxation.coefficients.k_g = -INFINITY;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(error_contains("relaxation.coefficients.k_g"));
    o = sg_generate_options_default();
    o.relaxation.mass = NAN;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    sg_relax_options ro = sg_relax_options_default();
    ro.coefficients.f_g = 1.0;
    sg_grid *g = UNTOUCHED;
    sg_grid_result *ok = NULL;
    o = sg_generate_options_default();
    o.n = 4;
    o.m = 4;
    EXPECT(sg_generate(s, &o, NULL, NULL, &ok), SG_OK);
    sg_grid *from = NULL;
    EXPECT(sg_grid_result_grid(ok, &from), SG_OK);
    EXPECT(sg_relax(s, from, NULL, &ro, NULL, NULL, &g, NULL), SG_INVALID_ARGUMENT);
    CHECK(g == UNTOUCHED && error_contains("f_g"));
    sg_grid_free(from);
    sg_grid_result_free(ok);
    /* Garbage where a bool is: refused, not read as a bool. */
    memset(&o, 0x5A, sizeof o);
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("neither true"));
    memset(&o, 0x01, sizeof o);
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED);

    /* max_nodes: an oversized request is refused within a second, naming its estimate. */
    o = sg_generate_options_default();
    o.size = SG_SIZE_EDGE_LENGTH;
    o.edge_length = 0.02;
    double t0 = seconds();
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(seconds() - t0 < 1.0);
    CHECK(r == UNTOUCHED && error_contains("nodes") && error_contains("max_nodes"));
    o = sg_generate_options_default();
    o.max_nodes = 100; /* 20 x 20 asks for about 484 */
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("cap of 100 nodes"));
    o.max_nodes = 0;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("max_nodes"));
    o.max_nodes = 1000;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    sg_grid_result_free(r);
    sg_surface_free(s);
}

/* The coefficient of variation of a result's member lengths (sg_schedule), NaN on failure. */
static double member_length_cv(const sg_grid_result *r) {
    sg_grid *g = NULL;
    sg_schedule *sc = NULL;
    sg_schedule_summary sum;
    double cv = NAN;
    if (sg_grid_result_grid(r, &g) == SG_OK && sg_schedule_new(g, NULL, NULL, 0, &sc) == SG_OK
        && sg_schedule_get_summary(sc, &sum) == SG_OK) {
        cv = sum.length_cv;
    }
    sg_schedule_free(sc);
    sg_grid_free(g);
    return cv;
}

/* Uniform member lengths (ABI 5): off by default (the report's cone 0, 0); on the Sun Valley
 * at its own edge length (M4) one lattice of equal cells on a cone of -2 lattice units (2/3
 * of a turn), its members far more even than the default grid's and no irregular node; a
 * patch's lattice is flat (turn 0, beta 1); with planar it is refused, naming planar, the
 * out-parameter and the options left as they were. */
static void test_uniform(void) {
    sg_generate_options o = sg_generate_options_default();
    CHECK(o.uniform == false);
    sg_surface *s = NULL;
    EXPECT(sg_example_surface(SG_EXAMPLE_SUNVALLEY, 0, 0, &s), SG_OK);
    EXPECT(sg_example_generate_options(SG_EXAMPLE_SUNVALLEY, 0, 0, &o), SG_OK);
    CHECK(o.uniform == false && o.pattern == SG_PATTERN_M4 && o.size == SG_SIZE_EDGE_LENGTH);
    sg_grid_result *plain = NULL, *uniform = NULL;
    sg_generate_report rep;
    EXPECT(sg_generate(s, &o, NULL, NULL, &plain), SG_OK);
    EXPECT(sg_grid_result_get_report(plain, &rep), SG_OK);
    CHECK(rep.uniform_turn == 0 && rep.uniform_beta == 0.0);
    o.uniform = true;
    EXPECT(sg_generate(s, &o, NULL, NULL, &uniform), SG_OK);
    EXPECT(sg_grid_result_get_report(uniform, &rep), SG_OK);
    CHECK(rep.topology == SG_TOPOLOGY_RING && rep.pattern == SG_PATTERN_M4);
    CHECK(rep.uniform_turn == -2 && fabs(rep.uniform_beta - 2.0 / 3.0) < 1e-12);
    sg_quality_summary q;
    EXPECT(sg_grid_result_get_summary(uniform, &q), SG_OK);
    CHECK(q.singular_vertices == 0 && q.q_mean > 0.98);
    double cv_plain = member_length_cv(plain), cv_uniform = member_length_cv(uniform);
    CHECK(cv_uniform < cv_plain);
    CHECK(cv_plain > 0.3 && cv_uniform <= 0.12);
    sg_grid_result_free(plain);
    sg_grid_result_free(uniform);

    /* Uniform with planar quads (M1, so planar alone would be fine): refused, nothing changed. */
    o.pattern = SG_PATTERN_M1;
    o.planar = 0.001;
    sg_generate_options before = o;
    sg_grid_result *r = UNTOUCHED;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("planar") && error_contains("uniform lengths"));
    /* (Field by field: a struct copy need not copy padding, which valgrind would see read.) */
    CHECK(before.uniform == o.uniform && before.planar == o.planar && before.pattern == o.pattern
          && before.size == o.size && before.edge_length == o.edge_length
          && before.topology == o.topology && before.max_nodes == o.max_nodes);
    /* ... and so is uniform with size control on. */
    o.planar = 0.0;
    o.size_control = true;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("size_control"));
    /* A bool that is neither 0 nor 1 is refused, not read. */
    o = sg_generate_options_default();
    memset((unsigned char *)&o + offsetof(sg_generate_options, uniform), 7, 1);
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_ARGUMENT);
    CHECK(r == UNTOUCHED && error_contains("uniform") && error_contains("neither true"));
    sg_surface_free(s);

    /* A patch's lattice is flat. */
    EXPECT(sg_example_surface(SG_EXAMPLE_PATCH, 30, 20, &s), SG_OK);
    o = sg_generate_options_default();
    o.size = SG_SIZE_EDGE_LENGTH;
    o.edge_length = 3.0;
    o.uniform = true;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    EXPECT(sg_grid_result_get_report(r, &rep), SG_OK);
    CHECK(rep.topology == SG_TOPOLOGY_PATCH && rep.uniform_turn == 0 && rep.uniform_beta == 1.0);
    sg_grid_result_free(r);
    sg_surface_free(s);
}

static void test_warnings(void) {
    sg_surface *s = NULL;
    EXPECT(sg_example_surface(SG_EXAMPLE_PATCH, 12, 8, &s), SG_OK);
    sg_generate_options o = sg_generate_options_default();
    o.n = 6;
    o.m = 6;
    o.relaxation.max_iterations = 1; /* stops at its step limit: a warning */
    sg_grid_result *r = NULL;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    size_t count = sg_grid_result_warning_count(r);
    sg_generate_report rep;
    EXPECT(sg_grid_result_get_report(r, &rep), SG_OK);
    CHECK(count >= 1 && rep.warnings == count);
    int step_limit = 0;
    for (size_t i = 0; i < count; i++) {
        size_t needed = 0;
        uint32_t code = 0;
        EXPECT(sg_grid_result_warning(r, i, &code, NULL, 0, &needed), SG_OK);
        CHECK(needed > 1);
        char *msg = malloc(needed);
        char tiny[2] = {'x', 'x'};
        uint32_t untouched = 77;
        EXPECT(sg_grid_result_warning(r, i, &untouched, tiny, sizeof tiny, &needed),
               SG_BUFFER_TOO_SMALL);
        CHECK(untouched == 77 && tiny[0] == 'x');
        EXPECT(sg_grid_result_warning(r, i, &code, msg, needed, &needed), SG_OK);
        CHECK(msg[needed - 1] == '\0' && strlen(msg) == needed - 1);
        CHECK(code >= SG_WARNING_FOLDED_CELLS && code <= SG_WARNING_STEP_LIMIT);
        CHECK(strcmp(sg_warning_name(code), "unknown") != 0);
        step_limit += code == SG_WARNING_STEP_LIMIT;
        free(msg);
    }
    CHECK(step_limit >= 1);
    CHECK(strcmp(sg_warning_name(SG_WARNING_STEP_LIMIT), "step-limit") == 0);
    CHECK(strcmp(sg_warning_name(SG_WARNING_CORNER_CAP), "corner-cap") == 0);
    CHECK(strcmp(sg_warning_name(SG_WARNING_PLANARITY), "planarity") == 0);
    CHECK(strcmp(sg_warning_name(SG_WARNING_FOLDED_CELLS), "folded-cells") == 0);
    CHECK(strcmp(sg_warning_name(0), "unknown") == 0 && strcmp(sg_warning_name(99), "unknown") == 0);
    size_t needed = 0;
    EXPECT(sg_grid_result_warning(r, count, NULL, NULL, 0, &needed), SG_INVALID_ARGUMENT);
    CHECK(error_contains("warning index"));
    EXPECT(sg_grid_result_warning(r, SIZE_MAX, NULL, NULL, 0, &needed), SG_INVALID_ARGUMENT);
    EXPECT(sg_grid_result_warning(r, 0, NULL, NULL, 0, NULL), SG_NULL_POINTER);
    EXPECT(sg_grid_result_warning(NULL, 0, NULL, NULL, 0, &needed), SG_NULL_POINTER);
    CHECK(sg_grid_result_warning_count(NULL) == 0);
    sg_grid_result_free(r);
    sg_surface_free(s);
}

static void test_scale_and_messages(void) {
    /* The three-sided dome scaled by 1e-79: SG_OK with finite coordinates (750 of 759 were NaN). */
    sg_surface *ex = NULL;
    EXPECT(sg_example_surface(SG_EXAMPLE_THREE_SIDED, 20, 0, &ex), SG_OK);
    mesh m = surface_arrays(ex, 1e-79);
    sg_surface *s = NULL;
    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, m.triangle_count, &s), SG_OK);
    sg_grid_result *r = NULL;
    sg_generate_options o = sg_generate_options_default();
    o.n = 8;
    o.m = 8;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_OK);
    CHECK(r != NULL && all_finite(r));
    sg_grid_result_free(r);
    sg_surface_free(s);
    mesh_free(&m);
    /* A NaN vertex is refused, naming it. */
    m = surface_arrays(ex, 1.0);
    m.positions[3 * 5 + 1] = NAN;
    s = UNTOUCHED;
    EXPECT(sg_surface_new(m.positions, m.vertex_count, m.triangles, m.triangle_count, &s),
           SG_INVALID_GEOMETRY);
    CHECK(s == UNTOUCHED && error_contains("vertex 5"));
    mesh_free(&m);
    sg_surface_free(ex);

    /* A trimmed patch scaled by 1e-80: a clean status, never SG_PANIC ("min > max, or either
     * was NaN"), and a finite grid when it succeeds. */
    mesh p = square_mesh(24, 16);
    for (size_t i = 0; i < 3 * p.vertex_count; i++) p.positions[i] *= 1e-80;
    EXPECT(sg_surface_new(p.positions, p.vertex_count, p.triangles, p.triangle_count, &s), SG_OK);
    enum { K = 32 };
    double circle[3 * K];
    for (int k = 0; k < K; k++) {
        double a = 2.0 * 3.14159265358979 * k / K;
        double x = 12.0 + 4.0 * cos(a), y = 8.0 + 4.0 * sin(a);
        circle[3 * k] = 1e-80 * x;
        circle[3 * k + 1] = 1e-80 * y;
        circle[3 * k + 2] = 1e-80 * 0.05 * sin(0.7 * x) * cos(0.5 * y);
    }
    uint32_t sizes[1] = {K};
    sg_grid_inputs in = sg_grid_inputs_default();
    in.trim_points = circle;
    in.trim_point_count = K;
    in.trim_loop_sizes = sizes;
    in.trim_loop_count = 1;
    o = sg_generate_options_default();
    o.n = 12;
    o.m = 8;
    r = NULL;
    sg_status st = sg_generate_with(s, &o, &in, NULL, NULL, &r);
    CHECK(st != SG_PANIC);
    CHECK(st == SG_OK);
    if (st != SG_OK) fprintf(stderr, "trim at 1e-80: %s: %s\n", sg_status_name(st), last_error());
    if (st == SG_OK) CHECK(all_finite(r));
    sg_grid_result_free(r);
    sg_surface_free(s);
    mesh_free(&p);

    /* An annulus with one unused vertex: named as such, not as a handle. */
    mesh h = square_mesh(3, 3);
    memmove(h.triangles + 3 * 8, h.triangles + 3 * 10, 3 * 8 * sizeof(uint32_t));
    double *pos = malloc(3 * (h.vertex_count + 1) * sizeof(double));
    memcpy(pos, h.positions, 3 * h.vertex_count * sizeof(double));
    pos[3 * h.vertex_count] = 9.0;
    pos[3 * h.vertex_count + 1] = 9.0;
    pos[3 * h.vertex_count + 2] = 0.0;
    EXPECT(sg_surface_new(pos, h.vertex_count + 1, h.triangles, h.triangle_count - 2, &s), SG_OK);
    r = UNTOUCHED;
    o = sg_generate_options_default();
    o.n = 8;
    o.m = 1;
    EXPECT(sg_generate(s, &o, NULL, NULL, &r), SG_INVALID_GEOMETRY);
    CHECK(r == UNTOUCHED && error_contains("vertex 16 belongs to no triangle"));
    CHECK(!error_contains("handle"));
    sg_surface_free(s);
    free(pos);
    mesh_free(&h);
}

static void test_free_null(void) {
    sg_surface_free(NULL);
    sg_parameterization_free(NULL);
    sg_initial_grid_free(NULL);
    sg_grid_free(NULL);
    sg_quality_free(NULL);
    sg_grid_result_free(NULL);
    sg_filter_result_free(NULL);
    passed++;
}

int main(int argc, char **argv) {
    test_version();
    test_last_error();
    test_surface();
    test_examples();
    test_lscm_initial_connect();
    test_grid_and_quality();
    test_relax();
    test_generate();
    test_solver();
    test_rings_trims_anchors();
    test_counts_checked_before_reading();
    test_options_refused();
    test_uniform();
    test_warnings();
    test_scale_and_messages();
    test_free_null();
    if (argc > 1) dump_generate(argv[1]);
    printf("test_api: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
