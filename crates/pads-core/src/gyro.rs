//! The gyro error model (spec §4, report §3.2.2, Table 3-4, Fig. 3-3).
//!
//! Farrenkopf's model of a strapdown rate-integrating gyro, per axis: measured rate
//! ω_m = ω + b + v, ḃ = u, with v and u zero-mean white of spectral densities σ_v² (arcsec²/s)
//! and σ_u² (arcsec²/s³), plus an optional stationary angle white noise σ_sg on the integrated
//! angle (signal-generator noise, report Table 3-4) and pulse quantisation of step q
//! (variance q²/12). Angles in arcsec, rates in arcsec/s (1°/h = 1″/s), times in s.
//!
//! Unit identities (spec §4): σ_v[″/√s] = 60·ARW[°/√h]; σ_u[″/s^{3/2}] = RRW[°/h^{3/2}]/60.
//!
//! - σ_θ(t) — the spread of the integrated angle over a sampling time t (report Table 3-4,
//!   Fig. 3-3): σ_θ² = σ_a² + σ_v² t + σ_b² t² + σ_u² t³/3, σ_a² = σ_sg² + q²/12, σ_b the
//!   initial bias uncertainty (zero in Fig. 3-3: "with the drift rate bias removed").
//! - Allan deviation of the rate: σ_A²(τ) = 3σ_a²/τ² + σ_v²/τ + σ_u²τ/3.
//! - The bias-estimate bound of report §3.2.2: a perfect attitude sensor every T gives
//!   σ_b² = σ_u·√(σ_v² + σ_u²T²/12) (the limit of the Farrenkopf steady state as σ_n → 0).
//!
//! Presets: the report's fits and modern units from their datasheets ([`GyroPreset`]). A
//! datasheet that gives a bias stability or repeatability B (°/h) instead of a rate random walk
//! is mapped with the report's own convention: B is read as the 1σ change of the bias over one
//! hour, RRW[°/h^{3/2}] = B, σ_u = B/60 — the report labels σ_u = 3.33e-5 ″/s^{3/2} as
//! ".002 deg/hr/hr" (App. B.2 case table). Give `rrw_deg_per_h3_2` to override.

use crate::error::ScenarioError;
use crate::rules::json_number;
use serde::{Deserialize, Serialize};

use crate::units::SQRT_SECONDS_PER_HOUR;

/// σ_v in ″/√s from an angle random walk in °/√h (× 60).
pub fn sigma_v_from_arw(arw_deg_per_sqrt_h: f64) -> f64 {
    SQRT_SECONDS_PER_HOUR * arw_deg_per_sqrt_h
}

/// Angle random walk in °/√h from σ_v in ″/√s (÷ 60).
pub fn arw_from_sigma_v(sigma_v_arcsec_per_sqrt_s: f64) -> f64 {
    sigma_v_arcsec_per_sqrt_s / SQRT_SECONDS_PER_HOUR
}

/// σ_u in ″/s^{3/2} from a rate random walk in °/h^{3/2} (÷ 60).
pub fn sigma_u_from_rrw(rrw_deg_per_h3_2: f64) -> f64 {
    rrw_deg_per_h3_2 / SQRT_SECONDS_PER_HOUR
}

/// Rate random walk in °/h^{3/2} from σ_u in ″/s^{3/2} (× 60).
pub fn rrw_from_sigma_u(sigma_u_arcsec_per_s3_2: f64) -> f64 {
    SQRT_SECONDS_PER_HOUR * sigma_u_arcsec_per_s3_2
}

/// σ_u in ″/s^{3/2} from a datasheet bias stability in °/h, read as the 1σ bias change over
/// one hour (the report's convention, see the module documentation): σ_u = B/√3600 s.
pub fn sigma_u_from_bias_stability(bias_stability_deg_per_h: f64) -> f64 {
    bias_stability_deg_per_h / SQRT_SECONDS_PER_HOUR
}

