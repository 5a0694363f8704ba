#!/usr/bin/env python3
"""The storm: a C program, generated from include/springgrid.h, that calls every `sg_`
function with bad arguments and checks that none returns SG_PANIC or crashes.

For each function it makes one call with good arguments (live handles, valid arrays and
structs, large output buffers; see BASELINE), then, one parameter at a time, calls with that
parameter replaced by each bad value of its type:

- a handle, an array, a struct, an out-parameter: NULL;
- an input array (a parameter or a struct's field): a copy with a NaN, +inf or -inf
  (doubles), UINT32_MAX or 2^31 (indices), SIZE_MAX or SIZE_MAX / 2 (counts) in it;
- an input struct: garbage-filled (bytes 0x00, 0x01, 0x5A, 0xA5, 0xFF; pointer fields NULL),
  and every field in turn set to each bad value of its type (a bool to the byte 2);
- size_t: 0, 1, SIZE_MAX, SIZE_MAX / 2; uint32_t: 7, 99, 2^31, UINT32_MAX;
- double: NaN, +inf, -inf, -1, 1e308; bool: flipped;
- a progress callback: one that goes on, one that cancels at once, one that cancels later.

Every value stays inside the memory contract (no dangling pointer, no buffer shorter than the
length claims), so any crash, valgrind error or leak is the library's. The program checks
that a status is a known one and not SG_PANIC, that a failing call sets the last error and
leaves its out-handle or out-struct untouched, and that a call returning a value (counts,
names, defaults) did not panic (the last error is unchanged). It prints the figures and
exits non-zero on any finding.

Usage: storm.py HEADER OUT.c
"""
import re
import sys

