//! The multi-cycle phase counter, simulated edge by edge (report §2.2, Fig. 2-6; spec §8).
//!
//! Time inside one reading is measured in **count-pulse periods** from the start of the reading
//! (count pulses at the integers). Excitation cycle `i` of a reading (`i = 0 … N−1`) has its
//! reference (lead) zero crossing — the gate's opening edge — at
//!
//! ```text
//! t_open,i  = i·P − u/N + φ_i
//! t_close,i = t_open,i + x_e·(P + φ_{i+1} − φ_i) + n_i
//! ```
//!
//! with `P = m·den/num` count pulses per excitation cycle (clock `f_clk`, `m` count pulses per
//! clock period, excitation `f_ex = (num/den)·f_clk`), `u` the clock lead in LSB, `x_e` the
//! measured electrical phase as a fraction of a revolution, `φ_i` the VCO (excitation) phase
//! error in pulses and `n_i` the front-end (AM→PM) jitter of the lag edge. The cycle's count is
//! the number of pulses `k` with `t_open ≤ k < t_close`, i.e. `⌈t_close⌉ − ⌈t_open⌉`; a reading
//! is the sum over the `N` cycles. One count is `1/(N·P)` of a revolution, so a reading of `N`
//! cycles has `N·P` counts per electrical revolution.
//!
//! **Vernier.** `i·P mod 1` takes the values `k/b` (`P = a/b` in lowest terms), each `N/b`
//! times. With no noise the sum is exactly `(N/b)·⌈(b/N)(x − u)⌉` where `x = N·P·x_e` is the
//! phase in counts (Hermite's identity `Σ_{r<b} ⌈y + r/b⌉ = ⌈b·y⌉ + b − 1`); for `b = N` (the
//! report's 273 1/15 clock periods and the default 1092 4/15 count pulses both have `b = 15`,
//! with 15 cycles) that is `⌈x − u⌉`: a one-count resolution from a count rate `N` times too
//! slow for it.
//!
//! **VCO jitter** moves both edges of a cycle together (the gate keeps its width and slides):
//! the excitation period of cycle `i` deviates by `τ_i` (stationary AR(1): correlation `ρ`
//! between successive cycles, rms `σ_τ`), and the phase-lock loop pulls the phase back by a
//! fraction `κ` of its error each cycle: `φ_{i+1} = (1 − κ)·φ_i + τ_i`. A gate that slides
//! at the precession rate meets the clock at the same phase in every cycle and collects
//! `⌈W⌉` pulses in every cycle or `⌊W⌋` in every cycle (`W` its width in pulses): `N·⌈W⌉` or
//! `N·⌊W⌋` instead of the vernier's `≈ N·W` (report: "it could sweep along at just the proper
//! rate to gather up 15 clock pulses. At other times, it might intersect none"). The width
//! scales with the actual period (the lag edge is a phase, not a delay, behind the lead edge).
//! The count-pulse period is `1/(m·f_clk)`.
//!
//! **Front-end jitter** `n_i`: white Gaussian, independent from cycle to cycle and of the VCO.
//!
//! A gate that would have a negative width or one longer than the cycle (phase within the noise
//! of 0 or 360°) closes at the next lag edge instead, as the hardware would: the reading wraps
//! around the electrical revolution.

use rand::{Rng, SeedableRng};
use rand_distr::StandardNormal;
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

