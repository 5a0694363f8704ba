#!/usr/bin/env python3
"""Holds the SDK stand-ins in gh-component/sdk-stubs against the typed SDK stubs, so a stand-in
cannot invent API that the plugin would then compile against.

The typed stubs are PyPI's rhino-stubs-typed and grasshopper-stubs-typed (8.20.25157): .pyi files
generated from RhinoCommon.dll and Grasshopper.dll, one module per namespace, every public type
with every member (inherited ones included), overloads listed, out parameters moved into the
returned tuple. For every type and every public or protected member of sdk-stubs/**/*.cs this
checks, in the .pyi module of the same namespace:

- the type exists, an enum as an Enum, a class deriving from the class the .pyi names as its base;
- a constructor as an __init__ with the same parameter count (a class declaring none has C#'s
  implicit parameterless one, which must exist too);
- a method as a def of the same name and parameter count (out parameters not counted, as the
  .pyi returns them), static exactly when the .pyi's is, and one such overload with the same
  parameter and return types in the .pyi's terms (double and float are float, string and char
  str, arrays and collections sequences of their element type; with out/ref parameters the
  return type is the first of the .pyi's tuple);
- a property as a property of that name and type, static when the .pyi's is, with a setter only
  if the .pyi has one; an indexer as __getitem__/Item (and __setitem__ for a setter) of that
  type; an event as add_/remove_ methods; GetEnumerator as __iter__; a field as an attribute or property; an enum member with the
  same name and value.

Members the typed stubs omit (protected ones, nested types) must be on ALLOWED below, each with
the McNeel documentation page it was written from; an allow-list entry that no stand-in uses is an
error too, so the list cannot rot. Internal and private members are the stand-ins' own plumbing
(invisible to the plugin, which is another assembly); InternalsVisibleTo is refused.

Usage: check_sdk_stubs.py PYI_ROOT STUB_DIR   (PYI_ROOT holds the Grasshopper/ and Rhino/ packages)
Exit status 0 when everything matches, 1 with one line per problem otherwise.
"""
import os
import re
import sys

GH1 = "https://developer.rhino3d.com/api/gh1/type/"
GHAPI = "https://developer.rhino3d.com/api/grasshopper/html/"

