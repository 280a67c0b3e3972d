//! Several heads: their joint availability, and the search for the directions of the free ones.
//!
//! **Joint availability** of a set of heads, per date: the fraction of the orbit with at least
//! one head available (the union of their available sets — exactly `pads availability`'s
//! `any_available_fraction` for the same heads), with at least two, and the longest interval
//! with none; over several dates the mean (and the worst date's at-least-one figure, and the
//! longest no-head interval of any date).
//!
//! **Search.** Fixed heads keep their boresights; each free head takes one of the candidate
//! directions (the map's grid) outside the excluded cones and at least `min_separation_deg`
//! from every other head. The score is lexicographic: for [`Objective::AtLeastOne`] the mean
//! at-least-one fraction, then the at-least-two fraction, then the shorter longest no-head
//! interval; [`Objective::AtLeastTwo`] swaps the first two. With one free head every feasible
//! candidate is evaluated (the optimum on the grid). With more, each of `starts` starts places
//! the first free head at one of the best single-head directions (the starts at least 25° and
//! the separation apart), the others greedily, then improves one head at a time over every
//! feasible candidate until no move helps (coordinate ascent, at most [`MAX_ROUNDS`] rounds).
//! Every complete placement evaluated is ranked; the result is the best of them all — never a
//! placement worse than one evaluated — with the runners-up (how flat the optimum is) and, for
//! each free head of the best placement, how far it can move before the primary figure drops
//! by `tolerance_loss`.

use super::grid::angle_between_deg;
use super::map::{MountDirection, MountSky, direction_figures};
use super::{Cancelled, MAX_DIRECTION_ORBITS, MountDate, MountInputs};
use crate::catalog::PreparedCatalog;
use crate::error::ScenarioError;
use crate::rules::{FieldRule, json_number};
use crate::tracker::arcs::ArcSet;
use crate::tracker::fixed_head::{HeadConfig, HeadScratch};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::f64::consts::TAU;

/// `heads`: number of heads of a placement.
pub const HEADS: FieldRule = FieldRule::range(
    "heads",
    "",
    2.0,
    4.0,
    "2",
    "place-heads: number of heads, the fixed ones included (at least one free)",
)
.whole();

/// `min_separation_deg`: smallest angle between two heads.
pub const MIN_SEPARATION: FieldRule = FieldRule::range(
    "min_separation_deg",
    "deg",
    0.0,
    180.0,
    "0",
    "place-heads: smallest angle between a free head's boresight and any other head's (fixed heads are taken as given)",
)
.exclusive_max();

/// `exclude[].half_angle_deg`: half-angle of an excluded cone.
pub const EXCLUSION_HALF_ANGLE: FieldRule = FieldRule::range(
    "exclude[].half_angle_deg",
    "deg",
    0.0,
    180.0,
    "—",
    "place-heads: half-angle of a cone of body directions no free head may point into (`--exclude x,y,z,half_angle`)",
)
.exclusive_min()
.exclusive_max();

/// Most rounds of coordinate ascent per start.
pub const MAX_ROUNDS: usize = 6;
/// Most starts of the search.
pub const MAX_STARTS: usize = 16;
/// Most runners-up reported.
pub const MAX_RUNNER_UPS: usize = 20;
/// Largest number of (placement, date) evaluations of one search.
pub const MAX_EVALUATION_ORBITS: usize = 20_000_000;
/// Smallest angle between two starts of the search, degrees (or the separation, if larger).
pub const START_SPREAD_DEG: f64 = 25.0;

/// What the search maximises first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(rename_all = "snake_case")]
pub enum Objective {
    /// At least one head available (then at least two, then the shorter no-head interval).
    #[default]
    AtLeastOne,
    /// At least two heads available (then at least one, then the shorter no-head interval).
    AtLeastTwo,
}

/// A cone of body directions no free head may point into (structure, radiators, …).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct ExclusionCone {
    /// The cone's axis in the body frame (need not be unit).
    pub axis_body: [f64; 3],
    /// Its half-angle, degrees.
    pub half_angle_deg: f64,
}

/// One head of a placement.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PlacementHead {
    /// Its settings; for a fixed head also its boresight.
    pub config: HeadConfig,
    /// Whether the boresight is given (`true`) or searched for.
    pub fixed: bool,
}

