//! The mounting map on the page (issue 18 §4): the map of a scenario's first head over every body
//! direction computed in pieces (a pool of workers, each a `Pads`), drawn and picked from the
//! pieces gathered so far, and the joint availability of the scenario's fixed heads.
//!
//! Every method takes the scenario and the map's options `{resolution_deg?, dates?, span_days?}`
//! (the `pads mount-map` arguments; absent: 4°, 1 date, 365 days), validated like every field
//! (the rules of `pads_core::mounting`, the work bound). The figures are those of
//! `pads_core::mounting::mount_map` for the same scenario and options — what `pads mount-map`
//! prints.

use crate::Pads;
use crate::api::{self, ApiError};
use pads_charts::ChartSize;
use pads_charts::mount::{MountMapChart, MountReadout};
use pads_core::analysis::mounting::mount_inputs;
use pads_core::error::{ScenarioError, ValidationErrors};
use pads_core::mounting::map::{HeadSettings, MountSky, summarise};
use pads_core::mounting::placement::JointFigures;
use pads_core::mounting::{
    self, DATES, MapArgs, MountDirection, MountInputs, MountMap, NodeMotion, SPAN_DAYS, grid,
};
use pads_core::rules::json_number;
use pads_core::scenario::ResolvedScenario;
use pads_core::tracker::kinds::TrackerKind;
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::hash::{Hash, Hasher};
use wasm_bindgen::prelude::*;

/// The map's options as the page sends them (absent fields take the CLI's defaults).
#[derive(Debug, Clone, Default, Deserialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
#[cfg_attr(all(test, not(target_arch = "wasm32")), ts(optional_fields))]
#[serde(deny_unknown_fields)]
pub struct MountOptions {
    /// Spacing of the directions, degrees.
    #[serde(default)]
    pub resolution_deg: Option<f64>,
    /// Number of dates (a whole number).
    #[serde(default)]
    pub dates: Option<f64>,
    /// Days the dates span.
    #[serde(default)]
    pub span_days: Option<f64>,
}

/// What a map of a scenario and options is: its directions and dates, and a key that changes
/// exactly when the map's figures can (the head's settings other than its boresight, the
/// dates with their orbits and sun, the catalog and the grid).
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct MountPlan {
    /// Number of directions.
    pub directions: usize,
    /// Number of dates.
    pub dates: usize,
    /// The resolution, degrees.
    pub resolution_deg: f64,
    /// Changes when the map's figures can.
    pub key: String,
    /// The scenario's tracker kind ("single_gimbal", "two_axis", "fixed_head").
    pub tracker_kind: &'static str,
    /// The boresights of the scenario's fixed heads (empty unless the kind is fixed heads).
    pub heads: Vec<[f64; 3]>,
}

/// The joint availability of the scenario's fixed heads, and each head's own figures.
#[derive(Debug, Clone, Serialize)]
#[cfg_attr(all(test, not(target_arch = "wasm32")), derive(ts_rs::TS))]
pub struct MountJoint {
    /// At least one / at least two heads available, the worst date, the longest outage of all.
    pub joint: JointFigures,
    /// Each head's figures at its boresight (with its own settings).
    pub heads: Vec<MountDirection>,
}

/// The validated map arguments of `options_text`.
pub fn parse_options(options_text: &str) -> Result<MapArgs, ApiError> {
    let o: MountOptions = if options_text.trim().is_empty() {
        MountOptions::default()
    } else {
        serde_json::from_str(options_text).map_err(|e| {
            ApiError::Argument(ScenarioError::new(
                "options",
                options_text.chars().take(80).collect::<String>(),
                "{resolution_deg?, dates?, span_days?} (numbers)",
                e.to_string(),
            ))
        })?
    };
    let d = MapArgs::default();
    let resolution_deg = o.resolution_deg.unwrap_or(d.resolution_deg);
    let dates = o.dates.unwrap_or(d.dates as f64);
    let span_days = o.span_days.unwrap_or(d.span_days);
    // Each value against its rule before any conversion (a fractional date count is refused,
    // not truncated).
    let errors: Vec<ScenarioError> = [
        (&grid::RESOLUTION, resolution_deg),
        (&DATES, dates),
        (&SPAN_DAYS, span_days),
    ]
    .into_iter()
    .filter_map(|(rule, v)| rule.check(v).err())
    .collect();
    if !errors.is_empty() {
        return Err(ValidationErrors(errors).into());
    }
    let args = MapArgs {
        resolution_deg,
        dates: dates as usize,
        span_days,
        node: NodeMotion::J2,
    };
    args.validate().map_err(ValidationErrors)?;
    Ok(args)
}

