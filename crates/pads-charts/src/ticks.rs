//! Axis ticks and their labels, shared by every chart.
//!
//! Tick values are exact decimals m·10^e: they are parsed from their decimal text (correctly
//! rounded, the same on every platform) and labelled from the integers m and e, never through
//! float formatting, so labels carry only the decimals they need ("50", "0.5", "0.01") and are
//! byte-identical natively and in WebAssembly.
//!
//! - Linear axes: steps of 1, 2 or 5 × 10^e, every label of an axis with the decimals of the
//!   step ("0, 5, 10"; "0.0, 0.5, 1.0"); unlabelled minor ticks between them.
//! - Logarithmic axes: a labelled tick at every decade ("0.01, 0.1, 1, 10"), unlabelled minor
//!   ticks at 2…9 × 10^e; when the axis spans fewer than two decades the 2 and 5 multiples (and if
//!   needed every multiple) are labelled too; when it spans more decades than labels fit, every
//!   s-th decade (multiples of s in the exponent, so labels stay put under zoom) is labelled and
//!   the others stay major ticks.

use serde::Serialize;

/// One tick of an axis.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Tick {
    /// Position, data units.
    pub value: f64,
    /// Label, if the tick is labelled.
    pub label: Option<String>,
    /// A major tick (drawn with a darker grid line); minor ticks are never labelled.
    pub major: bool,
}

/// The decimal m·10^e as the nearest f64 (parsed from its text: exact and platform-independent).
pub fn decimal_value(m: i64, e: i32) -> f64 {
    format!("{m}e{e}").parse().unwrap_or(f64::NAN)
}

/// 10^e as the nearest f64.
fn pow10(e: i32) -> f64 {
    decimal_value(1, e)
}

/// The text of m·10^e with `decimals` decimals (at least those m·10^e needs is up to the
/// caller): "-0.25" for (−25, −2, 2), "500" for (5, 2, 0), "1.50" for (15, −1, 2). Values of
/// magnitude ≥ 10⁹ or needing more than 9 decimals are written m·10^e in scientific form
/// ("1.5e9", "2e-12").
pub fn decimal_label(m: i64, e: i32, decimals: u32) -> String {
    if m == 0 {
        return if decimals == 0 {
            "0".into()
        } else {
            format!("0.{}", "0".repeat(decimals as usize))
        };
    }
    let digits = m.unsigned_abs().to_string();
    let sign = if m < 0 { "-" } else { "" };
    let int_digits = digits.len() as i32 + e;
    if int_digits > 9 || decimals > 9 {
        return scientific_label(m, e);
    }
    let (int_part, frac_part) = if e >= 0 {
        (format!("{digits}{}", "0".repeat(e as usize)), String::new())
    } else {
        let shift = (-e) as usize;
        let padded = format!(
            "{}{digits}",
            "0".repeat((shift + 1).saturating_sub(digits.len()))
        );
        let split = padded.len() - shift;
        (padded[..split].to_string(), padded[split..].to_string())
    };
    let mut frac = frac_part;
    while frac.len() < decimals as usize {
        frac.push('0');
    }
    // Never drop significant digits: `decimals` below what m·10^e needs keeps them.
    while frac.len() > decimals as usize && frac.ends_with('0') {
        frac.pop();
    }
    if frac.is_empty() {
        format!("{sign}{int_part}")
    } else {
        format!("{sign}{int_part}.{frac}")
    }
}

/// m·10^e in scientific form with a normalised mantissa: "1.5e9", "-2e-12".
fn scientific_label(m: i64, e: i32) -> String {
    let digits = m.unsigned_abs().to_string();
    let trimmed = digits.trim_end_matches('0');
    let exp = e + digits.len() as i32 - 1;
    let sign = if m < 0 { "-" } else { "" };
    let mantissa = if trimmed.len() <= 1 {
        trimmed.to_string()
    } else {
        format!("{}.{}", &trimmed[..1], &trimmed[1..])
    };
    format!("{sign}{mantissa}e{exp}")
}

