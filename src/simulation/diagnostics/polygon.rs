//! Area and perimeter of a closed polygon given by its vertices in order.

/// Signed area by the shoelace formula,
/// `A = (1/2) sum_k (x_k y_{k+1} - x_{k+1} y_k)` (indices mod `n`): positive
/// for counter-clockwise vertices. Fewer than three vertices give 0.
pub fn signed_area(vertices: &[[f64; 2]]) -> f64 {
    let n = vertices.len();
    let twice: f64 = (0..n)
        .map(|k| {
            let (p, q) = (vertices[k], vertices[(k + 1) % n]);
            p[0] * q[1] - q[0] * p[1]
        })
        .sum();
    0.5 * twice
}

/// Perimeter `sum_k |v_{k+1} - v_k|` of the closed polygon (indices mod `n`).
/// Two vertices give twice their distance (the segment traversed both ways).
pub fn perimeter(vertices: &[[f64; 2]]) -> f64 {
    let n = vertices.len();
    (0..n)
        .map(|k| {
            let (p, q) = (vertices[k], vertices[(k + 1) % n]);
            libm::hypot(q[0] - p[0], q[1] - p[1])
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use alloc::vec::Vec;
    use core::f64::consts::PI;

    #[test]
    fn regular_polygon() {
        // n-gon of circumradius r: area (n/2) r^2 sin(2 pi/n), perimeter
        // 2 n r sin(pi/n)
        let (r, centre) = (3.0, [1.0, -2.0]);
        for n in [3usize, 4, 7, 40] {
            let v: Vec<[f64; 2]> = (0..n)
                .map(|k| {
                    let (s, c) = libm::sincos(2.0 * PI * k as f64 / n as f64 + 0.3);
                    [centre[0] + r * c, centre[1] + r * s]
                })
                .collect();
            let nf = n as f64;
            let area = 0.5 * nf * r * r * libm::sin(2.0 * PI / nf);
            assert!((signed_area(&v) - area).abs() < 1e-13 * area * nf);
            let rev: Vec<[f64; 2]> = v.iter().rev().copied().collect();
            assert!((signed_area(&rev) + area).abs() < 1e-13 * area * nf);
            let len = 2.0 * nf * r * libm::sin(PI / nf);
            assert!((perimeter(&v) - len).abs() < 1e-14 * len * nf);
        }
    }

    #[test]
    fn degenerate_polygons() {
        assert_eq!(signed_area(&[]), 0.0);
        assert_eq!(signed_area(&[[1.0, 2.0], [4.0, 6.0]]), 0.0);
        assert_eq!(perimeter(&[[1.0, 2.0], [4.0, 6.0]]), 10.0);
        assert_eq!(perimeter(&[[1.0, 2.0]]), 0.0);
    }
}
