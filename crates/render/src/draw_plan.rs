//! What one frame draws, read from a camera's derived state: the object records in upload order and the draws —
//! opaque runs of (pipeline, mesh, texture) as instanced draws, then the translucent shells back to front.

use std::collections::HashMap;

use bevy_ecs::{entity::Entity, world::World};
use glint_motion::{ModelViews, ShellSide, TranslucentShells, is_translucent};
use glint_scene::{BaseColourTexture, Material, MeshHandle, Meshes, ShadingMode, Textures};

use crate::RenderError;
use crate::gpu_types::{ObjectData, flags};
use crate::pipelines::{Pass, PipelineKey};
use crate::variant::{Lighting, Variant};

/// One draw call: instances `first..first + count` of the object buffer, one pipeline, one mesh, one texture.
/// The key's `samples` is 1 here; the renderer sets the target's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Draw {
    /// The pipeline.
    pub key: PipelineKey,
    /// The mesh.
    pub mesh: MeshHandle,
    /// The base-colour texture, if the objects have one.
    pub texture: Option<BaseColourTexture>,
    /// First object record.
    pub first: u32,
    /// Number of consecutive records.
    pub count: u32,
}

/// What decides where an object's record goes and which draw uses it: a change here needs a new plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Placement {
    slot: u32,
    /// The opaque pipeline, or `None` for a translucent object.
    key: Option<PipelineKey>,
    mesh: MeshHandle,
    texture: Option<BaseColourTexture>,
    mirrored: bool,
    mode: ShadingMode,
    model: glint_scene::SpecularModel,
    variant: Variant,
}

/// The object records and the draws of one frame.
#[derive(Debug, Default)]
pub struct DrawPlan {
    /// Object records in upload order: opaque objects sorted by (pipeline, mesh), then translucent ones.
    pub objects: Vec<ObjectData>,
    /// The entity and mesh of each record, in the same order.
    pub sources: Vec<(Entity, MeshHandle)>,
    /// Opaque draws first, then the translucent shells farthest first.
    pub draws: Vec<Draw>,
    /// Meshes the frame uses.
    pub meshes: Vec<MeshHandle>,
    /// Textures (with their samplers) the frame uses.
    pub textures: Vec<BaseColourTexture>,
    placements: HashMap<Entity, Placement>,
    /// Number of opaque draws at the start of `draws`.
    opaque_draws: usize,
}

/// The shader variant of a drawable. Its lighting is `Either` here and the lights are all kinds; the renderer narrows
/// both per draw and frame, to what the lighting cache holds and the frame's lights are.
fn variant(d: &Drawable) -> Variant {
    Variant {
        textured: d.texture.is_some(),
        tinted: d.flags & flags::VERTEX_COLOURS != 0,
        two_sided: d.material.two_sided(),
        masked: matches!(d.material.alpha_mode(), glint_scene::AlphaMode::Mask { .. }),
        lighting: Lighting::Either,
        culled: false,
        exact_sphere: d.exact_sphere,
        deferred: false,
        lights: crate::light_kinds::LightKinds::ALL,
        unrolled: None,
    }
}

fn placement(d: &Drawable, mirrored: bool, slot: u32) -> Placement {
    let variant = variant(d);
    let key = (!is_translucent(d.material)).then_some(PipelineKey {
        mode: d.mode,
        mirrored,
        cull_back_faces: d.material.cull_back_faces(),
        pass: Pass::Opaque,
        samples: 1,
        model: d.material.specular_model(),
        variant,
    });
    Placement {
        slot,
        key,
        mesh: d.mesh,
        texture: d.texture,
        mirrored,
        mode: d.mode,
        model: d.material.specular_model(),
        variant,
    }
}

struct Drawable<'w> {
    mesh: MeshHandle,
    material: &'w Material,
    mode: ShadingMode,
    texture: Option<BaseColourTexture>,
    /// The object record's flags.
    flags: u32,
    /// Phong shading on the exact sphere (`Variant::exact_sphere`).
    exact_sphere: bool,
}

impl Drawable<'_> {
    fn record(&self, view: &glint_motion::ObjectView) -> ObjectData {
        ObjectData::new(view, self.material, self.flags)
    }
}

