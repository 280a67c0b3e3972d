//! The gimbal encoder readout simulator in the API (report §2.2, `pads_core::encoder`): the
//! encoder document's JSON text in, the [`EncoderResult`] or its charts out, in plain Rust
//! (tested natively); `lib.rs` only converts values.
//!
//! An [`EncoderEngine`] keeps the last [`ENCODER_CACHE`] results, keyed by the normalised
//! document (the parsed input written back as JSON, so spacing and key order do not matter), so
//! that the page's table and both charts of one document cost one simulation, and going back to
//! a recent document (an input cleared after an error) costs none.

use crate::api::{ApiError, RuleDoc};
use pads_charts::ChartSize;
use pads_core::encoder::{self, EncoderInput, EncoderResult};
use std::cell::{Cell, RefCell};
use std::rc::Rc;

/// Results kept by an [`EncoderEngine`] (a default result is ≈ 0.85 MB as pretty JSON).
pub const ENCODER_CACHE: usize = 4;

/// The encoder simulator with a small cache of recent results.
#[derive(Debug, Default)]
pub struct EncoderEngine {
    /// Least recently used first.
    recent: RefCell<Vec<(String, Rc<EncoderResult>)>>,
    simulations: Cell<u64>,
}

impl EncoderEngine {
    /// A new engine with an empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// Simulations run so far (cache misses).
    pub fn simulations(&self) -> u64 {
        self.simulations.get()
    }

    /// The simulation of an encoder document (`""` or `{}` = the defaults); cached, so a recent
    /// document is not simulated again. Errors name the field, value and allowed range.
    pub fn result(&self, text: &str) -> Result<Rc<EncoderResult>, ApiError> {
        let input = EncoderInput::from_json(text)?;
        // Serialising a parsed document (options of numbers and booleans) cannot fail.
        let key = serde_json::to_string(&input).unwrap_or_default();
        {
            let mut recent = self.recent.borrow_mut();
            if let Some(i) = recent.iter().position(|(k, _)| *k == key) {
                let hit = recent.remove(i);
                let r = hit.1.clone();
                recent.push(hit);
                return Ok(r);
            }
        }
        let config = input.resolve()?;
        let r = Rc::new(encoder::simulate(&config));
        self.simulations.set(self.simulations.get() + 1);
        let mut recent = self.recent.borrow_mut();
        if recent.len() >= ENCODER_CACHE {
            recent.remove(0);
        }
        recent.push((key, r.clone()));
        Ok(r)
    }

    /// The reading histograms of the five configurations (report Fig. 2-4) as SVG.
    pub fn histogram_svg(&self, text: &str, width: f64, height: f64) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let r = self.result(text)?;
        Ok(pads_charts::encoder::encoder_histogram_svg(&r, size)?)
    }

    /// The coarse error vs gimbal angle of the three hardware states (report Figs. 2-2, 2-3) as
    /// SVG.
    pub fn error_curve_svg(&self, text: &str, width: f64, height: f64) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let r = self.result(text)?;
        Ok(pads_charts::encoder::encoder_error_curve_svg(&r, size)?)
    }
}

/// The rule of every field of the encoder document (as `pads encoder --rules` lists them).
pub fn encoder_rules() -> Vec<RuleDoc> {
    encoder::RULES
        .iter()
        .map(|r| RuleDoc {
            rule: **r,
            allowed: r.allowed(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::encoder::EncoderConfig;

    /// A run small enough for a debug test: 2000 readings, a 5-point phase sweep.
    const SMALL: &str = r#"{"readings": 2000, "phase_sweep_points": 5, "readings_per_phase": 200,
        "angle_deg": 3.7, "noise": {"front_end_jitter_rms_ns": 40}}"#;

    /// The API's result is the core's for the same document, simulated once per document.
    #[test]
    fn result_is_the_cores_and_is_cached() {
        let e = EncoderEngine::new();
        let r = e.result(SMALL).unwrap();
        let direct = encoder::simulate(&EncoderInput::from_json(SMALL).unwrap().resolve().unwrap());
        assert_eq!(*r, direct);
        assert_eq!(r.config.readings, 2000);
        assert_eq!(r.config.noise.as_built.front_end_jitter_rms_ns, 40.0);
        // Other spacing and key order: the same document, not simulated again.
        let again = e
            .result(
                r#"{"angle_deg":3.7,"readings":2000,"readings_per_phase":200,
                "noise":{"front_end_jitter_rms_ns":40},"phase_sweep_points":5}"#,
            )
            .unwrap();
        assert!(Rc::ptr_eq(&r, &again));
        let svg = e.histogram_svg(SMALL, 800.0, 450.0).unwrap();
        assert_eq!(
            svg,
            pads_charts::encoder::encoder_histogram_svg(
                &direct,
                ChartSize::new(800.0, 450.0).unwrap()
            )
            .unwrap()
        );
        let svg = e.error_curve_svg(SMALL, 800.0, 450.0).unwrap();
        assert!(svg.contains("capacitor fixed"));
        assert_eq!(
            e.simulations(),
            1,
            "the table and both charts: one simulation"
        );
        let other = e
            .result(r#"{"readings": 1000, "phase_sweep_points": 3}"#)
            .unwrap();
        assert_eq!(other.config.readings, 1000);
        assert_eq!(e.simulations(), 2);
    }

    /// `""` and `{}` are the defaults.
    #[test]
    fn empty_documents_are_the_defaults() {
        assert_eq!(
            EncoderInput::from_json("").unwrap().resolve().unwrap(),
            EncoderConfig::default()
        );
        assert_eq!(
            EncoderInput::from_json("{}").unwrap().resolve().unwrap(),
            EncoderConfig::default()
        );
    }

    #[test]
    fn errors_name_field_value_and_range() {
        let e = EncoderEngine::new();
        let err = e
            .result(r#"{"noise": {"front_end_jitter_rms_ns": -5}}"#)
            .unwrap_err();
        assert_eq!(err.kind(), "validation");
        let f = &err.field_errors()[0];
        assert_eq!(f.field, "noise.front_end_jitter_rms_ns");
        assert_eq!(f.value, "-5.0");
        let rule = encoder_rules()
            .into_iter()
            .find(|r| r.rule.field == "noise.front_end_jitter_rms_ns")
            .unwrap();
        assert_eq!(f.allowed, rule.allowed);
        let err = e.result(r#"{"readings": 2000, "colour": 1}"#).unwrap_err();
        assert_eq!(err.field_errors()[0].field, "colour");
        let err = e.histogram_svg("{}", 10.0, 450.0).unwrap_err();
        assert_eq!(err.field_errors()[0].field, "chart.width_px");
        assert_eq!(e.simulations(), 0, "nothing simulated for invalid requests");
        assert_eq!(encoder_rules().len(), encoder::RULES.len());
    }
}
