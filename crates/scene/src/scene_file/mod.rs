//! Scene files: a RON description of meshes, transforms and hierarchy, materials, lights, cameras, shading modes,
//! output encoding and image size (the format is documented in `docs/scene-format.md`), read by
//! [`SceneFile::load`] and written back, exactly, by [`SceneFile::save`].

pub mod budget;
pub mod desc;
mod rotation;
mod save;

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use bevy_ecs::{entity::Entity, hierarchy::ChildOf, world::World};
use thiserror::Error;

use crate::mesh::primitives;
use crate::{
    BaseColourTexture, GlobalAmbient, Mesh, MeshError, MeshFileReader, MeshHandle, Meshes, Texture, TextureHandle,
    Textures,
};
use desc::{ImageDesc, MeshDesc, NodeDesc, SceneDesc};

/// Reads the image file a scene file's texture names (`File(path: …)`) into a texture; `DefaultPlugins` registers
/// one (PNG and JPEG, size-capped). Without this resource such scenes fail with an error that says so.
#[derive(bevy_ecs::resource::Resource, Debug, Clone, Copy)]
pub struct TextureFileReader(pub fn(&Path) -> Result<Texture, String>);

/// The embedded default scene: a sphere, a torus and a cube, one per shading mode, under a point light with
/// attenuation and a directional light.
pub const DEFAULT_SCENE: &str = include_str!("../../../../assets/scenes/default.ron");

/// What is wrong with a scene file.
#[derive(Debug, Error)]
pub enum SceneError {
    /// The file could not be read.
    #[error("{path}: cannot read: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The reason.
        source: std::io::Error,
    },
    /// The text is not a valid scene: bad syntax, an unknown or missing field, or a value out of range.
    #[error("{path}:{line}:{column}: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What is wrong, naming the field.
        message: String,
    },
    /// The file asks for more than a scene file may (see [`budget`]).
    #[error("{path}: {what} is {value}, over the limit of {limit}")]
    OverBudget {
        /// The file.
        path: PathBuf,
        /// What is counted.
        what: String,
        /// How much the file has or asks for.
        value: u64,
        /// The limit.
        limit: u64,
    },
    /// The file nests nodes deeper than [`budget::MAX_NODE_DEPTH`].
    #[error("{path}: {place}: nodes nest more than {limit} levels deep, the limit of a scene file")]
    TooDeep {
        /// The file.
        path: PathBuf,
        /// Where it was found (a line and column, or a level).
        place: String,
        /// The limit, levels.
        limit: usize,
    },
    /// A mesh the scene refers to could not be made.
    #[error("{path}: node {node}: {source}")]
    Mesh {
        /// The scene file.
        path: PathBuf,
        /// Where the node is, e.g. `nodes[1].children[0]` and its name.
        node: String,
        /// The reason.
        source: MeshError,
    },
    /// A texture the scene refers to could not be made.
    #[error("{path}: node {node}: texture: {reason}")]
    Texture {
        /// The scene file.
        path: PathBuf,
        /// Where the node is, and its name.
        node: String,
        /// What is wrong.
        reason: String,
    },
    /// The scene has no camera.
    #[error("{path}: the scene has no camera")]
    NoCamera {
        /// The scene file.
        path: PathBuf,
    },
    /// A scene file could not be written (nothing at the path was changed).
    #[error("{path}: cannot write: {source}")]
    Write {
        /// The file.
        path: PathBuf,
        /// The reason.
        source: std::io::Error,
    },
    /// The scene cannot be written as a scene file that reads back to it: a value has no exact form in the format.
    #[error("{path}: cannot be written as a scene file: {reason}")]
    NotWritable {
        /// The scene file.
        path: PathBuf,
        /// What cannot be written, naming the field.
        reason: String,
    },
}

/// A parsed scene file, ready to spawn into a world.
#[derive(Debug, Clone)]
pub struct SceneFile {
    path: PathBuf,
    desc: SceneDesc,
}

/// What spawning a scene created.
#[derive(Debug, Clone, Default)]
pub struct SpawnedScene {
    /// Camera entities, in file order.
    pub cameras: Vec<Entity>,
    /// Every entity spawned, parents before children.
    pub entities: Vec<Entity>,
}

