// ---- pads scenario and result shapes: GENERATED from the Rust types (ts-rs) by
// ---- crates/pads-web/src/dts.rs; do not edit. Regenerate:
// ---- PADS_UPDATE_DTS=1 cargo test -p pads-web --lib dts

/**
 * One hardware assembly.
 */
export type Assembly = {
  /**
   * Its name.
   */
  name: string,
  /**
   * Mass, kg.
   */
  mass_kg: number,
  /**
   * Power, W (0 for passive assemblies).
   */
  power_w: number,
  /**
   * Envelope (length, width, height), mm, when known.
   */
  envelope_mm?: [number, number, number],
  /**
   * Whether the assembly counts once per fixed head.
   */
  per_head: boolean,
  /**
   * Where the figures come from ("report Table 2-1", a datasheet, "estimate: …").
   */
  source: string,
};

/**
 * One assembly as written.
 */
export type AssemblyInput = {
  /**
   * Its name.
   */
  name: string,
  /**
   * Mass, kg.
   */
  mass_kg: number,
  /**
   * Power, W (default 0).
   */
  power_w?: number,
  /**
   * Envelope (length, width, height), mm.
   */
  envelope_mm?: [number, number, number],
  /**
   * Counts once per fixed head (default false).
   */
  per_head?: boolean,
  /**
   * Where the figures come from (default "user input").
   */
  source?: string,
};

/**
 * What the attitude chart shows under the cursor: the values at the cursor's time
 * (interpolated as drawn: in log σ between samples) and the nearest update.
 */
export type AttitudeReadout = {
  /**
   * The panel under the cursor: "attitude" or "bias".
   */
  panel: string,
  /**
   * Time at the cursor, h.
   */
  t_h: number,
  /**
   * 1σ per axis (roll, pitch, yaw) at that time, arcsec (`None` outside the history).
   */
  sigma_arcsec: [number, number, number] | null,
  /**
   * RSS at that time, arcsec.
   */
  rss_arcsec: number | null,
  /**
   * Gyro-bias 1σ per axis at that time, deg/h (when the chart has a bias panel).
   */
  bias_sigma_deg_per_h: [number, number, number] | null,
  /**
   * The update nearest in time.
   */
  nearest_update: UpdateReadout | null,
  /**
   * The simulated error at that time (when the chart draws a trace).
   */
  simulated?: TraceReadout,
};

/**
 * Result of one availability analysis.
 */
export type AvailabilityResult = {
  /**
   * Orbit period, s.
   */
  orbit_period_s: number,
  /**
   * Orbit rate ω₀, rad/s.
   */
  orbit_rate_rad_s: number,
  /**
   * Earth angular radius seen from the orbit, degrees.
   */
  earth_angular_radius_deg: number,
  /**
   * The catalog used (and the magnitude system of every `mag`).
   */
  catalog: CatalogInfo,
  /**
   * Sun unit vector used (frame of the run).
   */
  sun_direction: [number, number, number],
  /**
   * Sightings, in orbit-angle order.
   */
  sightings: Array<Sighting>,
  /**
   * Gap statistics.
   */
  gaps: GapStats,
  /**
   * Why the other stars and crossings were not sighted.
   */
  rejections: Rejections,
};

/**
 * The availability of a point: its figures of merit and the orbit's.
 */
export type AvailabilitySummary = {
  /**
   * Sightings (measurements) per orbit.
   */
  sightings_per_orbit: number,
  /**
   * Largest gap, degrees of orbit angle.
   */
  max_gap_deg: number,
  /**
   * Largest gap, s.
   */
  max_gap_s: number,
  /**
   * Mean gap, degrees.
   */
  mean_gap_deg: number,
  /**
   * Repeat period of the schedule (the orbit period for availability), s.
   */
  period_s: number,
};

/**
 * A body axis.
 */
export type Axis = "roll" | "pitch" | "yaw";

/**
 * The mapping of one axis: data values `lo`…`hi` to pixels `px_at_lo`…`px_at_hi` (x: left to
 * right; y: bottom to top, so `px_at_lo` > `px_at_hi`).
 */
export type AxisMap = {
  /**
   * Data value at `px_at_lo`.
   */
  lo: number,
  /**
   * Data value at `px_at_hi`.
   */
  hi: number,
  /**
   * Linear or logarithmic.
   */
  scale: Scale,
  /**
   * Pixel of `lo`.
   */
  px_at_lo: number,
  /**
   * Pixel of `hi`.
   */
  px_at_hi: number,
};

/**
 * One value for every axis, or one per axis.
 */
export type AxisValues = number | [number, number, number];

/**
 * Named boresight mountings of report Table 3-1 ("N" = toward the orbit normal).
 */
export type BoresightPreset = "zenith" | "45N" | "N" | "45S" | "S";

/**
 * How a bound applies.
 */
export type Bound = "inclusive" | "exclusive";

/**
 * A validated budget.
 */
export type BudgetConfig = {
  /**
   * Goal, arcsec.
   */
  goal_arcsec: number,
  /**
   * Rows.
   */
  rows: Array<BudgetRowInput>,
};

/**
 * A group of error sources.
 */
export type BudgetGroup = "star_tracker" | "gyro_reference" | "computation";

/**
 * The budget section of a scenario.
 */
export type BudgetInput = {
  /**
   * 1σ per-axis goal, arcsec.
   */
  goal_arcsec?: number,
  /**
   * The rows; replaces the default (report Table 3-2) list.
   */
  rows?: Array<BudgetRowInput>,
};

/**
 * A computed budget.
 */
export type BudgetResult = {
  /**
   * Rows.
   */
  rows: Array<BudgetRow>,
  /**
   * Subtotals per group.
   */
  subtotals: Array<GroupTotal>,
  /**
   * Total per axis (RSS of everything), arcsec.
   */
  total_arcsec: [number, number, number],
  /**
   * Goal, arcsec.
   */
  goal_arcsec: number,
  /**
   * Goal − total per axis, arcsec.
   */
  margin_arcsec: [number, number, number],
  /**
   * Whether each axis meets the goal.
   */
  meets_goal: [boolean, boolean, boolean],
  /**
   * The covariance contributions used.
   */
  covariance: CovarianceContributions,
  /**
   * Remarks.
   */
  notes: Array<string>,
};

/**
 * One row of a computed budget.
 */
export type BudgetRow = {
  /**
   * Group.
   */
  group: BudgetGroup,
  /**
   * Name.
   */
  name: string,
  /**
   * 1σ contribution per axis, arcsec.
   */
  sigma_arcsec: [number, number, number],
  /**
   * Where it comes from: "input" or "covariance".
   */
  source: string,
  /**
   * The report's value, arcsec.
   */
  report_arcsec: number | null,
  /**
   * Remark.
   */
  note: string | null,
};

/**
 * One row of the budget section.
 */
export type BudgetRowInput = {
  /**
   * Its group.
   */
  group: BudgetGroup,
  /**
   * Its name.
   */
  name: string,
  /**
   * Its 1σ contribution, arcsec (or `from_covariance`).
   */
  sigma_arcsec?: AxisValues,
  /**
   * Take the contribution from the covariance analysis.
   */
  from_covariance?: CovarianceTerm,
  /**
   * The report's printed value, arcsec, for reference.
   */
  report_arcsec?: number,
  /**
   * A remark.
   */
  note?: string,
};

/**
 * The budget of a point: its total against the goal.
 */
export type BudgetSummary = {
  /**
   * Total per axis, arcsec.
   */
  total_arcsec: [number, number, number],
  /**
   * Goal, arcsec.
   */
  goal_arcsec: number,
  /**
   * Goal − total per axis, arcsec.
   */
  margin_arcsec: [number, number, number],
  /**
   * Whether each axis meets the goal.
   */
  meets_goal: [boolean, boolean, boolean],
};

/**
 * The budget rows the calibration filter feeds, with the budget's total and goal.
 */
export type CalibrationBudget = {
  /**
   * The rows taken from the calibration filter ("alignment stability", "scale factor
   * stability", "tracker alignment" by default), in the budget's order.
   */
  rows: Array<BudgetRow>,
  /**
   * Total per axis (RSS of every row of the budget), arcsec.
   */
  total_arcsec: [number, number, number],
  /**
   * Goal, arcsec.
   */
  goal_arcsec: number,
  /**
   * Whether each axis meets the goal.
   */
  meets_goal: [boolean, boolean, boolean],
};

/**
 * A validated calibration section.
 */
export type CalibrationConfig = {
  /**
   * Prior 1σ scale factor, ppm.
   */
  gyro_scale_factor_sigma_ppm: number,
  /**
   * Prior 1σ misalignment, arcsec.
   */
  gyro_misalignment_sigma_arcsec: number,
  /**
   * Prior 1σ tracker misalignment, arcsec.
   */
  tracker_misalignment_sigma_arcsec: number,
  /**
   * Scale-factor random walk, ppm/√h.
   */
  gyro_scale_factor_stability_ppm_per_sqrt_h: number,
  /**
   * Misalignment random walk, arcsec/√h.
   */
  gyro_misalignment_stability_arcsec_per_sqrt_h: number,
  /**
   * Tracker misalignment random walk, arcsec/√h.
   */
  tracker_misalignment_stability_arcsec_per_sqrt_h: number,
  /**
   * Manoeuvres in time order.
   */
  maneuvers: Array<Maneuver>,
};

/**
 * RMS attitude σ over the window by source, arcsec per axis.
 */
export type CalibrationContributions = {
  /**
   * Initial attitude and bias uncertainty.
   */
  initial_uncertainty_arcsec: [number, number, number],
  /**
   * Tracker measurement noise.
   */
  tracker_noise_arcsec: [number, number, number],
  /**
   * Gyro angle random walk.
   */
  gyro_angle_random_walk_arcsec: [number, number, number],
  /**
   * Gyro rate random walk.
   */
  gyro_rate_random_walk_arcsec: [number, number, number],
  /**
   * Gyro scale factors (prior and stability).
   */
  gyro_scale_factor_arcsec: [number, number, number],
  /**
   * Gyro misalignments (prior and stability).
   */
  gyro_misalignment_arcsec: [number, number, number],
  /**
   * Tracker misalignment (prior and stability).
   */
  tracker_misalignment_arcsec: [number, number, number],
  /**
   * RMS of the total σ (the RSS of the seven above).
   */
  total_rms_arcsec: [number, number, number],
};

/**
 * The calibration groups.
 */
export type CalibrationGroup = "gyro_scale_factor" | "gyro_misalignment" | "tracker_misalignment";

/**
 * The calibration section of a scenario.
 */
export type CalibrationInput = {
  /**
   * Prior 1σ scale factor, ppm.
   */
  gyro_scale_factor_sigma_ppm?: number,
  /**
   * Prior 1σ misalignment, arcsec.
   */
  gyro_misalignment_sigma_arcsec?: number,
  /**
   * Prior 1σ tracker misalignment, arcsec.
   */
  tracker_misalignment_sigma_arcsec?: number,
  /**
   * Scale-factor random walk, ppm/√h.
   */
  gyro_scale_factor_stability_ppm_per_sqrt_h?: number,
  /**
   * Misalignment random walk, arcsec/√h.
   */
  gyro_misalignment_stability_arcsec_per_sqrt_h?: number,
  /**
   * Tracker misalignment random walk, arcsec/√h.
   */
  tracker_misalignment_stability_arcsec_per_sqrt_h?: number,
  /**
   * Calibration manoeuvres.
   */
  maneuvers?: Array<ManeuverInput>,
};

/**
 * Result of a calibration run.
 */
export type CalibrationResult = {
  /**
   * The configuration used.
   */
  config: CalibrationConfig,
  /**
   * The 12 calibration states.
   */
  states: Array<StateObservability>,
  /**
   * The threshold of `observable`.
   */
  observable_ratio_threshold: number,
  /**
   * The information analysis.
   */
  information: InformationAnalysis,
  /**
   * Attitude performance measures over the window.
   */
  performance: PerformanceMeasures,
  /**
   * Attitude σ at the end, arcsec.
   */
  final_attitude_sigma_arcsec: [number, number, number],
  /**
   * Bias σ at the end, °/h.
   */
  final_bias_sigma_deg_per_h: [number, number, number],
  /**
   * RMS σ by source.
   */
  contributions: CalibrationContributions,
  /**
   * σ(t) of the calibration states (decimated to at most the requested points).
   */
  history: Array<CalibrationSample>,
  /**
   * Updates processed.
   */
  updates: number,
  /**
   * Sightings skipped inside manoeuvres.
   */
  skipped_sightings: Array<SkippedSighting>,
  /**
   * Remarks.
   */
  notes: Array<string>,
};

/**
 * One sample of the σ(t) history (post-update).
 */
export type CalibrationSample = {
  /**
   * Time, s.
   */
  t_s: number,
  /**
   * Attitude σ, arcsec.
   */
  attitude_sigma_arcsec: [number, number, number],
  /**
   * Bias σ, °/h.
   */
  bias_sigma_deg_per_h: [number, number, number],
  /**
   * Scale-factor σ, ppm.
   */
  scale_factor_sigma_ppm: [number, number, number],
  /**
   * Misalignment σ (M12, M13, M21, M23, M31, M32), arcsec.
   */
  misalignment_sigma_arcsec: [number, number, number, number, number, number],
  /**
   * Tracker misalignment σ, arcsec.
   */
  tracker_misalignment_sigma_arcsec: [number, number, number],
};

/**
 * A star a two-axis tracker could measure at an update time.
 */
export type Candidate = {
  /**
   * Entry in the prepared catalog.
   */
  entry: number,
  /**
   * LOS in the orbit frame r.
   */
  los_r: [number, number, number],
  /**
   * Inner gimbal angle ε, degrees.
   */
  inner_deg: number,
  /**
   * Outer gimbal angle γ, degrees.
   */
  outer_deg: number,
  /**
   * Magnitude.
   */
  mag: number,
};

/**
 * Summary of a catalog for result documents.
 */
export type CatalogInfo = {
  /**
   * Catalog name.
   */
  name: string,
  /**
   * Magnitude system of every `mag` in the results.
   */
  magnitude_system: MagnitudeSystem,
  /**
   * Number of stars in the catalog.
   */
  star_count: number,
};

/**
 * A catalog by name: the shipped ones, or the one a user loaded.
 */
export type CatalogName = "hipparcos" | "seed1974" | "user";

/**
 * What the celestial map shows under the cursor.
 */
export type CelestialReadout = {
  /**
   * Right ascension at the cursor, deg.
   */
  ra_deg: number,
  /**
   * Declination at the cursor, deg.
   */
  dec_deg: number,
  /**
   * The drawn star nearest to the cursor (within [`crate::pick::PICK_RADIUS_PX`]).
   */
  star: StarReadout | null,
};

