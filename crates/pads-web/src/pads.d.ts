// ---- pads scenario and result shapes (hand-written; checked against the Rust types by the
// ---- `typescript_declarations_name_every_field` test in crates/pads-web/tests/dts.rs).

/** A scenario document: every field optional; unknown fields are errors. */
export interface Scenario {
  name?: string;
  orbit?: OrbitInput;
  /** UTC epoch of orbit angle 0, ISO 8601 (sun and moon from the date). Not with sun_longitude_deg. */
  epoch_utc?: string;
  /** Sun ecliptic longitude, deg: spring 0, summer 90, autumn 180, winter 270. */
  sun_longitude_deg?: number;
  /** With epoch_utc: the star schedule is rebuilt from the date every this many orbits (0–1000, whole; default 1; 0: the first orbit repeats). */
  sky_update_orbits?: number;
  apparent_places?: boolean;
  catalog?: "hipparcos" | "seed1974" | "user";
  tracker?: TrackerInput;
  gyro?: GyroInput;
  filter?: FilterInput;
  /** "corrected" (default) or the 1974 program's arithmetic. */
  fidelity?: "corrected" | "seed1974";
  /** A user star schedule replacing availability in the covariance analysis. */
  sightings?: { t_s: number; gimbal_deg: number }[];
  repeat_period_s?: number;
  /** The error budget (report Table 3-2): goal and rows. */
  budget?: BudgetInput;
  /** In-flight calibration states (extended 18-state filter) and calibration manoeuvres. */
  calibration?: CalibrationInput;
  /** Each tracker kind's assemblies (a given list replaces that kind's default). */
  hardware?: {
    single_gimbal?: AssemblyInput[]; two_axis?: AssemblyInput[]; fixed_head?: AssemblyInput[];
  };
}

export interface AssemblyInput {
  name: string;
  mass_kg: number;
  power_w?: number;
  envelope_mm?: [number, number, number];
  per_head?: boolean;
  source?: string;
}

export interface CalibrationInput {
  gyro_scale_factor_sigma_ppm?: number;
  gyro_misalignment_sigma_arcsec?: number;
  tracker_misalignment_sigma_arcsec?: number;
  gyro_scale_factor_stability_ppm_per_sqrt_h?: number;
  gyro_misalignment_stability_arcsec_per_sqrt_h?: number;
  tracker_misalignment_stability_arcsec_per_sqrt_h?: number;
  /** Whole turns about a body axis; sightings during a turn are skipped. */
  maneuvers?: { start_s: number; axis: "roll" | "pitch" | "yaw"; rate_deg_per_s: number; turns?: number }[];
}

export interface OrbitInput {
  preset?: "geo" | "geo1974" | "leo500";
  altitude_km?: number;
  radius_km?: number;
  inclination_deg?: number;
  raan_deg?: number;
}

export interface TrackerInput {
  boresight?: "zenith" | "45N" | "N" | "45S" | "S";
  boresight_deg?: number;
  gimbal_min_deg?: number;
  gimbal_max_deg?: number;
  mag_limit?: number;
  sun_exclusion_deg?: number;
  earth_margin_deg?: number;
  moon_exclusion_deg?: number;
  cross_scan_fov_deg?: number;
  noise_arcsec?: number;
  noise_cross_scan_arcsec?: number;
  noise_along_scan_arcsec?: number;
  /** Gimbal encoder configuration whose simulated readout error adds to the along-scan noise. */
  encoder?: EncoderConfigurationName;
  /** The tracker the analysis uses (default single_gimbal); all three are compared by `pads compare`. */
  kind?: TrackerKindName;
  /** Single gimbal: measurements per star pass through the cross-scan field (needs cross_scan_fov_deg). */
  measurements_per_pass?: number;
  pass_interval_s?: number;
  /** The two-axis tracker's inner gimbal and policy (outer gimbal: the fields above). */
  two_axis?: TwoAxisInput;
  /** Fixed heads (1 to 4; default one example head). */
  heads?: HeadInput[];
}

export type TrackerKindName = "single_gimbal" | "two_axis" | "fixed_head";
export type EncoderConfigurationName =
  "as_built" | "passive_phase_shifter" | "quiet_amplifiers" | "crystal_vco" | "both_fixes";

export interface TwoAxisInput {
  inner_min_deg?: number;
  inner_max_deg?: number;
  update_period_s?: number;
  selection?: "brightest" | "best_conditioned";
}

export interface HeadInput {
  /** Boresight in the body frame (x_r, y_r = orbit normal, z_r = nadir). */
  boresight_body?: [number, number, number];
  fov_deg?: number;
  mag_limit?: number;
  min_stars?: number;
  nea_cross_arcsec?: number;
  nea_roll_arcsec?: number;
  update_period_s?: number;
  sun_exclusion_deg?: number;
  earth_margin_deg?: number;
  moon_exclusion_deg?: number;
}

export interface GyroInput {
  preset?: GyroPresetName;
  sigma_v_arcsec_per_sqrt_s?: number;
  sigma_u_arcsec_per_s3_2?: number;
  /** Angle random walk, °/√h (alternative to sigma_v). */
  arw_deg_per_sqrt_h?: number;
  /** Rate random walk, °/h^3/2 (alternative to sigma_u). */
  rrw_deg_per_h3_2?: number;
  /** Datasheet bias stability, °/h (alternative to sigma_u). */
  bias_stability_deg_per_h?: number;
  angle_white_noise_arcsec?: number;
  quantization_arcsec?: number;
}

export type GyroPresetName = "report_case1" | "report_case2" | "k7g_gg334" | "report_case4"
  | "bendix64_pm_rig" | "astrix120" | "astrix200" | "ln200s" | "stim300";

