//! The Julia binding, checked without Julia.
//!
//! `examples/julia/JanusABI.jl` is generated here from `include/janus.h`
//! (which `tests/header.rs` keeps equal to cbindgen's output): constants,
//! enums, structs and one `ccall` wrapper per function. The checked-in file
//! must equal what the generator makes now; `JANUS_BLESS_JULIA=1` rewrites
//! it. Then both Julia files are read back as Julia text, independently of
//! the generator, and compared with the C compiler and the library: every
//! struct's fields (names, order, kinds, offsets and sizes from a table of
//! Julia type sizes against gcc's `offsetof` and `sizeof`), every constant's
//! value, and every `ccall` (an exported symbol of `libjanus.so`, the
//! header's return and argument kinds, as many arguments as types, no
//! splatting). The hand-written `Janus.jl` must call only the generated
//! functions. Julia itself never runs here.

mod c_header;
mod generated;
mod layout;
mod toolchain;

use std::collections::BTreeMap;
use std::fmt::Write;
use std::process::Command;

use c_header::{Decl, Function, Header};
use toolchain::{lib_dir, root, run, scratch};

const GENERATED: &str = "examples/julia/JanusABI.jl";
const HAND_WRITTEN: &str = "examples/julia/Janus.jl";

// ---------------------------------------------------------------- generator

/// Julia's reserved words, which a C name must not be.
const JULIA_KEYWORDS: [&str; 34] = [
    "baremodule",
    "begin",
    "break",
    "catch",
    "const",
    "continue",
    "do",
    "else",
    "elseif",
    "end",
    "export",
    "false",
    "finally",
    "for",
    "function",
    "global",
    "if",
    "import",
    "let",
    "local",
    "macro",
    "module",
    "quote",
    "return",
    "struct",
    "true",
    "try",
    "using",
    "while",
    "abstract",
    "mutable",
    "primitive",
    "type",
    "outer",
];

/// A C name as a Julia identifier.
fn ident(name: &str) -> &str {
    assert!(
        !JULIA_KEYWORDS.contains(&name),
        "{name} is a Julia keyword: teach the generator to rename it"
    );
    name
}

/// The Julia type of a C type of janus.h.
fn julia_type(ty: &str) -> String {
    let ty = ty.replace("const ", "").replace("struct ", "");
    let ty = ty.trim();
    if let Some(target) = ty.strip_suffix('*') {
        return format!("Ptr{{{}}}", julia_type(target));
    }
    match ty {
        "double" => "Cdouble",
        "int64_t" => "Int64",
        "int32_t" => "Int32",
        "uint32_t" => "UInt32",
        "size_t" => "Csize_t",
        "char" => "Cchar",
        "void" => "Cvoid",
        name if name.starts_with("janus_") => name,
        other => panic!("no Julia type for C type {other:?}"),
    }
    .to_string()
}

/// A header doc comment as a Julia docstring body (`\` and `$` escaped).
fn docstring(doc: &str) -> String {
    doc.replace('\\', "\\\\").replace('$', "\\$")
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

/// The zero value of a field of Julia type `ty` in a constructor call.
fn zero(ty: &str) -> &'static str {
    match ty.starts_with("Ptr{") || ty.ends_with("_fn") {
        true => "C_NULL",
        false => "0",
    }
}

