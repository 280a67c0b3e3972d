//! What a design costs the spacecraft: mass, power and envelope of each tracker kind's
//! hardware (report Table 2-1 for the single-axis gimbal).
//!
//! A configuration is a list of [`Assembly`] — name, mass (kg), power (W), envelope (mm, when
//! known) and where the figures come from; an assembly marked `per_head` counts once per fixed
//! head. [`HardwareConfig::default`] holds:
//!
//! - **single-axis gimbal**: report Table 2-1 ("Summary of PADS Physical Characteristics",
//!   single-axis gimbal design) converted exactly from lb and inches: star tracker 26 lb / 7 W,
//!   sensor electronics 4 lb / 8 W, gyro reference (triad, unheated) 9 lb / 10 W, reference
//!   block 10 lb, digital processor 17 lb / 27 W, integration hardware 4 lb — total 70 lb, 52 W.
//!   The OCR of the star tracker's envelope lost its third dimension ("9.6 x 20.0 x"), so that
//!   envelope is not given.
//! - **two-axis gimbal**: an *estimate* — the report gives no figures for the earlier two-axis
//!   design, only that the single-axis tracker "utilizes the identical Star Sensor Unit and one
//!   axis of the gimbal suspension/drive assembly of the two-axis tracker design" and that its
//!   electronics drive and read "only a single channel" (report §2.1). The second axis is
//!   estimated as a second drive in the star tracker assembly (+6 lb, +3 W: a torquer, an
//!   Inductosyn and a bearing set like the first axis' share of the 26 lb) and a second
//!   drive/readout channel in the sensor electronics (+2 lb, +4 W: half the 4 lb / 8 W unit);
//!   the rest as Table 2-1.
//! - **fixed heads**: per head, a modern small star tracker's datasheet figures (VECTRONIC
//!   Aerospace VST-68M: 0.470 kg, 3.0 W maximum, 60 × 60 × 138 mm with baffle, optical head and
//!   processing electronics); a MEMS gyro unit's datasheet figures (Safran Sensonor STIM300,
//!   datasheet TS1524: 55 g, 1.5 W, 38.6 × 44.8 × 21.5 mm — the `stim300` gyro preset); and an
//!   *estimate* of 1 kg for brackets, harness and the heads' optical cube (no public figure:
//!   it depends on the structure).
//!
//! Every figure is editable through the scenario's `hardware` section.

use crate::units::{KG_PER_LB, MM_PER_INCH};
use serde::{Deserialize, Serialize};

/// One hardware assembly.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct Assembly {
    /// Its name.
    pub name: String,
    /// Mass, kg.
    pub mass_kg: f64,
    /// Power, W (0 for passive assemblies).
    pub power_w: f64,
    /// Envelope (length, width, height), mm, when known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub envelope_mm: Option<[f64; 3]>,
    /// Whether the assembly counts once per fixed head.
    #[serde(default)]
    pub per_head: bool,
    /// Where the figures come from ("report Table 2-1", a datasheet, "estimate: …").
    pub source: String,
}

/// The hardware of each tracker kind.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct HardwareConfig {
    /// The single-axis gimbal (the report's PADS).
    pub single_gimbal: Vec<Assembly>,
    /// The two-axis gimbal.
    pub two_axis: Vec<Assembly>,
    /// Fixed heads (assemblies marked `per_head` count once per head).
    pub fixed_head: Vec<Assembly>,
}

/// A configuration's totals.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct HardwareTotals {
    /// Total mass, kg.
    pub mass_kg: f64,
    /// Total power, W.
    pub power_w: f64,
    /// Sum of the known envelopes' volumes, litres (assemblies without an envelope add none).
    pub volume_l: f64,
    /// Assemblies without a known envelope (their volume is not in `volume_l`).
    pub envelope_unknown: Vec<String>,
}

const TABLE_2_1: &str = "report Table 2-1";

fn from_report(name: &str, lb: f64, power_w: f64, envelope_in: Option<[f64; 3]>) -> Assembly {
    Assembly {
        name: name.into(),
        mass_kg: lb * KG_PER_LB,
        power_w,
        envelope_mm: envelope_in.map(|e| e.map(|x| x * MM_PER_INCH)),
        per_head: false,
        source: format!("{TABLE_2_1}: {lb} lb"),
    }
}

/// Report Table 2-1, single-axis gimbal design, in its order (see the module documentation).
pub fn table_2_1() -> Vec<Assembly> {
    vec![
        Assembly {
            source: format!(
                "{TABLE_2_1}: 26 lb, 7 W; envelope 9.6 × 20.0 × ? in (third dimension lost in the OCR)"
            ),
            ..from_report("Star Tracker Assembly (STA)", 26.0, 7.0, None)
        },
        from_report(
            "Sensor Electronics Assembly (SEA)",
            4.0,
            8.0,
            Some([6.0, 8.0, 4.0]),
        ),
        from_report(
            "Gyro Reference Assembly (GRA), triad, unheated",
            9.0,
            10.0,
            Some([6.0, 6.0, 5.0]),
        ),
        from_report("Reference Block Assembly (RBA)", 10.0, 0.0, None),
        from_report(
            "Digital Processor Assembly (DPA)",
            17.0,
            27.0,
            Some([11.5, 10.5, 6.5]),
        ),
        from_report("Integration Hardware", 4.0, 0.0, None),
    ]
}

