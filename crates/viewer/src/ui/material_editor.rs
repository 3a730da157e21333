//! The material editor: RGBA ambient, diffuse, specular and emission, shininess on a logarithmic slider (and typed
//! exactly), the reflection model (every registered one: the built-ins and those plugins added) and its own
//! parameters, alpha and its mode, back-face culling and two-sided lighting. Every edit goes through
//! `Material::new` and its `with_*` checks; a refused one shows why.

use bevy_ecs::{entity::Entity, world::World};
use glint_scene::{AlphaMode, Material, MaterialError, SpecularModel};

use super::edit::rgba_row;
use super::inspector::{refuse, write};

/// The shininess slider's top: glTF's roughness 0 maps far below it, and the classic model's highlights stop
/// changing visibly long before.
pub const MAX_SLIDER_SHININESS: f64 = 10_000.0;

/// Draws the editor of `entity`'s material.
pub fn show(ui: &mut egui::Ui, world: &mut World, entity: Entity) {
    let Some(&material) = world.get::<Material>(entity) else {
        return;
    };
    egui::CollapsingHeader::new("Material")
        .default_open(true)
        .show(ui, |ui| {
            let (mut ambient, mut diffuse, mut specular, mut emission) = (
                material.ambient(),
                material.diffuse(),
                material.specular(),
                material.emission(),
            );
            let mut shininess = material.shininess();
            let mut model = material.specular_model();
            let mut params = material.model_params();
            let mut alpha_mode = material.alpha_mode();
            let (mut cull, mut two_sided) = (material.cull_back_faces(), material.two_sided());
            let mut changed = rgba_row(ui, "Ambient", &mut ambient);
            changed |= rgba_row(ui, "Diffuse", &mut diffuse);
            changed |= rgba_row(ui, "Specular", &mut specular);
            changed |= rgba_row(ui, "Emission", &mut emission);
            ui.horizontal(|ui| {
                let label = ui.label("Shininess");
                let mut slid = shininess.clamp(0.0, MAX_SLIDER_SHININESS);
                if ui
                    .add(egui::Slider::new(&mut slid, 0.0..=MAX_SLIDER_SHININESS).logarithmic(true))
                    .labelled_by(label.id)
                    .changed()
                {
                    shininess = slid;
                    changed = true;
                }
            });
            ui.horizontal(|ui| {
                let label = ui.label("Shininess (exact)");
                changed |= ui
                    .add(egui::DragValue::new(&mut shininess).speed(0.5))
                    .labelled_by(label.id)
                    .changed();
            });
            ui.horizontal_wrapped(|ui| {
                ui.label("Specular");
                for (m, reflection_model) in glint_scene::reflection::registered() {
                    let name = match m {
                        SpecularModel::Phong => "Phong (r·v)",
                        SpecularModel::BlinnPhong => "Blinn-Phong",
                        SpecularModel::BlinnPhongMatched => "Blinn-Phong matched",
                        _ => reflection_model.name(),
                    };
                    changed |= ui.selectable_value(&mut model, m, name).changed();
                }
            });
            ui.horizontal(|ui| {
                let label = ui
                    .label("Model params")
                    .on_hover_text("The reflection model's own parameters (what they mean is the model's)");
                for component in [&mut params.x, &mut params.y, &mut params.z, &mut params.w] {
                    changed |= ui
                        .add(egui::DragValue::new(component).speed(0.01))
                        .labelled_by(label.id)
                        .changed();
                }
            });
            ui.horizontal(|ui| {
                let label = ui.label("Alpha");
                changed |= ui
                    .add(egui::Slider::new(&mut diffuse.w, 0.0..=1.0))
                    .labelled_by(label.id)
                    .changed();
            });
            ui.horizontal(|ui| {
                ui.label("Alpha mode");
                let mut cutoff = match alpha_mode {
                    AlphaMode::Mask { cutoff } => cutoff,
                    _ => 0.5,
                };
                changed |= ui.selectable_value(&mut alpha_mode, AlphaMode::Auto, "Auto").changed();
                changed |= ui
                    .selectable_value(&mut alpha_mode, AlphaMode::Blend, "Blend")
                    .changed();
                let masked = matches!(alpha_mode, AlphaMode::Mask { .. });
                if ui.selectable_label(masked, "Mask").clicked() && !masked {
                    alpha_mode = AlphaMode::Mask { cutoff };
                    changed = true;
                }
                if masked
                    && ui
                        .add(egui::DragValue::new(&mut cutoff).speed(0.01).prefix("cut-off "))
                        .changed()
                {
                    alpha_mode = AlphaMode::Mask { cutoff };
                    changed = true;
                }
            });
            changed |= ui.checkbox(&mut cull, "Cull back faces").changed();
            changed |= ui.checkbox(&mut two_sided, "Two-sided lighting").changed();
            if changed {
                let built = Material::new(ambient, diffuse, specular, shininess, model)
                    .and_then(|m| m.with_emission(emission))
                    .and_then(|m| m.with_alpha_mode(alpha_mode))
                    .and_then(|m| m.with_model_params(params))
                    .map(|m| {
                        m.with_faces(cull, two_sided)
                            .with_tinted_emission(material.tinted_emission())
                    });
                match built {
                    Ok(m) => write(world, entity, m),
                    Err(e) => refuse(world, "material", describe(&e)),
                }
            }
        });
}

/// The constructor's reason, as the panel shows it.
fn describe(e: &MaterialError) -> String {
    format!("refused — {e}")
}
