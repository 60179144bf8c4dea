//! The declarations of `include/janus.h`, parsed: integer `#define`s, enums
//! with their values, opaque and callback typedefs, structs with their fields,
//! functions with their arguments, each with its doc comment. cbindgen writes
//! one declaration a block in a fixed shape, which is all this reads; a
//! declaration it does not recognise is a panic, not a silent omission.
#![allow(dead_code)]

use std::path::Path;

/// A struct field or a function argument: its C type as written (spaces
/// normalised, e.g. `const double *`) and its name.
#[derive(Debug, Clone, PartialEq)]
pub struct Decl {
    pub ty: String,
    pub name: String,
    pub doc: String,
}

#[derive(Debug, Clone)]
pub struct Struct {
    pub name: String,
    pub doc: String,
    pub fields: Vec<Decl>,
}

/// A function or a function-pointer typedef (`ret (*name)(args)`).
#[derive(Debug, Clone)]
pub struct Function {
    pub name: String,
    pub doc: String,
    pub ret: String,
    pub args: Vec<Decl>,
}

#[derive(Debug, Clone)]
pub struct Constant {
    pub name: String,
    pub value: i64,
    pub doc: String,
}

/// An enum: its underlying integer type and its values.
#[derive(Debug, Clone)]
pub struct Enum {
    pub name: String,
    pub doc: String,
    pub repr: String,
    pub variants: Vec<Constant>,
}

#[derive(Debug, Clone, Default)]
pub struct Header {
    pub defines: Vec<Constant>,
    pub enums: Vec<Enum>,
    /// Opaque structs (`typedef struct X X;`).
    pub opaque: Vec<(String, String)>,
    pub callbacks: Vec<Function>,
    pub structs: Vec<Struct>,
    pub functions: Vec<Function>,
}

/// `include/janus.h` of this repository.
pub fn janus_h() -> Header {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../include/janus.h");
    parse(&std::fs::read_to_string(path).unwrap())
}

/// The text of a doc comment `/** ... */` spanning `lines`.
fn doc_text(lines: &[&str]) -> String {
    lines
        .iter()
        .map(|l| {
            let l = l.trim();
            let l = l.strip_prefix("/**").unwrap_or(l);
            let l = l.strip_suffix("*/").unwrap_or(l).trim_end();
            let l = l.strip_prefix('*').unwrap_or(l);
            l.strip_prefix(' ').unwrap_or(l)
        })
        .collect::<Vec<_>>()
        .join("\n")
        .trim()
        .to_string()
}

/// `type name` (a field without its `;`, or an argument) split at the name.
fn decl(text: &str, doc: String) -> Decl {
    let text = text.split_whitespace().collect::<Vec<_>>().join(" ");
    let at = text
        .rfind(|c: char| !(c.is_alphanumeric() || c == '_'))
        .unwrap_or_else(|| panic!("no type in {text:?}"));
    Decl {
        ty: text[..=at].trim().to_string(),
        name: text[at + 1..].to_string(),
        doc,
    }
}

/// The arguments between the outermost parentheses of `text`.
fn args(text: &str) -> Vec<Decl> {
    let open = text.find('(').unwrap();
    let inner = text[open + 1..text.rfind(')').unwrap()].trim();
    match inner {
        "void" => Vec::new(),
        a => a.split(',').map(|a| decl(a, String::new())).collect(),
    }
}

/// `ret name(args)` or, with `pointer`, `ret (*name)(args)`.
fn function(text: &str, doc: String, pointer: bool) -> Function {
    let text = text.trim().trim_end_matches(';');
    if pointer {
        let star = text.find("(*").unwrap();
        let close = star + text[star..].find(')').unwrap();
        let rest = &text[close + 1..];
        return Function {
            name: text[star + 2..close].to_string(),
            doc,
            ret: text[..star]
                .trim()
                .trim_start_matches("typedef ")
                .to_string(),
            args: args(rest),
        };
    }
    let open = text.find('(').unwrap();
    let head = decl(&text[..open], String::new());
    Function {
        name: head.name,
        doc,
        ret: head.ty,
        args: args(&text[open..]),
    }
}

/// `NAME = value` of an enum body.
fn variant(line: &str, doc: String) -> Constant {
    let (name, value) = line.trim_end_matches(',').split_once('=').unwrap();
    Constant {
        name: name.trim().to_string(),
        value: value.trim().parse().unwrap(),
        doc,
    }
}

/// Lines from `lines[*i]` up to the first that ends with `end`, joined;
/// `*i` moves past it.
fn until(lines: &[&str], i: &mut usize, end: &str) -> String {
    let start = *i;
    while !lines[*i].trim_end().ends_with(end) {
        *i += 1;
    }
    *i += 1;
    lines[start..*i].join("\n")
}