/**
 * A chart drawn: its SVG and where its plots are (axis mappings for a crosshair and zoom).
 */
export type ChartDrawing = {
  /**
   * The SVG text.
   */
  svg: string,
  /**
   * The layout.
   */
  layout: ChartLayout,
};

/**
 * The layout of a chart: where its caption, legends and panels are.
 */
export type ChartLayout = {
  /**
   * Chart width, pixels.
   */
  width_px: number,
  /**
   * Chart height, pixels.
   */
  height_px: number,
  /**
   * Bounding box of the caption's lines.
   */
  caption_px: RectPx | null,
  /**
   * Bounding box of each legend.
   */
  legends_px: Array<RectPx>,
  /**
   * The panels, top to bottom (left to right within a row).
   */
  panels: Array<PanelLayout>,
};

/**
 * A chart's readout (`null` outside its plots): the chart type's own, serialised as it is
 * (converted to JS directly, without an intermediate JSON value: a smaller module).
 */
export type ChartReadout = SkyReadout | null | CelestialReadout | null | GapReadout | null | AttitudeReadout | null | GyroReadout | null | SweepReadout | null | CompareReadout | null | MonteCarloReadout | null | HeadsReadout | null | TwoAxisReadout | null | SimulationReadout | null;

/**
 * How a chart is drawn: its size, the x range shown (both ends or neither), and the days of a
 * sweep and the runs and seed of a Monte-Carlo.
 */
export type ChartViewSpec = {
  /**
   * Width, px.
   */
  width: number,
  /**
   * Height, px.
   */
  height: number,
  /**
   * Start of the x range (data units of the chart's x axis).
   */
  x_min?: number,
  /**
   * End of the x range.
   */
  x_max?: number,
  /**
   * Days of a sweep chart.
   */
  days?: number,
  /**
   * Runs of a Monte-Carlo chart.
   */
  runs?: number,
  /**
   * Seed of a Monte-Carlo chart.
   */
  seed?: number,
  /**
   * Pinned designs drawn over the attitude, gap and gyro charts (`[{label, scenario}]`, at
   * most 4: as the `…OverlaySvg` methods take them; absent or empty: the plain chart).
   */
  pins: PinnedDesign[],
  /**
   * The App. B.2 case (`"C1"` … `"C8"`) whose printed post-update σ the attitude chart
   * draws as rings (the page's "Reproduce the report" guide); absent: none.
   */
  b2_case?: string,
  /**
   * Gyro sample rate of a simulation chart, Hz (default 10).
   */
  gyro_rate_hz?: number,
  /**
   * A simulated run's error drawn on the attitude chart (absent: none).
   */
  simulation?: TraceSpec,
};

/**
 * What the comparison chart shows under the cursor: the kind of the group under it (and the
 * axis of the bar, if over one) with its figures.
 */
export type CompareReadout = {
  /**
   * σ at the cursor's height, arcsec.
   */
  cursor_sigma_arcsec: number,
  /**
   * The kind's label.
   */
  label: string,
  /**
   * The axis whose bar is under the cursor ("roll", "pitch", "yaw").
   */
  axis: string | null,
  /**
   * The kind's figures.
   */
  kind: KindSummary,
};

/**
 * The comparison.
 */
export type CompareResult = {
  /**
   * One entry per kind: single_gimbal, two_axis, fixed_head.
   */
  kinds: Array<KindSummary>,
  /**
   * The budget goal, arcsec.
   */
  goal_arcsec: number,
  /**
   * Remarks on the comparison.
   */
  notes: Array<string>,
};

/**
 * Which value of a per-axis metric a heat map shows.
 */
export type Component = "max" | "roll" | "pitch" | "yaw";

/**
 * The `counter` section.
 */
export type CounterInput = {
  /**
   * Clock frequency, Hz.
   */
  clock_hz?: number,
  /**
   * Count pulses per clock period.
   */
  counts_per_clock_period?: number,
  /**
   * Excitation-to-clock ratio numerator.
   */
  excitation_numerator?: number,
  /**
   * Excitation-to-clock ratio denominator.
   */
  excitation_denominator?: number,
  /**
   * Excitation cycles per reading.
   */
  cycles_per_reading?: number,
  /**
   * Word length, bits.
   */
  bits?: number,
  /**
   * Lead of the first count pulse, LSB.
   */
  clock_lead_lsb?: number,
  /**
   * Count pulses (`true`, default) or sum exact gate widths (`false`).
   */
  quantized?: boolean,
};

/**
 * Timing of the phase counter (all resolved; see the module documentation for the symbols).
 */
export type CounterTiming = {
  /**
   * Clock frequency `f_clk`, Hz.
   */
  clock_hz: number,
  /**
   * Count pulses per clock period `m` (e.g. 4 for both edges of two quadrature phases).
   */
  counts_per_clock_period: number,
  /**
   * Numerator `num` of the excitation-to-clock ratio, `f_ex = (num/den)·f_clk`.
   */
  excitation_numerator: number,
  /**
   * Denominator `den` of the excitation-to-clock ratio.
   */
  excitation_denominator: number,
  /**
   * Excitation cycles summed into one reading, `N`.
   */
  cycles_per_reading: number,
  /**
   * Output word length; one electrical revolution is `2^bits` counts.
   */
  bits: number,
  /**
   * Lead `u` of the first count pulse over the first opening edge, in counts (LSB), `0 ≤ u < 1`;
   * with no noise the reading is `⌈x − u⌉` (0.5: rounded to the nearest count).
   */
  clock_lead_lsb: number,
  /**
   * Whether pulses are counted (`true`, the hardware) or the gate widths summed exactly
   * (`false`: an ideal, unquantised phase meter, to see what quantisation does).
   */
  quantized: boolean,
};

/**
 * The covariance contributions (RMS over the window, per axis, arcsec).
 */
export type CovarianceContributions = {
  /**
   * Tracker noise.
   */
  tracker_noise_arcsec: [number, number, number],
  /**
   * Gyro angle random walk.
   */
  gyro_angle_random_walk_arcsec: [number, number, number],
  /**
   * Gyro rate random walk.
   */
  gyro_rate_random_walk_arcsec: [number, number, number],
  /**
   * Initial uncertainty.
   */
  initial_uncertainty_arcsec: [number, number, number],
  /**
   * RMS of the total σ over the window (the RSS of the four above, and of the three
   * calibration terms when present).
   */
  total_rms_arcsec: [number, number, number],
  /**
   * Gyro scale factors (with a calibration section).
   */
  gyro_scale_factor_arcsec?: [number, number, number],
  /**
   * Gyro misalignments (with a calibration section).
   */
  gyro_misalignment_arcsec?: [number, number, number],
  /**
   * Tracker misalignment (with a calibration section).
   */
  tracker_misalignment_arcsec?: [number, number, number],
};

/**
 * Result of a covariance run.
 */
export type CovarianceResult = {
  /**
   * The arithmetic used.
   */
  fidelity: Fidelity,
  /**
   * One entry per processed sighting, in order.
   */
  history: Array<UpdateRecord>,
  /**
   * Time-averaged σ per axis over the window, arcsec.
   */
  mean_sigma_arcsec: [number, number, number],
  /**
   * RMS spread of σ per axis over the window, arcsec.
   */
  rms_spread_arcsec: [number, number, number],
  /**
   * The performance measures with their window.
   */
  performance: PerformanceMeasures,
  /**
   * 1σ gyro-bias error per axis at the end of the run, °/h.
   */
  final_bias_sigma_deg_per_h: [number, number, number],
  /**
   * 1σ attitude error per axis at the end of the run, arcsec.
   */
  final_attitude_sigma_arcsec: [number, number, number],
  /**
   * Largest pre-update σ per axis after the settling time, arcsec.
   */
  max_pre_sigma_after_settle_arcsec: [number, number, number],
  /**
   * Number of updates.
   */
  updates: number,
  /**
   * Sightings per period of the schedule.
   */
  sightings_per_period: number,
  /**
   * Repeat period of the schedule, s.
   */
  period_s: number,
  /**
   * Where the schedule came from.
   */
  schedule_source: ScheduleSource,
  /**
   * σ(t) for plotting (see [`RunOptions::dense_points`]).
   */
  dense?: DenseHistory,
  /**
   * Remarks on how the numbers were computed.
   */
  notes: Array<string>,
};

/**
 * The covariance run of a point, without its histories.
 */
export type CovarianceSummary = {
  /**
   * The arithmetic used.
   */
  fidelity: Fidelity,
  /**
   * Time-averaged σ per axis, arcsec.
   */
  mean_sigma_arcsec: [number, number, number],
  /**
   * √(time average of σ²) per axis, arcsec.
   */
  rms_sigma_arcsec: [number, number, number],
  /**
   * RMS spread of σ about its mean, arcsec.
   */
  rms_spread_arcsec: [number, number, number],
  /**
   * Largest pre-update σ after settling, arcsec.
   */
  max_pre_sigma_after_settle_arcsec: [number, number, number],
  /**
   * σ at the end of the run, arcsec.
   */
  final_attitude_sigma_arcsec: [number, number, number],
  /**
   * Bias σ at the end of the run, °/h.
   */
  final_bias_sigma_deg_per_h: [number, number, number],
  /**
   * Updates in the run.
   */
  updates: number,
};

/**
 * A contribution taken from the covariance analysis.
 */
export type CovarianceTerm = "tracker_noise" | "gyro_angle_random_walk" | "gyro_rate_random_walk" | "initial_uncertainty" | "gyro_scale_factor" | "gyro_misalignment" | "tracker_misalignment";

/**
 * Which scan-plane crossing of a star a sighting is.
 */
export type Crossing = "first" | "second";

/**
 * A curve's value under the cursor.
 */
export type CurveValue = {
  /**
   * The curve's label.
   */
  label: string,
  /**
   * Its value at the cursor's abscissa (interpolated as drawn, in log–log), `None` outside
   * the curve.
   */
  value: number | null,
};

/**
 * σ(t) sampled on a uniform grid over the run, for plotting, with the envelope of the exact
 * curve around each sample (so that sawtooth peaks between samples are not lost).
 */
export type DenseHistory = {
  /**
   * Sample times, s (uniform over [0, duration]).
   */
  t_s: Array<number>,
  /**
   * σ per axis at each sample time, arcsec (propagated; after any update at that time).
   */
  sigma_arcsec: Array<[number, number, number]>,
  /**
   * Smallest σ per axis within half a step of each sample (post-update values), arcsec.
   */
  min_sigma_arcsec: Array<[number, number, number]>,
  /**
   * Largest σ per axis within half a step of each sample (pre-update values), arcsec.
   */
  max_sigma_arcsec: Array<[number, number, number]>,
};

/**
 * The comparison of two designs.
 */
export type DiffResult = {
  /**
   * Every summary figure, in the order of [`figures`].
   */
  rows: Array<DiffRow>,
};

/**
 * One figure of the comparison.
 */
export type DiffRow = {
  /**
   * The figure ("mean_sigma_arcsec.pitch", "sightings_per_orbit", …).
   */
  figure: string,
  /**
   * A label for tables.
   */
  label: string,
  /**
   * Its unit ("" when none; "pass = 1" for the verdict).
   */
  unit: string,
  /**
   * The baseline's value (absent when the baseline does not have the figure).
   */
  baseline: number | null,
  /**
   * The current design's value.
   */
  current: number | null,
  /**
   * current − baseline, when both are there.
   */
  delta: number | null,
};

/**
 * A validated encoder configuration with every default applied.
 */
export type EncoderConfig = {
  /**
   * Seed of the random streams.
   */
  seed: number,
  /**
   * Readings per configuration.
   */
  readings: number,
  /**
   * Readings per histogram batch.
   */
  histogram_samples: number,
  /**
   * Gimbal angle of the readings, deg.
   */
  angle_deg: number,
  /**
   * Channel speed.
   */
  channel_speed: number,
  /**
   * Phases of the noise-vs-phase sweep.
   */
  phase_sweep_points: number,
  /**
   * Readings per phase of the sweep.
   */
  readings_per_phase: number,
  /**
   * The phase counter.
   */
  counter: CounterTiming,
  /**
   * The noise sources.
   */
  noise: NoiseSettings,
  /**
   * The static errors.
   */
  static_errors: StaticErrorModel,
};

/**
 * The hardware configurations the report compares (report §2.2, pp. 2-8 and 2-13).
 */
export type EncoderConfigurationName = "as_built" | "passive_phase_shifter" | "quiet_amplifiers" | "crystal_vco" | "both_fixes";

/**
 * The noise of one configuration.
 */
export type EncoderConfigurationResult = {
  /**
   * `as_built`, `passive_phase_shifter`, `quiet_amplifiers`, `crystal_vco`, `both_fixes`.
   */
  name: string,
  /**
   * What the configuration is.
   */
  description: string,
  /**
   * Its noise sources.
   */
  noise: EncoderNoiseModel,
  /**
   * Standard deviation at the fixed angle, counts.
   */
  std_counts: number,
  /**
   * Mean batch (100-sample) peak-to-peak at the fixed angle, counts.
   */
  peak_to_peak_counts: number,
  /**
   * Half the peak-to-peak, counts (the report's "±" figures).
   */
  half_width_counts: number,
  /**
   * Standard deviation in mechanical arcsec on the channel read.
   */
  std_arcsec: number,
  /**
   * Half-width in mechanical arcsec on the channel read.
   */
  half_width_arcsec: number,
  /**
   * Full statistics at the fixed angle.
   */
  summary: EncoderNoiseSummary,
  /**
   * Histogram of all readings at the fixed angle.
   */
  histogram: Array<EncoderHistogramBin>,
  /**
   * Histogram of the first batch only (as the report's Fig. 2-4: 100 samples).
   */
  first_batch_histogram: Array<EncoderHistogramBin>,
  /**
   * rms VCO phase error over the run (the jitter a scope on the excitation would show), ns.
   */
  vco_phase_rms_ns: number,
  /**
   * Noise over one count-pulse period of gate phase.
   */
  phase_sweep: Array<PhasePoint>,
  /**
   * Standard deviation averaged (rms) over the gate phase, counts: the noise at a random angle.
   */
  phase_averaged_std_counts: number,
  /**
   * rms reading error over the gate phase (noise and quantisation), counts.
   */
  phase_averaged_rms_error_counts: number,
  /**
   * `phase_averaged_rms_error_counts` in arcsec on the fine channel: the budget figure.
   */
  noise_quantization_1sigma_arcsec: number,
};

