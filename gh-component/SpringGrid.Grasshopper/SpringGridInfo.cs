// Not compiled here (needs the Grasshopper SDK); see gh-component/README.md.
using System;
using Grasshopper.Kernel;

namespace SpringGrid.Grasshopper
{
    public sealed class SpringGridInfo : GH_AssemblyInfo
    {
        public override string Name => "SpringGrid";
        public override string Description => "Regular, fluent grids on free-form surfaces for grid-shell roofs.";
        // Never change once released.
        public override Guid Id => new Guid("5b0c7f0e-3c57-4c52-9a51-6f3b2d1e8a01");
        public override string Version => "0.1.0";
    }
}
