//! Star-tracker measurement models: which linear combinations of the attitude error a sighting
//! measures, and with what noise (spec §5).
//!
//! A star with unit line of sight `a` in frame r appears displaced by a small attitude error
//! δθ by δa = a × δθ; an angle measured along a unit direction e ⊥ a is z = e·(a × δθ) =
//! (e × a)·δθ. A model names the measured directions of each sighting; the attitude row of
//! each scalar measurement is h = e × a (bias columns zero). The noises of the measured angles
//! are independent, so R is diagonal and the measurements are processed one scalar at a time.
//!
//! - **Gimballed trackers** ([`GimbalLos`]): the outer gimbal turns about x_r (angle γ), an
//!   inner gimbal (two-axis tracker), or the star's offset in a finite cross-scan field (a
//!   tracking pass), tilts the LOS out of the scan plane by ε: a = (sin ε, cos ε sin γ,
//!   −cos ε cos γ). The cross-scan angle is measured along e_ε = ∂a/∂ε, the along-scan angle
//!   along e_γ = ∂a/∂γ / cos ε (both on the sky, noise in arcsec). At ε = 0 (the report's
//!   single gimbal, §3.3.1, inner gimbal locked): h₁ = (0, −a₃, a₂) (the report's z₁ = a₃δθ₂ −
//!   a₂δθ₃ up to sign) and h₂ = (−1, 0, 0), the normalised gimbal-angle row (the report's a₃δθ₁
//!   with noise a₃σ_n is singular at a₃ = 0, a star on the orbit normal).
//! - **Fixed heads** ([`HeadFrame`]): a body-fixed head gives a full attitude with noise-
//!   equivalent angles NEA⊥ about two axes across its boresight and NEA_roll about it; its
//!   three rows are the unit axes of the head frame (the head's attitude error is the body's,
//!   resolved in the head frame), with variances NEA².
//!
//! [`TrackerModel`] picks per sighting: a sighting with a head index uses that head's frame,
//! any other the gimbal LOS.

use super::schedule::ScheduledSighting;
use nalgebra::Vector3;

/// One scalar measurement: its attitude row (coefficients of δθ₁, δθ₂, δθ₃) and noise variance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScalarRow {
    /// Coefficients of (δθ₁, δθ₂, δθ₃); the bias columns are zero.
    pub h_theta: [f64; 3],
    /// Noise variance, arcsec².
    pub variance_arcsec2: f64,
}

impl ScalarRow {
    const ZERO: Self = Self {
        h_theta: [0.0; 3],
        variance_arcsec2: 0.0,
    };

    /// The row along `h` with 1σ noise `sigma_arcsec`.
    pub fn new(h: &Vector3<f64>, sigma_arcsec: f64) -> Self {
        Self {
            h_theta: [h.x, h.y, h.z],
            variance_arcsec2: sigma_arcsec * sigma_arcsec,
        }
    }
}

/// Largest number of scalar measurements of one sighting (a fixed head's full attitude).
pub const MAX_ROWS_PER_SIGHTING: usize = 3;

/// The independent scalar measurements of one sighting: two angles of a gimballed tracker, or
/// three of a fixed head's attitude. Iterate with `for row in &rows` or index `rows[i]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SightingRows {
    rows: [ScalarRow; MAX_ROWS_PER_SIGHTING],
    len: usize,
}

impl SightingRows {
    /// The rows in `rows` (at most [`MAX_ROWS_PER_SIGHTING`]; extra rows are a programming
    /// error and panic).
    pub fn from_slice(rows: &[ScalarRow]) -> Self {
        assert!(rows.len() <= MAX_ROWS_PER_SIGHTING, "too many rows");
        let mut r = [ScalarRow::ZERO; MAX_ROWS_PER_SIGHTING];
        r[..rows.len()].copy_from_slice(rows);
        Self {
            rows: r,
            len: rows.len(),
        }
    }

    /// The rows as a slice.
    pub fn as_slice(&self) -> &[ScalarRow] {
        &self.rows[..self.len]
    }

    /// Mutable access to the rows.
    pub fn as_mut_slice(&mut self) -> &mut [ScalarRow] {
        &mut self.rows[..self.len]
    }

    /// The rows in order.
    pub fn iter(&self) -> std::slice::Iter<'_, ScalarRow> {
        self.as_slice().iter()
    }

    /// Number of scalar measurements.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

impl std::ops::Index<usize> for SightingRows {
    type Output = ScalarRow;
    fn index(&self, i: usize) -> &ScalarRow {
        &self.as_slice()[i]
    }
}

impl<'a> IntoIterator for &'a SightingRows {
    type Item = &'a ScalarRow;
    type IntoIter = std::slice::Iter<'a, ScalarRow>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// A star-tracker measurement model.
pub trait MeasurementModel {
    /// The scalar measurements of `sighting`.
    fn rows(&self, sighting: &ScheduledSighting) -> SightingRows;
}

/// The rows measured along directions `e1`, `e2` (unit, ⊥ `los_r`) with 1σ noises in arcsec.
pub fn rows_for_directions(
    los_r: &Vector3<f64>,
    e1: &Vector3<f64>,
    e2: &Vector3<f64>,
    sigma1_arcsec: f64,
    sigma2_arcsec: f64,
) -> SightingRows {
    SightingRows::from_slice(&[
        ScalarRow::new(&e1.cross(los_r), sigma1_arcsec),
        ScalarRow::new(&e2.cross(los_r), sigma2_arcsec),
    ])
}

/// The LOS a(γ, ε) of a gimballed tracker in frame r and its cross-scan (∂a/∂ε) and along-scan
/// (∂a/∂γ / cos ε) unit directions.
pub fn gimbal_los(gimbal_deg: f64, inner_deg: f64) -> [Vector3<f64>; 3] {
    let (sg, cg) = gimbal_deg.to_radians().sin_cos();
    let (se, ce) = inner_deg.to_radians().sin_cos();
    let a = Vector3::new(se, ce * sg, -ce * cg);
    let cross = Vector3::new(ce, -se * sg, se * cg);
    let along = Vector3::new(0.0, cg, sg);
    [a, cross, along]
}

/// A gimballed tracker — single gimbal (ε = 0, the report's instrument), two-axis gimbal, or a
/// single gimbal measuring a star off the scan plane within its cross-scan field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GimbalLos {
    /// 1σ cross-scan noise, arcsec.
    pub noise_cross_scan_arcsec: f64,
    /// 1σ along-scan (gimbal angle) noise, arcsec.
    pub noise_along_scan_arcsec: f64,
    /// Variance added to every angle by the gyro's angle noise and quantisation, arcsec².
    pub extra_variance_arcsec2: f64,
}