pub fn parse(text: &str) -> Header {
    let lines: Vec<&str> = text.lines().collect();
    let mut h = Header::default();
    let mut doc = String::new();
    let mut i = 0;
    while i < lines.len() {
        let l = lines[i].trim();
        if l.starts_with("/**") {
            let start = i;
            until(&lines, &mut i, "*/");
            doc = doc_text(&lines[start..i]);
            continue;
        }
        if l.starts_with("/*") {
            until(&lines, &mut i, "*/");
            continue;
        }
        i += 1;
        let doc = std::mem::take(&mut doc);
        if let Some(rest) = l.strip_prefix("#define ") {
            if let Some((name, value)) = rest.split_once(' ') {
                if let Ok(value) = value.trim().parse() {
                    let name = name.to_string();
                    h.defines.push(Constant { name, value, doc });
                }
            }
        } else if let Some(name) = l.strip_prefix("enum ") {
            let mut e = Enum {
                name: name.to_string(),
                doc,
                repr: String::new(),
                variants: Vec::new(),
            };
            let mut vdoc = String::new();
            loop {
                let v = lines[i].trim();
                if v.starts_with("/**") {
                    let start = i;
                    until(&lines, &mut i, "*/");
                    vdoc = doc_text(&lines[start..i]);
                    continue;
                }
                i += 1;
                if let Some(repr) = v.strip_prefix(": ") {
                    e.repr = repr.to_string();
                } else if v == "};" {
                    break;
                } else if !v.starts_with('#') && v.contains('=') {
                    e.variants.push(variant(v, std::mem::take(&mut vdoc)));
                }
            }
            assert!(!e.repr.is_empty(), "enum {} without a type", e.name);
            h.enums.push(e);
        } else if let Some(rest) = l.strip_prefix("typedef struct ") {
            let name = rest.split_whitespace().next().unwrap().to_string();
            if rest.ends_with(';') {
                h.opaque.push((name, doc));
                continue;
            }
            let mut s = Struct {
                name,
                doc,
                fields: Vec::new(),
            };
            let mut fdoc = String::new();
            loop {
                let f = lines[i].trim();
                if f.starts_with("/**") {
                    let start = i;
                    until(&lines, &mut i, "*/");
                    fdoc = doc_text(&lines[start..i]);
                    continue;
                }
                i += 1;
                if f.starts_with('}') {
                    break;
                }
                let field = f.strip_suffix(';').unwrap_or_else(|| panic!("field {f:?}"));
                s.fields.push(decl(field, std::mem::take(&mut fdoc)));
            }
            h.structs.push(s);
        } else if l.starts_with("typedef ") && l.contains("(*") {
            i -= 1;
            let text = until(&lines, &mut i, ";");
            h.callbacks.push(function(&text, doc, true));
        } else if l.starts_with("typedef ")
            || l.starts_with('#')
            || l.starts_with("extern ")
            || l.starts_with('}')
            || l.is_empty()
        {
            // Include guards, C/C++ switches, `typedef int32_t janus_status;`.
        } else if l.contains("janus_") && l.contains('(') {
            i -= 1;
            let text = until(&lines, &mut i, ";");
            h.functions.push(function(&text, doc, false));
        } else {
            panic!("janus.h line {i} not understood: {l:?}");
        }
    }
    h
}

impl Header {
    /// The kind of a C type as both sides of a binding must agree on it:
    /// `f64, i64, u64, i32, u32, i8, void`, a struct's name, `*` before a
    /// pointer's target. Enums are their integer type; a function-pointer
    /// typedef is `*void` (an address, as Julia's `Ptr{Cvoid}` and
    /// Fortran's `c_funptr` hold it).
    pub fn kind(&self, ty: &str) -> String {
        let ty = ty.replace("const ", "").replace("struct ", "");
        let ty = ty.trim();
        if let Some(target) = ty.strip_suffix('*') {
            return format!("*{}", self.kind(target));
        }
        if let Some(e) = self.enums.iter().find(|e| e.name == ty) {
            return self.kind(&e.repr);
        }
        if self.callbacks.iter().any(|c| c.name == ty) {
            return "*void".into();
        }
        let known = self.structs.iter().map(|s| &s.name);
        if known
            .chain(self.opaque.iter().map(|o| &o.0))
            .any(|n| n == ty)
        {
            return ty.to_string();
        }
        match ty {
            "double" => "f64",
            "int64_t" => "i64",
            "size_t" | "uint64_t" => "u64",
            "int32_t" => "i32",
            "uint32_t" => "u32",
            "char" => "i8",
            "void" => "void",
            other => panic!("unknown C type {other:?}"),
        }
        .to_string()
    }

    /// Every integer constant: the `#define`s and the enums' values.
    pub fn constants(&self) -> Vec<&Constant> {
        let variants = self.enums.iter().flat_map(|e| &e.variants);
        self.defines.iter().chain(variants).collect()
    }
}
