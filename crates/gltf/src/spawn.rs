//! Spawning a loaded file into a world: one entity per node of the scene (with `ChildOf` for the hierarchy),
//! and one child entity per drawable primitive of the node's mesh. Meshes go into the world's `Meshes` store
//! once per glTF primitive, decoded images into its `Textures` store once per image (each initialised if
//! absent); a primitive whose material has a base-colour texture and whose mesh has texture coordinates gets a
//! `BaseColourTexture` (the image's handle and the glTF texture's sampler).
//!
//! A skinned or morphed primitive also gets a `Deformable` (its rest pose, the skin's joint entities and inverse
//! bind matrices, its node's `MorphWeights`), and its node entity the `MorphWeights` (the node's `weights`, else
//! the mesh's): glint_motion's `deform_meshes` then draws it in its current pose from the first update on. A
//! skin whose joints are not all in the scene spawned is an error, found before anything is spawned.
//!
//! Why a child per primitive rather than one merged mesh: glint's `Material` and `ShadingMode` are per entity,
//! and glTF gives each primitive its own material, so a merged mesh would lose them. Node entities carry the
//! node's `Transform`, its camera, light and animation player; primitive entities carry the mesh, the material,
//! the shading mode and the base-colour texture, at the identity transform under their node.

use std::collections::HashMap;
use std::sync::Arc;

use bevy_ecs::prelude::*;
use glint_motion::animation::PlayingClip;
use glint_motion::deform::Influences;
use glint_motion::{AnimationPlayer, Deformable, MorphWeights, Repeat, RestPose, Skin};
use glint_scene::{BaseColourTexture, MeshHandle, Meshes, ShadingMode, TextureHandle, Textures, Transform};

use crate::document::GltfScene;
use crate::error::{GltfError, Problem};
use crate::material::default_material;

/// Marks an entity spawned for a glTF node.
#[derive(Component, Debug, Clone, PartialEq, Eq)]
pub struct GltfNode {
    /// The node's index in the file.
    pub index: usize,
    /// The node's name in the file.
    pub name: Option<String>,
}

/// Marks an entity spawned for a mesh primitive (a child of its node's entity).
#[derive(Component, Debug, Clone, Copy, PartialEq, Eq)]
pub struct GltfPrimitive {
    /// The glTF mesh index.
    pub mesh: usize,
    /// The primitive's index in the mesh.
    pub primitive: usize,
    /// The glTF material index (`None`: the default material).
    pub material: Option<usize>,
}

/// Which of the file's animations are played.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum AnimationChoice {
    /// All of them, together.
    #[default]
    All,
    /// None.
    None,
    /// Only these (indices into the file's animations).
    Only(Vec<usize>),
}

/// How a file is spawned.
#[derive(Debug, Clone, PartialEq)]
pub struct SpawnOptions {
    /// The scene to spawn; `None`: the file's default scene.
    pub scene: Option<usize>,
    /// Image size of every camera, pixels.
    pub image_size: (u32, u32),
    /// The shading mode of every primitive.
    pub shading: ShadingMode,
    /// Which animations play.
    pub animations: AnimationChoice,
    /// Whether animations loop or hold their last pose.
    pub repeat: Repeat,
}

impl Default for SpawnOptions {
    /// The default scene, 256×256 cameras, Phong shading, every animation looping.
    fn default() -> Self {
        Self {
            scene: None,
            image_size: (256, 256),
            shading: ShadingMode::Phong,
            animations: AnimationChoice::All,
            repeat: Repeat::Loop,
        }
    }
}

