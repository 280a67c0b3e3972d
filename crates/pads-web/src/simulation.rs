//! Proof by simulation on the page: the nonlinear truth + EKF of `pads simulate` (its N seeded
//! runs against the covariance analysis: NEES, RMS error per axis vs σ and their ratio), its
//! chart, and the first run's error history as a trace on the attitude chart (the view's
//! `simulation: {seed, gyro_rate_hz?}`, see [`crate::charts::ViewSpec`]).
//!
//! Results are cached in the engine's result cache, keyed by the normalised scenario and the
//! settings (a zoomed redraw or a readout of the attitude chart reuses its run); the prepared
//! simulation (schedule, timeline, covariance reference) is cached once per scenario.

use crate::Pads;
use crate::api::{ApiError, Pads as ApiPads, parse};
use pads_core::analysis::simulation::{self as sim, PreparedSimulation};
use pads_core::error::PadsError;
use pads_core::simulation::{self, DEFAULT_GYRO_RATE_HZ, SimulationConfig, SimulationResult};
use std::rc::Rc;
use wasm_bindgen::prelude::*;

impl ApiPads {
    /// The prepared simulation of a scenario (cached).
    fn prepared_simulation(&self, text: &str) -> Result<Rc<PreparedSimulation>, ApiError> {
        let a = self.analysis(text)?;
        let key = format!(
            "simulate-prepared\0{}",
            serde_json::to_string(&parse(text)?).unwrap_or_default()
        );
        self.engine().cache().get_or_try(key, || {
            sim::prepare(&a.resolved, self.engine().user_catalog().as_ref()).map_err(ApiError::from)
        })
    }

    /// `runs` simulations of the scenario seeded by `seed` at `gyro_rate_hz` (the arguments
    /// checked by the rules `simulate.runs`, `simulate.seed`, `simulate.gyro_rate_hz`; the same
    /// result as `pads simulate --runs --seed --gyro-rate-hz`; cached). `progress(done, total)`
    /// is called before the first run and after each; returning false cancels.
    pub fn simulation(
        &self,
        text: &str,
        runs: f64,
        seed: f64,
        gyro_rate_hz: f64,
        progress: &mut dyn FnMut(u32, u32) -> bool,
    ) -> Result<Rc<SimulationResult>, ApiError> {
        let runs = simulation::RUNS.check(runs).map_err(ApiError::Argument)? as usize;
        let seed = simulation::SEED.check(seed).map_err(ApiError::Argument)? as u64;
        let gyro_rate_hz = simulation::GYRO_RATE
            .check(gyro_rate_hz)
            .map_err(ApiError::Argument)?;
        let config = SimulationConfig {
            runs,
            seed,
            gyro_rate_hz,
        };
        let key = format!(
            "simulate\0{}\0{runs}\0{seed}\0{gyro_rate_hz}",
            serde_json::to_string(&parse(text)?).unwrap_or_default()
        );
        self.engine().cache().get_or_try(key, || {
            let p = self.prepared_simulation(text)?;
            let mut last = (0u32, runs as u32);
            simulation::run(&p.inputs, &p.reference, &config, |done, total| {
                last = (done as u32, total as u32);
                progress(last.0, last.1)
            })
            .map_err(|e| match e {
                PadsError::Cancelled => ApiError::Cancelled {
                    done: last.0,
                    total: last.1,
                },
                e => ApiError::Pads(pads_core::analysis::in_document(e)),
            })
        })
    }

    /// The error trace of one simulated run (`first_run` of a one-run simulation with `seed`)
    /// for the attitude chart, labelled with its seed.
    pub fn simulation_trace(
        &self,
        text: &str,
        seed: f64,
        gyro_rate_hz: Option<f64>,
    ) -> Result<pads_charts::error_trace::ErrorTrace, ApiError> {
        let rate = gyro_rate_hz.unwrap_or(DEFAULT_GYRO_RATE_HZ);
        let r = self.simulation(text, 1.0, seed, rate, &mut |_, _| true)?;
        Ok(pads_charts::error_trace::ErrorTrace::from_history(
            &r.first_run,
            format!("simulated error, seed {}", r.seed),
        ))
    }
}