# Good arguments, per function, one C expression per parameter. Arrays name a global of
# the prelude and its length, as "ARR:name:len"; "STRUCT:type" is the cheap baseline struct of
# that type; "OUT" an out-handle or out-struct; "BUF" a large output buffer.
BASELINE = {
    "sg_version": [],
    "sg_abi_version": [],
    "sg_status_name": ["0"],
    "sg_last_error_message": ["BUF", "sizeof OUT_C", "&needed"],
    "sg_connect": ["ARR:IGPOS:3 * ROWS * COLS", "ROWS", "COLS", "false", "STRUCT", "OUT"],
    "sg_filter": ["G", "ARR:GUV:2 * GN", "GN", "ARR:LOOP2:8", "4", "ARR:LOOP_SIZES:1",
                  "ARR:LOOP_KINDS:1", "1", "0.0", "STRUCT", "OUT"],
    "sg_filter_result_grid": ["F", "OUT"],
    "sg_filter_result_node_origin": ["F", "BUF", "BUFLEN", "&needed"],
    "sg_filter_result_trim_loops": ["F", "BUF", "BUFLEN", "&needed"],
    "sg_filter_result_ratios": ["F", "BUF", "BUFLEN", "&needed"],
    "sg_filter_result_free": ["NULL"],
    "sg_grid_inputs_default": [],
    "sg_generate": ["S", "STRUCT", "NULL", "NULL", "OUT"],
    "sg_generate_with": ["S", "STRUCT", "STRUCT", "NULL", "NULL", "OUT"],
    "sg_grid_result_node_count": ["R"],
    "sg_grid_result_cell_count": ["R"],
    "sg_grid_result_nodes": ["R", "BUF", "BUFLEN", "&needed"],
    "sg_grid_result_cells": ["R", "BUF", "BUFLEN", "&needed"],
    "sg_grid_result_lines": ["R", "BUF", "BUFLEN", "&needed"],
    "sg_grid_result_cell_q": ["R", "BUF", "BUFLEN", "&needed"],
    "sg_grid_result_vertex_delta": ["R", "BUF", "BUFLEN", "&needed"],
    "sg_grid_result_get_summary": ["R", "OUT"],
    "sg_grid_result_get_report": ["R", "OUT"],
    "sg_grid_result_grid": ["R", "OUT"],
    "sg_grid_result_warning_count": ["R"],
    "sg_grid_result_warning": ["R", "0", "&code", "BUF", "sizeof OUT_C", "&needed"],
    "sg_warning_name": ["1"],
    "sg_grid_result_free": ["NULL"],
    "sg_grid_new": ["ARR:GNODES:3 * GN", "GN", "ARR:GCELLS:4 * GC", "GC", "ARR:GLINES:3 * GL",
                    "GL", "OUT"],
    "sg_grid_node_count": ["G"],
    "sg_grid_cell_count": ["G"],
    "sg_grid_line_count": ["G"],
    "sg_grid_nodes": ["G", "BUF", "BUFLEN", "&needed"],
    "sg_grid_cells": ["G", "BUF", "BUFLEN", "&needed"],
    "sg_grid_lines": ["G", "BUF", "BUFLEN", "&needed"],
    "sg_grid_matrix_nodes": ["G", "BUF", "BUFLEN", "&needed"],
    "sg_grid_free": ["NULL"],
    "sg_initial_grid_new": ["S", "ARR:UV:2 * NV", "NV", "STRUCT", "OUT"],
    "sg_initial_grid_rows": ["IG"],
    "sg_initial_grid_cols": ["IG"],
    "sg_initial_grid_positions": ["IG", "BUF", "BUFLEN", "&needed"],
    "sg_initial_grid_side": ["IG", "0", "BUF", "BUFLEN", "&needed"],
    "sg_initial_grid_free": ["NULL"],
    "sg_lscm": ["S", "STRUCT", "OUT"],
    "sg_parameterization_uv": ["P", "BUF", "BUFLEN", "&needed"],
    "sg_parameterization_pins": ["P", "BUF"],
    "sg_parameterization_free": ["NULL"],
    "sg_angle_distortion": ["S", "ARR:UV:2 * NV", "NV", "BUF", "BUF"],
    "sg_filter_options_default": [],
    "sg_spring_coefficients_default": [],
    "sg_relax_options_default": [],
    "sg_lscm_options_default": [],
    "sg_initial_grid_options_default": [],
    "sg_connect_options_default": [],
    "sg_generate_options_default": [],
    "sg_evaluate": ["G", "OUT"],
    "sg_quality_get_summary": ["Q", "OUT"],
    "sg_quality_cell_q": ["Q", "BUF", "BUFLEN", "&needed"],
    "sg_quality_vertex_delta": ["Q", "BUF", "BUFLEN", "&needed"],
    "sg_quality_free": ["NULL"],
    "sg_relax": ["S", "G", "STRUCT", "STRUCT", "NULL", "NULL", "OUT", "OUT"],
    "sg_surface_new": ["ARR:POS:3 * NV", "NV", "ARR:TRI:3 * NT", "NT", "OUT"],
    "sg_example_surface": ["SG_EXAMPLE_PATCH", "6", "4", "OUT"],
    "sg_example_get_info": ["SG_EXAMPLE_PATCH", "0", "0", "OUT"],
    "sg_surface_vertex_count": ["S"],
    "sg_surface_triangle_count": ["S"],
    "sg_surface_boundary_loop_count": ["S"],
    "sg_surface_positions": ["S", "BUF", "BUFLEN", "&needed"],
    "sg_surface_triangles": ["S", "BUF", "BUFLEN", "&needed"],
    "sg_surface_patch_corners": ["S", "STRUCT", "BUF"],
    "sg_surface_free": ["NULL"],
    "sg_schedule_options_default": [],
    "sg_schedule_new": ["G", "STRUCT", "ARR:TOLS:2", "2", "OUT"],
    "sg_schedule_get_summary": ["SCH", "OUT"],
    "sg_schedule_members": ["SCH", "BUF", "BUFLEN", "&needed"],
    "sg_schedule_member_lengths": ["SCH", "BUF", "BUFLEN", "&needed"],
    "sg_schedule_length_histogram": ["SCH", "BUF", "BUFLEN", "&needed"],
    "sg_schedule_tolerances": ["SCH", "BUF", "BUFLEN", "&needed"],
    "sg_schedule_distinct_lengths": ["SCH", "BUF", "BUFLEN", "&needed"],
    "sg_schedule_node_valence": ["SCH", "BUF", "BUFLEN", "&needed"],
    "sg_schedule_node_min_angle": ["SCH", "BUF", "BUFLEN", "&needed"],
    "sg_schedule_angle_histogram": ["SCH", "BUF", "BUFLEN", "&needed"],
    "sg_schedule_cell_area": ["SCH", "BUF", "BUFLEN", "&needed"],
    "sg_schedule_cell_planarity": ["SCH", "BUF", "BUFLEN", "&needed"],
    "sg_schedule_member_groups": ["SCH", "0", "BUF", "BUFLEN", "&needed"],
    "sg_schedule_free": ["NULL"],
    "sg_example_count": [],
    "sg_example_name": ["SG_EXAMPLE_PATCH_HOLE"],
    "sg_example_from_name": ["\"sunvalley-trimmed\"", "OUT"],
    "sg_example_generate_options": ["SG_EXAMPLE_PATCH_HOLE", "0", "0", "OUT"],
    "sg_example_trim_points": ["SG_EXAMPLE_SUNVALLEY_TRIMMED", "BUF", "BUFLEN", "&needed"],
    "sg_example_trim_loop_sizes": ["SG_EXAMPLE_SUNVALLEY_TRIMMED", "BUF", "BUFLEN", "&needed"],
    "sg_example_trim_kinds": ["SG_EXAMPLE_PATCH_OUTLINE", "BUF", "BUFLEN", "&needed"],
}