/// The fixed heads' boresights of a scenario (empty for another tracker kind).
fn fixed_heads(r: &ResolvedScenario) -> Vec<[f64; 3]> {
    if r.tracker_kinds.kind == TrackerKind::FixedHead {
        r.tracker_kinds
            .heads
            .iter()
            .map(|h| h.boresight_body)
            .collect()
    } else {
        Vec::new()
    }
}

fn hash_of(text: &str) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    text.hash(&mut h);
    h.finish()
}

/// Hash and length of a directions text, and the directions parsed from it.
type Parsed = Option<(u64, usize, std::rc::Rc<Vec<MountDirection>>)>;

thread_local! {
    /// The directions last parsed (hash and length of their text): a hover picks on the map
    /// just drawn from the same text.
    static PARSED: RefCell<Parsed> =
        const { RefCell::new(None) };
}

/// The directions of `text` (`MountDirection[]` as `mount_map_part` returned them, merged).
fn parse_directions(text: &str) -> Result<std::rc::Rc<Vec<MountDirection>>, ApiError> {
    let key = (hash_of(text), text.len());
    if let Some(d) = PARSED.with(|p| {
        p.borrow()
            .as_ref()
            .filter(|(h, n, _)| (*h, *n) == key)
            .map(|x| x.2.clone())
    }) {
        return Ok(d);
    }
    let d: Vec<MountDirection> = serde_json::from_str(text).map_err(|e| {
        ApiError::Argument(ScenarioError::new(
            "directions",
            text.chars().take(60).collect::<String>(),
            "MountDirection[] (as mountMapPart returns them)",
            e.to_string(),
        ))
    })?;
    let d = std::rc::Rc::new(d);
    PARSED.with(|p| *p.borrow_mut() = Some((key.0, key.1, d.clone())));
    Ok(d)
}

impl api::Pads {
    fn mount_setup(
        &self,
        scenario_text: &str,
        options_text: &str,
    ) -> Result<(ResolvedScenario, MapArgs, MountInputs), ApiError> {
        let args = parse_options(options_text)?;
        let r = api::parse(scenario_text)?.resolve()?;
        let inputs = mount_inputs(&r, &args);
        Ok((r, args, inputs))
    }

    /// The plan of a map: its size, its key and the scenario's fixed heads.
    pub fn mount_map_plan(
        &self,
        scenario_text: &str,
        options_text: &str,
    ) -> Result<MountPlan, ApiError> {
        let (r, args, inputs) = self.mount_setup(scenario_text, options_text)?;
        let mut head = inputs.head.clone();
        head.boresight_body = [0.0, 0.0, 1.0];
        let key = serde_json::to_string(&(
            &head,
            &inputs.dates,
            format!("{:?}/{}", r.catalog, r.apparent_places),
            args.resolution_deg.to_bits(),
        ))
        .unwrap_or_default();
        Ok(MountPlan {
            directions: grid::direction_count(args.resolution_deg),
            dates: args.dates,
            resolution_deg: args.resolution_deg,
            key: format!("{:016x}", hash_of(&key)),
            tracker_kind: r.tracker_kinds.kind.name(),
            heads: fixed_heads(&r),
        })
    }