export interface GyroModel {
  sigma_v_arcsec_per_sqrt_s: number;
  sigma_u_arcsec_per_s3_2: number;
  angle_white_noise_arcsec: number;
  quantization_arcsec: number;
}

export interface GyroPresetInfo {
  preset: GyroPresetName;
  name: string;
  source: string;
  arw_deg_per_sqrt_h: number;
  bias_figure_deg_per_h: number | null;
  sigma_u_from: string;
  model: GyroModel;
}

export type BudgetGroup = "star_tracker" | "gyro_reference" | "computation";
export type CovarianceTerm = "tracker_noise" | "gyro_angle_random_walk" | "gyro_rate_random_walk" | "initial_uncertainty"
  | "gyro_scale_factor" | "gyro_misalignment" | "tracker_misalignment";

export interface BudgetRowInput {
  group: BudgetGroup;
  name: string;
  /** One value for every axis, or [roll, pitch, yaw]. */
  sigma_arcsec?: number | [number, number, number];
  from_covariance?: CovarianceTerm;
  report_arcsec?: number;
  note?: string;
}

export interface BudgetInput {
  goal_arcsec?: number;
  rows?: BudgetRowInput[];
}

export interface FilterInput {
  initial_attitude_sigma_arcsec?: [number, number, number];
  initial_bias_sigma_deg_per_h?: number;
  duration_s?: number;
  settle_s?: number;
}

/** One invalid field: dotted path, offending value (JSON text), allowed range, reason. */
export interface ScenarioError {
  field: string;
  value: string;
  allowed: string;
  reason: string;
}

/** What every API function throws. */
export interface PadsError extends Error {
  name: "PadsError";
  kind: "validation" | "catalog" | "no_user_catalog" | "chart" | "argument" | "cancelled" | "internal" | "pads";
  field?: string;
  value?: string;
  allowed?: string;
  reason?: string;
  errors: ScenarioError[];
}

export interface Validation {
  valid: boolean;
  errors: ScenarioError[];
  /** The scenario with every default applied (null when invalid). */
  resolved: ResolvedScenario | null;
}

/** The resolved scenario (core `ResolvedScenario`); see the Rust documentation for every field. */
export interface ResolvedScenario {
  name: string | null;
  orbit: { radius_km: number; mu_km3_s2: number; earth_radius_km: number; inclination_deg: number; raan_deg: number };
  epoch: unknown | null;
  sun_longitude_deg: number;
  /** Omitted when 1 (the default). */
  sky_update_orbits?: number;
  apparent_places?: boolean;
  obliquity_rad: number;
  catalog: "hipparcos" | "seed1974" | "user";
  tracker: {
    boresight_deg: number; gimbal_min_deg: number; gimbal_max_deg: number; mag_limit: number;
    sun_exclusion_deg: number; earth_margin_deg: number; moon_exclusion_deg: number | null;
    cross_scan_fov_deg: number | null; noise_cross_scan_arcsec: number; noise_along_scan_arcsec: number;
    encoder?: { configuration: EncoderConfigurationName; sigma_arcsec: number };
  };
  tracker_kinds: {
    kind: TrackerKindName;
    passes: { measurements_per_pass: number; pass_interval_s: number | null };
    two_axis: {
      boresight_deg: number; outer_min_deg: number; outer_max_deg: number; inner_min_deg: number;
      inner_max_deg: number; mag_limit: number; sun_exclusion_deg: number; earth_margin_deg: number;
      moon_exclusion_deg: number | null; update_period_s: number; selection: "brightest" | "best_conditioned";
    };
    heads: {
      boresight_body: [number, number, number]; fov_deg: number; mag_limit: number; min_stars: number;
      nea_cross_arcsec: number; nea_roll_arcsec: number; update_period_s: number;
      sun_exclusion_deg: number; earth_margin_deg: number; moon_exclusion_deg: number | null;
    }[];
  };
  gyro: GyroModel;
  budget: { goal_arcsec: number; rows: BudgetRowInput[] };
  /** The resolved calibration section, when given (manoeuvres with their end times). */
  calibration?: {
    gyro_scale_factor_sigma_ppm: number; gyro_misalignment_sigma_arcsec: number; tracker_misalignment_sigma_arcsec: number;
    gyro_scale_factor_stability_ppm_per_sqrt_h: number; gyro_misalignment_stability_arcsec_per_sqrt_h: number;
    tracker_misalignment_stability_arcsec_per_sqrt_h: number;
    maneuvers: { start_s: number; end_s: number; axis: "roll" | "pitch" | "yaw"; rate_deg_per_s: number; turns: number }[];
  };
  filter: { initial_attitude_sigma_arcsec: [number, number, number]; initial_bias_sigma_deg_per_h: number; duration_s: number; settle_s: number };
  fidelity: "corrected" | "seed1974";
  schedule: { sightings: { t_s: number; gimbal_deg: number }[]; repeat_period_s: number } | null;
  /** The hardware of each tracker kind (report Table 2-1 for the single gimbal by default). */
  hardware: { single_gimbal: Assembly[]; two_axis: Assembly[]; fixed_head: Assembly[] };
}

/** One hardware assembly: mass, power, envelope and where the figures come from. */
export interface Assembly {
  name: string;
  mass_kg: number;
  power_w: number;
  /** Length, width, height, mm, when known. */
  envelope_mm?: [number, number, number];
  /** Counts once per fixed head. */
  per_head: boolean;
  source: string;
}