# Pointer fields of input structs: the baseline array each points to and its length (set in
# base_sg_grid_inputs and base_sg_constraints), for the poisoned copies.
STRUCT_ARRAYS = {
    ("sg_grid_inputs", "trim_points"): ("TRIM3", "12"),
    ("sg_grid_inputs", "trim_loop_sizes"): ("LOOP_SIZES", "1"),
    ("sg_grid_inputs", "trim_kinds"): ("LOOP_KINDS", "1"),
    ("sg_grid_inputs", "anchor_points"): ("ANCHOR", "3"),
    ("sg_grid_inputs", "anchor_nodes"): ("ANCHOR_NODES", "2"),
    ("sg_constraints", "curve_points"): ("CURVE", "6"),
    ("sg_constraints", "curve_point_counts"): ("CURVE_COUNTS", "1"),
    ("sg_constraints", "node_curve"): ("NODE_CURVE", "GN"),
    ("sg_constraints", "point_nodes"): ("POINT_NODES", "1"),
    ("sg_constraints", "point_targets"): ("POINT_TARGETS", "3"),
}
SIZE_BAD = ["0", "1", "SIZE_MAX", "SIZE_MAX / 2"]
U32_BAD = ["7", "99", "0x80000000u", "UINT32_MAX"]
F64_BAD = ["NAN", "INFINITY", "-INFINITY", "-1.0", "1e308"]
GARBAGE = ["0x00", "0x01", "0x5A", "0xA5", "0xFF"]
CALLBACKS = ["cb_go_on", "cb_cancel", "cb_cancel_later"]


