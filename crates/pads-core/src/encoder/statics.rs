//! Static (angle-dependent, noise-free) errors of the two-speed Inductosyn readout and the
//! combined coarse/fine angle (report §2.2, Figs. 2-2 and 2-3; spec §8).
//!
//! Angles: gimbal angle `θ` in degrees, mechanical; the single-speed (coarse) channel's
//! electrical angle is `θ − θ₀` (`θ₀` = `electrical_zero_deg`), the `S`-speed (fine) channel's is
//! `S·(θ − θ₀)`. Errors are *measured minus true*, in single-speed electrical degrees for the
//! coarse channel and in mechanical arcsec for the fine channel and the combined reading.
//!
//! Terms (each exact, no small-angle expansion):
//! - **Amplitude-to-phase converter**: the sin θ and cos θ amplitudes are combined as
//!   `sin θ·sin ωt + g·cos θ·sin(ωt + 90° − δ)`, whose phase is
//!   `atan2(sin θ + g·sin δ·cos θ, g·cos δ·cos θ)`: a gain unbalance `g − 1` gives
//!   `≈ −(g−1)/2·sin 2θ`, a quadrature error `δ` gives `≈ δ/2·(1 + cos 2θ)`. The miswired
//!   capacitor the report found (the "wide-range cyclic error", > 2° p-p over 90° of travel) is
//!   modelled as an extra quadrature error in the coarse converter.
//! - **Stray coupling** of the fine channel's signal into the coarse one (the "fine-scale
//!   ripple", 0.1° p-p, period ≈ 1.4°): the coarse phasor plus `k` times the fine phasor;
//!   the phase error is `atan2(k·sin Δ, 1 + k·cos Δ)` with `Δ` the phase difference, p-p
//!   `2·asin k`, period `360°/(S − 1)` in gimbal angle (1.412° for S = 256: the two phasors
//!   beat at S − 1 cycles per revolution).
//! - **Inductosyn's own error**: a once-per-revolution term `a·sin(θ − θ₀ + ψ)` on the coarse
//!   scale (an assumed shape: the report could not obtain Farrand's definitions) and a
//!   once-per-electrical-cycle term on the fine scale.
//!
//! Combined reading: the coarse channel, aligned so that its error is centred over the travel
//! (the installation null), picks the fine cycle `n = round((S·φ_c − φ_f)/2π)`, and the angle
//! is `(2πn + φ_f)/S`. It is right as long as the coarse error stays within ±180°/S of the
//! fine reading (±0.703° for S = 256); beyond that the reading slips by a whole fine cycle
//! (360°/S).

use crate::units::ARCSEC_PER_DEG;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// The static-error parameters (resolved).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct StaticErrorModel {
    /// Speed `S` of the fine channel (electrical cycles per revolution).
    pub multi_speed: u32,
    /// Quadrature error of the coarse converter as found (miswired capacitor), deg.
    pub as_found_quadrature_error_deg: f64,
    /// Residual quadrature error of both converters after the fix, deg.
    pub quadrature_error_deg: f64,
    /// Residual gain unbalance `g − 1` of both converters, percent.
    pub gain_unbalance_percent: f64,
    /// Peak-to-peak of the coupling ripple in the coarse channel, deg (sets `k = sin(p-p/2)`).
    pub coupling_ripple_p_p_deg: f64,
    /// Phase of the coupled fine signal, deg.
    pub coupling_phase_deg: f64,
    /// Amplitude of the coarse Inductosyn's once-per-revolution error, deg.
    pub inductosyn_coarse_error_deg: f64,
    /// Phase `ψ` of the coarse Inductosyn's error, deg.
    pub inductosyn_coarse_error_phase_deg: f64,
    /// Amplitude of the fine Inductosyn's once-per-electrical-cycle error, mechanical arcsec.
    pub inductosyn_fine_error_arcsec: f64,
    /// Gimbal angle of the coarse electrical zero `θ₀`, deg.
    pub electrical_zero_deg: f64,
    /// Lower end of the gimbal travel, deg.
    pub travel_min_deg: f64,
    /// Upper end of the gimbal travel, deg.
    pub travel_max_deg: f64,
    /// Samples of the error-vs-angle curves over the travel.
    pub curve_points: u32,
}

/// The three states of the hardware the report went through.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum StaticState {
    /// As tested: miswired capacitor and stray coupling (report Fig. 2-2).
    AsFound,
    /// Capacitor corrected, coupling still present (report Fig. 2-3).
    CapacitorFixed,
    /// Capacitor corrected and the coupling removed (report: multi-speed ICs pulled; in a
    /// flight design, shielded compartments).
    Shielded,
}