    /// Directions `start .. start + count` of the map's lattice (clipped to its end).
    pub fn mount_map_part(
        &self,
        scenario_text: &str,
        options_text: &str,
        start: f64,
        count: f64,
        progress: &mut dyn FnMut(u32, u32) -> bool,
    ) -> Result<Vec<MountDirection>, ApiError> {
        let (r, args, inputs) = self.mount_setup(scenario_text, options_text)?;
        let all = args.directions();
        for (name, v) in [("start", start), ("count", count)] {
            if !(v.is_finite() && v >= 0.0 && v.fract() == 0.0) {
                return Err(ApiError::Argument(ScenarioError::new(
                    name,
                    json_number(v),
                    "a whole number ≥ 0",
                    "not a range of directions",
                )));
            }
        }
        let lo = (start as usize).min(all.len());
        let hi = lo.saturating_add(count as usize).min(all.len());
        let prepared = self.engine().prepared(&r)?;
        let map = mounting::mount_map(&inputs, &prepared, &all[lo..hi], &mut |d, t| {
            progress(d as u32, t as u32)
        })
        .map_err(|c| ApiError::Cancelled {
            done: c.done as u32,
            total: c.total as u32,
        })?;
        Ok(map.directions)
    }

    /// The map of the directions gathered so far (`directions_text`).
    fn mount_map_of(
        &self,
        scenario_text: &str,
        options_text: &str,
        directions_text: &str,
    ) -> Result<(MountMap, Vec<[f64; 3]>), ApiError> {
        let (r, _, inputs) = self.mount_setup(scenario_text, options_text)?;
        let directions = parse_directions(directions_text)?;
        Ok((
            MountMap {
                head: HeadSettings::from(&inputs.head),
                orbit_period_s: inputs.dates[0].orbit.period_s(),
                summary: summarise(&directions),
                dates: inputs.dates,
                directions: directions.to_vec(),
            },
            fixed_heads(&r),
        ))
    }

    /// The map chart (`pads chart mount-map`) of the directions gathered so far, with the
    /// scenario's fixed heads drawn on it.
    pub fn mount_map_svg(
        &self,
        scenario_text: &str,
        options_text: &str,
        directions_text: &str,
        width: f64,
        height: f64,
    ) -> Result<String, ApiError> {
        let size = ChartSize::new(width, height)?;
        let (map, heads) = self.mount_map_of(scenario_text, options_text, directions_text)?;
        Ok(MountMapChart::new(&map, &heads, size)?.svg()?)
    }

    /// The direction under chart pixel (`x_px`, `y_px`) of the chart `mount_map_svg` draws
    /// from the same arguments, with its figures; `None` outside the sphere.
    #[allow(clippy::too_many_arguments)]
    pub fn mount_map_pick(
        &self,
        scenario_text: &str,
        options_text: &str,
        directions_text: &str,
        width: f64,
        height: f64,
        x_px: f64,
        y_px: f64,
    ) -> Result<Option<MountReadout>, ApiError> {
        let size = ChartSize::new(width, height)?;
        let (map, heads) = self.mount_map_of(scenario_text, options_text, directions_text)?;
        Ok(MountMapChart::new(&map, &heads, size)?.pick(x_px, y_px))
    }

    /// The joint availability of the scenario's fixed heads over the map's dates, or `None`
    /// when the tracker kind is not fixed heads.
    pub fn mount_joint(
        &self,
        scenario_text: &str,
        options_text: &str,
    ) -> Result<Option<MountJoint>, ApiError> {
        let (r, _, inputs) = self.mount_setup(scenario_text, options_text)?;
        if r.tracker_kinds.kind != TrackerKind::FixedHead {
            return Ok(None);
        }
        let prepared = self.engine().prepared(&r)?;
        let heads = &r.tracker_kinds.heads;
        let joint = mounting::placement::joint_availability(&inputs.dates, &prepared, heads);
        let mut scratch = Default::default();
        let figures = heads
            .iter()
            .map(|h| {
                MountSky::new(
                    &MountInputs {
                        head: h.clone(),
                        dates: inputs.dates.clone(),
                    },
                    &prepared,
                )
                .direction(h.boresight_body, &mut scratch)
            })
            .collect();
        Ok(Some(MountJoint {
            joint,
            heads: figures,
        }))
    }
}

