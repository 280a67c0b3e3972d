//! Time integrals of the propagated attitude σᵢ(t) and σᵢ²(t) between two updates, for the
//! performance measures of report B.1 (spec §5): mean σ and its RMS spread over a window.
//!
//! Between updates the variance is exactly σᵢ²(τ) = [Φ(τ)PΦ(τ)ᵀ + Q(τ)]ᵢᵢ, a low-degree
//! trigonometric polynomial in ω₀τ plus a cubic in τ. Both integrals use Gauss–Legendre
//! 8-point panels: at most 1 rad of orbit motion each (where the trigonometric part is
//! integrated to ~1e-15), refined by bisection until the variance varies by at most a factor 2
//! across the panel (the square root then has its nearest singularity far enough from the
//! panel for an error below 1e-12 relative; a panel is also refined if a node falls below both
//! ends). The 1974 program instead integrates a quadratic approximation in closed form
//! (see `seed1974`).
#![allow(clippy::needless_range_loop)] // index loops mirror the matrix formulas

use super::dynamics::{Dynamics, Mat6};

/// Gauss–Legendre 8-point abscissae on [−1, 1] (positive half).
const GL8_X: [f64; 4] = [
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
/// Gauss–Legendre 8-point weights.
const GL8_W: [f64; 4] = [
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_5,
    0.101_228_536_290_376_3,
];

/// Largest orbit motion of one panel, rad.
const MAX_PANEL_RAD: f64 = 1.0;
/// Largest ratio of the variance across an accepted panel.
const MAX_PANEL_RATIO: f64 = 2.0;
/// Deepest bisection.
const MAX_DEPTH: u32 = 48;
/// Variances below this (σ < 1e-8″) are resolved well enough by any panel: a variance that is
/// zero up to rounding (a source that contributes nothing to an axis, as in the budget's source
/// split) would otherwise make the ratio test bisect every panel to [`MAX_DEPTH`] (2⁴⁸ panels).
/// The error this admits in ∫σ is below 1e-8″ times the window, far under every printed figure.
const NEGLIGIBLE_VARIANCE_ARCSEC2: f64 = 1e-16;

/// Gauss–Legendre 16-point abscissae on [−1, 1] (positive half).
const GL16_X: [f64; 8] = [
    0.095_012_509_837_637_44,
    0.281_603_550_779_258_9,
    0.458_016_777_657_227_4,
    0.617_876_244_402_643_8,
    0.755_404_408_355_003,
    0.865_631_202_387_831_8,
    0.944_575_023_073_232_6,
    0.989_400_934_991_649_9,
];
/// Gauss–Legendre 16-point weights.
const GL16_W: [f64; 8] = [
    0.189_450_610_455_068_5,
    0.182_603_415_044_923_6,
    0.169_156_519_395_002_5,
    0.149_595_988_816_576_7,
    0.124_628_971_255_533_9,
    0.095_158_511_682_492_8,
    0.062_253_523_938_647_9,
    0.027_152_459_411_754_1,
];

/// Largest ratio of the variance over a whole interval for the 16-point fast path: the
/// nearest singularity of √σ² then lies outside the Bernstein ellipse of parameter ≈ 2.1,
/// whose 16-point error bound ρ⁻³² is ≈ 5e-11.
const MAX_FAST_RATIO: f64 = 8.0;

/// Panels of the graded second tier, as fractions of the interval: the variance typically
/// grows about linearly from a small post-update value, so a geometric grading toward the
/// start keeps each panel within [`MAX_FAST_RATIO`] up to an overall ratio of ~450.
const GRADED: [(f64, f64); 4] = [
    (0.0, 1.0 / 64.0),
    (1.0 / 64.0, 0.125),
    (0.125, 0.5),
    (0.5, 1.0),
];

/// One 16-point panel with Φ(τ) and the attitude Q(τ) at its nodes.
#[derive(Debug, Clone)]
struct CachedPanel {
    half_s: f64,
    /// Per node: (c, κs, p, κq, τ, Q_θ₁θ₁, Q_θ₂θ₂) — see [`super::dynamics::Transition`].
    nodes: [[f64; 7]; 16],
}

/// (c, κs, p, κq, τ, Q_θ₁θ₁, Q_θ₂θ₂) at τ: the entries of [`Dynamics::transition`] and
/// [`Dynamics::process_noise`] a node needs, from one sin/cos pair of the half angle
/// (s = 2 sin·cos, 1 − c = 2 sin² of x/2: no cancellation), several times cheaper than the two
/// general functions — node construction dominates a run whose intervals are each used once.
#[cfg(test)]
fn node_values(d: &Dynamics, tau: f64) -> [f64; 7] {
    let (sh, ch) = (0.5 * d.orbit_rate_rad_s * tau).sin_cos();
    node_values_half_angle(d, tau, sh, ch)
}

/// [`node_values`] given (sin, cos) of the half angle ω₀τ/2.
#[inline]
fn node_values_half_angle(d: &Dynamics, tau: f64, sh: f64, ch: f64) -> [f64; 7] {
    let w = d.orbit_rate_rad_s;
    let k = d.coupling_sign;
    let (v2, u2) = (d.sigma_v * d.sigma_v, d.sigma_u * d.sigma_u);
    let x = w * tau;
    let s = 2.0 * sh * ch;
    let one_minus_c = 2.0 * sh * sh;
    let c = 1.0 - one_minus_c;
    // p = s/ω₀ and κq = κ(1 − c)/ω₀, written with τ so that ω₀ → 0 is exact.
    let (p, q) = if x.abs() < 1e-8 {
        (tau, 0.5 * x * tau)
    } else {
        (s / w, one_minus_c / w)
    };
    // (x − sin x)/x³ by its series below 0.25 (as in `dynamics`), else directly.
    let g = if x.abs() < 0.25 {
        super::dynamics::x_minus_sin_over_x3(x)
    } else {
        (x - s) / (x * x * x)
    };
    let t3 = tau * tau * tau;
    [
        c,
        k * s,
        p,
        k * q,
        tau,
        v2 * tau + 2.0 * u2 * t3 * g,
        v2 * tau + u2 * t3 / 3.0,
    ]
}

impl CachedPanel {
    fn new(d: &Dynamics, a: f64, b: f64) -> Self {
        let half = 0.5 * (b - a);
        let mid = 0.5 * (a + b);
        let mut nodes = [[0.0; 7]; 16];
        // Nodes come in pairs mid ± half·x: their half angles from one sin/cos of the middle
        // and one of each offset (9 evaluations for 16 nodes).
        let w2 = 0.5 * d.orbit_rate_rad_s;
        let (sm, cm) = (w2 * mid).sin_cos();
        for (k, &x) in GL16_X.iter().enumerate() {
            let (so, co) = (w2 * half * x).sin_cos();
            let (lo, hi) = (mid - half * x, mid + half * x);
            nodes[2 * k] = node_values_half_angle(d, lo, sm * co - cm * so, cm * co + sm * so);
            nodes[2 * k + 1] = node_values_half_angle(d, hi, sm * co + cm * so, cm * co - sm * so);
        }
        Self {
            half_s: half,
            nodes,
        }
    }

    /// Adds the panel's integrals to `out`; false (and nothing added) if the variance varies
    /// by more than [`MAX_FAST_RATIO`] over the panel's nodes and `ends`.
    #[inline]
    fn integrate(&self, p: &[[f64; 6]; 6], ends: &[[f64; 3]], out: &mut Integrals) -> bool {
        let mut vals = [[0.0; 3]; 16];
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [0.0f64; 3];
        for e in ends {
            for i in 0..3 {
                lo[i] = lo[i].min(e[i]);
                hi[i] = hi[i].max(e[i]);
            }
        }
        const IDX: [usize; 4] = [0, 1, 4, 5];
        for (n, v) in self.nodes.iter().zip(vals.iter_mut()) {
            let [c, ks, pp, kq, tau, q13, q2] = *n;
            // Roll row (c, −p, κs, −κq) and yaw row (−κs, κq, c, −p) over (θ₁, b₁, θ₃, b₃).
            let r = [c, -pp, ks, -kq];
            let y = [-ks, kq, c, -pp];
            let mut roll = 0.0;
            let mut yaw = 0.0;
            for a in 0..4 {
                let ia = IDX[a];
                let mut tr = 0.5 * r[a] * p[ia][ia];
                let mut ty = 0.5 * y[a] * p[ia][ia];
                for b in a + 1..4 {
                    let pab = p[ia][IDX[b]];
                    tr += r[b] * pab;
                    ty += y[b] * pab;
                }
                roll += 2.0 * r[a] * tr;
                yaw += 2.0 * y[a] * ty;
            }
            let pitch = p[2][2] - tau * (2.0 * p[2][3] - tau * p[3][3]);
            *v = [roll + q13, pitch + q2, yaw + q13];
            for i in 0..3 {
                lo[i] = lo[i].min(v[i]);
                hi[i] = hi[i].max(v[i]);
            }
        }
        for i in 0..3 {
            let within = hi[i] <= MAX_FAST_RATIO * lo[i];
            if !within {
                return false;
            }
        }
        let half = self.half_s;
        for (k, &w) in GL16_W.iter().enumerate() {
            for v in [&vals[2 * k], &vals[2 * k + 1]] {
                for i in 0..3 {
                    out.variance[i] += half * w * v[i];
                    out.sigma[i] += half * w * v[i].sqrt();
                }
            }
        }
        true
    }
}

/// Φ(τ) and the attitude Q(τ) at the Gauss–Legendre nodes of one interval [0, T] — one
/// 16-point panel, and a graded set of four — built on first use and reused every period.
#[derive(Debug, Clone)]
pub struct NodeCache {
    dt_s: f64,
    whole: Option<CachedPanel>,
    graded: Option<Vec<CachedPanel>>,
}

impl NodeCache {
    /// An empty cache for the interval [0, `dt_s`].
    pub fn new(dt_s: f64) -> Self {
        Self {
            dt_s,
            whole: None,
            graded: None,
        }
    }

    /// ∫σᵢ and ∫σᵢ² over the whole interval after an update leaving `p`, whose propagated
    /// attitude variances at the end are `v_end`; `None` when the variance varies too much
    /// across the panels for these fixed rules (the caller then uses [`integrate`]).
    #[inline]
    pub fn integrate(
        &mut self,
        d: &Dynamics,
        p: &[[f64; 6]; 6],
        v_end: &[f64; 3],
    ) -> Option<Integrals> {
        let v0 = [p[0][0], p[2][2], p[4][4]];
        let mut out = Integrals::default();
        let dt = self.dt_s;
        let whole = self
            .whole
            .get_or_insert_with(|| CachedPanel::new(d, 0.0, dt));
        if whole.integrate(p, &[v0, *v_end], &mut out) {
            return Some(out);
        }
        out = Integrals::default();
        let graded = self.graded.get_or_insert_with(|| {
            GRADED
                .iter()
                .map(|&(a, b)| CachedPanel::new(d, a * dt, b * dt))
                .collect()
        });
        let last = graded.len() - 1;
        for (k, panel) in graded.iter().enumerate() {
            let ends: &[[f64; 3]] = if k == 0 {
                std::slice::from_ref(&v0)
            } else if k == last {
                std::slice::from_ref(v_end)
            } else {
                &[]
            };
            if !panel.integrate(p, ends, &mut out) {
                return None;
            }
        }
        Some(out)
    }
}

/// Attitude variances [θ₁, θ₂, θ₃] at τ after a state of covariance `p`.
#[inline]
pub fn theta_variances(d: &Dynamics, p: &Mat6, tau_s: f64) -> [f64; 3] {
    let tr = d.transition(tau_s);
    let q = d.process_noise(tau_s);
    let rows = tr.theta_rows();
    // Roll and yaw rows touch (0, 1, 4, 5); pitch (2, 3).
    const RY: [usize; 4] = [0, 1, 4, 5];
    let quad = |r: &[f64; 6]| {
        let mut s = 0.0;
        for (a, &i) in RY.iter().enumerate() {
            let mut t = 0.0;
            for &j in &RY[a + 1..] {
                t += r[j] * p[(i, j)];
            }
            s += r[i] * (r[i] * p[(i, i)] + 2.0 * t);
        }
        s
    };
    let r1 = &rows[1];
    let pitch = p[(2, 2)] + r1[3] * (2.0 * p[(2, 3)] + r1[3] * p[(3, 3)]);
    [
        quad(&rows[0]) + q.theta_variance(0),
        pitch + q.theta_variance(1),
        quad(&rows[2]) + q.theta_variance(2),
    ]
}

/// ∫σᵢ dτ and ∫σᵢ² dτ over [τa, τb] after an update leaving covariance `p`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Integrals {
    /// ∫σᵢ dτ, arcsec·s.
    pub sigma: [f64; 3],
    /// ∫σᵢ² dτ, arcsec²·s.
    pub variance: [f64; 3],
}

