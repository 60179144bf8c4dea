//! The FFI harness: compiles the C, C++ and Fortran programs of `ffi-tests/`
//! against the `libjanus.a` cargo built for this test run, runs them (the C
//! ones under valgrind), and compares what they print with the same scene
//! run through the kernel's Rust API: bit for bit, for every thread count.
//! Also: `include/janus.f90` against `include/janus.h` (every function, its
//! argument count, every struct field's name, kind, offset and size, every
//! constant), an older caller's shorter structs, the examples, and an
//! install with a pkg-config file.
//!
//! Needs gcc, g++, gfortran, valgrind and pkg-config.

mod c_header;
mod common;
mod layout;
mod toolchain;

use std::process::Command;

use common::*;
use toolchain::*;

const STEPS: usize = 4;

fn values(text: &str) -> Vec<f64> {
    text.split_whitespace()
        .map(|v| v.parse().unwrap_or_else(|_| panic!("not a number: {v}")))
        .collect()
}

/// What the scene programs print, computed through the Rust API.
fn expected() -> Vec<f64> {
    expected_with(native(true))
}

/// What `sim` prints before its first step and after each of `STEPS`.
fn expected_with(mut sim: kernel::Simulation) -> Vec<f64> {
    let mut out = observe_native(&mut sim);
    for _ in 0..STEPS {
        sim.step(DT).unwrap();
        out.extend(observe_native(&mut sim));
    }
    out
}

#[test]
fn c_scene_matches_the_rust_api_bit_for_bit_under_valgrind() {
    let dir = scratch("c");
    let exe = build(&dir, "scene.c", "scene");
    let want = expected();
    for (threads, variant) in [
        ("1", "heap"),
        ("2", "heap"),
        ("1", "callback"),
        ("2", "caller-memory"),
    ] {
        let got = values(&valgrind(&exe, &[threads, variant]));
        assert_eq!(got.len(), 29 * (STEPS + 1), "{threads} {variant}");
        assert_bits(&got, &want);
    }
}

#[test]
fn cpp_scene_matches_the_rust_api_bit_for_bit() {
    let dir = scratch("cpp");
    let exe = build(&dir, "scene.cpp", "scene_cpp");
    let want = expected();
    for threads in ["1", "2"] {
        assert_bits(&values(&run(Command::new(&exe).arg(threads))), &want);
    }
}

#[test]
fn fortran_scene_matches_the_rust_api_bit_for_bit() {
    let dir = scratch("fortran");
    let exe = build(&dir, "scene.f90", "scene_f90");
    let want = expected();
    for threads in ["1", "2"] {
        assert_bits(&values(&run(Command::new(&exe).arg(threads))), &want);
    }
}

/// The thermal noise's temperature and seed of the programs' `KBT SEED`
/// arguments.
const THERMAL: (&str, &str) = ("4.11", "5");

/// What the scene programs print with `KBT SEED`, through the Rust API.
fn expected_thermal() -> Vec<f64> {
    let params = kernel::Params {
        kbt: THERMAL.0.parse().unwrap(),
        ..Default::default()
    };
    let options = kernel::Options {
        thermal_seed: THERMAL.1.parse().unwrap(),
        ..Default::default()
    };
    expected_with(native_at(params, options))
}

/// With the temperature on (`janus_params.kbt`, `janus_options.thermal_seed`)
/// the C program steps bit for bit as the Rust API, on one and two threads,
/// from the heap and from caller memory (the thermal buffers in it), and the
/// noise moved the particles (the deterministic run differs).
#[test]
fn c_thermal_scene_matches_the_rust_api_bit_for_bit_under_valgrind() {
    let dir = scratch("c_thermal");
    let exe = build(&dir, "scene.c", "scene");
    let want = expected_thermal();
    assert_ne!(want, expected());
    for (threads, variant) in [("1", "heap"), ("2", "caller-memory")] {
        let got = values(&valgrind(&exe, &[threads, variant, THERMAL.0, THERMAL.1]));
        assert_eq!(got.len(), 29 * (STEPS + 1), "{threads} {variant}");
        assert_bits(&got, &want);
    }
}

