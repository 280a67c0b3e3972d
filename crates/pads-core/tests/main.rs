//! The integration tests of pads-core, one test binary (one link instead of one per file: the
//! suite builds in a fraction of the time). Each file is a module; run one with its name as the
//! filter, e.g. `cargo test -p pads-core --test integration tracker_kinds`.

mod apparent_places;
mod astro_ephemerides;
mod availability_geometry;
mod bad_inputs;
mod budget_from_covariance;
mod calibration;
mod catalog_hipparcos;
mod covariance_corrected;
mod encoder_config;
mod encoder_counting_logic;
mod encoder_in_tracker;
mod encoder_noise_statistics;
mod encoder_report_figures;
mod layers;
mod look1_b2_sighting_times;
mod montecarlo_vs_covariance;
mod mounting;
mod mounting_placement;
mod moving_sky;
mod proptest_availability;
mod proptest_covariance;
mod proptest_kinds;
mod rules_doc;
mod seed1974_b2_rows;
mod seed1974_table_3_5;
mod selection_monotone;
mod simulation_vs_covariance;
mod tracker_kinds;
mod trade;
mod trade_hardware;
