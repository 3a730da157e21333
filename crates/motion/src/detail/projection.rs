//! How big a drawable's bounding sphere looks from a camera, in pixels.

use glam::DVec3;
use glint_scene::{Camera, Projection};

/// The projected radius, pixels, of a sphere of `radius` (eye-space units) centred at `centre` (eye space), as
/// `camera` draws it: for a perspective camera f·r / (√(d² − r²) · cos²θ), with f = (height / 2) / tan(fov_y / 2),
/// d the centre's distance and θ its angle off the view axis (cos θ at least 0.3: the on-axis silhouette's radius
/// widened by the off-axis stretch), infinite when the camera is inside the sphere or it lies behind the camera;
/// for an orthographic one r times the larger of the pixels per unit across and down. Non-finite input gives
/// infinity (the finest detail), never a panic.
pub fn projected_radius_px(camera: &Camera, centre: DVec3, radius: f64) -> f64 {
    if !(centre.is_finite() && radius.is_finite() && radius >= 0.0) {
        return f64::INFINITY;
    }
    let (width, height) = (f64::from(camera.width()), f64::from(camera.height()));
    match camera.kind() {
        Projection::Perspective { fov_y } => {
            let f = 0.5 * height / (0.5 * fov_y).tan();
            let d2 = centre.length_squared();
            let behind = -centre.z;
            if d2 <= radius * radius || behind <= 0.0 {
                return f64::INFINITY;
            }
            let cos_theta = (behind / d2.sqrt()).max(0.3);
            f * radius / ((d2 - radius * radius).sqrt() * cos_theta * cos_theta)
        }
        Projection::Orthographic { xmag, ymag } => radius * (0.5 * width / xmag).max(0.5 * height / ymag),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_projected_radius_shrinks_with_distance_and_grows_off_axis() {
        let camera = Camera::perspective(0.8, 0.1, 100.0, 128, 128).unwrap();
        let f = 64.0 / 0.4f64.tan();
        let near = projected_radius_px(&camera, DVec3::new(0.0, 0.0, -3.0), 1.0);
        assert!((near - f / 8f64.sqrt()).abs() < 1e-9, "{near}");
        let far = projected_radius_px(&camera, DVec3::new(0.0, 0.0, -30.0), 1.0);
        assert!(far < near / 9.0);
        let aside = projected_radius_px(&camera, DVec3::new(1.0, 0.0, -3.0), 1.0);
        assert!(aside > projected_radius_px(&camera, DVec3::new(0.0, 0.0, -10f64.sqrt()), 1.0));
        assert_eq!(
            projected_radius_px(&camera, DVec3::new(0.0, 0.0, -0.5), 1.0),
            f64::INFINITY
        );
        assert_eq!(
            projected_radius_px(&camera, DVec3::new(0.0, 0.0, 5.0), 1.0),
            f64::INFINITY
        );
        assert_eq!(projected_radius_px(&camera, DVec3::NAN, 1.0), f64::INFINITY);
        let ortho = Camera::orthographic(2.0, 2.0, 0.0, 10.0, 128, 128).unwrap();
        assert_eq!(projected_radius_px(&ortho, DVec3::new(0.0, 0.0, -5.0), 1.0), 32.0);
    }
}
