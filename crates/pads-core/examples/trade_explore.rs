use pads_core::analysis::trade::{EvalContext, TradeStudy};
use pads_core::catalog::{Catalog, PreparedCatalog};
use pads_core::error::PadsError;
use pads_core::scenario::ResolvedScenario;
use std::sync::Arc;
use std::time::Instant;

fn main() {
    let jobs: usize = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(1);
    let study = TradeStudy::from_json(
        r#"{"vary": [{"path": "tracker.gimbal_freedom_deg", "values": "10:86:4"},
        {"path": "gyro.sigma_v_arcsec_per_sqrt_s", "values": "0.02:0.4:0.02"}]}"#,
    )
    .unwrap();
    let base = pads_core::Scenario::default().resolve().unwrap();
    let prep = Arc::new(Catalog::hipparcos().prepare(base.epoch.as_ref()));
    let catalogs = move |_r: &ResolvedScenario| -> Result<Arc<PreparedCatalog>, PadsError> {
        Ok(prep.clone())
    };
    let all: Vec<usize> = (0..study.points()).collect();
    for _ in 0..3 {
        let mut ctx = EvalContext::new(&catalogs, jobs);
        let t = Instant::now();
        let r = study.run(&all, &mut ctx, &mut |_, _| true).unwrap();
        let s = t.elapsed().as_secs_f64();
        eprintln!(
            "{} points, jobs {jobs}: {:.3} s, {:.0} points/s",
            r.len(),
            s,
            r.len() as f64 / s
        );
    }
}
