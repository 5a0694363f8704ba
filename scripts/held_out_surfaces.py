"""The held-out surfaces (never used for tuning), shared by held_out.py, uniform_table.py and
planar_table.py:
a twisted arched strip tapering 26 m -> 9 m over 45 m (twist 25 deg) and a skewed saddle whose
waist narrows 1:3.5 off centre, each written as an OBJ mesh by `write`."""
import math


def write(path, f, nu=90, nv=40):
    with open(path, "w") as o:
        for j in range(nv + 1):
            for i in range(nu + 1):
                x, y, z = f(i / nu, j / nv)
                o.write(f"v {x:.6f} {y:.6f} {z:.6f}\n")
        for j in range(nv):
            for i in range(nu):
                a = j * (nu + 1) + i + 1
                o.write(f"f {a} {a + 1} {a + nu + 2}\nf {a} {a + nu + 2} {a + nu + 1}\n")


def twisted_taper(u, v):
    w = 26.0 + (9.0 - 26.0) * u
    t = math.radians(25.0) * u
    s = (v - 0.5) * w
    return 45.0 * u, s * math.cos(t), 6.0 * math.sin(math.pi * u) + s * math.sin(t)


def skew_waist(u, v):
    w = 21.0 * (1 - 0.714 * math.exp(-((u - 0.35) / 0.2) ** 2))
    s = (v - 0.5) * w + 4.0 * u
    return 36.0 * u, s, 0.004 * ((36.0 * u - 18) ** 2 - 1.5 * s ** 2)


SURFACES = [("twisted-taper", twisted_taper), ("skew-waist", skew_waist)]


EXAMPLES = [
    "patch", "waist", "saddle", "taper", "sunvalley", "patch-hole", "patch-outline",
    "sunvalley-trimmed", "seven-sided", "three-sided",
]


def table_setup(root, out):
    """Builds the release `springgrid` binary and writes the held-out meshes into `out`; returns
    the binary's path and the tables' inputs: (name, arguments) for every built-in example,
    then each held-out surface at a 2 m edge."""
    import subprocess
    subprocess.run(["cargo", "build", "--release", "--quiet", "-p", "springgrid-cli"],
                   cwd=root, check=True)
    inputs = [(e, ["--example", e]) for e in EXAMPLES]
    for name, f in SURFACES:
        mesh = out / f"{name}.obj"
        write(mesh, f)
        inputs.append((f"{name} (held out)", [str(mesh), "--edge-length", "2"]))
    return str(root / "target" / "release" / "springgrid"), inputs