impl SceneFile {
    /// Reads and parses a scene file.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, SceneError> {
        let path = path.as_ref();
        let io = |source| SceneError::Io {
            path: path.to_path_buf(),
            source,
        };
        budget::check_file_size(path, std::fs::metadata(path).map_err(io)?.len())?;
        let text = std::fs::read_to_string(path).map_err(io)?;
        Self::parse(&text, path)
    }

    /// The embedded default scene (its glTF paths, if any, resolve against the working directory).
    pub fn default_scene() -> Self {
        Self::parse(DEFAULT_SCENE, Path::new("assets/scenes/default.ron")).expect("the embedded scene is valid")
    }

    /// Parses scene text; `path` names it in messages and is the base for relative mesh paths.
    pub fn parse(text: &str, path: &Path) -> Result<Self, SceneError> {
        budget::check_file_size(path, text.len() as u64)?;
        let desc: SceneDesc = ron::Options::default()
            .with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
            .with_recursion_limit(budget::RON_RECURSION_LIMIT)
            .from_str(text)
            .map_err(|e| match e.code {
                ron::Error::ExceededRecursionLimit => {
                    budget::too_deep(path, format!("line {}, column {}", e.span.start.line, e.span.start.col))
                }
                code => SceneError::Parse {
                    path: path.to_path_buf(),
                    line: e.span.start.line,
                    column: e.span.start.col,
                    message: code.to_string(),
                },
            })?;
        budget::check_tree(path, &desc.nodes)?;
        let file = Self {
            path: path.to_path_buf(),
            desc,
        };
        if !file.has_camera() {
            return Err(SceneError::NoCamera {
                path: path.to_path_buf(),
            });
        }
        Ok(file)
    }

    /// The file this scene came from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The parsed description.
    pub fn desc(&self) -> &SceneDesc {
        &self.desc
    }

    /// The parsed description, for changes before spawning (image size, shading overrides).
    pub fn desc_mut(&mut self) -> &mut SceneDesc {
        &mut self.desc
    }

    fn has_camera(&self) -> bool {
        fn any(nodes: &[NodeDesc]) -> bool {
            nodes.iter().any(|n| n.camera.is_some() || any(&n.children))
        }
        any(&self.desc.nodes)
    }

    /// Spawns the scene into `world`: meshes into its [`Meshes`] store (identical descriptions share one mesh),
    /// entities with `ChildOf` for the hierarchy, the global ambient resource. Nothing is spawned if a mesh fails.
    /// `Gltf(path: …)` meshes are read by the world's [`MeshFileReader`] (glint_gltf's `GltfPlugin` registers it).
    ///
    /// Textures go into its [`Textures`] store the same way (identical images shared); `File(path: …)` images are
    /// read by the world's [`TextureFileReader`].
    pub fn spawn(&self, world: &mut World) -> Result<SpawnedScene, SceneError> {
        let mut meshes: HashMap<String, Mesh> = HashMap::new();
        let reader = world.get_resource::<MeshFileReader>().copied();
        self.build_meshes(reader, &mut meshes)?;
        let mut textures: HashMap<String, Texture> = HashMap::new();
        let texture_reader = world.get_resource::<TextureFileReader>().copied();
        self.build_textures(texture_reader, &mut textures)?;
        world.init_resource::<Meshes>();
        world.init_resource::<Textures>();
        let handles = Handles {
            meshes: {
                let mut store = world.resource_mut::<Meshes>();
                meshes.into_iter().map(|(key, mesh)| (key, store.add(mesh))).collect()
            },
            textures: {
                let mut store = world.resource_mut::<Textures>();
                textures.into_iter().map(|(key, t)| (key, store.add(t))).collect()
            },
        };
        world.insert_resource(GlobalAmbient(self.desc.global_ambient.0));
        let mut spawned = SpawnedScene::default();
        for node in &self.desc.nodes {
            self.spawn_node(world, node, None, &handles, &mut spawned);
        }
        Ok(spawned)
    }

    /// Where node `i` of `at` is, with its name, for messages.
    fn node_name(node: &NodeDesc, here: &str) -> String {
        match &node.name {
            Some(name) => format!("{here} ({name:?})"),
            None => here.to_string(),
        }
    }

    /// Calls `visit` with every node of the tree and where it is (`nodes[1].children[0]` and its name), parents
    /// first; stops at the first error.
    fn walk(
        nodes: &[NodeDesc],
        at: &str,
        visit: &mut impl FnMut(&NodeDesc, &str) -> Result<(), SceneError>,
    ) -> Result<(), SceneError> {
        for (i, node) in nodes.iter().enumerate() {
            let here = format!("{at}[{i}]");
            visit(node, &Self::node_name(node, &here))?;
            Self::walk(&node.children, &format!("{here}.children"), visit)?;
        }
        Ok(())
    }

    fn build_textures(
        &self,
        reader: Option<TextureFileReader>,
        out: &mut HashMap<String, Texture>,
    ) -> Result<(), SceneError> {
        Self::walk(&self.desc.nodes, "nodes", &mut |node, name| {
            let Some(desc) = &node.texture else { return Ok(()) };
            if let std::collections::hash_map::Entry::Vacant(slot) = out.entry(format!("{:?}", desc.image)) {
                let texture = self
                    .make_texture(&desc.image, reader)
                    .map_err(|reason| SceneError::Texture {
                        path: self.path.clone(),
                        node: name.to_string(),
                        reason,
                    })?;
                slot.insert(texture);
            }
            Ok(())
        })
    }

    fn make_texture(&self, desc: &ImageDesc, reader: Option<TextureFileReader>) -> Result<Texture, String> {
        match desc {
            ImageDesc::Checkerboard { size, squares, a, b } => {
                let rgba = |c: &(u8, u8, u8, u8)| [c.0, c.1, c.2, c.3];
                Texture::checkerboard(*size, *squares, rgba(a), rgba(b)).map_err(|e| e.to_string())
            }
            ImageDesc::File { path } => {
                let file = self.path.parent().unwrap_or(Path::new(".")).join(path);
                match reader {
                    Some(TextureFileReader(read)) => read(&file),
                    None => Err(format!(
                        "{}: no image reader is registered (DefaultPlugins includes one)",
                        file.display()
                    )),
                }
            }
        }
    }

    fn build_meshes(&self, reader: Option<MeshFileReader>, out: &mut HashMap<String, Mesh>) -> Result<(), SceneError> {
        let mut distinct: HashMap<String, u64> = HashMap::new();
        Self::walk(&self.desc.nodes, "nodes", &mut |node, _| {
            if let Some(desc) = &node.mesh {
                distinct
                    .entry(format!("{desc:?}"))
                    .or_insert(desc.vertex_count().unwrap_or(0));
            }
            Ok(())
        })?;
        budget::check_vertices(&self.path, distinct.values().sum())?;
        Self::walk(&self.desc.nodes, "nodes", &mut |node, name| {
            let Some(desc) = &node.mesh else { return Ok(()) };
            if let std::collections::hash_map::Entry::Vacant(slot) = out.entry(format!("{desc:?}")) {
                let mesh = self.make_mesh(desc, reader).map_err(|source| SceneError::Mesh {
                    path: self.path.clone(),
                    node: name.to_string(),
                    source,
                })?;
                slot.insert(mesh);
            }
            Ok(())
        })
    }

    fn make_mesh(&self, desc: &MeshDesc, reader: Option<MeshFileReader>) -> Result<Mesh, MeshError> {
        match desc {
            MeshDesc::Sphere { sectors, stacks } => primitives::uv_sphere(*sectors, *stacks),
            MeshDesc::Torus {
                major,
                minor,
                major_segments,
                minor_segments,
            } => primitives::torus(*major, *minor, *major_segments, *minor_segments),
            MeshDesc::Cube => Ok(primitives::cube()),
            MeshDesc::Plane { size, subdivisions } => primitives::plane(*size, *subdivisions),
            MeshDesc::Gltf { path } => {
                let file = self.path.parent().unwrap_or(Path::new(".")).join(path);
                match reader {
                    Some(MeshFileReader(read)) => read(&file),
                    None => Err(MeshError::File {
                        path: file,
                        reason: "no glTF reader is registered (glint_gltf::GltfPlugin adds one; DefaultPlugins \
                                 includes it)"
                            .into(),
                    }),
                }
            }
        }
    }

    fn spawn_node(
        &self,
        world: &mut World,
        node: &NodeDesc,
        parent: Option<Entity>,
        handles: &Handles,
        spawned: &mut SpawnedScene,
    ) {
        let mut entity = world.spawn(node.transform.0);
        if let Some(parent) = parent {
            entity.insert(ChildOf(parent));
        }
        if let Some(mesh) = &node.mesh {
            let material = node.material.map(|m| m.0).unwrap_or_default();
            entity.insert((handles.meshes[&format!("{mesh:?}")], material, node.shading));
            if let Some(primitive) = mesh.analytic_primitive() {
                entity.insert(primitive);
            }
            if let Some(texture) = &node.texture {
                entity.insert(BaseColourTexture {
                    texture: handles.textures[&format!("{:?}", texture.image)],
                    sampler: texture.sampler(),
                });
            }
        }
        if let Some(light) = node.light {
            entity.insert(light.0);
        }
        if let Some(camera) = node.camera {
            let (size, bg) = (self.desc.image, self.desc.background);
            let camera = camera
                .0
                .with_size(size.width, size.height)
                .and_then(|c| c.with_background(bg.0))
                .expect("image size and background were validated when parsed")
                .with_encoding(self.desc.encoding);
            entity.insert(camera);
        }
        let id = entity.id();
        if node.camera.is_some() {
            spawned.cameras.push(id);
        }
        spawned.entities.push(id);
        for child in &node.children {
            self.spawn_node(world, child, Some(id), handles, spawned);
        }
    }
}

/// The store handles of a scene's meshes and textures, by description.
struct Handles {
    meshes: HashMap<String, MeshHandle>,
    textures: HashMap<String, TextureHandle>,
}

#[cfg(test)]
mod tests;
