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
    OFF(sg_relax_options, solver); /* ABI 3 */
    SIZE(sg_generate_options); OFF(sg_generate_options, size); OFF(sg_generate_options, n);
    OFF(sg_generate_options, m); OFF(sg_generate_options, edge_length); OFF(sg_generate_options, corners);
    OFF(sg_generate_options, line_pair); OFF(sg_generate_options, pattern); OFF(sg_generate_options, phase);
    OFF(sg_generate_options, rho); OFF(sg_generate_options, lines); OFF(sg_generate_options, size_control);
    OFF(sg_generate_options, lscm); OFF(sg_generate_options, node_adjustment); OFF(sg_generate_options, relaxation);
    /* ABI 2 */
    OFF(sg_generate_options, topology); OFF(sg_generate_options, ring_grid_edge); OFF(sg_generate_options, filter);
    OFF(sg_generate_options, sides);
    OFF(sg_generate_options, max_nodes); OFF(sg_generate_options, planar); /* ABI 3 */
    OFF(sg_generate_options, uniform); /* ABI 5 */
    SIZE(sg_side_grouping); OFF(sg_side_grouping, counts); OFF(sg_side_grouping, first);
    SIZE(sg_filter_options); OFF(sg_filter_options, remove_at_most); OFF(sg_filter_options, keep_above);
    OFF(sg_filter_options, triangle_keep_above); OFF(sg_filter_options, remove_ears);
    OFF(sg_filter_options, ear_keep_above); OFF(sg_filter_options, cut_corners);
    SIZE(sg_grid_inputs); OFF(sg_grid_inputs, trim_points); OFF(sg_grid_inputs, trim_point_count);
    OFF(sg_grid_inputs, trim_loop_sizes); OFF(sg_grid_inputs, trim_kinds); OFF(sg_grid_inputs, trim_loop_count);
    OFF(sg_grid_inputs, anchor_points); OFF(sg_grid_inputs, anchor_nodes); OFF(sg_grid_inputs, anchor_count);
    OFF(sg_grid_inputs, tolerance);
    SIZE(sg_constraints); OFF(sg_constraints, curve_points); OFF(sg_constraints, curve_point_counts);
    OFF(sg_constraints, curve_count); OFF(sg_constraints, node_curve); OFF(sg_constraints, node_curve_count);
    OFF(sg_constraints, point_nodes); OFF(sg_constraints, point_targets); OFF(sg_constraints, point_count);
    SIZE(sg_quality_summary); OFF(sg_quality_summary, q_mean); OFF(sg_quality_summary, interior_vertices);
    OFF(sg_quality_summary, delta_mean); OFF(sg_quality_summary, edge_count); OFF(sg_quality_summary, edge_length_max);
    SIZE(sg_relax_report); OFF(sg_relax_report, residual); OFF(sg_relax_report, converged);
    OFF(sg_relax_report, mass); OFF(sg_relax_report, time_step); OFF(sg_relax_report, hit_step_limit); /* ABI 3 */
    SIZE(sg_generate_report); OFF(sg_generate_report, line_pair); OFF(sg_generate_report, pattern);
    OFF(sg_generate_report, node_adjustment); OFF(sg_generate_report, relaxation);
    OFF(sg_generate_report, lscm_angle_distortion); OFF(sg_generate_report, topology);
    OFF(sg_generate_report, warnings); OFF(sg_generate_report, uniform_turn); /* ABI 3, 5 */
    OFF(sg_generate_report, uniform_beta);
    SIZE(sg_example_info); OFF(sg_example_info, default_edge_length); OFF(sg_example_info, corners);
    return 0;
}
