//! The one place where the kernel goes parallel: an output array split into
//! equal chunks (one per particle), each filled by the same closure. With the
//! `rayon` feature the chunks are filled on rayon's pool; without it, in order.
//! Every output value is computed by the same operations either way, so results
//! do not depend on the thread count.

/// Calls `f(i, chunk_i)` for each consecutive chunk of `out` of length `chunk`.
#[cfg(not(feature = "rayon"))]
pub fn for_each_chunk<F>(out: &mut [f64], chunk: usize, f: F)
where
    F: Fn(usize, &mut [f64]) + Sync + Send,
{
    out.chunks_mut(chunk).enumerate().for_each(|(i, c)| f(i, c));
}

/// Calls `f(i, chunk_i)` for each consecutive chunk of `out` of length `chunk`.
#[cfg(feature = "rayon")]
pub fn for_each_chunk<F>(out: &mut [f64], chunk: usize, f: F)
where
    F: Fn(usize, &mut [f64]) + Sync + Send,
{
    use rayon::prelude::*;
    out.par_chunks_mut(chunk)
        .enumerate()
        .for_each(|(i, c)| f(i, c));
}

/// Calls `f(i, a_i, b_i)` for the `i`-th chunks of `a` (length `ca`) and `b`
/// (length `cb`), in parallel as [`for_each_chunk`].
#[cfg(not(feature = "rayon"))]
pub fn for_each_chunk_pair<F>(a: &mut [f64], ca: usize, b: &mut [f64], cb: usize, f: F)
where
    F: Fn(usize, &mut [f64], &mut [f64]) + Sync + Send,
{
    a.chunks_mut(ca)
        .zip(b.chunks_mut(cb))
        .enumerate()
        .for_each(|(i, (x, y))| f(i, x, y));
}

/// Calls `f(i, a_i, b_i)` for the `i`-th chunks of `a` (length `ca`) and `b`
/// (length `cb`), in parallel as [`for_each_chunk`].
#[cfg(feature = "rayon")]
pub fn for_each_chunk_pair<F>(a: &mut [f64], ca: usize, b: &mut [f64], cb: usize, f: F)
where
    F: Fn(usize, &mut [f64], &mut [f64]) + Sync + Send,
{
    use rayon::prelude::*;
    a.par_chunks_mut(ca)
        .zip(b.par_chunks_mut(cb))
        .enumerate()
        .for_each(|(i, (x, y))| f(i, x, y));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fills_every_chunk_with_its_index() {
        let mut out = [0.0; 12];
        for_each_chunk(&mut out, 3, |i, c| c.iter_mut().for_each(|v| *v = i as f64));
        assert_eq!(out, [0., 0., 0., 1., 1., 1., 2., 2., 2., 3., 3., 3.]);
    }
}