/// Named gyro models: the report's fits and modern units.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum GyroPreset {
    /// Report App. B.2 case 1 / Table 3-5: σ_v = 0.115, σ_u = 3.33e-5 ("2 sec in 5 minutes",
    /// ".002 deg/hr/hr").
    ReportCase1,
    /// Report App. B.2 case 2 / Table 3-5: σ_v = 0.05, σ_u = 3.2e-5.
    ReportCase2,
    /// The Nortronics K7G / Honeywell GG334 test-data fit of report Fig. 3-3: σ_v = 0.05,
    /// σ_u = 1.6e-5 (B.2 case 3).
    K7gGg334,
    /// Report App. B.2 case 4 / Table 3-5: σ_v = 0.015, σ_u = 3.2e-5.
    ReportCase4,
    /// The Bendix 64-PM-RIG of report §3.2.2 ("σ_v = 0.015 appears a good choice"); the report
    /// gives no σ_u for it: the Fig. 3-3 value 1.6e-5 is used (B.2 case 5).
    Bendix64PmRig,
    /// Airbus Astrix 120 FOG: ARW 0.002 °/√h, bias stability 0.01 °/h.
    Astrix120,
    /// Airbus Astrix 200 FOG: ARW 0.0002 °/√h, bias stability 0.002 °/h.
    Astrix200,
    /// Northrop Grumman LN-200S FOG IMU: ARW 0.07 °/√h, bias repeatability 1 °/h.
    Ln200s,
    /// Safran (Sensonor) STIM300 MEMS IMU: ARW 0.15 °/√h, bias instability 0.5 °/h.
    Stim300,
}

/// A preset's figures and where they come from.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct GyroPresetInfo {
    /// The preset.
    pub preset: GyroPreset,
    /// Display name.
    pub name: &'static str,
    /// Source of the figures.
    pub source: &'static str,
    /// Datasheet (or report) angle random walk, °/√h.
    pub arw_deg_per_sqrt_h: f64,
    /// Datasheet bias figure, °/h, when the source gives one instead of a rate random walk.
    pub bias_figure_deg_per_h: Option<f64>,
    /// How σ_u follows from the source.
    pub sigma_u_from: &'static str,
    /// The model.
    pub model: GyroModel,
}

impl GyroPreset {
    /// Every preset: the report's first, then modern units.
    pub const ALL: [GyroPreset; 9] = [
        Self::ReportCase1,
        Self::ReportCase2,
        Self::K7gGg334,
        Self::ReportCase4,
        Self::Bendix64PmRig,
        Self::Astrix120,
        Self::Astrix200,
        Self::Ln200s,
        Self::Stim300,
    ];

    /// The preset's figures, source and model.
    pub fn info(&self) -> GyroPresetInfo {
        const REPORT: &str = "PADS 1974 report, §3.2.2, Fig. 3-3, App. B.2 case table, Table 3-5";
        const FROM_REPORT: &str = "report value";
        const FROM_STABILITY: &str =
            "bias figure read as the 1σ bias change over one hour: σ_u = B/60";
        let report = |name, sv: f64, su: f64| GyroPresetInfo {
            preset: *self,
            name,
            source: REPORT,
            arw_deg_per_sqrt_h: arw_from_sigma_v(sv),
            bias_figure_deg_per_h: None,
            sigma_u_from: FROM_REPORT,
            model: GyroModel::new(sv, su),
        };
        let datasheet = |name, source, arw: f64, bias: f64| GyroPresetInfo {
            preset: *self,
            name,
            source,
            arw_deg_per_sqrt_h: arw,
            bias_figure_deg_per_h: Some(bias),
            sigma_u_from: FROM_STABILITY,
            model: GyroModel::new(sigma_v_from_arw(arw), sigma_u_from_bias_stability(bias)),
        };
        match self {
            Self::ReportCase1 => report("Report case 1 (σ_v 0.115, σ_u 3.33e-5)", 0.115, 3.33e-5),
            Self::ReportCase2 => report("Report case 2 (σ_v 0.05, σ_u 3.2e-5)", 0.05, 3.2e-5),
            Self::K7gGg334 => report(
                "Nortronics K7G / Honeywell GG334 (Fig. 3-3 fit)",
                0.05,
                1.6e-5,
            ),
            Self::ReportCase4 => report("Report case 4 (σ_v 0.015, σ_u 3.2e-5)", 0.015, 3.2e-5),
            Self::Bendix64PmRig => {
                let mut i = report("Bendix 64-PM-RIG (σ_v from report §3.2.2)", 0.015, 1.6e-5);
                i.sigma_u_from = "not given by the report: the Fig. 3-3 fit value 1.6e-5";
                i
            }
            Self::Astrix120 => datasheet(
                "Airbus Astrix 120 FOG",
                "Airbus Defence and Space, Astrix 120 product sheet: bias stability 0.01 °/h, \
                 angular random walk 0.002 °/√h",
                0.002,
                0.01,
            ),
            Self::Astrix200 => datasheet(
                "Airbus Astrix 200 FOG",
                "Airbus Defence and Space, Astrix 200 product sheet: bias stability 0.002 °/h, \
                 angular random walk 0.0002 °/√h",
                0.0002,
                0.002,
            ),
            Self::Ln200s => {
                let mut i = datasheet(
                    "Northrop Grumman LN-200S",
                    "Northrop Grumman LN-200S IMU datasheet: gyro bias repeatability 1 °/h, \
                     angle random walk 0.07 °/√h",
                    0.07,
                    1.0,
                );
                i.sigma_u_from = "the datasheet gives a turn-on bias repeatability, not an in-run \
                                  stability; read as the 1σ change over one hour (conservative): \
                                  σ_u = B/60";
                i
            }
            Self::Stim300 => datasheet(
                "Safran STIM300",
                "Safran Sensonor STIM300 datasheet: gyro bias instability 0.5 °/h, angular random \
                 walk 0.15 °/√h",
                0.15,
                0.5,
            ),
        }
    }