/**
 * One histogram bin: one reading value (one LSB wide).
 */
export type EncoderHistogramBin = {
  /**
   * The reading, counts (wrapped into one revolution).
   */
  reading_counts: number,
  /**
   * Bin centre relative to the exact (noise-free, unquantised) phase, counts.
   */
  offset_counts: number,
  /**
   * The same in mechanical arcsec of the channel read.
   */
  offset_arcsec: number,
  /**
   * Readings in the bin.
   */
  readings: number,
  /**
   * Fraction of all readings in the bin.
   */
  fraction: number,
};

/**
 * The encoder document as written (all optional).
 */
export type EncoderInput = {
  /**
   * Seed of the random streams.
   */
  seed?: number,
  /**
   * Readings per configuration.
   */
  readings?: number,
  /**
   * Readings per histogram batch.
   */
  histogram_samples?: number,
  /**
   * Gimbal angle of the readings, deg.
   */
  angle_deg?: number,
  /**
   * Channel speed.
   */
  channel_speed?: number,
  /**
   * Phases of the noise-vs-phase sweep.
   */
  phase_sweep_points?: number,
  /**
   * Readings per phase of the sweep.
   */
  readings_per_phase?: number,
  /**
   * The phase counter.
   */
  counter?: CounterInput,
  /**
   * The noise sources.
   */
  noise?: NoiseInput,
  /**
   * The static errors.
   */
  static_errors?: StaticInput,
};

/**
 * The noise sources of one configuration.
 */
export type EncoderNoiseModel = {
  /**
   * rms jitter of the lag (signal) zero crossing against the lead (reference) one, per
   * cycle, from AM noise in the analog chain, ns.
   */
  front_end_jitter_rms_ns: number,
  /**
   * rms deviation `σ_τ` of one excitation period from nominal (VCO jitter), ns.
   */
  vco_period_jitter_rms_ns: number,
  /**
   * Correlation `ρ` of successive period deviations (0: white; → 1: slow frequency wander).
   */
  vco_period_correlation: number,
  /**
   * Fraction `κ` of the VCO phase error the phase-lock loop removes per cycle.
   */
  pll_correction_per_cycle: number,
};

/**
 * Summary statistics of a set of readings.
 */
export type EncoderNoiseSummary = {
  /**
   * Readings.
   */
  readings: number,
  /**
   * Sample standard deviation, counts.
   */
  std_counts: number,
  /**
   * Mean reading minus the exact phase, counts (quantisation bias plus noise bias).
   */
  mean_offset_counts: number,
  /**
   * rms of reading minus exact phase, counts (`√(std² + mean²)`, the error of one reading).
   */
  rms_error_counts: number,
  /**
   * Peak-to-peak (max − min) of a batch, averaged over the whole batches, counts.
   */
  peak_to_peak_counts: number,
  /**
   * Smallest batch peak-to-peak, counts.
   */
  peak_to_peak_min_counts: number,
  /**
   * Largest batch peak-to-peak, counts.
   */
  peak_to_peak_max_counts: number,
  /**
   * Batch size of the peak-to-peak.
   */
  batch_size: number,
  /**
   * Excess kurtosis (0 for a Gaussian; large for a sharp peak with long tails).
   */
  excess_kurtosis: number,
  /**
   * Distinct levels between the smallest and largest reading of the whole run
   * (max − min + 1).
   */
  levels_spanned: number,
};

/**
 * The gimbal encoder of a tracker: a configuration of the readout simulator (report §2.2) and
 * its 1σ noise-and-quantisation error on the 256-speed channel.
 */
export type EncoderReadout = {
  /**
   * The hardware configuration.
   */
  configuration: EncoderConfigurationName,
  /**
   * Its 1σ readout error, arcsec ([`crate::encoder::default_readout_sigma_arcsec`]).
   */
  sigma_arcsec: number,
};

/**
 * How one of the report's figures compares with the simulation.
 */
export type EncoderReportCheck = {
  /**
   * What is compared.
   */
  quantity: string,
  /**
   * The report's figure, as printed.
   */
  report: string,
  /**
   * The simulated value, as text with units.
   */
  simulated: string,
  /**
   * `fitted` (a parameter was chosen to match it), `predicted` (not used in any fit), or
   * `structural` (follows from the counter's design, no noise parameter involved).
   */
  basis: string,
  /**
   * Whether the simulated value is within the stated tolerance of the report's figure;
   * `None` where the report prints no figure to compare with.
   */
  agrees: boolean | null,
  /**
   * The tolerance and how the comparison is made.
   */
  comparison: string,
};

/**
 * Everything the simulator computes for one configuration document.
 */
export type EncoderResult = {
  /**
   * The resolved inputs.
   */
  config: EncoderConfig,
  /**
   * Derived counter timing.
   */
  timing: TimingSummary,
  /**
   * The fixed angle of the repeated readings.
   */
  fixed_angle: FixedAngle,
  /**
   * One result per configuration, in [`Variant::ALL`] order.
   */
  configurations: Array<EncoderConfigurationResult>,
  /**
   * Error-vs-angle curves: as found, capacitor fixed, shielded.
   */
  static_errors: Array<EncoderStaticCurve>,
  /**
   * Both fixes with an ideal, unquantised phase meter (the assumption behind the report's
   * ±1.4-quanta estimate), at the fixed angle.
   */
  both_fixes_unquantized: EncoderNoiseSummary,
  /**
   * The report's figures against the simulation.
   */
  report_checks: Array<EncoderReportCheck>,
};

/**
 * The error-vs-angle curve of one hardware state, and its summary.
 */
export type EncoderStaticCurve = {
  /**
   * State name (`as_found`, `capacitor_fixed`, `shielded`).
   */
  name: string,
  /**
   * What the state is.
   */
  description: string,
  /**
   * Coarse error peak-to-peak over the travel, deg (report: > 2° as found, ≈ 0.5° fixed).
   */
  coarse_p_p_deg: number,
  /**
   * Peak-to-peak of the coupling ripple, deg (report: ≈ 0.1°).
   */
  ripple_p_p_deg: number,
  /**
   * Period of the ripple in gimbal angle, deg (`360°/(S − 1)`).
   */
  ripple_period_deg: number,
  /**
   * Period of the ripple measured on the samples (mean spacing of its upward zero
   * crossings), deg; `None` without ripple.
   */
  ripple_period_measured_deg: number | null,
  /**
   * Offset removed from the coarse reading by the alignment (mid-range error), deg.
   */
  coarse_alignment_deg: number,
  /**
   * Fine-channel error peak-to-peak, arcsec.
   */
  fine_p_p_arcsec: number,
  /**
   * Combined-reading error peak-to-peak over the samples without slips, arcsec.
   */
  combined_p_p_arcsec: number,
  /**
   * Smallest margin of the aligned coarse reading against a cycle slip, deg (± 180°/S minus
   * the largest coarse-vs-fine disagreement; negative: slips occur).
   */
  slip_margin_deg: number,
  /**
   * Fraction of the travel samples whose combined reading slipped.
   */
  slip_fraction: number,
  /**
   * The samples over the travel.
   */
  samples: Array<StaticSample>,
};

/**
 * A UTC instant, stored as a Julian date (UTC).
 */
export type Epoch = {
  /**
   * Julian date in the UTC scale.
   */
  jd_utc: number,
};

/**
 * The error history of one run, sampled just before and just after every update.
 */
export type ErrorHistory = {
  /**
   * Sample times, s (each update time twice: before, then after the update).
   */
  t_s: Array<number>,
  /**
   * Whether the sample is after the update.
   */
  post_update: Array<boolean>,
  /**
   * Attitude estimation error (true − estimated, body frame: roll, pitch, yaw), arcsec.
   */
  error_arcsec: Array<[number, number, number]>,
  /**
   * Gyro-bias estimation error, °/h.
   */
  bias_error_deg_per_h: Array<[number, number, number]>,
  /**
   * The EKF's own 1σ attitude, arcsec.
   */
  ekf_sigma_arcsec: Array<[number, number, number]>,
  /**
   * The EKF's own 1σ bias, °/h.
   */
  ekf_bias_sigma_deg_per_h: Array<[number, number, number]>,
  /**
   * The covariance analysis' 1σ attitude at the sample, arcsec.
   */
  covariance_sigma_arcsec: Array<[number, number, number]>,
};

/**
 * Which arithmetic the covariance analysis (and LOOK1's obliquity) follows.
 */
export type Fidelity = "corrected" | "seed1974";

/**
 * Availability figures of one fidelity, for the 1974-vs-corrected comparison.
 */
export type FidelitySummary = {
  /**
   * "seed1974" or "corrected".
   */
  fidelity: Fidelity,
  /**
   * The variant scenario that was run.
   */
  scenario: Scenario,
  /**
   * Catalog used.
   */
  catalog: string,
  /**
   * Sightings per orbit.
   */
  count: number,
  /**
   * Largest gap, degrees.
   */
  max_gap_deg: number,
  /**
   * Mean gap, degrees.
   */
  mean_gap_deg: number,
  /**
   * Orbit period, s.
   */
  orbit_period_s: number,
  /**
   * Covariance run of the variant: time-averaged σ per axis after settling, arcsec.
   */
  mean_sigma_arcsec: [number, number, number],
  /**
   * Covariance run of the variant: final bias σ per axis, °/h.
   */
  final_bias_sigma_deg_per_h: [number, number, number],
};

/**
 * Whether a field takes numbers or names.
 */
export type FieldKind = "number" | "choice";

/**
 * The rule for one numeric field.
 */
export type FieldRule = {
  /**
   * Dotted path in the scenario document; `[]` marks array elements.
   */
  field: string,
  /**
   * Unit of the value ("deg", "arcsec", "s", "" for dimensionless).
   */
  unit: string,
  /**
   * Lower bound.
   */
  min: number,
  /**
   * Whether the lower bound is inclusive.
   */
  min_bound: Bound,
  /**
   * Upper bound.
   */
  max: number,
  /**
   * Whether the upper bound is inclusive.
   */
  max_bound: Bound,
  /**
   * Whether the value must be a whole number.
   */
  integer: boolean,
  /**
   * The default, as text (JSON value or a description).
   */
  default: string,
  /**
   * What the field means, and any cross-field rule.
   */
  description: string,
  /**
   * Whether the field is a JSON boolean (`true`/`false`; the numeric bounds then unused).
   */
  boolean?: boolean,
};

/**
 * The filter of a covariance run: its prior and its time window.
 */
export type FilterConfig = {
  /**
   * Initial 1σ attitude uncertainty per axis, arcsec.
   */
  initial_attitude_sigma_arcsec: [number, number, number],
  /**
   * Initial 1σ bias uncertainty, deg/h (= arcsec/s).
   */
  initial_bias_sigma_deg_per_h: number,
  /**
   * Run length, s.
   */
  duration_s: number,
  /**
   * Start of the performance-measure window, s.
   */
  settle_s: number,
};

/**
 * The filter section of a scenario.
 */
export type FilterInput = {
  /**
   * Initial 1σ attitude uncertainty (roll, pitch, yaw), arcsec.
   */
  initial_attitude_sigma_arcsec?: [number, number, number],
  /**
   * Initial 1σ bias uncertainty, deg/h.
   */
  initial_bias_sigma_deg_per_h?: number,
  /**
   * Run length, s.
   */
  duration_s?: number,
  /**
   * Start of the performance-measure window, s.
   */
  settle_s?: number,
};

/**
 * Where the repeated readings are taken.
 */
export type FixedAngle = {
  /**
   * Gimbal angle, deg.
   */
  angle_deg: number,
  /**
   * Speed of the channel read.
   */
  channel_speed: number,
  /**
   * Electrical phase on that channel, deg in [0, 360).
   */
  electrical_phase_deg: number,
  /**
   * The same in counts (exact, unquantised).
   */
  phase_counts: number,
  /**
   * Gate width per cycle, count pulses.
   */
  gate_width_pulses: number,
  /**
   * Fractional part of the gate width: where the VCO mechanism is strongest (½) or absent (0).
   */
  gate_fraction_of_pulse: number,
  /**
   * The noise-free reading, counts.
   */
  ideal_reading_counts: number,
};

/**
 * Availability of all heads.
 */
export type FixedHeadAvailability = {
  /**
   * Orbit period, s.
   */
  orbit_period_s: number,
  /**
   * Per head.
   */
  heads: Array<HeadAvailability>,
  /**
   * Fraction of the orbit with at least one head available.
   */
  any_available_fraction: number,
  /**
   * Longest interval with no head available, s.
   */
  max_combined_outage_s: number,
};

/**
 * A histogram bin under the cursor.
 */
export type GapBin = {
  /**
   * Lower edge, deg.
   */
  lower_deg: number,
  /**
   * Upper edge, deg.
   */
  upper_deg: number,
  /**
   * Gaps in the bin.
   */
  count: number,
};

/**
 * What the gap chart shows under the cursor.
 */
export type GapReadout = { "panel": "sightings",
  /**
   * Orbit angle at the cursor, deg.
   */
  orbit_angle_deg: number,
  /**
   * Gimbal angle (relative to the boresight) at the cursor, deg.
   */
  gimbal_relative_deg: number,
  /**
   * Nearest sighting marker (within [`crate::pick::PICK_RADIUS_PX`]).
   */
  nearest: SightedStarReadout | null,
} | { "panel": "histogram",
  /**
   * Gap length at the cursor, deg.
   */
  gap_deg: number,
  /**
   * The bin, if the cursor is over one.
   */
  bin: GapBin | null,
};

/**
 * Gap statistics over one orbit.
 */
export type GapStats = {
  /**
   * Number of gaps: one after each sighting, wrapping (0 without sightings).
   */
  count: number,
  /**
   * Largest gap, degrees of orbit angle (360 without sightings).
   */
  max_deg: number,
  /**
   * Largest gap, s.
   */
  max_s: number,
  /**
   * Mean gap, degrees (360 / count).
   */
  mean_deg: number,
  /**
   * Orbit angle where the largest gap starts, degrees (`None` without sightings); of tied
   * largest gaps, the first in orbit order.
   */
  max_start_deg: number | null,
  /**
   * Orbit angle where the largest gap ends, degrees.
   */
  max_end_deg: number | null,
  /**
   * Histogram of gap lengths (report Fig. 3-1), bins of [`GAP_HISTOGRAM_BIN_DEG`].
   */
  histogram: Array<HistogramBin>,
};

/**
 * A group's subtotal.
 */
export type GroupTotal = {
  /**
   * Group.
   */
  group: BudgetGroup,
  /**
   * RSS of its rows per axis, arcsec.
   */
  rss_arcsec: [number, number, number],
};

