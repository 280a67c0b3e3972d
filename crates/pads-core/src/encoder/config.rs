//! The encoder simulator's input document: every field optional (`{}` = the defaults), unknown
//! fields rejected, every number checked against its [`FieldRule`], and the cross-field rules
//! (a whole number of counts per revolution equal to `2^bits`, bounded work) checked after.
//!
//! Defaults and their sources are in the parent module's documentation; the rule table
//! ([`RULES`]) carries each default and meaning too.

use super::counter::{CounterTiming, NoiseModel};
use super::statics::StaticErrorModel;
use crate::error::{ScenarioError, ValidationErrors};
use crate::rules::{FieldRule, check_or_default, json_number};
use serde::{Deserialize, Serialize};

/// Largest input document, bytes.
pub const MAX_ENCODER_BYTES: usize = 64 * 1024;
/// Largest number of simulated excitation cycles of one configuration's readings (or of one
/// configuration's phase sweep): keeps a request to well under a second.
pub const MAX_CYCLES_PER_RUN: f64 = 3.0e7;

macro_rules! rule {
    ($name:ident, $field:expr, $unit:expr, $min:expr, $max:expr, $default:expr, $desc:expr) => {
        #[doc = concat!("`", $field, "`: ", $desc, " (default ", $default, ").")]
        pub const $name: FieldRule = FieldRule::range($field, $unit, $min, $max, $default, $desc);
    };
    ($name:ident, $field:expr, $unit:expr, $min:expr, $max:expr, $default:expr, $desc:expr, $($m:ident),+) => {
        #[doc = concat!("`", $field, "`: ", $desc, " (default ", $default, ").")]
        pub const $name: FieldRule =
            FieldRule::range($field, $unit, $min, $max, $default, $desc)$(.$m())+;
    };
}

/// Default seed of the random streams.
pub const DEFAULT_SEED: u64 = 1974;

rule!(
    SEED,
    "seed",
    "",
    0.0,
    9_007_199_254_740_991.0,
    "1974",
    "seed of the random streams (reproducible; no OS entropy)",
    whole
);
rule!(
    READINGS,
    "readings",
    "",
    100.0,
    1_000_000.0,
    "20000",
    "readings simulated per configuration at the fixed angle",
    whole
);
rule!(
    HISTOGRAM_SAMPLES,
    "histogram_samples",
    "",
    2.0,
    1_000_000.0,
    "100",
    "readings per histogram batch (report Fig. 2-4: 100); peak-to-peak is averaged over batches; ≤ readings",
    whole
);
rule!(
    ANGLE_DEG,
    "angle_deg",
    "deg",
    -360.0,
    360.0,
    "10",
    "gimbal angle of the repeated readings"
);
rule!(
    CHANNEL_SPEED,
    "channel_speed",
    "",
    1.0,
    4096.0,
    "256",
    "speed of the channel read (1 = coarse; the report quotes arcsec at 256)",
    whole
);
rule!(
    PHASE_SWEEP_POINTS,
    "phase_sweep_points",
    "",
    1.0,
    1000.0,
    "31",
    "gate phases across one count-pulse period in the noise-vs-phase sweep (at midpoints; a number coprime with counter.cycles_per_reading also samples the sub-count phase evenly)",
    whole
);
rule!(
    READINGS_PER_PHASE,
    "readings_per_phase",
    "",
    10.0,
    100_000.0,
    "2000",
    "readings per phase of the noise-vs-phase sweep",
    whole
);

rule!(
    CLOCK_HZ,
    "counter.clock_hz",
    "Hz",
    0.0,
    1.0e10,
    "2.8e6",
    "clock frequency (report: 2.8 MHz)",
    exclusive_min
);
rule!(
    COUNTS_PER_CLOCK,
    "counter.counts_per_clock_period",
    "",
    1.0,
    64.0,
    "4",
    "count pulses per clock period (4: both edges of two quadrature phases; the interpretation that makes 2^14)",
    whole
);
rule!(
    EXC_NUM,
    "counter.excitation_numerator",
    "",
    1.0,
    1.0e6,
    "15",
    "excitation = numerator/denominator × clock (report: 15)",
    whole
);
rule!(
    EXC_DEN,
    "counter.excitation_denominator",
    "",
    1.0,
    4.0e9,
    "4096",
    "excitation = numerator/denominator × clock (4096: 273 1/15 clock periods per cycle; the printed 2048 is the VCO at twice the excitation); > numerator",
    whole
);
rule!(
    CYCLES,
    "counter.cycles_per_reading",
    "",
    1.0,
    4096.0,
    "15",
    "excitation cycles summed into one reading (report: 15)",
    whole
);
rule!(
    BITS,
    "counter.bits",
    "",
    1.0,
    32.0,
    "14",
    "word length; cycles × counts_per_clock_period × denominator / numerator must equal 2^bits",
    whole
);
rule!(
    CLOCK_LEAD,
    "counter.clock_lead_lsb",
    "LSB",
    0.0,
    1.0,
    "0.5",
    "lead of the first count pulse over the first gate opening (0.5: noise-free reading rounds to nearest)",
    exclusive_max
);