impl Integrals {
    /// Adds another interval's integrals.
    pub fn add(&mut self, o: &Integrals) {
        for i in 0..3 {
            self.sigma[i] += o.sigma[i];
            self.variance[i] += o.variance[i];
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn panel(
    d: &Dynamics,
    p: &Mat6,
    a: f64,
    b: f64,
    va: &[f64; 3],
    vb: &[f64; 3],
    depth: u32,
    out: &mut Integrals,
) {
    let half = 0.5 * (b - a);
    let mid = 0.5 * (a + b);
    let mut nodes = [[0.0; 3]; 8];
    for (k, &x) in GL8_X.iter().enumerate() {
        nodes[2 * k] = theta_variances(d, p, mid - half * x);
        nodes[2 * k + 1] = theta_variances(d, p, mid + half * x);
    }
    let mut accept = true;
    for i in 0..3 {
        let lo_end = va[i].min(vb[i]);
        let mut lo = lo_end;
        let mut hi = va[i].max(vb[i]);
        for n in &nodes {
            lo = lo.min(n[i]);
            hi = hi.max(n[i]);
        }
        if hi <= NEGLIGIBLE_VARIANCE_ARCSEC2 {
            continue;
        }
        // A dip below both ends means structure between the nodes: refine.
        if hi > MAX_PANEL_RATIO * lo.max(0.0) || lo < lo_end * (1.0 - 1e-9) {
            accept = false;
        }
    }
    if !accept && depth < MAX_DEPTH && half > 0.0 {
        let vm = theta_variances(d, p, mid);
        panel(d, p, a, mid, va, &vm, depth + 1, out);
        panel(d, p, mid, b, &vm, vb, depth + 1, out);
        return;
    }
    for (k, &w) in GL8_W.iter().enumerate() {
        for n in [&nodes[2 * k], &nodes[2 * k + 1]] {
            for i in 0..3 {
                let v = n[i].max(0.0);
                out.variance[i] += half * w * v;
                out.sigma[i] += half * w * v.sqrt();
            }
        }
    }
}

/// ∫σᵢ and ∫σᵢ² over [τa, τb] (relative to the update that left covariance `p`).
pub fn integrate(d: &Dynamics, p: &Mat6, tau_a_s: f64, tau_b_s: f64) -> Integrals {
    let mut out = Integrals::default();
    let nonempty = tau_b_s > tau_a_s;
    if !nonempty {
        return out;
    }
    let span = tau_b_s - tau_a_s;
    let pieces = ((d.orbit_rate_rad_s * span / MAX_PANEL_RAD).ceil() as usize).max(1);
    let h = span / pieces as f64;
    let mut va = theta_variances(d, p, tau_a_s);
    for k in 0..pieces {
        let a = tau_a_s + h * k as f64;
        let b = if k + 1 == pieces { tau_b_s } else { a + h };
        let vb = theta_variances(d, p, b);
        panel(d, p, a, b, &va, &vb, 0, &mut out);
        va = vb;
    }
    out
}

/// Φ(τ) and the τ-only factors of the attitude Q(τ) at one quadrature node — what
/// [`theta_variances`] computes from τ before it uses the noise densities — shared by every
/// covariance of an [`integrate_variances`] call.
#[derive(Debug, Clone, Copy)]
struct NodeTau {
    tr: super::dynamics::Transition,
    /// τ, s.
    t: f64,
    /// (x − sin x)/x³ at x = ω₀τ (as [`Dynamics::process_noise`] computes it).
    g: f64,
    /// τ = 0: Φ = I and Q = 0 (as [`Dynamics::process_noise`] returns them).
    zero: bool,
}

impl NodeTau {
    #[inline]
    fn at(d: &Dynamics, tau: f64) -> Self {
        Self {
            tr: d.transition(tau),
            t: tau,
            g: super::dynamics::x_minus_sin_over_x3(d.orbit_rate_rad_s * tau),
            zero: tau == 0.0,
        }
    }
}

/// [`theta_variances`] of the covariance `p` at node `n` with noise densities `v2` = σ_v² and
/// `u2` = σ_u²: the same operations in the same order (so the same bits), Φ and the τ parts of
/// Q taken from the node.
#[inline]
fn theta_variances_at(p: &[[f64; 6]; 6], n: &NodeTau, v2: f64, u2: f64) -> [f64; 3] {
    let rows = n.tr.theta_rows();
    const RY: [usize; 4] = [0, 1, 4, 5];
    let quad = |r: &[f64; 6]| {
        let mut s = 0.0;
        for (a, &i) in RY.iter().enumerate() {
            let mut t = 0.0;
            for &j in &RY[a + 1..] {
                t += r[j] * p[i][j];
            }
            s += r[i] * (r[i] * p[i][i] + 2.0 * t);
        }
        s
    };
    let r1 = &rows[1];
    let pitch = p[2][2] + r1[3] * (2.0 * p[2][3] + r1[3] * p[3][3]);
    let (q13, q2) = if n.zero {
        (0.0, 0.0)
    } else {
        let t = n.t;
        (
            v2 * t + 2.0 * u2 * t * t * t * n.g,
            v2 * t + u2 * t * t * t / 3.0,
        )
    };
    [quad(&rows[0]) + q13, pitch + q2, quad(&rows[2]) + q13]
}

/// ∫σᵢ² dτ over [τa, τb] of each of `N` (≤ 32) covariances `p[k]` propagated with the orbit
/// rate and coupling sign of `d` and the noise densities `noise[k]` = (σ_v², σ_u²): for each,
/// exactly the `variance` of [`integrate`] with those densities (the same panels, refined by
/// the same tests, the same nodes and sums, bit for bit), with Φ(τ) and the τ parts of Q(τ)
/// evaluated once per node for all of them — and kept in `memo` for the next call over the
/// same interval (`slot` names the interval: the budget's source split uses its step index, so
/// runs over one schedule share the nodes of every step). The budget's source split integrates
/// its four sources this way.
pub fn integrate_variances<const N: usize>(
    d: &Dynamics,
    p: &[[[f64; 6]; 6]; N],
    noise: &[(f64, f64); N],
    tau_a_s: f64,
    tau_b_s: f64,
    memo: &mut NodeMemo,
    slot: usize,
) -> [[f64; 3]; N] {
    const { assert!(N <= 32) };
    let mut out = [[0.0; 3]; N];
    if tau_b_s <= tau_a_s || tau_b_s.is_nan() || tau_a_s.is_nan() {
        return out;
    }
    let all = if N == 32 { u32::MAX } else { (1u32 << N) - 1 };
    let at = |n: &NodeTau| -> [[f64; 3]; N] {
        std::array::from_fn(|k| theta_variances_at(&p[k], n, noise[k].0, noise[k].1))
    };
    let step = memo.step(d, slot, tau_a_s, tau_b_s);
    let pieces = memo.steps[step].roots.len();
    let span = tau_b_s - tau_a_s;
    let h = span / pieces as f64;
    let mut va = at(&memo.steps[step].ends[0]);
    let joint = Joint { d, p, noise };
    for k in 0..pieces {
        let a = tau_a_s + h * k as f64;
        let b = if k + 1 == pieces { tau_b_s } else { a + h };
        let vb = at(&memo.steps[step].ends[k + 1]);
        let root = memo.steps[step].roots[k];
        joint.panel(memo, root, a, b, &va, &vb, 0, all, &mut out);
        va = vb;
    }
    out
}

/// Largest number of panels a [`NodeMemo`] keeps (≈ 600 bytes each): past it, it starts over.
const MEMO_MAX_PANELS: usize = 50_000;

/// The 8 nodes of one Gauss–Legendre panel, by component (so that evaluating a covariance at
/// all of them vectorises): Φ's entries and the τ parts of Q, as [`NodeTau`] holds them.
#[derive(Debug, Clone, Copy)]
struct PanelNodes {
    c: [f64; 8],
    ks: [f64; 8],
    p: [f64; 8],
    kq: [f64; 8],
    dt: [f64; 8],
    t: [f64; 8],
    g: [f64; 8],
    zero: [bool; 8],
}

impl PanelNodes {
    fn new(d: &Dynamics, a: f64, b: f64) -> Self {
        let half = 0.5 * (b - a);
        let mid = 0.5 * (a + b);
        let mut n = Self {
            c: [0.0; 8],
            ks: [0.0; 8],
            p: [0.0; 8],
            kq: [0.0; 8],
            dt: [0.0; 8],
            t: [0.0; 8],
            g: [0.0; 8],
            zero: [false; 8],
        };
        for (k, &x) in GL8_X.iter().enumerate() {
            for (j, tau) in [(2 * k, mid - half * x), (2 * k + 1, mid + half * x)] {
                let node = NodeTau::at(d, tau);
                n.c[j] = node.tr.c;
                n.ks[j] = node.tr.ks;
                n.p[j] = node.tr.p;
                n.kq[j] = node.tr.kq;
                n.dt[j] = node.tr.dt_s;
                n.t[j] = node.t;
                n.g[j] = node.g;
                n.zero[j] = node.zero;
            }
        }
        n
    }

    /// [`theta_variances_at`] at each node, by axis (roll, pitch, yaw; lane j = node j): lane by
    /// lane the same operations in the same order, so the same values. (The sums there start
    /// from `0.0 +`, which can change only the sign of a zero; every value here ends with
    /// `+ Q`, Q ≥ +0, which makes that sign +, so those additions are left out.)
    #[inline]
    fn variances(&self, p: &[[f64; 6]; 6], v2: f64, u2: f64) -> [[f64; 8]; 3] {
        let mut out = [[0.0; 8]; 3];
        // quad(r) of `theta_variances` over the indices (0, 1, 4, 5), unrolled.
        let quad = |r0: f64, r1: f64, r4: f64, r5: f64| {
            let t0 = r1 * p[0][1] + r4 * p[0][4] + r5 * p[0][5];
            let mut s = r0 * (r0 * p[0][0] + 2.0 * t0);
            let t1 = r4 * p[1][4] + r5 * p[1][5];
            s += r1 * (r1 * p[1][1] + 2.0 * t1);
            s += r4 * (r4 * p[4][4] + 2.0 * (r5 * p[4][5]));
            s += r5 * (r5 * p[5][5]);
            s
        };
        for j in 0..8 {
            let (c, ks, pp, kq) = (self.c[j], self.ks[j], self.p[j], self.kq[j]);
            // Roll row (c, −p, 0, 0, κs, −κq), yaw row (−κs, κq, 0, 0, c, −p), pitch (…, −T, …).
            out[0][j] = quad(c, -pp, ks, -kq);
            out[2][j] = quad(-ks, kq, c, -pp);
            let r13 = -self.dt[j];
            out[1][j] = p[2][2] + r13 * (2.0 * p[2][3] + r13 * p[3][3]);
        }
        for j in 0..8 {
            let (q13, q2) = if self.zero[j] {
                (0.0, 0.0)
            } else {
                let t = self.t[j];
                let g = self.g[j];
                (
                    v2 * t + 2.0 * u2 * t * t * t * g,
                    v2 * t + u2 * t * t * t / 3.0,
                )
            };
            out[0][j] += q13;
            out[1][j] += q2;
            out[2][j] += q13;
        }
        out
    }
}

/// One Gauss–Legendre panel of a [`NodeMemo`]: its 8 nodes, and its halves once refined.
#[derive(Debug, Clone)]
struct MemoPanel {
    nodes: PanelNodes,
    /// The node at the middle and the two halves.
    split: Option<(NodeTau, u32, u32)>,
}

impl MemoPanel {
    fn new(d: &Dynamics, a: f64, b: f64) -> Self {
        Self {
            nodes: PanelNodes::new(d, a, b),
            split: None,
        }
    }
}

/// The panels of one interval [τa, τb].
#[derive(Debug, Clone)]
struct MemoStep {
    tau_a_s: f64,
    tau_b_s: f64,
    /// Nodes at τa and at the end of each piece.
    ends: Vec<NodeTau>,
    /// The first panel of each piece.
    roots: Vec<u32>,
}

/// Φ(τ) and the τ parts of Q(τ) at the nodes of the panels [`integrate_variances`] has
/// visited, by interval. A pure cache: its values depend only on τ, the orbit rate and the
/// coupling sign (it starts over when those change, and past [`MEMO_MAX_PANELS`]), so results
/// never depend on what it holds.
#[derive(Debug, Clone, Default)]
pub struct NodeMemo {
    /// Keeps only the interval of the last call (a single run: no interval comes back).
    transient: bool,
    rate_bits: u64,
    sign_bits: u64,
    steps: Vec<MemoStep>,
    /// Index into `steps` of each slot's interval (`usize::MAX`: none yet).
    slots: Vec<usize>,
    arena: Vec<MemoPanel>,
}

impl NodeMemo {
    /// A memo kept across calls and runs (the runs of a trade study over one schedule).
    pub fn new() -> Self {
        Self::default()
    }

    /// A memo that keeps only the last call's interval: the bounded memory of a single run.
    pub fn transient() -> Self {
        Self {
            transient: true,
            ..Self::default()
        }
    }

    /// Forgets everything (keeping the allocations).
    pub fn clear(&mut self) {
        self.steps.clear();
        self.slots.clear();
        self.arena.clear();
    }

    /// The index (into `steps`) of the panels of [τa, τb] at `slot`, built if absent.
    fn step(&mut self, d: &Dynamics, slot: usize, tau_a_s: f64, tau_b_s: f64) -> usize {
        let (rate, sign) = (d.orbit_rate_rad_s.to_bits(), d.coupling_sign.to_bits());
        if self.transient
            || rate != self.rate_bits
            || sign != self.sign_bits
            || self.arena.len() > MEMO_MAX_PANELS
        {
            self.clear();
            self.rate_bits = rate;
            self.sign_bits = sign;
        }
        if self.slots.len() <= slot {
            self.slots.resize(slot + 1, usize::MAX);
        }
        let hit = self.steps.get(self.slots[slot]).is_some_and(|s| {
                s.tau_a_s.to_bits() == tau_a_s.to_bits() && s.tau_b_s.to_bits() == tau_b_s.to_bits()
            });
        if hit {
            return self.slots[slot];
        }
        let span = tau_b_s - tau_a_s;
        let pieces = ((d.orbit_rate_rad_s * span / MAX_PANEL_RAD).ceil() as usize).max(1);
        let h = span / pieces as f64;
        let mut ends = vec![NodeTau::at(d, tau_a_s)];
        let mut roots = Vec::with_capacity(pieces);
        for k in 0..pieces {
            let a = tau_a_s + h * k as f64;
            let b = if k + 1 == pieces { tau_b_s } else { a + h };
            ends.push(NodeTau::at(d, b));
            roots.push(self.arena.len() as u32);
            self.arena.push(MemoPanel::new(d, a, b));
        }
        self.steps.push(MemoStep {
            tau_a_s,
            tau_b_s,
            ends,
            roots,
        });
        self.slots[slot] = self.steps.len() - 1;
        self.slots[slot]
    }

    /// The middle node and the two halves of panel `i` over [a, b], built if absent.
    fn split(&mut self, d: &Dynamics, i: u32, a: f64, b: f64) -> (NodeTau, u32, u32) {
        if let Some(s) = self.arena[i as usize].split {
            return s;
        }
        let mid = 0.5 * (a + b);
        let left = self.arena.len() as u32;
        self.arena.push(MemoPanel::new(d, a, mid));
        self.arena.push(MemoPanel::new(d, mid, b));
        let s = (NodeTau::at(d, mid), left, left + 1);
        self.arena[i as usize].split = Some(s);
        s
    }
}

/// The inputs of one [`integrate_variances`] call.
struct Joint<'a, const N: usize> {
    d: &'a Dynamics,
    p: &'a [[[f64; 6]; 6]; N],
    noise: &'a [(f64, f64); N],
}

impl<const N: usize> Joint<'_, N> {
    /// [`panel`] for the covariances of `active` (a bit per covariance) on the memo's panel
    /// `node` over [a, b]: each one's nodes, test and sums as there; the ones that need it are
    /// refined together.
    #[allow(clippy::too_many_arguments)]
    fn panel(
        &self,
        memo: &mut NodeMemo,
        node: u32,
        a: f64,
        b: f64,
        va: &[[f64; 3]; N],
        vb: &[[f64; 3]; N],
        depth: u32,
        active: u32,
        out: &mut [[f64; 3]; N],
    ) {
        let half = 0.5 * (b - a);
        let mid = 0.5 * (a + b);
        let panel = &memo.arena[node as usize].nodes;
        // Node j has weight GL8_W[j / 2].
        let weights: [f64; 8] = std::array::from_fn(|j| half * GL8_W[j / 2]);
        let mut refine = 0u32;
        for s in 0..N {
            if active & (1 << s) == 0 {
                continue;
            }
            let (v2, u2) = self.noise[s];
            let nodes = panel.variances(&self.p[s], v2, u2);
            let mut accept = true;
            for (i, axis) in nodes.iter().enumerate() {
                let lo_end = va[s][i].min(vb[s][i]);
                let mut lo = lo_end;
                let mut hi = va[s][i].max(vb[s][i]);
                for &v in axis {
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
                if hi <= NEGLIGIBLE_VARIANCE_ARCSEC2 {
                    continue;
                }
                if hi > MAX_PANEL_RATIO * lo.max(0.0) || lo < lo_end * (1.0 - 1e-9) {
                    accept = false;
                }
            }
            if !accept && depth < MAX_DEPTH && half > 0.0 {
                refine |= 1 << s;
                continue;
            }
            // The sums run over the nodes in order.
            for (i, axis) in nodes.iter().enumerate() {
                for (&v, hw) in axis.iter().zip(&weights) {
                    out[s][i] += hw * v.max(0.0);
                }
            }
        }
        if refine == 0 {
            return;
        }
        let (m, left, right) = memo.split(self.d, node, a, b);
        let mut vm = [[0.0; 3]; N];
        for s in 0..N {
            if refine & (1 << s) != 0 {
                vm[s] = theta_variances_at(&self.p[s], &m, self.noise[s].0, self.noise[s].1);
            }
        }
        self.panel(memo, left, a, mid, va, &vm, depth + 1, refine, out);
        self.panel(memo, right, mid, b, &vm, vb, depth + 1, refine, out);
    }
}

#[cfg(test)]
mod tests {
    //! The quadrature against closed forms: the pitch variance is a cubic in τ (integrated
    //! exactly by Gauss–Legendre), and √(a + bτ) has a closed-form integral; the roll variance
    //! for a diagonal P and σ_u = 0 is cos²·P₁₁ + sin²·P₃₃ + σ_v²τ.
    use super::*;

    fn d(sv: f64, su: f64, w: f64) -> Dynamics {
        Dynamics {
            sigma_v: sv,
            sigma_u: su,
            orbit_rate_rad_s: w,
            coupling_sign: 1.0,
        }
    }

    /// The node shortcut equals the general transition and process-noise functions.
    #[test]
    fn node_values_equal_the_general_functions() {
        for &w in &[0.0, 7.29e-5, 1.1e-3] {
            for &k in &[1.0, -1.0] {
                let dy = Dynamics {
                    sigma_v: 0.1,
                    sigma_u: 3e-5,
                    orbit_rate_rad_s: w,
                    coupling_sign: k,
                };
                for i in 0..400 {
                    let tau = 1e-3 * 1.05f64.powi(i);
                    let n = node_values(&dy, tau);
                    let tr = dy.transition(tau);
                    let q = dy.process_noise(tau);
                    let general = [
                        tr.c,
                        tr.ks,
                        tr.p,
                        tr.kq,
                        tau,
                        q.roll_yaw_theta,
                        q.pitch_theta,
                    ];
                    for (a, b) in n.iter().zip(&general) {
                        assert!(
                            (a - b).abs() <= 1e-14 * b.abs().max(1e-300) + 1e-15,
                            "w {w} τ {tau}: {a} vs {b}"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn variance_integrals_are_exact() {
        let dy = d(0.1, 1e-4, 7.29e-5);
        let mut p = Mat6::zeros();
        for i in 0..6 {
            p[(i, i)] = if i % 2 == 0 { 4.0 } else { 1e-6 };
        }
        p[(2, 3)] = 1e-4;
        p[(3, 2)] = 1e-4;
        let t = 3000.0;
        let r = integrate(&dy, &p, 0.0, t);
        // Pitch: P₂₂ − 2τP₂₃ + τ²P₃₃ + σ_v²τ + σ_u²τ³/3.
        let exact = 4.0 * t - 1e-4 * t * t
            + 1e-6 * t.powi(3) / 3.0
            + 0.01 * t * t / 2.0
            + 1e-8 * t.powi(4) / 12.0;
        assert!(
            (r.variance[1] - exact).abs() < 1e-13 * exact,
            "{} {exact}",
            r.variance[1]
        );
        // Roll with σ_u = 0, no bias: P₁₁cos² + P₃₃sin² + σ_v²τ = 4 + 0.01τ (P₁₁ = P₃₃).
        let dy0 = d(0.1, 0.0, 1e-3);
        let mut p0 = Mat6::zeros();
        p0[(0, 0)] = 4.0;
        p0[(4, 4)] = 4.0;
        let r = integrate(&dy0, &p0, 0.0, 20_000.0);
        let exact = 4.0 * 20_000.0 + 0.005 * 20_000f64.powi(2);
        assert!((r.variance[0] - exact).abs() < 1e-13 * exact);
        assert!((r.variance[2] - exact).abs() < 1e-13 * exact);
    }

    #[test]
    fn sigma_integral_of_a_steep_square_root_is_accurate() {
        // Pitch with only σ_v: σ² = P₂₂ + σ_v²τ, ∫√ = (2/3σ_v²)[(P₂₂+σ_v²T)^{3/2} − P₂₂^{3/2}].
        // P₂₂ = 1e-6 and σ_v²T = 1e4: a ratio of 1e10 across the interval.
        let dy = d(1.0, 0.0, 7.29e-5);
        let mut p = Mat6::zeros();
        for i in [0, 2, 4] {
            p[(i, i)] = 1e-6;
        }
        let t = 1e4;
        let r = integrate(&dy, &p, 0.0, t);
        let exact = 2.0 / 3.0 * ((1e-6 + t).powf(1.5) - 1e-9);
        assert!(
            (r.sigma[1] - exact).abs() < 1e-12 * exact,
            "{} {exact}",
            r.sigma[1]
        );
        // A sub-window.
        let r = integrate(&dy, &p, 100.0, 400.0);
        let exact = 2.0 / 3.0 * ((1e-6 + 400.0f64).powf(1.5) - (1e-6 + 100.0f64).powf(1.5));
        assert!((r.sigma[1] - exact).abs() < 1e-12 * exact);
    }
}
