using System.Runtime.CompilerServices;

// The tests check the struct layouts and call the raw functions.
[assembly: InternalsVisibleTo("SpringGrid.Native.Tests")]
// The plugin uses internal helpers (Interop counts) that are no public promise.
[assembly: InternalsVisibleTo("SpringGrid.Grasshopper")]
