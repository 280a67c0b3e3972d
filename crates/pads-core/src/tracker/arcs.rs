//! Sets of orbit-angle arcs on the circle [0, 2π): the availability of body-fixed and
//! two-axis trackers is built from them.
//!
//! An [`ArcSet`] is a sorted list of disjoint half-open arcs [start, end) with
//! 0 ≤ start < end ≤ 2π; an arc through 0 is stored as two pieces.

use std::f64::consts::TAU;

/// A set of disjoint arcs of orbit angle, radians.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ArcSet {
    arcs: Vec<(f64, f64)>,
}

/// The arc where A + R·cos(α − φ) ≥ c, as (centre φ, half-width), or `None` if empty;
/// half-width π means the whole circle.
pub fn cosine_arc(a: f64, r: f64, phi: f64, c: f64) -> Option<(f64, f64)> {
    if r <= 1e-15 {
        return (a >= c).then_some((0.0, std::f64::consts::PI));
    }
    let kappa = (c - a) / r;
    if kappa <= -1.0 {
        Some((0.0, std::f64::consts::PI))
    } else if kappa > 1.0 {
        None
    } else {
        Some((phi, kappa.acos()))
    }
}

impl ArcSet {
    /// The empty set.
    pub fn empty() -> Self {
        Self { arcs: vec![] }
    }

    /// The whole circle.
    pub fn full() -> Self {
        Self {
            arcs: vec![(0.0, TAU)],
        }
    }

    /// The arc of half-width `half_width` about `centre` (radians; half-width ≥ π = full).
    pub fn centred(centre: f64, half_width: f64) -> Self {
        let (pieces, n) = centred_pieces(centre, half_width);
        Self {
            arcs: pieces[..n].to_vec(),
        }
    }

    /// The arcs, sorted and disjoint.
    pub fn arcs(&self) -> &[(f64, f64)] {
        &self.arcs
    }

    /// Total angle covered, radians.
    pub fn measure(&self) -> f64 {
        self.arcs.iter().map(|(a, b)| b - a).sum()
    }

    /// Whether α (radians, any value) is in the set.
    pub fn contains(&self, alpha: f64) -> bool {
        let a = alpha.rem_euclid(TAU);
        self.arcs.iter().any(|&(s, e)| a >= s && a < e)
    }

    /// The complement on [0, 2π).
    pub fn complement(&self) -> Self {
        let mut out = Vec::new();
        let mut cursor = 0.0;
        for &(s, e) in &self.arcs {
            if s > cursor {
                out.push((cursor, s));
            }
            cursor = e;
        }
        if cursor < TAU {
            out.push((cursor, TAU));
        }
        Self { arcs: out }
    }

    /// The intersection with another set.
    pub fn intersect(&self, other: &ArcSet) -> Self {
        let mut out = Vec::new();
        let (mut i, mut j) = (0, 0);
        while i < self.arcs.len() && j < other.arcs.len() {
            let (a0, a1) = self.arcs[i];
            let (b0, b1) = other.arcs[j];
            let (s, e) = (a0.max(b0), a1.min(b1));
            if s < e {
                out.push((s, e));
            }
            if a1 < b1 {
                i += 1;
            } else {
                j += 1;
            }
        }
        Self { arcs: out }
    }

    /// The set where at least `k` of `arcs` (each given as centre, half-width) overlap, and the
    /// time-average of how many overlap (their total measure / 2π), and the fewest that
    /// overlap anywhere.
    pub fn at_least(arcs: &[(f64, f64)], k: usize) -> (Self, f64, usize) {
        Self::at_least_with(arcs, k, &mut SweepBuffers::default())
    }

    /// [`ArcSet::at_least`] with caller-owned buffers (for loops over many boresights).
    pub fn at_least_with(
        arcs: &[(f64, f64)],
        k: usize,
        buffers: &mut SweepBuffers,
    ) -> (Self, f64, usize) {
        let mut always = 0usize;
        buffers.clear();
        let mut total = 0.0;
        for &(c, h) in arcs {
            let (pieces, n) = centred_pieces(c, h);
            let pieces = &pieces[..n];
            total += measure_of(pieces);
            if pieces == [(0.0, TAU)] {
                always += 1;
                continue;
            }
            for &(s, e) in pieces {
                buffers.push(s, e);
            }
        }
        let (set, fewest) = buffers.sweep(always, k);
        (set, total / TAU, fewest)
    }

