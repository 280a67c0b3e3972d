//! The TypeScript declarations of the API's shapes (`src/pads.d.ts`), generated from the Rust
//! types with ts-rs: every type the API returns or takes, and every type they contain, from its
//! `#[derive(TS)]` (the `ts` features of pads-core and pads-charts; native `cfg(test)` here). Doc
//! comments become JSDoc; serde's renames, tags and skipped fields are followed.
//!
//! `src/pads.d.ts` is checked in (the page's module embeds it without running ts-rs); the test
//! below fails when it differs from a fresh generation. Regenerate with
//! `PADS_UPDATE_DTS=1 cargo test -p pads-web --lib dts`. The few shapes that are not Rust types
//! (the thrown `PadsError`) are in `src/pads-error.d.ts`, written by hand. That the declarations
//! fit real results is checked by tsc (`examples/dts_samples.rs`, `scripts/typecheck.sh`).

use std::any::TypeId;
use std::collections::{BTreeMap, HashSet};
use ts_rs::{Config, TS, TypeVisitor};

/// Collects the declaration of every named type reachable from the roots.
struct Collect {
    cfg: Config,
    seen: HashSet<TypeId>,
    /// Name → (declaration, Rust type) in name order: two Rust types of one name are an error.
    decls: BTreeMap<String, (String, &'static str)>,
    clashes: Vec<String>,
}

impl TypeVisitor for Collect {
    fn visit<T: TS + 'static + ?Sized>(&mut self) {
        if T::output_path().is_none() || !self.seen.insert(TypeId::of::<T>()) {
            return;
        }
        let name = T::ident(&self.cfg);
        let mut decl = T::docs().unwrap_or_default();
        decl.push_str("export ");
        decl.push_str(&T::decl(&self.cfg));
        let decl = indent(&decl);
        let rust = std::any::type_name::<T>();
        if let Some((_, other)) = self.decls.get(&name) {
            self.clashes.push(format!("{name}: {other} and {rust}"));
        }
        self.decls.insert(name, (decl, rust));
        T::visit_dependencies(self);
    }
}

/// Lays a declaration out one field per line, indented by nesting (ts-rs writes each object
/// on one logical line with its fields' doc comments between).
fn indent(decl: &str) -> String {
    let text = decl
        .replace("{ \n", "{\n")
        .replace(", \n", ",\n")
        .replace(", }", ",\n}");
    let mut out = String::new();
    let mut depth = 0usize;
    for line in text.lines() {
        let line = line.trim_end();
        let comment = line.starts_with("/**") || line.starts_with(" *");
        let opens = if comment {
            0
        } else {
            line.matches('{').count()
        };
        let closes = if comment {
            0
        } else {
            line.matches('}').count()
        };
        // A line that starts by closing is drawn at the outer level.
        let level = if line.starts_with('}') {
            depth.saturating_sub(1)
        } else {
            depth
        };
        out.push_str(&"  ".repeat(level));
        out.push_str(line);
        out.push('\n');
        depth = (depth + opens).saturating_sub(closes);
    }
    out.trim_end().to_string()
}