/** A hardware configuration's totals. */
export interface HardwareTotals {
  mass_kg: number;
  power_w: number;
  /** Sum of the known envelopes' volumes, litres. */
  volume_l: number;
  /** Assemblies whose envelope is unknown (not in volume_l). */
  envelope_unknown: string[];
}

export interface FieldRule {
  field: string;
  unit: string;
  min: number;
  min_bound: "inclusive" | "exclusive";
  max: number;
  max_bound: "inclusive" | "exclusive";
  integer: boolean;
  /** A JSON boolean field (`true`/`false`); absent for numeric rules. */
  boolean?: boolean;
  default: string;
  description: string;
  /** The allowed range as text, e.g. "0 < x ≤ 3600 arcsec". */
  allowed: string;
}

export interface Sighting {
  t_s: number;
  orbit_angle_deg: number;
  gimbal_deg: number;
  gimbal_relative_deg: number;
  crossing: "first" | "second";
  star: { id: number; name: string; mag: number; catalog_index: number };
  margins: { gimbal_deg: number; sun_deg: number; earth_deg: number; moon_deg: number | null };
  gap_after_deg: number;
  pass_duration_s: number | null;
}

export interface AvailabilityResult {
  orbit_period_s: number;
  orbit_rate_rad_s: number;
  earth_angular_radius_deg: number;
  catalog: { name: string; magnitude_system: "johnson_v" | "s20" | "hipparcos_hp" | "unspecified"; star_count: number };
  sun_direction: [number, number, number];
  sightings: Sighting[];
  gaps: {
    count: number; max_deg: number; max_s: number; mean_deg: number;
    max_start_deg: number | null; max_end_deg: number | null;
    histogram: { lower_deg: number; upper_deg: number; count: number }[];
  };
  rejections: { magnitude: number; sun: number; on_orbit_normal: number; gimbal: number; earth: number; moon: number };
}

export interface Preset {
  id: string;
  group: string;
  label: string;
  scenario: Scenario;
  /** What the 1974 report printed for this case. */
  printed: string;
}

export interface FidelitySummary {
  fidelity: "corrected" | "seed1974";
  scenario: Scenario;
  catalog: string;
  count: number;
  max_gap_deg: number;
  mean_gap_deg: number;
  orbit_period_s: number;
  /** Covariance of the variant: mean σ after settling (roll, pitch, yaw), arcsec. */
  mean_sigma_arcsec: [number, number, number];
  final_bias_sigma_deg_per_h: [number, number, number];
}

export interface SweepResult {
  days: { day: number; date_utc: string | null; sun_longitude_deg: number; count: number; max_gap_deg: number }[];
  min_count: number;
  max_count: number;
  worst_max_gap_deg: number;
  worst_day: number;
}

export type Axes = [number, number, number];

/** One processed sighting of a covariance run (σ in arcsec, roll/pitch/yaw). */
export interface UpdateRecord {
  t_s: number;
  sighting_index: number;
  period_index: number;
  gimbal_deg: number;
  pre_sigma_arcsec: Axes;
  post_sigma_arcsec: Axes;
  pre_rss_arcsec: number;
  post_rss_arcsec: number;
  pre_roll_pitch_rss_arcsec: number;
  post_roll_pitch_rss_arcsec: number;
  post_bias_sigma_deg_per_h: Axes;
}

export interface CovarianceResult {
  fidelity: "corrected" | "seed1974";
  history: UpdateRecord[];
  mean_sigma_arcsec: Axes;
  rms_spread_arcsec: Axes;
  performance: { window_start_s: number; window_s: number; mean_sigma_arcsec: Axes; rms_spread_arcsec: Axes; rms_sigma_arcsec: Axes };
  final_bias_sigma_deg_per_h: Axes;
  final_attitude_sigma_arcsec: Axes;
  max_pre_sigma_after_settle_arcsec: Axes;
  updates: number;
  sightings_per_period: number;
  period_s: number;
  schedule_source: "availability" | "user";
  /** σ(t) on a uniform grid with the envelope around each sample. */
  dense?: { t_s: number[]; sigma_arcsec: Axes[]; min_sigma_arcsec: Axes[]; max_sigma_arcsec: Axes[] };
  notes: string[];
}

export interface BudgetResult {
  rows: { group: BudgetGroup; name: string; sigma_arcsec: Axes; source: string; report_arcsec: number | null; note: string | null }[];
  subtotals: { group: BudgetGroup; rss_arcsec: Axes }[];
  total_arcsec: Axes;
  goal_arcsec: number;
  margin_arcsec: Axes;
  meets_goal: [boolean, boolean, boolean];
  covariance: {
    tracker_noise_arcsec: Axes; gyro_angle_random_walk_arcsec: Axes; gyro_rate_random_walk_arcsec: Axes;
    initial_uncertainty_arcsec: Axes; total_rms_arcsec: Axes;
    /** With a calibration section (from the 18-state calibration filter). */
    gyro_scale_factor_arcsec?: Axes; gyro_misalignment_arcsec?: Axes; tracker_misalignment_arcsec?: Axes;
  };
  notes: string[];
}

// ---------- the gimbal encoder readout simulator (report §2.2): encoder(), encoderRules() ----------

/** The encoder document: every field optional (`{}` = the defaults); `encoderRules()` gives each
 *  field's unit, range and default. */
