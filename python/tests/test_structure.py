"""springgrid.structure against independent answers: section properties and tributary areas by
hand, a cantilever's PL^3/3EI, a pinned column's Euler load, a shallow two-bar arch's
snap-through load, and the Sun Valley's capacities ordered by tube size.

Needs openseespy (python/tests/run_structure.sh installs it). Without it the module is
skipped, except under SPRINGGRID_REQUIRE_OPENSEES=1 (run_structure.sh), where it fails."""

import json
import math
import os
import subprocess
import sys

import pytest

np = pytest.importorskip("numpy")
# through springgrid's ops(), which preloads OpenBLAS when found (before openseespy loads)
from springgrid.structure import opensees as osb  # noqa: E402

if os.environ.get("SPRINGGRID_REQUIRE_OPENSEES"):
    osb.ops()  # an error here fails the run, as it should
else:
    try:
        osb.ops()
    except ImportError as e:
        pytest.skip(f"openseespy not usable: {e}", allow_module_level=True)

import springgrid as sg  # noqa: E402
from springgrid import structure as st  # noqa: E402

E = 2.1e8  # kN/m2
TUBE = st.Tube(180, 12)


def test_tube_properties_by_hand():
    t = st.Tube.parse("180x12")
    assert t == TUBE and t.label == "180x12"
    # thin-wall identity: A = pi (D - t) t exactly for a circular tube
    assert math.isclose(t.area, math.pi * 0.168 * 0.012, rel_tol=1e-12)
    # I = A (D^2 + d^2) / 16
    assert math.isclose(t.inertia, t.area * (0.18 ** 2 + 0.156 ** 2) / 16, rel_tol=1e-12)
    assert math.isclose(t.section_modulus, t.inertia / 0.09, rel_tol=1e-12)
    with pytest.raises(ValueError):
        st.Tube.parse("180")
    with pytest.raises(ValueError):
        st.Tube(100, 60)


def test_tributary_areas_and_boundary_of_a_hand_made_grid():
    # 2 x 2 unit quads on a 3 x 3 node square: corners get 1/4, edge mids 1/2, centre 1
    nodes = [(i, j, 0.0) for j in range(3) for i in range(3)]
    cells = [[0, 1, 4, 3], [1, 2, 5, 4], [3, 4, 7, 6], [4, 5, 8, 7]]
    share = st.tributary_areas(nodes, cells)
    assert np.allclose(share, [0.25, 0.5, 0.25, 0.5, 1.0, 0.5, 0.25, 0.5, 0.25])
    f = st.frame_from_grid((nodes, cells))
    assert len(f.members) == 12
    assert sorted(f.supports) == [0, 1, 2, 3, 5, 6, 7, 8]  # all but the centre
    assert np.allclose(f.total_load, [0, 0, -4.0])
    assert f.supports[0] == st.HINGED
    fixed = st.frame_from_grid((nodes, cells), supports="fixed", support_nodes=[0, 2, 6, 8])
    assert sorted(fixed.supports) == [0, 2, 6, 8] and fixed.supports[0] == st.FIXED
    # a triangle's thirds, on a sloped plane the surface area
    tri = st.tributary_areas([(0, 0, 0), (2, 0, 0), (0, 2, 2)], [[0, 1, 2]])
    assert np.allclose(tri, [math.sqrt(8) / 3] * 3)
    plan = st.tributary_areas([(0, 0, 0), (2, 0, 0), (0, 2, 2)], [[0, 1, 2]], plan=True)
    assert np.allclose(plan, [2 / 3] * 3)


def test_cantilever_tip_deflection_is_pl3_over_3ei():
    L, P = 4.0, 10.0
    f = st.Frame(nodes=[[0, 0, 0], [L, 0, 0]], members=[[0, 1]], supports={0: st.FIXED},
                 loads=[[0, 0, 0], [0, 0, -P]])
    r = st.linear(f, tube=TUBE)
    exact = P * L ** 3 / (3 * E * TUBE.inertia)
    assert abs(r.max_deflection / exact - 1) < 0.02
    assert r.max_displacement_node == 1
    # statics: the reaction is the load, and the root section's stress P L / W
    assert r.balance_error < 1e-9
    assert np.allclose(r.reactions[0][:3], [0, 0, P])
    # root moment about y balances the load's (L, 0, 0) x (0, 0, -P) = (0, P L, 0)
    assert math.isclose(r.reactions[0][4], -P * L, rel_tol=1e-9)
    assert abs(r.max_utilisation / (P * L / TUBE.section_modulus / 235e3) - 1) < 1e-6


