using System.Runtime.CompilerServices;

// The tests check the struct layouts and call the raw functions.
[assembly: InternalsVisibleTo("SpringGrid.Native.Tests")]