impl StaticState {
    /// All states, in the order the report went through them.
    pub const ALL: [StaticState; 3] = [Self::AsFound, Self::CapacitorFixed, Self::Shielded];

    /// The state's name in results.
    pub fn name(self) -> &'static str {
        match self {
            Self::AsFound => "as_found",
            Self::CapacitorFixed => "capacitor_fixed",
            Self::Shielded => "shielded",
        }
    }

    /// A one-line description.
    pub fn description(self) -> &'static str {
        match self {
            Self::AsFound => "as tested: miswired converter capacitor and 256-speed coupling",
            Self::CapacitorFixed => "capacitor corrected; 256-speed coupling still present",
            Self::Shielded => "capacitor corrected and 256-speed coupling removed",
        }
    }
}

/// Phase of the amplitude-to-phase converter output for electrical angle `theta_rad`, with
/// gain ratio `1 + gain_unbalance` of the cos arm and quadrature error `quadrature_rad`.
pub fn converter_phase_rad(theta_rad: f64, gain_unbalance: f64, quadrature_rad: f64) -> f64 {
    let g = 1.0 + gain_unbalance;
    let (s, c) = theta_rad.sin_cos();
    (s + g * quadrature_rad.sin() * c).atan2(g * quadrature_rad.cos() * c)
}

/// Wraps an angle into [−π, π).
pub fn wrap_pi(a: f64) -> f64 {
    (a + PI).rem_euclid(TAU) - PI
}

/// One sample of the error-vs-angle curves.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct StaticSample {
    /// Gimbal angle, deg.
    pub gimbal_deg: f64,
    /// Coarse (single-speed) channel error, electrical = mechanical deg, before alignment.
    pub coarse_error_deg: f64,
    /// The part of `coarse_error_deg` due to the stray coupling (the ripple), deg.
    pub ripple_deg: f64,
    /// Fine channel error, mechanical arcsec.
    pub fine_error_arcsec: f64,
    /// Error of the combined coarse/fine reading, mechanical arcsec.
    pub combined_error_arcsec: f64,
    /// Whole fine cycles by which the combined reading slipped (0 when correct).
    pub cycle_slip: i32,
}

/// The error-vs-angle curve of one hardware state, and its summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "EncoderStaticCurve"))]
pub struct StaticCurve {
    /// State name (`as_found`, `capacitor_fixed`, `shielded`).
    pub name: String,
    /// What the state is.
    pub description: String,
    /// Coarse error peak-to-peak over the travel, deg (report: > 2° as found, ≈ 0.5° fixed).
    pub coarse_p_p_deg: f64,
    /// Peak-to-peak of the coupling ripple, deg (report: ≈ 0.1°).
    pub ripple_p_p_deg: f64,
    /// Period of the ripple in gimbal angle, deg (`360°/(S − 1)`).
    pub ripple_period_deg: f64,
    /// Period of the ripple measured on the samples (mean spacing of its upward zero
    /// crossings), deg; `None` without ripple.
    pub ripple_period_measured_deg: Option<f64>,
    /// Offset removed from the coarse reading by the alignment (mid-range error), deg.
    pub coarse_alignment_deg: f64,
    /// Fine-channel error peak-to-peak, arcsec.
    pub fine_p_p_arcsec: f64,
    /// Combined-reading error peak-to-peak over the samples without slips, arcsec.
    pub combined_p_p_arcsec: f64,
    /// Smallest margin of the aligned coarse reading against a cycle slip, deg (± 180°/S minus
    /// the largest coarse-vs-fine disagreement; negative: slips occur).
    pub slip_margin_deg: f64,
    /// Fraction of the travel samples whose combined reading slipped.
    pub slip_fraction: f64,
    /// The samples over the travel.
    pub samples: Vec<StaticSample>,
}

impl StaticErrorModel {
    fn fine_phase_rad(&self, theta_e_rad: f64) -> f64 {
        let s = f64::from(self.multi_speed);
        let ind = (self.inductosyn_fine_error_arcsec / ARCSEC_PER_DEG).to_radians() * s;
        let fine_true = s * theta_e_rad;
        let q = self.quadrature_error_deg.to_radians();
        converter_phase_rad(
            fine_true + ind * fine_true.sin(),
            self.gain_unbalance_percent / 100.0,
            q,
        )
    }