def _column(L, members):
    nodes = [[0.0, 0.0, L * k / members] for k in range(members + 1)]
    return st.Frame(nodes=nodes, members=[[k, k + 1] for k in range(members)],
                    supports={0: (1, 1, 1, 0, 0, 1), members: (1, 1, 0, 0, 0, 0)},
                    loads=[[0, 0, 0]] * members + [[0, 0, -1.0]])


def test_pinned_column_reaches_the_euler_load():
    L = 8.0
    f = _column(L, 6)
    pe = st.euler_load(TUBE, L)
    # elastic, imperfection L/1000 from the first mode; the mid-height node's sway is the
    # control, pushed to L/10: the elastica's rise (+1.2 %) and the imperfection's lag
    # (-1 %) are both inside the 2 % asked
    r = st.ultimate_load(f, tube=TUBE, steel=st.Steel(elastic=True), imperfection=L / 1000,
                         divisions=1, max_displacement=L / 10)
    assert r.load_unit == "kN" and r.control[0] == 3 and r.control[1] in (1, 2)
    assert abs(r.ultimate_load / pe - 1) < 0.02, (r.ultimate_load, pe)
    # below Euler there is no buckling: half the load is carried at a small shortening
    half = np.interp(0.5 * pe, r.load[: int(np.argmax(r.load)) + 1],
                     r.displacement[: int(np.argmax(r.load)) + 1])
    assert half < 1.2 * 0.5 * pe * L / (E * TUBE.area)


def test_the_force_test_finds_the_same_euler_load_and_a_bad_test_name_is_refused():
    # "Unbalance" (a grid's default: out-of-balance force below 1e-5 of the applied load's
    # norm, or the displacement correction below 1e-8 x span) on the column of the test
    # above: where both tests converge they give the same curve, so the same Euler load
    L = 8.0
    f = _column(L, 6)
    kw = dict(tube=TUBE, steel=st.Steel(elastic=True), imperfection=L / 1000, divisions=1,
              max_displacement=L / 10)
    disp = st.ultimate_load(f, **kw)
    force = st.ultimate_load(f, test="Unbalance", **kw)
    assert disp.test == "NormDispIncr" and force.test == "Unbalance"
    assert abs(force.ultimate_load / st.euler_load(TUBE, L) - 1) < 0.02
    assert abs(force.ultimate_load / disp.ultimate_load - 1) < 1e-3, (force.ultimate_load,
                                                                      disp.ultimate_load)
    with pytest.raises(ValueError, match="test must be"):
        st.ultimate_load(f, test="NormUnbalance", **kw)


