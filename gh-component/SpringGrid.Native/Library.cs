// Loading libspringgrid and checking its ABI version on first use.
using System;
using System.IO;
using System.Reflection;
using System.Runtime.InteropServices;

namespace SpringGrid.Native
{
    /// <summary>Facts about the loaded native library. Every public entry point of this binding
    /// calls <see cref="EnsureLoaded"/> first, so a mismatched libspringgrid fails with one clear
    /// error instead of corrupting memory through a changed struct layout.</summary>
    public static class Library
    {
        /// <summary>The <c>SG_ABI_VERSION</c> of the header this binding was written against.</summary>
        public const uint ExpectedAbiVersion = 5;

        private static readonly object Gate = new object();
        private static bool loaded;
        private static Exception loadError;

        /// <summary>The loaded library's version, e.g. "0.1.0".</summary>
        public static string Version
        {
            get { EnsureLoaded(); return Marshal.PtrToStringAnsi(NativeMethods.sg_version()); }
        }

        /// <summary>The loaded library's ABI version (equal to <see cref="ExpectedAbiVersion"/> once loaded).</summary>
        public static uint AbiVersion
        {
            get { EnsureLoaded(); return NativeMethods.sg_abi_version(); }
        }

        /// <summary>Name of a status code ("SG_OK", ...), from the library.</summary>
        public static string StatusName(Status status)
        {
            EnsureLoaded();
            return Interop.StatusName(status);
        }

        /// <summary>Locates the library once and checks its ABI version. Throws
        /// <see cref="DllNotFoundException"/> if it cannot be found and
        /// <see cref="InvalidOperationException"/> if its ABI differs; the same error on every later call.</summary>
        public static void EnsureLoaded()
        {
            lock (Gate)
            {
                if (loaded) return;
                if (loadError == null)
                {
                    try
                    {
                        NativeLoader.Register();
                        CheckAbi(NativeMethods.sg_abi_version());
                        loaded = true;
                        return;
                    }
                    catch (DllNotFoundException e)
                    {
                        loadError = new DllNotFoundException(
                            "the native library (springgrid.dll, libspringgrid.so or libspringgrid.dylib) was found "
                            + "neither next to SpringGrid.Native.dll (" + NativeLoader.AssemblyFolder
                            + ") nor on the system's library search path", e);
                    }
                    catch (Exception e)
                    {
                        loadError = e;
                    }
                }
                // Rethrow a fresh exception each time, the first as its inner exception.
                throw new InvalidOperationException("libspringgrid could not be used: " + loadError.Message, loadError);
            }
        }

        internal static void CheckAbi(uint loadedAbi)
        {
            if (loadedAbi != ExpectedAbiVersion)
                throw new InvalidOperationException(
                    "libspringgrid has ABI version " + loadedAbi + " but SpringGrid.Native was built for ABI version "
                    + ExpectedAbiVersion + ": install the libspringgrid that came with this plugin "
                    + "(the native library next to SpringGrid.Native.dll)");
        }
    }

    /// <summary>Makes <c>[DllImport("springgrid")]</c> find the native library in this assembly's
    /// folder (where the plugin installer puts it), before the system search path.</summary>
    internal static class NativeLoader
    {
        internal static string AssemblyFolder
        {
            get { return Path.GetDirectoryName(typeof(NativeLoader).Assembly.Location) ?? ""; }
        }

#if NET5_0_OR_GREATER
        private static bool registered;

        // .NET 5+ (Rhino 8): a resolver for our assembly's DllImports; falls back to the default search.
        internal static void Register()
        {
            if (registered) return;
            registered = true;
            NativeLibrary.SetDllImportResolver(typeof(NativeLoader).Assembly, (name, assembly, path) =>
            {
                if (name != NativeMethods.Lib) return IntPtr.Zero;
                foreach (var file in CandidateFiles())
                {
                    IntPtr h;
                    if (File.Exists(file) && NativeLibrary.TryLoad(file, out h)) return h;
                }
                return IntPtr.Zero;
            });
        }
#else
        // .NET Framework / Mono (Rhino 7, and the tests here): load the file from the assembly folder
        // before the first DllImport. On Windows, LoadLibrary by full path makes the later
        // DllImport("springgrid") bind to the already loaded springgrid.dll. Elsewhere dlopen only
        // matches by path, so Mono additionally needs LD_LIBRARY_PATH / DYLD_LIBRARY_PATH or a
        // dllmap (SpringGrid.Native.dll.config); the preload is best-effort and never throws.
        internal static void Register()
        {
            foreach (var file in CandidateFiles())
            {
                if (!File.Exists(file)) continue;
                try
                {
                    if (IsWindows ? LoadLibraryW(file) != IntPtr.Zero : DlOpen(file)) return;
                }
                catch (DllNotFoundException) { }
                catch (EntryPointNotFoundException) { }
            }
        }

        private static bool IsWindows
        {
            get { return Environment.OSVersion.Platform == PlatformID.Win32NT; }
        }

        private const int RTLD_NOW = 2;

        private static bool DlOpen(string file)
        {
            try { return dlopen_libdl2(file, RTLD_NOW) != IntPtr.Zero; }
            catch (DllNotFoundException) { }
            catch (EntryPointNotFoundException) { }
            return dlopen_libc(file, RTLD_NOW) != IntPtr.Zero; // macOS, glibc >= 2.34
        }

        [DllImport("kernel32", CharSet = CharSet.Unicode, SetLastError = true)]
        private static extern IntPtr LoadLibraryW(string path);

        [DllImport("libdl.so.2", EntryPoint = "dlopen")]
        private static extern IntPtr dlopen_libdl2(string file, int flags);

        [DllImport("libc", EntryPoint = "dlopen")]
        private static extern IntPtr dlopen_libc(string file, int flags);
#endif

        private static string[] CandidateFiles()
        {
            string dir = AssemblyFolder;
            return new[]
            {
                Path.Combine(dir, "springgrid.dll"),
                Path.Combine(dir, "libspringgrid.so"),
                Path.Combine(dir, "libspringgrid.dylib"),
            };
        }
    }
}
