/* The README's example: the whole pipeline on the built-in patch, from C. */
#include <stdio.h>
#include <stdlib.h>

#include "springgrid.h"

static void fail(const char *what) {
    char msg[512];
    size_t needed = 0;
    sg_last_error_message(msg, sizeof msg, &needed);
    fprintf(stderr, "%s failed: %s\n", what, msg);
    exit(1);
}

int main(void) {
    if (sg_abi_version() != SG_ABI_VERSION) fail("ABI check");
    sg_surface *surface = NULL;
    if (sg_example_surface(SG_EXAMPLE_PATCH, 45, 30, &surface) != SG_OK) fail("surface");

    sg_generate_options options = sg_generate_options_default();
    options.size = SG_SIZE_EDGE_LENGTH;
    options.edge_length = 2.4;
    options.pattern = SG_PATTERN_M4;
    sg_grid_result *result = NULL;
    if (sg_generate(surface, &options, NULL, NULL, &result) != SG_OK) fail("generate");

    size_t needed = 0; /* two-call pattern: ask the size, then fill */
    sg_grid_result_nodes(result, NULL, 0, &needed);
    double *nodes = malloc(needed * sizeof(double));
    if (sg_grid_result_nodes(result, nodes, needed, &needed) != SG_OK) fail("nodes");

    sg_quality_summary q;
    sg_grid_result_get_summary(result, &q);
    printf("%zu nodes, %zu cells, mean q %.4f, mean delta %.2f deg\n", q.node_count,
           q.cell_count, q.q_mean, q.delta_mean);
    int ok = q.q_mean > 0.98 && q.singular_vertices == 0;

    free(nodes);
    sg_grid_result_free(result);
    sg_surface_free(surface);
    return ok ? 0 : 1;
}