rule!(
    FE_JITTER,
    "noise.front_end_jitter_rms_ns",
    "ns",
    0.0,
    1.0e4,
    "75",
    "rms jitter of the lag zero crossing against the lead, per cycle (AM→PM in the analog chain; fitted to the 20-count normal-system width)"
);
rule!(
    VCO_JITTER,
    "noise.vco_period_jitter_rms_ns",
    "ns",
    0.0,
    1.0e4,
    "25",
    "rms deviation of one excitation period from nominal (VCO jitter; set at the precession rate, 23.8 ns per cycle, where gates sweeping with the clock are 1σ events)"
);
rule!(
    VCO_CORR,
    "noise.vco_period_correlation",
    "",
    0.0,
    1.0,
    "0.97",
    "correlation of successive period deviations (0 white; near 1 slow frequency wander; 0.97 ≈ 3 ms; assumed)",
    exclusive_max
);
rule!(
    PLL_CORR,
    "noise.pll_correction_per_cycle",
    "",
    0.0,
    1.0,
    "0.01",
    "fraction of the VCO phase error the phase-lock loop removes per cycle (0.01 ≈ 16 Hz loop; assumed)",
    exclusive_min
);
rule!(
    QUIET_FACTOR,
    "noise.quiet_amplifier_factor",
    "",
    1.0,
    1.0e6,
    "5",
    "front-end jitter divisor of the quiet-amplifier fix (report: 5)"
);
rule!(
    CRYSTAL_JITTER,
    "noise.crystal_vco_period_jitter_rms_ns",
    "ns",
    0.0,
    1.0e4,
    "0",
    "period jitter left with a crystal VCO (report: eliminated)"
);

rule!(
    MULTI_SPEED,
    "static_errors.multi_speed",
    "",
    2.0,
    4096.0,
    "256",
    "speed of the fine channel",
    whole
);
rule!(
    AS_FOUND_QUAD,
    "static_errors.as_found_quadrature_error_deg",
    "deg",
    -45.0,
    45.0,
    "4",
    "coarse converter quadrature error as found (miswired capacitor; fitted to > 2° p-p over the travel)"
);
rule!(
    QUAD,
    "static_errors.quadrature_error_deg",
    "deg",
    -45.0,
    45.0,
    "0",
    "residual converter quadrature error after the fix (both channels)"
);
rule!(
    GAIN_UNBALANCE,
    "static_errors.gain_unbalance_percent",
    "%",
    -50.0,
    50.0,
    "-0.35",
    "residual converter gain unbalance (both channels; with the Inductosyn term fitted to 0.5° p-p)"
);
rule!(
    RIPPLE,
    "static_errors.coupling_ripple_p_p_deg",
    "deg",
    0.0,
    90.0,
    "0.1",
    "peak-to-peak coarse ripple from stray fine-channel coupling (report: 0.1°)"
);
rule!(
    RIPPLE_PHASE,
    "static_errors.coupling_phase_deg",
    "deg",
    -360.0,
    360.0,
    "0",
    "phase of the coupled fine signal"
);
rule!(
    IND_COARSE,
    "static_errors.inductosyn_coarse_error_deg",
    "deg",
    0.0,
    45.0,
    "0.2125",
    "amplitude of the coarse Inductosyn's once-per-revolution error (assumed shape)"
);
rule!(
    IND_COARSE_PHASE,
    "static_errors.inductosyn_coarse_error_phase_deg",
    "deg",
    -360.0,
    360.0,
    "0",
    "phase of the coarse Inductosyn's error"
);
rule!(
    IND_FINE,
    "static_errors.inductosyn_fine_error_arcsec",
    "arcsec",
    0.0,
    3600.0,
    "1",
    "amplitude of the fine Inductosyn's once-per-electrical-cycle error (assumed)"
);
rule!(
    ELEC_ZERO,
    "static_errors.electrical_zero_deg",
    "deg",
    -360.0,
    360.0,
    "0",
    "gimbal angle of the coarse electrical zero"
);
rule!(
    TRAVEL_MIN,
    "static_errors.travel_min_deg",
    "deg",
    -180.0,
    180.0,
    "-45",
    "lower end of the gimbal travel (report: 90° of travel); < travel_max_deg"
);
rule!(
    TRAVEL_MAX,
    "static_errors.travel_max_deg",
    "deg",
    -180.0,
    180.0,
    "45",
    "upper end of the gimbal travel"
);
rule!(
    CURVE_POINTS,
    "static_errors.curve_points",
    "",
    2.0,
    100_001.0,
    "901",
    "samples of the error-vs-angle curves",
    whole
);

