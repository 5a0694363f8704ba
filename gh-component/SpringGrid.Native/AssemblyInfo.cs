using System.Runtime.CompilerServices;

// The tests check the struct layouts and call the raw functions.
[assembly: InternalsVisibleTo("SpringGrid.Native.Tests")]
// The plugin reaches the not-yet-native ABI 2 entry point (PendingAbi2.cs), which is no public promise.
[assembly: InternalsVisibleTo("SpringGrid.Grasshopper")]
