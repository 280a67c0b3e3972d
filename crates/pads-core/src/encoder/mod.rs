//! The gimbal angle encoder readout simulator (spec §8, report §2.2).
//!
//! The tracker's gimbal angle is read by an Inductosyn with a single-speed (coarse) and a
//! 256-speed (fine) channel. Each channel's sin/cos amplitudes are turned into the phase of a
//! ≈ 10 kHz sinusoid (amplitude-to-phase converter), zero-crossing detectors square the lead
//! (reference) and lag (signal) waves, and a counter counts clock pulses between the two edges,
//! summed over 15 excitation cycles. This module simulates that process edge by edge and pulse by
//! pulse ([`counter`]), the static errors of the two-speed readout ([`statics`]), and the
//! statistics the report shows ([`stats`]): the histogram of repeated readings at one angle
//! (report Fig. 2-4), its standard deviation and 100-sample peak-to-peak, the error-vs-angle
//! curves (Figs. 2-2, 2-3), for the five hardware configurations the report discusses
//! ([`Variant`]).
//!
//! Units: readings and noise in **counts** (one LSB = 2⁻¹⁴ of an electrical revolution);
//! mechanical arcsec on a channel of speed S = counts × 1 296 000″ / (S · 2¹⁴) (0.309″ at 256).
//! Times in ns at the API, in count-pulse periods inside the counter. Angles: gimbal angle in
//! degrees, as elsewhere in pads (spec §2); the electrical angle of a speed-S channel is
//! S × gimbal angle.
//!
//! # The report's figures, and the interpretation taken
//!
//! The report (§2.2, text after Fig. 2-5) says: 2¹⁴ resolution with a ≈ 10 kHz excitation and
//! a 2.8 MHz clock, by measuring over 15 cycles; excitation 15/2048 of the clock; 273 1/15
//! clock pulses per cycle, "leading to the 1/15 precession" (Fig. 2-6). These do not agree:
//! 15/2048 × 2.8 MHz = 20.5 kHz (2048/15 = 136 8/15 pulses per cycle), and
//! 15 × 273 1/15 = 4096 = 2¹², not 2¹⁴. The reading adopted keeps every printed figure but one:
//!
//! - **Excitation = 15/4096 of the clock** = 10 253.9 Hz ≈ 10 kHz, i.e. 273 1/15 clock periods
//!   per cycle as printed. The printed 15/2048 is read as the VCO frequency (twice the
//!   excitation, halved to a symmetric square wave) — or a misprint.
//! - **Four count pulses per clock period** (`counter.counts_per_clock_period` = 4: e.g. both
//!   edges of two quadrature phases of the 2.8 MHz clock, an 11.2 MHz count rate), so a cycle
//!   holds 1092 4/15 count pulses, they precess by 4/15 of a count pulse (= 1/15 of a clock
//!   period, as printed) per cycle, and 15 cycles make 15 × 1092 4/15 = 16 384 = 2¹⁴ counts per
//!   electrical revolution with a vernier step of exactly one count. This is the simplest
//!   reading that keeps 14 bits, 15 cycles, 2.8 MHz and ≈ 10 kHz together (the alternatives —
//!   60 cycles, an 11.2 MHz clock, a 2.6 kHz excitation — each drop a printed figure); it is
//!   an interpretation, not a printed fact. `counts_per_clock_period = 1, bits = 12` is the
//!   literal 12-bit reading of Fig. 2-6.
//!
//! Every one of these is a parameter; the cross-field rule `cycles × m × den / num = 2^bits`
//! keeps a chosen set consistent.
//!
//! # Noise sources
//!
//! - **Front end** (report p. 2-8): AM noise of the high-gain µA715 chain becomes phase noise at
//!   the zero-crossing detectors; a scope showed "200 to 300 ns of phase jitter of the logic
//!   transitions of the lag signal with respect to the lead". Modelled as white Gaussian
//!   jitter of the lag edge, independent from cycle to cycle, rms
//!   `noise.front_end_jitter_rms_ns`.
//! - **VCO** (text after Fig. 2-5): the phase-lock loop that makes the ×15 has "considerable
//!   short-term phase jitter", which slides the whole gate against the clock. Modelled as
//!   period deviations with AR(1) correlation `ρ` and rms `σ_τ`, and a loop that removes a
//!   fraction `κ` of the phase error per cycle (see [`counter`]). The report's mechanism — a
//!   gate that "could sweep along at just the proper rate to gather up 15 clock pulses. At other
//!   times, it might intersect none" — needs the gate to move coherently over a reading, i.e.
//!   correlated period deviations; white jitter only randomises each cycle.
//!
//! Configurations ([`Variant`]): as built; passive phase shifter (front-end jitter 0); quiet
//! amplifiers (front-end jitter ÷ `noise.quiet_amplifier_factor` = 5, report p. 2-14); crystal
//! VCO (period jitter `noise.crystal_vco_period_jitter_rms_ns` = 0: "eliminated"); both fixes.
//! All are run on common random numbers (separate streams per source, same seed).
//!
//! # Defaults, sources and calibration
//!
//! | parameter | default | source |
//! |---|---|---|
//! | clock | 2.8 MHz | report |
//! | count pulses per clock period | 4 | interpretation (above) |
//! | excitation ratio | 15/4096 | report's 273 1/15 (15/2048 read as the VCO) |
//! | cycles per reading, bits | 15, 14 | report |
//! | clock lead | 0.5 LSB | design assumption: noise-free reading rounds to nearest |
//! | front-end jitter | 75 ns rms | **fitted**: as-built 100-sample p-p ≈ 18 counts, the middle of the report's 16–20 (±8–10 quanta) |
//! | VCO period jitter σ_τ | 25 ns rms | **set** at the precession rate (1/15 of a 2.8 MHz period = 23.8 ns per cycle), so that a gate sweeping with the clock is a 1σ event; constrained, not fitted: 10–35 ns give the passive shifter's 16 levels with a sharp peak (excess kurtosis > 1); 5 ns gives 8 levels, 40 ns a broader peak (kurtosis 0.7) |
//! | VCO correlation ρ | 0.97 (≈ 33 cycles, 3 ms) | assumed; ρ ≳ 0.95 is needed for the 16-level sharp-peaked shape (0.9: kurtosis 0.65; ρ = 0: a binomial of 13 levels, no sharp peak) |
//! | PLL correction κ | 0.01 per cycle (≈ 16 Hz loop) | assumed; κ = 0.001–0.03 changes the passive 100-sample p-p by < 0.6 count, the as-built by < 0.3 |
//! | quiet-amplifier factor, crystal jitter | 5, 0 | report |
//! | angle | 10° (256-speed electrical 40°) | generic: the gate is 0.36 of a pulse past a whole pulse |
//! | readings, histogram batch | 20 000, 100 | report's 100-sample histogram (Fig. 2-4) |
//! | seed | 1974 | — |
//!
//! Static errors ([`statics`]): the as-found quadrature error (4°, fitted to "in excess of 2°
//! p-p over 90°"), the residual gain unbalance (−0.35 %) and coarse Inductosyn error (0.2125°
//! once per revolution; together fitted to 0.5° p-p, Fig. 2-3), the ripple (0.1° p-p, report),
//! the fine Inductosyn error (±1″, assumed).
//!
//! # What the defaults give (20 000 readings, seed 1974) and what is a real check
//!
//! | configuration | std, counts | 100-sample p-p | report |
//! |---|---|---|---|
//! | as built | 3.64 | 18.1 (±9.1 quanta, ±2.80″) | 16–20, ±8–10 quanta, ±2.5–3″ — *fitted* |
//! | passive phase shifter | 1.79 | 10.7; **16 levels** over the run, excess kurtosis 1.8 | "width of 16 quanta, relatively sharp-peaked" — *structural*: 0…15 extra pulses |
//! | quiet amplifiers | 1.85 | 9.8 | — |
//! | crystal VCO | 3.43 | 17.1 | — |
//! | both fixes | 1.19 | 5.7 (±2.9 quanta, 0.37″ rms) | ±1.4 quanta, explicitly ignoring quantisation effects |
//! | both fixes, ideal phase meter | 0.65 | 3.3 (±1.6 quanta) | ±1.4 — *predicted*, agrees |
//!
//! Real checks (not fitted): the passive shifter's 16-level, sharp-peaked distribution against
//! the as-built broad one (Fig. 2-5's description); the fitted 75 ns against the scope's
//! 200–300 ns (±1.3σ to ±2σ: a plausible visible band); the ±1.4-quanta estimate, reproduced
//! by the unquantised meter. Findings the report could not make:
//! - Counting the pulses, both fixes give ±2.9 quanta, not ±1.4: with 15 ns of jitter per edge
//!   (0.17 of a count pulse), each cycle's count is still whole, and the few edges lying near a
//!   pulse flip by a whole pulse; the variance grows like the jitter, not its square (the
//!   "non-linear sampling effects" the report set aside).
//! - The noise sources do not add in quadrature: both act through the same counter, the
//!   front end already randomises the closing edges, and the VCO's share is bounded by the
//!   vernier (at most N + 1 levels). With the fitted front end, the front end dominates; the
//!   crystal VCO alone buys little (18 → 17 counts p-p), quiet amplifiers alone most
//!   (18 → 10).
//! - The VCO share depends on where the gate ends within a pulse (zero at a whole number of
//!   pulses, largest half-way): `phase_sweep` of each [`ConfigurationResult`].
//!
//! # Links
//!
//! Error budget (report Table 3-3, readout electronics "Noise-Quantization"):
//! [`noise_quantization_1sigma_arcsec`] gives the 1σ error of one reading (noise and
//! quantisation, averaged over the gate phase, i.e. a random angle) in arcsec on the fine
//! channel for a configuration. Page and CLI: [`run_json`] returns an [`EncoderResult`]
//! (histograms with bin centres in counts and arcsec, the configuration comparison, the
//! noise-vs-phase sweeps, the error-vs-angle curves and the [`ReportCheck`] table), all
//! serde-serialisable.