/// What to place and where it may go.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PlacementSpec {
    /// The heads (2–4, at least one free).
    pub heads: Vec<PlacementHead>,
    /// Candidate directions of the free heads (body frame, unit): the map's grid.
    pub candidates: Vec<[f64; 3]>,
    /// Smallest angle between a free head and any other head, degrees (fixed heads are taken
    /// as given, even if closer to each other).
    pub min_separation_deg: f64,
    /// Cones the free heads keep out of.
    pub exclusions: Vec<ExclusionCone>,
    /// What is maximised first.
    pub objective: Objective,
    /// Starts of the search (1–16).
    pub starts: usize,
    /// Runners-up to report (0–20).
    pub runner_ups: usize,
    /// Loss of the primary figure that bounds a head's move tolerance (e.g. 0.01 = 1 point).
    pub tolerance_loss: f64,
}

impl PlacementSpec {
    /// A spec with the default search settings (4 starts, 5 runners-up, 1-point tolerance).
    pub fn new(heads: Vec<PlacementHead>, candidates: Vec<[f64; 3]>) -> Self {
        Self {
            heads,
            candidates,
            min_separation_deg: 0.0,
            exclusions: vec![],
            objective: Objective::AtLeastOne,
            starts: 4,
            runner_ups: 5,
            tolerance_loss: 0.01,
        }
    }

    /// Checks every field (naming it, with the value and the allowed range) and the work bound
    /// for `dates` dates.
    pub fn validate(&self, dates: usize) -> Result<(), Vec<ScenarioError>> {
        let mut e = Vec::new();
        if let Err(err) = HEADS.check(self.heads.len() as f64) {
            e.push(err);
        }
        if !self.heads.iter().any(|h| !h.fixed) {
            e.push(ScenarioError::new(
                "heads",
                format!("{} fixed", self.heads.len()),
                "at least one free head",
                "nothing to place",
            ));
        }
        for (i, h) in self.heads.iter().enumerate().filter(|(_, h)| h.fixed) {
            e.extend(not_a_direction(
                &format!("fixed[{i}]"),
                h.config.boresight_body,
            ));
        }
        if let Err(err) = MIN_SEPARATION.check(self.min_separation_deg) {
            e.push(err);
        }
        for (i, c) in self.exclusions.iter().enumerate() {
            if let Err(err) = EXCLUSION_HALF_ANGLE
                .check_at(&format!("exclude[{i}].half_angle_deg"), c.half_angle_deg)
            {
                e.push(err);
            }
            e.extend(not_a_direction(
                &format!("exclude[{i}].axis_body"),
                c.axis_body,
            ));
        }
        if self.candidates.is_empty() {
            e.push(ScenarioError::new(
                "candidates",
                "0 directions",
                "at least one",
                "no candidate directions",
            ));
        }
        if !(1..=MAX_STARTS).contains(&self.starts) {
            e.push(ScenarioError::new(
                "starts",
                self.starts.to_string(),
                format!("1 ≤ x ≤ {MAX_STARTS}"),
                "out of range",
            ));
        }
        if self.runner_ups > MAX_RUNNER_UPS {
            e.push(ScenarioError::new(
                "runner_ups",
                self.runner_ups.to_string(),
                format!("0 ≤ x ≤ {MAX_RUNNER_UPS}"),
                "out of range",
            ));
        }
        if !(self.tolerance_loss.is_finite()
            && self.tolerance_loss > 0.0
            && self.tolerance_loss < 1.0)
        {
            e.push(ScenarioError::new(
                "tolerance_loss",
                json_number(self.tolerance_loss),
                "0 < x < 1",
                "out of range",
            ));
        }
        if e.is_empty() {
            let (orbits, evaluations) = self.work(dates);
            if orbits > MAX_DIRECTION_ORBITS {
                e.push(ScenarioError::new(
                    "(placement)",
                    format!("{orbits} direction-orbits"),
                    format!("at most {MAX_DIRECTION_ORBITS} (directions × dates × head kinds)"),
                    "too much work: coarsen the resolution or use fewer dates",
                ));
            } else if evaluations > MAX_EVALUATION_ORBITS {
                e.push(ScenarioError::new(
                    "(placement)",
                    format!("up to {evaluations} placement-orbits"),
                    format!("at most {MAX_EVALUATION_ORBITS} (evaluations × dates)"),
                    "too much work: coarsen the resolution, use fewer dates or fewer starts",
                ));
            }
        }
        if e.is_empty() { Ok(()) } else { Err(e) }
    }

