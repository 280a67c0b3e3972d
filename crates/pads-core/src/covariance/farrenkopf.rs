//! Farrenkopf's analytic steady state of the single-axis attitude + bias filter (spec §7;
//! R. L. Farrenkopf, "Analytic steady-state accuracy solutions for two common spacecraft
//! attitude estimators", J. Guidance and Control 1(4), 1978) — the curves of report Fig. 3-4.
//!
//! Attitude measured every T with noise σ_n (arcsec), gyro (σ_v, σ_u). With
//! S_u = σ_uT^{3/2}/σ_n, S_v = σ_vT^{1/2}/σ_n, z = S_u/2 + √(4 + S_v² + S_u²/12),
//! ξ = (z + √(z² − 4))/2: pre-update attitude variance σ_n²(ξ² − 1), post-update σ_n²(1 − ξ⁻²),
//! post-update bias variance (σ_n²/T²)[S_u(ξ − 1/ξ) − S_u²/2], pre-update = post + σ_u²T.

use serde::{Deserialize, Serialize};

/// Steady-state 1σ values of the single-axis filter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct SteadyState {
    /// Attitude σ just before an update, arcsec.
    pub pre_attitude_sigma_arcsec: f64,
    /// Attitude σ just after an update, arcsec.
    pub post_attitude_sigma_arcsec: f64,
    /// Bias σ just before an update, arcsec/s (= °/h).
    pub pre_bias_sigma_arcsec_per_s: f64,
    /// Bias σ just after an update, arcsec/s.
    pub post_bias_sigma_arcsec_per_s: f64,
}

/// The steady state for noise `sigma_n_arcsec`, gyro (`sigma_v`, `sigma_u`) and period `t_s`.
pub fn steady_state(sigma_n_arcsec: f64, sigma_v: f64, sigma_u: f64, t_s: f64) -> SteadyState {
    let sn = sigma_n_arcsec;
    let su_n = sigma_u * t_s.powf(1.5) / sn;
    let sv_n = sigma_v * t_s.sqrt() / sn;
    let z = 0.5 * su_n + (4.0 + sv_n * sv_n + su_n * su_n / 12.0).sqrt();
    let xi = 0.5 * (z + (z * z - 4.0).sqrt());
    let post_bias = sn * sn / (t_s * t_s) * (su_n * (xi - 1.0 / xi) - 0.5 * su_n * su_n);
    SteadyState {
        pre_attitude_sigma_arcsec: sn * (xi * xi - 1.0).sqrt(),
        post_attitude_sigma_arcsec: sn * (1.0 - 1.0 / (xi * xi)).sqrt(),
        pre_bias_sigma_arcsec_per_s: (post_bias + sigma_u * sigma_u * t_s).sqrt(),
        post_bias_sigma_arcsec_per_s: post_bias.sqrt(),
    }
}

#[cfg(test)]
mod tests {
    //! The closed form against a brute-force iteration of the 2-state Riccati recursion, and
    //! its σ_n → 0 limit against the report's bias bound (spec §4).
    use super::*;
    use crate::gyro::GyroModel;

    #[test]
    fn matches_iterated_two_state_riccati() {
        let (sn, sv, su, t): (f64, f64, f64, f64) = (3.0, 0.115, 3.33e-5, 900.0);
        // P = [[a, c], [c, b]] over (θ, b); Φ = [[1, −T], [0, 1]].
        let (mut a, mut b, mut c) = (100.0, 1e-4, 0.0);
        let (mut pre_a, mut pre_b) = (0.0, 0.0);
        for _ in 0..20_000 {
            let na = a - 2.0 * t * c + t * t * b + sv * sv * t + su * su * t.powi(3) / 3.0;
            let nc = c - t * b - 0.5 * su * su * t * t;
            let nb = b + su * su * t;
            pre_a = na;
            pre_b = nb;
            let s = na + sn * sn;
            a = na - na * na / s;
            c = nc - na * nc / s;
            b = nb - nc * nc / s;
        }
        let ss = steady_state(sn, sv, su, t);
        assert!((ss.pre_attitude_sigma_arcsec - pre_a.sqrt()).abs() < 1e-12 * pre_a.sqrt());
        assert!((ss.post_attitude_sigma_arcsec - a.sqrt()).abs() < 1e-12 * a.sqrt());
        assert!((ss.post_bias_sigma_arcsec_per_s - b.sqrt()).abs() < 1e-9 * b.sqrt());
        assert!((ss.pre_bias_sigma_arcsec_per_s - pre_b.sqrt()).abs() < 1e-9 * pre_b.sqrt());
    }

    #[test]
    fn perfect_sensor_limit_is_the_reports_bias_bound() {
        // σ_n → 0: post-update bias variance → σ_u √(σ_v² + σ_u²T²/12) (report §3.2.2).
        let g = GyroModel::report_case1();
        let t = 1200.0;
        let ss = steady_state(
            1e-7,
            g.sigma_v_arcsec_per_sqrt_s,
            g.sigma_u_arcsec_per_s3_2,
            t,
        );
        let bound = g.bias_bound_deg_per_h(t);
        assert!((ss.post_bias_sigma_arcsec_per_s - bound).abs() < 1e-6 * bound);
    }
}
