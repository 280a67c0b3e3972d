//! The `hardware` section: the assemblies (mass, power, envelope, source) of each tracker kind,
//! resolved into a [`HardwareConfig`]. A kind's list, when given, replaces that kind's default
//! list (report Table 2-1 for the single gimbal; see [`crate::hardware`]).

use crate::error::ScenarioError;
use crate::hardware::{Assembly, HardwareConfig};
use crate::rules::FieldRule;
use serde::{Deserialize, Serialize};

/// Most assemblies of one kind.
pub const MAX_ASSEMBLIES: usize = 50;
/// Longest assembly name or source, characters.
pub const MAX_TEXT_CHARS: usize = 200;

/// `hardware.single_gimbal[].mass_kg` (and of the `two_axis` and `fixed_head` lists).
pub const MASS_KG: FieldRule = FieldRule::range(
    "hardware.single_gimbal[].mass_kg",
    "kg",
    0.0,
    10_000.0,
    "report Table 2-1 / datasheets",
    "mass of one assembly (once per head with per_head); the same rule for hardware.two_axis[] and hardware.fixed_head[]",
);
/// `hardware.single_gimbal[].power_w` (and of the other lists).
pub const POWER_W: FieldRule = FieldRule::range(
    "hardware.single_gimbal[].power_w",
    "W",
    0.0,
    100_000.0,
    "report Table 2-1 / datasheets",
    "power of one assembly (0 for passive parts); the same for the other kinds' lists",
);
/// `hardware.single_gimbal[].envelope_mm[]` (and of the other lists).
pub const ENVELOPE_MM: FieldRule = FieldRule::range(
    "hardware.single_gimbal[].envelope_mm[]",
    "mm",
    0.0,
    100_000.0,
    "—",
    "length, width and height of the assembly's box (optional); the same for the other kinds' lists",
)
.exclusive_min();

/// The rules of the hardware section.
pub const RULES: &[&FieldRule] = &[&MASS_KG, &POWER_W, &ENVELOPE_MM];

/// One assembly as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct AssemblyInput {
    /// Its name.
    pub name: String,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Power, W (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub power_w: Option<f64>,
    /// Envelope (length, width, height), mm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub envelope_mm: Option<[f64; 3]>,
    /// Counts once per fixed head (default false).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub per_head: Option<bool>,
    /// Where the figures come from (default "user input").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub source: Option<String>,
}

/// The hardware section.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
#[serde(deny_unknown_fields)]
pub struct HardwareInput {
    /// The single-axis gimbal's assemblies (replaces report Table 2-1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub single_gimbal: Option<Vec<AssemblyInput>>,
    /// The two-axis gimbal's assemblies.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub two_axis: Option<Vec<AssemblyInput>>,
    /// The fixed-head system's assemblies.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub fixed_head: Option<Vec<AssemblyInput>>,
}

fn resolve_list(
    kind: &str,
    list: &[AssemblyInput],
    errors: &mut Vec<ScenarioError>,
) -> Vec<Assembly> {
    if list.is_empty() || list.len() > MAX_ASSEMBLIES {
        errors.push(ScenarioError::new(
            format!("hardware.{kind}"),
            format!("{} entries", list.len()),
            format!("1 to {MAX_ASSEMBLIES} assemblies"),
            "wrong number of assemblies",
        ));
        return Vec::new();
    }
    let mut out = Vec::with_capacity(list.len());
    for (i, a) in list.iter().enumerate() {
        let path = format!("hardware.{kind}[{i}]");
        let mut check = |rule: &FieldRule, field: &str, v: f64| match rule
            .check_at(&format!("{path}.{field}"), v)
        {
            Ok(x) => x,
            Err(e) => {
                errors.push(e);
                0.0
            }
        };
        let mass_kg = check(&MASS_KG, "mass_kg", a.mass_kg);
        let power_w = check(&POWER_W, "power_w", a.power_w.unwrap_or(0.0));
        let envelope_mm = a
            .envelope_mm
            .map(|e| [0, 1, 2].map(|k| check(&ENVELOPE_MM, &format!("envelope_mm[{k}]"), e[k])));
        for (field, text) in [("name", Some(&a.name)), ("source", a.source.as_ref())] {
            let n = text.map_or(0, |t| t.chars().count());
            if n > MAX_TEXT_CHARS || (field == "name" && n == 0) {
                errors.push(ScenarioError::new(
                    format!("{path}.{field}"),
                    format!("{n} characters"),
                    format!("1 to {MAX_TEXT_CHARS} characters"),
                    "bad text length",
                ));
            }
        }
        out.push(Assembly {
            name: a.name.clone(),
            mass_kg,
            power_w,
            envelope_mm,
            per_head: a.per_head.unwrap_or(false),
            source: a.source.clone().unwrap_or_else(|| "user input".into()),
        });
    }
    out
}

impl HardwareInput {
    /// Validates the section and applies the defaults; errors are pushed to `errors`.
    pub fn resolve(&self, errors: &mut Vec<ScenarioError>) -> HardwareConfig {
        let d = HardwareConfig::default();
        let pick = |given: &Option<Vec<AssemblyInput>>,
                    kind: &str,
                    default: Vec<Assembly>,
                    errors: &mut Vec<ScenarioError>| match given {
            Some(list) => resolve_list(kind, list, errors),
            None => default,
        };
        HardwareConfig {
            single_gimbal: pick(
                &self.single_gimbal,
                "single_gimbal",
                d.single_gimbal,
                errors,
            ),
            two_axis: pick(&self.two_axis, "two_axis", d.two_axis, errors),
            fixed_head: pick(&self.fixed_head, "fixed_head", d.fixed_head, errors),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn resolve(json: &str) -> (HardwareConfig, Vec<ScenarioError>) {
        let input: HardwareInput = serde_json::from_str(json).unwrap();
        let mut errors = vec![];
        let c = input.resolve(&mut errors);
        (c, errors)
    }

    #[test]
    fn defaults_lists_replace_and_errors_name_the_field() {
        assert_eq!(resolve("{}").0, HardwareConfig::default());
        let (c, e) = resolve(
            r#"{"fixed_head": [{"name": "head", "mass_kg": 0.9, "power_w": 5, "per_head": true,
                "envelope_mm": [100, 100, 200], "source": "vendor X"}]}"#,
        );
        assert!(e.is_empty(), "{e:?}");
        assert_eq!(c.fixed_head.len(), 1);
        assert!(c.fixed_head[0].per_head);
        assert_eq!(c.single_gimbal, HardwareConfig::default().single_gimbal);
        let (_, e) = resolve(
            r#"{"two_axis": [{"name": "", "mass_kg": -1, "power_w": 1e9, "envelope_mm": [0, 1, 1]}]}"#,
        );
        let fields: Vec<&str> = e.iter().map(|e| e.field.as_str()).collect();
        assert_eq!(
            fields,
            [
                "hardware.two_axis[0].mass_kg",
                "hardware.two_axis[0].power_w",
                "hardware.two_axis[0].envelope_mm[0]",
                "hardware.two_axis[0].name"
            ]
        );
        let (_, e) = resolve(r#"{"single_gimbal": []}"#);
        assert_eq!(e[0].field, "hardware.single_gimbal");
        assert!(serde_json::from_str::<HardwareInput>(r#"{"one_axis": []}"#).is_err());
    }
}
