//! The reference renderer's entry point: reads one camera's derived state from the world and rasterises every
//! drawable it sees.

use bevy_ecs::{component::Component, entity::Entity, world::World};
use glam::{DMat4, DVec2, DVec4};
use glint_motion::{EyeLights, ModelViews, ObjectView, ShellSide, TranslucentShells, ViewMatrices, is_translucent};
use glint_scene::mesh::normals::face_normal;
use glint_scene::{
    BaseColourTexture, Camera, EyeLight, GlobalAmbient, Material, Mesh, MeshHandle, Meshes, ShadingMode, Textures,
};

use crate::clip::{ClipVertex, clip_triangle};
use crate::raster::{FrontFace, ScreenVertex, Sides, TriangleId, fill_triangle_faces};
use crate::shading::{ExactSphere, ObjectShading};
use crate::{ReferenceError, ReferenceImage};

/// Renders what `camera` sees, as the GPU renderer's opaque pass would, in f64.
///
/// Reads the camera's `Camera`, `ViewMatrices`, `ModelViews` and `EyeLights` (so the app's systems must have run
/// since the last change), the `Meshes`, `Textures` and `GlobalAmbient` resources (default ambient if absent) and
/// each drawable's `MeshHandle`, `Material`, `ShadingMode` and `BaseColourTexture` (if any). Objects are drawn in `ModelViews` order, triangles in mesh order,
/// without blending (a material's alpha is stored, not blended). A missing component, resource or mesh is an error.
pub fn render(world: &World, camera: Entity) -> Result<ReferenceImage, ReferenceError> {
    if !world.entities().contains(camera) {
        return Err(ReferenceError::NoSuchEntity(camera));
    }
    let settings = component::<Camera>(world, camera)?;
    let projection = component::<ViewMatrices>(world, camera)?.projection;
    let objects = component::<ModelViews>(world, camera)?.views();
    let lights = &component::<EyeLights>(world, camera)?.0;
    let global_ambient = world.get_resource::<GlobalAmbient>().copied().unwrap_or_default().0;
    let meshes = world.get_resource::<Meshes>().ok_or(ReferenceError::MissingMeshes)?;
    check_finite(world, camera, objects, lights)?;
    crate::image::check_image_size(settings.width(), settings.height())?;

    let mut image = ReferenceImage::cleared(
        settings.width(),
        settings.height(),
        settings.encoding(),
        settings.background(),
    );
    // Opaque objects in ModelViews order, then the translucent shells farthest first, blended (as the GPU does).
    let shells = world
        .get::<TranslucentShells>(camera)
        .map(|s| s.0.as_slice())
        .unwrap_or_default();
    let mut pass = |index: usize, view: &ObjectView, draw: Option<ShellSide>| -> Result<(), ReferenceError> {
        let handle = *component::<MeshHandle>(world, view.entity)?;
        let mesh = meshes.get(handle).ok_or(ReferenceError::MissingMesh {
            entity: view.entity,
            mesh: handle.index(),
        })?;
        let shading = ObjectShading {
            material: component::<Material>(world, view.entity)?,
            mode: *component::<ShadingMode>(world, view.entity)?,
            exact_sphere: glint_motion::detail::draws_exact_sphere(world, view.entity).then(|| ExactSphere {
                eye_to_object: view.model_view.inverse(),
                normal_matrix: view.normal_matrix,
                projection,
            }),
            lights,
            global_ambient,
            viewer: settings.viewer(),
            texture: texture(world, view.entity, mesh)?,
        };
        let opaque = !is_translucent(shading.material);
        let (sides, blend) = match draw {
            None if !opaque => return Ok(()),
            None if shading.material.cull_back_faces() => (Sides::Front, false),
            None => (Sides::Both, false),
            Some(_) if opaque => return Ok(()),
            Some(ShellSide::Back) => (Sides::Back, true),
            Some(ShellSide::Front) => (Sides::Front, true),
        };
        let index = u32::try_from(index).unwrap_or(u32::MAX);
        draw_object(&mut image, &projection, view, index, mesh, &shading, sides, blend);
        Ok(())
    };
    for (index, view) in objects.iter().enumerate() {
        pass(index, view, None)?;
    }
    for shell in shells {
        if let Some(index) = objects.iter().position(|v| v.entity == shell.entity) {
            pass(index, &objects[index], Some(shell.side))?;
        }
    }
    Ok(image)
}