/// `examples/julia/JanusABI.jl` from the header.
fn generate(h: &Header) -> String {
    // C keeps structs, typedefs and functions apart only by convention;
    // Julia has one namespace.
    let mut names: Vec<&str> = (h.constants().iter().map(|c| c.name.as_str()))
        .chain(h.enums.iter().map(|e| e.name.as_str()))
        .chain(h.opaque.iter().map(|o| o.0.as_str()))
        .chain(h.callbacks.iter().map(|c| c.name.as_str()))
        .chain(h.structs.iter().map(|s| s.name.as_str()))
        .chain(h.functions.iter().map(|f| f.name.as_str()))
        .collect();
    let count = names.len();
    names.sort();
    names.dedup();
    assert_eq!(
        names.len(),
        count,
        "two declarations of janus.h share a name"
    );
    let mut o = String::from(
        "# JanusABI.jl -- the low-level Julia binding of the janus C ABI, generated\n\
# from include/janus.h by capi/tests/julia.rs; do not edit. Regenerate with:\n\
#   JANUS_BLESS_JULIA=1 cargo test -p janus-capi --test julia\n\
#\n\
# One definition per declaration of the header, with the header's names:\n\
# integer constants; each enum as its integer type and its values; each\n\
# struct as an isbits struct with the same fields in the same order (T() is\n\
# a zeroed T whose struct_size is sizeof(T), ready for janus_T_default); the\n\
# opaque janus_simulation; each C function as a Julia function of the same\n\
# arguments that ccalls it with the header's types. Pass structs as Ref(x)\n\
# (read the result back with r[]), arrays as Vector{Cdouble}, handles as\n\
# Ptr{janus_simulation}. The docstrings are the header's.\n\
#\n\
# Checked without Julia: capi/tests/julia.rs compares every struct's layout\n\
# and every constant with the C compiler and every ccall with the header and\n\
# the symbols of libjanus.so. This file has never been executed: Julia is\n\
# not installed where it is generated.\n\
module JanusABI\n\n\
\"\"\"The libjanus shared library: `ENV[\"JANUS_LIB\"]` when set, else `libjanus`\n\
on the library search path.\"\"\"\n\
const libjanus = get(ENV, \"JANUS_LIB\", \"libjanus\")\n",
    );
    for d in &h.defines {
        let (name, value) = (ident(&d.name), d.value);
        write!(
            o,
            "\n\"\"\"{}\"\"\"\nconst {name} = {value}\n",
            docstring(&d.doc)
        )
        .unwrap();
    }
    for e in &h.enums {
        let (name, repr) = (ident(&e.name), julia_type(&e.repr));
        write!(
            o,
            "\n\"\"\"{}\"\"\"\nconst {name} = {repr}\n",
            docstring(&e.doc)
        )
        .unwrap();
        for v in &e.variants {
            let (vname, value) = (ident(&v.name), v.value);
            let doc = docstring(&v.doc);
            write!(o, "\"\"\"{doc}\"\"\"\nconst {vname} = {name}({value})\n").unwrap();
        }
    }
    for (name, doc) in &h.opaque {
        let name = ident(name);
        write!(
            o,
            "\n\"\"\"{}\"\"\"\nmutable struct {name} end\n",
            docstring(doc)
        )
        .unwrap();
    }
    for c in &h.callbacks {
        let doc = docstring(&c.doc);
        let name = ident(&c.name);
        let sig = signature(c).replacen(&c.name, "(*)", 1);
        write!(
            o,
            "\n\"\"\"{doc}\n\nC: `{sig}`; make one with `@cfunction`.\"\"\"\n"
        )
        .unwrap();
        writeln!(o, "const {name} = Ptr{{Cvoid}}").unwrap();
    }
    for s in &h.structs {
        let name = ident(&s.name);
        write!(o, "\n\"\"\"{}\"\"\"\nstruct {name}\n", docstring(&s.doc)).unwrap();
        let mut zeros = Vec::new();
        for f in &s.fields {
            for line in f.doc.lines() {
                writeln!(o, "    # {line}").unwrap();
            }
            let ty = julia_type(&f.ty);
            writeln!(o, "    {}::{ty}", ident(&f.name)).unwrap();
            zeros.push(zero(&ty));
        }
        let size = format!("sizeof({name})");
        zeros[0] = &size;
        o.push_str("end\n\n");
        writeln!(
            o,
            "\"\"\"A zeroed `{name}` whose `struct_size` is `sizeof({name})`.\"\"\"\n\
             {name}() = {name}({})",
            zeros.join(", ")
        )
        .unwrap();
    }
    for f in &h.functions {
        let name = ident(&f.name);
        let args: Vec<&str> = f.args.iter().map(|a| ident(&a.name)).collect();
        let types: Vec<String> = f.args.iter().map(|a| julia_type(&a.ty)).collect();
        let tuple = match types.len() {
            1 => format!("({},)", types[0]),
            _ => format!("({})", types.join(", ")),
        };
        let call_args: String = args.iter().map(|a| format!(", {a}")).collect();
        write!(
            o,
            "\n\"\"\"\n    {name}({})\n\n{}\n\nC: `{}`\n\"\"\"\n\
             function {name}({})\n    ccall((:{name}, libjanus), {}, {tuple}{call_args})\nend\n",
            args.join(", "),
            docstring(&f.doc),
            signature(f),
            args.join(", "),
            julia_type(&f.ret),
        )
        .unwrap();
    }
    o.push_str("\nend # module JanusABI\n");
    o
}

#[test]
fn julia_binding_is_generated_from_the_header() {
    let fresh = generate(&c_header::janus_h());
    generated::assert_fresh(GENERATED, &fresh, "JANUS_BLESS_JULIA", "julia");
}

// ------------------------------------------------ reading the Julia back

/// What a Julia file declares, read as Julia text: type aliases
/// (`const A = T`), integer constants (`const N = 3`, `const N = T(3)`),
/// structs with their `field::Type` lines, and every `ccall(...)`.
#[derive(Default)]
struct Julia {
    aliases: BTreeMap<String, String>,
    constants: BTreeMap<String, i64>,
    structs: Vec<(String, Vec<(String, String)>)>,
    opaque: Vec<String>,
    ccalls: Vec<String>,
}