export interface EncoderDocument {
  seed?: number;
  readings?: number;
  histogram_samples?: number;
  angle_deg?: number;
  channel_speed?: number;
  phase_sweep_points?: number;
  readings_per_phase?: number;
  counter?: {
    clock_hz?: number; counts_per_clock_period?: number; excitation_numerator?: number;
    excitation_denominator?: number; cycles_per_reading?: number; bits?: number;
    clock_lead_lsb?: number; quantized?: boolean;
  };
  noise?: {
    front_end_jitter_rms_ns?: number; vco_period_jitter_rms_ns?: number; vco_period_correlation?: number;
    pll_correction_per_cycle?: number; quiet_amplifier_factor?: number; crystal_vco_period_jitter_rms_ns?: number;
  };
  static_errors?: {
    multi_speed?: number; as_found_quadrature_error_deg?: number; quadrature_error_deg?: number;
    gain_unbalance_percent?: number; coupling_ripple_p_p_deg?: number; coupling_phase_deg?: number;
    inductosyn_coarse_error_deg?: number; inductosyn_coarse_error_phase_deg?: number;
    inductosyn_fine_error_arcsec?: number; electrical_zero_deg?: number; travel_min_deg?: number;
    travel_max_deg?: number; curve_points?: number;
  };
}

/** The noise sources of one configuration. */
export interface EncoderNoiseModel {
  front_end_jitter_rms_ns: number;
  vco_period_jitter_rms_ns: number;
  vco_period_correlation: number;
  pll_correction_per_cycle: number;
}

/** The resolved encoder document (every default applied). */
export interface EncoderConfig {
  seed: number;
  readings: number;
  histogram_samples: number;
  angle_deg: number;
  channel_speed: number;
  phase_sweep_points: number;
  readings_per_phase: number;
  counter: {
    clock_hz: number; counts_per_clock_period: number; excitation_numerator: number;
    excitation_denominator: number; cycles_per_reading: number; bits: number;
    clock_lead_lsb: number; quantized: boolean;
  };
  noise: { as_built: EncoderNoiseModel; quiet_amplifier_factor: number; crystal_vco_period_jitter_rms_ns: number };
  static_errors: {
    multi_speed: number; as_found_quadrature_error_deg: number; quadrature_error_deg: number;
    gain_unbalance_percent: number; coupling_ripple_p_p_deg: number; coupling_phase_deg: number;
    inductosyn_coarse_error_deg: number; inductosyn_coarse_error_phase_deg: number;
    inductosyn_fine_error_arcsec: number; electrical_zero_deg: number; travel_min_deg: number;
    travel_max_deg: number; curve_points: number;
  };
}

/** Statistics of repeated readings (counts). */
export interface EncoderNoiseSummary {
  readings: number;
  std_counts: number;
  mean_offset_counts: number;
  rms_error_counts: number;
  /** Mean over whole batches of `batch_size` readings of max − min. */
  peak_to_peak_counts: number;
  peak_to_peak_min_counts: number;
  peak_to_peak_max_counts: number;
  batch_size: number;
  excess_kurtosis: number;
  levels_spanned: number;
}

/** One histogram bin (one count wide). */
export interface EncoderHistogramBin {
  reading_counts: number;
  /** Bin centre minus the exact phase, counts. */
  offset_counts: number;
  offset_arcsec: number;
  readings: number;
  fraction: number;
}

/** One hardware configuration's noise at the fixed angle and over the gate phase. */
export interface EncoderConfigurationResult {
  name: EncoderConfigurationName;
  description: string;
  noise: EncoderNoiseModel;
  std_counts: number;
  peak_to_peak_counts: number;
  half_width_counts: number;
  std_arcsec: number;
  half_width_arcsec: number;
  summary: EncoderNoiseSummary;
  histogram: EncoderHistogramBin[];
  first_batch_histogram: EncoderHistogramBin[];
  vco_phase_rms_ns: number;
  phase_sweep: { gate_fraction_of_pulse: number; phase_counts: number; std_counts: number; mean_offset_counts: number; peak_to_peak_counts: number }[];
  phase_averaged_std_counts: number;
  phase_averaged_rms_error_counts: number;
  noise_quantization_1sigma_arcsec: number;
}

/** The error-vs-angle curve of one hardware state. */
export interface EncoderStaticCurve {
  name: "as_found" | "capacitor_fixed" | "shielded";
  description: string;
  coarse_p_p_deg: number;
  ripple_p_p_deg: number;
  ripple_period_deg: number;
  ripple_period_measured_deg: number | null;
  coarse_alignment_deg: number;
  fine_p_p_arcsec: number;
  combined_p_p_arcsec: number;
  slip_margin_deg: number;
  slip_fraction: number;
  samples: { gimbal_deg: number; coarse_error_deg: number; ripple_deg: number; fine_error_arcsec: number; combined_error_arcsec: number; cycle_slip: number }[];
}

/** A report figure beside the simulated value. */
export interface EncoderReportCheck {
  quantity: string;
  report: string;
  simulated: string;
  basis: string;
  agrees: boolean | null;
  comparison: string;
}

/** What `encoder()` returns (core `EncoderResult`). */
export interface EncoderResult {
  config: EncoderConfig;
  timing: {
    excitation_hz: number; clock_periods_per_cycle: number; pulses_per_cycle: number; count_pulse_period_ns: number;
    precession_pulses: number; counts_per_revolution: number; vernier_quantum_counts: number; lsb_ns: number;
    lsb_arcsec: number; lsb_arcsec_fine: number; reading_rate_hz: number;
  };
  fixed_angle: {
    angle_deg: number; channel_speed: number; electrical_phase_deg: number; phase_counts: number;
    gate_width_pulses: number; gate_fraction_of_pulse: number; ideal_reading_counts: number;
  };
  configurations: EncoderConfigurationResult[];
  static_errors: EncoderStaticCurve[];
  both_fixes_unquantized: EncoderNoiseSummary;
  report_checks: EncoderReportCheck[];
}