    /// Time-average number of `arcs` (centre, half-width) covering a point: their total
    /// measure / 2π, summed exactly as [`ArcSet::at_least`] sums it.
    pub fn mean_cover(arcs: &[(f64, f64)]) -> f64 {
        let mut total = 0.0;
        for &(c, h) in arcs {
            let (pieces, n) = centred_pieces(c, h);
            total += measure_of(&pieces[..n]);
        }
        total / TAU
    }

    /// The set covered by at least `k` (≥ 1) of `sets`; for `k = 1` their union.
    pub fn covered_by_at_least(sets: &[&ArcSet], k: usize) -> Self {
        let mut buffers = SweepBuffers::default();
        let mut always = 0usize;
        for set in sets {
            if set.arcs == [(0.0, TAU)] {
                always += 1;
                continue;
            }
            for &(s, e) in &set.arcs {
                buffers.push(s, e);
            }
        }
        buffers.sweep(always, k.max(1)).0
    }

    /// The set of the steps [i·2π/n, (i+1)·2π/n) of the circle for which `blocked` yields
    /// true (`n` values, in order); runs of consecutive steps are single arcs.
    pub fn from_steps(blocked: impl IntoIterator<Item = bool>, n: usize) -> Self {
        let h = TAU / n as f64;
        let edge = |i: usize| if i >= n { TAU } else { i as f64 * h };
        let mut arcs: Vec<(f64, f64)> = Vec::new();
        let mut run_start = None;
        for (i, b) in blocked.into_iter().take(n).enumerate() {
            match (b, run_start) {
                (true, None) => run_start = Some(i),
                (false, Some(s)) => {
                    arcs.push((edge(s), edge(i)));
                    run_start = None;
                }
                _ => {}
            }
        }
        if let Some(s) = run_start {
            arcs.push((edge(s), TAU));
        }
        Self { arcs }
    }

    /// Length of the longest arc, an arc through 0 (stored as two pieces) counting as one,
    /// radians (2π for the full circle, 0 for the empty set).
    pub fn longest_wrapping_arc(&self) -> f64 {
        let arcs = &self.arcs;
        if arcs.is_empty() {
            return 0.0;
        }
        if arcs.len() == 1 && arcs[0] == (0.0, TAU) {
            return TAU;
        }
        let mut longest = arcs.iter().map(|(a, b)| b - a).fold(0.0, f64::max);
        // Join the pieces through 0.
        if let (Some(first), Some(last)) = (arcs.first(), arcs.last()) {
            if first.0 == 0.0 && last.1 == TAU && arcs.len() > 1 {
                longest = longest.max(first.1 + (TAU - last.0));
            }
        }
        longest
    }

    /// The union with another set.
    pub fn union(&self, other: &ArcSet) -> Self {
        Self::covered_by_at_least(&[self, other], 1)
    }
}

/// The pieces of [`ArcSet::centred`] (one, or two for an arc through 0) and how many there are.
fn centred_pieces(centre: f64, half_width: f64) -> ([(f64, f64); 2], usize) {
    if half_width >= std::f64::consts::PI {
        return ([(0.0, TAU), (0.0, 0.0)], 1);
    }
    if half_width <= 0.0 {
        return ([(0.0, 0.0); 2], 0);
    }
    let start = (centre - half_width).rem_euclid(TAU);
    let end = start + 2.0 * half_width;
    if end <= TAU {
        ([(start, end), (0.0, 0.0)], 1)
    } else {
        ([(0.0, end - TAU), (start, TAU)], 2)
    }
}

/// Total length of sorted arcs, summed in order (as [`ArcSet::measure`]).
fn measure_of(arcs: &[(f64, f64)]) -> f64 {
    arcs.iter().map(|(a, b)| b - a).sum()
}

/// Buffers of the sweep over arc ends: the start and end angles, sorted separately.
#[derive(Debug, Clone, Default)]
pub struct SweepBuffers {
    starts: Vec<f64>,
    ends: Vec<f64>,
    tmp: Vec<f64>,
    counts: Vec<u32>,
}

impl SweepBuffers {
    fn clear(&mut self) {
        self.starts.clear();
        self.ends.clear();
    }