    /// (direction-orbits of the candidates' availability, the most placement-orbits the
    /// search can evaluate) for `dates` dates.
    fn work(&self, dates: usize) -> (usize, usize) {
        let free = self.heads.iter().filter(|h| !h.fixed).count();
        let n = self.candidates.len();
        let kinds = distinct_settings(&self.heads).len();
        let evaluations = if free <= 1 {
            n
        } else {
            self.starts * free * n * (1 + MAX_ROUNDS) + free * n
        };
        (n * dates * kinds, evaluations * dates)
    }
}

/// The error for a vector that is no direction (zero, tiny or not finite), if it is one.
fn not_a_direction(field: &str, v: [f64; 3]) -> Option<ScenarioError> {
    let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    (!(norm.is_finite() && norm > 1e-6)).then(|| {
        ScenarioError::new(
            field,
            format!("{v:?}"),
            "a direction (finite, length > 1e-6)",
            "no direction",
        )
    })
}

/// The settings of a head other than its boresight, as a comparable key.
fn settings_key(h: &HeadConfig) -> HeadConfig {
    HeadConfig {
        boresight_body: [0.0; 3],
        ..h.clone()
    }
}

fn distinct_settings(heads: &[PlacementHead]) -> Vec<HeadConfig> {
    let mut out: Vec<HeadConfig> = Vec::new();
    for h in heads {
        let k = settings_key(&h.config);
        if !out.contains(&k) {
            out.push(k);
        }
    }
    out
}

/// Joint figures of a set of heads.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct JointFigures {
    /// Fraction of the time with at least one head available (mean over the dates).
    pub at_least_one_fraction: f64,
    /// Fraction of the time with at least two heads available (mean over the dates).
    pub at_least_two_fraction: f64,
    /// The smallest one-orbit at-least-one fraction of any date.
    pub worst_at_least_one_fraction: f64,
    /// Longest interval with no head available, on any date, s.
    pub max_combined_outage_s: f64,
}

/// Joint figures from each head's available set on each date (`sets[head][date]`).
pub fn joint_figures(sets: &[&[ArcSet]], rate_rad_s: f64) -> JointFigures {
    let dates = sets.first().map_or(0, |s| s.len());
    let mut f = JointFigures {
        at_least_one_fraction: 0.0,
        at_least_two_fraction: 0.0,
        worst_at_least_one_fraction: f64::INFINITY,
        max_combined_outage_s: 0.0,
    };
    let mut refs: Vec<&ArcSet> = Vec::with_capacity(sets.len());
    for d in 0..dates {
        refs.clear();
        refs.extend(sets.iter().map(|s| &s[d]));
        let any = ArcSet::covered_by_at_least(&refs, 1);
        let one = any.measure() / TAU;
        let two = if refs.len() >= 2 {
            ArcSet::covered_by_at_least(&refs, 2).measure() / TAU
        } else {
            0.0
        };
        f.at_least_one_fraction += one;
        f.at_least_two_fraction += two;
        f.worst_at_least_one_fraction = f.worst_at_least_one_fraction.min(one);
        f.max_combined_outage_s = f
            .max_combined_outage_s
            .max(any.complement().longest_wrapping_arc() / rate_rad_s);
    }
    let n = dates.max(1) as f64;
    f.at_least_one_fraction /= n;
    f.at_least_two_fraction /= n;
    f
}

/// One head of a reported placement.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PlacedHead {
    /// Whether it was fixed.
    pub fixed: bool,
    /// Its own map figures at its boresight (boresight, azimuth, elevation included).
    pub figures: MountDirection,
}

/// A placement and its figures.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Placement {
    /// Every head, in the order given.
    pub heads: Vec<PlacedHead>,
    /// Their joint figures.
    pub joint: JointFigures,
}

/// The result of a search.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct PlacementResult {
    /// What was maximised first.
    pub objective: Objective,
    /// The dates.
    pub dates: Vec<MountDate>,
    /// The best placement evaluated.
    pub best: Placement,
    /// The next best distinct placements evaluated, best first.
    pub runner_ups: Vec<Placement>,
    /// Per head of the best placement: how far (degrees) it can move, the others staying, before
    /// the primary figure falls by more than `tolerance_loss` — the angle to the nearest
    /// feasible candidate that loses more (`None`: fixed, or no feasible candidate loses that
    /// much). Resolution: the grid spacing.
    pub move_tolerance_deg: Vec<Option<f64>>,
    /// The loss that bounds the tolerance.
    pub tolerance_loss: f64,
    /// Distinct complete placements evaluated.
    pub evaluated: usize,
    /// Candidate directions outside the excluded cones.
    pub feasible_candidates: usize,
}