/**
 * A step's comparison for one document.
 */
export type GuideComparison = {
  /**
   * The step.
   */
  step: string,
  /**
   * Printed beside computed.
   */
  rows: Array<GuideRow>,
  /**
   * Rows within the printed precision.
   */
  agreeing: number,
  /**
   * The core's explanation where they differ ("" when every row agrees).
   */
  explanation: string,
};

/**
 * A printed value beside the computed one.
 */
export type GuideRow = {
  /**
   * The printed value.
   */
  printed: PrintedValue,
  /**
   * Computed for the document (same shape as `printed.values`; `null` when not found).
   */
  computed: Array<number | null>,
  /**
   * computed − printed.
   */
  difference: Array<number | null>,
  /**
   * Every |difference| within the printed precision.
   */
  agrees: boolean,
};

/**
 * One step of the guide: a report case.
 */
export type GuideStep = {
  /**
   * Stable identifier (a preset id for Table 3-1 and App. B.2; `t35-r{n}` for Table 3-5).
   */
  id: string,
  /**
   * "Table 3-1", "App. B.2" or "Table 3-5".
   */
  group: string,
  /**
   * Short title.
   */
  title: string,
  /**
   * What the step shows and where in the report it is.
   */
  description: string,
  /**
   * The scenario document of the case.
   */
  scenario: Scenario,
  /**
   * The printed text of the case (Table 3-1's comment), if any.
   */
  printed_text: string,
  /**
   * The printed values.
   */
  printed: Array<PrintedValue>,
  /**
   * The core's explanation of the differences, where the recomputation differs.
   */
  explanation: string,
  /**
   * The App. B.2 case whose printed σ the attitude chart overlays (`"C1"` …), if any.
   */
  b2_case: string | null,
};

/**
 * The gyro section of a scenario.
 *
 * A `preset` gives every parameter; each field given beside it overrides that parameter. The
 * angle random walk is `sigma_v_arcsec_per_sqrt_s` or `arw_deg_per_sqrt_h`; the rate random
 * walk is `sigma_u_arcsec_per_s3_2`, `rrw_deg_per_h3_2` or `bias_stability_deg_per_h` (at
 * most one of each group).
 */
export type GyroInput = {
  /**
   * A named gyro (report fit or modern unit).
   */
  preset?: GyroPreset,
  /**
   * Angle random walk σ_v, arcsec/s^½.
   */
  sigma_v_arcsec_per_sqrt_s?: number,
  /**
   * Rate random walk σ_u, arcsec/s^{3/2}.
   */
  sigma_u_arcsec_per_s3_2?: number,
  /**
   * Angle random walk, °/√h (alternative to `sigma_v_arcsec_per_sqrt_s`).
   */
  arw_deg_per_sqrt_h?: number,
  /**
   * Rate random walk, °/h^{3/2} (alternative to `sigma_u_arcsec_per_s3_2`).
   */
  rrw_deg_per_h3_2?: number,
  /**
   * Datasheet bias stability, °/h (alternative to `sigma_u_arcsec_per_s3_2`; see the module
   * documentation for the mapping).
   */
  bias_stability_deg_per_h?: number,
  /**
   * 1σ angle white noise of the integrated gyro angle, arcsec.
   */
  angle_white_noise_arcsec?: number,
  /**
   * Output angle quantum, arcsec.
   */
  quantization_arcsec?: number,
};

/**
 * A fully specified gyro model (per axis; the three axes are alike and independent).
 */
export type GyroModel = {
  /**
   * Angle random walk σ_v, arcsec/s^½.
   */
  sigma_v_arcsec_per_sqrt_s: number,
  /**
   * Rate random walk σ_u, arcsec/s^{3/2}.
   */
  sigma_u_arcsec_per_s3_2: number,
  /**
   * 1σ angle white noise σ_sg of the integrated angle, arcsec.
   */
  angle_white_noise_arcsec: number,
  /**
   * Output angle quantum q, arcsec.
   */
  quantization_arcsec: number,
};

/**
 * Named gyro models: the report's fits and modern units.
 */
export type GyroPreset = "report_case1" | "report_case2" | "k7g_gg334" | "report_case4" | "bendix64_pm_rig" | "astrix120" | "astrix200" | "ln200s" | "stim300";

/**
 * A preset's figures and where they come from.
 */
export type GyroPresetInfo = {
  /**
   * The preset.
   */
  preset: GyroPreset,
  /**
   * Display name.
   */
  name: string,
  /**
   * Source of the figures.
   */
  source: string,
  /**
   * Datasheet (or report) angle random walk, °/√h.
   */
  arw_deg_per_sqrt_h: number,
  /**
   * Datasheet bias figure, °/h, when the source gives one instead of a rate random walk.
   */
  bias_figure_deg_per_h: number | null,
  /**
   * How σ_u follows from the source.
   */
  sigma_u_from: string,
  /**
   * The model.
   */
  model: GyroModel,
};

/**
 * What the gyro chart shows under the cursor.
 */
export type GyroReadout = {
  /**
   * "sigma_theta" (σ_θ, arcsec, against t) or "allan" (Allan deviation, deg/h, against τ).
   */
  panel: string,
  /**
   * t or τ at the cursor, s.
   */
  x_s: number,
  /**
   * Each curve's value there.
   */
  curves: Array<CurveValue>,
};

/**
 * The hardware of each tracker kind.
 */
export type HardwareConfig = {
  /**
   * The single-axis gimbal (the report's PADS).
   */
  single_gimbal: Array<Assembly>,
  /**
   * The two-axis gimbal.
   */
  two_axis: Array<Assembly>,
  /**
   * Fixed heads (assemblies marked `per_head` count once per head).
   */
  fixed_head: Array<Assembly>,
};

/**
 * The hardware section.
 */
export type HardwareInput = {
  /**
   * The single-axis gimbal's assemblies (replaces report Table 2-1).
   */
  single_gimbal?: Array<AssemblyInput>,
  /**
   * The two-axis gimbal's assemblies.
   */
  two_axis?: Array<AssemblyInput>,
  /**
   * The fixed-head system's assemblies.
   */
  fixed_head?: Array<AssemblyInput>,
};

/**
 * A configuration's totals.
 */
export type HardwareTotals = {
  /**
   * Total mass, kg.
   */
  mass_kg: number,
  /**
   * Total power, W.
   */
  power_w: number,
  /**
   * Sum of the known envelopes' volumes, litres (assemblies without an envelope add none).
   */
  volume_l: number,
  /**
   * Assemblies without a known envelope (their volume is not in `volume_l`).
   */
  envelope_unknown: Array<string>,
};

/**
 * One head's availability over an orbit.
 */
export type HeadAvailability = {
  /**
   * Index of the head.
   */
  head: number,
  /**
   * Fraction of the orbit with an attitude.
   */
  available_fraction: number,
  /**
   * Time-averaged number of stars (within the magnitude limit) in the field.
   */
  mean_stars_in_fov: number,
  /**
   * Fewest stars in the field anywhere on the orbit.
   */
  min_stars_in_fov: number,
  /**
   * Outages, in orbit order (one through the ascending node is split in two).
   */
  outages: Array<HeadOutage>,
  /**
   * Outage time by cause over the orbit, s.
   */
  outage_by_cause: HeadOutageTimes,
  /**
   * Longest outage, s (an outage through the node counts as one).
   */
  max_outage_s: number,
  /**
   * Update times over one orbit, s from the ascending node.
   */
  update_times_s: Array<number>,
};

/**
 * One body-fixed tracker head (validated).
 */
export type HeadConfig = {
  /**
   * Boresight unit vector in the body frame (x_r, y_r = orbit normal, z_r = nadir).
   */
  boresight_body: [number, number, number],
  /**
   * Full cone angle of the circular field of view, degrees.
   */
  fov_deg: number,
  /**
   * Faintest magnitude detected, in the catalog's system.
   */
  mag_limit: number,
  /**
   * Fewest stars in the field for an attitude solution.
   */
  min_stars: number,
  /**
   * Noise-equivalent angle about each axis across the boresight, arcsec (1σ).
   */
  nea_cross_arcsec: number,
  /**
   * Noise-equivalent angle about the boresight, arcsec (1σ).
   */
  nea_roll_arcsec: number,
  /**
   * Time between attitude outputs, s.
   */
  update_period_s: number,
  /**
   * Smallest boresight–sun angle, degrees.
   */
  sun_exclusion_deg: number,
  /**
   * Margin beyond the earth's angular radius the boresight keeps from nadir, degrees.
   */
  earth_margin_deg: number,
  /**
   * Smallest boresight–moon angle, degrees (`None`: no moon test).
   */
  moon_exclusion_deg: number | null,
};

/**
 * One entry of `tracker.heads`.
 */
export type HeadInput = {
  /**
   * Boresight in the body frame.
   */
  boresight_body?: [number, number, number],
  /**
   * Full field of view, degrees.
   */
  fov_deg?: number,
  /**
   * Faintest magnitude detected.
   */
  mag_limit?: number,
  /**
   * Fewest stars for an attitude.
   */
  min_stars?: number,
  /**
   * NEA across the boresight, arcsec.
   */
  nea_cross_arcsec?: number,
  /**
   * NEA about the boresight, arcsec.
   */
  nea_roll_arcsec?: number,
  /**
   * Time between outputs, s.
   */
  update_period_s?: number,
  /**
   * Sun exclusion, degrees.
   */
  sun_exclusion_deg?: number,
  /**
   * Earth margin, degrees.
   */
  earth_margin_deg?: number,
  /**
   * Moon exclusion, degrees (needs `epoch_utc`).
   */
  moon_exclusion_deg?: number,
};

/**
 * An interval without attitude from a head.
 */
export type HeadOutage = {
  /**
   * Orbit angle where it starts, degrees.
   */
  start_deg: number,
  /**
   * Orbit angle where it ends, degrees.
   */
  end_deg: number,
  /**
   * Start time from the ascending node, s.
   */
  start_s: number,
  /**
   * Duration, s.
   */
  duration_s: number,
  /**
   * The cause at its middle.
   */
  cause: OutageCause,
};

/**
 * Outage time of one orbit by cause, s. Each instant of an outage is charged to the first
 * cause that applies in the order earth, sun, moon, too few stars (the order of
 * [`Outage::cause`]), so the four add up to the orbit's outage time.
 */
export type HeadOutageTimes = {
  /**
   * Within the sun exclusion, s.
   */
  sun_s: number,
  /**
   * Within the earth limb plus margin, s.
   */
  earth_s: number,
  /**
   * Within the moon exclusion (and not the sun's), s.
   */
  moon_s: number,
  /**
   * Fewer than `min_stars` stars in the field, no exclusion applying, s.
   */
  too_few_stars_s: number,
};

/**
 * What the heads chart shows under the cursor.
 */
export type HeadsReadout = {
  /**
   * "outages" or "stars".
   */
  panel: string,
  /**
   * Orbit angle at the cursor, deg.
   */
  orbit_angle_deg: number,
  /**
   * Time from the ascending node, s.
   */
  t_s: number,
  /**
   * The head whose row is under the cursor (outages panel; index from 0).
   */
  head: number | null,
  /**
   * That head's outage at the cursor, if it has one there.
   */
  outage: HeadOutage | null,
  /**
   * Stars in each head's field at the nearest sample.
   */
  stars_in_field: Array<number>,
};

/**
 * One bin of the gap histogram.
 */
export type HistogramBin = {
  /**
   * Lower edge, degrees (inclusive).
   */
  lower_deg: number,
  /**
   * Upper edge, degrees (exclusive).
   */
  upper_deg: number,
  /**
   * Number of gaps in the bin.
   */
  count: number,
};

/**
 * The information the sightings carry, without process noise.
 */
export type InformationAnalysis = {
  /**
   * Eigenvalues of D·J·D (J = Σ Φᵀhhᵀ/r Φ from t = 0, D = diag of the prior σ, 1 where
   * zero), largest first: information relative to the prior per direction.
   */
  scaled_eigenvalues: Array<number>,
  /**
   * Number of eigenvalues above [`RANK_TOLERANCE`](super::RANK_TOLERANCE) × the largest.
   */
  rank: number,
  /**
   * Number of unobservable directions (18 − rank).
   */
  unobservable_directions: number,
  /**
   * The 12 null directions of the constant-rate model and their residuals.
   */
  null_checks: Array<NullDirectionCheck>,
};

/**
 * The input limits, as the page shows and applies them before reading a file.
 */
export type InputLimits = {
  /**
   * [`MAX_SCENARIO_FILE_BYTES`].
   */
  scenario_bytes: number,
  /**
   * [`MAX_JSON_DEPTH`].
   */
  json_depth: number,
  /**
   * [`MAX_USER_CATALOG_BYTES`].
   */
  user_catalog_bytes: number,
  /**
   * Largest number of data rows of a user catalog (the core's limit).
   */
  user_catalog_rows: number,
};

/**
 * Joint figures of a set of heads.
 */
export type JointFigures = {
  /**
   * Fraction of the time with at least one head available (mean over the dates).
   */
  at_least_one_fraction: number,
  /**
   * Fraction of the time with at least two heads available (mean over the dates).
   */
  at_least_two_fraction: number,
  /**
   * The smallest one-orbit at-least-one fraction of any date.
   */
  worst_at_least_one_fraction: number,
  /**
   * Longest interval with no head available, on any date, s.
   */
  max_combined_outage_s: number,
};

/**
 * The availability of a scenario's tracker kind over one orbit, as `pads availability`
 * prints it: the single gimbal's sightings and gaps, each fixed head's availability and
 * outages, or the two-axis tracker's candidate stars at each update time.
 */
export type KindAvailability = AvailabilityResult | FixedHeadAvailability | Array<UpdateSlot>;

/**
 * One tracker kind's figures.
 */