pub mod config;
pub mod counter;
pub mod statics;
pub mod stats;

pub use config::{EncoderConfig, EncoderInput, RULES};
pub use counter::{CounterTiming, GateEdges, NoiseModel, PhaseCounter};
pub use statics::{StaticCurve, StaticErrorModel, StaticSample, StaticState};
pub use stats::{HistogramBin, NoiseSummary};

use crate::error::ValidationErrors;
use serde::{Deserialize, Serialize};

/// Arcseconds in a revolution.
use crate::units::ARCSEC_PER_REV;

/// The hardware configurations the report compares (report §2.2, pp. 2-8 and 2-13).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "EncoderConfigurationName"))]
#[serde(rename_all = "snake_case")]
pub enum Variant {
    /// The breadboard as built: front-end (AM→PM) jitter and VCO jitter.
    AsBuilt,
    /// The report's passive RC phase shifter in place of the analog chain: no front-end jitter.
    PassivePhaseShifter,
    /// Quieter amplifiers: front-end jitter divided by `noise.quiet_amplifier_factor` (5).
    QuietAmplifiers,
    /// A crystal VCO: period jitter `noise.crystal_vco_period_jitter_rms_ns` (0).
    CrystalVco,
    /// Both fixes.
    BothFixes,
}

impl Variant {
    /// All configurations, in the report's order.
    pub const ALL: [Variant; 5] = [
        Self::AsBuilt,
        Self::PassivePhaseShifter,
        Self::QuietAmplifiers,
        Self::CrystalVco,
        Self::BothFixes,
    ];