def parse(header):
    text = re.sub(r"/\*.*?\*/", "", open(header).read(), flags=re.S)
    opaque = set(re.findall(r"typedef struct (\w+) \1;", text))
    structs = {}
    for m in re.finditer(r"typedef struct(?:\s+\w+)?\s*\{(.*?)\}\s*(\w+);", text, flags=re.S):
        fields = []
        for decl in m.group(1).split(";"):
            decl = " ".join(decl.split())
            if not decl:
                continue
            fm = re.match(r"(.*?)(\w+)(?:\[(\d+)\])?$", decl)
            fields.append((fm.group(1).strip(), fm.group(2), fm.group(3)))
        structs[m.group(2)] = fields
    funcs = []
    for m in re.finditer(r"^([A-Za-z_][\w \*]*?)\s*\b(sg_\w+)\(([^;]*?)\);", text,
                         flags=re.M | re.S):
        ret, name, args = " ".join(m.group(1).split()), m.group(2), " ".join(m.group(3).split())
        params = []
        if args != "void":
            for a in args.split(","):
                pm = re.match(r"(.*?)(\w+)$", a.strip())
                params.append((" ".join(pm.group(1).split()), pm.group(2)))
        funcs.append((ret, name, params))
    return opaque, structs, funcs


def leaves(structs, sname, prefix=""):
    """(C path, type) of every scalar field of a struct, nested structs flattened."""
    out = []
    for ftype, fname, dim in structs[sname]:
        path = prefix + fname
        if ftype in structs:
            out += leaves(structs, ftype, path + ".")
        elif dim:
            out.append((path + "[0]", ftype))
        else:
            out.append((path, ftype))
    return out


def bad_values(ctype):
    if ctype.endswith("*"):
        return ["NULL"]
    return {"size_t": SIZE_BAD, "uint32_t": U32_BAD, "double": F64_BAD}.get(ctype, [])