/// Every rule of the encoder document.
pub const RULES: &[&FieldRule] = &[
    &SEED,
    &READINGS,
    &HISTOGRAM_SAMPLES,
    &ANGLE_DEG,
    &CHANNEL_SPEED,
    &PHASE_SWEEP_POINTS,
    &READINGS_PER_PHASE,
    &CLOCK_HZ,
    &COUNTS_PER_CLOCK,
    &EXC_NUM,
    &EXC_DEN,
    &CYCLES,
    &BITS,
    &CLOCK_LEAD,
    &FE_JITTER,
    &VCO_JITTER,
    &VCO_CORR,
    &PLL_CORR,
    &QUIET_FACTOR,
    &CRYSTAL_JITTER,
    &MULTI_SPEED,
    &AS_FOUND_QUAD,
    &QUAD,
    &GAIN_UNBALANCE,
    &RIPPLE,
    &RIPPLE_PHASE,
    &IND_COARSE,
    &IND_COARSE_PHASE,
    &IND_FINE,
    &ELEC_ZERO,
    &TRAVEL_MIN,
    &TRAVEL_MAX,
    &CURVE_POINTS,
];

/// The `counter` section.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct CounterInput {
    /// Clock frequency, Hz.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub clock_hz: Option<f64>,
    /// Count pulses per clock period.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub counts_per_clock_period: Option<f64>,
    /// Excitation-to-clock ratio numerator.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub excitation_numerator: Option<f64>,
    /// Excitation-to-clock ratio denominator.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub excitation_denominator: Option<f64>,
    /// Excitation cycles per reading.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub cycles_per_reading: Option<f64>,
    /// Word length, bits.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub bits: Option<f64>,
    /// Lead of the first count pulse, LSB.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub clock_lead_lsb: Option<f64>,
    /// Count pulses (`true`, default) or sum exact gate widths (`false`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub quantized: Option<bool>,
}

/// The `noise` section.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct NoiseInput {
    /// Front-end (AM→PM) lag-edge jitter, ns rms.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub front_end_jitter_rms_ns: Option<f64>,
    /// VCO period jitter, ns rms.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub vco_period_jitter_rms_ns: Option<f64>,
    /// Correlation of successive VCO period deviations.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub vco_period_correlation: Option<f64>,
    /// Phase-lock loop correction per cycle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub pll_correction_per_cycle: Option<f64>,
    /// Front-end jitter divisor of the quiet-amplifier fix.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub quiet_amplifier_factor: Option<f64>,
    /// VCO period jitter with a crystal VCO, ns rms.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub crystal_vco_period_jitter_rms_ns: Option<f64>,
}