    /// The configuration's name in results.
    pub fn name(self) -> &'static str {
        match self {
            Self::AsBuilt => "as_built",
            Self::PassivePhaseShifter => "passive_phase_shifter",
            Self::QuietAmplifiers => "quiet_amplifiers",
            Self::CrystalVco => "crystal_vco",
            Self::BothFixes => "both_fixes",
        }
    }

    /// A one-line description.
    pub fn description(self) -> &'static str {
        match self {
            Self::AsBuilt => "breadboard as built: front-end AM→PM jitter and VCO jitter",
            Self::PassivePhaseShifter => {
                "passive RC phase shifter: no front-end jitter, VCO jitter"
            }
            Self::QuietAmplifiers => "quiet amplifiers: front-end jitter ÷ factor, VCO jitter",
            Self::CrystalVco => "crystal VCO: front-end jitter, no VCO jitter",
            Self::BothFixes => "quiet amplifiers and crystal VCO",
        }
    }

    /// The noise sources of this configuration.
    pub fn noise(self, config: &EncoderConfig) -> NoiseModel {
        let n = &config.noise;
        let mut m = n.as_built;
        let quiet = matches!(self, Self::QuietAmplifiers | Self::BothFixes);
        let crystal = matches!(self, Self::CrystalVco | Self::BothFixes);
        if self == Self::PassivePhaseShifter {
            m.front_end_jitter_rms_ns = 0.0;
        }
        if quiet {
            m.front_end_jitter_rms_ns /= n.quiet_amplifier_factor;
        }
        if crystal {
            m.vco_period_jitter_rms_ns = n.crystal_vco_period_jitter_rms_ns;
        }
        m
    }
}