PRELUDE = r"""/* Generated by tests/c/storm.py from include/springgrid.h: do not edit. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "springgrid.h"

static size_t calls, panics, findings, functions;
static size_t needed;
static uint32_t code;
#define BUFLEN ((size_t)1 << 20)
static double OUT_D[(size_t)1 << 20];
static char OUT_C[(size_t)1 << 16];
#define BUF ((void *)OUT_D)

static sg_surface *S;
static double *POS, *UV, *IGPOS, *GNODES, *GUV;
static uint32_t *TRI, *GCELLS, *GLINES, *NODE_CURVE;
static size_t NV, NT, ROWS, COLS, GN, GC, GL;
static sg_parameterization *P;
static sg_initial_grid *IG;
static sg_grid *G;
static sg_quality *Q;
static sg_grid_result *R;
static sg_filter_result *F;
static sg_schedule *SCH;
static double TOLS[2] = {0.001, 0.005};
static double LOOP2[8], TRIM3[12], ANCHOR[3], CURVE[6], POINT_TARGETS[3];
static uint32_t LOOP_SIZES[1] = {4}, LOOP_KINDS[1] = {SG_TRIM_HOLE};
static uint32_t ANCHOR_NODES[2] = {SG_NO_NODE, SG_NO_NODE}, POINT_NODES[1] = {0};
static size_t CURVE_COUNTS[1] = {2};
static const char SENTINEL_ERROR[] = "out is NULL";

static void finding(const char *fn, int line, const char *what) {
    findings++;
    fprintf(stderr, "storm: %s (storm.c:%d): %s\n", fn, line, what);
}

static const char *last_error(void) {
    size_t n = 0;
    if (sg_last_error_message(OUT_C, sizeof OUT_C, &n) != SG_OK) return "(unreadable)";
    return OUT_C;
}

/* A status call: a known status, never SG_PANIC, the last error set on failure. */
static void status_check(const char *fn, int line, sg_status st) {
    calls++;
    if (st == SG_PANIC) {
        panics++;
        finding(fn, line, last_error());
    } else if ((unsigned)st > 7) {
        finding(fn, line, "unknown status");
    } else if (st != SG_OK && last_error()[0] == '\0') {
        finding(fn, line, "failed with an empty last error");
    }
}

/* Before a value call: a known last error, which a panic would replace. */
static void arm(void) { (void)sg_surface_new(NULL, 0, NULL, 0, NULL); }

static void value_check(const char *fn, int line) {
    calls++;
    if (strcmp(last_error(), SENTINEL_ERROR) != 0) {
        panics++;
        finding(fn, line, last_error());
    }
}

static bool cb_go_on(void *u, uint32_t s, size_t i, double r) {
    (void)u; (void)s; (void)i; (void)r;
    return true;
}
static bool cb_cancel(void *u, uint32_t s, size_t i, double r) {
    (void)u; (void)s; (void)i; (void)r;
    return false;
}
static bool cb_cancel_later(void *u, uint32_t s, size_t i, double r) {
    (void)u; (void)r;
    return !(s >= SG_STAGE_NODE_ADJUSTMENT && i >= 3);
}

static inline double *dup_d(const double *a, size_t n, size_t at, double v) {
    double *c = malloc((n ? n : 1) * sizeof *c);
    memcpy(c, a, n * sizeof *c);
    if (n) c[at % n] = v;
    return c;
}
static inline uint32_t *dup_u(const uint32_t *a, size_t n, size_t at, uint32_t v) {
    uint32_t *c = malloc((n ? n : 1) * sizeof *c);
    memcpy(c, a, n * sizeof *c);
    if (n) c[at % n] = v;
    return c;
}
static inline size_t *dup_z(const size_t *a, size_t n, size_t at, size_t v) {
    size_t *c = malloc((n ? n : 1) * sizeof *c);
    memcpy(c, a, n * sizeof *c);
    if (n) c[at % n] = v;
    return c;
}

/* Cheap good structs: small counts, few steps. */
static sg_generate_options base_sg_generate_options(void) {
    sg_generate_options o = sg_generate_options_default();
    o.n = 3;
    o.m = 3;
    o.node_adjustment.max_iterations = 5;
    o.relaxation.max_iterations = 5;
    return o;
}
static sg_initial_grid_options base_sg_initial_grid_options(void) {
    sg_initial_grid_options o = sg_initial_grid_options_default();
    o.n = 3;
    o.m = 3;
    return o;
}
static sg_relax_options base_sg_relax_options(void) {
    sg_relax_options o = sg_relax_options_default();
    o.max_iterations = 5;
    return o;
}
static sg_connect_options base_sg_connect_options(void) { return sg_connect_options_default(); }
static sg_lscm_options base_sg_lscm_options(void) { return sg_lscm_options_default(); }
static sg_filter_options base_sg_filter_options(void) { return sg_filter_options_default(); }
static sg_schedule_options base_sg_schedule_options(void) { return sg_schedule_options_default(); }
static sg_corners base_sg_corners(void) {
    sg_corners c;
    memset(&c, 0, sizeof c);
    return c;
}
static sg_grid_inputs base_sg_grid_inputs(void) {
    sg_grid_inputs in = sg_grid_inputs_default();
    in.trim_points = TRIM3;
    in.trim_point_count = 4;
    in.trim_loop_sizes = LOOP_SIZES;
    in.trim_kinds = LOOP_KINDS;
    in.trim_loop_count = 1;
    in.anchor_points = ANCHOR;
    in.anchor_nodes = ANCHOR_NODES;
    in.anchor_count = 1;
    return in;
}
static sg_constraints base_sg_constraints(void) {
    sg_constraints c;
    memset(&c, 0, sizeof c);
    c.curve_points = CURVE;
    c.curve_point_counts = CURVE_COUNTS;
    c.curve_count = 1;
    c.node_curve = NODE_CURVE;
    c.node_curve_count = GN;
    c.point_nodes = POINT_NODES;
    c.point_targets = POINT_TARGETS;
    c.point_count = 1;
    return c;
}

/* The two-call pattern: asks the size, then copies into a new array. */
#define GET(fn, h, T, dst)                                   \
    do {                                                     \
        size_t n_ = 0;                                       \
        fn(h, NULL, 0, &n_);                                 \
        dst = malloc((n_ ? n_ : 1) * sizeof(T));             \
        fn(h, dst, n_, &n_);                                 \
    } while (0)

static int setup(void) {
    if (sg_example_surface(SG_EXAMPLE_PATCH, 6, 4, &S) != SG_OK) return 0;
    NV = sg_surface_vertex_count(S);
    NT = sg_surface_triangle_count(S);
    GET(sg_surface_positions, S, double, POS);
    GET(sg_surface_triangles, S, uint32_t, TRI);
    if (sg_lscm(S, NULL, &P) != SG_OK) return 0;
    GET(sg_parameterization_uv, P, double, UV);
    sg_initial_grid_options io = base_sg_initial_grid_options();
    if (sg_initial_grid_new(S, UV, NV, &io, &IG) != SG_OK) return 0;
    ROWS = sg_initial_grid_rows(IG);
    COLS = sg_initial_grid_cols(IG);
    GET(sg_initial_grid_positions, IG, double, IGPOS);
    if (sg_connect(IGPOS, ROWS, COLS, false, NULL, &G) != SG_OK) return 0;
    GN = sg_grid_node_count(G);
    GC = sg_grid_cell_count(G);
    GL = sg_grid_line_count(G);
    GET(sg_grid_nodes, G, double, GNODES);
    GET(sg_grid_cells, G, uint32_t, GCELLS);
    GET(sg_grid_lines, G, uint32_t, GLINES);
    /* Each node's plane point: its x y; a hole around the middle of the grid. */
    GUV = malloc(2 * GN * sizeof(double));
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (size_t i = 0; i < GN; i++) {
        for (int k = 0; k < 2; k++) {
            GUV[2 * i + k] = GNODES[3 * i + k];
            lo[k] = fmin(lo[k], GNODES[3 * i + k]);
            hi[k] = fmax(hi[k], GNODES[3 * i + k]);
        }
    }
    double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
    double hx = 0.3 * (hi[0] - lo[0]), hy = 0.3 * (hi[1] - lo[1]);
    double sq[8] = {cx - hx, cy - hy, cx + hx, cy - hy, cx + hx, cy + hy, cx - hx, cy + hy};
    memcpy(LOOP2, sq, sizeof sq);
    if (sg_filter(G, GUV, GN, LOOP2, 4, LOOP_SIZES, LOOP_KINDS, 1, 0.0, NULL, &F) != SG_OK &&
        sg_filter(G, GUV, GN, NULL, 0, NULL, NULL, 0, 0.0, NULL, &F) != SG_OK)
        return 0;
    if (sg_evaluate(G, &Q) != SG_OK) return 0;
    if (sg_schedule_new(G, NULL, NULL, 0, &SCH) != SG_OK) return 0;
    sg_generate_options go = base_sg_generate_options();
    if (sg_generate(S, &go, NULL, NULL, &R) != SG_OK) return 0;
    /* A trim through four surface vertices around the middle (mesh 7 x 5 vertices), an
     * anchor at a vertex, a curve along two of them, a point target at node 0. */
    uint32_t ring[4] = {1 * 7 + 2, 1 * 7 + 4, 3 * 7 + 4, 3 * 7 + 2};
    for (int k = 0; k < 4; k++) memcpy(TRIM3 + 3 * k, POS + 3 * ring[k], 3 * sizeof(double));
    memcpy(ANCHOR, POS + 3 * (1 * 7 + 1), sizeof ANCHOR);
    memcpy(CURVE, POS, 6 * sizeof(double));
    memcpy(POINT_TARGETS, GNODES, sizeof POINT_TARGETS);
    NODE_CURVE = malloc(GN * sizeof(uint32_t));
    for (size_t i = 0; i < GN; i++) NODE_CURVE[i] = SG_NO_NODE;
    return 1;
}

static void teardown(void) {
    sg_schedule_free(SCH);
    sg_grid_result_free(R);
    sg_filter_result_free(F);
    sg_quality_free(Q);
    sg_grid_free(G);
    sg_initial_grid_free(IG);
    sg_parameterization_free(P);
    sg_surface_free(S);
    free(POS); free(TRI); free(UV); free(IGPOS); free(GNODES); free(GCELLS); free(GLINES);
    free(GUV); free(NODE_CURVE);
}
"""