/// The text of `ccall(` ... its matching `)`, for each `ccall(` in `text`.
fn ccalls(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for (at, _) in text.match_indices("ccall(") {
        let mut depth = 0;
        let end = text[at..]
            .char_indices()
            .find(|&(_, c)| {
                depth += match c {
                    '(' | '{' => 1,
                    ')' | '}' => -1,
                    _ => 0,
                };
                depth == 0 && c == ')'
            })
            .map(|(k, _)| at + k + 1)
            .unwrap_or_else(|| panic!("unclosed ccall at byte {at}"));
        out.push(text[at..end].to_string());
    }
    out
}

/// The code of a Julia file: its text without docstrings and comments.
fn code_of(text: &str) -> String {
    let mut code = String::new();
    for (k, part) in text.split("\"\"\"").enumerate() {
        if k % 2 == 0 {
            code.push_str(part);
        }
    }
    code.lines()
        .map(|l| l.split('#').next().unwrap())
        .collect::<Vec<_>>()
        .join("\n")
}

/// The declarations of generated Julia code (see [`Julia`]).
fn read_julia(code: &str) -> Julia {
    let mut j = Julia::default();
    let mut open: Option<(String, Vec<(String, String)>)> = None;
    for line in code.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if let Some(s) = open.as_mut() {
            match line {
                "end" => j.structs.push(open.take().unwrap()),
                _ => {
                    let (name, ty) = line.split_once("::").unwrap();
                    s.1.push((name.trim().to_string(), ty.trim().to_string()));
                }
            }
        } else if let Some(rest) = line.strip_prefix("mutable struct ") {
            j.opaque.push(rest.trim_end_matches(" end").to_string());
        } else if let Some(name) = line.strip_prefix("struct ") {
            open = Some((name.to_string(), Vec::new()));
        } else if let Some((name, value)) = line
            .strip_prefix("const ")
            .and_then(|l| l.split_once(" = "))
        {
            let number = value
                .split_once('(')
                .map_or(value, |(_, v)| v.trim_end_matches(')'));
            match number.parse() {
                Ok(n) => {
                    j.constants.insert(name.to_string(), n);
                }
                Err(_) => {
                    j.aliases.insert(name.to_string(), value.to_string());
                }
            }
        }
    }
    j.ccalls = ccalls(code);
    j
}

impl Julia {
    /// The kind ([`Header::kind`]) of a Julia type, aliases resolved.
    fn kind(&self, ty: &str) -> String {
        let ty = ty.trim();
        if let Some(target) = ty.strip_prefix("Ptr{").and_then(|t| t.strip_suffix('}')) {
            return format!("*{}", self.kind(target));
        }
        if let Some(t) = self.aliases.get(ty) {
            return self.kind(t);
        }
        let declared = self.structs.iter().map(|s| &s.0).chain(&self.opaque);
        if declared.into_iter().any(|n| n == ty) {
            return ty.to_string();
        }
        match ty {
            "Cdouble" | "Float64" => "f64",
            "Int64" | "Clonglong" => "i64",
            "Csize_t" | "UInt64" => "u64",
            "Int32" | "Cint" => "i32",
            "UInt32" | "Cuint" => "u32",
            "Cchar" | "Int8" => "i8",
            "Cvoid" => "void",
            other => panic!("no kind for Julia type {other:?}"),
        }
        .to_string()
    }
}

/// The code of a Julia file of the repository.
fn julia_code(path: &str) -> String {
    code_of(&std::fs::read_to_string(root().join(path)).unwrap())
}

// ------------------------------------------------------------ the checks