/// What spawning created.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SpawnedGltf {
    /// The scene spawned.
    pub scene: usize,
    /// The entities of the scene's root nodes.
    pub roots: Vec<Entity>,
    /// (glTF node index, entity) for every node spawned, parents before children.
    pub nodes: Vec<(usize, Entity)>,
    /// Primitive entities that draw (carry a `MeshHandle`).
    pub drawables: Vec<Entity>,
    /// Primitive entities spawned without a mesh (their MASK material cuts them away).
    pub hidden: Vec<Entity>,
    /// Entities carrying a camera, in node order.
    pub cameras: Vec<Entity>,
    /// Entities carrying a light, in node order.
    pub lights: Vec<Entity>,
    /// Entities with an `AnimationPlayer`.
    pub animated: Vec<Entity>,
    /// Meshes added to the world's `Meshes` store (one per drawable primitive of each mesh used).
    pub meshes_added: usize,
    /// Primitive entities that carry a `BaseColourTexture`.
    pub textured: Vec<Entity>,
    /// Textures added to the world's `Textures` store (one per decoded image used by a spawned primitive).
    pub textures_added: usize,
    /// Primitive entities that carry a `Deformable` (skinned or morphed).
    pub deformed: Vec<Entity>,
}

impl SpawnedGltf {
    /// The entity of glTF node `index`, if it was spawned.
    pub fn node(&self, index: usize) -> Option<Entity> {
        self.nodes.iter().find(|(i, _)| *i == index).map(|(_, e)| *e)
    }
}

impl GltfScene {
    /// Spawns scene `scene` (the default scene when `None`) with the default [`SpawnOptions`].
    pub fn spawn(&self, world: &mut World, scene: Option<usize>) -> Result<SpawnedGltf, GltfError> {
        self.spawn_with(
            world,
            &SpawnOptions {
                scene,
                ..SpawnOptions::default()
            },
        )
    }

