//! Small widgets that edit f64 values in place — vectors, RGBA colours, angles — and report whether they changed.
//! Their ranges are left open on purpose: what is valid is the scene crate's constructors' to say, and the panels
//! show their refusal.

use glam::{DVec3, DVec4};

/// Three drag values (x, y, z, in that order) after `label`, `speed` per pixel dragged; true when one changed.
pub fn vec3_row(ui: &mut egui::Ui, label: &str, v: &mut DVec3, speed: f64) -> bool {
    ui.horizontal(|ui| {
        ui.label(label);
        let mut changed = false;
        for (c, axis) in [(&mut v.x, "x"), (&mut v.y, "y"), (&mut v.z, "z")] {
            changed |= ui
                .add(egui::DragValue::new(c).speed(speed).max_decimals(3))
                .accessible_name(format!("{label} {axis}"))
                .changed();
        }
        changed
    })
    .inner
}

/// An RGBA colour: a picker and four drag values (red, green, blue, alpha, in that order), unclamped; true when one
/// changed.
pub fn rgba_row(ui: &mut egui::Ui, label: &str, c: &mut DVec4) -> bool {
    ui.horizontal(|ui| {
        ui.label(label);
        let mut changed = false;
        let mut picked = c.as_vec4().to_array().map(|x| x.clamp(0.0, 1.0));
        if ui
            .color_edit_button_rgba_unmultiplied(&mut picked)
            .accessible_name(format!("{label} colour"))
            .changed()
        {
            *c = glam::Vec4::from_array(picked).as_dvec4();
            changed = true;
        }
        for (x, part) in [
            (&mut c.x, "red"),
            (&mut c.y, "green"),
            (&mut c.z, "blue"),
            (&mut c.w, "alpha"),
        ] {
            changed |= ui
                .add(egui::DragValue::new(x).speed(0.005).max_decimals(3))
                .accessible_name(format!("{label} {part}"))
                .changed();
        }
        changed
    })
    .inner
}

/// One labelled drag value; true when it changed.
pub fn number(ui: &mut egui::Ui, label: &str, x: &mut f64, speed: f64) -> bool {
    ui.horizontal(|ui| {
        let name = ui.label(label);
        ui.add(egui::DragValue::new(x).speed(speed))
            .labelled_by(name.id)
            .changed()
    })
    .inner
}