/// Timing of the phase counter (all resolved; see the module documentation for the symbols).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct CounterTiming {
    /// Clock frequency `f_clk`, Hz.
    pub clock_hz: f64,
    /// Count pulses per clock period `m` (e.g. 4 for both edges of two quadrature phases).
    pub counts_per_clock_period: u32,
    /// Numerator `num` of the excitation-to-clock ratio, `f_ex = (num/den)·f_clk`.
    pub excitation_numerator: u32,
    /// Denominator `den` of the excitation-to-clock ratio.
    pub excitation_denominator: u32,
    /// Excitation cycles summed into one reading, `N`.
    pub cycles_per_reading: u32,
    /// Output word length; one electrical revolution is `2^bits` counts.
    pub bits: u32,
    /// Lead `u` of the first count pulse over the first opening edge, in counts (LSB), `0 ≤ u < 1`;
    /// with no noise the reading is `⌈x − u⌉` (0.5: rounded to the nearest count).
    pub clock_lead_lsb: f64,
    /// Whether pulses are counted (`true`, the hardware) or the gate widths summed exactly
    /// (`false`: an ideal, unquantised phase meter, to see what quantisation does).
    pub quantized: bool,
}

impl CounterTiming {
    /// Excitation frequency `f_ex`, Hz.
    pub fn excitation_hz(&self) -> f64 {
        self.clock_hz * f64::from(self.excitation_numerator)
            / f64::from(self.excitation_denominator)
    }

    /// Clock periods per excitation cycle (the report's 273 1/15).
    pub fn clock_periods_per_cycle(&self) -> f64 {
        f64::from(self.excitation_denominator) / f64::from(self.excitation_numerator)
    }

    /// Count pulses per excitation cycle `P`.
    pub fn pulses_per_cycle(&self) -> f64 {
        f64::from(self.counts_per_clock_period) * self.clock_periods_per_cycle()
    }

    /// Period of the count pulses, ns.
    pub fn pulse_period_ns(&self) -> f64 {
        1e9 / (self.clock_hz * f64::from(self.counts_per_clock_period))
    }

    /// Counts per electrical revolution of a reading, `N·P` (exact rational, as f64).
    pub fn counts_per_revolution(&self) -> f64 {
        f64::from(self.cycles_per_reading) * self.pulses_per_cycle()
    }

    /// `P = a/b` in lowest terms: `(a, b)`.
    pub fn pulses_per_cycle_fraction(&self) -> (u64, u64) {
        let a = u64::from(self.counts_per_clock_period) * u64::from(self.excitation_denominator);
        let b = u64::from(self.excitation_numerator);
        let g = gcd(a, b);
        (a / g, b / g)
    }

    /// Precession of the count pulses per excitation cycle, in pulses (`P mod 1`; 4/15 for the
    /// default, 1/15 of a 2.8 MHz clock period in the report's Fig. 2-6).
    pub fn precession_pulses(&self) -> f64 {
        let (a, b) = self.pulses_per_cycle_fraction();
        (a % b) as f64 / b as f64
    }

    /// Smallest step of the noise-free reading, counts (`N/b`; 1 when the vernier resolves one
    /// count). `None` when `b` does not divide `N` (the reading then has no whole number of
    /// counts per revolution).
    pub fn vernier_quantum_counts(&self) -> Option<u64> {
        let (_, b) = self.pulses_per_cycle_fraction();
        let n = u64::from(self.cycles_per_reading);
        (n % b == 0).then_some(n / b)
    }

    /// Duration of one count of phase, ns (`T_ex / (N·P)` = one pulse period / N).
    pub fn lsb_ns(&self) -> f64 {
        self.pulse_period_ns() / f64::from(self.cycles_per_reading)
    }

    /// The noise-free reading of electrical phase `x` counts (`0 ≤ x < N·P`), from the closed
    /// form `(N/b)·⌈(b/N)(x − u)⌉` (module documentation). `None` if the vernier is not whole.
    pub fn ideal_reading(&self, x_counts: f64) -> Option<f64> {
        let q = self.vernier_quantum_counts()? as f64;
        if !self.quantized {
            return Some(x_counts);
        }
        Some(q * ((x_counts - self.clock_lead_lsb) / q).ceil())
    }
}