/// The `static_errors` section.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct StaticInput {
    /// Fine-channel speed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub multi_speed: Option<f64>,
    /// As-found coarse quadrature error, deg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub as_found_quadrature_error_deg: Option<f64>,
    /// Residual quadrature error, deg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub quadrature_error_deg: Option<f64>,
    /// Residual gain unbalance, percent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub gain_unbalance_percent: Option<f64>,
    /// Coupling ripple peak-to-peak, deg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub coupling_ripple_p_p_deg: Option<f64>,
    /// Coupling phase, deg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub coupling_phase_deg: Option<f64>,
    /// Coarse Inductosyn error amplitude, deg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub inductosyn_coarse_error_deg: Option<f64>,
    /// Coarse Inductosyn error phase, deg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub inductosyn_coarse_error_phase_deg: Option<f64>,
    /// Fine Inductosyn error amplitude, arcsec.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub inductosyn_fine_error_arcsec: Option<f64>,
    /// Coarse electrical zero, deg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub electrical_zero_deg: Option<f64>,
    /// Travel lower end, deg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub travel_min_deg: Option<f64>,
    /// Travel upper end, deg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub travel_max_deg: Option<f64>,
    /// Curve samples.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub curve_points: Option<f64>,
}

/// The encoder document as written (all optional).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct EncoderInput {
    /// Seed of the random streams.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub seed: Option<f64>,
    /// Readings per configuration.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub readings: Option<f64>,
    /// Readings per histogram batch.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub histogram_samples: Option<f64>,
    /// Gimbal angle of the readings, deg.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub angle_deg: Option<f64>,
    /// Channel speed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub channel_speed: Option<f64>,
    /// Phases of the noise-vs-phase sweep.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub phase_sweep_points: Option<f64>,
    /// Readings per phase of the sweep.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub readings_per_phase: Option<f64>,
    /// The phase counter.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub counter: Option<CounterInput>,
    /// The noise sources.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub noise: Option<NoiseInput>,
    /// The static errors.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub static_errors: Option<StaticInput>,
}

/// The as-built noise sources and the parameters of the fixes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct NoiseSettings {
    /// The as-built noise.
    pub as_built: NoiseModel,
    /// Front-end jitter divisor of the quiet-amplifier fix.
    pub quiet_amplifier_factor: f64,
    /// VCO period jitter with a crystal VCO, ns rms.
    pub crystal_vco_period_jitter_rms_ns: f64,
}

/// A validated encoder configuration with every default applied.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct EncoderConfig {
    /// Seed of the random streams.
    pub seed: u64,
    /// Readings per configuration.
    pub readings: usize,
    /// Readings per histogram batch.
    pub histogram_samples: usize,
    /// Gimbal angle of the readings, deg.
    pub angle_deg: f64,
    /// Channel speed.
    pub channel_speed: u32,
    /// Phases of the noise-vs-phase sweep.
    pub phase_sweep_points: usize,
    /// Readings per phase of the sweep.
    pub readings_per_phase: usize,
    /// The phase counter.
    pub counter: CounterTiming,
    /// The noise sources.
    pub noise: NoiseSettings,
    /// The static errors.
    pub static_errors: StaticErrorModel,
}

impl Default for EncoderConfig {
    fn default() -> Self {
        match EncoderInput::default().resolve() {
            Ok(c) => c,
            // The defaults are valid (tested); this arm is unreachable in practice.
            Err(e) => unreachable!("default encoder configuration invalid: {e}"),
        }
    }
}

/// The counter section, resolved (defaults: report §2.2); errors are pushed to `e`.
fn resolve_counter(c: &CounterInput, e: &mut Vec<ScenarioError>) -> CounterTiming {
    CounterTiming {
        clock_hz: check_or_default(&CLOCK_HZ, c.clock_hz, 2.8e6, e),
        counts_per_clock_period: check_or_default(
            &COUNTS_PER_CLOCK,
            c.counts_per_clock_period,
            4.0,
            e,
        ) as u32,
        excitation_numerator: check_or_default(&EXC_NUM, c.excitation_numerator, 15.0, e) as u32,
        excitation_denominator: check_or_default(&EXC_DEN, c.excitation_denominator, 4096.0, e)
            as u32,
        cycles_per_reading: check_or_default(&CYCLES, c.cycles_per_reading, 15.0, e) as u32,
        bits: check_or_default(&BITS, c.bits, 14.0, e) as u32,
        clock_lead_lsb: check_or_default(&CLOCK_LEAD, c.clock_lead_lsb, 0.5, e),
        quantized: c.quantized.unwrap_or(true),
    }
}

