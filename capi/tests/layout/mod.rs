//! The layout of the header's structs and the values of its constants as
//! the C compiler sees them, as lines that a binding's own description must
//! reproduce: `struct T SIZE`, `field T.f OFFSET SIZE`, `const NAME VALUE`.
#![allow(dead_code)]

use std::fmt::Write;
use std::path::Path;
use std::process::Command;

use crate::c_header::Header;
use crate::toolchain::{compile, run};

/// What gcc makes of `include/janus.h`: `sizeof` of every struct, `offsetof`
/// and `sizeof` of every field, the value of every integer constant, printed
/// by a program built in `dir`.
pub fn c_layout(dir: &Path, h: &Header) -> Vec<String> {
    let mut c = String::from("#include <stddef.h>\n#include <stdio.h>\n\n#include \"janus.h\"\n\n");
    c.push_str("int main(void) {\n");
    for s in &h.structs {
        let t = &s.name;
        writeln!(c, "    printf(\"struct {t} %zu\\n\", sizeof({t}));").unwrap();
        for f in &s.fields {
            let f = &f.name;
            writeln!(
                c,
                "    printf(\"field {t}.{f} %zu %zu\\n\", offsetof({t}, {f}), sizeof((({t} *)0)->{f}));"
            )
            .unwrap();
        }
    }
    for k in h.constants() {
        let k = &k.name;
        writeln!(c, "    printf(\"const {k} %lld\\n\", (long long)({k}));").unwrap();
    }
    c.push_str("    return 0;\n}\n");
    let src = dir.join("layout.c");
    std::fs::write(&src, c).unwrap();
    let exe = compile(dir, &src, "layout_c");
    run(&mut Command::new(exe))
        .lines()
        .map(String::from)
        .collect()
}

/// A field as a binding describes it: name, size and alignment in bytes.
pub struct Field {
    pub name: String,
    pub size: usize,
    pub align: usize,
}

/// The `struct` and `field` lines of [`c_layout`] for a binding's structs,
/// laid out by C's rule (each field at the next multiple of its alignment,
/// the struct's size a multiple of its largest alignment).
pub fn layout_lines(structs: &[(String, Vec<Field>)]) -> Vec<String> {
    let mut out = Vec::new();
    for (name, fields) in structs {
        let mut at = 0usize;
        let mut lines = Vec::new();
        for f in fields {
            at = at.next_multiple_of(f.align);
            lines.push(format!("field {name}.{} {at} {}", f.name, f.size));
            at += f.size;
        }
        let align = fields.iter().map(|f| f.align).max().unwrap_or(1);
        out.push(format!("struct {name} {}", at.next_multiple_of(align)));
        out.extend(lines);
    }
    out
}

/// Size and alignment of a binding type of kind `kind` ([`Header::kind`]) on
/// this (LP64) target.
pub fn size_of_kind(kind: &str) -> (usize, usize) {
    match kind {
        k if k.starts_with('*') => (8, 8),
        "f64" | "i64" | "u64" => (8, 8),
        "i32" | "u32" => (4, 4),
        "i8" => (1, 1),
        other => panic!("no size for a field of kind {other}"),
    }
}
