// Plain C# (no RhinoCommon): compiled and tested under Mono by gh-component/tests/run.sh.
// The plugin's identity in one place: GH_AssemblyInfo (SpringGridInfo.cs), the component
// GUIDs and category, and the check that the Yak manifest (packaging/manifest.yml) and the
// project versions agree with the workspace version in Cargo.toml.
using System;
using System.Collections.Generic;
using System.Text.RegularExpressions;

namespace SpringGrid.Grasshopper.Core
{
    internal static class PluginInfo
    {
        /// <summary>GH_AssemblyInfo.Name; Yak's package name is the same, compared case-insensitively
        /// (Grasshopper's package restore looks the package up by it).</summary>
        public const string Name = "SpringGrid";
        public const string PackageName = "springgrid";
        /// <summary>The workspace version (Cargo.toml); a test checks they are equal.</summary>
        public const string Version = "0.1.0";
        public const string Description = "Regular, fluent triangular and quadrilateral grids on free-form surfaces for single-layer grid shells (spring net-like method).";
        public const string AuthorName = "springgrid developers";
        public const string AuthorContact = "https://github.com/springgrid/springgrid";

        /// <summary>The Grasshopper tab of every component.</summary>
        public const string Category = "SpringGrid";
        public const string SubGrid = "Grid";
        public const string SubAnalysis = "Analysis";

        // Fixed ids: never change once released (a .gh file stores them).
        public const string AssemblyId = "5b0c7f0e-3c57-4c52-9a51-6f3b2d1e8a01";
        public const string SpringGridId = "0f6b1a52-8d2e-4f0a-b8f5-3a7c9e2d4b11";
        public const string GridQualityId = "7d3e5c20-1b4a-4f6e-9c8d-2e5f7a9b0c22";
        public const string RelaxGridId = "ae9027e5-0919-4c6a-897c-8fd19399b78d";
        public const string FlattenId = "4f6ac0cc-20da-4267-a3d3-4f7c4230e483";
        public const string TrimGridId = "242da061-b857-4607-baf5-75bb550088c6";

        public static readonly string[] ComponentIds = { SpringGridId, GridQualityId, RelaxGridId, FlattenId, TrimGridId };
    }

    /// <summary>The few YAML shapes a Yak manifest uses: <c>key: value</c>, <c>key: &gt;</c> followed by
    /// an indented folded block, and <c>key:</c> followed by <c>  - item</c> lines. Enough to check
    /// our own manifest; not a YAML parser.</summary>
    internal sealed class Manifest
    {
        public readonly Dictionary<string, string> Scalars = new Dictionary<string, string>();
        public readonly Dictionary<string, List<string>> Lists = new Dictionary<string, List<string>>();

        public static Manifest Parse(string text)
        {
            var m = new Manifest();
            var lines = text.Replace("\r\n", "\n").Split('\n');
            for (int i = 0; i < lines.Length; i++)
            {
                var line = lines[i];
                if (line.Trim().Length == 0 || line.TrimStart().StartsWith("#", StringComparison.Ordinal)) continue;
                if (char.IsWhiteSpace(line[0])) throw new FormatException("manifest line " + (i + 1) + ": unexpected indentation: " + line);
                int colon = line.IndexOf(':');
                if (colon <= 0) throw new FormatException("manifest line " + (i + 1) + ": no 'key:': " + line);
                var key = line.Substring(0, colon).Trim();
                var rest = line.Substring(colon + 1).Trim();
                if (m.Scalars.ContainsKey(key) || m.Lists.ContainsKey(key)) throw new FormatException("manifest: " + key + " given twice");
                if (rest == ">" || rest == "|")
                {
                    var parts = new List<string>();
                    while (i + 1 < lines.Length && (lines[i + 1].Length == 0 || char.IsWhiteSpace(lines[i + 1][0])))
                    {
                        var t = lines[++i].Trim();
                        if (t.Length > 0) parts.Add(t);
                    }
                    m.Scalars[key] = string.Join(rest == ">" ? " " : "\n", parts.ToArray());
                }
                else if (rest.Length == 0)
                {
                    var items = new List<string>();
                    while (i + 1 < lines.Length && lines[i + 1].TrimStart().StartsWith("- ", StringComparison.Ordinal) && char.IsWhiteSpace(lines[i + 1][0]))
                        items.Add(Unquote(lines[++i].TrimStart().Substring(2).Trim()));
                    m.Lists[key] = items;
                }
                else m.Scalars[key] = Unquote(rest);
            }
            return m;
        }

        private static string Unquote(string s)
        {
            if (s.Length >= 2 && (s[0] == '"' || s[0] == '\'') && s[s.Length - 1] == s[0]) return s.Substring(1, s.Length - 2);
            return s;
        }

