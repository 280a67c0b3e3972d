//! Trade studies over the hardware: `hardware.<kind>[<i>].mass_kg | power_w` as varied inputs.
//!
//! Compared: each point's `mass_kg` / `power_w` metric with the report's Table 2-1 totals
//! recomputed here from `hardware::table_2_1()` with the varied assembly replaced (sums of a
//! few lb-converted figures: 1e-12 kg covers their rounding), and with the hardware totals of
//! the point's own scenario document (exact: the same sum); the other assemblies keep their
//! defaults; the accuracy does not move; an index past the kind's list, an unknown quantity and
//! a value outside the assembly rule are refused naming the field, the value and the range;
//! the page's field list offers every assembly of the scenario's kind with its current value.

use pads_core::analysis::compare::kind_hardware;
use pads_core::analysis::trade::{EvalContext, PointOutcome, TradeStudy, field_infos};
use pads_core::catalog::{Catalog, PreparedCatalog};
use pads_core::error::PadsError;
use pads_core::hardware::table_2_1;
use pads_core::scenario::trade::{TradeDefinition, TradeValue};
use pads_core::scenario::{ResolvedScenario, Scenario};
use pads_core::tracker::kinds::TrackerKind;
use std::sync::Arc;

fn prepared(r: &ResolvedScenario) -> Result<Arc<PreparedCatalog>, PadsError> {
    Ok(Arc::new(
        Catalog::by_name(r.catalog, None)?.prepare(r.epoch.as_ref()),
    ))
}

fn study(vary: &str) -> Result<TradeStudy, String> {
    let text = format!(
        r#"{{"scenario": {{}}, "vary": [{vary}], "metrics": ["mass_kg", "power_w", "rss_mean_sigma_arcsec"]}}"#
    );
    let def = TradeDefinition::from_json(&text).map_err(|e| e.to_string())?;
    TradeStudy::new(&def).map_err(|e| e.to_string())
}

#[test]
fn an_assembly_mass_moves_the_mass_metric_by_exactly_its_change() {
    let s = study(r#"{"path": "hardware.single_gimbal[0].mass_kg", "values": "5,10,20"}"#).unwrap();
    let catalogs = prepared;
    let mut ctx = EvalContext::new(&catalogs, 1);
    let points = s.run(&[0, 1, 2], &mut ctx, &mut |_, _| true).unwrap();
    let table = table_2_1();
    let others: f64 = table[1..].iter().map(|a| a.mass_kg).sum();
    let mut sigma = None;
    for (p, m) in points.iter().zip([5.0, 10.0, 20.0]) {
        let PointOutcome::Metrics(metrics) = &p.outcome else {
            panic!("point {} has an error: {:?}", p.index, p.outcome)
        };
        let mass = metrics.mass_kg.unwrap();
        assert!(
            (mass - (m + others)).abs() < 1e-12,
            "{mass} vs {m} + {others}"
        );
        // The point's own document: the same totals, the other assemblies untouched.
        let r = s.point_scenario(p.index).unwrap().resolve().unwrap();
        assert_eq!(r.hardware.single_gimbal[0].mass_kg, m);
        assert_eq!(r.hardware.single_gimbal[1..], table[1..]);
        let totals = kind_hardware(&r, TrackerKind::SingleGimbal);
        assert_eq!(totals.mass_kg, mass);
        assert_eq!(metrics.power_w, Some(totals.power_w));
        // The accuracy does not depend on the mass.
        let rss = metrics.rss_mean_sigma_arcsec.unwrap();
        assert_eq!(*sigma.get_or_insert(rss), rss);
    }
}

#[test]
fn an_assembly_power_is_varied_the_same_way() {
    let s = study(r#"{"path": "hardware.single_gimbal[1].power_w", "values": [0, 40]}"#).unwrap();
    let catalogs = prepared;
    let mut ctx = EvalContext::new(&catalogs, 1);
    let points = s.run(&[0, 1], &mut ctx, &mut |_, _| true).unwrap();
    let power = |i: usize| match &points[i].outcome {
        PointOutcome::Metrics(m) => m.power_w.unwrap(),
        e => panic!("{e:?}"),
    };
    let table = table_2_1();
    assert!((power(1) - power(0) - 40.0).abs() < 1e-12);
    let rest: f64 = table
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != 1)
        .map(|(_, a)| a.power_w)
        .sum();
    assert!((power(0) - rest).abs() < 1e-12, "{} vs {rest}", power(0));
}

#[test]
fn bad_hardware_inputs_are_refused_in_words() {
    let n = table_2_1().len();
    let e =
        study(r#"{"path": "hardware.single_gimbal[99].mass_kg", "values": "1,2"}"#).unwrap_err();
    assert!(
        e.contains("vary[0].path") && e.contains(&format!("0 ≤ i < {n}")),
        "{e}"
    );
    let e =
        study(r#"{"path": "hardware.single_gimbal[0].volume_l", "values": "1,2"}"#).unwrap_err();
    assert!(
        e.contains("vary[0].path") && e.contains("unknown field"),
        "{e}"
    );
    // A value outside the assembly rule: that point's error (the others run).
    let s = study(r#"{"path": "hardware.single_gimbal[0].mass_kg", "values": "-1,2"}"#).unwrap();
    let catalogs = prepared;
    let mut ctx = EvalContext::new(&catalogs, 1);
    let points = s.run(&[0, 1], &mut ctx, &mut |_, _| true).unwrap();
    let PointOutcome::Error(e) = &points[0].outcome else {
        panic!("a negative mass is refused: {:?}", points[0].outcome)
    };
    let text = format!("{e:?}");
    assert!(
        text.contains("hardware.single_gimbal[0].mass_kg") && text.contains("10000"),
        "{text}"
    );
    assert!(matches!(points[1].outcome, PointOutcome::Metrics(_)));
    let e = study(
        r#"{"path": "hardware.single_gimbal[0].mass_kg", "values": "1,2"}, {"path": "hardware.single_gimbal[0].mass_kg", "values": "3"}"#,
    )
    .unwrap_err();
    assert!(e.contains("already varied"), "{e}");
}

#[test]
fn the_field_list_offers_every_assembly_of_the_kind() {
    let infos = field_infos(&Scenario::default());
    for (i, a) in table_2_1().iter().enumerate() {
        let mass = infos
            .iter()
            .find(|f| f.path == format!("hardware.single_gimbal[{i}].mass_kg"))
            .unwrap_or_else(|| panic!("assembly {i} offered"));
        assert_eq!(mass.current, Some(TradeValue::Number(a.mass_kg)));
        assert!(mass.label.contains(&a.name), "{}", mass.label);
        assert!(
            infos
                .iter()
                .any(|f| f.path == format!("hardware.single_gimbal[{i}].power_w"))
        );
    }
}