class Gen:
    def __init__(self, opaque, structs):
        self.opaque, self.structs = opaque, structs
        self.lines = []
        self.n = 0

    def emit(self, s):
        self.lines.append(s)

    def call(self, ret, name, params, args, setup=(), cleanup=()):
        """One call in its own block: `args` are C expressions, `setup` statements before."""
        self.n += 1
        e = self.emit
        e("    {")
        for s in setup:
            e("        " + s)
        outs = []
        for i, ((ptype, pname), a) in enumerate(zip(params, args)):
            if a == "OUT":
                base = ptype.rstrip("*").strip()
                if ptype.endswith("**"):
                    e(f"        {base} *out{i} = ({base} *)0x1;")
                    outs.append((i, "handle", base))
                else:
                    e(f"        {base} out{i}; memset(&out{i}, 0xCD, sizeof out{i});")
                    e(f"        {base} was{i}; memset(&was{i}, 0xCD, sizeof was{i});")
                    outs.append((i, "struct", base))
        real = []
        for i, a in enumerate(args):
            if a == "OUT":
                real.append(f"&out{i}")
            else:
                real.append(a)
        argstr = ", ".join(real)
        if ret == "sg_status":
            e(f"        sg_status st = {name}({argstr});")
            e(f'        status_check("{name}", __LINE__, st);')
            for i, kind, base in outs:
                if kind == "handle":
                    e(f"        if (st == SG_OK && out{i} != ({base} *)0x1) {base}_free(out{i});")
                    e(f"        else if (st != SG_OK && out{i} != ({base} *)0x1)")
                    e(f'            finding("{name}", __LINE__, "wrote its out-handle on failure");')
                else:
                    e(f"        if (st != SG_OK && memcmp(&out{i}, &was{i}, sizeof was{i}) != 0)")
                    e(f'            finding("{name}", __LINE__, "wrote its out-struct on failure");')
        else:
            e("        arm();")
            if ret == "void":
                e(f"        {name}({argstr});")
            else:
                e(f"        {ret} v = {name}({argstr});")
                e("        (void)v;")
            e(f'        value_check("{name}", __LINE__);')
        for s in cleanup:
            e("        " + s)
        e("    }")

    def function(self, ret, name, params, base):
        assert len(base) == len(params), (name, base, params)
        self.emit(f"static void storm_{name}(void) {{")
        args0 = []
        setup0 = []
        for i, ((ptype, pname), b) in enumerate(zip(params, base)):
            if b == "STRUCT":
                st = re.sub(r"\bconst\b", "", ptype).rstrip("*").strip()
                setup0.append(f"{st} s{i} = base_{st}();")
                setup0.append(f"(void)s{i};")
                args0.append(f"&s{i}")
            elif b.startswith("ARR:"):
                args0.append(b.split(":")[1])
            else:
                args0.append(b)
        self.call(ret, name, params, args0 if base else [], setup0)
        for i, ((ptype, pname), b) in enumerate(zip(params, base)):
            for args, setup, cleanup in self.variants(ptype, pname, b, i):
                a = list(args0)
                a[i] = args
                self.call(ret, name, params, a, setup0 + setup, cleanup)
        self.emit("    functions++;")
        self.emit("}")
        self.emit("")

    @staticmethod
    def poison(elem, n):
        """(index, value) of the poisoned copies of an array of `n` elements."""
        if elem == "double":
            return [("0", "NAN"), (f"({n}) / 2", "INFINITY"), (f"({n}) - 1", "-INFINITY")]
        if elem == "uint32_t":
            return [("0", "UINT32_MAX"), ("0", "0x80000000u")]
        return [("0", "SIZE_MAX"), ("0", "SIZE_MAX / 2")]

    def variants(self, ptype, pname, b, i):
        """(argument, setup, cleanup) for each bad value of parameter i."""
        if ptype == "sg_progress_fn":
            return [(cb, [], []) for cb in CALLBACKS]
        if pname == "user_data":
            return [("(void *)0x1", [], [])]
        if ptype == "bool":
            return [("true" if b == "false" else "false", [], [])]
        if b == "STRUCT":
            st = re.sub(r"\bconst\b", "", ptype).rstrip("*").strip()
            out = [("NULL", [], [])]
            ptrs = [f for t, f, d in self.structs[st] if t.endswith("*")]
            for g in GARBAGE:
                s = [f"{st} g{i}; memset(&g{i}, {g}, sizeof g{i});"]
                s += [f"g{i}.{f} = NULL;" for f in ptrs]
                out.append((f"&g{i}", s, []))
            for path, ftype in leaves(self.structs, st):
                if ftype.endswith("*"):
                    arr, n = STRUCT_ARRAYS[(st, path)]
                    elem = re.sub(r"\bconst\b", "", ftype).rstrip("*").strip()
                    for at, v in self.poison(elem, n):
                        d = {"double": "dup_d", "uint32_t": "dup_u", "size_t": "dup_z"}[elem]
                        out.append((f"&s{i}", [f"{elem} *p{i} = {d}({arr}, {n}, {at}, {v});",
                                               f"s{i}.{path} = p{i};"], [f"free(p{i});"]))
                if ftype == "bool":
                    out.append((f"&s{i}", [f"((unsigned char *)&s{i})[offsetof({st}, {path})] = 2;"], []))
                for v in bad_values(ftype):
                    out.append((f"&s{i}", [f"s{i}.{path} = {v};"], []))
            return out
        if b.startswith("ARR:"):
            _, arr, n = b.split(":")
            elem = re.sub(r"\bconst\b", "", ptype).rstrip("*").strip()
            out = [("NULL", [], [])]
            d = {"double": "dup_d", "uint32_t": "dup_u", "size_t": "dup_z"}[elem]
            for at, v in self.poison(elem, n):
                out.append((f"c{i}", [f"{elem} *c{i} = {d}({arr}, {n}, {at}, {v});"],
                            [f"free(c{i});"]))
            return out
        if ptype.endswith("*") or b in ("OUT", "BUF"):
            return [] if b == "NULL" else [("NULL", [], [])]
        if ptype in ("size_t", "uint32_t", "double"):
            return [(v, [], []) for v in bad_values(ptype) if v != b]
        raise SystemExit(f"storm.py: no bad values for {ptype} {pname}")