#[wasm_bindgen]
impl Pads {
    /// The plan of a mounting map: `{directions, dates, resolution_deg, key, tracker_kind,
    /// heads}` (`key` changes exactly when the map's figures can). Throws the options' field
    /// errors (resolution_deg 1–30, dates 1–366 whole, span_days 1–3660, the work bound).
    #[wasm_bindgen(js_name = mountMapPlan, unchecked_return_type = "MountPlan")]
    pub fn mount_map_plan(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "MountOptions | string")] options: JsValue,
    ) -> Result<JsValue, JsValue> {
        crate::call(|| {
            let s = crate::scenario_text(&scenario)?;
            let o = crate::scenario_text(&options)?;
            Ok(Box::new(self.inner.mount_map_plan(&s, &o)?))
        })
    }

    /// Directions `start .. start + count` of the mounting map (as `pads mount-map` gives
    /// them). `onProgress(done, total)`, if given, is called after each direction; returning
    /// `false` cancels.
    #[wasm_bindgen(js_name = mountMapPart, unchecked_return_type = "MountDirection[]")]
    pub fn mount_map_part(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "MountOptions | string")] options: JsValue,
        start: f64,
        count: f64,
        #[wasm_bindgen(js_name = onProgress, unchecked_param_type = "((done: number, total: number) => boolean | void) | undefined")]
        on_progress: JsValue,
    ) -> Result<JsValue, JsValue> {
        let mut progress = crate::progress_of(&on_progress);
        crate::call(|| {
            let s = crate::scenario_text(&scenario)?;
            let o = crate::scenario_text(&options)?;
            Ok(Box::new(self.inner.mount_map_part(
                &s,
                &o,
                start,
                count,
                &mut progress,
            )?))
        })
    }

    /// The mounting map chart (Hammer–Aitoff, body frame) of the directions gathered so far
    /// (`directions`: `mountMapPart` results merged, as JSON text), with the fixed heads drawn.
    #[wasm_bindgen(js_name = mountMapSvg)]
    pub fn mount_map_svg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "MountOptions | string")] options: JsValue,
        directions: &str,
        width: f64,
        height: f64,
    ) -> Result<String, JsValue> {
        let s = crate::scenario_text(&scenario)?;
        let o = crate::scenario_text(&options)?;
        crate::call_plain(|| self.inner.mount_map_svg(&s, &o, directions, width, height))
    }

    /// The direction under chart pixel (`x`, `y`) of the chart `mountMapSvg` draws from the
    /// same arguments: `{azimuth_deg, elevation_deg, index, direction, class}`, or `null`
    /// outside the sphere.
    #[allow(clippy::too_many_arguments)]
    #[wasm_bindgen(js_name = mountMapPick, unchecked_return_type = "MountReadout | null")]
    pub fn mount_map_pick(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "MountOptions | string")] options: JsValue,
        directions: &str,
        width: f64,
        height: f64,
        x: f64,
        y: f64,
    ) -> Result<JsValue, JsValue> {
        crate::call(|| {
            let s = crate::scenario_text(&scenario)?;
            let o = crate::scenario_text(&options)?;
            Ok(Box::new(
                self.inner
                    .mount_map_pick(&s, &o, directions, width, height, x, y)?,
            ))
        })
    }

    /// The joint availability of the scenario's fixed heads over the map's dates (`{joint:
    /// {at_least_one_fraction, at_least_two_fraction, …}, heads: MountDirection[]}`), or `null`
    /// when the tracker kind is not fixed heads.
    #[wasm_bindgen(js_name = mountJoint, unchecked_return_type = "MountJoint | null")]
    pub fn mount_joint(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Scenario | string")] scenario: JsValue,
        #[wasm_bindgen(unchecked_param_type = "MountOptions | string")] options: JsValue,
    ) -> Result<JsValue, JsValue> {
        crate::call(|| {
            let s = crate::scenario_text(&scenario)?;
            let o = crate::scenario_text(&options)?;
            Ok(Box::new(self.inner.mount_joint(&s, &o)?))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pads_core::catalog::Catalog;

    const FIXED: &str = r#"{"tracker": {"kind": "fixed_head", "heads": [
        {"boresight_body": [0, 1, 0]}, {"boresight_body": [0, -0.5, -0.8]}]}}"#;

    /// The pieces, gathered, are the core's map of the whole lattice (what `pads mount-map`
    /// prints): the same directions in the same order, figure for figure (exact: the same code
    /// on the same inputs).
    #[test]
    fn pieces_gathered_are_the_core_map() {
        let p = api::Pads::new();
        let opts = r#"{"resolution_deg": 20}"#;
        let plan = p.mount_map_plan(FIXED, opts).unwrap();
        assert_eq!(plan.directions, grid::direction_count(20.0));
        assert_eq!(plan.heads.len(), 2);
        let mut got = Vec::new();
        let mut start = 0;
        while start < plan.directions {
            got.extend(
                p.mount_map_part(FIXED, opts, start as f64, 7.0, &mut |_, _| true)
                    .unwrap(),
            );
            start += 7;
        }
        let r = api::parse(FIXED).unwrap().resolve().unwrap();
        let args = parse_options(opts).unwrap();
        let prepared = Catalog::by_name(r.catalog, None)
            .unwrap()
            .prepare(r.epoch.as_ref());
        let want = mounting::mount_map(
            &mount_inputs(&r, &args),
            &prepared,
            &args.directions(),
            &mut |_, _| true,
        )
        .unwrap();
        assert_eq!(got, want.directions);
        // A pick at a direction's dot returns that direction's figures.
        let text = serde_json::to_string(&got).unwrap();
        let svg = p.mount_map_svg(FIXED, opts, &text, 900.0, 520.0).unwrap();
        assert!(svg.contains("ram") && svg.contains("nadir"));
        let (map, heads) = p.mount_map_of(FIXED, opts, &text).unwrap();
        let chart =
            MountMapChart::new(&map, &heads, ChartSize::new(900.0, 520.0).unwrap()).unwrap();
        let (x, y) = chart.position_px(&got[5]).unwrap();
        let r = p
            .mount_map_pick(FIXED, opts, &text, 900.0, 520.0, x, y)
            .unwrap()
            .unwrap();
        assert_eq!(r.direction, got[5]);
    }

    /// The joint figures are the core's `joint_availability` of the scenario's heads; a
    /// single-gimbal scenario has none.
    #[test]
    fn joint_is_the_core_joint_availability() {
        let p = api::Pads::new();
        let j = p.mount_joint(FIXED, "").unwrap().unwrap();
        let r = api::parse(FIXED).unwrap().resolve().unwrap();
        let args = MapArgs::default();
        let prepared = Catalog::by_name(r.catalog, None)
            .unwrap()
            .prepare(r.epoch.as_ref());
        let want = mounting::placement::joint_availability(
            &mount_inputs(&r, &args).dates,
            &prepared,
            &r.tracker_kinds.heads,
        );
        assert_eq!(j.joint, want);
        assert_eq!(j.heads.len(), 2);
        assert!(j.joint.at_least_one_fraction >= j.heads[0].available_fraction);
        assert!(p.mount_joint("", "").unwrap().is_none());
    }

    /// Options out of range are refused with the field, the value and the range; none is
    /// clamped or truncated.
    #[test]
    fn wrong_options_are_refused_in_words() {
        let p = api::Pads::new();
        for (opts, field) in [
            (r#"{"resolution_deg": 0.5}"#, "resolution_deg"),
            (r#"{"resolution_deg": 31}"#, "resolution_deg"),
            (r#"{"dates": 2.5}"#, "dates"),
            (r#"{"dates": 0}"#, "dates"),
            (r#"{"span_days": -1}"#, "span_days"),
            (r#"{"resolution_deg": 1, "dates": 366}"#, "(mount-map)"),
        ] {
            let e = p.mount_map_plan("", opts).err().unwrap();
            assert_eq!(e.field_errors()[0].field, field, "{opts}");
            assert!(!e.to_string().is_empty());
        }
        let e = p.mount_map_plan("", r#"{"resolution": 4}"#).err().unwrap();
        assert_eq!(e.field_errors()[0].field, "options");
        let e = p
            .mount_map_part("", "", -1.0, 3.0, &mut |_, _| true)
            .err()
            .unwrap();
        assert_eq!(e.field_errors()[0].field, "start");
    }
}
