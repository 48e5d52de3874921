// The widget's traits that the drawing reads, snapshot once per frame (the one place that
// maps saucer_edu.view.SaucerView trait names and defaults to the view's names).

/** Traits that change only the picture (each is redrawn; geometry ones also re-fit the camera). */
export const PICTURE_TRAITS = [
  "semi_axes",
  "actuator_radius",
  "rail_angle",
  "mean_velocity",
  "inertial_radius",
  "trail_time",
  "units",
  "height",
  "seconds_per_period",
  "flow_hull",
];

/** Traits that change the size of what the camera must hold. */
export const GEOMETRY_TRAITS = ["semi_axes", "actuator_radius", "inertial_radius"];

/** Traits that make a new trajectory. */
export const DATA_TRAITS = ["frames", "fields", "n_samples", "period"];

/** Snapshot of the picture traits, with the view's defaults for missing values. */
export function readScene(model) {
  return {
    semiAxes: model.get("semi_axes") || [1, 0.6], // [a_xi, a_eta], length units
    actuatorRadius: model.get("actuator_radius") || 0,
    railAngle: model.get("rail_angle"), // rad; null = orbit mode
    meanVelocity: model.get("mean_velocity") || [0, 0],
    inertialRadius: model.get("inertial_radius") || 0,
    period: model.get("period"), // simulated time
    trailTime: model.get("trail_time") || 0,
    secondsPerPeriod: model.get("seconds_per_period"), // wall clock at 1x
    units: model.get("units") || "",
    projector: !!model.get("projector"),
    flowHull: model.get("flow_hull") || {}, // fluid layer: {semi_axes, text} or {text}
  };
}

/** The trajectory traits, as buildTrajectory takes them. */
export function readData(model) {
  return {
    fields: model.get("fields"),
    nSamples: model.get("n_samples"),
    frames: model.get("frames"),
    period: model.get("period"),
  };
}
