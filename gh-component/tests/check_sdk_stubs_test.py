#!/usr/bin/env python3
"""Tests of check_sdk_stubs.py: the real stand-ins pass, and each way a stand-in can drift from the
SDK (an invented member, a wrong parameter count, type or return type, an out parameter counted,
a setter or a constructor the SDK lacks, a static mismatch, a wrong base class, a wrong enum value, an unused
allow-list entry) is caught with its message.

Usage: check_sdk_stubs_test.py PYI_ROOT STUB_DIR
"""
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_sdk_stubs  # noqa: E402

PYI_ROOT = STUB_DIR = None

# (file under sdk-stubs, text, replacement, expected fragment of the problem line)
MUTATIONS = [
    ("invented method", "Grasshopper/Kernel.Plugin.cs",
     "public static bool IsEscapeKeyDown()", "public static bool IsEscapeKeyPressed()",
     "method Grasshopper.Kernel.GH_Document.IsEscapeKeyPressed/0: no such method"),
    ("parameter count", "Rhino/Geometry.Brep.cs",
     "public Point3d PointAt(double u, double v)", "public Point3d PointAt(double u, double v, double w)",
     "method Rhino.Geometry.Surface.PointAt/3: the typed stubs' overloads take [2]"),
    ("out parameters passed in", "Rhino/Geometry.Brep.cs",
     "ClosestPoint(Point3d testPoint, out double u, out double v)", "ClosestPoint(Point3d testPoint, double u, double v)",
     "method Rhino.Geometry.Surface.ClosestPoint/3"),
    ("parameter type", "Grasshopper/Kernel.Plugin.cs",
     "AddCategorySymbolName(string fullCategoryName, char symbol)", "AddCategorySymbolName(string fullCategoryName, int symbol)",
     "AddCategorySymbolName/2 (str, int) -> None: the typed stubs' overloads are (str, str) -> None"),
    ("return type", "Rhino/Geometry.Brep.cs",
     "public Interval Domain(int direction)", "public Point3d Domain(int direction)",
     "Surface.Domain/1 (int) -> Point3d: the typed stubs' overloads are (int) -> Interval"),
    ("property type", "Rhino/Geometry.Brep.cs",
     "public double Area", "public int Area",
     "property Area is int, the typed stubs' is float"),
    ("setter the SDK lacks", "Rhino/Geometry.Brep.cs",
     "public double Area { get { throw null; } }", "public double Area { get { throw null; } set { throw null; } }",
     "property Area has a setter, the typed stubs' is read-only"),
    ("static mismatch", "Grasshopper/Kernel.Plugin.cs",
     "public static bool IsEscapeKeyDown()", "public bool IsEscapeKeyDown()",
     "method Grasshopper.Kernel.GH_Document.IsEscapeKeyDown/0 is not static"),
    ("implicit public constructor", "Rhino/Rhino.cs",
     "internal RhinoDoc() { }", "",
     "Rhino.RhinoDoc (Rhino/Rhino.cs): constructor with 0 parameters"),
    ("wrong base class", "Rhino/Geometry.Brep.cs",
     "public class BrepFace : SurfaceProxy", "public class BrepFace : Surface",
     "derives from Surface, the typed stubs' BrepFace from SurfaceProxy"),
    ("enum value", "Grasshopper/Kernel.Plugin.cs",
     "Remark = 255,", "Remark = 30,",
     "enum member Remark = 30, the typed stubs say 255"),
    ("invented type", "Rhino/Geometry.Values.cs",
     "public enum BrepLoopType", "public enum BrepLoopKind",
     "no type BrepLoopKind in the typed stubs' module Rhino.Geometry"),
    ("protected member off the allow-list", "Grasshopper/Kernel.Component.cs",
     "protected abstract void SolveInstance(IGH_DataAccess DA);",
     "protected abstract void SolveInstance(IGH_DataAccess DA);\n        protected virtual void BeforeSolve() { }",
     "method Grasshopper.Kernel.GH_Component.BeforeSolve/0: no such method"),
    ("unused allow-list entry", "Grasshopper/Kernel.Component.cs",
     "public int AddIntervalParameter(string name, string nickname, string description, GH_ParamAccess access) { return Add(new StubParam(name, access, null)); }", "",
     "allow-list entry Grasshopper.Kernel.GH_Component.GH_InputParamManager::AddIntervalParameter/4 is used by no stand-in"),
    ("missing header", "Rhino/Rhino.cs",
     "// Compile-time stand-ins", "// Stand-ins",
     "no header saying these are stand-ins"),
]


class CheckSdkStubs(unittest.TestCase):
    def test_the_stand_ins_match(self):
        ntypes, nmembers, nvalues, nallowed, problems = check_sdk_stubs.check(PYI_ROOT, STUB_DIR)
        self.assertEqual(problems, [])
        self.assertGreater(ntypes, 40)
        self.assertGreater(nmembers, 150)
        self.assertGreater(nvalues, 10)
        self.assertEqual(nallowed, len(check_sdk_stubs.ALLOWED))

    def test_every_drift_is_caught(self):
        for label, rel, old, new, expected in MUTATIONS:
            with self.subTest(label):
                tmp = tempfile.mkdtemp()
                try:
                    copy = os.path.join(tmp, "sdk-stubs")
                    shutil.copytree(STUB_DIR, copy)
                    path = os.path.join(copy, rel)
                    text = check_sdk_stubs.read_text(path)
                    self.assertEqual(text.count(old), 1, "mutation %r: %r must occur once in %s" % (label, old, rel))
                    with open(path, "w", encoding="utf-8") as f:
                        f.write(text.replace(old, new))
                    problems = check_sdk_stubs.check(PYI_ROOT, copy)[-1]
                    self.assertTrue(any(expected in p for p in problems),
                                    "mutation %r not caught as %r; problems: %s" % (label, expected, problems))
                finally:
                    shutil.rmtree(tmp)


if __name__ == "__main__":
    PYI_ROOT, STUB_DIR = sys.argv[1], sys.argv[2]
    unittest.main(argv=sys.argv[:1], verbosity=1)