fn gcd(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// The noise sources of one configuration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[cfg_attr(feature = "ts", ts(rename = "EncoderNoiseModel"))]
pub struct NoiseModel {
    /// rms jitter of the lag (signal) zero crossing against the lead (reference) one, per
    /// cycle, from AM noise in the analog chain, ns.
    pub front_end_jitter_rms_ns: f64,
    /// rms deviation `σ_τ` of one excitation period from nominal (VCO jitter), ns.
    pub vco_period_jitter_rms_ns: f64,
    /// Correlation `ρ` of successive period deviations (0: white; → 1: slow frequency wander).
    pub vco_period_correlation: f64,
    /// Fraction `κ` of the VCO phase error the phase-lock loop removes per cycle.
    pub pll_correction_per_cycle: f64,
}

impl NoiseModel {
    /// No noise at all.
    pub const NONE: NoiseModel = NoiseModel {
        front_end_jitter_rms_ns: 0.0,
        vco_period_jitter_rms_ns: 0.0,
        vco_period_correlation: 0.0,
        pll_correction_per_cycle: 1.0,
    };
}

/// The two edges of one cycle's counting gate, in count-pulse periods from the reading's start.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct GateEdges {
    /// Opening (reference zero crossing) time.
    pub open: f64,
    /// Closing (lag zero crossing) time.
    pub close: f64,
}

/// The nominal opening edges of a reading's gates, `i·P − u/N`, precomputed once per timing
/// (whole pulses and fraction kept apart, from exact integer arithmetic, so the fraction keeps
/// full precision).
#[derive(Debug, Clone, PartialEq)]
pub struct GateGrid {
    whole: Vec<f64>,
    frac: Vec<f64>,
    pulses_per_cycle: f64,
    quantized: bool,
}

impl GateGrid {
    /// The grid of `timing`.
    pub fn new(timing: &CounterTiming) -> Self {
        let (a, b) = timing.pulses_per_cycle_fraction();
        let n = u64::from(timing.cycles_per_reading);
        let lead = timing.clock_lead_lsb / n as f64;
        let (whole, frac) = (0..n)
            .map(|i| {
                let ia = i * a;
                ((ia / b) as f64, (ia % b) as f64 / b as f64 - lead)
            })
            .unzip();
        Self {
            whole,
            frac,
            pulses_per_cycle: a as f64 / b as f64,
            quantized: timing.quantized,
        }
    }

    /// Cycles per reading.
    pub fn cycles(&self) -> usize {
        self.frac.len()
    }

    /// See [`count_reading`].
    pub fn count(
        &self,
        phase_rev: f64,
        vco_phase_pulses: &[f64],
        lag_jitter_pulses: &[f64],
        mut trace: Option<&mut Vec<GateEdges>>,
    ) -> f64 {
        let n = self.frac.len();
        let x_e = phase_rev.rem_euclid(1.0);
        let has_vco = vco_phase_pulses.len() > n;
        let has_jitter = lag_jitter_pulses.len() >= n;
        let mut count: i64 = 0;
        let mut width_sum = 0.0;
        for i in 0..n {
            let (phi0, phi1) = if has_vco {
                (vco_phase_pulses[i], vco_phase_pulses[i + 1])
            } else {
                (0.0, 0.0)
            };
            let open_frac = self.frac[i] + phi0;
            let period = self.pulses_per_cycle + (phi1 - phi0);
            let mut width = x_e * period;
            if has_jitter {
                width += lag_jitter_pulses[i];
            }
            if !(0.0..period).contains(&width) {
                // The gate closes at the first lag edge after it opened.
                width = if period > 0.0 {
                    width.rem_euclid(period)
                } else {
                    0.0
                };
            }
            let close_frac = open_frac + width;
            if let Some(t) = trace.as_deref_mut() {
                t.push(GateEdges {
                    open: self.whole[i] + open_frac,
                    close: self.whole[i] + close_frac,
                });
            }
            if self.quantized {
                count += ceil_i64(close_frac) - ceil_i64(open_frac);
            } else {
                width_sum += width;
            }
        }
        if self.quantized {
            count as f64
        } else {
            width_sum
        }
    }
}