/** The limits the page applies to files before reading them (`inputLimits()`). */
export interface InputLimits {
  scenario_bytes: number;
  /** Deepest nesting of arrays and objects in a scenario document. */
  json_depth: number;
  user_catalog_bytes: number;
  user_catalog_rows: number;
}

/** A loaded user catalog (`loadUserCatalog`, `userCatalog`). */
export interface CatalogInfo {
  name: string;
  magnitude_system: "johnson_v" | "s20" | "hipparcos_hp" | "unspecified";
  star_count: number;
}

/** Updates per run of a Monte-Carlo and the core's bounds (runs × updates ≤ max_steps). */
export interface MonteCarloSize {
  updates: number;
  max_steps: number;
  max_updates: number;
}

/** Statistics of a Monte-Carlo at one update (σ and RMS in arcsec, bias in °/h). */
export interface McUpdate {
  t_s: number;
  covariance_pre_sigma_arcsec: Axes;
  sample_pre_rms_arcsec: Axes;
  covariance_post_sigma_arcsec: Axes;
  sample_post_rms_arcsec: Axes;
  covariance_post_bias_sigma_deg_per_h: Axes;
  sample_post_bias_rms_deg_per_h: Axes;
  /** Run-averaged NEES before / after the update (expected: nees_dof). */
  nees_pre: number;
  nees_post: number;
}

/** A Monte-Carlo check of the covariance (`montecarlo`; the CLI's `pads montecarlo`). */
export interface MonteCarloResult {
  fidelity: "corrected" | "seed1974";
  runs: number;
  seed: number;
  updates: McUpdate[];
  nees_dof: number;
  /** 95 % interval of the run-averaged NEES at one update (χ² of nees_dof × runs). */
  nees_interval_95: [number, number];
  fraction_pre_nees_inside_95: number;
  fraction_post_nees_inside_95: number;
  mean_nees: number;
  /** Bounds of s²/σ² at a family-wise 1 % level (Bonferroni over updates and axes). */
  variance_ratio_bounds_99_family: [number, number];
  all_variance_ratios_within_bounds: boolean;
  max_variance_ratio_deviation: number;
  notes: string[];
}

/** One tracker kind of `compareTrackers` (σ in arcsec, roll/pitch/yaw). */
export interface KindSummary {
  kind: "single_gimbal" | "two_axis" | "fixed_head";
  sightings_per_orbit: number;
  max_gap_deg: number;
  max_gap_s: number;
  mean_sigma_arcsec: Axes;
  rms_sigma_arcsec: Axes;
  max_pre_sigma_after_settle_arcsec: Axes;
  final_bias_sigma_deg_per_h: Axes;
  budget_total_arcsec: Axes;
  meets_goal: [boolean, boolean, boolean];
  dense?: { t_s: number[]; sigma_arcsec: Axes[]; min_sigma_arcsec: Axes[]; max_sigma_arcsec: Axes[] };
  /** √(Σ mean σ²) over the axes, arcsec. */
  rss_mean_sigma_arcsec: number;
  /** Total mass, power and known volume of the kind's hardware. */
  hardware: HardwareTotals;
  /** No other kind both lighter (less power) and more accurate. */
  on_mass_frontier: boolean;
  on_power_frontier: boolean;
  notes: string[];
}

/** The tracker kinds on one scenario (`compareTrackers`; the CLI's `pads compare`). */
export interface CompareResult {
  kinds: KindSummary[];
  goal_arcsec: number;
  notes: string[];
}

// ---------- trade studies: tradeFields(), tradePlan(), trade(), tradeScenario(), tradeChartSvg(), tradeChartPick() ----------

/** A metric of a design point; per-axis metrics are [roll, pitch, yaw]. */
export type TradeMetric =
  | "sightings_per_orbit" | "max_gap_deg" | "mean_gap_deg" | "mean_sigma_arcsec" | "rss_mean_sigma_arcsec"
  | "worst_sigma_arcsec" | "final_bias_sigma_deg_per_h" | "budget_total_arcsec" | "pass" | "margin_arcsec"
  | "mass_kg" | "power_w";

/** A value of a varied input: a number, or a name of a choice field. */
export type TradeValue = number | string;

/** A trade study: the fixed scenario, 1 to 3 varied inputs by document path, the metrics. */
export interface TradeDefinition {
  /** The fixed inputs (absent: the default scenario). */
  scenario?: Scenario;
  /** `values`: "start:stop:step", "a,b,c", or a list of numbers (names for a choice field). */
  vary: { path: string; values: string | TradeValue[] }[];
  /** Absent: every metric. Only what they need is computed (availability alone is fast). */
  metrics?: TradeMetric[];
}

/** An input a study may vary (`tradeFields()`). */
export interface TradeFieldInfo {
  path: string;
  label: string;
  kind: "number" | "choice";
  unit: string;
  /** The field's rule (numbers): bounds, whole numbers; `allowed` is its text. */
  rule: Omit<FieldRule, "allowed"> | null;
  allowed: string;
  /** The names of a choice field (empty for numbers). */
  choices: string[];
  /** A sensible default: "start:stop:step" or "a,b,c", and its values. */
  default_spec: string;
  default_values: TradeValue[];
  /** Whether the star schedule depends on the input (points differing only in inputs where this is false share one). */
  schedule: boolean;
  /** The scenario's own value (the current design), when it has one. */
  current: TradeValue | null;
}

/** One varied input of a plan. */
export interface TradePlanAxis {
  path: string;
  label: string;
  unit: string;
  kind: "number" | "choice";
  values: TradeValue[];
  schedule: boolean;
  current: TradeValue | null;
}

