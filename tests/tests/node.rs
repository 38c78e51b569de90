//! Node host for the shared wasm suite (`wasm-pack test --node tests`).
#![cfg(target_arch = "wasm32")]

use pathmanifold_tests::suite;
use wasm_bindgen_test::wasm_bindgen_test;

#[wasm_bindgen_test]
fn fig5_converges_within_limits() {
    suite::fig5_converges_within_limits();
}

#[wasm_bindgen_test]
fn fig6_tracks_v_des_and_kappa_des() {
    suite::fig6_tracks_v_des_and_kappa_des();
}

#[wasm_bindgen_test]
fn fingerprints_equal_native() {
    suite::fingerprints_equal_native();
}

#[wasm_bindgen_test]
fn bad_input_throws_named_errors() {
    suite::bad_input_throws_named_errors();
}

#[wasm_bindgen_test]
fn simulation_class_steps_to_the_same_run() {
    suite::simulation_class_steps_to_the_same_run();
}

#[wasm_bindgen_test]
fn drawing_helpers_agree_with_the_manifold() {
    suite::drawing_helpers_agree_with_the_manifold();
}

#[wasm_bindgen_test]
fn the_law_at_a_sample_gives_its_recorded_command() {
    suite::the_law_at_a_sample_gives_its_recorded_command();
}

#[wasm_bindgen_test]
fn random_scenarios_never_panic_and_stay_within_limits() {
    suite::properties();
}

#[wasm_bindgen_test]
fn planner_detours_zone_three_starts() {
    suite::planner_detours_zone_three_starts();
}

#[wasm_bindgen_test]
fn compare_mode_and_sweeps_through_the_js_api() {
    suite::compare_mode_and_sweeps_through_the_js_api();
}

#[wasm_bindgen_test]
fn a_bad_start_keeps_the_good_runs() {
    suite::a_bad_start_keeps_the_good_runs();
}

#[wasm_bindgen_test]
fn paths_leave_out_what_a_pixel_cannot_show() {
    suite::paths_leave_out_what_a_pixel_cannot_show();
}

#[wasm_bindgen_test]
fn a_runs_path_is_its_samples_in_the_paths_units() {
    suite::a_runs_path_is_its_samples_in_the_paths_units();
}

#[wasm_bindgen_test]
fn the_extent_holds_the_paths_and_the_intermediate_goals() {
    suite::the_extent_holds_the_paths_and_the_intermediate_goals();
}

#[wasm_bindgen_test]
fn the_lab_refuses_compared_controllers_that_cannot_fit_together_at_once() {
    suite::the_lab_refuses_compared_controllers_that_cannot_fit_together_at_once();
}

#[wasm_bindgen_test]
fn a_start_placed_at_a_samples_surfaces_is_that_samples_polar_error() {
    suite::a_start_placed_at_a_samples_surfaces_is_that_samples_polar_error();
}

#[wasm_bindgen_test]
fn a_click_beside_a_path_finds_its_run_in_any_group() {
    suite::a_click_beside_a_path_finds_its_run_in_any_group();
}