/// `⌈x⌉` as an integer for |x| < 2⁶³, without a libm call (`f64::ceil` is one on baseline
/// x86-64): truncate toward zero, then step up if the truncation fell below `x`.
#[inline]
fn ceil_i64(x: f64) -> i64 {
    let t = x as i64;
    if (t as f64) < x { t + 1 } else { t }
}

/// Counts one reading of electrical phase `phase_rev` (fraction of a revolution, wrapped into
/// [0, 1)) for given VCO phases `φ_0 … φ_N` (`vco_phase_pulses`, `N + 1` values in count-pulse
/// periods; anything shorter means no VCO error) and lag-edge jitters `n_0 … n_{N−1}`
/// (`lag_jitter_pulses`, `N` values; shorter means none). This is the deterministic heart of
/// the simulator: gate edges from the module documentation's formulas, then the pulses `k`
/// with `t_open ≤ k < t_close` counted as `⌈t_close⌉ − ⌈t_open⌉`. With `trace`, each cycle's
/// edges are pushed to it.
///
/// Returns counts (a whole number when [`CounterTiming::quantized`], else the summed gate
/// widths in pulses). For many readings of one timing, build a [`GateGrid`] once.
pub fn count_reading(
    timing: &CounterTiming,
    phase_rev: f64,
    vco_phase_pulses: &[f64],
    lag_jitter_pulses: &[f64],
    trace: Option<&mut Vec<GateEdges>>,
) -> f64 {
    GateGrid::new(timing).count(phase_rev, vco_phase_pulses, lag_jitter_pulses, trace)
}

/// A running phase counter: the noise generators feeding [`count_reading`].
///
/// Successive [`PhaseCounter::read`] calls are successive, back-to-back readings (the VCO phase
/// carries over from the last cycle of one reading to the first of the next). Two independent
/// xoshiro256++ streams (the second one `jump`ed) drive the VCO and the front end, so
/// switching one source off leaves the other's sequence unchanged and the configurations are
/// compared on common random numbers.
#[derive(Debug, Clone)]
pub struct PhaseCounter {
    timing: CounterTiming,
    noise: NoiseModel,
    grid: GateGrid,
    fe_sigma_pulses: f64,
    vco_sigma_pulses: f64,
    vco_innovation: f64,
    vco_rng: Xoshiro256PlusPlus,
    fe_rng: Xoshiro256PlusPlus,
    /// VCO phase error φ, pulses.
    phi: f64,
    /// Current period deviation τ, pulses.
    tau: f64,
    /// Scratch: φ_0 … φ_N of the current reading.
    phases: Vec<f64>,
    /// Scratch: lag-edge jitter of the current reading.
    jitter: Vec<f64>,
}

impl PhaseCounter {
    /// A counter with the given timing and noise, random streams from `seed`, the VCO state
    /// run in for long enough to be stationary (ten time constants of the slower of the loop
    /// and the period correlation).
    pub fn new(timing: CounterTiming, noise: NoiseModel, seed: u64) -> Self {
        let pulse_ns = timing.pulse_period_ns();
        let n = timing.cycles_per_reading as usize;
        let vco_rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let mut fe_rng = vco_rng.clone();
        fe_rng.jump();
        let rho = noise.vco_period_correlation;
        let mut counter = Self {
            timing,
            noise,
            grid: GateGrid::new(&timing),
            fe_sigma_pulses: noise.front_end_jitter_rms_ns / pulse_ns,
            vco_sigma_pulses: noise.vco_period_jitter_rms_ns / pulse_ns,
            vco_innovation: (1.0 - rho * rho).max(0.0).sqrt(),
            vco_rng,
            fe_rng,
            phi: 0.0,
            tau: 0.0,
            phases: vec![0.0; n + 1],
            jitter: vec![0.0; n],
        };
        if counter.vco_sigma_pulses > 0.0 {
            counter.tau =
                counter.vco_sigma_pulses * counter.vco_rng.sample::<f64, _>(StandardNormal);
            let kappa = noise.pll_correction_per_cycle.max(1e-6);
            let cycles = (10.0 / kappa + 10.0 / (1.0 - rho).max(1e-6)).min(1e6) as usize;
            for _ in 0..cycles {
                counter.advance_vco();
            }
        }
        counter
    }