/// Derived timing figures of the counter.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TimingSummary {
    /// Excitation frequency, Hz.
    pub excitation_hz: f64,
    /// Clock periods per excitation cycle (report: 273 1/15).
    pub clock_periods_per_cycle: f64,
    /// Count pulses per excitation cycle.
    pub pulses_per_cycle: f64,
    /// Count-pulse period, ns.
    pub count_pulse_period_ns: f64,
    /// Precession of the count pulses per cycle, pulses.
    pub precession_pulses: f64,
    /// Counts per electrical revolution.
    pub counts_per_revolution: f64,
    /// Step of the noise-free reading, counts.
    pub vernier_quantum_counts: u64,
    /// One count as gate time per cycle, ns.
    pub lsb_ns: f64,
    /// One count in mechanical arcsec on the channel read.
    pub lsb_arcsec: f64,
    /// One count in mechanical arcsec on the fine (multi-speed) channel (report: 0.309″).
    pub lsb_arcsec_fine: f64,
    /// Readings per second (back to back).
    pub reading_rate_hz: f64,
}

/// Where the repeated readings are taken.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct FixedAngle {
    /// Gimbal angle, deg.
    pub angle_deg: f64,
    /// Speed of the channel read.
    pub channel_speed: u32,
    /// Electrical phase on that channel, deg in [0, 360).
    pub electrical_phase_deg: f64,
    /// The same in counts (exact, unquantised).
    pub phase_counts: f64,
    /// Gate width per cycle, count pulses.
    pub gate_width_pulses: f64,
    /// Fractional part of the gate width: where the VCO mechanism is strongest (½) or absent (0).
    pub gate_fraction_of_pulse: f64,
    /// The noise-free reading, counts.
    pub ideal_reading_counts: f64,
}

/// Noise at one gate phase of the noise-vs-phase sweep.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PhasePoint {
    /// Fractional gate width, pulses, in [0, 1].
    pub gate_fraction_of_pulse: f64,
    /// Phase, counts.
    pub phase_counts: f64,
    /// Standard deviation, counts.
    pub std_counts: f64,
    /// Mean offset from the exact phase, counts.
    pub mean_offset_counts: f64,
    /// Mean batch peak-to-peak, counts.
    pub peak_to_peak_counts: f64,
}

/// The noise of one configuration.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "EncoderConfigurationResult"))]
pub struct ConfigurationResult {
    /// `as_built`, `passive_phase_shifter`, `quiet_amplifiers`, `crystal_vco`, `both_fixes`.
    pub name: String,
    /// What the configuration is.
    pub description: String,
    /// Its noise sources.
    pub noise: NoiseModel,
    /// Standard deviation at the fixed angle, counts.
    pub std_counts: f64,
    /// Mean batch (100-sample) peak-to-peak at the fixed angle, counts.
    pub peak_to_peak_counts: f64,
    /// Half the peak-to-peak, counts (the report's "±" figures).
    pub half_width_counts: f64,
    /// Standard deviation in mechanical arcsec on the channel read.
    pub std_arcsec: f64,
    /// Half-width in mechanical arcsec on the channel read.
    pub half_width_arcsec: f64,
    /// Full statistics at the fixed angle.
    pub summary: NoiseSummary,
    /// Histogram of all readings at the fixed angle.
    pub histogram: Vec<HistogramBin>,
    /// Histogram of the first batch only (as the report's Fig. 2-4: 100 samples).
    pub first_batch_histogram: Vec<HistogramBin>,
    /// rms VCO phase error over the run (the jitter a scope on the excitation would show), ns.
    pub vco_phase_rms_ns: f64,
    /// Noise over one count-pulse period of gate phase.
    pub phase_sweep: Vec<PhasePoint>,
    /// Standard deviation averaged (rms) over the gate phase, counts: the noise at a random angle.
    pub phase_averaged_std_counts: f64,
    /// rms reading error over the gate phase (noise and quantisation), counts.
    pub phase_averaged_rms_error_counts: f64,
    /// `phase_averaged_rms_error_counts` in arcsec on the fine channel: the budget figure.
    pub noise_quantization_1sigma_arcsec: f64,
}

/// How one of the report's figures compares with the simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "EncoderReportCheck"))]
pub struct ReportCheck {
    /// What is compared.
    pub quantity: String,
    /// The report's figure, as printed.
    pub report: String,
    /// The simulated value, as text with units.
    pub simulated: String,
    /// `fitted` (a parameter was chosen to match it), `predicted` (not used in any fit), or
    /// `structural` (follows from the counter's design, no noise parameter involved).
    pub basis: String,
    /// Whether the simulated value is within the stated tolerance of the report's figure;
    /// `None` where the report prints no figure to compare with.
    pub agrees: Option<bool>,
    /// The tolerance and how the comparison is made.
    pub comparison: String,
}