/// Every struct of the header in JanusABI.jl: the same fields in the same
/// order with the same kinds, and at the same offsets with the same sizes
/// as gcc lays them out; every constant with gcc's value.
#[test]
fn julia_structs_and_constants_match_the_c_compiler() {
    let h = c_header::janus_h();
    let j = read_julia(&julia_code(GENERATED));
    let mut got: Vec<_> = j
        .structs
        .iter()
        .map(|(name, fields)| {
            let kinds = fields.iter().map(|(f, ty)| (f.clone(), j.kind(ty)));
            (name.clone(), kinds.collect::<Vec<_>>())
        })
        .collect();
    let mut want: Vec<_> = h
        .structs
        .iter()
        .map(|s| {
            let kinds = s.fields.iter().map(|f| (f.name.clone(), h.kind(&f.ty)));
            (s.name.clone(), kinds.collect::<Vec<_>>())
        })
        .collect();
    got.sort();
    want.sort();
    assert_eq!(got, want, "JanusABI.jl (left) and janus.h (right) differ");
    let opaque: Vec<_> = h.opaque.iter().map(|o| o.0.clone()).collect();
    assert_eq!(j.opaque, opaque);

    let described: Vec<(String, Vec<layout::Field>)> = got
        .iter()
        .map(|(name, fields)| {
            let fields = fields.iter().map(|(f, kind)| {
                let (size, align) = layout::size_of_kind(kind);
                layout::Field {
                    name: f.clone(),
                    size,
                    align,
                }
            });
            (name.clone(), fields.collect())
        })
        .collect();
    let mut julia = layout::layout_lines(&described);
    julia.extend(j.constants.iter().map(|(k, v)| format!("const {k} {v}")));
    let mut c = layout::c_layout(&scratch("julia-layout"), &h);
    julia.sort();
    c.sort();
    assert_eq!(julia, c, "JanusABI.jl (left) and the C compiler (right)");
}

/// The symbols `libjanus.so` exports.
fn exported() -> Vec<String> {
    let nm = run(Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(lib_dir().join("libjanus.so")));
    nm.lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(String::from))
        .collect()
}

/// The parts of a `ccall(...)` text at its top-level commas.
fn ccall_parts(call: &str) -> Vec<String> {
    let inner = &call["ccall(".len()..call.len() - 1];
    let mut parts = vec![String::new()];
    let mut depth = 0;
    for c in inner.chars() {
        match c {
            '(' | '{' => depth += 1,
            ')' | '}' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(String::new());
                continue;
            }
            _ => {}
        }
        parts.last_mut().unwrap().push(c);
    }
    parts.iter().map(|p| p.trim().to_string()).collect()
}

/// The types of a ccall's argument-type tuple `(A, B)` or `(A,)` or `()`.
fn tuple_types(tuple: &str) -> Vec<String> {
    let inner = tuple.strip_prefix('(').unwrap().strip_suffix(')').unwrap();
    ccall_parts(&format!("ccall({inner})"))
        .into_iter()
        .filter(|t| !t.is_empty())
        .collect()
}

/// Every ccall of both Julia files names a function of the header that
/// libjanus.so exports, with the header's return and argument kinds and as
/// many arguments as argument types, none splatted; every function of the
/// header has exactly one; the hand-written layer has none of its own.
#[test]
fn julia_ccalls_match_the_header_and_the_library() {
    let h = c_header::janus_h();
    let symbols = exported();
    let generated = read_julia(&julia_code(GENERATED));
    let hand = ccalls(&julia_code(HAND_WRITTEN));
    assert!(
        hand.is_empty(),
        "{HAND_WRITTEN} must call the generated functions only: {hand:?}"
    );
    let mut seen = Vec::new();
    for call in generated.ccalls.iter().chain(&hand) {
        assert!(!call.contains("..."), "a ccall splats: {call}");
        let parts = ccall_parts(call);
        let target = parts[0].trim_start_matches('(').trim_end_matches(')');
        let (symbol, _library) = target.split_once(',').unwrap();
        let symbol = symbol.trim().trim_start_matches(':');
        assert!(symbols.iter().any(|s| s == symbol), "{symbol} not exported");
        let f = h
            .functions
            .iter()
            .find(|f| f.name == symbol)
            .unwrap_or_else(|| panic!("{symbol} is not in janus.h"));
        let types = tuple_types(&parts[2]);
        let kinds = |args: &[Decl]| -> Vec<String> { args.iter().map(|a| h.kind(&a.ty)).collect() };
        let julia_kinds: Vec<String> = types.iter().map(|t| generated.kind(t)).collect();
        assert_eq!(julia_kinds, kinds(&f.args), "argument types of {symbol}");
        assert_eq!(
            generated.kind(&parts[1]),
            h.kind(&f.ret),
            "return of {symbol}"
        );
        assert_eq!(parts.len() - 3, types.len(), "arguments passed to {symbol}");
        seen.push(symbol.to_string());
    }
    let mut all: Vec<_> = h.functions.iter().map(|f| f.name.clone()).collect();
    seen.sort();
    all.sort();
    assert_eq!(seen, all, "one ccall per function of janus.h");
}

/// The hand-written layer takes no raw pointer outside `GC.@preserve`.
#[test]
fn janus_jl_preserves_what_it_points_into() {
    let text = std::fs::read_to_string(root().join(HAND_WRITTEN)).unwrap();
    for line in text.lines().filter(|l| l.contains("pointer(")) {
        assert!(line.contains("GC.@preserve"), "{line}");
    }
}
