//! `glint info`: every GPU adapter this machine has, what glint relies on of each, and which one `--backend auto`
//! opens and why.

use glint::Backend;
use glint_render::{AdapterSummary, BackendChoice, adapters, choice_rule, chosen_adapter};

/// Prints the adapters of every backend glint is built with, then the one `auto` picks.
pub fn run() -> anyhow::Result<()> {
    let found: Vec<AdapterSummary> = BackendChoice::NAMED.into_iter().flat_map(adapters).collect();
    println!("GPU adapters ({}):", found.len());
    for backend in BackendChoice::NAMED {
        if !found.iter().any(|a| a.backend == backend) {
            println!("  {}: none", backend.name());
        }
    }
    for adapter in &found {
        println!("{}", describe(adapter));
    }
    let options = Backend::Auto.context_options().expect("auto opens a GPU backend");
    match chosen_adapter(&options) {
        Ok(adapter) => println!(
            "auto picks: {} ({}, {:?}): {}",
            adapter.info.name,
            adapter.backend.name(),
            adapter.info.device_type,
            choice_rule(&options)
        ),
        Err(e) => println!("auto picks: the CPU reference renderer ({e})"),
    }
    Ok(())
}

fn mib(bytes: u64) -> String {
    format!("{} MiB", bytes >> 20)
}

/// Two lines per adapter: what it is, then its limits and features.
fn describe(a: &AdapterSummary) -> String {
    let driver = [a.info.driver.as_str(), a.info.driver_info.as_str()]
        .into_iter()
        .filter(|s| !s.is_empty())
        .collect::<Vec<_>>()
        .join(", ");
    format!(
        "  {}: {} ({:?}), driver {}\n    largest storage binding {}, largest buffer {}, largest texture {} px, timestamp queries {}",
        a.backend.name(),
        a.info.name,
        a.info.device_type,
        if driver.is_empty() { "unnamed" } else { &driver },
        mib(a.max_storage_buffer_binding_size),
        mib(a.max_buffer_size),
        a.max_texture_dimension_2d,
        if a.timestamp_queries { "yes" } else { "no" },
    )
}