export type KindSummary = {
  /**
   * The tracker kind.
   */
  kind: TrackerKind,
  /**
   * Measurements (sightings or attitude outputs) per orbit.
   */
  sightings_per_orbit: number,
  /**
   * Largest orbit angle without a measurement, degrees (360 with none).
   */
  max_gap_deg: number,
  /**
   * The same as a time, s.
   */
  max_gap_s: number,
  /**
   * Time-averaged attitude σ per axis (roll, pitch, yaw) over the performance window, arcsec.
   */
  mean_sigma_arcsec: [number, number, number],
  /**
   * √(time average of σ²) per axis over the window, arcsec.
   */
  rms_sigma_arcsec: [number, number, number],
  /**
   * Largest pre-update σ per axis after the settling time, arcsec.
   */
  max_pre_sigma_after_settle_arcsec: [number, number, number],
  /**
   * 1σ gyro-bias error per axis at the end of the run, °/h.
   */
  final_bias_sigma_deg_per_h: [number, number, number],
  /**
   * Error-budget total per axis, arcsec.
   */
  budget_total_arcsec: [number, number, number],
  /**
   * Whether each axis meets the budget goal.
   */
  meets_goal: [boolean, boolean, boolean],
  /**
   * σ(t) samples for plotting: times, s, and σ per axis, arcsec.
   */
  dense?: DenseHistory,
  /**
   * √(Σ mean σ²) over the three axes, arcsec.
   */
  rss_mean_sigma_arcsec: number,
  /**
   * The kind's hardware: total mass, power and known volume (the scenario's `hardware`).
   */
  hardware: HardwareTotals,
  /**
   * No other kind is both at most as heavy and at most as inaccurate (RSS mean σ), one of
   * them strictly: the kind is on the accuracy–mass frontier.
   */
  on_mass_frontier: boolean,
  /**
   * The same for power.
   */
  on_power_frontier: boolean,
  /**
   * Remarks (no measurements, tracker-specific budget rows, …).
   */
  notes: Array<string>,
};

/**
 * The photometric system a catalog's magnitudes are in.
 */
export type MagnitudeSystem = "johnson_v" | "s20" | "hipparcos_hp" | "unspecified";

/**
 * A validated manoeuvre.
 */
export type Maneuver = {
  /**
   * Start, s.
   */
  start_s: number,
  /**
   * End (start + 360°·turns/rate), s.
   */
  end_s: number,
  /**
   * Axis.
   */
  axis: Axis,
  /**
   * Rate, deg/s.
   */
  rate_deg_per_s: number,
  /**
   * Full turns.
   */
  turns: number,
};

/**
 * One calibration manoeuvre as written.
 */
export type ManeuverInput = {
  /**
   * Start, s from the start of the run.
   */
  start_s: number,
  /**
   * Rotation axis.
   */
  axis: Axis,
  /**
   * Rate, deg/s.
   */
  rate_deg_per_s: number,
  /**
   * Full turns (default 1).
   */
  turns?: number,
};

/**
 * Signed margins of a sighting to each constraint, degrees (> 0: satisfied).
 */
export type Margins = {
  /**
   * To the nearer gimbal limit.
   */
  gimbal_deg: number,
  /**
   * To the sun exclusion cone.
   */
  sun_deg: number,
  /**
   * To the earth limb plus margin.
   */
  earth_deg: number,
  /**
   * To the moon exclusion cone (when enabled).
   */
  moon_deg: number | null,
};

/**
 * Statistics at one update.
 */
export type McUpdate = {
  /**
   * Time, s.
   */
  t_s: number,
  /**
   * Covariance σ before the update (roll, pitch, yaw), arcsec.
   */
  covariance_pre_sigma_arcsec: [number, number, number],
  /**
   * Sample RMS error before the update, arcsec.
   */
  sample_pre_rms_arcsec: [number, number, number],
  /**
   * Covariance σ after the update, arcsec.
   */
  covariance_post_sigma_arcsec: [number, number, number],
  /**
   * Sample RMS error after the update, arcsec.
   */
  sample_post_rms_arcsec: [number, number, number],
  /**
   * Covariance bias σ after the update, °/h.
   */
  covariance_post_bias_sigma_deg_per_h: [number, number, number],
  /**
   * Sample RMS bias error after the update, °/h.
   */
  sample_post_bias_rms_deg_per_h: [number, number, number],
  /**
   * Average NEES over the runs before the update (expected 6).
   */
  nees_pre: number,
  /**
   * Average NEES over the runs after the update (expected 6).
   */
  nees_post: number,
};

/**
 * What the Monte-Carlo chart shows under the cursor: the update nearest in time.
 */
export type MonteCarloReadout = {
  /**
   * "sigma" or "nees".
   */
  panel: string,
  /**
   * Time at the cursor, h.
   */
  cursor_t_h: number,
  /**
   * Index of the nearest update.
   */
  index: number,
  /**
   * Its time, h.
   */
  t_h: number,
  /**
   * Its figures (covariance σ and sample RMS before and after, NEES before and after).
   */
  update: McUpdate,
};

/**
 * Result of a Monte-Carlo.
 */
export type MonteCarloResult = {
  /**
   * The arithmetic of the filter and truth.
   */
  fidelity: Fidelity,
  /**
   * Number of runs.
   */
  runs: number,
  /**
   * Seed.
   */
  seed: number,
  /**
   * One entry per update.
   */
  updates: Array<McUpdate>,
  /**
   * Degrees of freedom of the NEES (the state dimension).
   */
  nees_dof: number,
  /**
   * 95 % interval of the run-averaged NEES at one update.
   */
  nees_interval_95: [number, number],
  /**
   * Fraction of updates whose pre-update average NEES is inside the 95 % interval.
   */
  fraction_pre_nees_inside_95: number,
  /**
   * Fraction of updates whose post-update average NEES is inside the 95 % interval.
   */
  fraction_post_nees_inside_95: number,
  /**
   * Average NEES over all runs and updates (pre and post).
   */
  mean_nees: number,
  /**
   * Bounds of s²/σ² (sample over covariance variance) at a family-wise level of 1 % over
   * every update, axis and pre/post (Bonferroni).
   */
  variance_ratio_bounds_99_family: [number, number],
  /**
   * Whether every update's s²/σ² of every attitude axis lies within those bounds.
   */
  all_variance_ratios_within_bounds: boolean,
  /**
   * Largest |s²/σ² − 1| over updates and attitude axes.
   */
  max_variance_ratio_deviation: number,
  /**
   * Remarks.
   */
  notes: Array<string>,
};

/**
 * The size of a Monte-Carlo of a scenario.
 */
export type MonteCarloSize = {
  /**
   * Updates (sightings processed) per run.
   */
  updates: number,
  /**
   * Largest runs × updates of one Monte-Carlo.
   */
  max_steps: number,
  /**
   * Largest number of updates of one Monte-Carlo.
   */
  max_updates: number,
};

/**
 * One direction of the map. Over one date every figure is exactly the single-head analysis's
 * (`HeadAvailability`) for a head with this boresight; over several, the mean / worst over
 * the dates as named.
 */
export type MountDirection = {
  /**
   * Unit vector in the body frame (x against the velocity, y orbit normal, z nadir).
   */
  boresight_body: [number, number, number],
  /**
   * Azimuth from the orbit normal toward the velocity, degrees in [0, 360).
   */
  azimuth_deg: number,
  /**
   * Elevation above the local horizontal toward the zenith, degrees.
   */
  elevation_deg: number,
  /**
   * Fraction of the time with an attitude (mean over the dates).
   */
  available_fraction: number,
  /**
   * The smallest one-orbit available fraction of any date.
   */
  worst_available_fraction: number,
  /**
   * Index of that date (the first, if tied).
   */
  worst_date: number,
  /**
   * Longest outage of any date, s.
   */
  max_outage_s: number,
  /**
   * Outage time per orbit by cause (mean over the dates), s.
   */
  outage_by_cause: HeadOutageTimes,
  /**
   * Time-averaged number of stars in the field (mean over the dates).
   */
  mean_stars_in_fov: number,
};

/**
 * The joint availability of the scenario's fixed heads, and each head's own figures.
 */
export type MountJoint = {
  /**
   * At least one / at least two heads available, the worst date, the longest outage of all.
   */
  joint: JointFigures,
  /**
   * Each head's figures at its boresight (with its own settings).
   */
  heads: Array<MountDirection>,
};

/**
 * The map's options as the page sends them (absent fields take the CLI's defaults).
 */
export type MountOptions = {
  /**
   * Spacing of the directions, degrees.
   */
  resolution_deg?: number,
  /**
   * Number of dates (a whole number).
   */
  dates?: number,
  /**
   * Days the dates span.
   */
  span_days?: number,
};

/**
 * What a map of a scenario and options is: its directions and dates, and a key that changes
 * exactly when the map's figures can (the head's settings other than its boresight, the
 * dates with their orbits and sun, the catalog and the grid).
 */
export type MountPlan = {
  /**
   * Number of directions.
   */
  directions: number,
  /**
   * Number of dates.
   */
  dates: number,
  /**
   * The resolution, degrees.
   */
  resolution_deg: number,
  /**
   * Changes when the map's figures can.
   */
  key: string,
  /**
   * The scenario's tracker kind ("single_gimbal", "two_axis", "fixed_head").
   */
  tracker_kind: string,
  /**
   * The boresights of the scenario's fixed heads (empty unless the kind is fixed heads).
   */
  heads: Array<[number, number, number]>,
};

/**
 * What the map shows under the cursor.
 */
export type MountReadout = {
  /**
   * Azimuth at the cursor, degrees (0–360).
   */
  azimuth_deg: number,
  /**
   * Elevation at the cursor, degrees.
   */
  elevation_deg: number,
  /**
   * Index of the nearest map direction.
   */
  index: number,
  /**
   * That direction's figures.
   */
  direction: MountDirection,
  /**
   * Its available-fraction class ("always", "≥ 99 %", …).
   */
  class: string,
};

/**
 * The `noise` section.
 */
export type NoiseInput = {
  /**
   * Front-end (AM→PM) lag-edge jitter, ns rms.
   */
  front_end_jitter_rms_ns?: number,
  /**
   * VCO period jitter, ns rms.
   */
  vco_period_jitter_rms_ns?: number,
  /**
   * Correlation of successive VCO period deviations.
   */
  vco_period_correlation?: number,
  /**
   * Phase-lock loop correction per cycle.
   */
  pll_correction_per_cycle?: number,
  /**
   * Front-end jitter divisor of the quiet-amplifier fix.
   */
  quiet_amplifier_factor?: number,
  /**
   * VCO period jitter with a crystal VCO, ns rms.
   */
  crystal_vco_period_jitter_rms_ns?: number,
};

/**
 * The as-built noise sources and the parameters of the fixes.
 */
export type NoiseSettings = {
  /**
   * The as-built noise.
   */
  as_built: EncoderNoiseModel,
  /**
   * Front-end jitter divisor of the quiet-amplifier fix.
   */
  quiet_amplifier_factor: number,
  /**
   * VCO period jitter with a crystal VCO, ns rms.
   */
  crystal_vco_period_jitter_rms_ns: number,
};

/**
 * An analytic null direction of the constant-rate model and its residual in the information.
 */
export type NullDirectionCheck = {
  /**
   * What it is.
   */
  direction: string,
  /**
   * ‖J̃ñ‖/(λ_max‖ñ‖) in prior-scaled coordinates: ~1e-15 when the direction is unobservable.
   */
  relative_residual: number,
};

/**
 * A circular orbit about the earth.
 */
export type Orbit = {
  /**
   * Orbit radius a, km.
   */
  radius_km: number,
  /**
   * Gravitational parameter μ, km³/s².
   */
  mu_km3_s2: number,
  /**
   * Earth radius used for the earth-limb test, km.
   */
  earth_radius_km: number,
  /**
   * Inclination i, degrees.
   */
  inclination_deg: number,
  /**
   * Right ascension of the ascending node Ω, degrees.
   */
  raan_deg: number,
};

/**
 * The orbit section.
 */
export type OrbitInput = {
  /**
   * A named orbit; `inclination_deg` and `raan_deg` may still be given to tilt it.
   */
  preset?: OrbitPreset,
  /**
   * Altitude above the earth's equatorial radius, km.
   */
  altitude_km?: number,
  /**
   * Orbit radius, km (alternative to `altitude_km`).
   */
  radius_km?: number,
  /**
   * Inclination, degrees.
   */
  inclination_deg?: number,
  /**
   * Right ascension of the ascending node, degrees.
   */
  raan_deg?: number,
};

/**
 * Orbit presets.
 */
export type OrbitPreset = "geo" | "geo1974" | "leo500";

/**
 * Why a head had no attitude over an outage (checked at the outage's middle).
 */
export type OutageCause = "sun" | "earth" | "moon" | "too_few_stars";

/**
 * One panel: its plot rectangle and axis mappings.
 */
export type PanelLayout = {
  /**
   * Which panel of the chart ("sightings", "histogram", "attitude", "bias", …).
   */
  id: string,
  /**
   * The plot area (inside the axes).
   */
  plot_px: RectPx,
  /**
   * The x axis.
   */
  x: AxisMap,
  /**
   * The y axis.
   */
  y: AxisMap,
};

/**
 * Tracking passes of the single gimbal.
 */
export type PassConfig = {
  /**
   * Measurements per star crossing (1: the report's one sighting at the scan plane).
   */
  measurements_per_pass: number,
  /**
   * Time between them, s (`None`: the pass duration / measurements_per_pass).
   */
  pass_interval_s: number | null,
};

/**
 * The report's performance measures (B.1) over the window.
 */
export type PerformanceMeasures = {
  /**
   * Start of the window, s.
   */
  window_start_s: number,
  /**
   * Length of the window, s.
   */
  window_s: number,
  /**
   * Time average of σᵢ(t) per axis, arcsec (report "MEAN", Table 3-5 attitude).
   */
  mean_sigma_arcsec: [number, number, number],
  /**
   * RMS spread of σᵢ(t) about its mean, arcsec (report "SIGMA").
   */
  rms_spread_arcsec: [number, number, number],
  /**
   * √(time average of σᵢ²(t)), arcsec (what adds in an error budget).
   */
  rms_sigma_arcsec: [number, number, number],
};

/**
 * Noise at one gate phase of the noise-vs-phase sweep.
 */
export type PhasePoint = {
  /**
   * Fractional gate width, pulses, in [0, 1].
   */
  gate_fraction_of_pulse: number,
  /**
   * Phase, counts.
   */
  phase_counts: number,
  /**
   * Standard deviation, counts.
   */
  std_counts: number,
  /**
   * Mean offset from the exact phase, counts.
   */
  mean_offset_counts: number,
  /**
   * Mean batch peak-to-peak, counts.
   */
  peak_to_peak_counts: number,
};

/**
 * A pinned design: its label (legend text) and its scenario document.
 */
export type PinnedDesign = {
  /**
   * The label drawn in the chart's legend.
   */
  label: string,
  /**
   * The design's scenario document.
   */
  scenario: Scenario,
};

/**
 * Everything computed for one point.
 */
export type PointAnalysis = {
  /**
   * The requested metrics.
   */
  metrics: PointMetrics,
  /**
   * Availability figures.
   */
  availability: AvailabilitySummary,
  /**
   * The covariance run, when a metric needed it.
   */
  covariance?: CovarianceSummary,
  /**
   * The budget, when a metric needed it.
   */
  budget?: BudgetSummary,
};

