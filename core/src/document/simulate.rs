//! Running a scenario document: compile it, run every start with every controller.

use super::compile::Compiled;
use super::result::Group;
use super::scenario::Scenario;
use super::tree::{Tree, TreeDeserializer};
use crate::error::Error;
use crate::runner::run_each;
use crate::sim::{Budget, Run};
use alloc::string::ToString;
use alloc::vec::Vec;

impl Scenario {
    /// Reads a scenario from JSON text, naming the path of the first bad field
    /// (`starts[2].heading: expected a number, got the text "north"`); text that is not
    /// JSON gets serde_json's message with its place (`expected value at line 1 column 1`),
    /// after the path to it when it is inside the document.
    pub fn from_json(text: &str) -> Result<Scenario, Error> {
        Scenario::from_tree(&Tree::from_json(text)?)
    }

    /// Reads a scenario from a JSON value (the wasm binding's JS object, as a [`Tree`]),
    /// naming the path of the first bad field, as [`Scenario::from_json`] does.
    pub fn from_tree(tree: &Tree) -> Result<Scenario, Error> {
        <Scenario as serde::Deserialize>::deserialize(TreeDeserializer(tree))
            .map_err(|e| Error::new(e.path(), e.message().to_string()))
    }
}

/// Validates `scenario` and runs every start, in order, with its (first) controller.
/// The first bad start, or a document-level error, is the `Err`.
pub fn simulate(scenario: &Scenario) -> Result<Vec<Run>, Error> {
    let compiled = scenario.compile()?;
    compiled.poses()?;
    let mut groups = run_groups(&compiled)?;
    groups.swap_remove(0).runs.into_iter().collect()
}

/// Validates `scenario` and runs every start with every controller it lists (compare
/// mode); a scenario with one `controller` gives one group.
///
/// A document-level error (limits, task, sim, controllers, the start count) rejects the
/// whole request. A bad start does not: its entry in each group is its own error, and
/// every valid start still runs (see [`Group::errors`]).
pub fn simulate_groups(scenario: &Scenario) -> Result<Vec<Group>, Error> {
    run_groups(&scenario.compile()?)
}

/// Every controller's runs of a compiled scenario, the work of all of them spent from one
/// budget (`compiled.options.budget`): the budget error when it runs out.
pub fn run_groups(compiled: &Compiled) -> Result<Vec<Group>, Error> {
    run_groups_within(compiled, &Budget::new(compiled.options.budget))
}

/// [`run_groups`] spending from `budget`.
fn run_groups_within(compiled: &Compiled, budget: &Budget) -> Result<Vec<Group>, Error> {
    // All the controllers together, before any of them starts.
    let starts = compiled.starts.iter().filter(|s| s.is_ok()).count() as f64;
    budget.afford(compiled.scenes.iter().map(|(_, scene)| scene.least_evaluations() * starts).sum())?;
    compiled
        .scenes
        .iter()
        .map(|(label, scene)| {
            let runs = run_each(scene, &compiled.starts, &compiled.options, budget)?;
            Ok(Group { label: label.clone(), controller: scene.controller().name(), runs })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compared_fixed_step_controllers_that_cannot_fit_together_are_refused_before_any_runs() {
        // Found by a review: two RK4 controllers on an endless line, each 14.4 M of the 25 M
        // evaluations: the first ran for two seconds before the second was refused.
        let doc: Scenario = serde_json::from_str(
            r#"{ "task": { "type": "path", "path": { "type": "line" }, "speed": 0.2 },
                 "controllers": [ { "type": "astolfi" }, { "type": "astolfi", "label": "again" } ],
                 "starts": [ { "x": -1, "y": 0.5, "heading": 0 }, { "x": -1, "y": -0.5, "heading": 0 },
                             { "x": -2, "y": 0.5, "heading": 0 }, { "x": -2, "y": -0.5, "heading": 0 } ],
                 "sim": { "dt": 0.001, "duration": 3600, "integrator": "rk4", "record_every": 20 } }"#,
        )
        .unwrap();
        let compiled = doc.compile().unwrap();
        let budget = Budget::new(Budget::DEFAULT_LIMIT);
        let e = run_groups_within(&compiled, &budget).unwrap_err();
        assert_eq!(e.field, "sim", "{e:?}");
        assert_eq!(budget.used(), 0, "work done before the refusal");
    }
}