/** `tradePlan()`: what a study computes and how its points share work. */
export interface TradePlan {
  axes: TradePlanAxis[];
  /** Values per axis; point index = row-major over the axes (the last axis fastest). */
  shape: number[];
  points: number;
  metrics: TradeMetric[];
  /** Point indices that share a star schedule (split workers along these). */
  groups: number[][];
  /** The fixed scenario's budget goal, arcsec (null when the scenario is invalid). */
  goal_arcsec: number | null;
  max_points: number;
}

/** Which points `trade()` evaluates. */
export type TradeRange = { start: number; count: number } | { points: number[] };

/** A design point's metrics (those the study asked for). */
export interface PointMetrics {
  sightings_per_orbit?: number;
  max_gap_deg?: number;
  mean_gap_deg?: number;
  mean_sigma_arcsec?: Axes;
  rss_mean_sigma_arcsec?: number;
  worst_sigma_arcsec?: Axes;
  final_bias_sigma_deg_per_h?: Axes;
  budget_total_arcsec?: Axes;
  pass?: boolean;
  margin_arcsec?: Axes;
  /** Hardware mass of the point's tracker kind (the scenario's `hardware`), kg. */
  mass_kg?: number;
  /** Hardware power of the point's tracker kind, W. */
  power_w?: number;
}

/** Why a point has no metrics: the first field error, and all of them. */
export interface PointError {
  kind: "validation" | "no_user_catalog" | "catalog" | "cancelled";
  field: string;
  value: string;
  allowed: string;
  reason: string;
  errors: ScenarioError[];
}

/** One design point: its metrics, or its error. */
export type TradePoint = { index: number; values: TradeValue[] } & ({ metrics: PointMetrics } | { error: PointError });

/** `trade()`: the points asked for, in that order. */
export interface TradeChunk {
  points: TradePoint[];
  /** Star schedules computed for these points (the others came from earlier calls on this engine). */
  schedules_computed: number;
}

/** `tradeChartSvg()` options. */
export interface TradeChartOptions {
  metric: TradeMetric;
  /** Which axis of a per-axis metric a heat map shows (default "max": the worst). */
  component?: "max" | "roll" | "pitch" | "yaw";
}

/** `tradeChartPick()`: the design point under the cursor. */
export interface TradeReadout {
  /** "trade" (one input) or "map-k" (the heat map of the third input's value k). */
  panel: string;
  /** Its index in grid order. */
  index: number;
  /** Its value of each varied input. */
  inputs: { path: string; label: string; unit: string; value: TradeValue }[];
  /** "pending": not computed yet. */
  status: "computed" | "invalid" | "pending";
  /** Every metric of the point (those the study computed). */
  metrics: PointMetrics | null;
  /** Why an invalid point has none: its first field error. */
  error: { kind: string; field: string; value: string; allowed: string; reason: string } | null;
  /** Where the point is drawn, chart pixels. */
  x_px: number;
  y_px: number;
}

// ---------- calibration on the page: calibration(), calibrationBudget(), calibrationChartSvg() ----------

/** One calibration state's observability (`CalibrationResult.states`). */
export interface StateObservability {
  index: number;
  state: string;
  group: "gyro_scale_factor" | "gyro_misalignment" | "tracker_misalignment";
  /** "ppm" or "arcsec": the unit of the σ fields. */
  unit: string;
  prior_sigma: number;
  open_loop_sigma: number;
  final_sigma: number;
  sigma_ratio: number;
  best_sigma_ratio: number;
  best_ratio_t_s: number;
  observable: boolean;
}

/** `calibration()`: the 18-state in-flight calibration filter (as `pads calibration --format json`). */
export interface CalibrationResult {
  config: NonNullable<ResolvedScenario["calibration"]>;
  states: StateObservability[];
  observable_ratio_threshold: number;
  information: {
    scaled_eigenvalues: number[];
    rank: number;
    unobservable_directions: number;
    null_checks: { direction: string; relative_residual: number }[];
  };
  performance: { window_start_s: number; window_s: number; mean_sigma_arcsec: Axes; rms_spread_arcsec: Axes; rms_sigma_arcsec: Axes };
  final_attitude_sigma_arcsec: Axes;
  final_bias_sigma_deg_per_h: Axes;
  /** RMS attitude σ over the window by source, arcsec per axis. */
  contributions: {
    initial_uncertainty_arcsec: Axes; tracker_noise_arcsec: Axes; gyro_angle_random_walk_arcsec: Axes;
    gyro_rate_random_walk_arcsec: Axes; gyro_scale_factor_arcsec: Axes; gyro_misalignment_arcsec: Axes;
    tracker_misalignment_arcsec: Axes; total_rms_arcsec: Axes;
  };
  history: {
    t_s: number; attitude_sigma_arcsec: Axes; bias_sigma_deg_per_h: Axes; scale_factor_sigma_ppm: Axes;
    misalignment_sigma_arcsec: [number, number, number, number, number, number]; tracker_misalignment_sigma_arcsec: Axes;
  }[];
  updates: number;
  skipped_sightings: { t_s: number; maneuver_index: number }[];
  notes: string[];
}

/** `calibrationBudget()`: the budget rows fed by the calibration filter, the budget's total and goal. */
export interface CalibrationBudget {
  rows: BudgetResult["rows"];
  total_arcsec: Axes;
  goal_arcsec: number;
  meets_goal: [boolean, boolean, boolean];
}

// ---------- designs compared: summary(), diff() ----------

