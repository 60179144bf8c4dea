//! The Python binding's low layer, generated from the header and checked
//! against the C compiler and the library.
//!
//! `python/janus/_abi.py` is generated here from `include/janus.h` (which
//! `tests/header.rs` keeps equal to cbindgen's output): constants, enums,
//! ctypes structs, one dataclass per struct for Python callers, and the
//! prototype (restype, argtypes) of every function. The checked-in file must
//! equal what the generator makes now; `JANUS_BLESS_PYTHON=1` rewrites it.
//! Then Python itself reports what ctypes made of it (needs only `python3`,
//! not NumPy): every struct's size and every field's offset and size must
//! equal gcc's `sizeof` and `offsetof`, every constant gcc's value, every
//! field's and every prototype's argument and return kinds the header's,
//! and binding the prototypes to this build's `libjanus.so` must find every
//! symbol.

mod c_header;
mod generated;
mod layout;
mod toolchain;

use std::fmt::Write;
use std::process::Command;

use c_header::{Decl, Function, Header};
use toolchain::{lib_dir, root, run, scratch};

const GENERATED: &str = "python/janus/_abi.py";

// ---------------------------------------------------------------- generator

/// Python's reserved words, which a C name must not be.
const PYTHON_KEYWORDS: [&str; 35] = [
    "False", "None", "True", "and", "as", "assert", "async", "await", "break", "class", "continue",
    "def", "del", "elif", "else", "except", "finally", "for", "from", "global", "if", "import",
    "in", "is", "lambda", "nonlocal", "not", "or", "pass", "raise", "return", "try", "while",
    "with", "yield",
];

/// A C name as a Python identifier.
fn ident(name: &str) -> &str {
    assert!(
        !PYTHON_KEYWORDS.contains(&name),
        "{name} is a Python keyword: teach the generator to rename it"
    );
    name
}

/// The ctypes type of a C type of janus.h (`None` for `void`).
fn ctype(ty: &str) -> String {
    let constant = ty.trim().starts_with("const ");
    let ty = ty.replace("const ", "").replace("struct ", "");
    let ty = ty.trim();
    if let Some(target) = ty.strip_suffix('*') {
        return match target.trim() {
            "void" => "C.c_void_p".into(),
            // A NUL-terminated string the library gives; a buffer it fills
            // is a `char *` (create_string_buffer).
            "char" if constant => "C.c_char_p".into(),
            t => format!("C.POINTER({})", ctype(t)),
        };
    }
    match ty {
        "double" => "C.c_double",
        "int64_t" => "C.c_int64",
        "int32_t" => "C.c_int32",
        "uint32_t" => "C.c_uint32",
        "size_t" => "C.c_size_t",
        "char" => "C.c_char",
        "void" => "None",
        name if name.starts_with("janus_") => name,
        other => panic!("no ctypes type for C type {other:?}"),
    }
    .to_string()
}

/// A header doc comment as `#` comment lines indented by `indent`.
fn comment(doc: &str, indent: &str) -> String {
    doc.lines()
        .map(|l| format!("{indent}# {l}").trim_end().to_string() + "\n")
        .collect()
}

/// A header doc comment as a docstring body (backslashes and quotes escaped).
fn docstring(doc: &str) -> String {
    doc.replace('\\', "\\\\").replace("\"\"\"", "\\\"\\\"\\\"")
}

/// `ty name` as C writes it (`double *x`, not `double * x`).
fn c_decl(ty: &str, name: &str) -> String {
    match ty.ends_with('*') {
        true => format!("{ty}{name}"),
        false => format!("{ty} {name}"),
    }
}

/// The C prototype of `f`, on one line.
fn signature(f: &Function) -> String {
    let args: Vec<String> = f.args.iter().map(|a| c_decl(&a.ty, &a.name)).collect();
    format!("{}({})", c_decl(&f.ret, &f.name), args.join(", "))
}

/// The Python class name of the record of struct `name`:
/// `janus_step_report` -> `StepReport`.
fn record_name(name: &str) -> String {
    let bare = name.strip_prefix("janus_").unwrap_or(name);
    bare.split('_')
        .map(|w| {
            let mut c = w.chars();
            c.next()
                .map_or(String::new(), |f| f.to_uppercase().chain(c).collect())
        })
        .collect()
}

/// The Python type of a record field of kind `kind` ([`Header::kind`]);
/// `None` for pointers, which records leave out.
fn record_type(kind: &str) -> Option<&'static str> {
    match kind {
        "f64" => Some("float"),
        "i64" | "u64" | "i32" | "u32" => Some("int"),
        _ => None,
    }
}

/// The fields of struct `s` a record holds: all but `struct_size` and the
/// pointers.
fn record_fields<'a>(h: &Header, fields: &'a [Decl]) -> Vec<(&'a Decl, &'static str)> {
    fields
        .iter()
        .skip(1)
        .filter_map(|f| record_type(&h.kind(&f.ty)).map(|t| (f, t)))
        .collect()
}