/// Why a search produced no placement.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlacementError {
    /// Invalid spec.
    #[error("invalid placement: {0:?}")]
    Invalid(Vec<ScenarioError>),
    /// No candidate satisfies the exclusions and separations.
    #[error("no placement satisfies the exclusions and the minimum separation")]
    Infeasible,
    /// Stopped by the progress callback.
    #[error(transparent)]
    Cancelled(#[from] Cancelled),
}

/// The score of joint figures under an objective (larger is better).
fn score(f: &JointFigures, objective: Objective) -> [f64; 3] {
    match objective {
        Objective::AtLeastOne => [
            f.at_least_one_fraction,
            f.at_least_two_fraction,
            -f.max_combined_outage_s,
        ],
        Objective::AtLeastTwo => [
            f.at_least_two_fraction,
            f.at_least_one_fraction,
            -f.max_combined_outage_s,
        ],
    }
}

fn cmp_score(a: &[f64; 3], b: &[f64; 3]) -> std::cmp::Ordering {
    a[0].total_cmp(&b[0])
        .then(a[1].total_cmp(&b[1]))
        .then(a[2].total_cmp(&b[2]))
}

/// The search's state: the candidates' availability, the evaluations made and the ranking.
struct Search<'a> {
    spec: &'a PlacementSpec,
    rate_rad_s: f64,
    /// Per head: its settings group.
    group: Vec<usize>,
    /// Per free-head group, per candidate: per-date available sets (empty if infeasible).
    sets: Vec<Vec<Vec<ArcSet>>>,
    /// Per free-head group, per candidate: the single-head figures.
    figures: Vec<Vec<Option<MountDirection>>>,
    /// Per fixed head (index into heads): per-date sets and figures.
    fixed: HashMap<usize, (Vec<ArcSet>, MountDirection)>,
    /// Candidates outside every excluded cone.
    allowed: Vec<bool>,
    /// Indices of the free heads.
    free: Vec<usize>,
    cache: HashMap<Vec<usize>, JointFigures>,
    /// Best distinct placements: (score, canonical assignment, figures), best first.
    top: Vec<([f64; 3], Vec<usize>, JointFigures)>,
    keep: usize,
    evaluated: usize,
    bound: usize,
}