/** `summary()`: a design's trade metrics and summaries (a `pads batch` line without `line`). */
export interface PointAnalysis {
  metrics: PointMetrics;
  availability: { sightings_per_orbit: number; max_gap_deg: number; max_gap_s: number; mean_gap_deg: number; period_s: number };
  covariance?: {
    fidelity: "corrected" | "seed1974"; mean_sigma_arcsec: Axes; rms_sigma_arcsec: Axes; rms_spread_arcsec: Axes;
    max_pre_sigma_after_settle_arcsec: Axes; final_attitude_sigma_arcsec: Axes; final_bias_sigma_deg_per_h: Axes; updates: number;
  };
  budget?: { total_arcsec: Axes; goal_arcsec: number; margin_arcsec: Axes; meets_goal: [boolean, boolean, boolean] };
}

/** `diff()`: every summary figure of a baseline and the current design, and current − baseline. */
export interface DiffResult {
  rows: { figure: string; label: string; unit: string; baseline: number | null; current: number | null; delta: number | null }[];
}

// ---------- pinned designs drawn over the charts: attitudeHistoryOverlaySvg(), … ----------

/** A pinned design drawn over a chart (`attitudeHistoryOverlaySvg`, `gapChartOverlaySvg`, `budgetChartSvg`,
 *  `gyroCurveOverlaySvg`; at most 4): its legend label (1–80 characters) and its scenario. */
export interface PinnedDesign {
  label: string;
  scenario: Scenario;
}

// ---- interactive charts (Pads.chart, Pads.pickChart) ----

/** How a chart is drawn: size, px; an x range (attitude: h; gaps, heads, two-axis: orbit
 *  angle, deg; sweep: days), both ends or neither; a sweep's days; a Monte-Carlo's runs, seed. */
export interface ChartViewSpec {
  width: number;
  height: number;
  x_min?: number;
  x_max?: number;
  days?: number;
  runs?: number;
  seed?: number;
  /** Pinned designs drawn over the attitude, gap and gyro charts (at most 4). */
  pins?: PinnedDesign[];
  /** App. B.2 case ("C1" … "C8") whose printed σ the attitude chart draws as rings (guide). */
  b2_case?: string;
  /** Gyro sample rate of the "simulation" chart, Hz (default 10). */
  gyro_rate_hz?: number;
  /** A simulated run's error drawn on the attitude chart (see SimulationResult). */
  simulation?: TraceSpec;
}
export interface RectPx { left: number; top: number; width: number; height: number }
/** Data lo…hi ↦ pixels px_at_lo…px_at_hi (y: px_at_lo is the bottom). */
export interface AxisMap { lo: number; hi: number; scale: "linear" | "log10"; px_at_lo: number; px_at_hi: number }
export interface PanelLayout { id: string; plot_px: RectPx; x: AxisMap; y: AxisMap }
export interface ChartLayout {
  width_px: number;
  height_px: number;
  caption_px: RectPx | null;
  legends_px: RectPx[];
  panels: PanelLayout[];
}
export interface ChartDrawing { svg: string; layout: ChartLayout }

export interface SightingReadout {
  t_s: number;
  orbit_angle_deg: number;
  gimbal_deg: number;
  gimbal_relative_deg: number;
  crossing: "first" | "second";
  gap_after_deg: number;
}
export interface StarReadout {
  name: string;
  id: number;
  catalog_id: string;
  mag: number;
  ra_deg: number;
  dec_deg: number;
  distance_px: number;
  sightings: SightingReadout[];
}
export interface SkyReadout { orbit_lon_deg: number; orbit_lat_deg: number; star: StarReadout | null }
export interface CelestialReadout { ra_deg: number; dec_deg: number; star: StarReadout | null }
export interface SightedStarReadout { name: string; id: number; mag: number; sighting: SightingReadout; distance_px: number }
export type GapReadout =
  | { panel: "sightings"; orbit_angle_deg: number; gimbal_relative_deg: number; nearest: SightedStarReadout | null }
  | { panel: "histogram"; gap_deg: number; bin: { lower_deg: number; upper_deg: number; count: number } | null };
export interface AttitudeReadout {
  panel: "attitude" | "error" | "bias";
  t_h: number;
  sigma_arcsec: Axes | null;
  rss_arcsec: number | null;
  bias_sigma_deg_per_h: Axes | null;
  nearest_update: { index: number; t_h: number } | null;
  /** The simulated error at the cursor (when the view has `simulation`). */
  simulated?: TraceReadout;
}
export interface GyroReadout { panel: "sigma_theta" | "allan"; x_s: number; curves: { label: string; value: number | null }[] }
export interface SweepReadout { panel: "count" | "gap"; cursor_day: number; day: { day: number; count: number; max_gap_deg: number } }
export interface CompareReadout { cursor_sigma_arcsec: number; label: string; axis: "roll" | "pitch" | "yaw" | null; kind: KindSummary }
export interface MonteCarloReadout { panel: string; cursor_t_h: number; index: number; t_h: number; update: McUpdate }
export interface HeadOutage { start_deg: number; end_deg: number; start_s: number; duration_s: number; cause: "sun" | "earth" | "moon" | "too_few_stars" }
export interface HeadsReadout {
  panel: "outages" | "stars";
  orbit_angle_deg: number;
  t_s: number;
  head: number | null;
  outage: HeadOutage | null;
  stars_in_field: number[];
}
export interface TwoAxisUpdate {
  t_s: number;
  orbit_angle_deg: number;
  star: string;
  id: number;
  mag: number;
  outer_deg: number;
  inner_deg: number;
  candidates: number;
}
export interface TwoAxisReadout { panel: "outer" | "inner"; orbit_angle_deg: number; update: TwoAxisUpdate | null }
export type ChartReadout = SkyReadout | CelestialReadout | GapReadout | AttitudeReadout | GyroReadout
  | SweepReadout | CompareReadout | MonteCarloReadout | HeadsReadout | TwoAxisReadout | SimulationReadout;