    /// The timing.
    pub fn timing(&self) -> &CounterTiming {
        &self.timing
    }

    /// The noise model.
    pub fn noise(&self) -> &NoiseModel {
        &self.noise
    }

    /// Current VCO phase error, ns.
    pub fn vco_phase_ns(&self) -> f64 {
        self.phi * self.timing.pulse_period_ns()
    }

    /// One cycle of the VCO: `φ ← (1 − κ)·φ + τ`, then `τ ← ρ·τ + √(1−ρ²)·σ_τ·ξ`.
    #[inline]
    fn advance_vco(&mut self) {
        if self.vco_sigma_pulses > 0.0 {
            let xi: f64 = self.vco_rng.sample(StandardNormal);
            let kappa = self.noise.pll_correction_per_cycle;
            self.phi = (1.0 - kappa) * self.phi + self.tau;
            self.tau = self.noise.vco_period_correlation * self.tau
                + self.vco_innovation * self.vco_sigma_pulses * xi;
        }
    }

    fn draw(&mut self) {
        let n = self.jitter.len();
        self.phases[0] = self.phi;
        for i in 0..n {
            self.advance_vco();
            self.phases[i + 1] = self.phi;
        }
        if self.fe_sigma_pulses > 0.0 {
            for j in self.jitter.iter_mut() {
                let z: f64 = self.fe_rng.sample(StandardNormal);
                *j = self.fe_sigma_pulses * z;
            }
        }
    }

    /// One reading of electrical phase `phase_rev`, in counts (see [`count_reading`]).
    pub fn read(&mut self, phase_rev: f64) -> f64 {
        self.draw();
        self.grid.count(phase_rev, &self.phases, &self.jitter, None)
    }

    /// As [`PhaseCounter::read`], also returning each cycle's gate edges (for checking the
    /// count against an explicit enumeration of the clock pulses).
    pub fn read_traced(&mut self, phase_rev: f64) -> (f64, Vec<GateEdges>) {
        self.draw();
        let mut edges = Vec::with_capacity(self.jitter.len());
        let r = self
            .grid
            .count(phase_rev, &self.phases, &self.jitter, Some(&mut edges));
        (r, edges)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integer_ceiling() {
        for x in [
            -2.5,
            -2.0,
            -1e-12,
            0.0,
            1e-12,
            0.999_999,
            1.0,
            1.5,
            1_092.266_666,
            -0.4,
        ] {
            assert_eq!(ceil_i64(x), x.ceil() as i64, "{x}");
        }
    }

    fn report_timing() -> CounterTiming {
        CounterTiming {
            clock_hz: 2.8e6,
            counts_per_clock_period: 4,
            excitation_numerator: 15,
            excitation_denominator: 4096,
            cycles_per_reading: 15,
            bits: 14,
            clock_lead_lsb: 0.5,
            quantized: true,
        }
    }

    #[test]
    fn derived_timing() {
        let t = report_timing();
        assert!((t.clock_periods_per_cycle() - (273.0 + 1.0 / 15.0)).abs() < 1e-12);
        assert_eq!(t.pulses_per_cycle_fraction(), (16384, 15));
        assert_eq!(t.counts_per_revolution(), 16384.0);
        assert_eq!(t.vernier_quantum_counts(), Some(1));
        assert!((t.precession_pulses() - 4.0 / 15.0).abs() < 1e-15);
    }
}