impl Search<'_> {
    fn direction(&self, head: usize, assignment: &[usize]) -> [f64; 3] {
        match self.free.iter().position(|&f| f == head) {
            Some(j) => self.spec.candidates[assignment[j]],
            None => self.spec.heads[head].config.boresight_body,
        }
    }

    /// Whether free head `j` may take candidate `c` with the other placed heads (`placed[j']`
    /// for free heads, every fixed head).
    fn feasible(&self, j: usize, c: usize, assignment: &[usize], placed: &[bool]) -> bool {
        if !self.allowed[c] {
            return false;
        }
        let d = self.spec.candidates[c];
        for (h, head) in self.spec.heads.iter().enumerate() {
            let other = match self.free.iter().position(|&f| f == h) {
                Some(jj) if jj == j || !placed[jj] => continue,
                Some(jj) => {
                    if assignment[jj] == c {
                        return false;
                    }
                    self.spec.candidates[assignment[jj]]
                }
                None => head.config.boresight_body,
            };
            if angle_between_deg(d, other) < self.spec.min_separation_deg {
                return false;
            }
        }
        true
    }

    /// The assignment with interchangeable free heads (same settings) in ascending candidate
    /// order: one key per distinct placement.
    fn canonical(&self, assignment: &[usize]) -> Vec<usize> {
        let mut out = assignment.to_vec();
        let groups: Vec<usize> = self.free.iter().map(|&h| self.group[h]).collect();
        for g in 0..self.sets.len() {
            let idx: Vec<usize> = (0..out.len()).filter(|&j| groups[j] == g).collect();
            let mut vals: Vec<usize> = idx.iter().map(|&j| out[j]).collect();
            vals.sort_unstable();
            for (&j, v) in idx.iter().zip(vals) {
                out[j] = v;
            }
        }
        out
    }

    /// Joint figures of the heads placed (all fixed heads, the free heads with `placed`).
    fn joint(&self, assignment: &[usize], placed: &[bool]) -> JointFigures {
        let mut sets: Vec<&[ArcSet]> = Vec::with_capacity(self.spec.heads.len());
        for (h, head) in self.spec.heads.iter().enumerate() {
            if head.fixed {
                sets.push(&self.fixed[&h].0);
            } else {
                let j = self.free.iter().position(|&f| f == h).expect("free head");
                if placed[j] {
                    sets.push(&self.sets[self.group[h]][assignment[j]]);
                }
            }
        }
        joint_figures(&sets, self.rate_rad_s)
    }

    /// Evaluates a complete placement (once per distinct placement), ranks it and reports it to
    /// `observer`.
    fn evaluate(
        &mut self,
        assignment: &[usize],
        observer: &mut dyn FnMut(&[[f64; 3]], &JointFigures),
        progress: &mut dyn FnMut(usize, usize) -> bool,
        done_before: usize,
        total: usize,
    ) -> Result<[f64; 3], Cancelled> {
        let key = self.canonical(assignment);
        if let Some(f) = self.cache.get(&key) {
            return Ok(score(f, self.spec.objective));
        }
        let all = vec![true; assignment.len()];
        let f = self.joint(&key, &all);
        let s = score(&f, self.spec.objective);
        let dirs: Vec<[f64; 3]> = (0..self.spec.heads.len())
            .map(|h| self.direction(h, &key))
            .collect();
        observer(&dirs, &f);
        self.cache.insert(key.clone(), f);
        self.evaluated += 1;
        // Rank: score descending, then key ascending (deterministic among ties).
        let pos = self
            .top
            .iter()
            .position(|(ts, tk, _)| cmp_score(&s, ts).then(tk.cmp(&key)).is_gt())
            .unwrap_or(self.top.len());
        if pos < self.keep {
            self.top.insert(pos, (s, key, f));
            self.top.truncate(self.keep);
        }
        if self.evaluated % 64 == 0 {
            let done = (done_before + self.evaluated).min(total);
            if !progress(done, total) {
                return Err(Cancelled { done, total });
            }
        }
        Ok(s)
    }

    /// The best feasible candidate for free head `j` given the others, evaluating complete
    /// placements; `None` if none is feasible.
    fn best_move(
        &mut self,
        j: usize,
        assignment: &mut [usize],
        observer: &mut dyn FnMut(&[[f64; 3]], &JointFigures),
        progress: &mut dyn FnMut(usize, usize) -> bool,
        done_before: usize,
        total: usize,
    ) -> Result<Option<(usize, [f64; 3])>, Cancelled> {
        let placed = vec![true; assignment.len()];
        let mut best: Option<(usize, [f64; 3])> = None;
        let keep = assignment[j];
        for c in 0..self.spec.candidates.len() {
            if !self.feasible(j, c, assignment, &placed) {
                continue;
            }
            assignment[j] = c;
            let s = self.evaluate(assignment, observer, progress, done_before, total)?;
            if best.is_none_or(|(_, bs)| cmp_score(&s, &bs).is_gt()) {
                best = Some((c, s));
            }
        }
        assignment[j] = keep;
        Ok(best)
    }
}