/// Everything the simulator computes for one configuration document.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct EncoderResult {
    /// The resolved inputs.
    pub config: EncoderConfig,
    /// Derived counter timing.
    pub timing: TimingSummary,
    /// The fixed angle of the repeated readings.
    pub fixed_angle: FixedAngle,
    /// One result per configuration, in [`Variant::ALL`] order.
    pub configurations: Vec<ConfigurationResult>,
    /// Error-vs-angle curves: as found, capacitor fixed, shielded.
    pub static_errors: Vec<StaticCurve>,
    /// Both fixes with an ideal, unquantised phase meter (the assumption behind the report's
    /// ±1.4-quanta estimate), at the fixed angle.
    pub both_fixes_unquantized: NoiseSummary,
    /// The report's figures against the simulation.
    pub report_checks: Vec<ReportCheck>,
}

/// Parses, validates and simulates a document (`{}` or empty = the defaults).
pub fn run_json(text: &str) -> Result<EncoderResult, ValidationErrors> {
    let config = EncoderInput::from_json(text)?.resolve()?;
    Ok(simulate(&config))
}

/// Derived timing of `config`.
pub fn timing_summary(config: &EncoderConfig) -> TimingSummary {
    let t = &config.counter;
    let cpr = t.counts_per_revolution();
    TimingSummary {
        excitation_hz: t.excitation_hz(),
        clock_periods_per_cycle: t.clock_periods_per_cycle(),
        pulses_per_cycle: t.pulses_per_cycle(),
        count_pulse_period_ns: t.pulse_period_ns(),
        precession_pulses: t.precession_pulses(),
        counts_per_revolution: cpr,
        vernier_quantum_counts: t.vernier_quantum_counts().unwrap_or(0),
        lsb_ns: t.lsb_ns(),
        lsb_arcsec: ARCSEC_PER_REV / (cpr * f64::from(config.channel_speed)),
        lsb_arcsec_fine: ARCSEC_PER_REV / (cpr * f64::from(config.static_errors.multi_speed)),
        reading_rate_hz: t.excitation_hz() / f64::from(t.cycles_per_reading),
    }
}

/// The fixed angle's electrical phase and gate.
pub fn fixed_angle(config: &EncoderConfig) -> FixedAngle {
    let t = &config.counter;
    let cpr = t.counts_per_revolution();
    let phase_rev = (f64::from(config.channel_speed) * config.angle_deg / 360.0).rem_euclid(1.0);
    let x = phase_rev * cpr;
    let w = phase_rev * t.pulses_per_cycle();
    FixedAngle {
        angle_deg: config.angle_deg,
        channel_speed: config.channel_speed,
        electrical_phase_deg: phase_rev * 360.0,
        phase_counts: x,
        gate_width_pulses: w,
        gate_fraction_of_pulse: w.fract(),
        ideal_reading_counts: t.ideal_reading(x).unwrap_or(f64::NAN).rem_euclid(cpr),
    }
}

/// `n` back-to-back readings of electrical phase `phase_rev` and the rms VCO phase over them.
fn readings(counter: &mut PhaseCounter, phase_rev: f64, n: usize) -> (Vec<f64>, f64) {
    let mut v = Vec::with_capacity(n);
    let mut phi2 = 0.0;
    for _ in 0..n {
        v.push(counter.read(phase_rev));
        phi2 += counter.vco_phase_ns().powi(2);
    }
    (v, (phi2 / n.max(1) as f64).sqrt())
}

/// The noise-vs-phase sweep of one configuration: `phase_sweep_points` gate widths at the
/// midpoints `(j + ½)/points` of one count-pulse period, starting at the pulse boundary below
/// the fixed angle's phase. One pulse is `N` counts, so when `points` and `N` have no common
/// factor (31 and 15) the points also fall on a uniform grid of sub-count phases, and averages
/// over the sweep include the quantisation error without bias.
fn phase_sweep(config: &EncoderConfig, noise: NoiseModel) -> Vec<PhasePoint> {
    let t = config.counter;
    let cpr = t.counts_per_revolution();
    let n_cycles = f64::from(t.cycles_per_reading);
    let x0 = fixed_angle(config).phase_counts;
    let base = (x0 / n_cycles).floor() * n_cycles;
    let mut counter = PhaseCounter::new(t, noise, config.seed);
    let points = config.phase_sweep_points.max(1);
    (0..points)
        .map(|j| {
            let f = (j as f64 + 0.5) / points as f64;
            let x = base + f * n_cycles;
            let (r, _) = readings(&mut counter, x / cpr, config.readings_per_phase);
            let o = stats::offsets(&r, x, cpr);
            let s = stats::summarize(&o, config.histogram_samples);
            PhasePoint {
                gate_fraction_of_pulse: f,
                phase_counts: x,
                std_counts: s.std_counts,
                mean_offset_counts: s.mean_offset_counts,
                peak_to_peak_counts: s.peak_to_peak_counts,
            }
        })
        .collect()
}

