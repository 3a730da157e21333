//! The two example reflection models, cel and Oren–Nayar. Their source is `examples/models/` — plugins written as a
//! user would write them, with `glint::prelude` and `glint::scene::reflection` only — and the facade compiles the
//! same files, so that the CLI can register them: `glint report --model Cel` and scene files naming
//! `specular_model: OrenNayar` work in `glint render`.

#[path = "../examples/models/cel.rs"]
pub mod cel;
#[path = "../examples/models/oren_nayar.rs"]
pub mod oren_nayar;

pub use cel::{Cel, CelPlugin};
pub use oren_nayar::{OrenNayar, OrenNayarPlugin};

/// Registers both example models (what the CLI does at start), returning the first refusal.
pub fn register_example_models() -> Result<(), glint_scene::ReflectionModelError> {
    glint_scene::reflection::register(Cel)?;
    glint_scene::reflection::register(OrenNayar)?;
    Ok(())
}