/// `python/janus/_abi.py` from the header.
fn generate(h: &Header) -> String {
    let mut o = String::from(
        "# _abi.py -- the ctypes layer of the janus C ABI, generated from\n\
# include/janus.h by capi/tests/python.rs; do not edit. Regenerate with:\n\
#   JANUS_BLESS_PYTHON=1 cargo test --release -p janus-capi --test python\n\
#\n\
# Checked there against gcc (every struct's size, every field's offset and\n\
# size, every constant), against the header (every field's and prototype's\n\
# kinds) and against libjanus.so (every symbol is bound).\n\
\"\"\"The janus C ABI as ctypes declarations, one per declaration of janus.h.\n\
\n\
Integer constants and enum values keep the header's names; each enum is its\n\
integer type; each struct a ``ctypes.Structure`` with the same fields in the\n\
same order, and a dataclass record of its number fields (``StepReport`` for\n\
``janus_step_report``) with ``from_c`` and ``to_c``; each callback type a\n\
``ctypes.CFUNCTYPE``. ``PROTOTYPES`` maps every function to its restype and\n\
argtypes; ``bind(lib)`` sets them on a loaded library. The C prototypes and\n\
their documentation are the comments above each entry.\n\
\"\"\"\n\
\n\
from __future__ import annotations\n\
\n\
import ctypes as C\n\
import dataclasses\n\
from typing import Any, ClassVar, Dict, Tuple\n",
    );
    for d in &h.defines {
        let name = ident(&d.name);
        write!(o, "\n{}{name} = {}\n", comment(&d.doc, ""), d.value).unwrap();
    }
    for e in &h.enums {
        let name = ident(&e.name);
        write!(o, "\n{}{name} = {}\n", comment(&e.doc, ""), ctype(&e.repr)).unwrap();
        for v in &e.variants {
            writeln!(o, "{}{} = {}", comment(&v.doc, ""), ident(&v.name), v.value).unwrap();
        }
    }
    for (name, doc) in &h.opaque {
        write!(
            o,
            "\n\nclass {}(C.Structure):\n    \"\"\"{}\"\"\"\n",
            ident(name),
            docstring(doc)
        )
        .unwrap();
    }
    for c in &h.callbacks {
        let args: Vec<String> = c.args.iter().map(|a| ctype(&a.ty)).collect();
        let sig = signature(c).replacen(&c.name, "(*)", 1);
        write!(
            o,
            "\n{}# C: {sig}\n{} = C.CFUNCTYPE({}, {})\n",
            comment(&c.doc, ""),
            ident(&c.name),
            ctype(&c.ret),
            args.join(", ")
        )
        .unwrap();
    }
    for s in &h.structs {
        let name = ident(&s.name);
        write!(
            o,
            "\n\nclass {name}(C.Structure):\n    \"\"\"{}\"\"\"\n\n    _fields_ = [\n",
            docstring(&s.doc)
        )
        .unwrap();
        for f in &s.fields {
            o.push_str(&comment(&f.doc, "        "));
            writeln!(o, "        (\"{}\", {}),", ident(&f.name), ctype(&f.ty)).unwrap();
        }
        o.push_str("    ]\n");
        let record = record_name(name);
        write!(
            o,
            "\n\n@dataclasses.dataclass\nclass {record}:\n    \"\"\"{}\n\n    The number fields of ``{name}``; ``from_c`` reads one, ``to_c`` makes one\n    with ``struct_size`` set.\n    \"\"\"\n\n    C_TYPE: ClassVar[Any] = {name}\n",
            docstring(&s.doc)
        )
        .unwrap();
        for (f, ty) in record_fields(h, &s.fields) {
            writeln!(o, "    {}: {ty}", ident(&f.name)).unwrap();
            writeln!(o, "    \"\"\"{}\"\"\"", docstring(&f.doc)).unwrap();
        }
        write!(
            o,
            "\n    @classmethod\n    def from_c(cls, s: {name}) -> \"{record}\":\n        \
             \"\"\"The record of a ``{name}``.\"\"\"\n        \
             return cls(**{{f.name: getattr(s, f.name) for f in dataclasses.fields(cls)}})\n\n    \
             def to_c(self) -> {name}:\n        \
             \"\"\"A ``{name}`` with these values and ``struct_size`` set.\"\"\"\n        \
             s = {name}(**dataclasses.asdict(self))\n        \
             s.struct_size = C.sizeof({name})\n        \
             return s\n"
        )
        .unwrap();
    }
    o.push_str(
        "\n\n# Every function of janus.h: name -> (restype, argtypes).\n\
         PROTOTYPES: Dict[str, Tuple[Any, Tuple[Any, ...]]] = {\n",
    );
    for f in &h.functions {
        o.push_str(&comment(&f.doc, "    "));
        writeln!(o, "    # C: {}", signature(f)).unwrap();
        let args: Vec<String> = f.args.iter().map(|a| ctype(&a.ty) + ",").collect();
        writeln!(
            o,
            "    \"{}\": ({}, ({})),",
            ident(&f.name),
            ctype(&f.ret),
            args.join(" ")
        )
        .unwrap();
    }
    o.push_str(
        "}\n\n\n\
         def bind(lib: C.CDLL) -> C.CDLL:\n    \
         \"\"\"Sets the restype and argtypes of every function of ``PROTOTYPES`` on\n    \
         ``lib`` (an AttributeError names a function the library lacks).\"\"\"\n    \
         for name, (restype, argtypes) in PROTOTYPES.items():\n        \
         function = getattr(lib, name)\n        \
         function.restype = restype\n        \
         function.argtypes = argtypes\n    \
         return lib\n",
    );
    o
}

