//! What one frame draws, read from a camera's derived state: the object records in upload order and the draws —
//! opaque runs of (pipeline, mesh) as instanced draws, then the translucent shells back to front.

use bevy_ecs::{entity::Entity, world::World};
use glint_motion::{ModelViews, ShellSide, TranslucentShells, is_translucent};
use glint_scene::{Material, MeshHandle, Meshes, ShadingMode};

use crate::RenderError;
use crate::gpu_types::ObjectData;
use crate::pipelines::{Pass, PipelineKey};

/// One draw call: instances `first..first + count` of the object buffer, one pipeline, one mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Draw {
    /// The pipeline.
    pub key: PipelineKey,
    /// The mesh.
    pub mesh: MeshHandle,
    /// First object record.
    pub first: u32,
    /// Number of consecutive records.
    pub count: u32,
}

/// The object records and the draws of one frame.
#[derive(Debug, Default)]
pub struct DrawPlan {
    /// Object records in upload order: opaque objects sorted by (pipeline, mesh), then translucent ones.
    pub objects: Vec<ObjectData>,
    /// Opaque draws first, then the translucent shells farthest first.
    pub draws: Vec<Draw>,
    /// Meshes the frame uses.
    pub meshes: Vec<MeshHandle>,
}

struct Drawable<'w> {
    entity: Entity,
    mesh: MeshHandle,
    material: &'w Material,
    mode: ShadingMode,
}

fn drawable<'w>(world: &'w World, entity: Entity, meshes: Option<&Meshes>) -> Result<Drawable<'w>, RenderError> {
    let error = |reason| RenderError::Drawable { entity, reason };
    let mesh = *world.get::<MeshHandle>(entity).ok_or(error("no MeshHandle"))?;
    let material = world.get::<Material>(entity).ok_or(error("no Material"))?;
    let mode = *world.get::<ShadingMode>(entity).ok_or(error("no ShadingMode"))?;
    meshes
        .and_then(|m| m.get(mesh))
        .ok_or(error("its mesh is not in the Meshes store"))?;
    Ok(Drawable {
        entity,
        mesh,
        material,
        mode,
    })
}

impl DrawPlan {
    /// The plan for `camera`, whose `ModelViews` (and `TranslucentShells`, if any) are current. Fails on a
    /// drawable without its components or mesh, or with a non-finite model-view.
    pub fn new(world: &World, views: &ModelViews, shells: Option<&TranslucentShells>) -> Result<Self, RenderError> {
        let meshes = world.get_resource::<Meshes>();
        let mut opaque = Vec::with_capacity(views.views().len());
        let mut translucent = Vec::new();
        for view in views.views() {
            if !(view.model_view.is_finite() && view.normal_matrix.is_finite()) {
                return Err(RenderError::NonFinite {
                    entity: view.entity,
                    what: "the model-view",
                });
            }
            let d = drawable(world, view.entity, meshes)?;
            let record = ObjectData::new(view, d.material);
            if is_translucent(d.material) {
                translucent.push((d, record, view.mirrored));
            } else {
                let key = PipelineKey {
                    mode: d.mode,
                    mirrored: view.mirrored,
                    cull_back_faces: d.material.cull_back_faces(),
                    pass: Pass::Opaque,
                };
                opaque.push((key, d.mesh, record));
            }
        }
        opaque.sort_by_key(|(key, mesh, _)| (*key, *mesh));
        let mut plan = Self::default();
        for (key, mesh, record) in opaque {
            let first = plan.objects.len() as u32;
            plan.objects.push(record);
            match plan.draws.last_mut() {
                Some(d) if d.key == key && d.mesh == mesh => d.count += 1,
                _ => plan.draws.push(Draw {
                    key,
                    mesh,
                    first,
                    count: 1,
                }),
            }
        }
        let base = plan.objects.len() as u32;
        plan.objects.extend(translucent.iter().map(|(_, record, _)| *record));
        for shell in shells.map(|s| s.0.as_slice()).unwrap_or_default() {
            let Some(k) = translucent.iter().position(|(d, _, _)| d.entity == shell.entity) else {
                continue;
            };
            let (d, _, mirrored) = &translucent[k];
            let pass = match shell.side {
                ShellSide::Back => Pass::TranslucentBack,
                ShellSide::Front => Pass::TranslucentFront,
            };
            let key = PipelineKey {
                mode: d.mode,
                mirrored: *mirrored,
                cull_back_faces: true,
                pass,
            };
            plan.draws.push(Draw {
                key,
                mesh: d.mesh,
                first: base + k as u32,
                count: 1,
            });
        }
        plan.meshes = plan.draws.iter().map(|d| d.mesh).collect();
        plan.meshes.sort();
        plan.meshes.dedup();
        Ok(plan)
    }
}
