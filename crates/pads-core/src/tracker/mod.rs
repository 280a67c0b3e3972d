//! The single-axis gimballed star tracker: mounting, gimbal freedom, exclusions and noise
//! (spec §2–3, report §3.1).
//!
//! The gimbal axis is the roll axis x_r, so the line of sight (LOS) sweeps the y_r–z_r plane.
//! Gimbal angle γ: LOS in r = (0, sin γ, −cos γ), γ = 0 at the zenith, positive toward the orbit
//! normal +y_r. The boresight β is the zero-gimbal LOS as a γ value; the gimbal freedom is
//! [β + `gimbal_min_deg`, β + `gimbal_max_deg`].
//!
//! Every constraint is a signed margin in degrees (> 0: satisfied), from which accept/reject is
//! derived; the margins are reported with each sighting.
//!
//! The other tracker kinds, for comparison with the single gimbal (report §1, reference \[1\]):
//! - [`two_axis`]: a two-axis gimbal that seeks stars on a schedule;
//! - [`fixed_head`]: body-fixed CCD/APS heads giving full attitudes;
//! - [`arcs`]: the orbit-angle arc sets their availability is built from.

use serde::{Deserialize, Serialize};

pub mod arcs;
pub mod fixed_head;
pub mod kinds;
pub mod two_axis;

/// Named boresight mountings of report Table 3-1 ("N" = toward the orbit normal).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub enum BoresightPreset {
    /// Zenith, β = 0°.
    #[serde(rename = "zenith")]
    Zenith,
    /// 45° from zenith toward the orbit normal, β = +45°.
    #[serde(rename = "45N")]
    FortyFiveNorth,
    /// Along the orbit normal, β = +90°.
    #[serde(rename = "N")]
    North,
    /// 45° from zenith away from the orbit normal, β = −45°.
    #[serde(rename = "45S")]
    FortyFiveSouth,
    /// Along the negative orbit normal, β = −90°.
    #[serde(rename = "S")]
    South,
}

impl BoresightPreset {
    /// All presets, in report Table 3-1 order.
    pub const ALL: [BoresightPreset; 5] = [
        Self::Zenith,
        Self::FortyFiveNorth,
        Self::North,
        Self::FortyFiveSouth,
        Self::South,
    ];

    /// The boresight as a gimbal-plane angle β, degrees.
    pub fn boresight_deg(&self) -> f64 {
        match self {
            Self::Zenith => 0.0,
            Self::FortyFiveNorth => 45.0,
            Self::North => 90.0,
            Self::FortyFiveSouth => -45.0,
            Self::South => -90.0,
        }
    }

    /// The JSON / display name ("zenith", "45N", "N", "45S", "S").
    pub fn name(&self) -> &'static str {
        match self {
            Self::Zenith => "zenith",
            Self::FortyFiveNorth => "45N",
            Self::North => "N",
            Self::FortyFiveSouth => "45S",
            Self::South => "S",
        }
    }
}

/// A fully specified tracker (validated; see `scenario` for the input document).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct TrackerConfig {
    /// Boresight β as a gimbal-plane angle, degrees (−180, 180].
    pub boresight_deg: f64,
    /// Lower gimbal limit relative to the boresight, degrees.
    pub gimbal_min_deg: f64,
    /// Upper gimbal limit relative to the boresight, degrees.
    pub gimbal_max_deg: f64,
    /// Faintest magnitude tracked, in the catalog's magnitude system.
    pub mag_limit: f64,
    /// Smallest allowed angle between LOS and sun, degrees.
    pub sun_exclusion_deg: f64,
    /// Margin beyond the earth's angular radius the LOS must keep from nadir, degrees.
    pub earth_margin_deg: f64,
    /// Smallest allowed angle between LOS and moon, degrees (`None`: no moon test).
    pub moon_exclusion_deg: Option<f64>,
    /// Cross-scan field of view, degrees (`None`: instantaneous sightings, as in 1974).
    pub cross_scan_fov_deg: Option<f64>,
    /// 1σ noise of the cross-scan angle, arcsec.
    pub noise_cross_scan_arcsec: f64,
    /// 1σ noise of the along-scan (gimbal) angle, arcsec (the sensor's, without the encoder).
    pub noise_along_scan_arcsec: f64,
    /// The gimbal angle encoder whose simulated readout error adds to the along-scan noise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[cfg_attr(feature = "ts", ts(optional))]
    pub encoder: Option<EncoderReadout>,
}