# Members absent from the typed stubs (they list public members of top-level types only), each
# with the documentation page giving its signature. Keys: Namespace.Type[.Nested]::Member/params,
# "::.ctor/n" for a constructor, "::this[]/n" for an indexer, "::type" for the type itself.
ALLOWED = {
    # protected: GH_DocumentObject.Icon, "protected virtual Bitmap Icon { get; }"
    "Grasshopper.Kernel.GH_DocumentObject::Icon/0": GHAPI + "P_Grasshopper_Kernel_GH_DocumentObject_Icon.htm",
    # protected GH_Component(string name, string nickname, string description, string category, string subCategory)
    "Grasshopper.Kernel.GH_Component::.ctor/5": GH1 + "grasshopper.kernel.gh-component/",
    # protected abstract void RegisterInputParams(GH_Component.GH_InputParamManager pManager)
    "Grasshopper.Kernel.GH_Component::RegisterInputParams/1": GHAPI + "M_Grasshopper_Kernel_GH_Component_RegisterInputParams.htm",
    # protected abstract void RegisterOutputParams(GH_Component.GH_OutputParamManager pManager)
    "Grasshopper.Kernel.GH_Component::RegisterOutputParams/1": GHAPI + "M_Grasshopper_Kernel_GH_Component_RegisterOutputParams.htm",
    # protected abstract void SolveInstance(IGH_DataAccess DA)
    "Grasshopper.Kernel.GH_Component::SolveInstance/1": GHAPI + "M_Grasshopper_Kernel_GH_Component_SolveInstance.htm",
    # protected class GH_Component.GH_InputParamManager : GH_Component.GH_ParamManager
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::type": GH1 + "grasshopper.kernel.gh-component.gh-inputparammanager.md",
    # public override IGH_Param this[int index] { get; } (documented as "Param")
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::this[]/1": GH1 + "grasshopper.kernel.gh-component.gh-inputparammanager/item.md",
    # public int AddXParameter(string name, string nickname, string description, GH_ParamAccess access[, T default])
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::AddBooleanParameter/5": GHAPI + "Overload_Grasshopper_Kernel_GH_Component_GH_InputParamManager_AddBooleanParameter.htm",
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::AddBrepParameter/4": GHAPI + "M_Grasshopper_Kernel_GH_Component_GH_InputParamManager_AddBrepParameter.htm",
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::AddCurveParameter/4": GHAPI + "M_Grasshopper_Kernel_GH_Component_GH_InputParamManager_AddCurveParameter.htm",
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::AddIntegerParameter/4": GHAPI + "Overload_Grasshopper_Kernel_GH_Component_GH_InputParamManager_AddIntegerParameter.htm",
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::AddIntegerParameter/5": GHAPI + "Overload_Grasshopper_Kernel_GH_Component_GH_InputParamManager_AddIntegerParameter.htm",
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::AddIntervalParameter/4": GHAPI + "M_Grasshopper_Kernel_GH_Component_GH_InputParamManager_AddIntervalParameter.htm",
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::AddMeshParameter/4": GHAPI + "Methods_T_Grasshopper_Kernel_GH_Component_GH_InputParamManager.htm",
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::AddNumberParameter/4": GHAPI + "Methods_T_Grasshopper_Kernel_GH_Component_GH_InputParamManager.htm",
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::AddNumberParameter/5": GHAPI + "Methods_T_Grasshopper_Kernel_GH_Component_GH_InputParamManager.htm",
    "Grasshopper.Kernel.GH_Component.GH_InputParamManager::AddPointParameter/4": GHAPI + "Methods_T_Grasshopper_Kernel_GH_Component_GH_InputParamManager.htm",
    # protected class GH_Component.GH_OutputParamManager : GH_Component.GH_ParamManager
    "Grasshopper.Kernel.GH_Component.GH_OutputParamManager::type": GH1 + "grasshopper.kernel.gh-component.gh-outputparammanager/",
    # public int AddXParameter(string name, string nickname, string description, GH_ParamAccess access)
    "Grasshopper.Kernel.GH_Component.GH_OutputParamManager::AddBooleanParameter/4": GH1 + "grasshopper.kernel.gh-component.gh-outputparammanager/",
    "Grasshopper.Kernel.GH_Component.GH_OutputParamManager::AddIntegerParameter/4": GHAPI + "Methods_T_Grasshopper_Kernel_GH_Component_GH_OutputParamManager.htm",
    "Grasshopper.Kernel.GH_Component.GH_OutputParamManager::AddLineParameter/4": GHAPI + "Methods_T_Grasshopper_Kernel_GH_Component_GH_OutputParamManager.htm",
    "Grasshopper.Kernel.GH_Component.GH_OutputParamManager::AddMeshParameter/4": GHAPI + "Methods_T_Grasshopper_Kernel_GH_Component_GH_OutputParamManager.htm",
    "Grasshopper.Kernel.GH_Component.GH_OutputParamManager::AddNumberParameter/4": GHAPI + "Methods_T_Grasshopper_Kernel_GH_Component_GH_OutputParamManager.htm",
    "Grasshopper.Kernel.GH_Component.GH_OutputParamManager::AddPointParameter/4": GHAPI + "M_Grasshopper_Kernel_GH_Component_GH_OutputParamManager_AddPointParameter.htm",
    # Abstract classes a plugin derives from: the typed stubs list no __init__ for them, but
    # McNeel's templates derive from them with a parameterless constructor (protected, as C#
    # gives an abstract class).
    "Grasshopper.Kernel.GH_AssemblyInfo::.ctor/0": GHAPI + "T_Grasshopper_Kernel_GH_AssemblyInfo.htm",
    "Grasshopper.Kernel.GH_AssemblyPriority::.ctor/0": GHAPI + "T_Grasshopper_Kernel_GH_AssemblyPriority.htm",
}

MODIFIERS = {"public", "protected", "internal", "private", "static", "abstract", "virtual",
             "override", "sealed", "readonly", "const", "new", "extern", "unsafe", "partial"}


# ---------------------------------------------------------------- the C# side

