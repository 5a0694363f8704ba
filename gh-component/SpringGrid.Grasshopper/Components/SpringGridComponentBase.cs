// Compiled here against the Grasshopper stand-ins (sdk-stubs/, tests/run.sh); built for Rhino with the real SDK.
// What every SpringGrid component shares: the tab, icons, Core findings and binding exceptions
// as runtime messages, Esc to cancel, the coefficient inputs. Components stay thin: guard
// returns, Rhino types to arrays, one binding call, arrays to Rhino types.
using System;
using System.Drawing;
using Grasshopper.Kernel;
using SpringGrid.Grasshopper.Core;
using SpringGrid.Native;

namespace SpringGrid.Grasshopper.Components
{
    public abstract class SpringGridComponentBase : GH_Component
    {
        private readonly string iconName;

        protected SpringGridComponentBase(string name, string nickname, string description, string subcategory, string iconName)
            : base(name, nickname, description, PluginInfo.Category, subcategory)
        {
            this.iconName = iconName;
        }

        protected override Bitmap Icon => Icons.Load(iconName);

        /// <summary>Shows every finding; true if there was an Error (the caller returns).</summary>
        internal bool Report(Findings findings)
        {
            foreach (var m in findings.Messages) AddRuntimeMessage(ToGh(m.Level), m.Text);
            return findings.HasErrors;
        }

        internal void Report(Core.Message m) { AddRuntimeMessage(ToGh(m.Level), m.Text); }

        internal static GH_RuntimeMessageLevel ToGh(Level level)
        {
            switch (level)
            {
                case Level.Remark: return GH_RuntimeMessageLevel.Remark;
                case Level.Warning: return GH_RuntimeMessageLevel.Warning;
                default: return GH_RuntimeMessageLevel.Error;
            }
        }

        /// <summary>Runs a binding call; any exception becomes one runtime message (Core.RuntimeMessages)
        /// and null is returned.</summary>
        protected T Run<T>(Func<T> call) where T : class
        {
            try
            {
                return call();
            }
            catch (Exception e) when (e is SpringGridException || e is ArgumentException
                || e is InvalidOperationException || e is DllNotFoundException)
            {
                Report(Core.RuntimeMessages.FromException(e));
                return null;
            }
        }

        /// <summary>Progress callback of every long call: Esc cancels (the call then throws
        /// SpringGridException Cancelled, shown as the Warning "cancelled").</summary>
        protected static bool KeepGoing(Stage stage, long iteration, double residual)
        {
            return !GH_Document.IsEscapeKeyDown();
        }

        protected static double ModelTolerance
        {
            get
            {
                var doc = Rhino.RhinoDoc.ActiveDoc;
                return doc != null ? doc.ModelAbsoluteTolerance : 0.001;
            }
        }

        // ---- the spring coefficient inputs shared by Spring Grid and Relax Grid

        // private protected: GH_InputParamManager is a protected nested type of GH_Component and
        // NumberRule is internal, so neither internal nor protected compiles (CS0051).
        private protected void RegisterRelaxInputs(GH_InputParamManager p)
        {
            AddNumber(p, "k_g", "kg", "Grid-edge springs, N/m (Eq. 3); paper 260-300", Rules.Kg);
            AddNumber(p, "k_f", "kf", "Face-edge springs, N/m (Eq. 5); paper 260-300", Rules.Kf);
            AddNumber(p, "k_v", "kv", "Visual springs on quad diagonals, N/m (Eq. 6); paper 260-300", Rules.Kv);
            AddNumber(p, "Drag", "D", "Drag coefficient k_ve, kg/s (Eq. 12); paper 25-30", Rules.Drag);
            AddNumber(p, "k_fair", "kF", "Fairness springs along grid lines, N/m; 0 turns them off", Rules.KFair);
            int i = p.AddIntegerParameter("Max iterations", "It", "Step limit of the relaxation, a guard: it stops on its residual (1-1000000)", GH_ParamAccess.item, Rules.RelaxationSteps.Default);
            p[i].Optional = true;
        }

        /// <summary>Reads the inputs registered by <see cref="RegisterRelaxInputs"/> starting at <paramref name="first"/>.</summary>
        internal static RelaxInputs ReadRelaxInputs(IGH_DataAccess da, int first)
        {
            var r = new RelaxInputs();
            da.GetData(first, ref r.Kg);
            da.GetData(first + 1, ref r.Kf);
            da.GetData(first + 2, ref r.Kv);
            da.GetData(first + 3, ref r.Drag);
            da.GetData(first + 4, ref r.KFair);
            da.GetData(first + 5, ref r.MaxIterations);
            return r;
        }

        internal const int RelaxInputCount = 6;

        private protected static void AddNumber(GH_InputParamManager p, string name, string nick, string description, NumberRule rule)
        {
            int i = p.AddNumberParameter(name, nick, description + " (default " + NumberRule.Fmt(rule.Default) + ")", GH_ParamAccess.item, rule.Default);
            p[i].Optional = true;
        }
    }

    /// <summary>The 24x24 PNG icons embedded by the csproj (Icons/*.png, made by Icons/make_icons.py).</summary>
    internal static class Icons
    {
        internal static Bitmap Load(string name)
        {
            using (var s = typeof(Icons).Assembly.GetManifestResourceStream("SpringGrid.Grasshopper.Icons." + name + ".png"))
            {
                if (s == null) return null;
                using (var b = new Bitmap(s)) return new Bitmap(b); // GDI+ needs the stream alive: copy
            }
        }
    }
}