/// The report's single-gimbal model is the gimbal model with the inner angle locked at 0.
pub type SingleGimbal = GimbalLos;

impl MeasurementModel for GimbalLos {
    fn rows(&self, s: &ScheduledSighting) -> SightingRows {
        let [a, cross, along] = gimbal_los(s.gimbal_deg, s.inner_deg.unwrap_or(0.0));
        let mut rows = rows_for_directions(
            &a,
            &cross,
            &along,
            self.noise_cross_scan_arcsec,
            self.noise_along_scan_arcsec,
        );
        for r in rows.as_mut_slice() {
            r.variance_arcsec2 += self.extra_variance_arcsec2;
        }
        rows
    }
}

/// A fixed head's measurement frame: unit boresight b and two unit axes across it, with the
/// noise-equivalent angles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadFrame {
    /// Unit axes (u₁, u₂ across the boresight, b) in the body frame (= r nominally).
    pub axes: [Vector3<f64>; 3],
    /// 1σ NEA about u₁ and u₂, arcsec.
    pub nea_cross_arcsec: f64,
    /// 1σ NEA about the boresight, arcsec.
    pub nea_roll_arcsec: f64,
}

impl HeadFrame {
    /// The frame of a head with boresight `b` (any length > 0): u₁ = the unit vector ⊥ b in the
    /// plane of b and the body axis least aligned with it, u₂ = b × u₁.
    pub fn new(boresight: &Vector3<f64>, nea_cross_arcsec: f64, nea_roll_arcsec: f64) -> Self {
        let b = boresight.normalize();
        let i = (0..3)
            .min_by(|&i, &j| b[i].abs().total_cmp(&b[j].abs()))
            .unwrap_or(0);
        let mut e = Vector3::zeros();
        e[i] = 1.0;
        let u1 = (e - b * b.dot(&e)).normalize();
        let u2 = b.cross(&u1);
        Self {
            axes: [u1, u2, b],
            nea_cross_arcsec,
            nea_roll_arcsec,
        }
    }

    /// The three scalar rows of one attitude output, with `extra_variance_arcsec2` added.
    pub fn rows(&self, extra_variance_arcsec2: f64) -> SightingRows {
        let sig = [
            self.nea_cross_arcsec,
            self.nea_cross_arcsec,
            self.nea_roll_arcsec,
        ];
        let mut rows = [ScalarRow::ZERO; 3];
        for i in 0..3 {
            rows[i] = ScalarRow::new(&self.axes[i], sig[i]);
            rows[i].variance_arcsec2 += extra_variance_arcsec2;
        }
        SightingRows::from_slice(&rows)
    }
}

/// The measurement model of a scenario's tracker: the gimbal LOS model, and the frames of its
/// fixed heads (a sighting with `head: Some(i)` is head i's attitude output).
#[derive(Debug, Clone, PartialEq)]
pub struct TrackerModel {
    /// The gimballed tracker's angles.
    pub gimbal: GimbalLos,
    /// The fixed heads.
    pub heads: Vec<HeadFrame>,
}

impl MeasurementModel for TrackerModel {
    fn rows(&self, s: &ScheduledSighting) -> SightingRows {
        match s.head.and_then(|i| self.heads.get(i as usize)) {
            Some(h) => h.rows(self.gimbal.extra_variance_arcsec2),
            None => self.gimbal.rows(s),
        }
    }
}

#[cfg(test)]
mod tests {
    //! The general LOS construction against the report's single-gimbal rows (spec §5).
    use super::*;

    #[test]
    fn single_gimbal_rows_are_the_spec_rows() {
        let m = SingleGimbal {
            noise_cross_scan_arcsec: 3.0,
            noise_along_scan_arcsec: 2.0,
            extra_variance_arcsec2: 0.0,
        };
        for g in [-129.47, -90.0, -45.0, 0.0, 90.0, 180.0] {
            let s = ScheduledSighting::at(0.0, g);
            let rows = m.rows(&s);
            let (a2, a3) = (f64::to_radians(g).sin(), -f64::to_radians(g).cos());
            // Cross-scan: −(a₃δθ₂ − a₂δθ₃).
            let h = rows[0].h_theta;
            assert!(h[0].abs() < 1e-15);
            assert!(
                (h[1] + a3).abs() < 1e-15 && (h[2] - a2).abs() < 1e-15,
                "{g}: {h:?}"
            );
            assert_eq!(rows[0].variance_arcsec2, 9.0);
            // Along-scan: the normalised row −δθ₁, finite at a₃ = 0.
            let h = rows[1].h_theta;
            assert!((h[0] + 1.0).abs() < 1e-15 && h[1].abs() < 1e-15 && h[2].abs() < 1e-15);
            assert_eq!(rows[1].variance_arcsec2, 4.0);
        }
    }
}
