//! Batch-means statistics of a Markov chain's histogram, shared by the
//! equilibrium tests (`tests/brownian_boltzmann.rs`,
//! `tests/brownian_hard_core.rs`): the run is cut into batches, each many
//! correlation times long; a bin's estimate is the mean of its batches'
//! fractions and its standard error their standard deviation over
//! `sqrt(B)`.

/// The integrated autocorrelation time of `x`, in samples:
/// `1 + 2 sum_{t >= 1} rho(t)`, summed while `rho(t) > 0` (the first
/// negative estimate ends the window).
pub fn autocorrelation_time(x: &[f64]) -> f64 {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let c = |t: usize| {
        (0..n - t)
            .map(|i| (x[i] - mean) * (x[i + t] - mean))
            .sum::<f64>()
            / n as f64
    };
    let c0 = c(0);
    let mut tau = 1.0;
    for t in 1..n / 2 {
        let rho = c(t) / c0;
        if rho <= 0.0 {
            break;
        }
        tau += 2.0 * rho;
    }
    tau
}

/// Bin `b`'s batch mean and its standard error over the batches'
/// `fractions` (one histogram each).
pub fn mean_and_error(fractions: &[Vec<f64>], b: usize) -> (f64, f64) {
    let k = fractions.len() as f64;
    let mean = fractions.iter().map(|f| f[b]).sum::<f64>() / k;
    let var = fractions.iter().map(|f| (f[b] - mean).powi(2)).sum::<f64>() / (k - 1.0);
    (mean, (var / k).sqrt())
}