/// The same through the Fortran module.
#[test]
fn fortran_thermal_scene_matches_the_rust_api_bit_for_bit() {
    let dir = scratch("fortran_thermal");
    let exe = build(&dir, "scene.f90", "scene_f90");
    let want = expected_thermal();
    for threads in ["1", "2"] {
        let got = values(&run(
            Command::new(&exe).args([threads, THERMAL.0, THERMAL.1])
        ));
        assert_bits(&got, &want);
    }
}

/// The external forces of `host_parts.c` and `host_parts.f90`.
fn host_external() -> kernel::external::ExternalView<'static> {
    kernel::external::ExternalView {
        fx: &[0.4, -1.1, 0.25],
        fy: &[-0.7, 0.3, 0.9],
        torque: &[0.2, 0.6, -0.5],
    }
}

/// A host loop through the parts, with external forces (`host_parts.c`):
/// its checks pass under valgrind and it steps as the Rust API does with the
/// same external forces, bit for bit.
#[test]
fn host_parts_under_valgrind_match_the_rust_api() {
    let dir = scratch("parts");
    let exe = build(&dir, "host_parts.c", "host_parts");
    let got = values(&valgrind(&exe, &[]));
    let mut sim = native(true);
    sim.set_external_forces(host_external()).unwrap();
    assert_eq!(got.len(), 29 * (STEPS + 1));
    assert_bits(&got, &expected_with(sim));
}

/// The parts through the Fortran module (`host_parts.f90`): forces and
/// velocities before and after one step equal the Rust API's dynamics with
/// the same external forces, bit for bit.
#[test]
fn fortran_parts_match_the_rust_api() {
    let dir = scratch("fortran-parts");
    let exe = build(&dir, "host_parts.f90", "host_parts_f90");
    let got = values(&run(&mut Command::new(&exe)));
    let mut sim = native(true);
    sim.set_external_forces(host_external()).unwrap();
    let mut want = Vec::new();
    for step in 0..2 {
        if step > 0 {
            sim.step(DT).unwrap();
        }
        let d = sim.dynamics().unwrap();
        for v in [&d.fx, &d.fy, &d.torque, &d.vx, &d.vy, &d.omega] {
            want.extend_from_slice(v);
        }
    }
    assert_bits(&got, &want);
}

#[test]
fn error_handling_under_valgrind() {
    let dir = scratch("errors");
    let exe = build(&dir, "error_handling.c", "error_handling");
    let out = valgrind(&exe, &[]);
    assert!(out.contains("all statuses as documented"), "{out}");
}

/// Issue 11: size queries, the knob in caller memory, thread counts and a
/// re-entrant callback under valgrind; then creations beyond a 1 GiB
/// address-space limit are OUT_OF_MEMORY, not an abort (without valgrind,
/// whose own mappings the limit would cut).
#[test]
fn limits_are_statuses_under_valgrind_and_a_memory_limit() {
    let dir = scratch("limits");
    let exe = build(&dir, "limits.c", "limits");
    let out = valgrind(&exe, &[]);
    assert!(out.contains("all statuses as documented"), "{out}");
    let out = run(Command::new(&exe).arg("memory-limit"));
    assert!(out.contains("all statuses as documented"), "{out}");
}

/// Issue 11's out-of-range inputs from C (`ffi-tests/ranges.c`): refused
/// naming the parameter, the state unchanged, or answered correctly.
#[test]
fn out_of_range_inputs_are_refused_from_c_under_valgrind() {
    let dir = scratch("ranges");
    let exe = build(&dir, "ranges.c", "ranges");
    let out = valgrind(&exe, &[]);
    assert!(out.contains("ranges: all statuses as documented"), "{out}");
}