/// An error unless the camera's view, every model-view and every eye-space light is finite: NaN or infinity in a
/// transform stops at the renderer's boundary instead of becoming pixels.
pub(crate) fn check_finite(
    world: &World,
    camera: Entity,
    objects: &[ObjectView],
    lights: &[EyeLight],
) -> Result<(), ReferenceError> {
    let matrices = component::<ViewMatrices>(world, camera)?;
    if !(matrices.view.is_finite() && matrices.projection.is_finite()) {
        return Err(ReferenceError::NonFinite {
            entity: camera,
            what: "the camera's view or projection",
        });
    }
    if let Some(view) = objects
        .iter()
        .find(|v| !(v.model_view.is_finite() && v.normal_matrix.is_finite()))
    {
        return Err(ReferenceError::NonFinite {
            entity: view.entity,
            what: "the model-view",
        });
    }
    if !lights
        .iter()
        .all(|l| l.position.is_finite() && l.spot.is_none_or(|s| s.direction.is_finite()))
    {
        return Err(ReferenceError::NonFinite {
            entity: camera,
            what: "an eye-space light's position or direction",
        });
    }
    Ok(())
}

/// `entity`'s base-colour texture and sampler, if it has one: the texture must be in the world's `Textures` and
/// the mesh must have texture coordinates.
fn texture<'w>(
    world: &'w World,
    entity: Entity,
    mesh: &Mesh,
) -> Result<Option<(&'w glint_scene::Texture, glint_scene::Sampler)>, ReferenceError> {
    let Some(binding) = world.get::<BaseColourTexture>(entity) else {
        return Ok(None);
    };
    let texture = world
        .get_resource::<Textures>()
        .and_then(|t| t.get(binding.texture))
        .ok_or(ReferenceError::MissingTexture {
            entity,
            texture: binding.texture.index(),
        })?;
    if mesh.texture_coordinates().is_none() {
        return Err(ReferenceError::NoTextureCoordinates { entity });
    }
    Ok(Some((texture, binding.sampler)))
}

/// `entity`'s `T`, or the error naming what is missing.
fn component<T: Component>(world: &World, entity: Entity) -> Result<&T, ReferenceError> {
    world.get::<T>(entity).ok_or(ReferenceError::MissingComponent {
        entity,
        component: std::any::type_name::<T>(),
    })
}

/// Rasterises one object's mesh: the vertex stage once per mesh vertex, then per triangle clipping, culling,
/// coverage, depth test and shading.
#[allow(clippy::too_many_arguments)]
fn draw_object(
    image: &mut ReferenceImage,
    projection: &DMat4,
    view: &ObjectView,
    object: u32,
    mesh: &Mesh,
    shading: &ObjectShading,
    sides: Sides,
    blend: bool,
) {
    let uv = |i: usize| mesh.texture_coordinates().map_or(DVec2::ZERO, |t| t[i].as_dvec2());
    let tint = |i: usize| mesh.colours().map_or(DVec4::ONE, |c| c[i].as_dvec4());
    let vertices: Vec<ClipVertex> = mesh
        .positions()
        .iter()
        .zip(mesh.normals())
        .enumerate()
        .map(|(i, (p, n))| {
            let eye = view.model_view.transform_point3(p.as_dvec3());
            let normal = view.normal_matrix * n.as_dvec3();
            let (front, back) = (
                shading.vertex_colour(eye, normal, tint(i)),
                shading.vertex_colour(eye, -normal, tint(i)),
            );
            ClipVertex {
                clip: *projection * eye.extend(1.0),
                eye,
                normal,
                uv: uv(i),
                tint: tint(i),
                colour: front.colour,
                secondary: front.secondary,
                back_colour: back.colour,
                back_secondary: back.secondary,
            }
        })
        .collect();
    let front = if view.mirrored {
        FrontFace::Clockwise
    } else {
        FrontFace::CounterClockwise
    };
    let (width, height) = (image.width, image.height);
    for (triangle, indices) in mesh.triangles().enumerate() {
        let corners = indices.map(|i| vertices[i as usize]);
        let polygon = clip_triangle(corners);
        // The triangle's colour per side, computed on the first fragment that needs it.
        let mut flat_colours = [None, None];
        let mut flat = |front: bool| {
            *flat_colours[usize::from(front)].get_or_insert_with(|| {
                let p = indices.map(|i| mesh.positions()[i as usize]);
                let face_normal = view.normal_matrix * face_normal(p);
                shading.flat_colour(corners.map(|v| v.eye), corners.map(|v| v.tint), face_normal, front)
            })
        };
        let id = TriangleId {
            object,
            triangle: u32::try_from(triangle).unwrap_or(u32::MAX),
        };
        for fan in polygon.fan() {
            let screen = fan.map(|v| ScreenVertex::from_clip(v.clip, width, height));
            let late_depth = shading.exact_sphere.is_some();
            fill_triangle_faces(image, &screen, front, (sides, late_depth), blend, id, |fragment| {
                shading.fragment_colour(&fan, fragment, &mut flat)
            });
        }
    }
}

#[cfg(test)]
mod tests;
