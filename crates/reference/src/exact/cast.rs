//! Casting one ray per pixel through a camera's objects, and shading the hits.

use bevy_ecs::{component::Component, entity::Entity, world::World};
use glam::{DMat4, DVec3, DVec4};
use glint_motion::{EyeLights, ModelViews, ObjectView, ViewMatrices};
use glint_scene::{Camera, GlobalAmbient, Material, SurfacePoint, shade};

use super::ExactSurface;
use crate::raster::clamp_colour;
use crate::{ReferenceError, ReferenceImage};

/// The visible surface point under one pixel centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceHit {
    /// Index of the object in the camera's `ModelViews`, as [`ReferenceImage::object`] counts.
    pub object: u32,
    /// Eye-space position of the hit.
    pub position: DVec3,
    /// Unit outward eye-space normal: the object-space gradient under the model-view's normal matrix.
    pub normal: DVec3,
    /// NDC depth z/w in [0, 1), 0 at the near plane.
    pub depth: f64,
}

/// What every pixel of a camera's image sees: row-major, top row first, `width · height` entries, `None` where
/// the ray meets no front face between the clip planes.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactHits {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// The nearest visible hit per pixel.
    pub hits: Vec<Option<SurfaceHit>>,
}

impl ExactHits {
    /// The hit at pixel (x, y); `None` where uncovered or outside the image.
    pub fn at(&self, x: u32, y: u32) -> Option<&SurfaceHit> {
        if x >= self.width || y >= self.height {
            return None;
        }
        self.hits[y as usize * self.width as usize + x as usize].as_ref()
    }
}

/// `entity`'s `T`, or the error naming what is missing.
fn component<T: Component>(world: &World, entity: Entity) -> Result<&T, ReferenceError> {
    world.get::<T>(entity).ok_or(ReferenceError::MissingComponent {
        entity,
        component: std::any::type_name::<T>(),
    })
}

/// One object prepared for casting: its inverse model-view and surface.
struct Target<'a> {
    view: &'a ObjectView,
    eye_to_object: glam::DAffine3,
    surface: ExactSurface,
}

/// Casts the ray through every pixel centre of `camera` against every drawable's [`ExactSurface`].
///
/// Reads the camera's `Camera`, `ViewMatrices` and `ModelViews` (run the app's systems first) and each
/// drawable's `ExactSurface`. Every drawable must carry one: a missing `ExactSurface` is an error, as is an
/// invalid one, a singular model-view, or NaN or infinity in the camera's state.
pub fn exact_hits(world: &World, camera: Entity) -> Result<ExactHits, ReferenceError> {
    exact_hits_cast(world, camera, true)
}

/// [`exact_hits`], cast through the tiles or (`tiled` false) at every target from every pixel.
pub(crate) fn exact_hits_cast(world: &World, camera: Entity, tiled: bool) -> Result<ExactHits, ReferenceError> {
    if !world.entities().contains(camera) {
        return Err(ReferenceError::NoSuchEntity(camera));
    }
    let settings = component::<Camera>(world, camera)?;
    if settings.fov_y().is_none() {
        return Err(ReferenceError::UnsupportedCamera {
            entity: camera,
            what: "exact references cast rays from an eye point: orthographic cameras are not supported",
        });
    }
    let projection = component::<ViewMatrices>(world, camera)?.projection;
    let views = component::<ModelViews>(world, camera)?.views();
    crate::render::check_finite(world, camera, views, &component::<EyeLights>(world, camera)?.0)?;
    let mut targets = Vec::with_capacity(views.len());
    for view in views {
        let surface = *component::<ExactSurface>(world, view.entity)?;
        surface.check().map_err(|reason| ReferenceError::InvalidSurface {
            entity: view.entity,
            reason,
        })?;
        let eye_to_object = view.model_view.inverse();
        if !eye_to_object.is_finite() {
            return Err(ReferenceError::InvalidSurface {
                entity: view.entity,
                reason: "its model-view is singular (a zero scale): no surface to cast rays at".into(),
            });
        }
        targets.push(Target {
            view,
            eye_to_object,
            surface,
        });
    }
    Ok(cast(&targets, &projection, settings.width(), settings.height(), tiled))
}

