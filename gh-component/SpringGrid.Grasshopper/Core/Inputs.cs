// Plain C# (no RhinoCommon): compiled and tested under Mono by gh-component/tests/run.sh.
// The components' input defaults and ranges, and the checks that turn out-of-range values into
// runtime messages before anything reaches the library. The defaults repeat the C header's
// (Grasshopper needs them when it registers the inputs, before the library is loaded); a test
// compares them with sg_generate_options_default() so they cannot drift.
using System;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Core
{
    /// <summary>A number input's default and its allowed and published ranges.</summary>
    internal sealed class NumberRule
    {
        public readonly string Name;
        public readonly double Default;
        /// <summary>Hard limits: outside them the input is an Error.</summary>
        public readonly double Min, Max;
        /// <summary>The paper's range (section 4.3): outside it the input is a Remark. NaN for none.</summary>
        public readonly double PaperMin, PaperMax;
        /// <summary>Whether Min itself is excluded (an open lower bound).</summary>
        public readonly bool MinExclusive;

        public NumberRule(string name, double def, double min, double max, bool minExclusive = false,
            double paperMin = double.NaN, double paperMax = double.NaN)
        {
            Name = name; Default = def; Min = min; Max = max; MinExclusive = minExclusive;
            PaperMin = paperMin; PaperMax = paperMax;
        }

        /// <summary>Adds an Error if <paramref name="value"/> is not finite or out of range (and
        /// returns false), a Remark if it is outside the paper's range.</summary>
        public bool Check(double value, Findings findings)
        {
            if (double.IsNaN(value) || double.IsInfinity(value))
            {
                findings.Error(Name + " must be a finite number, got " + value);
                return false;
            }
            bool low = MinExclusive ? value <= Min : value < Min;
            if (low || value > Max)
            {
                findings.Error(Name + " must be " + (MinExclusive ? "above " : "at least ") + Fmt(Min)
                    + (double.IsPositiveInfinity(Max) ? "" : " and at most " + Fmt(Max)) + ", got " + Fmt(value));
                return false;
            }
            if (!double.IsNaN(PaperMin) && (value < PaperMin || value > PaperMax))
                findings.Remark(Name + " = " + Fmt(value) + " is outside the paper's range " + Fmt(PaperMin) + "-" + Fmt(PaperMax));
            return true;
        }

        internal static string Fmt(double v) { return v.ToString("R", System.Globalization.CultureInfo.InvariantCulture); }
    }

    /// <summary>An integer input's default and range.</summary>
    internal sealed class IntRule
    {
        public readonly string Name;
        public readonly int Default, Min, Max;

        public IntRule(string name, int def, int min, int max) { Name = name; Default = def; Min = min; Max = max; }

        public bool Check(int value, Findings findings)
        {
            if (value < Min || value > Max)
            {
                findings.Error(Name + " must be from " + Min + " to " + Max + ", got " + value);
                return false;
            }
            return true;
        }
    }

    /// <summary>Defaults and ranges of every component input (the header's defaults and limits).</summary>
    internal static class Rules
    {
        public static readonly IntRule Lines = new IntRule("Lines (n)", 20, 1, 5000);
        public static readonly IntRule Polylines = new IntRule("Polylines (m)", 20, 1, 5000);
        /// <summary>Optional: no default; when given it replaces n and m.</summary>
        public static readonly NumberRule EdgeLength = new NumberRule("Edge length", double.NaN, 0, double.PositiveInfinity, minExclusive: true);
        public static readonly IntRule Pattern = new IntRule("Pattern", 4, 1, 4);
        public const bool SizeControl = false;
        /// <summary>0 auto (two boundary loops a ring, one loop with three corners three-sided, else a
        /// patch), 1 patch, 2 ring, 3 three-sided (SG_TOPOLOGY_*).</summary>
        public static readonly IntRule Topology = new IntRule("Topology", 0, 0, 3);
        /// <summary>Uniform member lengths (sg_generate_options.uniform, ABI 5): off by default.</summary>
        public const bool Uniform = false;

        public static readonly NumberRule Kg = new NumberRule("k_g (grid springs)", 280, 0, 1e9, paperMin: 260, paperMax: 300);
        public static readonly NumberRule Kf = new NumberRule("k_f (face springs)", 280, 0, 1e9, paperMin: 260, paperMax: 300);
        public static readonly NumberRule Kv = new NumberRule("k_v (visual springs)", 280, 0, 1e9, paperMin: 260, paperMax: 300);
        public static readonly NumberRule Drag = new NumberRule("Drag", 27, 0, 1e9, paperMin: 25, paperMax: 30);
        public static readonly NumberRule KFair = new NumberRule("k_fair (fairness springs)", 100, 0, 1e9);
        public static readonly IntRule RelaxationSteps = new IntRule("Max iterations", 10000, 1, 1000000);

        /// <summary>Grid Quality / false colour: 0 colours cells by q, 1 vertices by delta.</summary>
        public static readonly IntRule ColourBy = new IntRule("Colour by", 0, 0, 1);
    }

    /// <summary>The spring coefficients and step limit a Spring Grid or Relax Grid component read.</summary>
    internal sealed class RelaxInputs
    {
        public double Kg = Rules.Kg.Default, Kf = Rules.Kf.Default, Kv = Rules.Kv.Default;
        public double Drag = Rules.Drag.Default, KFair = Rules.KFair.Default;
        public int MaxIterations = Rules.RelaxationSteps.Default;

        public void Check(Findings f)
        {
            Rules.Kg.Check(Kg, f); Rules.Kf.Check(Kf, f); Rules.Kv.Check(Kv, f);
            Rules.Drag.Check(Drag, f); Rules.KFair.Check(KFair, f);
            Rules.RelaxationSteps.Check(MaxIterations, f);
        }

        /// <summary>Writes the inputs into <paramref name="o"/> (the library's defaults for the rest).</summary>
        public void ApplyTo(RelaxOptions o)
        {
            o.Coefficients.Kg = Kg; o.Coefficients.Kf = Kf; o.Coefficients.Kv = Kv;
            o.Coefficients.Drag = Drag; o.Coefficients.KFair = KFair;
            o.MaxIterations = MaxIterations;
        }
    }

    /// <summary>Everything the Spring Grid component reads, as plain values.</summary>
    internal sealed class SpringGridInputs
    {
        public int N = Rules.Lines.Default, M = Rules.Polylines.Default;
        /// <summary>NaN when the optional edge length input is empty.</summary>
        public double EdgeLength = double.NaN;
        public int Pattern = Rules.Pattern.Default;
        public bool SizeControl = Rules.SizeControl;
        public int Topology = Rules.Topology.Default;
        /// <summary>Uniform member lengths: one lattice of equal cells over a conformal map.</summary>
        public bool Uniform = Rules.Uniform;
        public readonly RelaxInputs Relax = new RelaxInputs();

        public bool ByEdgeLength
        {
            get { return !double.IsNaN(EdgeLength); }
        }

        /// <summary>Checks every value; Errors for out-of-range, a Remark when the edge length overrides n and m.</summary>
        public Findings Check(bool countsGiven)
        {
            var f = new Findings();
            Rules.Lines.Check(N, f);
            Rules.Polylines.Check(M, f);
            if (ByEdgeLength)
            {
                Rules.EdgeLength.Check(EdgeLength, f);
                if (countsGiven) f.Remark("Edge length is given: n and m are ignored");
            }
            Rules.Pattern.Check(Pattern, f);
            Rules.Topology.Check(Topology, f);
            // The library refuses size control with uniform lengths (a lattice of equal cells
            // grades itself); say so here, in the component's words.
            if (Uniform && SizeControl) f.Error("Uniform lengths grade the cells by themselves: turn Size control off");
            Relax.Check(f);
            return f;
        }

        /// <summary>Writes the inputs into <paramref name="o"/>, normally GenerateOptions.Default().</summary>
        public void ApplyTo(GenerateOptions o)
        {
            o.N = N;
            o.M = M;
            if (ByEdgeLength)
            {
                o.Size = SizeMode.EdgeLength;
                o.EdgeLength = EdgeLength;
            }
            else o.Size = SizeMode.Counts;
            o.Pattern = (Native.Pattern)Pattern;
            o.SizeControl = SizeControl;
            o.Topology = (Native.Topology)Topology;
            o.Uniform = Uniform;
            Relax.ApplyTo(o.Relaxation);
        }
    }

    internal static class Pins
    {
        /// <summary>LSCM pins from an optional integer list: empty means automatic (null); otherwise
        /// exactly two different vertex indices below <paramref name="vertexCount"/>.</summary>
        public static int[] Check(int[] pins, int vertexCount, Findings f)
        {
            if (pins == null || pins.Length == 0) return null;
            if (pins.Length != 2)
            {
                f.Error("Pins needs exactly 2 vertex indices (or none for automatic pins), got " + pins.Length);
                return null;
            }
            foreach (var p in pins)
                if (p < 0 || p >= vertexCount)
                {
                    f.Error("Pin " + p + " is not a vertex index (the mesh has " + vertexCount + " vertices)");
                    return null;
                }
            if (pins[0] == pins[1])
            {
                f.Error("The two pins must be different vertices, got " + pins[0] + " twice");
                return null;
            }
            return new[] { pins[0], pins[1] };
        }
    }
}
