//! Scenario JSON → validation → availability (of the scenario's tracker kind) → covariance must
//! return Ok or an error, never panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use pads_core::Scenario;
use pads_core::availability;
use pads_core::catalog::Catalog;
use pads_core::covariance::RunOptions;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(scenario) = Scenario::from_json(text) else {
        return;
    };
    let Ok(resolved) = scenario.resolve() else {
        return;
    };
    // The small 1974 list keeps each execution fast; the geometry is the same code.
    let catalog = Catalog::seed1974();
    let prepared = catalog.prepare(resolved.epoch.as_ref());
    let result = availability::compute(&resolved.availability_input(), &prepared);
    assert!(result.sightings.windows(2).all(|w| w[0].t_s <= w[1].t_s));
    let schedule = pads_core::analysis::schedule(&resolved, &catalog);
    let options = RunOptions {
        dense_points: 0,
        ..RunOptions::default()
    };
    if let Ok(r) = pads_core::analysis::covariance(&resolved, &schedule, &options) {
        for s in r.mean_sigma_arcsec.iter().chain(&r.final_bias_sigma_deg_per_h) {
            assert!(s.is_finite() && *s >= 0.0, "{s}");
        }
    }
});