    /// Adds the arc [s, e) (0 ≤ s < e ≤ 2π; −0 counts as 0).
    fn push(&mut self, s: f64, e: f64) {
        self.starts.push(s + 0.0);
        self.ends.push(e + 0.0);
    }

    /// Sweeps the arcs pushed, with `always` more covering the whole circle: the set where at
    /// least `k` overlap and the fewest overlapping anywhere. Every event at an angle is applied
    /// before the arc that follows it is counted, so arcs [s, e) touching at a point do not
    /// overlap.
    fn sweep(&mut self, always: usize, k: usize) -> (ArcSet, usize) {
        sort_angles(&mut self.starts, &mut self.tmp, &mut self.counts);
        sort_angles(&mut self.ends, &mut self.tmp, &mut self.counts);
        let (starts, ends) = (&self.starts, &self.ends);
        let mut count = always as i64;
        let mut fewest = if starts.is_empty() {
            always
        } else {
            usize::MAX
        };
        let mut out: Vec<(f64, f64)> = Vec::new();
        let mut cursor = 0.0;
        // One pass over the merged events; the stretch [cursor, a) before each new angle a
        // has the count of every event before it.
        let mut segment = |cursor: f64, next: f64, count: i64, out: &mut Vec<(f64, f64)>| {
            fewest = fewest.min(count.max(0) as usize);
            if count >= k as i64 {
                match out.last_mut() {
                    Some(last) if last.1 == cursor => last.1 = next,
                    _ => out.push((cursor, next)),
                }
            }
        };
        let (mut i, mut j) = (0, 0);
        let (ns, ne) = (starts.len(), ends.len());
        while i < ns || j < ne {
            let take_start = j == ne || (i < ns && starts[i] <= ends[j]);
            let a = if take_start { starts[i] } else { ends[j] };
            if a > cursor {
                segment(cursor, a, count, &mut out);
                cursor = a;
            }
            if take_start {
                count += 1;
                i += 1;
            } else {
                count -= 1;
                j += 1;
            }
        }
        if cursor < TAU {
            segment(cursor, TAU, count, &mut out);
        }
        (ArcSet { arcs: out }, fewest)
    }
}