        public string Scalar(string key) { string v; return Scalars.TryGetValue(key, out v) ? v : null; }
        public List<string> List(string key) { List<string> v; return Lists.TryGetValue(key, out v) ? v : null; }
    }

    internal static class PackageCheck
    {
        /// <summary>The <c>[workspace.package]</c> value of <paramref name="key"/> in Cargo.toml text:
        /// a quoted string, or the items of a one-line array of strings joined by "\n"; null if absent.</summary>
        public static string CargoWorkspaceValue(string cargoToml, string key)
        {
            bool inSection = false;
            foreach (var raw in cargoToml.Replace("\r\n", "\n").Split('\n'))
            {
                var line = raw.Trim();
                if (line.StartsWith("[", StringComparison.Ordinal)) { inSection = line == "[workspace.package]"; continue; }
                if (!inSection) continue;
                var m = Regex.Match(line, "^" + Regex.Escape(key) + @"\s*=\s*(.+)$");
                if (!m.Success) continue;
                var value = m.Groups[1].Value.Trim();
                if (value.StartsWith("[", StringComparison.Ordinal))
                {
                    var items = new List<string>();
                    foreach (Match q in Regex.Matches(value, "\"([^\"]*)\"")) items.Add(q.Groups[1].Value);
                    return string.Join("\n", items.ToArray());
                }
                var s = Regex.Match(value, "^\"([^\"]*)\"");
                return s.Success ? s.Groups[1].Value : null;
            }
            return null;
        }

        /// <summary>Every disagreement between the Yak manifest, the workspace's Cargo.toml and
        /// <see cref="PluginInfo"/>; empty when the package metadata is right.</summary>
        public static List<string> Problems(string manifestText, string cargoToml)
        {
            var p = new List<string>();
            Manifest m;
            try { m = Manifest.Parse(manifestText); }
            catch (FormatException e) { p.Add(e.Message); return p; }

            var version = CargoWorkspaceValue(cargoToml, "version");
            var authors = CargoWorkspaceValue(cargoToml, "authors");
            var repository = CargoWorkspaceValue(cargoToml, "repository");
            if (version == null) p.Add("Cargo.toml has no [workspace.package] version");

            var name = m.Scalar("name");
            if (string.IsNullOrEmpty(name)) p.Add("manifest: name is missing");
            else
            {
                if (!Regex.IsMatch(name, "^[A-Za-z0-9_-]+$")) p.Add("manifest: name '" + name + "' may only have letters, digits, - and _");
                if (!string.Equals(name, PluginInfo.Name, StringComparison.OrdinalIgnoreCase))
                    p.Add("manifest: name '" + name + "' is not the GH_AssemblyInfo name '" + PluginInfo.Name + "' (package restore needs them equal up to case)");
            }

            var mv = m.Scalar("version");
            if (string.IsNullOrEmpty(mv)) p.Add("manifest: version is missing");
            else
            {
                if (!Regex.IsMatch(mv, @"^\d+\.\d+\.\d+(-[0-9A-Za-z.-]+)?$")) p.Add("manifest: version '" + mv + "' is not SemVer x.y.z");
                if (version != null && mv != version) p.Add("manifest: version " + mv + " is not the workspace version " + version);
            }
            if (version != null && PluginInfo.Version != version)
                p.Add("PluginInfo.Version " + PluginInfo.Version + " is not the workspace version " + version);

            var ma = m.List("authors");
            if (ma == null || ma.Count == 0 || ma.Exists(string.IsNullOrWhiteSpace)) p.Add("manifest: authors must be a non-empty list");
            else if (authors != null && string.Join("\n", ma.ToArray()) != authors)
                p.Add("manifest: authors are not the workspace authors (" + authors.Replace("\n", ", ") + ")");

            var d = m.Scalar("description");
            if (string.IsNullOrWhiteSpace(d)) p.Add("manifest: description is missing");

            var url = m.Scalar("url");
            if (string.IsNullOrEmpty(url)) p.Add("manifest: url is missing");
            else
            {
                if (!Regex.IsMatch(url, "^https?://")) p.Add("manifest: url '" + url + "' is not an http(s) address");
                if (repository != null && url != repository) p.Add("manifest: url " + url + " is not the workspace repository " + repository);
            }

            var k = m.List("keywords");
            if (k == null || k.Count == 0) p.Add("manifest: keywords must be a non-empty list");
            else if (k.Exists(w => !Regex.IsMatch(w, "^[a-z0-9-]+$"))) p.Add("manifest: keywords must be lower-case words (letters, digits, -)");

            return p;
        }

        /// <summary>The <c>&lt;Version&gt;</c> of a csproj, or null.</summary>
        public static string CsprojVersion(string csproj)
        {
            var m = Regex.Match(csproj, "<Version>([^<]+)</Version>");
            return m.Success ? m.Groups[1].Value.Trim() : null;
        }
    }
}