/// A program built against the first ABI's shorter structs, each ending at
/// an inaccessible page: every `janus_*_default`, a create, steps with a
/// report, diagnostics and GMRES touch no byte outside its structs, bad
/// sizes write nothing, and what it reads back equals the Rust API run with
/// every default (the fields it lacks took their defaults) bit for bit.
#[test]
fn an_older_caller_is_served_within_its_structs_under_valgrind() {
    let dir = scratch("old");
    let exe = build(&dir, "old_caller.c", "old_caller");
    let out = valgrind(&exe, &[]);
    let got = out
        .strip_suffix("old caller: ok\n")
        .unwrap_or_else(|| panic!("{out}"));
    let mut sim = native(true);
    let mut report = Default::default();
    for _ in 0..STEPS {
        report = sim.step(DT).unwrap();
    }
    let (h, m) = (report.hydrophobic.unwrap(), report.mobility.unwrap());
    let c = report.counts;
    let d = sim.diagnostics().unwrap();
    let s = sim.state();
    let want: Vec<f64> = [
        h.iterations as f64,
        h.residual,
        m.iterations as f64,
        m.residual,
        report.repulsion as u8 as f64,
        report.flow as u8 as f64,
        c.screened_laplace as f64,
        c.stokes as f64,
        c.flow_samples as f64,
        d.energy.hydrophobic,
        d.energy.repulsion,
        d.s2,
        d.local_s2.unwrap(),
        d.strain.unwrap(),
        d.area_fraction,
        d.center_of_mass[0],
        d.center_of_mass[1],
    ]
    .into_iter()
    .chain([s.x, s.y, s.theta].concat())
    .collect();
    assert_bits(&values(got), &want);
}

/// The bind(c) interfaces of janus.f90 with their argument counts.
fn fortran_interfaces() -> Vec<(String, usize)> {
    let text = std::fs::read_to_string(root().join("include/janus.f90")).unwrap();
    let joined = text.replace("&\n", " ");
    let mut out = Vec::new();
    for line in joined.lines() {
        let l = line.trim();
        let Some(at) = l.find("bind(c, name=\"") else {
            continue;
        };
        let name = l[at + 14..].split('"').next().unwrap().to_string();
        if !name.starts_with("janus_") {
            continue;
        }
        let open = l.find('(').unwrap();
        let close = l[open..].find(')').unwrap() + open;
        let args = l[open + 1..close].trim();
        let n = if args.is_empty() {
            0
        } else {
            args.split(',').count()
        };
        out.push((name, n));
    }
    out
}

/// The kind ([`c_header::Header::kind`]) of a Fortran component type.
fn fortran_kind(ty: &str) -> &'static str {
    match ty {
        "real(c_double)" => "f64",
        "integer(c_int64_t)" => "i64",
        "integer(c_size_t)" => "u64",
        "integer(c_int32_t)" => "i32",
        "type(c_ptr)" | "type(c_funptr)" => "*void",
        other => panic!("janus.f90: no kind for {other}"),
    }
}

/// The bind(c) derived types of janus.f90: name, and each component's name
/// and kind, in order.
fn fortran_types() -> Vec<(String, Vec<(String, String)>)> {
    let text = std::fs::read_to_string(root().join("include/janus.f90")).unwrap();
    let mut out: Vec<(String, Vec<(String, String)>)> = Vec::new();
    let mut open = false;
    for line in text.lines().map(str::trim) {
        if let Some(name) = line.strip_prefix("type, bind(c) :: ") {
            out.push((name.to_string(), Vec::new()));
            open = true;
        } else if line == "end type" {
            open = false;
        } else if open {
            let (ty, name) = line.split_once(" :: ").unwrap();
            let kind = fortran_kind(ty).to_string();
            out.last_mut().unwrap().1.push((name.to_string(), kind));
        }
    }
    out
}