/// The declarations of every API shape, as `src/pads.d.ts` holds them.
fn generate() -> String {
    use pads_charts::trade::{TradeChartOptions, TradeReadout};
    use pads_core::prelude::*;
    let mut c = Collect {
        // JSON numbers, never BigInt: the API converts results json-compatibly.
        cfg: Config::new().with_large_int("number"),
        seen: HashSet::new(),
        decls: BTreeMap::new(),
        clashes: Vec::new(),
    };
    // Inputs.
    c.visit::<Scenario>();
    c.visit::<pads_core::scenario::trade::TradeDefinition>();
    c.visit::<pads_core::analysis::trade::TradeRange>();
    c.visit::<pads_core::analysis::trade::TradePoint>();
    c.visit::<pads_core::encoder::config::EncoderInput>();
    c.visit::<crate::api::PinnedDesign>();
    c.visit::<crate::charts::ViewSpec>();
    c.visit::<crate::mount::MountOptions>();
    c.visit::<TradeChartOptions>();
    // Results.
    c.visit::<crate::api::Validation>();
    c.visit::<crate::api::RuleDoc>();
    c.visit::<crate::api::InputLimits>();
    c.visit::<crate::presets::Preset>();
    c.visit::<pads_core::gyro::GyroPresetInfo>();
    c.visit::<AvailabilityResult>();
    c.visit::<pads_core::analysis::KindAvailability>();
    c.visit::<pads_core::analysis::FidelitySummary>();
    c.visit::<CovarianceResult>();
    c.visit::<BudgetResult>();
    c.visit::<pads_core::sweep::SweepResult>();
    c.visit::<pads_core::montecarlo::MonteCarloResult>();
    c.visit::<pads_core::analysis::MonteCarloSize>();
    c.visit::<pads_core::analysis::compare::CompareResult>();
    c.visit::<pads_core::catalog::CatalogInfo>();
    c.visit::<pads_core::encoder::EncoderResult>();
    c.visit::<pads_core::analysis::trade::PointAnalysis>();
    c.visit::<pads_core::analysis::diff::DiffResult>();
    c.visit::<pads_core::analysis::trade::TradeFieldInfo>();
    c.visit::<pads_core::analysis::trade::TradePlan>();
    c.visit::<pads_core::analysis::trade::TradeChunk>();
    c.visit::<TradeReadout>();
    c.visit::<crate::charts::ChartDrawing>();
    c.visit::<crate::charts::Readout>();
    c.visit::<pads_core::calibration::CalibrationResult>();
    c.visit::<crate::calibration::CalibrationBudget>();
    c.visit::<crate::mount::MountPlan>();
    c.visit::<crate::mount::MountJoint>();
    c.visit::<pads_charts::mount::MountReadout>();
    c.visit::<crate::guide::GuideStep>();
    c.visit::<crate::guide::GuideComparison>();
    c.visit::<crate::guide::ReportInputs>();
    c.visit::<pads_core::simulation::SimulationResult>();
    c.visit::<ScenarioError>();
    assert!(
        c.clashes.is_empty(),
        "two Rust types of one TypeScript name: {:?}",
        c.clashes
    );
    let mut out = String::from(
        "// ---- pads scenario and result shapes: GENERATED from the Rust types (ts-rs) by\n\
         // ---- crates/pads-web/src/dts.rs; do not edit. Regenerate:\n\
         // ---- PADS_UPDATE_DTS=1 cargo test -p pads-web --lib dts\n",
    );
    for (decl, _) in c.decls.values() {
        out.push('\n');
        out.push_str(decl);
        out.push('\n');
    }
    out
}

#[test]
fn dts_is_generated_from_the_rust_types() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/src/pads.d.ts");
    let fresh = generate();
    if std::env::var_os("PADS_UPDATE_DTS").is_some() {
        std::fs::write(path, &fresh).unwrap();
    }
    let stored = std::fs::read_to_string(path).unwrap();
    assert!(
        stored == fresh,
        "src/pads.d.ts differs from the declarations of the Rust types: regenerate it with \
         PADS_UPDATE_DTS=1 cargo test -p pads-web --lib dts (and review the diff)"
    );
}

/// The declared input of the chart overlays, `PinnedDesign {label, scenario}`, is exactly what
/// the API reads (it refuses unknown fields): a pin written with the declared names parses, one
/// with another field name is refused naming `pins`.
#[test]
fn pinned_design_declaration_matches_the_api() {
    let dts = include_str!("pads.d.ts");
    let start = dts
        .find("export type PinnedDesign = {")
        .expect("PinnedDesign declared");
    let body = &dts[start..start + dts[start..].find("\n}").unwrap()];
    // Its fields: the lines at the first level of nesting, outside the doc comments.
    let fields: Vec<&str> = body
        .lines()
        .skip(1)
        .filter(|l| l.starts_with("  ") && !l.trim_start().starts_with(['/', '*']))
        .filter_map(|l| l.trim().split_once(':').map(|(k, _)| k))
        .collect();
    assert_eq!(fields, ["label", "scenario"]);
    let pins = crate::api::parse_pins(r#"[{"label": "A", "scenario": {}}]"#).unwrap();
    assert_eq!(pins[0].label, "A");
    let e = crate::api::parse_pins(r#"[{"name": "A", "scenario": {}}]"#).unwrap_err();
    assert_eq!(e.field_errors()[0].field, "pins");
}