/// The noise section, resolved (defaults fitted to the report's figures); errors are pushed to
/// `e`.
fn resolve_noise(n: &NoiseInput, e: &mut Vec<ScenarioError>) -> NoiseSettings {
    let as_built = NoiseModel {
        front_end_jitter_rms_ns: check_or_default(&FE_JITTER, n.front_end_jitter_rms_ns, 75.0, e),
        vco_period_jitter_rms_ns: check_or_default(
            &VCO_JITTER,
            n.vco_period_jitter_rms_ns,
            25.0,
            e,
        ),
        vco_period_correlation: check_or_default(&VCO_CORR, n.vco_period_correlation, 0.97, e),
        pll_correction_per_cycle: check_or_default(&PLL_CORR, n.pll_correction_per_cycle, 0.01, e),
    };
    NoiseSettings {
        as_built,
        quiet_amplifier_factor: check_or_default(&QUIET_FACTOR, n.quiet_amplifier_factor, 5.0, e),
        crystal_vco_period_jitter_rms_ns: check_or_default(
            &CRYSTAL_JITTER,
            n.crystal_vco_period_jitter_rms_ns,
            0.0,
            e,
        ),
    }
}

/// The static-error section, resolved (defaults fitted to Figs. 2-2, 2-3); errors are pushed to
/// `e`.
fn resolve_static_errors(s: &StaticInput, e: &mut Vec<ScenarioError>) -> StaticErrorModel {
    StaticErrorModel {
        multi_speed: check_or_default(&MULTI_SPEED, s.multi_speed, 256.0, e) as u32,
        as_found_quadrature_error_deg: check_or_default(
            &AS_FOUND_QUAD,
            s.as_found_quadrature_error_deg,
            4.0,
            e,
        ),
        quadrature_error_deg: check_or_default(&QUAD, s.quadrature_error_deg, 0.0, e),
        gain_unbalance_percent: check_or_default(
            &GAIN_UNBALANCE,
            s.gain_unbalance_percent,
            -0.35,
            e,
        ),
        coupling_ripple_p_p_deg: check_or_default(&RIPPLE, s.coupling_ripple_p_p_deg, 0.1, e),
        coupling_phase_deg: check_or_default(&RIPPLE_PHASE, s.coupling_phase_deg, 0.0, e),
        inductosyn_coarse_error_deg: check_or_default(
            &IND_COARSE,
            s.inductosyn_coarse_error_deg,
            0.2125,
            e,
        ),
        inductosyn_coarse_error_phase_deg: check_or_default(
            &IND_COARSE_PHASE,
            s.inductosyn_coarse_error_phase_deg,
            0.0,
            e,
        ),
        inductosyn_fine_error_arcsec: check_or_default(
            &IND_FINE,
            s.inductosyn_fine_error_arcsec,
            1.0,
            e,
        ),
        electrical_zero_deg: check_or_default(&ELEC_ZERO, s.electrical_zero_deg, 0.0, e),
        travel_min_deg: check_or_default(&TRAVEL_MIN, s.travel_min_deg, -45.0, e),
        travel_max_deg: check_or_default(&TRAVEL_MAX, s.travel_max_deg, 45.0, e),
        curve_points: check_or_default(&CURVE_POINTS, s.curve_points, 901.0, e) as u32,
    }
}

impl EncoderInput {
    /// Parses the document; syntax errors, wrong types and unknown fields name the field.
    pub fn from_json(text: &str) -> Result<EncoderInput, ValidationErrors> {
        if text.len() > MAX_ENCODER_BYTES {
            return Err(ScenarioError::new(
                "(document)",
                format!("{} bytes", text.len()),
                format!("at most {MAX_ENCODER_BYTES} bytes"),
                "document too large",
            )
            .into());
        }
        let trimmed = text.trim_start();
        if trimmed.is_empty() {
            return Ok(EncoderInput::default());
        }
        if !trimmed.starts_with('{') {
            // serde would also accept a JSON array as a struct; only an object is a document.
            let head: String = trimmed.chars().take(20).collect();
            return Err(ScenarioError::new(
                "(document)",
                head,
                "one JSON object",
                "not a JSON object",
            )
            .into());
        }
        let mut de = serde_json::Deserializer::from_str(text);
        let input: EncoderInput =
            serde_path_to_error::deserialize(&mut de).map_err(crate::rules::path_error)?;
        de.end()
            .map_err(|e| ScenarioError::new("(document)", "", "one JSON object", e.to_string()))?;
        Ok(input)
    }