fn drawable<'w>(world: &'w World, entity: Entity, meshes: Option<&Meshes>) -> Result<Drawable<'w>, RenderError> {
    let error = |reason| RenderError::Drawable { entity, reason };
    let mesh = *world.get::<MeshHandle>(entity).ok_or(error("no MeshHandle"))?;
    let material = world.get::<Material>(entity).ok_or(error("no Material"))?;
    let mode = *world.get::<ShadingMode>(entity).ok_or(error("no ShadingMode"))?;
    let data = meshes
        .and_then(|m| m.get(mesh))
        .ok_or(error("its mesh is not in the Meshes store"))?;
    let texture = world.get::<BaseColourTexture>(entity).copied();
    if let Some(t) = texture {
        world
            .get_resource::<Textures>()
            .and_then(|store| store.get(t.texture))
            .ok_or(error("its base-colour texture is not in the Textures store"))?;
        if data.texture_coordinates().is_none() {
            return Err(error(
                "it has a base-colour texture but its mesh has no texture coordinates",
            ));
        }
    }
    let flags = if texture.is_some() { flags::TEXTURED } else { 0 }
        | if data.colours().is_some() {
            flags::VERTEX_COLOURS
        } else {
            0
        };
    let exact_sphere = glint_motion::detail::draws_exact_sphere(world, entity);
    Ok(Drawable {
        mesh,
        material,
        mode,
        texture,
        flags,
        exact_sphere,
    })
}

impl DrawPlan {
    /// The plan for a camera whose `ModelViews` (and `TranslucentShells`, if any) are current. Fails on a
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
            let record = d.record(view);
            let place = placement(&d, view.mirrored, 0);
            if place.key.is_some() {
                opaque.push((view.entity, place, record));
            } else {
                translucent.push((view.entity, place, record));
            }
        }
        opaque.sort_by_key(|(_, p, _)| (p.key, p.mesh, p.texture));
        let mut plan = Self::default();
        for (entity, mut place, record) in opaque.into_iter().chain(translucent) {
            place.slot = plan.objects.len() as u32;
            plan.objects.push(record);
            plan.sources.push((entity, place.mesh));
            plan.placements.insert(entity, place);
            plan.meshes.push(place.mesh);
            plan.textures.extend(place.texture);
            let Some(key) = place.key else { continue };
            match plan.draws.last_mut() {
                Some(d) if d.key == key && d.mesh == place.mesh && d.texture == place.texture => d.count += 1,
                _ => plan.draws.push(Draw {
                    key,
                    mesh: place.mesh,
                    texture: place.texture,
                    first: place.slot,
                    count: 1,
                }),
            }
        }
        plan.opaque_draws = plan.draws.len();
        plan.meshes.sort();
        plan.meshes.dedup();
        plan.textures.sort();
        plan.textures.dedup();
        plan.order_translucent(shells);
        Ok(plan)
    }

    /// Rebuilds the translucent draws (after the opaque ones) in the order of `shells`.
    fn order_translucent(&mut self, shells: Option<&TranslucentShells>) {
        self.draws.truncate(self.opaque_draws);
        for shell in shells.map(|s| s.0.as_slice()).unwrap_or_default() {
            let Some(p) = self.placements.get(&shell.entity).filter(|p| p.key.is_none()) else {
                continue;
            };
            let pass = match shell.side {
                ShellSide::Back => Pass::TranslucentBack,
                ShellSide::Front => Pass::TranslucentFront,
            };
            let key = PipelineKey {
                mode: p.mode,
                mirrored: p.mirrored,
                cull_back_faces: true,
                pass,
                samples: 1,
                model: p.model,
                variant: p.variant,
            };
            self.draws.push(Draw {
                key,
                mesh: p.mesh,
                texture: p.texture,
                first: p.slot,
                count: 1,
            });
        }
    }

    /// Brings the plan up to date with the entries of `views` listed in `changed`, in place: their records are
    /// rewritten and the translucent order redone. Returns the slots rewritten, or `None` when a change moves an
    /// object to another draw (another mesh, texture, mode, winding, culling or translucency) or an entry is unknown: then
    /// a new plan is needed.
    pub fn update(
        &mut self,
        world: &World,
        views: &ModelViews,
        changed: &[usize],
        shells: Option<&TranslucentShells>,
    ) -> Result<Option<Vec<u32>>, RenderError> {
        let meshes = world.get_resource::<Meshes>();
        let mut slots = Vec::with_capacity(changed.len());
        for &index in changed {
            let Some(view) = views.views().get(index) else {
                return Ok(None);
            };
            if !(view.model_view.is_finite() && view.normal_matrix.is_finite()) {
                return Err(RenderError::NonFinite {
                    entity: view.entity,
                    what: "the model-view",
                });
            }
            let d = drawable(world, view.entity, meshes)?;
            let Some(old) = self.placements.get(&view.entity).copied() else {
                return Ok(None);
            };
            if placement(&d, view.mirrored, old.slot) != old {
                return Ok(None);
            }
            self.objects[old.slot as usize] = d.record(view);
            slots.push(old.slot);
        }
        self.order_translucent(shells);
        Ok(Some(slots))
    }
}