fn two_axis_default() -> Vec<Assembly> {
    let mut v = table_2_1();
    let estimate = |what: &str| {
        format!(
            "estimate: {TABLE_2_1} plus {what} (the report gives no two-axis figures; §2.1 says \
             the single-axis design drops one gimbal axis and one electronics channel)"
        )
    };
    v[0] = Assembly {
        name: "Star Tracker Assembly, two-axis gimbal".into(),
        mass_kg: 32.0 * KG_PER_LB,
        power_w: 10.0,
        envelope_mm: None,
        per_head: false,
        source: estimate("a second gimbal drive, +6 lb, +3 W"),
    };
    v[1] = Assembly {
        name: "Sensor Electronics Assembly, two channels".into(),
        mass_kg: 6.0 * KG_PER_LB,
        power_w: 12.0,
        envelope_mm: None,
        per_head: false,
        source: estimate("a second drive/readout channel, +2 lb, +4 W"),
    };
    v
}

fn fixed_head_default() -> Vec<Assembly> {
    vec![
        Assembly {
            name: "Star tracker head (VST-68M class)".into(),
            mass_kg: 0.470,
            power_w: 3.0,
            envelope_mm: Some([60.0, 60.0, 138.0]),
            per_head: true,
            source:
                "datasheet: VECTRONIC Aerospace VST-68M, 0.470 kg, 3.0 W max, 60 × 60 × 138 mm \
                     with baffle"
                    .into(),
        },
        Assembly {
            name: "Gyro unit (STIM300 class)".into(),
            mass_kg: 0.055,
            power_w: 1.5,
            envelope_mm: Some([38.6, 44.8, 21.5]),
            per_head: false,
            source: "datasheet: Safran Sensonor STIM300 (TS1524), 55 g, 1.5 W, \
                     38.6 × 44.8 × 21.5 mm"
                .into(),
        },
        Assembly {
            name: "Brackets, harness, optical cube".into(),
            mass_kg: 1.0,
            power_w: 0.0,
            envelope_mm: None,
            per_head: false,
            source: "estimate: 1 kg (no public figure; depends on the structure)".into(),
        },
    ]
}

impl Default for HardwareConfig {
    fn default() -> Self {
        Self {
            single_gimbal: table_2_1(),
            two_axis: two_axis_default(),
            fixed_head: fixed_head_default(),
        }
    }
}

/// The totals of `assemblies` with `heads` fixed heads (for `per_head` assemblies).
pub fn totals(assemblies: &[Assembly], heads: usize) -> HardwareTotals {
    let count = |a: &Assembly| if a.per_head { heads as f64 } else { 1.0 };
    HardwareTotals {
        mass_kg: assemblies.iter().map(|a| count(a) * a.mass_kg).sum(),
        power_w: assemblies.iter().map(|a| count(a) * a.power_w).sum(),
        volume_l: assemblies
            .iter()
            .filter_map(|a| a.envelope_mm.map(|e| count(a) * e[0] * e[1] * e[2] * 1e-6))
            .sum(),
        envelope_unknown: assemblies
            .iter()
            .filter(|a| a.envelope_mm.is_none())
            .map(|a| a.name.clone())
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    //! Table 2-1 as printed: the rows sum to the printed totals (70 lb, 52 W) and convert back
    //! to the printed pounds and inches exactly (to rounding of the conversion).
    use super::*;

    #[test]
    fn table_2_1_reproduces_the_printed_totals() {
        let t = totals(&table_2_1(), 0);
        let lb = t.mass_kg / KG_PER_LB;
        assert!((lb - 70.0).abs() < 1e-12, "{lb} lb (printed: 70 lb)");
        assert_eq!(t.power_w, 52.0, "printed: 52 W");
        let printed_lb = [26.0, 4.0, 9.0, 10.0, 17.0, 4.0];
        for (a, lb) in table_2_1().iter().zip(printed_lb) {
            assert!((a.mass_kg / KG_PER_LB - lb).abs() < 1e-12, "{}", a.name);
            assert!(a.source.contains("Table 2-1"));
        }
        let dpa = &table_2_1()[4];
        let inches = dpa.envelope_mm.unwrap().map(|x| x / MM_PER_INCH);
        for (x, printed) in inches.iter().zip([11.5, 10.5, 6.5]) {
            assert!((x - printed).abs() < 1e-12);
        }
    }

    #[test]
    fn heads_multiply_per_head_assemblies() {
        let f = HardwareConfig::default().fixed_head;
        let one = totals(&f, 1);
        let three = totals(&f, 3);
        assert!((three.mass_kg - one.mass_kg - 2.0 * 0.470).abs() < 1e-12);
        assert!((three.power_w - one.power_w - 6.0).abs() < 1e-12);
        // Every default states its source; estimates say so.
        let all = HardwareConfig::default();
        for a in all
            .single_gimbal
            .iter()
            .chain(&all.two_axis)
            .chain(&all.fixed_head)
        {
            assert!(
                a.source.starts_with("report")
                    || a.source.starts_with("datasheet")
                    || a.source.starts_with("estimate"),
                "{}: {}",
                a.name,
                a.source
            );
        }
        assert!(totals(&all.two_axis, 0).mass_kg > totals(&all.single_gimbal, 0).mass_kg);
    }
}