/// The largest e with 10^e ≤ v (v > 0 finite), robust to a last-bit error of `log10`.
fn floor_decade(v: f64) -> i32 {
    let mut e = v.log10().floor() as i32;
    while pow10(e) > v {
        e -= 1;
    }
    while pow10(e + 1) <= v {
        e += 1;
    }
    e
}

/// A step m·10^e with m ∈ {1, 2, 5}: the smallest not below `raw` (> 0).
fn nice_step(raw: f64) -> (i64, i32) {
    let e = floor_decade(raw);
    for m in [1, 2, 5] {
        if decimal_value(m, e) >= raw * (1.0 - 1e-9) {
            return (m, e);
        }
    }
    (1, e + 1)
}

/// Ticks of a linear axis over [lo, hi] with at most `max_labels` labels (at least 2 are
/// asked for): labelled major ticks at multiples of a 1/2/5 step, unlabelled minor ticks at a
/// fifth (a quarter for a step of 2) of it. Empty when the range is not finite and increasing.
pub fn linear_ticks(lo: f64, hi: f64, max_labels: usize) -> Vec<Tick> {
    if !(lo.is_finite() && hi.is_finite() && hi > lo) {
        return vec![];
    }
    let n = max_labels.clamp(2, 50) as i64;
    let (mut m, mut e) = nice_step((hi - lo) / n as f64);
    let count = |m: i64, e: i32| {
        let step = decimal_value(m, e);
        (hi / step + 1e-9).floor() as i64 - (lo / step - 1e-9).ceil() as i64 + 1
    };
    // The next 1/2/5 step until at most `n` labels are left (bounded: each step ×2–2.5).
    while count(m, e) > n {
        (m, e) = match m {
            1 => (2, e),
            2 => (5, e),
            _ => (1, e + 1),
        };
    }
    let decimals = (-e).max(0) as u32;
    let (sub_m, sub_e, per) = match m {
        2 => (5, e - 1, 4),
        1 => (2, e - 1, 5),
        _ => (1, e, 5),
    };
    let sub = decimal_value(sub_m, sub_e);
    let first = (lo / sub - 1e-9).ceil() as i64;
    let last = (hi / sub + 1e-9).floor() as i64;
    (first..=last)
        .map(|k| {
            let major = k.rem_euclid(per) == 0;
            Tick {
                value: decimal_value(k * sub_m, sub_e),
                label: major.then(|| decimal_label(k.div_euclid(per) * m, e, decimals)),
                major,
            }
        })
        .collect()
}

/// Ticks of an axis in degrees over [lo, hi]: steps of 10°, 15°, 30°, 45°, 60°, 90° or 180°
/// (the divisions of a circle an engineer reads angles in) with minor ticks between; below a
/// 10° step, as [`linear_ticks`].
pub fn degree_ticks(lo: f64, hi: f64, max_labels: usize) -> Vec<Tick> {
    if !(lo.is_finite() && hi.is_finite() && hi > lo) {
        return vec![];
    }
    let n = max_labels.clamp(2, 50) as f64;
    const STEPS: [(i64, i64); 7] = [
        (10, 5),
        (15, 5),
        (30, 10),
        (45, 15),
        (60, 20),
        (90, 30),
        (180, 60),
    ];
    let count = |step: i64| {
        let s = step as f64;
        (hi / s + 1e-9).floor() - (lo / s - 1e-9).ceil() + 1.0
    };
    if (hi - lo) / n <= 10.0 {
        return linear_ticks(lo, hi, max_labels);
    }
    let Some(&(step, minor)) = STEPS.iter().find(|&&(s, _)| count(s) <= n) else {
        return linear_ticks(lo, hi, max_labels);
    };
    let first = (lo / minor as f64 - 1e-9).ceil() as i64;
    let last = (hi / minor as f64 + 1e-9).floor() as i64;
    (first..=last)
        .map(|k| {
            let v = k * minor;
            let major = v.rem_euclid(step) == 0;
            Tick {
                value: v as f64,
                label: major.then(|| v.to_string()),
                major,
            }
        })
        .collect()
}

