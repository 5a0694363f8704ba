// Compiled here against the Grasshopper stand-ins (sdk-stubs/, tests/run.sh); built for Rhino with the real SDK.
// (Inside namespace SpringGrid.Grasshopper the name "Grasshopper" means ours: the SDK is global::Grasshopper.)
using System;
using System.Drawing;
using Grasshopper.Kernel;
using SpringGrid.Grasshopper.Components;
using SpringGrid.Grasshopper.Core;

namespace SpringGrid.Grasshopper
{
    /// <summary>The plugin's identity; the values live in Core/PluginInfo.cs, where a test checks
    /// them against packaging/manifest.yml and Cargo.toml.</summary>
    public sealed class SpringGridInfo : GH_AssemblyInfo
    {
        public override string Name => PluginInfo.Name;
        public override string Description => PluginInfo.Description;
        public override Guid Id => new Guid(PluginInfo.AssemblyId);
        public override string Version => PluginInfo.Version;
        public override string AuthorName => PluginInfo.AuthorName;
        public override string AuthorContact => PluginInfo.AuthorContact;
        public override Bitmap Icon => Icons.Load("springgrid");
    }

    /// <summary>The SpringGrid tab's icon and symbol, registered when Grasshopper loads the plugin.</summary>
    public sealed class SpringGridCategory : GH_AssemblyPriority
    {
        public override GH_LoadingInstruction PriorityLoad()
        {
            var icon = Icons.Load("springgrid");
            if (icon != null) global::Grasshopper.Instances.ComponentServer.AddCategoryIcon(PluginInfo.Category, icon);
            global::Grasshopper.Instances.ComponentServer.AddCategorySymbolName(PluginInfo.Category, 'S');
            return GH_LoadingInstruction.Proceed;
        }
    }
}