    /// Applies the defaults and checks every field and cross-field rule; returns every error.
    pub fn resolve(&self) -> Result<EncoderConfig, ValidationErrors> {
        let mut e = Vec::new();
        let c = self.counter.clone().unwrap_or_default();
        let n = self.noise.clone().unwrap_or_default();
        let s = self.static_errors.clone().unwrap_or_default();

        let seed = check_or_default(&SEED, self.seed, DEFAULT_SEED as f64, &mut e);
        let readings = check_or_default(&READINGS, self.readings, 20_000.0, &mut e);
        let hist = check_or_default(&HISTOGRAM_SAMPLES, self.histogram_samples, 100.0, &mut e);
        let angle_deg = check_or_default(&ANGLE_DEG, self.angle_deg, 10.0, &mut e);
        let channel_speed = check_or_default(&CHANNEL_SPEED, self.channel_speed, 256.0, &mut e);
        let sweep = check_or_default(&PHASE_SWEEP_POINTS, self.phase_sweep_points, 31.0, &mut e);
        let per_phase =
            check_or_default(&READINGS_PER_PHASE, self.readings_per_phase, 2000.0, &mut e);

        let counter = resolve_counter(&c, &mut e);
        let noise = resolve_noise(&n, &mut e);
        let static_errors = resolve_static_errors(&s, &mut e);

        // Cross-field rules (only meaningful when the fields themselves were valid).
        if e.is_empty() {
            if counter.excitation_numerator >= counter.excitation_denominator {
                e.push(ScenarioError::new(
                    "counter.excitation_numerator",
                    json_number(f64::from(counter.excitation_numerator)),
                    format!(
                        "< counter.excitation_denominator ({})",
                        counter.excitation_denominator
                    ),
                    "excitation not below the clock",
                ));
            } else {
                let (a, b) = counter.pulses_per_cycle_fraction();
                let cycles = u64::from(counter.cycles_per_reading);
                let want = 1u64 << counter.bits;
                let whole_rev = (cycles * a) % b == 0;
                if !whole_rev || cycles * a / b != want {
                    e.push(ScenarioError::new(
                        "counter.bits",
                        json_number(f64::from(counter.bits)),
                        format!(
                            "log2 of counts per electrical revolution = cycles_per_reading × counts_per_clock_period × excitation_denominator / excitation_numerator = {} (must be 2^bits = {want})",
                            json_number(counter.counts_per_revolution())
                        ),
                        "counts per revolution do not fill the word",
                    ));
                }
            }
            if hist > readings {
                e.push(ScenarioError::new(
                    "histogram_samples",
                    json_number(hist),
                    format!("≤ readings ({})", json_number(readings)),
                    "batch larger than the run",
                ));
            }
            let cycles = f64::from(counter.cycles_per_reading);
            if readings * cycles > MAX_CYCLES_PER_RUN {
                e.push(ScenarioError::new(
                    "readings",
                    json_number(readings),
                    format!(
                        "readings × counter.cycles_per_reading ≤ {}",
                        json_number(MAX_CYCLES_PER_RUN)
                    ),
                    "too much work",
                ));
            }
            if sweep * per_phase * cycles > MAX_CYCLES_PER_RUN {
                e.push(ScenarioError::new(
                    "readings_per_phase",
                    json_number(per_phase),
                    format!(
                        "phase_sweep_points × readings_per_phase × counter.cycles_per_reading ≤ {}",
                        json_number(MAX_CYCLES_PER_RUN)
                    ),
                    "too much work",
                ));
            }
            if static_errors.travel_min_deg >= static_errors.travel_max_deg {
                e.push(ScenarioError::new(
                    "static_errors.travel_min_deg",
                    json_number(static_errors.travel_min_deg),
                    format!(
                        "< static_errors.travel_max_deg ({})",
                        json_number(static_errors.travel_max_deg)
                    ),
                    "empty travel",
                ));
            }
        }
        if !e.is_empty() {
            return Err(ValidationErrors(e));
        }
        Ok(EncoderConfig {
            seed: seed as u64,
            readings: readings as usize,
            histogram_samples: hist as usize,
            angle_deg,
            channel_speed: channel_speed as u32,
            phase_sweep_points: sweep as usize,
            readings_per_phase: per_phase as usize,
            counter,
            noise,
            static_errors,
        })
    }
}