/// The `integer(...), parameter :: NAME = VALUE` constants of janus.f90 as
/// [`layout::c_layout`] prints the header's (JANUS_HEADER_ABI_VERSION is
/// the header's JANUS_ABI_VERSION); the real ones are checked by
/// [`fortran_real_constants_match_the_header`].
fn fortran_constants() -> Vec<String> {
    let text = std::fs::read_to_string(root().join("include/janus.f90")).unwrap();
    text.lines()
        .filter_map(|l| l.trim().split_once(", parameter :: "))
        .filter(|(ty, _)| ty.starts_with("integer"))
        .map(|(_, rest)| {
            let (name, value) = rest.split_once(" = ").unwrap();
            let name = name.replace("JANUS_HEADER_ABI_VERSION", "JANUS_ABI_VERSION");
            format!("const {name} {value}")
        })
        .collect()
}

/// The `real(c_double), parameter :: NAME = VALUE` constants of janus.f90
/// equal the header's `#define NAME VALUE` as numbers, and there is at
/// least one.
#[test]
fn fortran_real_constants_match_the_header() {
    let f90 = std::fs::read_to_string(root().join("include/janus.f90")).unwrap();
    let header = std::fs::read_to_string(root().join("include/janus.h")).unwrap();
    let reals: Vec<(&str, f64)> = f90
        .lines()
        .filter_map(|l| l.trim().strip_prefix("real(c_double), parameter :: "))
        .map(|rest| {
            let (name, value) = rest.split_once(" = ").unwrap();
            (name, value.replace('d', "e").parse().unwrap())
        })
        .collect();
    assert!(!reals.is_empty());
    for (name, value) in reals {
        let define = format!("#define {name} ");
        let line = header.lines().find(|l| l.starts_with(&define));
        let c: f64 = line.expect(name)[define.len()..].trim().parse().unwrap();
        assert_eq!(c, value, "{name}");
    }
}

/// A Fortran program printing [`layout::c_layout`]'s `struct` and `field`
/// lines for the derived types of janus.f90, from c_sizeof and c_loc.
fn fortran_layout_program(types: &[(String, Vec<(String, String)>)]) -> String {
    let mut decls = String::new();
    let mut body = String::new();
    for (k, (name, fields)) in types.iter().enumerate() {
        decls.push_str(&format!("  type({name}), target :: v{k}\n"));
        body.push_str(&format!("  call struct('{name}', c_sizeof(v{k}))\n"));
        for (f, _) in fields {
            body.push_str(&format!(
                "  call field('{name}.{f}', &\n    c_loc(v{k}%{f}), c_loc(v{k}), c_sizeof(v{k}%{f}))\n"
            ));
        }
    }
    format!(
        "program layout\n  use, intrinsic :: iso_c_binding\n  use janus\n  implicit none\n{decls}{body}\
contains\n  subroutine struct(name, size)\n    character(len=*), intent(in) :: name\n\
    integer(c_size_t), intent(in) :: size\n    write (*, '(a, 1x, a, 1x, i0)') 'struct', name, size\n\
  end subroutine\n  subroutine field(name, at, base, size)\n    character(len=*), intent(in) :: name\n\
    type(c_ptr), intent(in) :: at, base\n    integer(c_size_t), intent(in) :: size\n\
    write (*, '(a, 1x, a, 2(1x, i0))') 'field', name, &\n\
      transfer(at, 0_c_intptr_t) - transfer(base, 0_c_intptr_t), size\n  end subroutine\n\
end program layout\n"
    )
}