/**
 * Why a point (or a batch line) has no result: the first field error (field, value, allowed,
 * reason) flattened, and all.
 */
export type PointError = {
  /**
   * "validation", "no_user_catalog" or "catalog".
   */
  kind: string,
  /**
   * Every field error (the first is the one above).
   */
  errors: Array<ScenarioError>,
  /**
   * Dotted path of the field in the scenario document.
   */
  field: string,
  /**
   * The offending value, as JSON text.
   */
  value: string,
  /**
   * The allowed values or range, human-readable.
   */
  allowed: string,
  /**
   * What is wrong, in a few words ("out of range", "unknown field", "not a number").
   */
  reason: string,
};

/**
 * Why a point has no metrics, as the chart keeps it: the first field error of the point's
 * (what `trade()` returns flattened under `"error"`).
 */
export type PointFailure = {
  /**
   * "validation", "no_user_catalog", "catalog" or "cancelled".
   */
  kind: string,
  /**
   * The field (document path).
   */
  field: string,
  /**
   * Its value.
   */
  value: string,
  /**
   * The allowed values.
   */
  allowed: string,
  /**
   * What is wrong.
   */
  reason: string,
};

/**
 * The metrics of one design point (those the study asked for).
 */
export type PointMetrics = {
  /**
   * Sightings per orbit.
   */
  sightings_per_orbit?: number,
  /**
   * Largest gap, degrees of orbit angle.
   */
  max_gap_deg?: number,
  /**
   * Mean gap, degrees.
   */
  mean_gap_deg?: number,
  /**
   * Time-averaged σ per axis over the performance window, arcsec.
   */
  mean_sigma_arcsec?: [number, number, number],
  /**
   * √(Σ mean σ²), arcsec.
   */
  rss_mean_sigma_arcsec?: number,
  /**
   * Largest pre-update σ per axis after settling, arcsec.
   */
  worst_sigma_arcsec?: [number, number, number],
  /**
   * Gyro-bias σ per axis at the end of the run, °/h.
   */
  final_bias_sigma_deg_per_h?: [number, number, number],
  /**
   * Budget total per axis, arcsec.
   */
  budget_total_arcsec?: [number, number, number],
  /**
   * Whether every axis meets the goal.
   */
  pass?: boolean,
  /**
   * Goal − total per axis, arcsec.
   */
  margin_arcsec?: [number, number, number],
  /**
   * Hardware mass of the point's tracker kind, kg.
   */
  mass_kg?: number,
  /**
   * Hardware power of the point's tracker kind, W.
   */
  power_w?: number,
};

/**
 * A named scenario with what the report printed for it.
 */
export type Preset = {
  /**
   * Stable identifier (URL-safe).
   */
  id: string,
  /**
   * Group shown in the page ("Table 3-1", "App. B.2").
   */
  group: string,
  /**
   * Short label.
   */
  label: string,
  /**
   * The scenario document.
   */
  scenario: Scenario,
  /**
   * The report's printed result, as printed (OCR-corrected where noted).
   */
  printed: string,
};

/**
 * A printed value (one number, or one per axis).
 */
export type PrintedValue = {
  /**
   * What it is ("sightings per orbit", "σ after update at t = 394.3 s (sighting 1)").
   */
  quantity: string,
  /**
   * Unit ("", "deg", "arcsec", "deg/h").
   */
  unit: string,
  /**
   * As printed.
   */
  text: string,
  /**
   * The printed numbers (one, or roll/pitch/yaw).
   */
  values: Array<number>,
  /**
   * Agreement tolerance (the printed precision).
   */
  tolerance: number,
  /**
   * Whether the printed reading is confirmed (App. B.2: its RSS columns agree).
   */
  validated: boolean,
};

/**
 * One varied input of the point under the cursor.
 */
export type ReadoutInput = {
  /**
   * Document path.
   */
  path: string,
  /**
   * Label.
   */
  label: string,
  /**
   * Unit ("" for choices).
   */
  unit: string,
  /**
   * The point's value.
   */
  value: TradeValue,
};

/**
 * A rectangle in SVG pixels (origin at the top left, y down).
 */
export type RectPx = {
  /**
   * Left edge.
   */
  left: number,
  /**
   * Top edge.
   */
  top: number,
  /**
   * Width.
   */
  width: number,
  /**
   * Height.
   */
  height: number,
};

/**
 * Counts of rejected stars and crossings, by the first test that failed (spec §3 order).
 */
export type Rejections = {
  /**
   * Stars fainter than the magnitude limit.
   */
  magnitude: number,
  /**
   * Stars inside the sun exclusion.
   */
  sun: number,
  /**
   * Stars on the orbit normal (no defined crossing; always in the scan plane).
   */
  on_orbit_normal: number,
  /**
   * Crossings outside the gimbal freedom.
   */
  gimbal: number,
  /**
   * Crossings with the LOS too close to the earth.
   */
  earth: number,
  /**
   * Crossings inside the moon exclusion.
   */
  moon: number,
};

/**
 * One input of the report's cases beside the document's.
 */
export type ReportInput = {
  /**
   * The input ("star catalog", "orbit", …).
   */
  input: string,
  /**
   * Document path of the control.
   */
  path: string,
  /**
   * What the report used.
   */
  report: string,
  /**
   * What the document uses (resolved).
   */
  current: string,
  /**
   * Whether they are the same.
   */
  same: boolean,
  /**
   * Set by "use the report's catalog, orbit and season".
   */
  one_click: boolean,
};

/**
 * The report's inputs beside the document's, and the document with the report's catalog,
 * orbit and season.
 */
export type ReportInputs = {
  /**
   * Every input the report's App. B.2 / Table 3-5 baseline fixes.
   */
  inputs: Array<ReportInput>,
  /**
   * The document with the 1974 fidelity, the report's star list, its GEO constants and its
   * season (spring, or the document's own when it is one of Table 3-1's seasons).
   */
  document: Scenario,
};

/**
 * A scenario with every default applied and every field validated.
 */
export type ResolvedScenario = {
  /**
   * The scenario's label.
   */
  name: string | null,
  /**
   * The orbit.
   */
  orbit: Orbit,
  /**
   * The epoch of orbit angle 0, when given.
   */
  epoch: Epoch | null,
  /**
   * Sun ecliptic longitude, degrees (given, or computed from the epoch).
   */
  sun_longitude_deg: number,
  /**
   * With an epoch: orbits between rebuilds of the star schedule from the date (0: never).
   */
  sky_update_orbits?: number,
  /**
   * With an epoch: apparent places (annual aberration in the catalog; orbital-velocity
   * aberration in the simulation's truth).
   */
  apparent_places?: boolean,
  /**
   * Obliquity used with a given sun longitude, radians.
   */
  obliquity_rad: number,
  /**
   * The catalog.
   */
  catalog: CatalogName,
  /**
   * The tracker (single gimbal; the two-axis tracker's outer gimbal).
   */
  tracker: TrackerConfig,
  /**
   * The tracker kind in use and the two-axis and fixed-head trackers.
   */
  tracker_kinds: TrackerKinds,
  /**
   * The gyros.
   */
  gyro: GyroModel,
  /**
   * The covariance run.
   */
  filter: FilterConfig,
  /**
   * The arithmetic.
   */
  fidelity: Fidelity,
  /**
   * A user star schedule, when given.
   */
  schedule: UserSchedule | null,
  /**
   * The error budget.
   */
  budget: BudgetConfig,
  /**
   * The calibration section, when given.
   */
  calibration?: CalibrationConfig,
  /**
   * The hardware of each tracker kind.
   */
  hardware: HardwareConfig,
};

/**
 * One field rule, as the page shows it next to its control.
 */
export type RuleDoc = {
  /**
   * The allowed range as text, e.g. `"0 < x ≤ 3600 arcsec"`.
   */
  allowed: string,
  /**
   * Dotted path in the scenario document; `[]` marks array elements.
   */
  field: string,
  /**
   * Unit of the value ("deg", "arcsec", "s", "" for dimensionless).
   */
  unit: string,
  /**
   * Lower bound.
   */
  min: number,
  /**
   * Whether the lower bound is inclusive.
   */
  min_bound: Bound,
  /**
   * Upper bound.
   */
  max: number,
  /**
   * Whether the upper bound is inclusive.
   */
  max_bound: Bound,
  /**
   * Whether the value must be a whole number.
   */
  integer: boolean,
  /**
   * The default, as text (JSON value or a description).
   */
  default: string,
  /**
   * What the field means, and any cross-field rule.
   */
  description: string,
  /**
   * Whether the field is a JSON boolean (`true`/`false`; the numeric bounds then unused).
   */
  boolean?: boolean,
};

/**
 * How an axis maps data to pixels.
 */
export type Scale = "linear" | "log10";

/**
 * A scenario document (all fields optional; see the module documentation).
 */
export type Scenario = {
  /**
   * A label for the scenario (shown, never interpreted).
   */
  name?: string,
  /**
   * The orbit.
   */
  orbit?: OrbitInput,
  /**
   * UTC epoch of orbit angle 0 (ISO 8601); sun and moon from the date, catalog precessed.
   */
  epoch_utc?: string,
  /**
   * Sun ecliptic longitude, degrees (the report's input; frame J2000, no precession).
   */
  sun_longitude_deg?: number,
  /**
   * With `epoch_utc`: orbits between rebuilds of the star schedule from the date (default 1;
   * 0: the first orbit's schedule repeats).
   */
  sky_update_orbits?: number,
  /**
   * With `epoch_utc`: apparent places — the catalog directions moved by the annual
   * aberration of the date, and in the simulation's truth by the spacecraft's orbital
   * velocity too (spec §3).
   */
  apparent_places?: boolean,
  /**
   * The star catalog.
   */
  catalog?: CatalogName,
  /**
   * The tracker.
   */
  tracker?: TrackerInput,
  /**
   * The gyros.
   */
  gyro?: GyroInput,
  /**
   * The covariance run.
   */
  filter?: FilterInput,
  /**
   * Corrected analysis or the 1974 program's arithmetic.
   */
  fidelity?: Fidelity,
  /**
   * A user star schedule, replacing availability in the covariance analysis.
   */
  sightings?: Array<UserSighting>,
  /**
   * Period after which `sightings` repeat, s (default: the orbit period).
   */
  repeat_period_s?: number,
  /**
   * The error budget (default: report Table 3-2 with covariance random terms).
   */
  budget?: BudgetInput,
  /**
   * In-flight calibration states (extended filter) and manoeuvres; also switches the
   * budget's alignment and scale-factor rows to the calibration filter.
   */
  calibration?: CalibrationInput,
  /**
   * Mass, power and envelope of each tracker kind's assemblies (default: report Table 2-1
   * for the single gimbal, estimates and datasheets for the others).
   */
  hardware?: HardwareInput,
};

/**
 * One invalid input field.
 *
 * `field` is the dotted path in the scenario document (`"tracker.gimbal_max_deg"`), `value` the
 * offending value as the user wrote it (JSON text), `allowed` a human-readable description of the
 * allowed values or range (`"-180 ≤ x ≤ 180 deg, > tracker.gimbal_min_deg"`).
 */
export type ScenarioError = {
  /**
   * Dotted path of the field in the scenario document.
   */
  field: string,
  /**
   * The offending value, as JSON text.
   */
  value: string,
  /**
   * The allowed values or range, human-readable.
   */
  allowed: string,
  /**
   * What is wrong, in a few words ("out of range", "unknown field", "not a number").
   */
  reason: string,
};

/**
 * Where a schedule came from.
 */
export type ScheduleSource = "availability" | "user";

/**
 * How a two-axis tracker picks its star.
 */
export type SelectionPolicy = "brightest" | "best_conditioned";

/**
 * The star of a sighting.
 */
export type SightedStar = {
  /**
   * Catalog number.
   */
  id: number,
  /**
   * Display name.
   */
  name: string,
  /**
   * Magnitude in the catalog's magnitude system (named in the result's `catalog`).
   */
  mag: number,
  /**
   * Index in the catalog's star list.
   */
  catalog_index: number,
};

/**
 * A sighting under the cursor.
 */
export type SightedStarReadout = {
  /**
   * Star name.
   */
  name: string,
  /**
   * Catalog number (HIP for Hipparcos).
   */
  id: number,
  /**
   * Magnitude, in the catalog's system.
   */
  mag: number,
  /**
   * The sighting.
   */
  sighting: SightingReadout,
  /**
   * Distance of the marker from the cursor, pixels.
   */
  distance_px: number,
};

/**
 * One star sighting: a scan-plane crossing inside every constraint.
 */
export type Sighting = {
  /**
   * Time from the ascending-node crossing, s.
   */
  t_s: number,
  /**
   * Orbit angle α from the ascending node, degrees in [0, 360).
   */
  orbit_angle_deg: number,
  /**
   * Gimbal-plane angle γ of the LOS (from zenith toward the orbit normal), degrees.
   */
  gimbal_deg: number,
  /**
   * Gimbal angle relative to the boresight, degrees.
   */
  gimbal_relative_deg: number,
  /**
   * Which crossing.
   */
  crossing: Crossing,
  /**
   * The star.
   */
  star: SightedStar,
  /**
   * Margins to the constraints.
   */
  margins: Margins,
  /**
   * Orbit angle to the next sighting (wrapping), degrees.
   */
  gap_after_deg: number,
  /**
   * Time the star stays in a cross-scan field of view, s (when a FOV is given).
   */
  pass_duration_s: number | null,
};

/**
 * One sighting of a star.
 */
export type SightingReadout = {
  /**
   * Time from the ascending-node crossing, s.
   */
  t_s: number,
  /**
   * Orbit angle from the ascending node, deg.
   */
  orbit_angle_deg: number,
  /**
   * Gimbal-plane angle γ, deg.
   */
  gimbal_deg: number,
  /**
   * Gimbal angle relative to the boresight (the encoder reading), deg.
   */
  gimbal_relative_deg: number,
  /**
   * Which crossing.
   */
  crossing: Crossing,
  /**
   * Orbit angle to the next sighting, deg.
   */
  gap_after_deg: number,
};

/**
 * What the chart shows under the cursor: the category (an axis, or "nees") and its figures.
 */
export type SimulationReadout = {
  /**
   * "rms" or "consistency".
   */
  panel: string,
  /**
   * "roll", "pitch", "yaw" or (consistency panel) "nees".
   */
  category: string,
  /**
   * RMS error over runs and window samples, arcsec (an axis).
   */
  error_rms_arcsec: number | null,
  /**
   * RMS of the covariance σ over the window samples, arcsec (an axis).
   */
  covariance_sigma_arcsec: number | null,
  /**
   * The ratio (an axis) or mean NEES / dof ("nees").
   */
  value: number | null,
  /**
   * Its 95 % interval.
   */
  bounds_95: [number, number] | null,
};