/// rms over the sweep of the standard deviation, and of the total error (noise and bias).
fn phase_averages(points: &[PhasePoint]) -> (f64, f64) {
    let n = points.len().max(1) as f64;
    let var = points.iter().map(|q| q.std_counts.powi(2)).sum::<f64>() / n;
    let bias2 = points
        .iter()
        .map(|q| q.mean_offset_counts.powi(2))
        .sum::<f64>()
        / n;
    (var.sqrt(), (var + bias2).sqrt())
}

/// Simulates one configuration.
pub fn simulate_variant(config: &EncoderConfig, variant: Variant) -> ConfigurationResult {
    let t = config.counter;
    let cpr = t.counts_per_revolution();
    let timing = timing_summary(config);
    let angle = fixed_angle(config);
    let noise = variant.noise(config);
    let mut counter = PhaseCounter::new(t, noise, config.seed);
    let (r, vco_rms) = readings(&mut counter, angle.phase_counts / cpr, config.readings);
    let o = stats::offsets(&r, angle.phase_counts, cpr);
    let summary = stats::summarize(&o, config.histogram_samples);
    let histogram = stats::histogram(&o, angle.phase_counts, cpr, timing.lsb_arcsec);
    let first = &o[..config.histogram_samples.min(o.len())];
    let first_batch_histogram = stats::histogram(first, angle.phase_counts, cpr, timing.lsb_arcsec);
    let sweep = phase_sweep(config, noise);
    let (avg_std, avg_rms) = phase_averages(&sweep);
    ConfigurationResult {
        name: variant.name().into(),
        description: variant.description().into(),
        noise,
        std_counts: summary.std_counts,
        peak_to_peak_counts: summary.peak_to_peak_counts,
        half_width_counts: summary.peak_to_peak_counts / 2.0,
        std_arcsec: summary.std_counts * timing.lsb_arcsec,
        half_width_arcsec: summary.peak_to_peak_counts / 2.0 * timing.lsb_arcsec,
        summary,
        histogram,
        first_batch_histogram,
        vco_phase_rms_ns: vco_rms,
        phase_sweep: sweep,
        phase_averaged_std_counts: avg_std,
        phase_averaged_rms_error_counts: avg_rms,
        noise_quantization_1sigma_arcsec: avg_rms * timing.lsb_arcsec_fine,
    }
}

/// The encoder's 1σ readout error (noise and quantisation) in mechanical arcsec on the fine
/// (256-speed) channel for one configuration, averaged over the gate phase (i.e. over a
/// random gimbal angle). This is the figure for the error budget's "Noise-Quantization" row of
/// the readout electronics (report Table 3-3).
pub fn noise_quantization_1sigma_arcsec(config: &EncoderConfig, variant: Variant) -> f64 {
    let sweep = phase_sweep(config, variant.noise(config));
    phase_averages(&sweep).1 * timing_summary(config).lsb_arcsec_fine
}

/// [`noise_quantization_1sigma_arcsec`] of the default encoder ([`EncoderConfig::default`])
/// in configuration `variant`, computed once per configuration (a few tens of ms) and cached:
/// the figure a scenario's `tracker.encoder` adds to the along-scan noise.
pub fn default_readout_sigma_arcsec(variant: Variant) -> f64 {
    use std::sync::OnceLock;
    static CACHE: [OnceLock<f64>; 5] = [const { OnceLock::new() }; 5];
    let i = Variant::ALL.iter().position(|v| *v == variant).unwrap_or(0);
    *CACHE[i].get_or_init(|| noise_quantization_1sigma_arcsec(&EncoderConfig::default(), variant))
}

/// Statistics of one configuration at the fixed angle only (no histogram, no phase sweep).
pub fn fixed_angle_summary(config: &EncoderConfig, noise: NoiseModel) -> NoiseSummary {
    let cpr = config.counter.counts_per_revolution();
    let angle = fixed_angle(config);
    let mut counter = PhaseCounter::new(config.counter, noise, config.seed);
    let (r, _) = readings(&mut counter, angle.phase_counts / cpr, config.readings);
    stats::summarize(
        &stats::offsets(&r, angle.phase_counts, cpr),
        config.histogram_samples,
    )
}