    /// The model of this preset.
    pub fn model(&self) -> GyroModel {
        self.info().model
    }
}

/// A fully specified gyro model (per axis; the three axes are alike and independent).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct GyroModel {
    /// Angle random walk σ_v, arcsec/s^½.
    pub sigma_v_arcsec_per_sqrt_s: f64,
    /// Rate random walk σ_u, arcsec/s^{3/2}.
    pub sigma_u_arcsec_per_s3_2: f64,
    /// 1σ angle white noise σ_sg of the integrated angle, arcsec.
    #[serde(default)]
    pub angle_white_noise_arcsec: f64,
    /// Output angle quantum q, arcsec.
    #[serde(default)]
    pub quantization_arcsec: f64,
}

/// σ_θ(t) and Allan-deviation curves of a gyro model, sampled for plotting.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct GyroCurves {
    /// Sampling (integration) times, s, log-spaced.
    pub t_s: Vec<f64>,
    /// σ_θ(t) of the integrated angle, arcsec (report Table 3-4 / Fig. 3-3).
    pub sigma_theta_arcsec: Vec<f64>,
    /// Allan deviation of the rate at averaging time t, arcsec/s (= °/h).
    pub allan_deviation_arcsec_per_s: Vec<f64>,
    /// Initial bias uncertainty σ_b included in σ_θ, arcsec/s (0 for Fig. 3-3).
    pub initial_bias_sigma_arcsec_per_s: f64,
}

/// Largest number of samples of a gyro curve.
pub const MAX_CURVE_POINTS: usize = 10_000;

impl GyroModel {
    /// A model with angle and rate random walks only.
    pub const fn new(sigma_v_arcsec_per_sqrt_s: f64, sigma_u_arcsec_per_s3_2: f64) -> Self {
        Self {
            sigma_v_arcsec_per_sqrt_s,
            sigma_u_arcsec_per_s3_2,
            angle_white_noise_arcsec: 0.0,
            quantization_arcsec: 0.0,
        }
    }

    /// Report App. B.2 case 1: σ_v = 0.115 ″/s^½, σ_u = 3.33e-5 ″/s^{3/2}.
    pub fn report_case1() -> Self {
        Self::new(0.115, 3.33e-5)
    }

    /// Angle random walk, °/√h.
    pub fn arw_deg_per_sqrt_h(&self) -> f64 {
        arw_from_sigma_v(self.sigma_v_arcsec_per_sqrt_s)
    }

    /// Rate random walk, °/h^{3/2}.
    pub fn rrw_deg_per_h3_2(&self) -> f64 {
        rrw_from_sigma_u(self.sigma_u_arcsec_per_s3_2)
    }

    /// Variance of the stationary angle noise σ_a² = σ_sg² + q²/12, arcsec².
    pub fn angle_noise_variance_arcsec2(&self) -> f64 {
        self.angle_white_noise_arcsec.powi(2) + self.quantization_arcsec.powi(2) / 12.0
    }

    /// σ_θ(t): 1σ error of the integrated angle over a sampling time `t_s`, arcsec, with an
    /// initial bias uncertainty (report Table 3-4; spec §4).
    pub fn sigma_theta_arcsec(&self, t_s: f64, initial_bias_sigma_arcsec_per_s: f64) -> f64 {
        let (sv, su) = (self.sigma_v_arcsec_per_sqrt_s, self.sigma_u_arcsec_per_s3_2);
        (self.angle_noise_variance_arcsec2()
            + sv * sv * t_s
            + (initial_bias_sigma_arcsec_per_s * t_s).powi(2)
            + su * su * t_s.powi(3) / 3.0)
            .sqrt()
    }