#[wasm_bindgen]
impl Pads {
    /// Proof by simulation: `runs` nonlinear truth + EKF runs of the scenario seeded by `seed`
    /// at `gyroRateHz` (the same as `pads simulate --runs --seed --gyro-rate-hz`): mean NEES
    /// with its 95 % bounds, RMS error per axis vs the covariance σ and their ratio, the first
    /// run's error history. `onProgress(done, total)`, if given, is called before the first run
    /// and after each; returning `false` (or throwing) cancels.
    #[wasm_bindgen(unchecked_return_type = "SimulationResult")]
    pub fn simulate(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        runs: f64,
        seed: f64,
        #[wasm_bindgen(js_name = gyroRateHz)] gyro_rate_hz: f64,
        #[wasm_bindgen(js_name = onProgress, unchecked_param_type = "((done: number, total: number) => boolean | void) | undefined")]
        on_progress: JsValue,
    ) -> Result<JsValue, JsValue> {
        let mut progress = crate::progress_of(&on_progress);
        crate::call(|| {
            let text = crate::scenario_text(&scenario)?;
            Ok(self
                .inner
                .simulation(&text, runs, seed, gyro_rate_hz, &mut progress)?)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOC: &str =
        r#"{"catalog": "seed1974", "fidelity": "seed1974", "filter": {"duration_s": 20000}}"#;

    /// The API's simulation is the core's (`pads simulate`'s) for the same scenario, runs,
    /// seed and rate — exactly, as the same code on the same inputs; it is cached; progress is
    /// reported per run and a `false` cancels with the runs done; bad arguments are refused with
    /// the rule's field.
    #[test]
    fn simulation_is_the_cores() {
        let e = ApiPads::new();
        let mut seen = Vec::new();
        let r = e
            .simulation(DOC, 3.0, 5.0, 2.0, &mut |d, t| {
                seen.push((d, t));
                true
            })
            .unwrap();
        assert_eq!(seen, vec![(0, 3), (1, 3), (2, 3), (3, 3)]);
        let s = parse(DOC).unwrap().resolve().unwrap();
        let direct = sim::simulate(
            &s,
            None,
            &SimulationConfig {
                runs: 3,
                seed: 5,
                gyro_rate_hz: 2.0,
            },
            |_, _| true,
        )
        .unwrap();
        assert_eq!(*r, direct);
        assert!(Rc::ptr_eq(
            &r,
            &e.simulation(DOC, 3.0, 5.0, 2.0, &mut |_, _| true).unwrap()
        ));
        let err = e
            .simulation(DOC, 4.0, 5.0, 2.0, &mut |d, _| d < 2)
            .unwrap_err();
        assert_eq!(err, ApiError::Cancelled { done: 2, total: 4 });
        for (runs, seed, rate, field) in [
            (0.0, 1.0, 10.0, "simulate.runs"),
            (2.5, 1.0, 10.0, "simulate.runs"),
            (2.0, -1.0, 10.0, "simulate.seed"),
            (2.0, 1.0, 500.0, "simulate.gyro_rate_hz"),
        ] {
            let err = e
                .simulation(DOC, runs, seed, rate, &mut |_, _| true)
                .unwrap_err();
            assert_eq!(err.field_errors()[0].field, field, "{runs} {seed} {rate}");
        }
        // Past the core's work bound: refused in words, before any run.
        let err = e
            .simulation(DOC, 10_000.0, 1.0, 200.0, &mut |_, _| panic!("no run"))
            .unwrap_err();
        assert_eq!(err.field_errors()[0].field, "simulate.runs");
    }

    /// The attitude chart with `simulation` in its view draws the first run of a one-run
    /// simulation of that seed: its error panel exists, its readout's nearest sample is the
    /// run's sample (exact values), and without it the chart is the plain one.
    #[test]
    fn attitude_chart_draws_the_trace() {
        let e = ApiPads::new();
        let view = r#"{"width": 800, "height": 520, "simulation": {"seed": 4, "gyro_rate_hz": 2}}"#;
        let d = e.chart("attitude", DOC, view).unwrap();
        let plain = e
            .chart("attitude", DOC, r#"{"width": 800, "height": 520}"#)
            .unwrap();
        assert_ne!(d.svg, plain.svg);
        assert!(d.svg.contains("simulated error, seed 4"));
        assert!(!plain.svg.contains("simulated error"));
        let p = d.layout.panel("error").expect("an error panel");
        assert!(plain.layout.panel("error").is_none());
        let r = e.simulation(DOC, 1.0, 4.0, 2.0, &mut |_, _| true).unwrap();
        let h = &r.first_run;
        let k = h.t_s.len() / 2;
        let (x, y) = p.to_px(h.t_s[k] / 3600.0, 0.0);
        let out = serde_json::to_value(e.pick_chart("attitude", DOC, view, x, y).unwrap()).unwrap();
        let s = &out["simulated"]["sample"];
        let t = s["t_s"].as_f64().unwrap();
        // The pixel's time is within half a pixel of the sample's: the nearest sample is one
        // of those at that time (before or after its update), with the run's exact values.
        let i = s["index"].as_u64().unwrap() as usize;
        assert_eq!(t, h.t_s[i]);
        assert!((t - h.t_s[k]).abs() < 1e-9 || (h.t_s[i] - h.t_s[k]).abs() < 200.0);
        for a in 0..3 {
            assert_eq!(s["error_arcsec"][a].as_f64().unwrap(), h.error_arcsec[i][a]);
            assert_eq!(
                s["sigma_arcsec"][a].as_f64().unwrap(),
                h.covariance_sigma_arcsec[i][a]
            );
        }
        let bad = r#"{"width": 800, "height": 520, "simulation": {"seed": -3}}"#;
        assert_eq!(
            e.chart("attitude", DOC, bad).unwrap_err().field_errors()[0].field,
            "simulate.seed"
        );
    }
}
