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
    let budget = Budget::new(compiled.options.budget);
    compiled
        .scenes
        .iter()
        .map(|(label, scene)| {
            let runs = run_each(scene, &compiled.starts, &compiled.options, &budget)?;
            Ok(Group { label: label.clone(), controller: scene.controller().name(), runs })
        })
        .collect()
}