    /// Coarse measured electrical phase (rad) for coarse electrical angle `theta_e_rad`, and
    /// the part due to coupling.
    fn coarse_phase_rad(&self, theta_e_rad: f64, state: StaticState) -> (f64, f64) {
        let quad = match state {
            StaticState::AsFound => self.as_found_quadrature_error_deg,
            _ => self.quadrature_error_deg,
        }
        .to_radians();
        let a = self.inductosyn_coarse_error_deg.to_radians();
        let psi = self.inductosyn_coarse_error_phase_deg.to_radians();
        let t = theta_e_rad + a * (theta_e_rad + psi).sin();
        let p1 = converter_phase_rad(t, self.gain_unbalance_percent / 100.0, quad);
        let k = match state {
            StaticState::Shielded => 0.0,
            _ => (self.coupling_ripple_p_p_deg.to_radians() / 2.0).sin(),
        };
        let delta = self.fine_phase_rad(theta_e_rad) + self.coupling_phase_deg.to_radians() - p1;
        let ripple = (k * delta.sin()).atan2(1.0 + k * delta.cos());
        (p1 + ripple, ripple)
    }

    /// The error-vs-angle curve of `state` over the travel.
    pub fn curve(&self, state: StaticState) -> StaticCurve {
        let s = f64::from(self.multi_speed);
        let n = self.curve_points.max(2) as usize;
        let step = (self.travel_max_deg - self.travel_min_deg) / (n - 1) as f64;
        let raw: Vec<(f64, f64, f64, f64)> = (0..n)
            .map(|i| {
                let g = self.travel_min_deg + step * i as f64;
                let te = (g - self.electrical_zero_deg).to_radians();
                let (pc, ripple) = self.coarse_phase_rad(te, state);
                let pf = self.fine_phase_rad(te);
                (g, wrap_pi(pc - te), ripple, pf)
            })
            .collect();
        let (cmin, cmax) = min_max(raw.iter().map(|r| r.1));
        let align = 0.5 * (cmin + cmax);
        let (rmin, rmax) = min_max(raw.iter().map(|r| r.2));
        let cycle_rad = TAU / s;
        let mut samples = Vec::with_capacity(n);
        let mut worst_disagreement: f64 = 0.0;
        for &(g, coarse_err, ripple, pf) in &raw {
            let te = (g - self.electrical_zero_deg).to_radians();
            let coarse_aligned = te + coarse_err - align;
            let fine_err_rad = wrap_pi(pf - s * te) / s;
            // Disagreement of the coarse and fine readings, mechanical rad.
            let disagreement = wrap_pi(coarse_aligned - te - fine_err_rad);
            worst_disagreement = worst_disagreement.max(disagreement.abs());
            let n_cycle = ((s * coarse_aligned - pf) / TAU).round();
            let combined = (TAU * n_cycle + pf) / s;
            let err = wrap_pi(combined - te);
            let slip = (err / cycle_rad).round() as i32;
            samples.push(StaticSample {
                gimbal_deg: g,
                coarse_error_deg: coarse_err.to_degrees(),
                ripple_deg: ripple.to_degrees(),
                fine_error_arcsec: fine_err_rad.to_degrees() * ARCSEC_PER_DEG,
                combined_error_arcsec: err.to_degrees() * ARCSEC_PER_DEG,
                cycle_slip: slip,
            });
        }
        let (fmin, fmax) = min_max(samples.iter().map(|x| x.fine_error_arcsec));
        let (kmin, kmax) = min_max(
            samples
                .iter()
                .filter(|x| x.cycle_slip == 0)
                .map(|x| x.combined_error_arcsec),
        );
        let slips = samples.iter().filter(|x| x.cycle_slip != 0).count();
        let ups: Vec<f64> = samples
            .windows(2)
            .filter(|w| w[0].ripple_deg < 0.0 && w[1].ripple_deg >= 0.0)
            .map(|w| {
                let t = w[0].ripple_deg / (w[0].ripple_deg - w[1].ripple_deg);
                w[0].gimbal_deg + t * (w[1].gimbal_deg - w[0].gimbal_deg)
            })
            .collect();
        let ripple_period_measured_deg =
            (ups.len() >= 2).then(|| (ups[ups.len() - 1] - ups[0]) / (ups.len() - 1) as f64);
        StaticCurve {
            name: state.name().into(),
            description: state.description().into(),
            coarse_p_p_deg: (cmax - cmin).to_degrees(),
            ripple_p_p_deg: (rmax - rmin).to_degrees(),
            ripple_period_deg: 360.0 / (s - 1.0),
            ripple_period_measured_deg,
            coarse_alignment_deg: align.to_degrees(),
            fine_p_p_arcsec: fmax - fmin,
            combined_p_p_arcsec: if kmax >= kmin { kmax - kmin } else { 0.0 },
            slip_margin_deg: (PI / s - worst_disagreement).to_degrees(),
            slip_fraction: slips as f64 / n as f64,
            samples,
        }
    }
}

fn min_max(it: impl Iterator<Item = f64>) -> (f64, f64) {
    it.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    })
}