def read_text(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    text = re.sub(r'@?"(?:\\.|[^"\\])*"', '""', text)
    text = re.sub(r"'(?:\\.|[^'\\])'", "' '", text)
    return text


def split_top(s, sep=","):
    """Splits s at sep outside (), [], <>, {}."""
    parts, depth, cur = [], 0, ""
    for ch in s:
        if ch in "([<{":
            depth += 1
        elif ch in ")]>}":
            depth -= 1
        if ch == sep and depth == 0:
            parts.append(cur)
            cur = ""
        else:
            cur += ch
    if cur.strip():
        parts.append(cur)
    return [p.strip() for p in parts if p.strip()]


def count_params(plist):
    """C# parameters as the .pyi counts them: out parameters are returned, not passed."""
    return sum(1 for p in split_top(plist) if not re.match(r"out\s", p))


def param_types(plist):
    """The types of the passed (not out) parameters; whether any is out or ref (the .pyi then
    returns a tuple)."""
    types, byref = [], False
    for p in split_top(plist):
        p = p.split("=")[0].strip()
        if re.match(r"(out|ref)\s", p):
            byref = True
        if re.match(r"out\s", p):
            continue
        p = re.sub(r"^(ref|params|this|in)\s+", "", p)
        types.append(p[: p.rstrip().rfind(" ")].strip() if " " in p.strip() else p)
    return types, byref


SEQUENCES_CS = {"List", "IList", "IEnumerable", "ICollection", "IReadOnlyList", "IEnumerator"}
SEQUENCES_PY = {"Iterable", "MutableSequence", "Sequence", "Iterator", "list", "List"}
PRIMITIVES = {"bool": "bool", "int": "int", "long": "int", "short": "int", "byte": "int", "uint": "int",
              "double": "float", "float": "float", "string": "str", "char": "str", "void": "None",
              "object": "object", "IEnumerable": "seq[Any]", "IEnumerator": "seq[Any]"}


def canon_cs(t):
    """A C# type in the .pyi's terms: double -> float, arrays and collections -> seq[T]."""
    t = t.strip().replace("global::", "")
    if t.endswith("[]"):
        return "seq[%s]" % canon_cs(t[:-2])
    if t.endswith("?"):
        return canon_cs(t[:-1])
    m = re.match(r"([\w.]+)\s*<(.*)>$", t, flags=re.S)
    if m:
        base, args = m.group(1).split(".")[-1], [canon_cs(a) for a in split_top(m.group(2))]
        return "seq[%s]" % args[0] if base in SEQUENCES_CS else "%s[%s]" % (base, ",".join(args))
    base = t.split(".")[-1]
    return PRIMITIVES.get(base, base)


def canon_py(a):
    a = a.strip()
    m = re.match(r"([\w.]+)\[(.*)\]$", a, flags=re.S)
    if m:
        base, args = m.group(1).split(".")[-1], [canon_py(x) for x in split_top(m.group(2))]
        return "seq[%s]" % args[0] if base in SEQUENCES_PY else "%s[%s]" % (base, ",".join(args))
    return a.split(".")[-1]


def same_type(cs, py):
    """Equal canonical types; Any (the .pyi's untyped, C#'s non-generic IEnumerable) matches any."""
    if cs == py or "Any" in (cs, py):
        return True
    return cs.startswith("seq[") and py.startswith("seq[") and same_type(cs[4:-1], py[4:-1])


def matching(text, i, open_ch, close_ch):
    depth = 0
    for j in range(i, len(text)):
        if text[j] == open_ch:
            depth += 1
        elif text[j] == close_ch:
            depth -= 1
            if depth == 0:
                return j
    raise ValueError("unbalanced " + open_ch)


class CsType:
    def __init__(self, ns, name, kind, visible, bases, path, outer):
        self.ns, self.name, self.kind, self.visible = ns, name, kind, visible
        self.bases, self.path, self.outer = bases, path, outer
        self.members = []  # (kind, name, nparams, static, has_setter)
        self.enum_values = []  # (name, value)
        self.ctors_declared = 0
        self.modifiers = set()

    @property
    def full(self):
        return self.ns + "." + ".".join(self.outer + [self.name])


def visibility(mods, in_interface):
    if "private" in mods and "protected" in mods:
        return False  # private protected: derived types of the same assembly only
    if "public" in mods or "protected" in mods:
        return True
    if in_interface and "private" not in mods and "internal" not in mods:
        return True
    return False


def parse_header(header, t):
    """Records one member declaration (everything before its '{', ';' or '=>') of type t."""
    header = re.sub(r"^\s*(\[[^\]]*\]\s*)+", "", header).strip()
    if not header:
        return None
    words = re.findall(r"[A-Za-z_@][\w@]*", header.split("(")[0].split("[")[0].split("=")[0])
    mods = {w for w in words if w in MODIFIERS}
    rest = re.sub(r"^(\s*\b(%s)\b)+" % "|".join(MODIFIERS), "", header).strip()
    if re.match(r"event\s", rest):
        return ("event", re.findall(r"\w+", rest)[-1], 1, "static" in mods, mods, None)
    m = re.match(r"(.*?)\bthis\s*\[(.*)\]\s*$", rest, flags=re.S)
    if m:
        return ("indexer", "this[]", count_params(m.group(2)), "static" in mods, mods,
                (m.group(1).strip(), param_types(m.group(2))[0], False))
    if "(" in header:
        before = header[: header.index("(")]
        close = matching(header, header.index("("), "(", ")")
        plist = header[header.index("(") + 1: close]
        nm = re.search(r"([\w.]+)\s*(<[^>]*>)?\s*$", before)
        name = nm.group(1)
        if "." in name:
            return ("explicit", name, 0, False, mods)
        leading = [w for w in re.findall(r"[\w.<>\[\]]+", before) if w not in MODIFIERS]
        kind = "ctor" if name == t.name and len(leading) == 1 else "method"
        ptypes, byref = param_types(plist)
        head = rest[: rest.index("(")]
        ret = re.sub(r"\s*\b%s\s*(<[^>]*>)?\s*$" % re.escape(name), "", head).strip()
        if kind == "ctor":
            name = ".ctor"
        return (kind, name, count_params(plist), "static" in mods, mods, (ret, ptypes, byref))
    name = re.findall(r"[\w.]+", header)[-1]
    return ("property", name, 0, "static" in mods, mods,
            (re.sub(r"\s*\b%s\s*$" % re.escape(name), "", rest).strip(), [], False))


def parse_body(text, i, ns, stack, types, path):
    """Parses declarations from text[i] up to the matching '}' (or the end); returns the index
    after it. stack: the enclosing CsTypes (innermost last)."""
    header = ""
    while i < len(text):
        ch = text[i]
        if ch == "}":
            return i + 1
        if ch not in "{;":
            header += ch
            i += 1
            continue
        h = header.strip()
        header = ""
        if ch == ";":
            if stack and h and not h.startswith("using"):
                t = stack[-1]
                if t.kind == "enum":
                    pass
                elif "=>" in h:
                    rec = parse_header(h.split("=>")[0], t)
                    add_member(t, rec, setter=False)
                else:
                    rec = parse_header(h.split("=")[0] if "(" not in h.split("=")[0] or "(" in h else h, t)
                    if rec and rec[0] == "property":
                        rec = ("field",) + rec[1:5]
                    add_member(t, rec, setter=False)
            i += 1
            continue
        # ch == "{"
        mns = re.match(r"namespace\s+([\w.]+)$", h)
        mty = re.search(r"\b(class|struct|interface|enum)\s+(\w+)(\s*<[^>]*>)?\s*(:\s*(.*))?$", h, flags=re.S)
        if mns:
            inner = (ns + "." if ns else "") + mns.group(1)
            i = parse_body(text, i + 1, inner, [], types, path)
        elif mty and "(" not in h:
            words = set(re.findall(r"\w+", h[: mty.start()]))
            in_iface = bool(stack) and stack[-1].kind == "interface"
            t = CsType(ns, mty.group(2), mty.group(1), visibility(words, in_iface) and all(o.visible for o in stack),
                       split_top(mty.group(5) or ""), path, [o.name for o in stack])
            t.modifiers = words
            types.append(t)
            if t.kind == "enum":
                close = matching(text, i, "{", "}")
                for entry in split_top(text[i + 1: close]):
                    name, _, value = entry.partition("=")
                    t.enum_values.append((name.strip(), value.strip()))
                i = close + 1
            else:
                i = parse_body(text, i + 1, ns, stack + [t], types, path)
        else:
            close = matching(text, i, "{", "}")
            if stack:
                t = stack[-1]
                body = text[i + 1: close]
                rec = parse_header(h.split("=>")[0], t)
                setter = False
                if rec and rec[0] in ("property", "indexer"):
                    sm = re.search(r"(\b(private|internal|protected)\s+)?\bset\b", body)
                    setter = bool(sm) and not (sm.group(2) in ("private", "internal"))
                add_member(t, rec, setter)
            i = close + 1
    return i


def add_member(t, rec, setter):
    if rec is None:
        return
    kind, name, n, static, mods = rec[:5]
    sig = rec[5] if len(rec) > 5 else None
    if kind == "ctor":
        t.ctors_declared += 1
    if kind == "explicit":
        return  # explicit interface implementation: not a member of the class's own surface
    if not visibility(mods, t.kind == "interface"):
        return
    t.members.append((kind, name, n, static, setter, sig))


def parse_stubs(stub_dir):
    types, problems = [], []
    for root, _, files in os.walk(stub_dir):
        for f in sorted(files):
            if not f.endswith(".cs"):
                continue
            path = os.path.join(root, f)
            raw = read_text(path)
            if "InternalsVisibleTo" in raw:
                problems.append(path + ": InternalsVisibleTo would let the plugin see the stand-ins' plumbing")
            if not raw.startswith("// Compile-time stand-ins"):
                problems.append(path + ": no header saying these are stand-ins written from the public SDK surface")
            parse_body(strip_comments(raw), 0, "", [], types, path)
    return types, problems


# ---------------------------------------------------------------- the .pyi side

class PyClass:
    def __init__(self, name, bases):
        self.name, self.bases = name, bases
        self.defs = {}  # name -> list of (nparams, static)
        self.props = {}  # name -> static
        self.setters = set()
        self.attrs = set()
        self.enum = {}  # name -> value

    @property
    def is_enum(self):
        return "Enum" in self.bases


def parse_pyi(path):
    classes, cur, decos = {}, None, []
    for line in read_text(path).split("\n"):
        line = line.rstrip("\n")
        m = re.match(r"class (\w+)(?:\((.*)\))?:", line)
        if m:
            cur = PyClass(m.group(1), [b.strip() for b in (m.group(2) or "").split(",") if b.strip()])
            classes[cur.name] = cur
            decos = []
            continue
        if cur is None or not line.startswith("    ") or line.startswith("     "):
            continue
        s = line.strip()
        if s.startswith("@"):
            decos.append(s)
            continue
        m = re.match(r"def (\w+)\((.*?)\)\s*(?:->\s*(.*?))?\s*:\s*\.\.\.$", s)
        if m:
            params = split_top(m.group(2))
            first = params[0].split(":")[0].strip() if params else ""
            static = first not in ("self", "cls") or "@classmethod" in decos or "@staticmethod" in decos
            if first in ("self", "cls"):
                params = params[1:]
            anns = [canon_py(p.split(":", 1)[1]) if ":" in p else "Any" for p in params]
            ret = canon_py(m.group(3) or "None")
            name = m.group(1)
            if any(d.endswith(".setter") for d in decos):
                cur.setters.add(name)
            elif "@property" in decos:
                cur.props[name] = ("@classmethod" in decos, ret)
            else:
                cur.defs.setdefault(name, []).append((len(params), static, anns, ret))
            decos = []
            continue
        m = re.match(r"#?\s*(\w+)\s*=\s*(-?\w+)$", s)
        if m and cur.is_enum:
            cur.enum[m.group(1)] = m.group(2)
            continue
        m = re.match(r"(\w+)\s*:", s)
        if m:
            cur.attrs.add(m.group(1))
        decos = []
    return classes


_PARSED = {}  # (root, namespace) -> classes: the .pyi files are large and never change during a run


class Pyi:
    def __init__(self, root):
        self.root = root
        self.cache = _PARSED

    def module(self, ns):
        key = (self.root, ns)
        if key not in self.cache:
            path = os.path.join(self.root, *ns.split("."), "__init__.pyi")
            self.cache[key] = parse_pyi(path) if os.path.exists(path) else None
        return self.cache[key]


# ---------------------------------------------------------------- the check

def check(pyi_root, stub_dir):
    types, problems = parse_stubs(stub_dir)
    pyi = Pyi(pyi_root)
    used_allow = set()
    checked_types = checked_members = checked_values = 0
    stub_classes = {t.name for t in types if t.kind in ("class", "struct")}

    def allowed(key):
        if key in ALLOWED:
            used_allow.add(key)
            return True
        return False

    for t in types:
        if not t.visible:
            continue
        checked_types += 1
        where = "%s (%s)" % (t.full, os.path.relpath(t.path, stub_dir))
        nested = bool(t.outer)
        mod = pyi.module(t.ns)
        cls = None if nested or mod is None else mod.get(t.name)
        if cls is None:
            if not allowed(t.full + "::type"):
                problems.append("%s: no type %s in the typed stubs' module %s" % (where, t.name, t.ns))
                continue
        elif (t.kind == "enum") != cls.is_enum:
            problems.append("%s: is %s a %s, the typed stubs say %s" % (where, "" if t.kind == "enum" else "not", "enum", cls.bases))
        if cls is not None and t.kind == "class":
            base = t.bases[0].split(".")[-1].split("<")[0] if t.bases else None
            if base in stub_classes and cls.bases and base != cls.bases[0]:
                problems.append("%s: derives from %s, the typed stubs' %s from %s" % (where, base, t.name, cls.bases[0]))
            if base in stub_classes and not cls.bases:
                problems.append("%s: derives from %s, the typed stubs' %s from no class" % (where, base, t.name))

        members = list(t.members)
        if t.kind == "class" and t.ctors_declared == 0 and "static" not in t.modifiers:
            members.append(("ctor", ".ctor", 0, False, False, ("", [], False)))  # C#'s implicit constructor
        for kind, name, n, static, setter, sig in members:
            checked_members += 1
            label = "%s.%s/%d" % (t.full, "this[]" if kind == "indexer" else name, n)
            key = "%s::%s/%d" % (t.full, name, n)
            if allowed(key):
                if cls is not None and (name in cls.defs or name in cls.props or (name == ".ctor" and "__init__" in cls.defs)):
                    problems.append("%s: %s is on the allow-list but the typed stubs have %s: check it against them instead"
                                    % (where, label, name))
                continue
            if cls is None:
                problems.append("%s: member %s of a type the typed stubs lack is not on the allow-list" % (where, label))
                continue
            if kind == "event":
                for acc in ("add_", "remove_"):
                    if not any(k == 1 and st == static for k, st, _, _ in cls.defs.get(acc + name, [])):
                        problems.append("%s: event %s: the typed stubs have no %sstatic %s%s(handler)"
                                        % (where, name, "" if static else "non-", acc, name))
                continue
            ret_cs, params_cs, byref = sig
            params_cs = [canon_cs(p) for p in params_cs]
            ret_cs = canon_cs(ret_cs) if ret_cs else None

            def types_match(anns, ret, check_ret=True):
                if len(anns) != len(params_cs) or not all(same_type(c, p) for c, p in zip(params_cs, anns)):
                    return False
                if not check_ret or ret_cs is None:
                    return True
                if byref and ret.startswith("tuple["):
                    ret = split_top(ret[len("tuple["):-1])[0]
                return same_type(ret_cs, ret)

            def shown(overloads):
                return "; ".join("(%s) -> %s" % (", ".join(a), r) for _, _, a, r in overloads)

            if kind == "ctor":
                inits = cls.defs.get("__init__", [])
                if not any(k == n for k, _, _, _ in inits):
                    problems.append("%s: constructor with %d parameters: the typed stubs' __init__ overloads take %s"
                                    % (where, n, sorted({k for k, _, _, _ in inits}) or "none (no public constructor)"))
                elif not any(types_match(a, r, check_ret=False) for k, _, a, r in inits if k == n):
                    problems.append("%s: constructor (%s): the typed stubs' take %s" % (where, ", ".join(params_cs), shown(inits)))
            elif kind == "method":
                py_name = "__iter__" if name == "GetEnumerator" and "__iter__" in cls.defs else name
                overloads = cls.defs.get(py_name, [])
                if not overloads:
                    problems.append("%s: method %s: no such method in the typed stubs" % (where, label))
                elif not any(k == n for k, _, _, _ in overloads):
                    problems.append("%s: method %s: the typed stubs' overloads take %s parameters"
                                    % (where, label, sorted({k for k, _, _, _ in overloads})))
                elif not any(k == n and s == static for k, s, _, _ in overloads):
                    problems.append("%s: method %s is %sstatic, the typed stubs' is not" % (where, label, "" if static else "not "))
                elif not any(types_match(a, r) for k, s, a, r in overloads if k == n and s == static):
                    problems.append("%s: method %s (%s) -> %s: the typed stubs' overloads are %s"
                                    % (where, label, ", ".join(params_cs), ret_cs, shown(overloads)))
            elif kind == "indexer":
                if "__getitem__" in cls.defs:
                    if not any(types_match(a, r) for _, _, a, r in cls.defs["__getitem__"]):
                        problems.append("%s: indexer [%s] -> %s: the typed stubs' __getitem__ is %s"
                                        % (where, ", ".join(params_cs), ret_cs, shown(cls.defs["__getitem__"])))
                elif "Item" in cls.props:
                    if not same_type("seq[%s]" % ret_cs, cls.props["Item"][1]):
                        problems.append("%s: indexer -> %s: the typed stubs' Item is %s" % (where, ret_cs, cls.props["Item"][1]))
                else:
                    problems.append("%s: indexer: the typed stubs have neither __getitem__ nor Item" % where)
                if setter and "__setitem__" not in cls.defs and "Item" not in cls.setters:
                    problems.append("%s: indexer setter: the typed stubs' indexer is read-only" % where)
            elif kind in ("property", "field"):
                if name in cls.props:
                    if cls.props[name][0] != static:
                        problems.append("%s: property %s is %sstatic, the typed stubs' is not" % (where, name, "" if static else "not "))
                    if setter and name not in cls.setters:
                        problems.append("%s: property %s has a setter, the typed stubs' is read-only" % (where, name))
                    if ret_cs and not same_type(ret_cs, cls.props[name][1]):
                        problems.append("%s: property %s is %s, the typed stubs' is %s" % (where, name, ret_cs, cls.props[name][1]))
                elif kind == "field" and name in cls.attrs:
                    pass
                else:
                    problems.append("%s: %s %s: no such property in the typed stubs" % (where, kind, name))
        if t.kind == "enum" and cls is not None:
            for name, value in t.enum_values:
                checked_values += 1
                if name not in cls.enum:
                    problems.append("%s: enum member %s: not in the typed stubs" % (where, name))
                elif value and value != cls.enum[name]:
                    problems.append("%s: enum member %s = %s, the typed stubs say %s" % (where, name, value, cls.enum[name]))

    for key in sorted(set(ALLOWED) - used_allow):
        problems.append("allow-list entry %s is used by no stand-in: remove it" % key)
    return checked_types, checked_members, checked_values, len(used_allow), problems


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-2], file=sys.stderr)
        return 2
    pyi_root, stub_dir = argv[1], argv[2]
    for pkg in ("Grasshopper", "Rhino"):
        if not os.path.exists(os.path.join(pyi_root, pkg, "__init__.pyi")):
            print("check_sdk_stubs: no %s/__init__.pyi under %s (install rhino-stubs-typed and grasshopper-stubs-typed there)"
                  % (pkg, pyi_root), file=sys.stderr)
            return 2
    ntypes, nmembers, nvalues, nallowed, problems = check(pyi_root, stub_dir)
    if problems:
        print("check_sdk_stubs: %d stand-in(s) do not match the typed SDK stubs:" % len(problems))
        for p in problems:
            print("  " + p)
        print("Fix the stand-in to the real signature, or (if the plugin needs a member the SDK does not have) fix the plugin.")
        return 1
    print("check_sdk_stubs: %d types, %d members and %d enum values of the SDK stand-ins match the typed SDK stubs "
          "(%d types/members from the documented allow-list)" % (ntypes, nmembers, nvalues, nallowed))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
