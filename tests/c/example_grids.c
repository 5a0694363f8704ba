/* Every built-in example run through the C ABI with the example's own defaults
 * (sg_example_generate_options, sg_example_trim_*) on sg_example_surface, one line per
 * example: "name nodes cells fnv1a64" of the grid's node coordinates (the f64 bits) and cells,
 * FNV-1a taken a 64-bit word at a time (see scripts/example_grids.py).
 * Then its VARIANTS: "sunvalley+uniform", the Sun Valley's own defaults with uniform on.
 * scripts/example_grids.py compares the lines with the command line's and the other bindings'.
 *
 * Usage: example_grids OUT.txt */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "springgrid.h"

static void die(const char *what, sg_status s) {
    char msg[1024];
    size_t needed = 0;
    msg[0] = 0;
    sg_last_error_message(msg, sizeof msg, &needed);
    fprintf(stderr, "%s: %s: %s\n", what, sg_status_name((uint32_t)s), msg);
    exit(1);
}

#define CHECK(call)                          \
    do {                                     \
        sg_status s_ = (call);               \
        if (s_ != SG_OK) die(#call, s_);     \
    } while (0)

/* One step of FNV-1a 64 taken a word at a time. */
static uint64_t fnv1a_word(uint64_t h, uint64_t w) {
    return (h ^ w) * 0x100000001b3ULL;
}

/* The dump line of example `e` with its own defaults, `uniform` switched on when set (the
 * "NAME+uniform" variant of scripts/example_grids.py). */
static void dump_example(FILE *out, uint32_t e, bool uniform) {
    sg_surface *surface = NULL;
    CHECK(sg_example_surface(e, 0, 0, &surface));
    sg_generate_options options;
    CHECK(sg_example_generate_options(e, 0, 0, &options));
    options.uniform = uniform;

    size_t np = 0, nl = 0, nk = 0;
    CHECK(sg_example_trim_points(e, NULL, 0, &np));
    CHECK(sg_example_trim_loop_sizes(e, NULL, 0, &nl));
    CHECK(sg_example_trim_kinds(e, NULL, 0, &nk));
    double *points = malloc((np ? np : 1) * sizeof *points);
    uint32_t *sizes = malloc((nl ? nl : 1) * sizeof *sizes);
    uint32_t *kinds = malloc((nk ? nk : 1) * sizeof *kinds);
    if (!points || !sizes || !kinds) exit(1);
    CHECK(sg_example_trim_points(e, points, np, &np));
    CHECK(sg_example_trim_loop_sizes(e, sizes, nl, &nl));
    CHECK(sg_example_trim_kinds(e, kinds, nk, &nk));
    sg_grid_inputs inputs = sg_grid_inputs_default();
    inputs.trim_points = points;
    inputs.trim_point_count = np / 3;
    inputs.trim_loop_sizes = sizes;
    inputs.trim_kinds = kinds;
    inputs.trim_loop_count = nl;

    sg_grid_result *r = NULL;
    CHECK(sg_generate_with(surface, &options, &inputs, NULL, NULL, &r));
    size_t nn = 0, nc = 0;
    CHECK(sg_grid_result_nodes(r, NULL, 0, &nn));
    CHECK(sg_grid_result_cells(r, NULL, 0, &nc));
    double *nodes = malloc((nn ? nn : 1) * sizeof *nodes);
    uint32_t *cells = malloc((nc ? nc : 1) * sizeof *cells);
    if (!nodes || !cells) exit(1);
    CHECK(sg_grid_result_nodes(r, nodes, nn, &nn));
    CHECK(sg_grid_result_cells(r, cells, nc, &nc));
    uint64_t h = 0xcbf29ce484222325ULL;
    for (size_t i = 0; i < nn; i++) {
        uint64_t bits;
        memcpy(&bits, &nodes[i], sizeof bits);
        h = fnv1a_word(h, bits);
    }
    for (size_t i = 0; i < nc; i++) h = fnv1a_word(h, cells[i]);
    fprintf(out, "%s%s %zu %zu %016llx\n", sg_example_name(e), uniform ? "+uniform" : "",
            nn / 3, nc / 4, (unsigned long long)h);

    free(nodes);
    free(cells);
    free(points);
    free(sizes);
    free(kinds);
    sg_grid_result_free(r);
    sg_surface_free(surface);
}

int main(int argc, char **argv) {
    if (argc != 2) {
        fprintf(stderr, "usage: example_grids OUT.txt\n");
        return 2;
    }
    FILE *out = fopen(argv[1], "w");
    if (!out) {
        perror(argv[1]);
        return 1;
    }
    for (uint32_t e = 0; e < sg_example_count(); e++) dump_example(out, e, false);
    /* scripts/example_grids.py's VARIANTS. */
    dump_example(out, SG_EXAMPLE_SUNVALLEY, true);
    return fclose(out) == 0 ? 0 : 1;
}
