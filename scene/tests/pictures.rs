//! The runner's pictures open and look right: every PNG decoded by the `png`
//! crate's decoder has the size the scene asks for, a snapshot with the field
//! shows the colour bar of `u` where `snapshot::colour_bar` says (every
//! column the colour map's colour at its value), one without the field has
//! none, and every SVG plot parses as XML with its title and axis labels.

use std::path::{Path, PathBuf};

use janus_scene::colormap::order_parameter;
use janus_scene::parse::parse_scene;
use janus_scene::run::{run, Job};
use janus_scene::snapshot::{colour_bar, FIELD_FADE};

const SCENE: &str = r#"
name = "pictures"
[particles]
kind = "random_box"
count = 6
width = 12.0
height = 12.0
seed = 3
b = 1.0
[flow]
kind = "shear"
rate = 0.05
[run]
dt = 0.2
steps = 4
[output]
every = 2
width = 320
field = FIELD
streamlines = true
"#;

fn run_scene(field: bool) -> PathBuf {
    let out = std::env::temp_dir().join(format!("janus-pictures-{field}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let text = SCENE.replace("FIELD", &field.to_string());
    let job = Job {
        scene: parse_scene("pictures.toml", &text).unwrap(),
        scene_file: "pictures.toml".into(),
        scene_text: text,
        out: out.clone(),
        resume: None,
        quiet: true,
    };
    run(&job).unwrap();
    out
}

/// The decoded 8-bit RGB pixels of a PNG file, with its size.
fn decode(path: &Path) -> (u32, u32, Vec<u8>) {
    let file = std::fs::File::open(path).unwrap();
    let mut reader = png::Decoder::new(std::io::BufReader::new(file))
        .read_info()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    assert_eq!(info.color_type, png::ColorType::Rgb, "{}", path.display());
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    buf.truncate(info.buffer_size());
    (info.width, info.height, buf)
}

/// Whether the middle row of the colour bar of a `w x h` picture shows the
/// colour map of `u` from `-u_max` to `u_max`, column by column.
fn has_colour_bar(w: u32, h: u32, rgb: &[u8]) -> bool {
    let [x0, y0, x1, y1] = colour_bar(w as usize, h as usize);
    let y = (y0 + y1) / 2;
    let len = (x1 - x0) as f64;
    // the bar's frame is drawn over its first and last columns
    (x0 + 1..x1 - 1).all(|x| {
        let s = 2.0 * ((x - x0) as f64 + 0.5) / len - 1.0;
        let k = 3 * (y * w as usize + x);
        rgb[k..k + 3] == order_parameter(s, 1.0, FIELD_FADE)
    })
}

#[test]
fn snapshots_and_plots_decode_with_their_sizes_and_legends() {
    let out = run_scene(true);
    for step in [0, 4] {
        let path = out.join(format!("snapshots/step_{step:07}.png"));
        let (w, h, rgb) = decode(&path);
        assert_eq!(w, 320);
        // the frame of 6 particles in a 12 nm box is about square
        assert!((200..=440).contains(&h), "{h}");
        assert!(
            has_colour_bar(w, h, &rgb),
            "{}: no colour bar",
            path.display()
        );
        // and the picture is not just the bar: particles' grey insides
        assert!(rgb.chunks(3).any(|p| p == [235, 235, 235]));
    }
    for name in ["free_energy", "local_order", "strain"] {
        let (w, h, rgb) = decode(&out.join(format!("{name}.png")));
        assert_eq!((w, h), (800, 520));
        // the curve's colour is there
        assert!(
            rgb.chunks(3).any(|p| p == [30, 70, 180]),
            "{name}: no curve"
        );
        let svg = std::fs::read_to_string(out.join(format!("{name}.svg"))).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{name}.svg: {e}"));
        let root = doc.root_element();
        assert_eq!(root.tag_name().name(), "svg");
        assert_eq!(root.attribute("width"), Some("800"));
        assert_eq!(root.attribute("height"), Some("520"));
        let texts: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text().map(str::trim))
            .collect();
        assert!(
            texts.iter().any(|t| t.starts_with("pictures: ")),
            "{name}: {texts:?}"
        );
        assert!(texts.contains(&"t (ns)"), "{name}: {texts:?}");
        assert!(
            doc.descendants().any(|n| n.has_tag_name("polyline")),
            "{name}: no curve"
        );
    }
    let _ = std::fs::remove_dir_all(&out);

    // without the field, no colour bar
    let out = run_scene(false);
    let (w, h, rgb) = decode(&out.join("snapshots/step_0000004.png"));
    assert_eq!(w, 320);
    assert!(!has_colour_bar(w, h, &rgb));
    let _ = std::fs::remove_dir_all(&out);
}