def test_auto_divisions_split_a_slender_compressed_member_and_it_reaches_the_euler_load():
    # a pinned 8 m column of two 4 m members (relative slenderness 0.72 each, compressed):
    # "auto" splits both into 3 elements (EN 1993-1-1 5.3.2(6): lambda_bar > 0.5), and the
    # 6 elements reach pi^2 EI / L^2 within the 2 % of the column test above
    L = 8.0
    f = _column(L, 2)
    pe = st.euler_load(TUBE, L)
    assert list(st.member_divisions(f, TUBE)) == [3, 3]
    assert np.allclose(st.slenderness(f, TUBE), 4.0 / TUBE.radius_of_gyration / 93.91,
                       rtol=1e-3)
    r = st.ultimate_load(f, tube=TUBE, steel=st.Steel(elastic=True), imperfection=L / 1000,
                         max_displacement=L / 10)
    assert list(r.divisions) == [3, 3] and r.model_size["elements"] == 6
    assert abs(r.ultimate_load / pe - 1) < 0.02, (r.ultimate_load, pe)
    assert r.unsplit_ncr == 0 and r.compression_ratio.max() > 0.2  # a quarter of 4 m's N_cr
    # one element per member cannot bow between the joints: it overshoots the Euler load by
    # far more than the 2 %, and says that its unsplit members went past N_cr / 4
    one = st.ultimate_load(f, tube=TUBE, steel=st.Steel(elastic=True), imperfection=L / 1000,
                           max_displacement=L / 10, divisions=1)
    assert one.ultimate_load > 1.1 * pe and one.unsplit_ncr > 0.25
    # stocky members (6 x 1.33 m, lambda_bar 0.24) and members in tension stay one element
    assert list(st.member_divisions(_column(L, 6), TUBE)) == [1] * 6
    pulled = st.Frame(nodes=f.nodes, members=f.members, supports=f.supports, loads=-f.loads)
    assert list(st.member_divisions(pulled, TUBE)) == [1, 1]
    assert list(st.member_divisions(f, TUBE, divisions=2)) == [2, 2]


def test_shallow_two_bar_arch_snaps_through_at_its_closed_form():
    # von Mises truss: bars pinned at the supports and at the apex, half-span a, rise h
    # (h = 4 radii of gyration: the bars do not buckle before the snap)
    h = 0.24
    f, closed = _two_bar_arch()
    r = st.ultimate_load(f, tube=TUBE, steel=st.Steel(elastic=True), imperfection=0,
                         divisions=3)
    assert r.peak_reached and r.stopped_by == "peak" and not r.lower_bound
    assert abs(r.ultimate_load / closed - 1) < 0.01, (r.ultimate_load, closed)
    # at the peak the apex has come down h (1 - 1/sqrt 3): short steps near the limit point
    # find it, not one of the long steps either side
    assert abs(r.ultimate_displacement / (h * (1 - 1 / math.sqrt(3))) - 1) < 0.03
    # and the run went on down the descending branch, past the peak by `drop`
    assert r.final_drop >= 0.05 and r.displacement[-1] > r.ultimate_displacement
    assert r.load[-1] < r.ultimate_load


def _two_bar_arch():
    a, h = 5.0, 0.24
    f = st.Frame(nodes=[[-a, 0, 0], [0, 0, h], [a, 0, 0]], members=[[0, 1], [1, 2]],
                 supports={0: (1, 1, 1, 1, 0, 1), 2: (1, 1, 1, 1, 0, 1),
                           1: (0, 1, 0, 1, 0, 1)},
                 loads=[[0, 0, 0], [0, 0, -1.0], [0, 0, 0]], pinned={1})
    return f, 2 * E * TUBE.area * h ** 3 / (3 * math.sqrt(3) * a ** 3)


def test_a_run_stopped_before_the_limit_point_is_a_lower_bound():
    f, closed = _two_bar_arch()
    r = st.ultimate_load(f, tube=TUBE, steel=st.Steel(elastic=True), imperfection=0,
                         max_steps=4)
    assert r.stopped_by == "max_steps" and r.lower_bound and not r.peak_reached
    assert r.ultimate_load < 0.9 * closed and r.load[-1] == r.ultimate_load
    table = st.Table([{"grid": "arch", "tube": "180x12", "ultimate": r.ultimate_load,
                       "lower_bound": r.lower_bound, "stopped_by": r.stopped_by}])
    assert f"| >= {r.ultimate_load:.2f} |" in table.markdown()


def _plastic_cantilever(L):
    return st.Frame(nodes=[[0, 0, 0], [L, 0, 0]], members=[[0, 1]], supports={0: st.FIXED},
                    loads=[[0, 0, 0], [0, 0, -1.0]])