    /// Spawns a scene of the file. Fails, spawning nothing, when the scene does not exist or the image size is
    /// invalid.
    pub fn spawn_with(&self, world: &mut World, options: &SpawnOptions) -> Result<SpawnedGltf, GltfError> {
        let fail = |problem| GltfError {
            path: self.path.clone(),
            problem,
        };
        let scene = match options.scene {
            Some(i) if i < self.scenes.len() => i,
            Some(i) => {
                return Err(fail(Problem::NoSuchScene {
                    index: i,
                    count: self.scenes.len(),
                }));
            }
            None => self.default_scene().ok_or_else(|| fail(Problem::NoScene))?,
        };
        let (width, height) = options.image_size;
        // Every camera was checked with a 1×1 image; only the size can still be wrong.
        glint_scene::Camera::perspective(1.0, 1.0, 2.0, width, height)
            .map_err(|e| fail(Problem::data("image size", e.to_string())))?;
        let order = self.spawn_order(scene);
        let rest_poses = self.rest_poses(&order).map_err(fail)?;
        world.init_resource::<Meshes>();
        world.init_resource::<Textures>();
        let mut texture_handles: HashMap<usize, TextureHandle> = HashMap::new();
        let mut handles: HashMap<(usize, usize), MeshHandle> = HashMap::new();
        let mut spawned = SpawnedGltf {
            scene,
            ..SpawnedGltf::default()
        };
        {
            let mut store = world.resource_mut::<Meshes>();
            for &(node, _) in &order {
                let Some(m) = self.nodes[node].mesh else { continue };
                for (k, p) in self
                    .meshes
                    .get(m)
                    .into_iter()
                    .flat_map(|e| e.primitives.iter().enumerate())
                {
                    handles.entry((m, k)).or_insert_with(|| {
                        spawned.meshes_added += 1;
                        store.add(p.mesh.clone())
                    });
                }
            }
        }
        let mut entities: HashMap<usize, Entity> = HashMap::new();
        let mut deformables = Vec::new();
        for &(node, parent) in &order {
            let desc = &self.nodes[node];
            let mut e = world.spawn((
                desc.transform,
                GltfNode {
                    index: node,
                    name: desc.name.clone(),
                },
            ));
            if let Some(p) = parent.and_then(|p| entities.get(&p)) {
                e.insert(ChildOf(*p));
            }
            let camera = desc.camera.and_then(|c| self.cameras.get(c).copied().flatten());
            if let Some(Ok(camera)) = camera.map(|c| c.camera(width, height)) {
                e.insert(camera);
                spawned.cameras.push(e.id());
            }
            if let Some(light) = desc.light.and_then(|l| self.lights.get(l).copied().flatten()) {
                e.insert(light.light);
                spawned.lights.push(e.id());
            }
            if let Some(m) = desc.mesh.filter(|&m| !self.mesh_weights(m).is_empty()) {
                let weights = desc.weights.clone().unwrap_or_else(|| self.mesh_weights(m).to_vec());
                e.insert(MorphWeights(weights));
            }
            let id = e.id();
            entities.insert(node, id);
            spawned.nodes.push((node, id));
            if parent.is_none() {
                spawned.roots.push(id);
            }
            if let Some(m) = desc.mesh {
                for (k, p) in self
                    .meshes
                    .get(m)
                    .into_iter()
                    .flat_map(|e| e.primitives.iter().enumerate())
                {
                    let material = p
                        .material
                        .and_then(|i| self.materials.get(i))
                        .cloned()
                        .unwrap_or_else(default_material);
                    let marker = GltfPrimitive {
                        mesh: m,
                        primitive: p.index,
                        material: p.material,
                    };
                    let mut child = world.spawn((Transform::IDENTITY, marker, ChildOf(id)));
                    if material.visible {
                        child.insert((handles[&(m, k)], material.material, options.shading));
                        spawned.drawables.push(child.id());
                        if let Some(rest) = rest_poses.get(&(node, k)) {
                            deformables.push((child.id(), node, Arc::clone(rest)));
                        }
                        let texture = material
                            .base_colour_texture
                            .filter(|_| p.mesh.texture_coordinates().is_some())
                            .and_then(|t| Some((self.textures.get(t)?.image?, self.texture(t)?)));
                        if let Some((image, (texels, sampler))) = texture {
                            let child_id = child.id();
                            let handle = *texture_handles.entry(image).or_insert_with(|| {
                                spawned.textures_added += 1;
                                world.resource_mut::<Textures>().add(texels.clone())
                            });
                            world.entity_mut(child_id).insert(BaseColourTexture {
                                texture: handle,
                                sampler,
                            });
                            spawned.textured.push(child_id);
                        }
                    } else {
                        spawned.hidden.push(child.id());
                    }
                }
            }
        }
        self.attach_deformables(world, &entities, deformables, &mut spawned);
        self.attach_animations(world, options, &entities, &mut spawned);
        Ok(spawned)
    }

    /// The rest pose of every deformed primitive of the scene's nodes, by (node, primitive position), shared
    /// between nodes that draw the same mesh the same way; and the check that every skin used has all its joints
    /// in the scene. Everything that can fail is here, before anything is spawned.
    fn rest_poses(&self, order: &[(usize, Option<usize>)]) -> Result<HashMap<(usize, usize), Arc<RestPose>>, Problem> {
        let in_scene: std::collections::HashSet<usize> = order.iter().map(|(n, _)| *n).collect();
        let mut shared: HashMap<(usize, usize, bool), Arc<RestPose>> = HashMap::new();
        let mut out = HashMap::new();
        for &(node, _) in order {
            let desc = &self.nodes[node];
            let Some(m) = desc.mesh else { continue };
            let skin = desc.skin.and_then(|s| self.skins.get(s).map(|skin| (s, skin)));
            for (k, p) in self
                .meshes
                .get(m)
                .into_iter()
                .flat_map(|e| e.primitives.iter().enumerate())
            {
                let skinned = skin.is_some() && p.deform.influences.is_some();
                if !skinned && p.deform.targets.is_empty() {
                    continue;
                }
                if let (true, Some((s, skin))) = (skinned, skin)
                    && let Some(j) = skin.joints.iter().find(|j| !in_scene.contains(j))
                {
                    return Err(Problem::data(
                        format!("skins[{s}]"),
                        format!("joint node {j} (of nodes[{node}]'s skin) is not in the scene spawned"),
                    ));
                }
                let at = format!("meshes[{m}].primitives[{}]", p.index);
                let rest = match shared.get(&(m, k, skinned)) {
                    Some(rest) => Arc::clone(rest),
                    None => {
                        let fail = |e: glint_motion::deform::DeformError| Problem::data(&at, e.to_string());
                        let mut rest = RestPose::new(p.mesh.clone(), p.deform.face_normals)
                            .with_targets(p.deform.targets.clone())
                            .map_err(fail)?;
                        if let (true, Some(i)) = (skinned, &p.deform.influences) {
                            let influences =
                                Influences::new(i.per_vertex, i.joints.clone(), i.weights.clone()).map_err(fail)?;
                            rest = rest.with_influences(influences).map_err(fail)?;
                        }
                        let rest = Arc::new(rest);
                        shared.insert((m, k, skinned), Arc::clone(&rest));
                        rest
                    }
                };
                out.insert((node, k), rest);
            }
        }
        Ok(out)
    }