/// Every pixel's nearest hit among `targets`: cast only at the pixel's tile's targets ([`Tiles`]), or, with
/// `tiled` false, at all of them (what the tiles must reproduce).
fn cast(targets: &[Target], projection: &DMat4, width: u32, height: u32, tiled: bool) -> ExactHits {
    let unproject = projection.inverse();
    let tiles = Tiles::new(targets, projection, width, height);
    let all: Vec<u32> = (0..targets.len() as u32).collect();
    let mut hits = Vec::with_capacity(width as usize * height as usize);
    let mut candidates = Vec::new();
    for y in 0..height {
        for x in 0..width {
            let direction = pixel_ray(&unproject, width, height, x, y);
            let indices = if tiled { tiles.at(x, y) } else { &all };
            candidates.clear();
            candidates.extend(indices.iter().map(|&i| (i, &targets[i as usize])));
            hits.push(nearest_hit(&candidates, projection, direction));
        }
    }
    ExactHits { width, height, hits }
}

/// Side of a screen tile, pixels.
const TILE: u32 = 16;

/// For each `TILE`-pixel square of the image, the targets whose surface can cover one of its pixels, in target
/// order (so the first object still wins ties): a pixel's ray is cast only at its tile's targets.
struct Tiles {
    columns: u32,
    lists: Vec<Vec<u32>>,
}

impl Tiles {
    fn new(targets: &[Target], projection: &DMat4, width: u32, height: u32) -> Self {
        let columns = width.div_ceil(TILE);
        let rows = height.div_ceil(TILE);
        let mut lists = vec![Vec::new(); columns as usize * rows as usize];
        for (index, target) in targets.iter().enumerate() {
            let Some((x0, y0, x1, y1)) = screen_rect(target, projection, width, height) else {
                continue;
            };
            for row in y0 / TILE..=y1 / TILE {
                for column in x0 / TILE..=x1 / TILE {
                    lists[(row * columns + column) as usize].push(index as u32);
                }
            }
        }
        Self { columns, lists }
    }

    fn at(&self, x: u32, y: u32) -> &[u32] {
        &self.lists[((y / TILE) * self.columns + x / TILE) as usize]
    }
}

/// The pixels (x0, y0, x1, y1, inclusive) whose centres the target's bounding sphere can cover, widened by a
/// pixel; the whole image where the sphere reaches the eye plane (its projection is unbounded there); `None` where
/// it lies wholly behind the eye or off the image.
fn screen_rect(target: &Target, projection: &DMat4, width: u32, height: u32) -> Option<(u32, u32, u32, u32)> {
    if width == 0 || height == 0 {
        return None;
    }
    let whole = Some((0, 0, width - 1, height - 1));
    let model_view = target.view.model_view;
    let scale = [
        model_view.matrix3.x_axis,
        model_view.matrix3.y_axis,
        model_view.matrix3.z_axis,
    ]
    .map(DVec3::length)
    .into_iter()
    .fold(0.0, f64::max);
    // The three axes' lengths bound how far the affine map moves any point of the bounding sphere.
    let radius = target.surface.bounding_radius() * scale * 3f64.sqrt();
    let centre = model_view.translation;
    if !(radius.is_finite() && centre.is_finite()) {
        return whole;
    }
    if centre.z - radius >= 0.0 {
        return None;
    }
    let (mut lo, mut hi) = (glam::DVec2::splat(f64::INFINITY), glam::DVec2::splat(f64::NEG_INFINITY));
    for corner in 0..8 {
        let offset = DVec3::new(
            if corner & 1 == 0 { -radius } else { radius },
            if corner & 2 == 0 { -radius } else { radius },
            if corner & 4 == 0 { -radius } else { radius },
        );
        let clip = *projection * (centre + offset).extend(1.0);
        if clip.w <= 0.0 {
            return whole;
        }
        let ndc = clip.truncate().truncate() / clip.w;
        lo = lo.min(ndc);
        hi = hi.max(ndc);
    }
    // NDC to pixel coordinates (y down), widened by a pixel for rounding.
    let (w, h) = (f64::from(width), f64::from(height));
    let x0 = ((lo.x + 1.0) * 0.5 * w).floor() - 1.0;
    let x1 = ((hi.x + 1.0) * 0.5 * w).ceil() + 1.0;
    let y0 = ((1.0 - hi.y) * 0.5 * h).floor() - 1.0;
    let y1 = ((1.0 - lo.y) * 0.5 * h).ceil() + 1.0;
    if x1 < 0.0 || y1 < 0.0 || x0 >= w || y0 >= h {
        return None;
    }
    let clamp = |v: f64, size: u32| v.clamp(0.0, f64::from(size - 1)) as u32;
    Some((clamp(x0, width), clamp(y0, height), clamp(x1, width), clamp(y1, height)))
}