def test_a_deformation_limit_sets_the_capacity_when_no_limit_point_comes_first():
    # an elastic cantilever has no limit point; stopped at a tip deflection of L / 200 the
    # capacity is the load there, interpolated on the step, against P = 3 E I d / L^3 (48
    # fibres around: 12 place them inside the wall's mean circle and lose 2.3 % of I)
    L, d = 4.0, 0.02
    r = st.ultimate_load(_plastic_cantilever(L), tube=TUBE, steel=st.Steel(elastic=True),
                         imperfection=0, deformation_limit=d, fibers=(48, 2))
    assert r.stopped_by == "deformation_limit" and r.criterion == "deformation limit"
    assert not r.lower_bound and not r.peak_reached
    assert r.ultimate_displacement == d and r.displacement[-2] < d <= r.displacement[-1]
    exact = 3 * E * TUBE.inertia * d / L ** 3
    assert abs(r.ultimate_load / exact - 1) < 0.005, (r.ultimate_load, exact)
    row = {"grid": "cantilever", "tube": "180x12", "ultimate": r.ultimate_load,
           "lower_bound": r.lower_bound, "criterion": r.criterion}
    assert f"| {r.ultimate_load:.2f} |" in st.Table([row]).markdown()
    # a hand-made frame has no deformation limit by default: the same run goes on to its
    # step limit, a lower bound
    free = st.ultimate_load(_plastic_cantilever(L), tube=TUBE, steel=st.Steel(elastic=True),
                            imperfection=0, max_steps=6)
    assert free.deformation_limit == 0 and free.stopped_by == "max_steps" and free.lower_bound


def test_plastic_hinge_of_a_cantilever_is_reached_and_a_stop_short_of_it_is_a_lower_bound():
    # a tip load on a 4 m cantilever: first yield at W fy / L, collapse at the plastic
    # moment Z fy / L, Z = (D^3 - d^3) / 6 for a tube (shape factor 1.31 for 180 x 12)
    L, fy = 4.0, 235e3
    f = _plastic_cantilever(L)
    plastic = fy * (0.18 ** 3 - 0.156 ** 3) / 6 / L
    r = st.ultimate_load(f, tube=TUBE, imperfection=0)
    assert r.stopped_by == "plateau" and not r.lower_bound
    assert abs(r.ultimate_load / plastic - 1) < 0.01, (r.ultimate_load, plastic)
    assert abs(r.first_yield_load / (fy * TUBE.section_modulus / L) - 1) < 0.01
    # "auto" keeps this member (in bending, no compression) in one element; the paper's
    # three give the same hinge
    assert list(r.divisions) == [1]
    r3 = st.ultimate_load(f, tube=TUBE, imperfection=0, divisions=3)
    assert r3.stopped_by == "plateau" and abs(r3.ultimate_load / plastic - 1) < 0.01
    # bilinear perfectly plastic steel (Steel01, no hardening at all) makes the hinge's
    # fiber section singular: forceBeamColumn in 3 elements cannot go on, and without
    # recoveries the run says so
    epp = st.ultimate_load(f, tube=TUBE, imperfection=0, recovery=(), divisions=3,
                           steel=st.Steel(hardening=0.0, model="Steel01"))
    assert epp.stopped_by == "no_convergence" and epp.lower_bound and not epp.peak_reached
    assert epp.ultimate_load <= r3.ultimate_load * 1.001 and not epp.recoveries
    # with the recoveries, arc length takes the failed step and the run reaches the plateau
    rec = st.ultimate_load(f, tube=TUBE, imperfection=0, divisions=3,
                           steel=st.Steel(hardening=0.0, model="Steel01"))
    assert rec.recoveries and rec.recoveries[0][1] == "arc-length"
    assert rec.stopped_by == "plateau" and not rec.lower_bound
    # and the stalled run's lower bound is below the same steel's plateau too
    assert epp.ultimate_load <= rec.ultimate_load * 1.001
    assert abs(rec.ultimate_load / plastic - 1) < 0.01, (rec.ultimate_load, plastic)
    # a grid's default steel (plateau slope E / 1000, GRID_HARDENING) still makes a plastic
    # hinge: the plateau within 1 % of Z fy / L, above E / 10000's but by less than 1 %
    grid_steel = st.ultimate_load(f, tube=TUBE, imperfection=0,
                                  steel=st.Steel(hardening=st.GRID_HARDENING))
    assert r.steel.hardening == 1e-4 and grid_steel.steel.hardening == st.GRID_HARDENING
    assert grid_steel.stopped_by == "plateau"
    assert abs(grid_steel.ultimate_load / plastic - 1) < 0.01, (grid_steel.ultimate_load,
                                                                plastic)
    assert r.ultimate_load < grid_steel.ultimate_load < 1.01 * r.ultimate_load


