//! The TypeScript types of the JS API, for the generated `pathmanifold_web.d.ts`.
//!
//! `SeriesName` is generated from core's one list of series; the document types follow
//! `docs/scenario.md` (and `docs/scenario.schema.json`).

use wasm_bindgen::prelude::*;

macro_rules! series_name {
    ($($name:ident: $unit:literal, $meaning:literal;)*) => {
        #[wasm_bindgen(typescript_custom_section)]
        const _: &str = concat!(
            "/** The name of a recorded series (see `seriesInfo()` for units and meanings). */\nexport type SeriesName = never",
            $(" | \"", stringify!($name), "\"",)*
            ";\n"
        );
    };
}
pathmanifold::with_series!(series_name);

#[wasm_bindgen(typescript_custom_section)]
const TYPES: &str = r#"
/** A pose: x, y in metres, heading in radians (counter-clockwise from +x). */
export interface Pose { x: number; y: number; heading: number }
/** One start: Cartesian (world) or polar relative to the reference at t = 0. */
export type Start = Pose | { e: number; theta: number; alpha: number };
export type PathDoc =
  | { type: "arc"; start?: Pose; curvature: number }
  | { type: "line"; start?: Pose }
  | { type: "waypoints"; points: [number, number][]; radius?: number | null };
/** The scenario document of docs/scenario.md; every block but `starts` is optional. */
export interface Scenario {
  $schema?: string;
  name?: string;
  limits?: { v_max?: number; kappa_max?: number };
  task?:
    | { type?: "posture"; goal?: Pose; intermediate_goals?: boolean }
    | { type: "trajectory"; path: PathDoc; speed: number }
    | { type: "path"; path: PathDoc; speed: number; wait_distance?: number };
  starts: Start[];
  controller?: ControllerDoc;
  controllers?: ControllerDoc[];
  actuator?:
    | { type?: "ideal" }
    | { type: "first_order"; tau_v?: number; tau_omega?: number; v0?: number; omega0?: number }
    | { type: "steering"; tau_v?: number; tau_kappa?: number; v0?: number; kappa0?: number };
  sim?: {
    integrator?: "adaptive" | "rk4"; tolerance?: number; dt?: number; duration?: number; stop_distance?: number;
    record_every?: number; zones?: boolean;
  };
}
/** A controller and its parameters; unset ones take their published defaults. */
export type ControllerDoc =
  | { type?: "kim_minor"; label?: string; k1?: number | null; k2?: number | null; radius?: number | null }
  | { type: "aicardi"; label?: string; gamma?: number; k?: number; h?: number }
  | { type: "astolfi"; label?: string; k_rho?: number; k_alpha?: number; k_beta?: number; reverse?: boolean; v_clamp?: number; omega_clamp?: number }
  | { type: "park_kuipers"; label?: string; k_phi?: number; k_delta?: number; beta?: number; lambda?: number; slowdown_radius?: number;
      deceleration_max?: number; v_linear_min?: number; v_linear_max?: number; v_angular_max?: number }
  | { type: "kanayama"; label?: string; k_x?: number; k_y?: number; k_theta?: number };
/** A run's summary (units: m, s, rad, 1/m). */
export interface Summary {
  converged: boolean; time: number | null; duration: number; final_e: number;
  max_v: number; max_abs_kappa: number; max_v_actual: number; max_abs_kappa_actual: number;
  path_length: number; circle: "I" | "II"; planned: boolean; zone: 1 | 2 | 3 | null; controller: string;
  k1: number | null; k2: number | null; radius: number; violations: { v: number; kappa: number }; rate: number | null; closing_in: boolean;
  steps: number; substeps: number; evaluations: number; forced_steps: number; integrator: "adaptive" | "rk4";
  captured_at: number | null;
}
export interface Leg {
  goal: Pose; intermediate: boolean; start_time: number; end_time: number; k1: number | null; k2: number | null;
  circle: "I" | "II"; start_error: { e: number; theta: number; alpha: number };
}
/** One robot's run; `fingerprint` is a hex 64-bit hash of every sample's bits. */
export interface Run { summary: Summary; legs: Leg[]; samples: Record<SeriesName, Float64Array>; fingerprint: string }
/** The entry of a start that was rejected (the other starts still ran). */
export interface RejectedStart { error: { field: string; message: string } }
/** In compare mode (`controllers`), `groups` holds every controller's runs; `runs` is the first's. */
export interface SimulationResult {
  runs: (Run | RejectedStart)[];
  groups?: { label: string; controller: string; runs: (Run | RejectedStart)[] }[];
  /** Messages of the rejected starts, if any. */
  errors?: string[];
}
export interface ManifoldCircles { radius: number; circles: { circle: "I" | "II"; x: number; y: number }[] }
export interface KimMinorState { k1: number; k2: number; r: number; e: number; theta: number; alpha: number; v_r: number; omega_r: number }
export interface KimMinorTerms { v: number; omega: number; z1: number; z2: number; thetaDot: number }
"#;