/// The eye-space point on the near plane under the centre of pixel (x, y): the ray from the eye origin through
/// the pixel centre, with the rasteriser's viewport mapping inverted.
fn pixel_ray(unproject: &DMat4, width: u32, height: u32, x: u32, y: u32) -> DVec3 {
    let ndc_x = (f64::from(x) + 0.5) / f64::from(width) * 2.0 - 1.0;
    let ndc_y = 1.0 - (f64::from(y) + 0.5) / f64::from(height) * 2.0;
    let p = *unproject * DVec4::new(ndc_x, ndc_y, 0.0, 1.0);
    p.truncate() / p.w
}

/// The nearest front-facing hit along `direction` (eye space, from the origin) with depth in [0, 1) among
/// `targets` (each with its index in the camera's `ModelViews`, ascending); the first object wins ties, as the rasteriser's less-than test keeps the first fragment.
fn nearest_hit(targets: &[(u32, &Target)], projection: &DMat4, direction: DVec3) -> Option<SurfaceHit> {
    let mut best: Option<SurfaceHit> = None;
    for &(index, target) in targets {
        let origin = target.eye_to_object.translation;
        let object_direction = target.eye_to_object.transform_vector3(direction);
        for hit in target.surface.intersect(origin, object_direction) {
            let position = hit.t * direction;
            let clip = *projection * position.extend(1.0);
            let depth = clip.z / clip.w;
            if !(0.0..1.0).contains(&depth) || best.is_some_and(|b| depth >= b.depth) {
                continue;
            }
            let normal = (target.view.normal_matrix * hit.normal).normalize_or_zero();
            // Back faces are culled: the ray goes on to the next hit.
            if normal.dot(-position) <= 0.0 {
                continue;
            }
            best = Some(SurfaceHit {
                object: index,
                position,
                normal,
                depth,
            });
            break;
        }
    }
    best
}

/// Renders what `camera` sees of the drawables' exact surfaces, lit per pixel at the exact hit by
/// `glint_scene::shade` with the camera's `EyeLights` and the `GlobalAmbient` resource (default if absent); the
/// drawable's `ShadingMode` is ignored (this is what every mode approximates). Covered pixels store the object
/// index and triangle 0 (the surface is one patch), so [`crate::Mask`] and [`crate::compare`] work unchanged.
/// The analytic surfaces have no texture coordinates or vertex colours: a drawable's `BaseColourTexture` and its
/// mesh's colours are not applied here (the same-mesh reference, [`crate::render`], applies both).
pub fn render_exact(world: &World, camera: Entity) -> Result<ReferenceImage, ReferenceError> {
    let hits = exact_hits(world, camera)?;
    let settings = component::<Camera>(world, camera)?;
    let views = component::<ModelViews>(world, camera)?.views();
    let lights = &component::<EyeLights>(world, camera)?.0;
    let global_ambient = world.get_resource::<GlobalAmbient>().copied().unwrap_or_default().0;
    let materials = views
        .iter()
        .map(|view| component::<Material>(world, view.entity))
        .collect::<Result<Vec<_>, _>>()?;
    crate::image::check_image_size(settings.width(), settings.height())?;
    let mut image = ReferenceImage::cleared(
        settings.width(),
        settings.height(),
        settings.encoding(),
        settings.background(),
    );
    for (i, hit) in hits.hits.iter().enumerate() {
        let Some(hit) = hit else { continue };
        let material = materials[hit.object as usize];
        let point = SurfacePoint::local_viewer(hit.position, hit.normal);
        image.colour[i] = clamp_colour(shade(&point, material, lights, global_ambient));
        image.depth[i] = hit.depth;
        image.object[i] = Some(hit.object);
        image.triangle[i] = 0;
    }
    Ok(image)
}