/// janus.f90 against janus.h: the same functions with the same argument
/// counts; the same structs with the same components (names, order, kinds)
/// at the same offsets with the same sizes (c_loc and c_sizeof against the
/// C compiler's offsetof and sizeof); the same constants.
#[test]
fn fortran_module_matches_the_header() {
    let header = c_header::janus_h();
    let mut h: Vec<_> = header
        .functions
        .iter()
        .map(|f| (f.name.clone(), f.args.len()))
        .collect();
    let mut f = fortran_interfaces();
    assert!(
        h.iter()
            .any(|(n, k)| n == "janus_simulation_create_in" && *k == 11),
        "{h:?}"
    );
    h.sort();
    f.sort();
    assert_eq!(h, f, "janus.h (left) and janus.f90 (right) differ");

    let mut types = fortran_types();
    types.sort();
    let mut want: Vec<_> = header
        .structs
        .iter()
        .map(|s| {
            let fields = s
                .fields
                .iter()
                .map(|f| (f.name.clone(), header.kind(&f.ty)));
            (s.name.clone(), fields.collect::<Vec<_>>())
        })
        .collect();
    want.sort();
    assert_eq!(types, want, "janus.f90 (left) and janus.h (right) differ");

    let dir = scratch("layout");
    let c = layout::c_layout(&dir, &header);
    let (mut c_constants, c_structs): (Vec<_>, Vec<_>) =
        c.into_iter().partition(|l| l.starts_with("const "));
    let program = dir.join("layout.f90");
    std::fs::write(&program, fortran_layout_program(&types)).unwrap();
    let fortran = run(&mut Command::new(compile(&dir, &program, "layout_f90")));
    let mut fortran: Vec<_> = fortran.lines().map(String::from).collect();
    let mut c_structs = c_structs;
    fortran.sort();
    c_structs.sort();
    assert_eq!(
        fortran, c_structs,
        "janus.f90 (left) and janus.h (right) differ"
    );
    let mut f_constants = fortran_constants();
    f_constants.sort();
    c_constants.sort();
    assert_eq!(
        f_constants, c_constants,
        "janus.f90 (left), janus.h (right)"
    );
}

#[test]
fn install_and_pkg_config_then_build_the_examples() {
    let dir = scratch("install");
    let prefix = dir.join("prefix");
    run(Command::new(root().join("scripts/install.sh"))
        .arg(&prefix)
        .arg(lib_dir()));
    let pc = prefix.join("lib/pkgconfig");
    let flags = run(Command::new("pkg-config")
        .args(["--cflags", "--libs", "janus"])
        .env("PKG_CONFIG_PATH", &pc));
    let want = format!("-I{0}/include -L{0}/lib -ljanus", prefix.display());
    assert_eq!(flags.trim(), want);
    let libdir = prefix.join("lib");
    // C, linked against the installed shared library with pkg-config's flags.
    let c = dir.join("driver_c");
    run(Command::new("gcc")
        .args(["-std=c11", "-Wall", "-Werror"])
        .arg(root().join("examples/c/driver.c"))
        .args(flags.split_whitespace())
        .arg("-o")
        .arg(&c));
    let out = run(Command::new(&c).env("LD_LIBRARY_PATH", &libdir));
    assert!(out.contains("after 10 steps"), "{out}");
    // C++, the same way.
    let cpp = dir.join("driver_cpp");
    run(Command::new("g++")
        .args(["-std=c++17", "-Wall", "-Werror"])
        .arg(root().join("examples/cpp/driver.cpp"))
        .args(flags.split_whitespace())
        .arg("-o")
        .arg(&cpp));
    let out = run(Command::new(&cpp).env("LD_LIBRARY_PATH", &libdir));
    assert!(out.contains("checkpoint resumed bit for bit"), "{out}");
    // Fortran, against the installed module source and static library.
    let module = dir.join("janus.o");
    run(Command::new("gfortran")
        .args(["-std=f2018", "-c", "-J"])
        .arg(&dir)
        .arg(prefix.join("include/janus.f90"))
        .arg("-o")
        .arg(&module));
    let f = dir.join("driver_f90");
    run(Command::new("gfortran")
        .arg("-I")
        .arg(&dir)
        .arg(root().join("examples/fortran/driver.f90"))
        .arg(&module)
        .arg(libdir.join("libjanus.a"))
        .args(SYSTEM_LIBS)
        .arg("-o")
        .arg(&f));
    let out = run(&mut Command::new(&f));
    assert!(out.contains("GMRES solved"), "{out}");
}