/**
 * Result of a simulation.
 */
export type SimulationResult = {
  /**
   * Number of runs.
   */
  runs: number,
  /**
   * Seed.
   */
  seed: number,
  /**
   * Gyro sample rate, Hz.
   */
  gyro_rate_hz: number,
  /**
   * Gyro samples (propagation steps) per run.
   */
  gyro_samples_per_run: number,
  /**
   * Updates per run.
   */
  updates_per_run: number,
  /**
   * Error states of the EKF (6, or 18 with calibration).
   */
  ekf_states: number,
  /**
   * Start and end of the window the statistics cover, s.
   */
  window_s: [number, number],
  /**
   * Samples (before and after updates) in the window, per run.
   */
  window_samples: number,
  /**
   * Degrees of freedom of the NEES (attitude and bias: 6).
   */
  nees_dof: number,
  /**
   * Mean over the window samples of the run-averaged NEES against the covariance analysis.
   */
  mean_nees: number,
  /**
   * 95 % interval of the run-averaged NEES at one sample, χ²(6N)/N.
   */
  nees_bounds_95: [number, number],
  /**
   * Fraction of window samples whose run-averaged NEES lies in `nees_bounds_95`.
   */
  fraction_nees_inside_95: number,
  /**
   * Mean NEES against the EKF's own covariance (the filter's self-consistency).
   */
  mean_ekf_nees: number,
  /**
   * RMS attitude error per axis over runs and window samples, arcsec.
   */
  error_rms_arcsec: [number, number, number],
  /**
   * RMS of the covariance analysis' σ over the window samples, arcsec.
   */
  covariance_sigma_arcsec: [number, number, number],
  /**
   * RMS of the EKF's σ over runs and window samples, arcsec.
   */
  ekf_sigma_arcsec: [number, number, number],
  /**
   * `error_rms_arcsec` / `covariance_sigma_arcsec`.
   */
  ratio: [number, number, number],
  /**
   * 95 % interval of the ratio at one sample, √(χ²(N)/N).
   */
  ratio_bounds_95: [number, number],
  /**
   * RMS bias error per axis, °/h.
   */
  bias_error_rms_deg_per_h: [number, number, number],
  /**
   * RMS of the covariance analysis' bias σ, °/h.
   */
  covariance_bias_sigma_deg_per_h: [number, number, number],
  /**
   * Scalar measurements the EKF's innovation gate rejected, all runs together.
   */
  rejected_measurements: number,
  /**
   * The first run's error history.
   */
  first_run: ErrorHistory,
  /**
   * Remarks.
   */
  notes: Array<string>,
};

/**
 * A sighting skipped because it fell inside a manoeuvre.
 */
export type SkippedSighting = {
  /**
   * Time, s.
   */
  t_s: number,
  /**
   * Index of the manoeuvre.
   */
  maneuver_index: number,
};

/**
 * What the sky map shows under the cursor.
 */
export type SkyReadout = {
  /**
   * Orbit-frame longitude at the cursor, deg.
   */
  orbit_lon_deg: number,
  /**
   * Orbit-frame latitude at the cursor, deg.
   */
  orbit_lat_deg: number,
  /**
   * The drawn star nearest to the cursor (within [`crate::pick::PICK_RADIUS_PX`]).
   */
  star: StarReadout | null,
};

/**
 * A star under the cursor.
 */
export type StarReadout = {
  /**
   * Display name (proper name, or the catalog number).
   */
  name: string,
  /**
   * Catalog number (HIP for Hipparcos).
   */
  id: number,
  /**
   * The catalog number with the catalog's prefix ("HIP 32349").
   */
  catalog_id: string,
  /**
   * Magnitude, in the catalog's system.
   */
  mag: number,
  /**
   * Right ascension of the run's frame, deg.
   */
  ra_deg: number,
  /**
   * Declination, deg.
   */
  dec_deg: number,
  /**
   * Distance of the marker from the cursor, pixels.
   */
  distance_px: number,
  /**
   * Its sightings over the orbit (empty: not sighted).
   */
  sightings: Array<SightingReadout>,
};

/**
 * Observability of one calibration state.
 */
export type StateObservability = {
  /**
   * State index (0–17, module doc).
   */
  index: number,
  /**
   * Name.
   */
  state: string,
  /**
   * Its group.
   */
  group: CalibrationGroup,
  /**
   * Unit of the σ fields ("ppm" or "arcsec").
   */
  unit: string,
  /**
   * Prior 1σ, in `unit`.
   */
  prior_sigma: number,
  /**
   * 1σ at the end of the run without any sighting (prior and stability walk), in `unit`.
   */
  open_loop_sigma: number,
  /**
   * 1σ at the end of the run, in `unit`.
   */
  final_sigma: number,
  /**
   * final / open-loop (1 for a state with zero prior and walk).
   */
  sigma_ratio: number,
  /**
   * Smallest σ(t)/σ_open(t) over the updates (σ_open(t) = √(prior² + q·t)): how well the
   * sightings determined the state at best (with a stability walk the knowledge decays
   * again after a manoeuvre).
   */
  best_sigma_ratio: number,
  /**
   * Time of `best_sigma_ratio`, s.
   */
  best_ratio_t_s: number,
  /**
   * `best_sigma_ratio` < [`OBSERVABLE_RATIO`](super::OBSERVABLE_RATIO).
   */
  observable: boolean,
};

/**
 * The static-error parameters (resolved).
 */
export type StaticErrorModel = {
  /**
   * Speed `S` of the fine channel (electrical cycles per revolution).
   */
  multi_speed: number,
  /**
   * Quadrature error of the coarse converter as found (miswired capacitor), deg.
   */
  as_found_quadrature_error_deg: number,
  /**
   * Residual quadrature error of both converters after the fix, deg.
   */
  quadrature_error_deg: number,
  /**
   * Residual gain unbalance `g − 1` of both converters, percent.
   */
  gain_unbalance_percent: number,
  /**
   * Peak-to-peak of the coupling ripple in the coarse channel, deg (sets `k = sin(p-p/2)`).
   */
  coupling_ripple_p_p_deg: number,
  /**
   * Phase of the coupled fine signal, deg.
   */
  coupling_phase_deg: number,
  /**
   * Amplitude of the coarse Inductosyn's once-per-revolution error, deg.
   */
  inductosyn_coarse_error_deg: number,
  /**
   * Phase `ψ` of the coarse Inductosyn's error, deg.
   */
  inductosyn_coarse_error_phase_deg: number,
  /**
   * Amplitude of the fine Inductosyn's once-per-electrical-cycle error, mechanical arcsec.
   */
  inductosyn_fine_error_arcsec: number,
  /**
   * Gimbal angle of the coarse electrical zero `θ₀`, deg.
   */
  electrical_zero_deg: number,
  /**
   * Lower end of the gimbal travel, deg.
   */
  travel_min_deg: number,
  /**
   * Upper end of the gimbal travel, deg.
   */
  travel_max_deg: number,
  /**
   * Samples of the error-vs-angle curves over the travel.
   */
  curve_points: number,
};

/**
 * The `static_errors` section.
 */
export type StaticInput = {
  /**
   * Fine-channel speed.
   */
  multi_speed?: number,
  /**
   * As-found coarse quadrature error, deg.
   */
  as_found_quadrature_error_deg?: number,
  /**
   * Residual quadrature error, deg.
   */
  quadrature_error_deg?: number,
  /**
   * Residual gain unbalance, percent.
   */
  gain_unbalance_percent?: number,
  /**
   * Coupling ripple peak-to-peak, deg.
   */
  coupling_ripple_p_p_deg?: number,
  /**
   * Coupling phase, deg.
   */
  coupling_phase_deg?: number,
  /**
   * Coarse Inductosyn error amplitude, deg.
   */
  inductosyn_coarse_error_deg?: number,
  /**
   * Coarse Inductosyn error phase, deg.
   */
  inductosyn_coarse_error_phase_deg?: number,
  /**
   * Fine Inductosyn error amplitude, arcsec.
   */
  inductosyn_fine_error_arcsec?: number,
  /**
   * Coarse electrical zero, deg.
   */
  electrical_zero_deg?: number,
  /**
   * Travel lower end, deg.
   */
  travel_min_deg?: number,
  /**
   * Travel upper end, deg.
   */
  travel_max_deg?: number,
  /**
   * Curve samples.
   */
  curve_points?: number,
};

/**
 * One sample of the error-vs-angle curves.
 */
export type StaticSample = {
  /**
   * Gimbal angle, deg.
   */
  gimbal_deg: number,
  /**
   * Coarse (single-speed) channel error, electrical = mechanical deg, before alignment.
   */
  coarse_error_deg: number,
  /**
   * The part of `coarse_error_deg` due to the stray coupling (the ripple), deg.
   */
  ripple_deg: number,
  /**
   * Fine channel error, mechanical arcsec.
   */
  fine_error_arcsec: number,
  /**
   * Error of the combined coarse/fine reading, mechanical arcsec.
   */
  combined_error_arcsec: number,
  /**
   * Whole fine cycles by which the combined reading slipped (0 when correct).
   */
  cycle_slip: number,
};

/**
 * One day of a season sweep.
 */
export type SweepDay = {
  /**
   * Day number from the start (0-based).
   */
  day: number,
  /**
   * UTC date-time of the day's orbit start, when the scenario has an epoch.
   */
  date_utc: string | null,
  /**
   * Sun ecliptic longitude, degrees.
   */
  sun_longitude_deg: number,
  /**
   * Number of sightings in the orbit.
   */
  count: number,
  /**
   * Largest gap, degrees of orbit angle.
   */
  max_gap_deg: number,
};

/**
 * One day of a sweep.
 */
export type SweepDayReadout = {
  /**
   * Day number (0 = the sweep's start).
   */
  day: number,
  /**
   * Sightings per orbit.
   */
  count: number,
  /**
   * Largest gap, degrees of orbit angle.
   */
  max_gap_deg: number,
};

/**
 * What the sweep chart shows under the cursor: the day nearest to the cursor's.
 */
export type SweepReadout = {
  /**
   * "count" or "gap".
   */
  panel: string,
  /**
   * Day at the cursor.
   */
  cursor_day: number,
  /**
   * The nearest day of the sweep and its values.
   */
  day: SweepDayReadout,
};

/**
 * Result of a season sweep.
 */
export type SweepResult = {
  /**
   * Every day, in order.
   */
  days: Array<SweepDay>,
  /**
   * Smallest daily sighting count.
   */
  min_count: number,
  /**
   * Largest daily sighting count.
   */
  max_count: number,
  /**
   * Largest gap over all days, degrees.
   */
  worst_max_gap_deg: number,
  /**
   * Day of the largest gap.
   */
  worst_day: number,
};

/**
 * Derived timing figures of the counter.
 */
export type TimingSummary = {
  /**
   * Excitation frequency, Hz.
   */
  excitation_hz: number,
  /**
   * Clock periods per excitation cycle (report: 273 1/15).
   */
  clock_periods_per_cycle: number,
  /**
   * Count pulses per excitation cycle.
   */
  pulses_per_cycle: number,
  /**
   * Count-pulse period, ns.
   */
  count_pulse_period_ns: number,
  /**
   * Precession of the count pulses per cycle, pulses.
   */
  precession_pulses: number,
  /**
   * Counts per electrical revolution.
   */
  counts_per_revolution: number,
  /**
   * Step of the noise-free reading, counts.
   */
  vernier_quantum_counts: number,
  /**
   * One count as gate time per cycle, ns.
   */
  lsb_ns: number,
  /**
   * One count in mechanical arcsec on the channel read.
   */
  lsb_arcsec: number,
  /**
   * One count in mechanical arcsec on the fine (multi-speed) channel (report: 0.309″).
   */
  lsb_arcsec_fine: number,
  /**
   * Readings per second (back to back).
   */
  reading_rate_hz: number,
};

/**
 * The simulated error under the cursor.
 */
export type TraceReadout = {
  /**
   * Error per axis at the cursor's time (interpolated as drawn), arcsec (`None` outside the
   * run).
   */
  error_arcsec: [number, number, number] | null,
  /**
   * The envelope's 1σ per axis there, arcsec.
   */
  sigma_arcsec: [number, number, number] | null,
  /**
   * The sample nearest in time, with its exact values.
   */
  sample: TraceSample,
};

/**
 * One sample of the simulated run (`first_run` of `pads simulate`, at `index`).
 */
export type TraceSample = {
  /**
   * Index in the run's history.
   */
  index: number,
  /**
   * Time, s.
   */
  t_s: number,
  /**
   * Whether after the update.
   */
  post_update: boolean,
  /**
   * Error per axis, arcsec.
   */
  error_arcsec: [number, number, number],
  /**
   * The covariance analysis' 1σ per axis, arcsec.
   */
  sigma_arcsec: [number, number, number],
};

/**
 * The simulated run whose error the attitude chart draws: `pads simulate --runs 1 --seed S
 * --gyro-rate-hz R`'s `first_run`.
 */
export type TraceSpec = {
  /**
   * Seed.
   */
  seed: number,
  /**
   * Gyro sample rate, Hz (default 10).
   */
  gyro_rate_hz?: number,
};

/**
 * A fully specified tracker (validated; see `scenario` for the input document).
 */
export type TrackerConfig = {
  /**
   * Boresight β as a gimbal-plane angle, degrees (−180, 180].
   */
  boresight_deg: number,
  /**
   * Lower gimbal limit relative to the boresight, degrees.
   */
  gimbal_min_deg: number,
  /**
   * Upper gimbal limit relative to the boresight, degrees.
   */
  gimbal_max_deg: number,
  /**
   * Faintest magnitude tracked, in the catalog's magnitude system.
   */
  mag_limit: number,
  /**
   * Smallest allowed angle between LOS and sun, degrees.
   */
  sun_exclusion_deg: number,
  /**
   * Margin beyond the earth's angular radius the LOS must keep from nadir, degrees.
   */
  earth_margin_deg: number,
  /**
   * Smallest allowed angle between LOS and moon, degrees (`None`: no moon test).
   */
  moon_exclusion_deg: number | null,
  /**
   * Cross-scan field of view, degrees (`None`: instantaneous sightings, as in 1974).
   */
  cross_scan_fov_deg: number | null,
  /**
   * 1σ noise of the cross-scan angle, arcsec.
   */
  noise_cross_scan_arcsec: number,
  /**
   * 1σ noise of the along-scan (gimbal) angle, arcsec (the sensor's, without the encoder).
   */
  noise_along_scan_arcsec: number,
  /**
   * The gimbal angle encoder whose simulated readout error adds to the along-scan noise.
   */
  encoder?: EncoderReadout,
};