    /// Gives each deformed primitive entity its `Deformable`, now that every joint entity exists.
    fn attach_deformables(
        &self,
        world: &mut World,
        entities: &HashMap<usize, Entity>,
        deformables: Vec<(Entity, usize, Arc<RestPose>)>,
        spawned: &mut SpawnedGltf,
    ) {
        for (child, node, rest) in deformables {
            let desc = &self.nodes[node];
            let skin = desc.skin.and_then(|s| self.skins.get(s)).and_then(|skin| {
                let joints = skin
                    .joints
                    .iter()
                    .map(|j| entities.get(j).copied())
                    .collect::<Option<Vec<_>>>()?;
                Skin::new(joints, Arc::clone(&skin.inverse_bind_matrices)).ok()
            });
            let weights_from = entities.get(&node).copied();
            match Deformable::new(rest, skin, weights_from) {
                Ok(deformable) => {
                    world.entity_mut(child).insert(deformable);
                    spawned.deformed.push(child);
                }
                // Checked when the file was loaded and in `rest_poses`; reported should it ever happen.
                Err(e) => tracing::warn!("{}: nodes[{node}]: {e}: drawn in its rest pose", self.path.display()),
            }
        }
    }

    /// The nodes of a scene, parents before children, each with its parent (iterative: no recursion limit).
    fn spawn_order(&self, scene: usize) -> Vec<(usize, Option<usize>)> {
        let mut order = Vec::new();
        let mut stack: Vec<(usize, Option<usize>)> =
            self.scenes[scene].roots.iter().rev().map(|&r| (r, None)).collect();
        while let Some((node, parent)) = stack.pop() {
            order.push((node, parent));
            stack.extend(self.nodes[node].children.iter().rev().map(|&c| (c, Some(node))));
        }
        order
    }

    fn attach_animations(
        &self,
        world: &mut World,
        options: &SpawnOptions,
        entities: &HashMap<usize, Entity>,
        spawned: &mut SpawnedGltf,
    ) {
        let chosen: Vec<usize> = match &options.animations {
            AnimationChoice::All => (0..self.animations.len()).collect(),
            AnimationChoice::None => Vec::new(),
            AnimationChoice::Only(list) => list.iter().copied().filter(|&i| i < self.animations.len()).collect(),
        };
        let mut players: HashMap<Entity, AnimationPlayer> = HashMap::new();
        for a in chosen {
            for (node, clip) in &self.animations[a].clips {
                if let Some(&entity) = entities.get(node) {
                    players
                        .entry(entity)
                        .or_default()
                        .clips
                        .push(PlayingClip::new(Arc::clone(clip), options.repeat));
                }
            }
        }
        for (_, entity) in &spawned.nodes {
            if let Some(player) = players.remove(entity) {
                world.entity_mut(*entity).insert(player);
                spawned.animated.push(*entity);
            }
        }
    }
}