/// [`place_heads`] reporting every complete placement it evaluates to `observer` (boresights of
/// every head in order, joint figures) — for tests and tools that want the whole search.
pub fn place_heads_observed(
    dates: &[MountDate],
    catalog: &PreparedCatalog,
    spec: &PlacementSpec,
    progress: &mut dyn FnMut(usize, usize) -> bool,
    observer: &mut dyn FnMut(&[[f64; 3]], &JointFigures),
) -> Result<PlacementResult, PlacementError> {
    spec.validate(dates.len())
        .map_err(PlacementError::Invalid)?;
    let kinds = distinct_settings(&spec.heads);
    let group: Vec<usize> = spec
        .heads
        .iter()
        .map(|h| {
            let k = settings_key(&h.config);
            kinds.iter().position(|x| *x == k).expect("listed")
        })
        .collect();
    let free: Vec<usize> = (0..spec.heads.len())
        .filter(|&h| !spec.heads[h].fixed)
        .collect();
    let unit = |a: [f64; 3]| {
        let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
        [a[0] / n, a[1] / n, a[2] / n]
    };
    let allowed: Vec<bool> = spec
        .candidates
        .iter()
        .map(|&c| {
            spec.exclusions
                .iter()
                .all(|e| angle_between_deg(c, unit(e.axis_body)) > e.half_angle_deg)
        })
        .collect();
    let feasible_candidates = allowed.iter().filter(|&&a| a).count();
    let (orbits_work, eval_work) = spec.work(dates.len());
    let total = orbits_work / dates.len().max(1) + eval_work / dates.len().max(1);
    let mut done = 0usize;

    // The candidates' and fixed heads' availability.
    let skies: Vec<MountSky> = kinds
        .iter()
        .map(|k| {
            MountSky::new(
                &MountInputs {
                    head: k.clone(),
                    dates: dates.to_vec(),
                },
                catalog,
            )
        })
        .collect();
    let mut scratch = HeadScratch::default();
    let free_groups: Vec<bool> = (0..kinds.len())
        .map(|g| free.iter().any(|&h| group[h] == g))
        .collect();
    let mut sets = vec![Vec::new(); kinds.len()];
    let mut figures = vec![Vec::new(); kinds.len()];
    for g in 0..kinds.len() {
        if !free_groups[g] {
            continue;
        }
        for (c, &b) in spec.candidates.iter().enumerate() {
            if allowed[c] {
                let orbits = skies[g].head_orbits(b, &mut scratch);
                figures[g].push(Some(direction_figures(b, &orbits)));
                sets[g].push(orbits.into_iter().map(|o| o.available).collect());
            } else {
                figures[g].push(None);
                sets[g].push(Vec::new());
            }
            done += 1;
            if !progress(done.min(total), total) {
                return Err(Cancelled { done, total }.into());
            }
        }
    }
    let mut fixed = HashMap::new();
    for &h in (0..spec.heads.len())
        .filter(|h| spec.heads[*h].fixed)
        .collect::<Vec<_>>()
        .iter()
    {
        let b = super::grid::normalised(spec.heads[h].config.boresight_body);
        let orbits = skies[group[h]].head_orbits(b, &mut scratch);
        let fig = direction_figures(b, &orbits);
        fixed.insert(h, (orbits.into_iter().map(|o| o.available).collect(), fig));
    }
    let mut heads = spec.heads.clone();
    for h in heads.iter_mut().filter(|h| h.fixed) {
        h.config.boresight_body = super::grid::normalised(h.config.boresight_body);
    }
    let spec_n = PlacementSpec {
        heads,
        ..spec.clone()
    };
    let mut search = Search {
        spec: &spec_n,
        rate_rad_s: dates[0].orbit.rate_rad_s(),
        group,
        sets,
        figures,
        fixed,
        allowed,
        free: free.clone(),
        cache: HashMap::new(),
        top: Vec::new(),
        keep: spec.runner_ups + 1,
        evaluated: 0,
        bound: eval_work / dates.len().max(1),
    };
    let nf = free.len();
    let n = spec.candidates.len();

    if nf == 1 {
        let mut a = vec![0usize];
        search.best_move(0, &mut a, observer, progress, done, total)?;
    } else {
        // Starts: the best single-head directions of the first free head, spread apart.
        let g0 = search.group[free[0]];
        let none = vec![false; nf];
        let mut ranked: Vec<usize> = (0..n)
            .filter(|&c| search.feasible(0, c, &vec![0; nf], &none))
            .collect();
        ranked.sort_by(|&a, &b| {
            let (fa, fb) = (
                search.figures[g0][a].as_ref().expect("allowed"),
                search.figures[g0][b].as_ref().expect("allowed"),
            );
            fb.available_fraction
                .total_cmp(&fa.available_fraction)
                .then(fa.max_outage_s.total_cmp(&fb.max_outage_s))
                .then(a.cmp(&b))
        });
        let spread = START_SPREAD_DEG.max(spec.min_separation_deg);
        let mut starts: Vec<usize> = Vec::new();
        for &c in &ranked {
            if starts.len() == spec.starts {
                break;
            }
            if starts
                .iter()
                .all(|&s| angle_between_deg(spec.candidates[s], spec.candidates[c]) >= spread)
            {
                starts.push(c);
            }
        }
        for &start in &starts {
            // Greedy: the other free heads one by one, each the best given those placed.
            let mut a = vec![0usize; nf];
            let mut placed = vec![false; nf];
            a[0] = start;
            placed[0] = true;
            let mut ok = true;
            for j in 1..nf {
                let mut best: Option<(usize, [f64; 3])> = None;
                for c in 0..n {
                    if !search.feasible(j, c, &a, &placed) {
                        continue;
                    }
                    a[j] = c;
                    placed[j] = true;
                    let s = score(&search.joint(&a, &placed), spec.objective);
                    placed[j] = false;
                    if best.is_none_or(|(_, bs)| cmp_score(&s, &bs).is_gt()) {
                        best = Some((c, s));
                    }
                }
                match best {
                    Some((c, _)) => {
                        a[j] = c;
                        placed[j] = true;
                    }
                    None => {
                        ok = false;
                        break;
                    }
                }
            }
            if !ok {
                continue;
            }
            // Coordinate ascent over complete placements.
            let mut current = search.evaluate(&a, observer, progress, done, total)?;
            for _ in 0..MAX_ROUNDS {
                let mut moved = false;
                for j in 0..nf {
                    if let Some((c, s)) =
                        search.best_move(j, &mut a, observer, progress, done, total)?
                    {
                        if cmp_score(&s, &current).is_gt() {
                            a[j] = c;
                            current = s;
                            moved = true;
                        }
                    }
                }
                if !moved {
                    break;
                }
            }
        }
    }
    if search.top.is_empty() {
        return Err(PlacementError::Infeasible);
    }
    // Move tolerance of each free head of the best placement.
    let best_key = search.top[0].1.clone();
    let best_primary = search.top[0].0[0];
    let mut move_tolerance_deg = vec![None; spec.heads.len()];
    for j in 0..nf {
        let mut a = best_key.clone();
        let here = spec.candidates[a[j]];
        let placed = vec![true; nf];
        let mut nearest: Option<f64> = None;
        for c in 0..n {
            if !search.feasible(j, c, &a, &placed) {
                continue;
            }
            a[j] = c;
            let s = search.evaluate(&a, observer, progress, done, total)?;
            if s[0] < best_primary - spec.tolerance_loss {
                let d = angle_between_deg(here, spec.candidates[c]);
                nearest = Some(nearest.map_or(d, |x: f64| x.min(d)));
            }
        }
        move_tolerance_deg[free[j]] = nearest;
    }
    debug_assert!(search.evaluated <= search.bound + nf * n);
    progress(total, total);
    let placement = |key: &[usize], joint: &JointFigures| Placement {
        heads: (0..spec.heads.len())
            .map(|h| match search.free.iter().position(|&f| f == h) {
                Some(j) => PlacedHead {
                    fixed: false,
                    figures: search.figures[search.group[h]][key[j]]
                        .clone()
                        .expect("allowed"),
                },
                None => PlacedHead {
                    fixed: true,
                    figures: search.fixed[&h].1.clone(),
                },
            })
            .collect(),
        joint: *joint,
    };
    let best = placement(&search.top[0].1, &search.top[0].2);
    let runner_ups = search.top[1..]
        .iter()
        .map(|(_, k, f)| placement(k, f))
        .collect();
    Ok(PlacementResult {
        objective: spec.objective,
        dates: dates.to_vec(),
        best,
        runner_ups,
        move_tolerance_deg,
        tolerance_loss: spec.tolerance_loss,
        evaluated: search.evaluated,
        feasible_candidates,
    })
}

/// Searches the free heads' directions (see the module documentation).
pub fn place_heads(
    dates: &[MountDate],
    catalog: &PreparedCatalog,
    spec: &PlacementSpec,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<PlacementResult, PlacementError> {
    place_heads_observed(dates, catalog, spec, progress, &mut |_, _| {})
}

/// The joint figures of given heads (each with its own settings and boresight) over `dates`.
pub fn joint_availability(
    dates: &[MountDate],
    catalog: &PreparedCatalog,
    heads: &[HeadConfig],
) -> JointFigures {
    let mut scratch = HeadScratch::default();
    let sets: Vec<Vec<ArcSet>> = heads
        .iter()
        .map(|h| {
            let sky = MountSky::new(
                &MountInputs {
                    head: h.clone(),
                    dates: dates.to_vec(),
                },
                catalog,
            );
            sky.head_orbits(h.boresight_body, &mut scratch)
                .into_iter()
                .map(|o| o.available)
                .collect()
        })
        .collect();
    let refs: Vec<&[ArcSet]> = sets.iter().map(|s| s.as_slice()).collect();
    joint_figures(&refs, dates[0].orbit.rate_rad_s())
}
