// The engine: what the app computes for a state, in the browser (plain ES modules, no
// dependencies). saucer_edu.core stays the reference; tests/test_engine.py checks that the
// engine agrees with it on thousands of states.

export * from "./bessel.js";
export * from "./energy.js";
export * from "./evaluate.js";
export * from "./flow_layer.js";
export * from "./gaits.js";
export * from "./kinematics.js";
export * from "./motion.js";
export * from "./optimal.js";
export * from "./pyformat.js";
export * from "./quadrature.js";
export * from "./robot.js";
export * from "./shape.js";
export * from "./state.js";
// the flow round the hull: ./flow.js (written separately)