def main():
    header, out = sys.argv[1], sys.argv[2]
    opaque, structs, funcs = parse(header)
    names = [f[1] for f in funcs]
    missing = [n for n in names if n not in BASELINE]
    stale = [n for n in BASELINE if n not in names]
    if missing or stale:
        raise SystemExit(f"storm.py: BASELINE is out of date: missing {missing}, stale {stale}")
    g = Gen(opaque, structs)
    g.emit(PRELUDE)
    for ret, name, params in funcs:
        g.function(ret, name, params, BASELINE[name])
    g.emit("int main(void) {")
    g.emit('    if (!setup()) { fprintf(stderr, "storm: setup failed: %s\\n", last_error()); return 2; }')
    for _, name, _ in funcs:
        g.emit(f"    storm_{name}();")
    g.emit("    teardown();")
    g.emit(f'    printf("storm: %zu calls over %zu of {len(funcs)} functions, %zu SG_PANIC, %zu findings\\n",')
    g.emit("           calls, functions, panics, findings);")
    g.emit(f"    return findings == 0 && functions == {len(funcs)} ? 0 : 1;")
    g.emit("}")
    open(out, "w").write("\n".join(g.lines) + "\n")
    print(f"storm.py: {g.n} calls over {len(funcs)} functions written to {out}")


if __name__ == "__main__":
    main()