@pytest.fixture(scope="module")
def coarse_sunvalley():
    # the Sun Valley at a 6 m edge (264 nodes) keeps the suite quick; the full grid (2.5 m,
    # 1,450 nodes) is the batch command's
    with sg.Surface.example("sunvalley") as s:
        return sg.generate(s, edge_length=6.0)


def test_sunvalley_linear_statics(coarse_sunvalley):
    r = st.linear(coarse_sunvalley, tube=TUBE, load=2.0, self_weight=True)
    f = st.frame_from_grid(coarse_sunvalley)
    weight = TUBE.area * 78.5 * f.member_lengths().sum()
    assert np.allclose(r.applied_total[2], 2.0 * f.total_load[2] - weight)
    assert r.balance_error < 1e-9
    assert 0 < r.max_deflection < f.span / 100 and 0 < r.max_utilisation < 1


def test_sunvalley_capacity_grows_with_the_tube(coarse_sunvalley, tmp_path):
    table = st.compare({"sunvalley M4": coarse_sunvalley}, ["180x12", "219x12", "245x12"])
    ult = [row["ultimate"] for row in table.rows]
    assert ult[0] < ult[1] < ult[2], ult
    for row, res in zip(table.rows, table.results):
        assert res.first_yield_load is not None and 0 < res.first_yield_load < res.ultimate_load
        # a grid's defaults: the force test and the E / 1000 plateau slope
        assert res.test == "Unbalance" and res.steel.hardening == st.GRID_HARDENING
        assert not res.lower_bound, (res.stopped_by, res.ultimate_load)
        assert row["utilisation"] > 0 and row["steel_t"] > 0
    assert table.markdown().count("\n") == 5 and "245x12" in table.csv()
    png = st.plot_curves(table.results, str(tmp_path / "curves.png"))
    assert os.path.getsize(png) > 10_000


def test_a_grids_solver_is_mumps_and_umfpack_follows_the_same_curve(coarse_sunvalley):
    # a grid's default linear solver is GRID_SYSTEM (Mumps: its iterations are cheaper on a
    # large grid); a hand-made frame's is UmfPack. Both pivoting LUs, they follow the same
    # path: the same steps to the same loads (the first 8 steps, past first yield)
    mumps = st.ultimate_load(coarse_sunvalley, tube="219x12", max_steps=8)
    umf = st.ultimate_load(coarse_sunvalley, tube="219x12", max_steps=8, system="UmfPack")
    assert mumps.system == st.GRID_SYSTEM == "Mumps" and umf.system == "UmfPack"
    assert mumps.first_yield_load is not None and mumps.recoveries == umf.recoveries
    assert len(mumps.load) == len(umf.load) == 10
    assert np.allclose(mumps.load, umf.load, rtol=1e-6), (mumps.load, umf.load)
    assert np.allclose(mumps.displacement, umf.displacement, rtol=1e-6)
    f, _ = _two_bar_arch()
    assert st.ultimate_load(f, tube=TUBE, steel=st.Steel(elastic=True), imperfection=0,
                            max_steps=2).system == "UmfPack"


def test_batch_command_on_an_obj_grid(tmp_path):
    from springgrid.structure.__main__ import main

    # a shallow dome of 4 x 4 quads, 12 m square, 1.5 m rise
    n = 4
    lines = []
    for j in range(n + 1):
        for i in range(n + 1):
            x, y = 3.0 * i - 6, 3.0 * j - 6
            lines.append(f"v {x} {y} {1.5 * (1 - (x * x + y * y) / 72)}")
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i + 1
            lines.append(f"f {a} {a + 1} {a + n + 2} {a + n + 1}")
    obj = tmp_path / "dome.obj"
    obj.write_text("\n".join(lines) + "\n")
    out = tmp_path / "out"
    assert main(["--grid", str(obj), "--tubes", "180x12", "--out", str(out), "--quiet"]) == 0
    assert (out / "structure.csv").read_text().startswith("grid,tube")
    assert (out / "load-displacement.svg").exists() and (out / "load-displacement.png").exists()