/// Sorts angles in [0, 2π] ascending: a counting pass into about as many equal buckets as
/// values (x ↦ ⌊x·B/2π⌋ is monotone, so buckets are in order), then insertion sort, which
/// only has to fix the order inside buckets — linear time for the spread-out arc ends.
fn sort_angles(v: &mut Vec<f64>, tmp: &mut Vec<f64>, counts: &mut Vec<u32>) {
    let n = v.len();
    if n < 64 {
        v.sort_unstable_by(f64::total_cmp);
        return;
    }
    let buckets = n.next_power_of_two();
    let scale = buckets as f64 / TAU;
    let bucket = |x: f64| ((x * scale) as usize).min(buckets - 1);
    counts.clear();
    counts.resize(buckets + 1, 0);
    for &x in v.iter() {
        counts[bucket(x) + 1] += 1;
    }
    for b in 0..buckets {
        counts[b + 1] += counts[b];
    }
    tmp.clear();
    tmp.resize(n, 0.0);
    for &x in v.iter() {
        let b = bucket(x);
        tmp[counts[b] as usize] = x;
        counts[b] += 1;
    }
    for i in 1..n {
        let x = tmp[i];
        let mut j = i;
        while j > 0 && tmp[j - 1] > x {
            tmp[j] = tmp[j - 1];
            j -= 1;
        }
        tmp[j] = x;
    }
    std::mem::swap(v, tmp);
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn centred_arcs_wrap_through_zero() {
        let a = ArcSet::centred(0.1, 0.2);
        assert_eq!(a.arcs().len(), 2);
        assert!((a.measure() - 0.4).abs() < 1e-12);
        assert!(a.contains(0.0) && a.contains(TAU - 0.05) && !a.contains(0.35));
    }

    #[test]
    fn complement_and_intersection() {
        let a = ArcSet::centred(1.0, 0.5);
        let c = a.complement();
        assert!((a.measure() + c.measure() - TAU).abs() < 1e-12);
        assert!(a.intersect(&c).arcs().is_empty());
        let b = ArcSet::centred(1.4, 0.5);
        assert!((a.intersect(&b).measure() - 0.6).abs() < 1e-12);
    }

    #[test]
    fn at_least_counts_overlaps() {
        let arcs = [(1.0, 0.5), (1.4, 0.5), (4.0, 0.1), (0.0, PI)];
        let (two, mean, fewest) = ArcSet::at_least(&arcs, 2);
        // the full-circle arc plus any other
        assert!((two.measure() - (1.4 + 0.2)).abs() < 1e-12, "{two:?}");
        assert!((mean - (1.0 + 1.0 + 0.2 + TAU) / TAU).abs() < 1e-12);
        assert_eq!(fewest, 1);
        let (three, _, _) = ArcSet::at_least(&arcs, 3);
        assert!((three.measure() - 0.6).abs() < 1e-12);
    }

    #[test]
    fn cosine_arc_solves_the_inequality() {
        // 0.2 + 0.5 cos(α − 1) ≥ 0.45 ⇔ cos(α − 1) ≥ 0.5 ⇔ |α − 1| ≤ π/3
        let (c, h) = cosine_arc(0.2, 0.5, 1.0, 0.45).unwrap();
        assert!((c - 1.0).abs() < 1e-15 && (h - PI / 3.0).abs() < 1e-12);
        assert!(cosine_arc(0.2, 0.5, 1.0, 0.8).is_none());
        assert_eq!(cosine_arc(0.2, 0.5, 1.0, -0.4).unwrap().1, PI);
    }

    fn old_union(a: &ArcSet, b: &ArcSet) -> ArcSet {
        a.complement().intersect(&b.complement()).complement()
    }

    /// The sweep union is exactly (bit for bit) the complement-of-intersection union it
    /// replaced, on random sets with touching, nested, wrapping and full arcs.
    #[test]
    fn sweep_union_equals_complement_union() {
        let mut x = 12345u64;
        let mut uniform = || {
            x = x.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..2000 {
            let mut sets = Vec::new();
            for _ in 0..3 {
                let mut s = ArcSet::empty();
                for _ in 0..(uniform() * 4.0) as usize {
                    let c = uniform() * TAU;
                    let h = if uniform() < 0.05 {
                        PI
                    } else {
                        uniform() * 1.5
                    };
                    s = old_union(&s, &ArcSet::centred(c, h));
                }
                sets.push(s);
            }
            let (a, b, c) = (&sets[0], &sets[1], &sets[2]);
            assert_eq!(a.union(b), old_union(a, b));
            assert_eq!(a.union(a), old_union(a, a));
            assert_eq!(
                ArcSet::covered_by_at_least(&[a, b, c], 1),
                old_union(&old_union(a, b), c)
            );
            // At least two of three: (a∩b) ∪ (a∩c) ∪ (b∩c), in measure.
            let two = ArcSet::covered_by_at_least(&[a, b, c], 2);
            let direct = old_union(
                &old_union(&a.intersect(b), &a.intersect(c)),
                &b.intersect(c),
            );
            assert!((two.measure() - direct.measure()).abs() < 1e-12);
        }
    }

    #[test]
    fn steps_merge_into_runs() {
        let n = 8;
        let h = TAU / n as f64;
        let s = ArcSet::from_steps([true, true, false, false, true, false, true, true], n);
        assert_eq!(
            s.arcs(),
            &[(0.0, 2.0 * h), (4.0 * h, 5.0 * h), (6.0 * h, TAU)]
        );
        assert_eq!(ArcSet::from_steps([true; 8], n), ArcSet::full());
        assert_eq!(ArcSet::from_steps([false; 8], n), ArcSet::empty());
    }

    /// The bucket sort is a sort: equal to the comparison sort on spread, clustered, tied and
    /// boundary (0, 2π) values.
    #[test]
    fn angle_sort_equals_comparison_sort() {
        let mut x = 99u64;
        let mut uniform = || {
            x = x.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1);
            (x >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut tmp, mut counts) = (Vec::new(), Vec::new());
        for &n in &[10usize, 64, 100, 1000, 5000] {
            let mut v: Vec<f64> = (0..n)
                .map(|i| match i % 7 {
                    0 => 0.0,
                    1 => TAU,
                    2 => 1.0 + uniform() * 1e-12,
                    3 => 2.5,
                    _ => uniform() * TAU,
                })
                .collect();
            let mut expected = v.clone();
            expected.sort_by(f64::total_cmp);
            sort_angles(&mut v, &mut tmp, &mut counts);
            assert_eq!(v, expected);
        }
    }
}