/// The gimbal encoder of a tracker: a configuration of the readout simulator (report §2.2) and
/// its 1σ noise-and-quantisation error on the 256-speed channel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct EncoderReadout {
    /// The hardware configuration.
    pub configuration: crate::encoder::Variant,
    /// Its 1σ readout error, arcsec ([`crate::encoder::default_readout_sigma_arcsec`]).
    pub sigma_arcsec: f64,
}

impl EncoderReadout {
    /// The default encoder in `configuration`.
    pub fn new(configuration: crate::encoder::Variant) -> Self {
        Self {
            configuration,
            sigma_arcsec: crate::encoder::default_readout_sigma_arcsec(configuration),
        }
    }
}

/// Wraps an angle in degrees to (−180, 180].
pub fn wrap_deg(angle_deg: f64) -> f64 {
    let a = angle_deg.rem_euclid(360.0);
    if a > 180.0 { a - 360.0 } else { a }
}

impl TrackerConfig {
    /// The report's baseline: boresight S, ±45°, mag ≤ 3.5, sun 45°, no earth margin, σ_n = 3″.
    pub fn baseline() -> Self {
        Self {
            boresight_deg: -90.0,
            gimbal_min_deg: -45.0,
            gimbal_max_deg: 45.0,
            mag_limit: 3.5,
            sun_exclusion_deg: 45.0,
            earth_margin_deg: 0.0,
            moon_exclusion_deg: None,
            cross_scan_fov_deg: None,
            noise_cross_scan_arcsec: 3.0,
            noise_along_scan_arcsec: 3.0,
            encoder: None,
        }
    }

    /// 1σ along-scan noise with the encoder's readout error in quadrature, arcsec.
    pub fn along_scan_sigma_arcsec(&self) -> f64 {
        match self.encoder {
            Some(e) => self.noise_along_scan_arcsec.hypot(e.sigma_arcsec),
            None => self.noise_along_scan_arcsec,
        }
    }

    /// Width of the gimbal freedom, degrees.
    pub fn gimbal_span_deg(&self) -> f64 {
        self.gimbal_max_deg - self.gimbal_min_deg
    }

    /// Centre of the gimbal freedom as a gimbal-plane angle, degrees.
    pub fn gimbal_centre_deg(&self) -> f64 {
        wrap_deg(self.boresight_deg + 0.5 * (self.gimbal_min_deg + self.gimbal_max_deg))
    }

    /// Signed margin of gimbal angle γ inside the gimbal freedom, degrees (> 0 inside).
    pub fn gimbal_margin_deg(&self, gimbal_deg: f64) -> f64 {
        0.5 * self.gimbal_span_deg() - wrap_deg(gimbal_deg - self.gimbal_centre_deg()).abs()
    }

    /// Gimbal angle relative to the boresight, degrees (the encoder reading).
    pub fn gimbal_relative_deg(&self, gimbal_deg: f64) -> f64 {
        wrap_deg(gimbal_deg - self.boresight_deg)
    }

    /// Signed margin of the LOS at gimbal angle γ above the earth limb plus `earth_margin_deg`,
    /// degrees: (180° − |γ|) − (ρ_E + margin).
    pub fn earth_margin_at_deg(&self, gimbal_deg: f64, earth_angular_radius_deg: f64) -> f64 {
        (180.0 - wrap_deg(gimbal_deg).abs()) - (earth_angular_radius_deg + self.earth_margin_deg)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap() {
        assert_eq!(wrap_deg(180.0), 180.0);
        assert_eq!(wrap_deg(-180.0), 180.0);
        assert_eq!(wrap_deg(190.0), -170.0);
        assert_eq!(wrap_deg(-540.0), 180.0);
        assert_eq!(wrap_deg(45.0), 45.0);
    }

    #[test]
    fn gimbal_margin_symmetric_and_asymmetric() {
        let t = TrackerConfig::baseline();
        assert!((t.gimbal_margin_deg(-90.0) - 45.0).abs() < 1e-12);
        assert!((t.gimbal_margin_deg(-129.47) - 5.53).abs() < 1e-9);
        assert!(t.gimbal_margin_deg(-136.0) < 0.0);
        assert!(t.gimbal_margin_deg(-44.0) < 0.0);
        let mut a = t.clone();
        a.boresight_deg = 180.0;
        a.gimbal_min_deg = -10.0;
        a.gimbal_max_deg = 30.0;
        // Window [170, 210] wraps through ±180.
        assert!(a.gimbal_margin_deg(-160.0) > 0.0);
        assert!(a.gimbal_margin_deg(175.0) > 0.0);
        assert!(a.gimbal_margin_deg(165.0) < 0.0);
        assert!(a.gimbal_margin_deg(-145.0) < 0.0);
    }
}