// ---------- mounting map on the page (issue 18 §4): mountMapPlan(), mountMapPart(), mountMapSvg(), mountMapPick(), mountJoint() ----------
/** The map's options (absent: 4°, 1 date, 365 days). */
export interface MountOptions { resolution_deg?: number; dates?: number; span_days?: number }
/** `mountMapPlan()`: the map's size, a key that changes exactly when its figures can, and the
 *  scenario's fixed heads (empty for another kind). */
export interface MountPlan {
  directions: number;
  dates: number;
  resolution_deg: number;
  key: string;
  tracker_kind: "single_gimbal" | "two_axis" | "fixed_head";
  heads: [number, number, number][];
}
/** Outage seconds per orbit by cause (mean over the dates). */
export interface MountOutageTimes { sun_s: number; earth_s: number; moon_s: number; too_few_stars_s: number }
/** One body direction's figures (as `pads mount-map` prints them). */
export interface MountDirection {
  boresight_body: [number, number, number];
  azimuth_deg: number;
  elevation_deg: number;
  available_fraction: number;
  worst_available_fraction: number;
  worst_date: number;
  max_outage_s: number;
  outage_by_cause: MountOutageTimes;
  mean_stars_in_fov: number;
}
/** `mountMapPick()`: the direction nearest the cursor. */
export interface MountReadout { azimuth_deg: number; elevation_deg: number; index: number; direction: MountDirection; class: string }
/** `mountJoint()`: the fixed heads together and each alone. */
export interface MountJoint {
  joint: { at_least_one_fraction: number; at_least_two_fraction: number; worst_at_least_one_fraction: number; max_combined_outage_s: number };
  heads: MountDirection[];
}

// ---- "Reproduce the report" guide and the 1974 mode's inputs (Pads.guideSteps, guideCompare, reportInputs; guide.rs) ----

/** A value printed in the report: one number, or roll / pitch / yaw. */
export interface PrintedValue {
  quantity: string;
  unit: "" | "deg" | "arcsec" | "deg/h";
  text: string;
  values: number[];
  /** The printed precision used as the agreement tolerance. */
  tolerance: number;
  /** App. B.2: the printed RSS columns confirm the reading. */
  validated: boolean;
}
/** One report case of the guide. */
export interface GuideStep {
  id: string;
  group: "Table 3-1" | "App. B.2" | "Table 3-5";
  title: string;
  description: string;
  scenario: Scenario;
  printed_text: string;
  printed: PrintedValue[];
  /** The core's explanation where the recomputation differs from the print. */
  explanation: string;
  /** The App. B.2 case drawn as rings on the attitude chart. */
  b2_case: string | null;
}
export interface GuideRow {
  printed: PrintedValue;
  computed: (number | null)[];
  /** computed − printed. */
  difference: (number | null)[];
  agrees: boolean;
}
export interface GuideComparison {
  step: string;
  rows: GuideRow[];
  agreeing: number;
  explanation: string;
}
/** An input of the report's cases beside the document's. */
export interface ReportInput {
  input: string;
  path: string;
  report: string;
  current: string;
  same: boolean;
  /** Set by "use the report's catalog, orbit and season". */
  one_click: boolean;
}
export interface ReportInputs {
  inputs: ReportInput[];
  /** The document with the report's catalog, orbit and season. */
  document: Scenario;
}

// ---------- simulation on the page (issue 15): Pads.simulate, the attitude chart's error
// trace (ChartViewSpec.simulation), the "simulation" chart ----------

/** The error history of one simulated run, sampled just before and after every update. */
export interface ErrorHistory {
  t_s: number[];
  post_update: boolean[];
  /** True − estimated attitude, body frame (roll, pitch, yaw), arcsec. */
  error_arcsec: Axes[];
  bias_error_deg_per_h: Axes[];
  ekf_sigma_arcsec: Axes[];
  ekf_bias_sigma_deg_per_h: Axes[];
  covariance_sigma_arcsec: Axes[];
}
/** `pads simulate`: N nonlinear truth + EKF runs against the covariance analysis. */
export interface SimulationResult {
  runs: number;
  seed: number;
  gyro_rate_hz: number;
  gyro_samples_per_run: number;
  updates_per_run: number;
  ekf_states: number;
  window_s: [number, number];
  window_samples: number;
  nees_dof: number;
  mean_nees: number;
  nees_bounds_95: [number, number];
  fraction_nees_inside_95: number;
  mean_ekf_nees: number;
  error_rms_arcsec: Axes;
  covariance_sigma_arcsec: Axes;
  ekf_sigma_arcsec: Axes;
  ratio: Axes;
  ratio_bounds_95: [number, number];
  bias_error_rms_deg_per_h: Axes;
  covariance_bias_sigma_deg_per_h: Axes;
  rejected_measurements: number;
  first_run: ErrorHistory;
  notes: string[];
}
/** The simulated run drawn on the attitude chart: `pads simulate --runs 1 --seed S`'s first run. */
export interface TraceSpec { seed: number; gyro_rate_hz?: number }
export interface TraceSample { index: number; t_s: number; post_update: boolean; error_arcsec: Axes; sigma_arcsec: Axes }
export interface TraceReadout { error_arcsec: Axes | null; sigma_arcsec: Axes | null; sample: TraceSample }
export interface SimulationReadout {
  panel: "rms" | "consistency";
  category: "roll" | "pitch" | "yaw" | "nees";
  error_rms_arcsec: number | null;
  covariance_sigma_arcsec: number | null;
  value: number | null;
  bounds_95: [number, number] | null;
}
