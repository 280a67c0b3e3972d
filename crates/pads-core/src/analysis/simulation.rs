//! The simulation of a scenario ([`crate::simulation`]): its schedule, timeline, truth and
//! filter models, and the covariance run it is compared with.

use crate::calibration;
use crate::catalog::Catalog;
use crate::covariance::Schedule;
use crate::covariance::dynamics::PHYSICAL_COUPLING_SIGN;
use crate::error::PadsError;
use crate::scenario::ResolvedScenario;
use crate::simulation::ekf::EkfModel;
use crate::simulation::reference::CovarianceReference;
use crate::simulation::timeline::Timeline;
use crate::simulation::truth::{CalibrationTruth, TrackerTruth, TrueManeuver, TruthModel};
use crate::simulation::{self, SimulationConfig, SimulationInputs, SimulationResult};
use std::sync::Arc;

/// A scenario's simulation inputs, its schedule and the covariance run to compare with.
#[derive(Debug, Clone)]
pub struct PreparedSimulation {
    /// The schedule (one period).
    pub schedule: Schedule,
    /// The simulation's inputs.
    pub inputs: SimulationInputs,
    /// The covariance analysis of the same measurements.
    pub reference: CovarianceReference,
}

/// The truth and filter models of `scenario` with `timeline`.
pub fn inputs(scenario: &ResolvedScenario, timeline: Timeline) -> SimulationInputs {
    let model = scenario.tracker_model();
    let t = &scenario.tracker;
    let g = &scenario.gyro;
    let cal = scenario.calibration.as_ref();
    let walks = cal.map(CalibrationTruth::from_config);
    SimulationInputs {
        truth: TruthModel {
            orbit: scenario.orbit,
            gyro: *g,
            maneuvers: cal
                .map(|c| {
                    calibration::run::maneuver_segments(c)
                        .iter()
                        .map(|m| TrueManeuver {
                            start_s: m.start_s,
                            end_s: m.end_s,
                            axis: m.axis,
                            rate_rad_s: m.rate_rad_s,
                        })
                        .collect()
                })
                .unwrap_or_default(),
            calibration: walks,
            tracker: TrackerTruth {
                noise_cross_scan_arcsec: t.noise_cross_scan_arcsec,
                noise_along_scan_arcsec: t.noise_along_scan_arcsec,
                encoder: t.encoder,
                boresight_deg: t.boresight_deg,
                heads: model.heads.clone(),
            },
            orbital_aberration: scenario.apparent_places,
        },
        ekf: EkfModel {
            sigma_v: g.sigma_v_arcsec_per_sqrt_s,
            sigma_u: g.sigma_u_arcsec_per_s3_2,
            scale_factor_walk: walks.map_or(0.0, |w| w.scale_factor_walk_ppm_per_sqrt_s),
            misalignment_walk: walks.map_or(0.0, |w| w.misalignment_walk_arcsec_per_sqrt_s),
            tracker_walk: walks.map_or(0.0, |w| w.tracker_walk_arcsec_per_sqrt_s),
            noise_cross_scan_arcsec: t.noise_cross_scan_arcsec,
            noise_along_scan_arcsec: t.noise_along_scan_arcsec,
            encoder_sigma_arcsec: t.encoder.map_or(0.0, |e| e.sigma_arcsec),
            extra_variance_arcsec2: g.angle_noise_variance_arcsec2(),
            heads: model.heads,
        },
        filter: scenario.filter.clone(),
        timeline,
    }
}

/// The schedule of `scenario` and the simulation inputs over it (`user`: a loaded user
/// catalog).
pub fn prepare_inputs(
    scenario: &ResolvedScenario,
    user: Option<&Arc<Catalog>>,
) -> Result<(Schedule, SimulationInputs), PadsError> {
    let schedule = super::schedule_by_name(scenario, user)?;
    let catalog = match &scenario.schedule {
        Some(_) => None,
        None => Some(Catalog::by_name(scenario.catalog, user)?),
    };
    let prepared = catalog.map(|c| scenario.prepare_catalog(&c));
    let mag = scenario
        .tracker
        .mag_limit
        .max(scenario.tracker_kinds.two_axis.mag_limit);
    let maneuvers: Vec<(f64, f64)> = scenario
        .calibration
        .as_ref()
        .map(|c| c.maneuvers.iter().map(|m| (m.start_s, m.end_s)).collect())
        .unwrap_or_default();
    let timeline = Timeline::from_schedule(
        &schedule,
        &scenario.orbit,
        scenario.filter.duration_s,
        prepared.as_ref().map(|p| (p, p.count_brighter_than(mag))),
        &maneuvers,
    );
    let inputs = inputs(scenario, timeline);
    Ok((schedule, inputs))
}

/// The covariance analysis of `scenario` over `schedule` as the simulation's reference (the
/// physical coupling sign): the calibration filter when the scenario has a calibration section,
/// else the 6-state run.
pub fn reference(
    scenario: &ResolvedScenario,
    schedule: &Schedule,
) -> Result<CovarianceReference, PadsError> {
    let config = scenario.covariance_config();
    match &scenario.calibration {
        Some(c) => CovarianceReference::calibration(&config, c, schedule, PHYSICAL_COUPLING_SIGN),
        None => CovarianceReference::covariance(&config, schedule, PHYSICAL_COUPLING_SIGN),
    }
    .map_err(super::in_document)
}

/// Prepares the simulation of `scenario` (`user`: a loaded user catalog).
pub fn prepare(
    scenario: &ResolvedScenario,
    user: Option<&Arc<Catalog>>,
) -> Result<PreparedSimulation, PadsError> {
    let (schedule, inputs) = prepare_inputs(scenario, user)?;
    let reference = reference(scenario, &schedule)?;
    Ok(PreparedSimulation {
        schedule,
        inputs,
        reference,
    })
}

/// Simulates `scenario` and compares the runs with its covariance analysis.
pub fn simulate(
    scenario: &ResolvedScenario,
    user: Option<&Arc<Catalog>>,
    config: &SimulationConfig,
    progress: impl FnMut(usize, usize) -> bool,
) -> Result<SimulationResult, PadsError> {
    let p = prepare(scenario, user)?;
    simulation::run(&p.inputs, &p.reference, config, progress).map_err(super::in_document)
}
