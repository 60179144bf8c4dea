//! An RGB picture (row 0 at the top), the world-to-pixel map of snapshots,
//! and PNG encoding through the `png` crate.

/// An RGB colour.
pub type Rgb = [u8; 3];

/// A `width x height` RGB image, row-major, 3 bytes a pixel.
#[derive(Debug, Clone)]
pub struct Picture {
    pub width: usize,
    pub height: usize,
    pub rgb: Vec<u8>,
}

impl Picture {
    /// A picture filled with `background`.
    pub fn new(width: usize, height: usize, background: Rgb) -> Picture {
        Picture {
            width,
            height,
            rgb: background.repeat(width * height),
        }
    }

    /// The pixel `(px, py)`.
    pub fn get(&self, px: usize, py: usize) -> Rgb {
        let k = 3 * (py * self.width + px);
        [self.rgb[k], self.rgb[k + 1], self.rgb[k + 2]]
    }

    /// Fills the pixels `[x0, x1) x [y0, y1)` that are on the picture.
    pub fn fill_rect(&mut self, x0: usize, y0: usize, x1: usize, y1: usize, c: Rgb) {
        for py in y0..y1.min(self.height) {
            for px in x0..x1.min(self.width) {
                let k = 3 * (py * self.width + px);
                self.rgb[k..k + 3].copy_from_slice(&c);
            }
        }
    }

    /// The picture as a PNG file (8-bit RGB, default compression).
    pub fn png(&self) -> Result<Vec<u8>, String> {
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, self.width as u32, self.height as u32);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder
            .write_header()
            .map_err(|e| format!("PNG encoding: {e}"))?;
        writer
            .write_image_data(&self.rgb)
            .and_then(|()| writer.finish())
            .map_err(|e| format!("PNG encoding: {e}"))?;
        Ok(out)
    }
}

/// A world rectangle mapped onto a picture with equal scales on both axes,
/// `y` up: pixel `(px, py) = ((x - xmin) scale, (ymax - y) scale)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    pub xmin: f64,
    pub ymax: f64,
    /// Pixels per world unit.
    pub scale: f64,
}

impl View {
    /// Pixel coordinates of the world point `(x, y)`.
    pub fn pixel(&self, x: f64, y: f64) -> [f64; 2] {
        [(x - self.xmin) * self.scale, (self.ymax - y) * self.scale]
    }

    /// World coordinates of the centre of pixel `(px, py)`.
    pub fn world(&self, px: usize, py: usize) -> [f64; 2] {
        [
            self.xmin + (px as f64 + 0.5) / self.scale,
            self.ymax - (py as f64 + 0.5) / self.scale,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn png_decodes_to_the_pixels_and_view_round_trips() {
        let mut p = Picture::new(7, 5, [255, 255, 255]);
        p.fill_rect(2, 1, 9, 3, [10, 20, 30]);
        assert_eq!(p.get(6, 2), [10, 20, 30]);
        assert_eq!(p.get(1, 2), [255, 255, 255]);
        let bytes = p.png().unwrap();
        let mut reader = png::Decoder::new(bytes.as_slice()).read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!((info.width, info.height), (7, 5));
        assert_eq!(info.color_type, png::ColorType::Rgb);
        assert_eq!(&buf[..info.buffer_size()], p.rgb.as_slice());

        let v = View {
            xmin: -2.0,
            ymax: 3.0,
            scale: 10.0,
        };
        let [x, y] = v.world(5, 7);
        let [px, py] = v.pixel(x, y);
        assert_eq!([px, py], [5.5, 7.5]);
        assert!((x + 1.45).abs() < 1e-12 && (y - 2.25).abs() < 1e-12);
    }
}