#[test]
fn python_binding_is_generated_from_the_header() {
    let fresh = generate(&c_header::janus_h());
    generated::assert_fresh(GENERATED, &fresh, "JANUS_BLESS_PYTHON", "python");
}

// ------------------------------------------- what ctypes made of it

/// Run by `python3` with the path of `_abi.py` and of `libjanus.so`: loads
/// the module on its own (no package, no NumPy), binds the library and
/// prints the layout lines of [`layout::c_layout`], then one line per
/// struct field (`kind T.f KIND`) and per function (`fn NAME RET ARGS..`)
/// with the kinds of [`Header::kind`] as ctypes sees them.
const INTROSPECT: &str = r#"
import ctypes as C, importlib.util, sys
spec = importlib.util.spec_from_file_location("_abi", sys.argv[1])
abi = sys.modules["_abi"] = importlib.util.module_from_spec(spec)
spec.loader.exec_module(abi)
abi.bind(C.CDLL(sys.argv[2]))
SCALARS = {C.c_double: "f64", C.c_int64: "i64", C.c_size_t: "u64", C.c_int32: "i32",
           C.c_uint32: "u32", C.c_char: "i8", C.c_char_p: "*i8", C.c_void_p: "*void"}
def kind(t):
    if t is None:
        return "void"
    if t in SCALARS:
        return SCALARS[t]
    if isinstance(t, type) and issubclass(t, C._Pointer):
        return "*" + kind(t._type_)
    if isinstance(t, type) and issubclass(t, C._CFuncPtr):
        return "*void"
    if isinstance(t, type) and issubclass(t, C.Structure):
        return t.__name__
    raise SystemExit(f"no kind for {t!r}")
for name, value in sorted(vars(abi).items()):
    if isinstance(value, type) and issubclass(value, C.Structure) and hasattr(value, "_fields_"):
        print(f"struct {name} {C.sizeof(value)}")
        for f, t in value._fields_:
            d = getattr(value, f)
            print(f"field {name}.{f} {d.offset} {d.size}")
            print(f"kind {name}.{f} {kind(t)}")
    elif isinstance(value, int) and not isinstance(value, bool) and name.startswith("JANUS_"):
        print(f"const {name} {value}")
for name, (restype, argtypes) in abi.PROTOTYPES.items():
    print(" ".join(["fn", name, kind(restype)] + [kind(a) for a in argtypes]))
"#;

/// Every struct of `_abi.py` has gcc's size and its fields gcc's offsets and
/// sizes, with the header's kinds; every constant has gcc's value; every
/// function has the header's return and argument kinds and is found in
/// `libjanus.so`.
#[test]
fn python_ctypes_match_the_c_compiler_the_header_and_the_library() {
    let h = c_header::janus_h();
    let out = run(Command::new("python3")
        .args(["-c", INTROSPECT])
        .arg(root().join(GENERATED))
        .arg(lib_dir().join("libjanus.so")));
    let mut python: Vec<String> = Vec::new();
    let (mut kinds, mut functions) = (Vec::new(), Vec::new());
    for line in out.lines().map(String::from) {
        match line.split_once(' ').unwrap().0 {
            "kind" => kinds.push(line),
            "fn" => functions.push(line),
            _ => python.push(line),
        }
    }
    let mut c = layout::c_layout(&scratch("python-layout"), &h);
    python.sort();
    c.sort();
    assert_eq!(python, c, "_abi.py through ctypes (left) and gcc (right)");

    let mut want_kinds: Vec<String> = (h.structs.iter())
        .flat_map(|s| {
            (s.fields.iter()).map(|f| format!("kind {}.{} {}", s.name, f.name, h.kind(&f.ty)))
        })
        .collect();
    kinds.sort();
    want_kinds.sort();
    assert_eq!(
        kinds, want_kinds,
        "field kinds: ctypes (left), janus.h (right)"
    );

    let want_functions: Vec<String> = (h.functions.iter())
        .map(|f| {
            let args = f.args.iter().map(|a| h.kind(&a.ty));
            [format!("fn {}", f.name), h.kind(&f.ret)]
                .into_iter()
                .chain(args)
                .collect::<Vec<_>>()
                .join(" ")
        })
        .collect();
    assert_eq!(
        functions, want_functions,
        "prototypes: ctypes (left), janus.h (right)"
    );
}