/// Label of the log tick m·10^e: decimals between 10⁻³ and 10⁴ ("0.002", "5000"), else "me±e"
/// ("2e-4", "1e5").
fn log_label(m: i64, e: i32) -> String {
    if (-3..=4).contains(&e) {
        decimal_label(m, e, (-e).max(0) as u32)
    } else {
        format!("{m}e{e}")
    }
}

/// Ticks of a logarithmic axis over [lo, hi] (0 < lo < hi) with at most `max_labels` labels
/// (see the module documentation). Empty when the range is not positive, finite and increasing.
pub fn log_ticks(lo: f64, hi: f64, max_labels: usize) -> Vec<Tick> {
    if !(lo.is_finite() && hi.is_finite() && lo > 0.0 && hi > lo) {
        return vec![];
    }
    let max_labels = max_labels.max(2);
    let inside = |v: f64| v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9);
    let e_lo = floor_decade(lo);
    let e_hi = floor_decade(hi);
    // Bounded: f64 spans about 630 decades.
    let decades: Vec<i32> = (e_lo..=e_hi).filter(|&e| inside(pow10(e))).collect();
    let nd = decades.len();
    if nd >= 2 {
        let s = nd.div_ceil(max_labels) as i32;
        let mut out = Vec::new();
        for e in e_lo..=e_hi {
            for m in 1..=9i64 {
                let v = decimal_value(m, e);
                if !inside(v) || (m > 1 && s > 1) {
                    continue;
                }
                let labelled = m == 1 && e.rem_euclid(s) == 0;
                out.push(Tick {
                    value: v,
                    label: labelled.then(|| log_label(m, e)),
                    major: m == 1,
                });
            }
        }
        return out;
    }
    // Less than two decades: label the 1, 2, 5 multiples; if they are too many for the room,
    // the 1, 3 multiples; if they are fewer than two, every multiple.
    let multiples: Vec<(i64, i32)> = (e_lo..=e_hi)
        .flat_map(|e| (1..=9i64).map(move |m| (m, e)))
        .filter(|&(m, e)| inside(decimal_value(m, e)))
        .collect();
    let count = |set: &[i64]| multiples.iter().filter(|(m, _)| set.contains(m)).count();
    let sets: [&[i64]; 3] = [&[1, 2, 5], &[1, 3], &[1, 2, 3, 4, 5, 6, 7, 8, 9]];
    let chosen = if count(sets[0]) > max_labels {
        Some(sets[1]).filter(|s| (2..=max_labels).contains(&count(s)))
    } else {
        sets.into_iter()
            .find(|s| (2..=max_labels).contains(&count(s)))
    };
    if let Some(set) = chosen {
        return multiples
            .iter()
            .map(|&(m, e)| Tick {
                value: decimal_value(m, e),
                label: set.contains(&m).then(|| log_label(m, e)),
                major: m == 1 || set.contains(&m),
            })
            .collect();
    }
    // Too narrow for multiples of a decade: linear ticks inside the range.
    linear_ticks(lo, hi, max_labels)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(t: &[Tick]) -> Vec<&str> {
        t.iter().filter_map(|t| t.label.as_deref()).collect()
    }

    /// Decimal labels are written from the integers, with exactly the decimals asked for.
    #[test]
    fn decimal_labels() {
        assert_eq!(decimal_label(50, 0, 0), "50");
        assert_eq!(decimal_label(5, 1, 0), "50");
        assert_eq!(decimal_label(-25, -2, 2), "-0.25");
        assert_eq!(decimal_label(5, -1, 1), "0.5");
        assert_eq!(decimal_label(10, -1, 1), "1.0");
        assert_eq!(decimal_label(0, 0, 2), "0.00");
        assert_eq!(decimal_label(3, -3, 3), "0.003");
        assert_eq!(decimal_label(15, 8, 0), "1.5e9");
        assert_eq!(decimal_label(2, -12, 12), "2e-12");
        assert_eq!(decimal_value(3, -1), 0.3);
    }

    /// The examples: a 0–10 axis is labelled "0, 2, 4, …" (no "0.00, 5.0, 10.0"); a
    /// 0–360° axis "0, 50, …" or "0, 100, …"; a 0–1 axis with one decimal each.
    #[test]
    fn linear_labels_carry_only_the_decimals_of_the_step() {
        assert_eq!(
            labels(&linear_ticks(0.0, 10.0, 6)),
            ["0", "2", "4", "6", "8", "10"]
        );
        assert_eq!(labels(&linear_ticks(0.0, 10.0, 3)), ["0", "5", "10"]);
        assert_eq!(
            labels(&linear_ticks(0.0, 360.0, 8)),
            ["0", "50", "100", "150", "200", "250", "300", "350"]
        );
        assert_eq!(labels(&linear_ticks(0.0, 1.0, 3)), ["0.0", "0.5", "1.0"]);
        assert_eq!(
            labels(&linear_ticks(-47.25, 47.25, 5)),
            ["-40", "-20", "0", "20", "40"]
        );
        // Minor ticks: a fifth of a step of 5 (every 1).
        let t = linear_ticks(0.0, 10.0, 3);
        assert_eq!(t.len(), 11);
        assert_eq!(t.iter().filter(|t| t.major).count(), 3);
        assert!(linear_ticks(1.0, 1.0, 5).is_empty());
        assert!(linear_ticks(f64::NAN, 1.0, 5).is_empty());
    }

    /// Angles: 0–360° in steps of 30° or 45° or 90° by the room; −90…90° in 30°; a small
    /// range falls back to the 1/2/5 steps.
    #[test]
    fn degree_labels_divide_the_circle() {
        assert_eq!(
            labels(&degree_ticks(0.0, 360.0, 13)),
            [
                "0", "30", "60", "90", "120", "150", "180", "210", "240", "270", "300", "330",
                "360"
            ]
        );
        assert_eq!(
            labels(&degree_ticks(0.0, 360.0, 9)),
            ["0", "45", "90", "135", "180", "225", "270", "315", "360"]
        );
        assert_eq!(
            labels(&degree_ticks(0.0, 360.0, 5)),
            ["0", "90", "180", "270", "360"]
        );
        assert_eq!(
            labels(&degree_ticks(-90.0, 90.0, 7)),
            ["-90", "-60", "-30", "0", "30", "60", "90"]
        );
        assert_eq!(
            labels(&degree_ticks(90.0, 100.0, 6)),
            ["90", "92", "94", "96", "98", "100"]
        );
    }

    /// The attitude axis of the issue (about 2–40″) was labelled "10.0" alone: it gets the
    /// decade and the 2 and 5 multiples; a bias axis of 1e-3–5e-2 °/h both decades; a 1–1e5 s
    /// axis every decade, with minor ticks 2…9 between.
    #[test]
    fn log_axes_are_labelled_at_every_decade() {
        assert_eq!(labels(&log_ticks(1.8, 40.0, 6)), ["2", "5", "10", "20"]);
        assert_eq!(labels(&log_ticks(1e-3, 5e-2, 6)), ["0.001", "0.01"]);
        let t = log_ticks(1.0, 1e5, 8);
        assert_eq!(labels(&t), ["1", "10", "100", "1000", "10000", "1e5"]);
        assert_eq!(t.len(), 6 + 5 * 8);
        assert!(t.iter().filter(|t| !t.major).all(|t| t.label.is_none()));
        // Too many decades for the labels: every 2nd (even exponents), all decades major.
        let t = log_ticks(1e-6, 1e6, 7);
        assert_eq!(
            labels(&t),
            ["1e-6", "1e-4", "0.01", "1", "100", "10000", "1e6"]
        );
        assert_eq!(t.len(), 13);
        // Inside a single decade: every multiple; inside less than one multiple: linear.
        assert_eq!(labels(&log_ticks(2.5, 4.5, 6)), ["3", "4"]);
        assert_eq!(
            labels(&log_ticks(3.1, 3.4, 6)),
            ["3.1", "3.2", "3.3", "3.4"]
        );
        // The bias axis of a phone (room for 3 labels over 0.0018–0.058): 1, 3 multiples.
        assert_eq!(
            labels(&log_ticks(0.0018, 0.058, 3)),
            ["0.003", "0.01", "0.03"]
        );
        assert!(log_ticks(0.0, 1.0, 5).is_empty());
    }
}
