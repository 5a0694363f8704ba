/* Prints the C layout of every struct SpringGrid.Native mirrors, as "struct field offset" lines
 * and "struct - size" lines, for BindingTests.TestStructLayoutsMatchHeader to compare with
 * Marshal.OffsetOf / Marshal.SizeOf. Built by tests/run.sh with the same compiler as tests/c. */
#include <stddef.h>
#include <stdio.h>

#include "springgrid.h"

#define SIZE(s) printf("%s - %zu\n", #s, sizeof(s))
#define OFF(s, f) printf("%s %s %zu\n", #s, #f, offsetof(s, f))

int main(void) {
    SIZE(sg_corners); OFF(sg_corners, given); OFF(sg_corners, vertices);
    SIZE(sg_lscm_options); OFF(sg_lscm_options, pins_given); OFF(sg_lscm_options, pins);
    SIZE(sg_spring_coefficients); OFF(sg_spring_coefficients, k_g); OFF(sg_spring_coefficients, k_fair);
    SIZE(sg_strictness); OFF(sg_strictness, points);
    SIZE(sg_relax_options); OFF(sg_relax_options, strict); OFF(sg_relax_options, max_iterations);
    OFF(sg_relax_options, tolerance); OFF(sg_relax_options, mass); OFF(sg_relax_options, time_step);
    SIZE(sg_generate_options); OFF(sg_generate_options, size); OFF(sg_generate_options, n);
    OFF(sg_generate_options, m); OFF(sg_generate_options, edge_length); OFF(sg_generate_options, corners);
    OFF(sg_generate_options, line_pair); OFF(sg_generate_options, pattern); OFF(sg_generate_options, phase);
    OFF(sg_generate_options, rho); OFF(sg_generate_options, lines); OFF(sg_generate_options, size_control);
    OFF(sg_generate_options, lscm); OFF(sg_generate_options, node_adjustment); OFF(sg_generate_options, relaxation);
    SIZE(sg_quality_summary); OFF(sg_quality_summary, q_mean); OFF(sg_quality_summary, interior_vertices);
    OFF(sg_quality_summary, delta_mean); OFF(sg_quality_summary, edge_count); OFF(sg_quality_summary, edge_length_max);
    SIZE(sg_relax_report); OFF(sg_relax_report, residual); OFF(sg_relax_report, converged);
    OFF(sg_relax_report, mass); OFF(sg_relax_report, time_step);
    SIZE(sg_generate_report); OFF(sg_generate_report, line_pair); OFF(sg_generate_report, pattern);
    OFF(sg_generate_report, node_adjustment); OFF(sg_generate_report, relaxation);
    OFF(sg_generate_report, lscm_angle_distortion);
    SIZE(sg_example_info); OFF(sg_example_info, default_edge_length); OFF(sg_example_info, corners);
    return 0;
}