/// Runs every configuration and the static curves.
pub fn simulate(config: &EncoderConfig) -> EncoderResult {
    let configurations: Vec<ConfigurationResult> = Variant::ALL
        .iter()
        .map(|&v| simulate_variant(config, v))
        .collect();
    let static_errors: Vec<StaticCurve> = StaticState::ALL
        .iter()
        .map(|&s| config.static_errors.curve(s))
        .collect();
    let timing = timing_summary(config);
    let mut ideal = config.clone();
    ideal.counter.quantized = false;
    let both_fixes_unquantized = fixed_angle_summary(&ideal, Variant::BothFixes.noise(config));
    let report_checks = report_checks(
        &timing,
        &configurations,
        &both_fixes_unquantized,
        &static_errors,
    );
    EncoderResult {
        config: config.clone(),
        timing,
        fixed_angle: fixed_angle(config),
        configurations,
        static_errors,
        both_fixes_unquantized,
        report_checks,
    }
}

fn check(
    quantity: &str,
    report: &str,
    simulated: String,
    basis: &str,
    agrees: Option<bool>,
    comparison: &str,
) -> ReportCheck {
    ReportCheck {
        quantity: quantity.into(),
        report: report.into(),
        simulated,
        basis: basis.into(),
        agrees,
        comparison: comparison.into(),
    }
}