def test_openblas_dir_is_the_variable_then_the_venv_then_the_system_and_needs_both_files(
        tmp_path):
    def lib_dir(name, files=osb.OPENBLAS_LIBS):
        d = tmp_path / name
        d.mkdir(parents=True)
        for f in files:
            (d / f).write_bytes(b"")
        return str(d)

    venv = tmp_path / "venv"
    system = lib_dir("system")
    env_dir = lib_dir("env")
    half = lib_dir("half", files=["libblas.so.3"])

    def find(environ):
        return osb.openblas_dir(environ, prefix=str(venv), system_dirs=[system])

    assert find({}) == system  # nothing in the venv: Debian's libopenblas0-serial
    venv_dir = lib_dir("venv/lib/openblas-serial")
    assert find({}) == venv_dir  # run_structure.sh's copy in the venv comes first
    assert find({osb.OPENBLAS_ENV: env_dir}) == env_dir  # the variable before both
    for off in ("none", "0", "off", ""):  # switched off: the system BLAS
        assert find({osb.OPENBLAS_ENV: off}) is None
    assert find({osb.OPENBLAS_ENV: half}) is None  # libblas.so.3 without liblapack.so.3
    assert osb.openblas_dir({}, prefix=str(tmp_path / "nothing"), system_dirs=[half]) is None


def _child_run(openblas):
    """In a fresh process with SPRINGGRID_OPENBLAS=`openblas`: the directory preloaded, the
    BLAS / LAPACK libraries mapped, and 4 steps of the coarse Sun Valley's GMNAI."""
    code = """if True:
        import json
        import springgrid as sg
        from springgrid import structure as st
        from springgrid.structure import opensees as osb
        with sg.Surface.example("sunvalley") as s:
            grid = sg.generate(s, edge_length=6.0)
        r = st.ultimate_load(grid, tube="219x12", max_steps=4)
        print("RESULT " + json.dumps([osb.preload_openblas(), osb.blas_libraries(),
                                      [float(x) for x in r.load]]))
    """
    env = dict(os.environ, **{osb.OPENBLAS_ENV: openblas})
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                         text=True, timeout=600, check=True).stdout
    line = [x for x in out.splitlines() if x.startswith("RESULT ")][-1]
    return json.loads(line[len("RESULT "):])


def test_opensees_runs_on_openblas_when_present_and_on_the_system_blas_when_not():
    # run_structure.sh unpacks Debian's libopenblas0-serial into the venv (and sets
    # SPRINGGRID_REQUIRE_OPENBLAS when it did); ops() preloads it before openseespy, so
    # Mumps' dgemm_ / dtrsm_ and OpenSees' LAPACK are OpenBLAS's, with the same results
    found = osb.openblas_dir({})
    if found is None:
        if os.environ.get("SPRINGGRID_REQUIRE_OPENBLAS"):
            pytest.fail("no OpenBLAS found though SPRINGGRID_REQUIRE_OPENBLAS is set")
        pytest.skip("no OpenBLAS (libopenblas0-serial) in the venv or the system")
    pre, libs, load = _child_run(found)
    assert pre == found
    assert any(os.path.basename(p).startswith("libopenblas") for p in libs), libs
    # every BLAS / LAPACK mapped is OpenBLAS's: not the system's reference libblas.so.3 nor
    # openseespy's bundled liblapack.so.3
    assert libs and all(p.startswith(found + os.sep) for p in libs), libs
    pre_off, libs_off, load_off = _child_run("none")
    assert pre_off is None
    assert not any(p.startswith(found + os.sep) for p in libs_off), libs_off
    assert any(os.path.basename(p).startswith("libblas.so") for p in libs_off), libs_off
    assert len(load) == len(load_off) == 6
    assert np.allclose(load, load_off, rtol=1e-9, atol=0), (load, load_off)