/**
 * The tracker section.
 */
export type TrackerInput = {
  /**
   * A named mounting (report Table 3-1); alternative to `boresight_deg`.
   */
  boresight?: BoresightPreset,
  /**
   * Boresight as a gimbal-plane angle from zenith toward the orbit normal, degrees.
   */
  boresight_deg?: number,
  /**
   * Lower gimbal limit relative to the boresight, degrees.
   */
  gimbal_min_deg?: number,
  /**
   * Upper gimbal limit relative to the boresight, degrees.
   */
  gimbal_max_deg?: number,
  /**
   * Faintest magnitude tracked, in the catalog's magnitude system.
   */
  mag_limit?: number,
  /**
   * Sun exclusion half-angle, degrees.
   */
  sun_exclusion_deg?: number,
  /**
   * Margin above the earth limb, degrees.
   */
  earth_margin_deg?: number,
  /**
   * Moon exclusion half-angle, degrees (needs `epoch_utc`).
   */
  moon_exclusion_deg?: number,
  /**
   * Cross-scan field of view, degrees.
   */
  cross_scan_fov_deg?: number,
  /**
   * 1σ noise of both measured angles, arcsec.
   */
  noise_arcsec?: number,
  /**
   * 1σ cross-scan noise, arcsec (overrides `noise_arcsec` for that angle).
   */
  noise_cross_scan_arcsec?: number,
  /**
   * 1σ along-scan (gimbal angle) noise, arcsec (overrides `noise_arcsec` for that angle).
   */
  noise_along_scan_arcsec?: number,
  /**
   * The gimbal encoder configuration (report §2.2) whose simulated 1σ readout error is added
   * in quadrature to the along-scan noise (default: none, the noise figures alone).
   */
  encoder?: EncoderConfigurationName,
  /**
   * Which tracker the analysis uses (default `single_gimbal`; see [`super::kinds`]).
   */
  kind?: TrackerKind,
  /**
   * Single gimbal: measurements per star pass through the cross-scan field.
   */
  measurements_per_pass?: number,
  /**
   * Single gimbal: time between the measurements of a pass, s.
   */
  pass_interval_s?: number,
  /**
   * The two-axis tracker's inner gimbal and policy (outer gimbal: the fields above).
   */
  two_axis?: TwoAxisInput,
  /**
   * The fixed heads.
   */
  heads?: Array<HeadInput>,
};

/**
 * Which tracker the analysis uses.
 */
export type TrackerKind = "single_gimbal" | "two_axis" | "fixed_head";

/**
 * The resolved tracker kinds of a scenario.
 */
export type TrackerKinds = {
  /**
   * The kind the analysis uses.
   */
  kind: TrackerKind,
  /**
   * Tracking passes of the single gimbal.
   */
  passes: PassConfig,
  /**
   * The two-axis tracker (outer gimbal = the single-gimbal fields).
   */
  two_axis: TwoAxisConfig,
  /**
   * The fixed heads.
   */
  heads: Array<HeadConfig>,
};

/**
 * What to draw.
 */
export type TradeChartOptions = {
  /**
   * The metric (one the study computed).
   */
  metric: TradeMetric,
  /**
   * For a per-axis metric on a heat map: which axis (default: the worst). A 1-D chart draws
   * all three. For `margin_arcsec` "worst" is the smallest margin.
   */
  component: Component,
};

/**
 * Evaluated points of a study (`trade()`).
 */
export type TradeChunk = {
  /**
   * The points asked for, in that order.
   */
  points: Array<TradePoint>,
  /**
   * Star schedules computed for them (the others came from earlier calls).
   */
  schedules_computed: number,
};

/**
 * A trade-study definition: the fixed scenario, the varied inputs and the metrics.
 */
export type TradeDefinition = {
  /**
   * The fixed inputs (a scenario document; absent: the default scenario).
   */
  scenario: Scenario,
  /**
   * 1 to [`MAX_TRADE_AXES`] varied inputs.
   */
  vary: Array<VaryInput>,
  /**
   * The metrics to compute (absent: every metric). Only what they need is computed: the
   * availability metrics alone need no covariance run.
   */
  metrics?: Array<TradeMetric>,
};

/**
 * An input a study may vary, as a control shows it (`tradeFields()`).
 */
export type TradeFieldInfo = {
  /**
   * Document path.
   */
  path: string,
  /**
   * Label.
   */
  label: string,
  /**
   * Numbers or names.
   */
  kind: FieldKind,
  /**
   * Unit ("" for choices and dimensionless fields).
   */
  unit: string,
  /**
   * The rule of a numeric field: bounds, whole numbers, the allowed range as text.
   */
  rule: FieldRule | null,
  /**
   * The allowed values as text ("0 < x ≤ 180 deg", or the names).
   */
  allowed: string,
  /**
   * The names of a choice field.
   */
  choices: Array<string>,
  /**
   * A sensible default: `"start:stop:step"` or a comma list.
   */
  default_spec: string,
  /**
   * That default's values.
   */
  default_values: Array<TradeValue>,
  /**
   * Whether the star schedule depends on the field.
   */
  schedule: boolean,
  /**
   * The scenario's own value, when it has one (and is valid).
   */
  current: TradeValue | null,
};

/**
 * A figure of merit of a design point. Per-axis metrics are [roll, pitch, yaw].
 */
export type TradeMetric = "sightings_per_orbit" | "max_gap_deg" | "mean_gap_deg" | "mean_sigma_arcsec" | "rss_mean_sigma_arcsec" | "worst_sigma_arcsec" | "final_bias_sigma_deg_per_h" | "budget_total_arcsec" | "pass" | "margin_arcsec" | "mass_kg" | "power_w";

/**
 * What a study will compute: its axes, its size and how its points share work.
 */
export type TradePlan = {
  /**
   * The varied inputs.
   */
  axes: Array<TradePlanAxis>,
  /**
   * Values per axis.
   */
  shape: Array<number>,
  /**
   * Number of points (grid order: row-major, the last axis fastest).
   */
  points: number,
  /**
   * The metrics computed.
   */
  metrics: Array<TradeMetric>,
  /**
   * The points that share a star schedule (and prepared catalog), each group in grid
   * order, groups in order of their first point.
   */
  groups: Array<Array<number>>,
  /**
   * The fixed scenario's budget goal, arcsec (when the scenario is valid).
   */
  goal_arcsec: number | null,
  /**
   * [`MAX_TRADE_POINTS`].
   */
  max_points: number,
};

/**
 * One varied input of a plan.
 */
export type TradePlanAxis = {
  /**
   * Document path.
   */
  path: string,
  /**
   * Label.
   */
  label: string,
  /**
   * Unit ("" for choices and dimensionless fields).
   */
  unit: string,
  /**
   * Numbers or names.
   */
  kind: FieldKind,
  /**
   * The values, in order.
   */
  values: Array<TradeValue>,
  /**
   * Whether the star schedule depends on the input.
   */
  schedule: boolean,
  /**
   * The fixed scenario's own value of the input (the current design), when it has one.
   */
  current: TradeValue | null,
};

/**
 * One design point of a study.
 */
export type TradePoint = {
  /**
   * Its index in grid order.
   */
  index: number,
  /**
   * Its value of each varied input.
   */
  values: Array<TradeValue>,
} & ({ "metrics": PointMetrics } | { "error": PointError });

/**
 * Which points of a study to evaluate: `{start, count}` in grid order, or a list of indices
 * (a group of the plan).
 */
export type TradeRange = {
  /**
   * First point.
   */
  start: number,
  /**
   * Number of points.
   */
  count: number,
} | {
  /**
   * Point indices.
   */
  points: Array<number>,
};

/**
 * What the trade chart shows under the cursor: the design point there.
 */
export type TradeReadout = {
  /**
   * The panel ("trade" for one input, "map-0"… for heat maps).
   */
  panel: string,
  /**
   * The point's index in grid order.
   */
  index: number,
  /**
   * Its value of each varied input.
   */
  inputs: Array<ReadoutInput>,
  /**
   * "computed", "invalid" or "pending" (not computed yet).
   */
  status: string,
  /**
   * Every metric the study computed for it.
   */
  metrics: PointMetrics | null,
  /**
   * Why it has none (an invalid point).
   */
  error: PointFailure | null,
  /**
   * The point's centre on the chart, pixels.
   */
  x_px: number,
  /**
   * The point's centre on the chart, pixels.
   */
  y_px: number,
};

/**
 * One value of a varied input: a number, or a name of a choice field.
 */
export type TradeValue = number | string;

/**
 * A two-axis gimballed tracker (validated).
 */
export type TwoAxisConfig = {
  /**
   * Outer-gimbal boresight β, degrees (as the single gimbal).
   */
  boresight_deg: number,
  /**
   * Outer gimbal lower limit relative to β, degrees.
   */
  outer_min_deg: number,
  /**
   * Outer gimbal upper limit relative to β, degrees.
   */
  outer_max_deg: number,
  /**
   * Inner gimbal lower limit (toward −x_r), degrees.
   */
  inner_min_deg: number,
  /**
   * Inner gimbal upper limit (toward +x_r), degrees.
   */
  inner_max_deg: number,
  /**
   * Faintest magnitude tracked.
   */
  mag_limit: number,
  /**
   * Smallest LOS–sun angle, degrees.
   */
  sun_exclusion_deg: number,
  /**
   * Margin beyond the earth's angular radius, degrees.
   */
  earth_margin_deg: number,
  /**
   * Smallest LOS–moon angle, degrees (`None`: no moon test).
   */
  moon_exclusion_deg: number | null,
  /**
   * Time between star acquisitions, s.
   */
  update_period_s: number,
  /**
   * How the star is chosen.
   */
  selection: SelectionPolicy,
};

/**
 * `tracker.two_axis`.
 */
export type TwoAxisInput = {
  /**
   * Inner gimbal lower limit, degrees.
   */
  inner_min_deg?: number,
  /**
   * Inner gimbal upper limit, degrees.
   */
  inner_max_deg?: number,
  /**
   * Time between star acquisitions, s.
   */
  update_period_s?: number,
  /**
   * How the star is chosen.
   */
  selection?: SelectionPolicy,
};

/**
 * What the two-axis chart shows under the cursor: the update nearest in orbit angle.
 */
export type TwoAxisReadout = {
  /**
   * "outer" or "inner".
   */
  panel: string,
  /**
   * Orbit angle at the cursor, deg.
   */
  orbit_angle_deg: number,
  /**
   * The nearest update.
   */
  update: TwoAxisUpdate | null,
};

/**
 * One update of the two-axis gimbal: the star its policy chose.
 */
export type TwoAxisUpdate = {
  /**
   * Time from the ascending node, s.
   */
  t_s: number,
  /**
   * Orbit angle, deg.
   */
  orbit_angle_deg: number,
  /**
   * The star chosen.
   */
  star: string,
  /**
   * Its catalog number.
   */
  id: number,
  /**
   * Its magnitude.
   */
  mag: number,
  /**
   * Outer-gimbal angle, deg.
   */
  outer_deg: number,
  /**
   * Inner-gimbal angle, deg.
   */
  inner_deg: number,
  /**
   * Candidates the policy chose from.
   */
  candidates: number,
};

/**
 * A measurement update.
 */
export type UpdateReadout = {
  /**
   * Index in the update list (the covariance result's `history`).
   */
  index: number,
  /**
   * Time, h.
   */
  t_h: number,
};

/**
 * One processed sighting.
 */
export type UpdateRecord = {
  /**
   * Time of the update from the start of the run, s.
   */
  t_s: number,
  /**
   * Index of the sighting within its period (0-based; the report's B.2 `idx` is this + 1).
   */
  sighting_index: number,
  /**
   * Period (orbit) number, from 0.
   */
  period_index: number,
  /**
   * Gimbal angle γ of the sighting, degrees.
   */
  gimbal_deg: number,
  /**
   * 1σ attitude error (roll, pitch, yaw) just before the update, arcsec (report S1..S3).
   */
  pre_sigma_arcsec: [number, number, number],
  /**
   * 1σ attitude error just after the update, arcsec (report T1..T3).
   */
  post_sigma_arcsec: [number, number, number],
  /**
   * RSS of the three pre-update σ, arcsec (report RS).
   */
  pre_rss_arcsec: number,
  /**
   * RSS of the three post-update σ, arcsec (report RT).
   */
  post_rss_arcsec: number,
  /**
   * RSS of the roll and pitch pre-update σ, arcsec (report PS).
   */
  pre_roll_pitch_rss_arcsec: number,
  /**
   * RSS of the roll and pitch post-update σ, arcsec (report PT).
   */
  post_roll_pitch_rss_arcsec: number,
  /**
   * 1σ gyro-bias error just after the update, °/h.
   */
  post_bias_sigma_deg_per_h: [number, number, number],
};

/**
 * The candidates at one update time.
 */
export type UpdateSlot = {
  /**
   * Time from the ascending node, s.
   */
  t_s: number,
  /**
   * Candidates, brightest first.
   */
  candidates: Array<Candidate>,
};

/**
 * A user's star schedule (bypassing availability): sightings in time order within one
 * period, repeated.
 */
export type UserSchedule = {
  /**
   * Sightings in time order within one period.
   */
  sightings: Array<UserSighting>,
  /**
   * Repeat period, s.
   */
  repeat_period_s: number,
};

/**
 * One sighting of a user's star schedule.
 */
export type UserSighting = {
  /**
   * Time from the start of the repeat period, s.
   */
  t_s: number,
  /**
   * Gimbal-plane angle γ of the star's LOS, degrees.
   */
  gimbal_deg: number,
};

/**
 * The outcome of `validate`: never an error, the errors are the data.
 */
export type Validation = {
  /**
   * Whether the scenario is valid.
   */
  valid: boolean,
  /**
   * Every invalid field (document order).
   */
  errors: Array<ScenarioError>,
  /**
   * The scenario with every default applied, when valid.
   */
  resolved: ResolvedScenario | null,
};

/**
 * The values of a varied input as written: a text spec or a JSON list.
 */
export type ValuesInput = string | Array<TradeValue>;

/**
 * One varied input of a definition.
 */
export type VaryInput = {
  /**
   * Document path of the field (see [`trade_fields`]).
   */
  path: string,
  /**
   * Its values.
   */
  values: ValuesInput,
};