/// The report's figures (§2.2) against this run. `basis` says how each default was obtained
/// (see the module documentation); with other inputs the comparison still holds, the basis
/// describes the defaults.
fn report_checks(
    timing: &TimingSummary,
    configs: &[ConfigurationResult],
    unquantized: &NoiseSummary,
    curves: &[StaticCurve],
) -> Vec<ReportCheck> {
    let by = |name: &str| configs.iter().find(|c| c.name == name);
    let curve = |name: &str| curves.iter().find(|c| c.name == name);
    let mut v = vec![
        check(
            "clock periods per excitation cycle",
            "273 1/15",
            format!("{:.6}", timing.clock_periods_per_cycle),
            "structural",
            Some((timing.clock_periods_per_cycle - (273.0 + 1.0 / 15.0)).abs() < 1e-9),
            "exact",
        ),
        check(
            "excitation frequency",
            "≈ 10 kHz",
            format!("{:.1} Hz", timing.excitation_hz),
            "structural",
            Some((timing.excitation_hz - 1.0e4).abs() <= 1.0e3),
            "within 10 %",
        ),
        check(
            "counts per electrical revolution",
            "2^14 (14 bits)",
            format!("{}", timing.counts_per_revolution),
            "structural",
            Some(timing.counts_per_revolution == 16384.0),
            "exact",
        ),
        check(
            "one count on the 256-speed channel",
            "0.309″",
            format!("{:.4}″", timing.lsb_arcsec_fine),
            "structural",
            Some((timing.lsb_arcsec_fine - 0.309).abs() < 5e-4),
            "to the printed 3 digits",
        ),
    ];
    if let (Some(p), Some(a)) = (by("passive_phase_shifter"), by("as_built")) {
        v.push(check(
            "passive phase shifter: width of the distribution",
            "16 quanta, relatively sharp-peaked (Fig. 2-5)",
            format!(
                "{} levels over {} readings ({:.1} counts p-p per {} samples), excess kurtosis {:.2}",
                p.summary.levels_spanned,
                p.summary.readings,
                p.peak_to_peak_counts,
                p.summary.batch_size,
                p.summary.excess_kurtosis
            ),
            "structural",
            Some(p.summary.levels_spanned == 16 && p.summary.excess_kurtosis > 1.0),
            "16 levels (0…15 extra pulses: N + 1 for N = 15 cycles) and excess kurtosis > 1; \
             needs VCO jitter correlated over a reading",
        ));
        v.push(check(
            "normal system: width of the distribution",
            "about 20 quanta, broader peak (Fig. 2-5); 16 counts (4 bits) p-p in the first test",
            format!(
                "{:.1} counts p-p per {} samples, excess kurtosis {:.2}",
                a.peak_to_peak_counts, a.summary.batch_size, a.summary.excess_kurtosis
            ),
            "fitted (noise.front_end_jitter_rms_ns)",
            Some(
                (15.5..=20.5).contains(&a.peak_to_peak_counts)
                    && a.summary.excess_kurtosis < p.summary.excess_kurtosis,
            ),
            "p-p within the report's 16–20, and a broader peak than the passive shifter's",
        ));
        v.push(check(
            "present noise performance",
            "±8 to 10 quanta, ±2.5 to 3″ multi-speed",
            format!(
                "±{:.1} quanta, ±{:.2}″",
                a.half_width_counts,
                a.half_width_counts * timing.lsb_arcsec_fine
            ),
            "fitted (same fit as the normal-system width)",
            Some((7.5..=10.5).contains(&a.half_width_counts)),
            "half the 100-sample p-p within ±8–10 (±0.5)",
        ));
        let s = a.noise.front_end_jitter_rms_ns;
        v.push(check(
            "front-end phase jitter seen on a scope",
            "200 to 300 ns (lag vs lead transitions)",
            format!(
                "{s:.0} ns rms: the scope's 200–300 ns is ±{:.1}σ to ±{:.1}σ",
                100.0 / s.max(1e-9),
                150.0 / s.max(1e-9)
            ),
            "predicted (consistency of the fitted jitter)",
            Some(2.0 * s <= 200.0 && 300.0 <= 6.0 * s),
            "the visible band lies between ±1σ and ±3σ of the fitted rms",
        ));
    }
    if let Some(b) = by("both_fixes") {
        v.push(check(
            "both fixes, ideal phase meter (the report's assumption)",
            "±1.4 quanta (front end ÷ 5, VCO noise eliminated)",
            format!(
                "±{:.2} quanta ({:.2} counts rms)",
                unquantized.peak_to_peak_counts / 2.0,
                unquantized.std_counts
            ),
            "predicted",
            Some((unquantized.peak_to_peak_counts / 2.0 - 1.4).abs() <= 0.5),
            "within ±0.5 quanta",
        ));
        v.push(check(
            "both fixes, pulses counted",
            "not estimated (\u{201c}without consideration for … non-linear sampling effects … \
             when noise and quantization approach each other\u{201d})",
            format!(
                "±{:.2} quanta ({:.2} counts rms, {:.2}″ rms at 256-speed)",
                b.half_width_counts,
                b.std_counts,
                b.std_counts * timing.lsb_arcsec_fine
            ),
            "predicted",
            None,
            "no printed figure: the per-cycle ±1-pulse quantisation makes the noise grow like the \
             square root of the jitter, not linearly",
        ));
    }
    for name in ["quiet_amplifiers", "crystal_vco"] {
        if let Some(c) = by(name) {
            v.push(check(
                &format!("{name}: one fix alone"),
                "not stated (its equal-parts assumption implies ±7.1 quanta for either)",
                format!("±{:.1} quanta", c.half_width_counts),
                "predicted",
                None,
                "no printed figure",
            ));
        }
    }
    if let Some(c) = curve("as_found") {
        v.push(check(
            "wide-range cyclic error as found",
            "in excess of 2° p-p over the 90° of travel (Fig. 2-2)",
            format!("{:.2}° p-p", c.coarse_p_p_deg),
            "fitted (static_errors.as_found_quadrature_error_deg)",
            Some(c.coarse_p_p_deg > 2.0),
            "> 2°",
        ));
    }
    if let Some(c) = curve("shielded") {
        v.push(check(
            "linearity after the capacitor fix",
            "approximately 0.5° p-p (Fig. 2-3)",
            format!(
                "{:.2}° p-p without the ripple ({:.2}° with it)",
                c.coarse_p_p_deg,
                curve("capacitor_fixed").map_or(f64::NAN, |f| f.coarse_p_p_deg)
            ),
            "fitted (gain unbalance and Inductosyn error)",
            Some((c.coarse_p_p_deg - 0.5).abs() <= 0.1),
            "within 0.1°",
        ));
    }
    if let Some(c) = curve("capacitor_fixed") {
        v.push(check(
            "fine-scale ripple amplitude",
            "approximately 0.1° p-p",
            format!("{:.3}° p-p", c.ripple_p_p_deg),
            "fitted (static_errors.coupling_ripple_p_p_deg)",
            Some((c.ripple_p_p_deg - 0.1).abs() <= 0.02),
            "within 0.02°",
        ));
        let measured = c.ripple_period_measured_deg.unwrap_or(f64::NAN);
        v.push(check(
            "fine-scale ripple period",
            "about 1.4°",
            format!(
                "{measured:.3}° measured on the curve (360°/(S − 1) = {:.3}°)",
                c.ripple_period_deg
            ),
            "structural",
            Some((measured - 1.4).abs() <= 0.05),
            "within 0.05°",
        ));
    }
    v
}
