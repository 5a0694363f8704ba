/* The C layout of the schedule's structs, as "struct field offset" and "struct - size" lines,
 * for ScheduleTests.TestLayoutsMatchHeader (the same format as layout.c). */
#include <stddef.h>
#include <stdio.h>

#include "springgrid.h"

#define SIZE(s) printf("%s - %zu\n", #s, sizeof(s))
#define OFF(s, f) printf("%s %s %zu\n", #s, #f, offsetof(s, f))

int main(void) {
    SIZE(sg_schedule_options); OFF(sg_schedule_options, length_bins); OFF(sg_schedule_options, angle_bins);
    SIZE(sg_schedule_summary);
    OFF(sg_schedule_summary, member_count); OFF(sg_schedule_summary, length_min);
    OFF(sg_schedule_summary, length_cv); OFF(sg_schedule_summary, length_bins);
    OFF(sg_schedule_summary, tolerance_count); OFF(sg_schedule_summary, node_count);
    OFF(sg_schedule_summary, valence_min); OFF(sg_schedule_summary, valence_max);
    OFF(sg_schedule_summary, angle_count); OFF(sg_schedule_summary, angle_max);
    OFF(sg_schedule_summary, angle_bins); OFF(sg_schedule_summary, cell_count);
    OFF(sg_schedule_summary, area_total); OFF(sg_schedule_summary, area_max);
    OFF(sg_schedule_summary, planarity_count); OFF(sg_schedule_summary, planarity_max);
    return 0;
}