    /// Allan deviation of the rate at averaging time `tau_s`, arcsec/s:
    /// σ_A² = 3σ_a²/τ² + σ_v²/τ + σ_u²τ/3.
    pub fn allan_deviation_arcsec_per_s(&self, tau_s: f64) -> f64 {
        let (sv, su) = (self.sigma_v_arcsec_per_sqrt_s, self.sigma_u_arcsec_per_s3_2);
        (3.0 * self.angle_noise_variance_arcsec2() / (tau_s * tau_s)
            + sv * sv / tau_s
            + su * su * tau_s / 3.0)
            .sqrt()
    }

    /// The report's bias-estimate bound (§3.2.2, spec §4): with a perfect attitude sensor
    /// every `update_period_s`, σ_b² = σ_u·√(σ_v² + σ_u²T²/12). Returns σ_b in °/h (= ″/s).
    pub fn bias_bound_deg_per_h(&self, update_period_s: f64) -> f64 {
        let (sv, su) = (self.sigma_v_arcsec_per_sqrt_s, self.sigma_u_arcsec_per_s3_2);
        (su * (sv * sv + su * su * update_period_s.powi(2) / 12.0).sqrt()).sqrt()
    }

    /// σ_θ(t) and the Allan deviation at `points` log-spaced times from `t_min_s` to `t_max_s`
    /// (report Fig. 3-3 spans 0.1 s to 10⁷ s). Errors name the argument and its range.
    pub fn curves(
        &self,
        t_min_s: f64,
        t_max_s: f64,
        points: usize,
        initial_bias_sigma_deg_per_h: f64,
    ) -> Result<GyroCurves, ScenarioError> {
        if !(t_min_s.is_finite() && t_min_s > 0.0) {
            return Err(ScenarioError::new(
                "t_min_s",
                json_number(t_min_s),
                "0 < x s",
                "out of range",
            ));
        }
        if !(t_max_s.is_finite() && t_max_s > t_min_s && t_max_s <= 1e12) {
            return Err(ScenarioError::new(
                "t_max_s",
                json_number(t_max_s),
                format!("{} < x ≤ 1e12 s", json_number(t_min_s)),
                "out of range",
            ));
        }
        if !(2..=MAX_CURVE_POINTS).contains(&points) {
            return Err(ScenarioError::new(
                "points",
                points.to_string(),
                format!("2 ≤ x ≤ {MAX_CURVE_POINTS}"),
                "out of range",
            ));
        }
        if !(initial_bias_sigma_deg_per_h.is_finite() && initial_bias_sigma_deg_per_h >= 0.0) {
            return Err(ScenarioError::new(
                "initial_bias_sigma_deg_per_h",
                json_number(initial_bias_sigma_deg_per_h),
                "x ≥ 0 deg/h",
                "out of range",
            ));
        }
        let ratio = (t_max_s / t_min_s).ln();
        let t_s: Vec<f64> = (0..points)
            .map(|k| t_min_s * (ratio * k as f64 / (points - 1) as f64).exp())
            .collect();
        Ok(GyroCurves {
            sigma_theta_arcsec: t_s
                .iter()
                .map(|&t| self.sigma_theta_arcsec(t, initial_bias_sigma_deg_per_h))
                .collect(),
            allan_deviation_arcsec_per_s: t_s
                .iter()
                .map(|&t| self.allan_deviation_arcsec_per_s(t))
                .collect(),
            t_s,
            initial_bias_sigma_arcsec_per_s: initial_bias_sigma_deg_per_h,
        })
    }
}

#[cfg(test)]
mod tests {
    //! Unit identities and curve shapes checked against hand-derived values; tolerances are
    //! double-precision rounding unless stated.
    use super::*;

    #[test]
    fn unit_conversions_round_trip_and_match_spec_identities() {
        // 1 °/√h = 3600″/√3600 s = 60 ″/√s; 1 °/h^{3/2} = 1 ″/s / 60 √s.
        assert_eq!(sigma_v_from_arw(1.0), 60.0);
        assert_eq!(sigma_u_from_rrw(60.0), 1.0);
        for x in [1e-6, 0.002, 0.15, 1.3] {
            assert!((arw_from_sigma_v(sigma_v_from_arw(x)) - x).abs() <= 1e-15 * x);
            assert!((rrw_from_sigma_u(sigma_u_from_rrw(x)) - x).abs() <= 1e-15 * x);
        }
        // The report's annotation: σ_u = 3.33e-5 ″/s^{3/2} is ".002 deg/hr/hr".
        assert!((rrw_from_sigma_u(3.33e-5) - 0.002).abs() < 1e-5);
    }

