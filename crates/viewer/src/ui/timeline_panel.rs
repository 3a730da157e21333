//! The timeline: play or pause, speed, loop, the time slider (scrubbing pauses), and what animates.

use bevy_ecs::world::World;

use crate::label::label_of;
use crate::state::ViewerState;
use crate::timeline::Motions;

/// Draws the timeline.
pub fn show(ui: &mut egui::Ui, world: &mut World) {
    let motions = Motions::of(world);
    let length = motions.length();
    let mut timeline = world.resource::<ViewerState>().timeline;
    ui.horizontal(|ui| {
        let play = if timeline.playing { "Pause" } else { "Play" };
        if ui.button(play).clicked() {
            timeline.playing = !timeline.playing;
        }
        ui.checkbox(&mut timeline.looping, "Loop");
        let label = ui.label("Speed");
        ui.add(egui::Slider::new(&mut timeline.speed, 0.0..=4.0))
            .labelled_by(label.id);
        let label = ui.label("Time");
        let scrubbed = ui
            .add(egui::Slider::new(&mut timeline.time, 0.0..=length).suffix(" s"))
            .labelled_by(label.id);
        if scrubbed.dragged() || scrubbed.changed() {
            timeline.playing = false;
        }
    });
    if motions.is_empty() {
        ui.label("Nothing in this scene animates.");
    } else {
        ui.horizontal_wrapped(|ui| {
            for (entity, name, duration) in &motions.clips {
                ui.label(format!(
                    "clip “{name}” on {} ({duration:.2} s)",
                    label_of(world, *entity)
                ));
            }
            for (entity, kind) in &motions.procedural {
                ui.label(format!("{kind} on {}", label_of(world, *entity)));
            }
        });
    }
    let mut state = world.resource_mut::<ViewerState>();
    if state.timeline != timeline {
        state.timeline = timeline;
        state.redraw = true;
    }
}
