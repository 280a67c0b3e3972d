//! Statistics of repeated readings: offsets from the exact phase, standard deviation,
//! peak-to-peak per batch (the report's 100-sample histograms) and histograms.
//!
//! Units: counts (LSB, `2^-bits` of an electrical revolution); arcsec via the channel's
//! LSB size.

use serde::{Deserialize, Serialize};

/// One histogram bin: one reading value (one LSB wide).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "EncoderHistogramBin"))]
pub struct HistogramBin {
    /// The reading, counts (wrapped into one revolution).
    pub reading_counts: i64,
    /// Bin centre relative to the exact (noise-free, unquantised) phase, counts.
    pub offset_counts: f64,
    /// The same in mechanical arcsec of the channel read.
    pub offset_arcsec: f64,
    /// Readings in the bin.
    pub readings: usize,
    /// Fraction of all readings in the bin.
    pub fraction: f64,
}

/// Summary statistics of a set of readings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "EncoderNoiseSummary"))]
pub struct NoiseSummary {
    /// Readings.
    pub readings: usize,
    /// Sample standard deviation, counts.
    pub std_counts: f64,
    /// Mean reading minus the exact phase, counts (quantisation bias plus noise bias).
    pub mean_offset_counts: f64,
    /// rms of reading minus exact phase, counts (`√(std² + mean²)`, the error of one reading).
    pub rms_error_counts: f64,
    /// Peak-to-peak (max − min) of a batch, averaged over the whole batches, counts.
    pub peak_to_peak_counts: f64,
    /// Smallest batch peak-to-peak, counts.
    pub peak_to_peak_min_counts: f64,
    /// Largest batch peak-to-peak, counts.
    pub peak_to_peak_max_counts: f64,
    /// Batch size of the peak-to-peak.
    pub batch_size: usize,
    /// Excess kurtosis (0 for a Gaussian; large for a sharp peak with long tails).
    pub excess_kurtosis: f64,
    /// Distinct levels between the smallest and largest reading of the whole run
    /// (max − min + 1).
    pub levels_spanned: usize,
}

/// Offsets of `readings` from the `exact` phase (counts), wrapped into ±half a revolution.
pub fn offsets(readings: &[f64], exact_counts: f64, counts_per_rev: f64) -> Vec<f64> {
    readings
        .iter()
        .map(|r| {
            let d = r - exact_counts;
            d - counts_per_rev * (d / counts_per_rev).round()
        })
        .collect()
}

/// Summary of `offsets` (counts) with peak-to-peak over batches of `batch` readings (the whole
/// set when shorter).
pub fn summarize(offsets: &[f64], batch: usize) -> NoiseSummary {
    let n = offsets.len();
    let nf = n.max(1) as f64;
    let mean = offsets.iter().sum::<f64>() / nf;
    let var = if n > 1 {
        offsets.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (nf - 1.0)
    } else {
        0.0
    };
    let ms = offsets.iter().map(|x| x * x).sum::<f64>() / nf;
    let m4 = offsets.iter().map(|x| (x - mean).powi(4)).sum::<f64>() / nf;
    let m2 = offsets.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / nf;
    let excess_kurtosis = if m2 > 0.0 { m4 / (m2 * m2) - 3.0 } else { 0.0 };
    let batch = batch.clamp(1, n.max(1));
    let mut pp_sum = 0.0;
    let mut pp_min = f64::INFINITY;
    let mut pp_max: f64 = 0.0;
    let mut batches = 0usize;
    for c in offsets.chunks_exact(batch) {
        let (lo, hi) = min_max(c);
        let pp = hi - lo;
        pp_sum += pp;
        pp_min = pp_min.min(pp);
        pp_max = pp_max.max(pp);
        batches += 1;
    }
    let (lo, hi) = min_max(offsets);
    NoiseSummary {
        readings: n,
        std_counts: var.sqrt(),
        mean_offset_counts: mean,
        rms_error_counts: ms.sqrt(),
        peak_to_peak_counts: if batches > 0 {
            pp_sum / batches as f64
        } else {
            0.0
        },
        peak_to_peak_min_counts: if batches > 0 { pp_min } else { 0.0 },
        peak_to_peak_max_counts: pp_max,
        batch_size: batch,
        excess_kurtosis,
        levels_spanned: if n > 0 {
            ((hi.round() - lo.round()) as usize) + 1
        } else {
            0
        },
    }
}

fn min_max(x: &[f64]) -> (f64, f64) {
    x.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        })
}

/// Histogram of readings given as `offsets` from `exact_counts`, one bin per reading value
/// (readings rounded to whole counts when unquantised), every level between the extremes
/// present (empty bins included), centres in counts and in arcsec (`lsb_arcsec` per count).
pub fn histogram(
    offsets: &[f64],
    exact_counts: f64,
    counts_per_rev: f64,
    lsb_arcsec: f64,
) -> Vec<HistogramBin> {
    if offsets.is_empty() {
        return Vec::new();
    }
    let keys: Vec<i64> = offsets
        .iter()
        .map(|o| (exact_counts + o).round() as i64)
        .collect();
    let lo = keys.iter().copied().min().unwrap_or(0);
    let hi = keys.iter().copied().max().unwrap_or(0);
    let mut n = vec![0usize; (hi - lo + 1) as usize];
    for k in &keys {
        n[(k - lo) as usize] += 1;
    }
    let total = offsets.len() as f64;
    let rev = counts_per_rev.round() as i64;
    n.iter()
        .enumerate()
        .map(|(i, &c)| {
            let key = lo + i as i64;
            let off = key as f64 - exact_counts;
            HistogramBin {
                reading_counts: if rev > 0 { key.rem_euclid(rev) } else { key },
                offset_counts: off,
                offset_arcsec: off * lsb_arcsec,
                readings: c,
                fraction: c as f64 / total,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_of_known_values() {
        // Offsets 0,1,2,3 repeated: mean 1.5, sample variance 5/4·(4n)/(4n−1).
        let x: Vec<f64> = (0..400).map(|i| (i % 4) as f64).collect();
        let s = summarize(&x, 100);
        assert!((s.mean_offset_counts - 1.5).abs() < 1e-12);
        let var: f64 = 1.25 * 400.0 / 399.0;
        assert!((s.std_counts - var.sqrt()).abs() < 1e-12);
        assert_eq!(s.peak_to_peak_counts, 3.0);
        assert_eq!(s.levels_spanned, 4);
    }

    #[test]
    fn offsets_wrap_around_the_revolution() {
        let o = offsets(&[16383.0, 0.0, 1.0], 0.2, 16384.0);
        assert!((o[0] + 1.2).abs() < 1e-9);
        assert!((o[1] + 0.2).abs() < 1e-9);
        assert!((o[2] - 0.8).abs() < 1e-9);
        let h = histogram(&o, 0.2, 16384.0, 0.309);
        assert_eq!(h.len(), 3);
        assert_eq!(h[0].reading_counts, 16383);
        assert_eq!(h.iter().map(|b| b.readings).sum::<usize>(), 3);
    }
}