    #[test]
    fn bias_bound_of_report_case1_is_about_0_002_deg_per_h() {
        // Report §3.2.2: "Estimates of gyro bias are on the order of 0.002 degree/hour".
        let b = GyroModel::report_case1().bias_bound_deg_per_h(1200.0);
        assert!((b - 0.00196).abs() < 0.00001, "{b}");
    }

    #[test]
    fn sigma_theta_has_the_slopes_of_fig_3_3() {
        // Fig. 3-3 model: slope ½ where σ_v dominates, 3/2 where σ_u does.
        let m = GyroPreset::K7gGg334.model();
        let slope =
            |t: f64| (m.sigma_theta_arcsec(10.0 * t, 0.0) / m.sigma_theta_arcsec(t, 0.0)).log10();
        assert!((slope(1.0) - 0.5).abs() < 1e-4, "{}", slope(1.0));
        assert!((slope(1e8) - 1.5).abs() < 1e-3, "{}", slope(1e8));
        let with_sg = GyroModel {
            angle_white_noise_arcsec: 0.3,
            ..m
        };
        assert!((with_sg.sigma_theta_arcsec(1e-6, 0.0) - 0.3).abs() < 1e-6);
        // Bias uncertainty adds σ_b·t in quadrature.
        let t = 1000.0;
        let expected = (m.sigma_theta_arcsec(t, 0.0).powi(2) + (0.01 * t).powi(2)).sqrt();
        assert!((m.sigma_theta_arcsec(t, 0.01) - expected).abs() < 1e-12 * expected);
    }

    #[test]
    fn allan_deviation_minimum_is_where_arw_and_rrw_meet() {
        // d/dτ (σ_v²/τ + σ_u²τ/3) = 0 at τ* = √3 σ_v/σ_u, value² = 2σ_vσ_u/√3.
        let m = GyroModel::report_case1();
        let (sv, su) = (m.sigma_v_arcsec_per_sqrt_s, m.sigma_u_arcsec_per_s3_2);
        let tau = 3f64.sqrt() * sv / su;
        let min = (2.0 * sv * su / 3f64.sqrt()).sqrt();
        assert!((m.allan_deviation_arcsec_per_s(tau) - min).abs() < 1e-14);
        assert!(m.allan_deviation_arcsec_per_s(0.9 * tau) > min);
        assert!(m.allan_deviation_arcsec_per_s(1.1 * tau) > min);
        // Quantisation adds 3(q²/12)/τ².
        let q = GyroModel {
            quantization_arcsec: 0.1,
            ..m
        };
        let expect = (3.0 * 0.01 / 12.0 / 4.0 + sv * sv / 2.0 + su * su * 2.0 / 3.0).sqrt();
        assert!((q.allan_deviation_arcsec_per_s(2.0) - expect).abs() < 1e-15);
    }

    #[test]
    fn curves_are_log_spaced_and_validated() {
        let c = GyroModel::report_case1().curves(0.1, 1e7, 81, 0.0).unwrap();
        assert_eq!(c.t_s.len(), 81);
        assert!((c.t_s[0] - 0.1).abs() < 1e-15 && (c.t_s[80] - 1e7).abs() < 1e-6);
        assert!((c.t_s[10] - 1.0).abs() < 1e-12);
        assert!(GyroModel::report_case1().curves(0.0, 1.0, 10, 0.0).is_err());
        assert!(GyroModel::report_case1().curves(1.0, 1.0, 10, 0.0).is_err());
        assert!(GyroModel::report_case1().curves(1.0, 10.0, 1, 0.0).is_err());
        assert!(
            GyroModel::report_case1()
                .curves(1.0, 10.0, 10, -1.0)
                .is_err()
        );
    }

    #[test]
    fn presets_match_their_sources() {
        assert_eq!(
            GyroPreset::ReportCase1.model(),
            GyroModel::new(0.115, 3.33e-5)
        );
        assert_eq!(GyroPreset::K7gGg334.model(), GyroModel::new(0.05, 1.6e-5));
        let a = GyroPreset::Astrix120.model();
        assert!((a.sigma_v_arcsec_per_sqrt_s - 0.12).abs() < 1e-15);
        assert!((a.sigma_u_arcsec_per_s3_2 - 0.01 / 60.0).abs() < 1e-18);
        let s = GyroPreset::Stim300.model();
        assert!((s.arw_deg_per_sqrt_h() - 0.15).abs() < 1e-15);
        for p in GyroPreset::ALL {
            let i = p.info();
            assert!(!i.source.is_empty());
            assert!((i.model.arw_deg_per_sqrt_h() - i.arw_deg_per_sqrt_h).abs() < 1e-15);
        }
    }
}
