//! Loading a glTF file into [`GltfScene`]: read with a cap, split, parse, validate, resolve buffers, check every
//! accessor and buffer view, decode the images base-colour textures use, and convert textures, meshes,
//! materials, cameras, lights, nodes, animations and scenes. All of it happens before anything is spawned, so a
//! file that fails leaves the world untouched.

use std::path::{Path, PathBuf};

use gltf::json::Root;
use gltf::json::validation::{Checked, Validate};

use crate::animation::{self, AnimationDesc};
use crate::budget::{DEFAULT_MEMORY_BUDGET, MemoryBudget};
use crate::camera::{self, CameraDesc};
use crate::error::{GltfError, GltfWarning, Problem, WarningKind, Warnings};
use crate::image::{self, ImageDesc};
use crate::light::{self, LightDesc};
use crate::material::{self, MaterialDesc, TextureInput};
use crate::mesh::{self, MeshInput, Primitive};
use crate::node::{self, NodeDesc};
use crate::skin::{self, SkinDesc};
use crate::source::{self, BufferSource};
use crate::texture::{self, TextureDesc};
use crate::{accessor, json_shape};

/// The extensions glint implements; a file that requires any other is refused.
pub const SUPPORTED_EXTENSIONS: [&str; 2] = ["KHR_lights_punctual", "KHR_materials_unlit"];

/// How a file is loaded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LoadOptions {
    /// The most bytes the file may make glint allocate: its own bytes, external buffers, decoded base64 and
    /// everything read from accessors.
    pub memory_budget: u64,
}

impl Default for LoadOptions {
    fn default() -> Self {
        Self {
            memory_budget: DEFAULT_MEMORY_BUDGET,
        }
    }
}

/// One scene of the file.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneDesc {
    /// The name in the file.
    pub name: Option<String>,
    /// Its root nodes (checked: each exists, has no parent, appears once).
    pub roots: Vec<usize>,
}

/// A glTF file, loaded and converted to glint's terms, ready to spawn (any number of times, into any world).
#[derive(Debug, Clone)]
pub struct GltfScene {
    pub(crate) path: PathBuf,
    pub(crate) nodes: Vec<NodeDesc>,
    pub(crate) meshes: Vec<MeshEntry>,
    pub(crate) materials: Vec<MaterialDesc>,
    pub(crate) images: Vec<ImageDesc>,
    pub(crate) textures: Vec<TextureDesc>,
    pub(crate) cameras: Vec<Option<CameraDesc>>,
    pub(crate) lights: Vec<Option<LightDesc>>,
    pub(crate) skins: Vec<SkinDesc>,
    pub(crate) animations: Vec<AnimationDesc>,
    pub(crate) scenes: Vec<SceneDesc>,
    pub(crate) default_scene: Option<usize>,
    pub(crate) warnings: Vec<GltfWarning>,
    pub(crate) counts: FileCounts,
}

/// A glTF mesh: its name and drawable primitives.
#[derive(Debug, Clone)]
pub(crate) struct MeshEntry {
    pub name: Option<String>,
    pub primitives: Vec<Primitive>,
    /// Primitives in the file, drawable or not.
    pub declared: usize,
    /// Its default morph-target weights, one per target (empty: no morph targets).
    pub weights: Vec<f64>,
}

/// How many of each thing the file declares, drawn or not (for `glint inspect`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct FileCounts {
    /// Skins.
    pub skins: usize,
    /// Textures (those a material uses as its base colour are drawn).
    pub textures: usize,
    /// Samplers.
    pub samplers: usize,
    /// Images.
    pub images: usize,
    /// Images decoded: those a base-colour texture uses and that could be read.
    pub images_decoded: usize,
    /// Accessors.
    pub accessors: usize,
    /// Buffers.
    pub buffers: usize,
}

impl GltfScene {
    /// Loads a .gltf or .glb file with the default options.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, GltfError> {
        Self::load_with(path, LoadOptions::default())
    }

    /// Loads a .gltf or .glb file.
    pub fn load_with(path: impl AsRef<Path>, options: LoadOptions) -> Result<Self, GltfError> {
        let path = path.as_ref();
        load(path, options).map_err(|problem| GltfError {
            path: path.to_path_buf(),
            problem,
        })
    }

    /// Reads a .gltf or .glb file's bytes already in memory: `path` names it in messages and is the folder
    /// external buffers resolve against. The size cap and the memory budget apply as to a file (used by the fuzz
    /// target).
    pub fn from_bytes(bytes: Vec<u8>, path: impl AsRef<Path>, options: LoadOptions) -> Result<Self, GltfError> {
        let path = path.as_ref();
        let mut budget = MemoryBudget::new(options.memory_budget);
        source::charge_bytes(&bytes, &mut budget)
            .and_then(|()| load_bytes(bytes, path, budget))
            .map_err(|problem| GltfError {
                path: path.to_path_buf(),
                problem,
            })
    }

    /// The file this scene came from.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// What glint left out of or repaired in the file.
    pub fn warnings(&self) -> &[GltfWarning] {
        &self.warnings
    }

    /// The file's scenes.
    pub fn scenes(&self) -> &[SceneDesc] {
        &self.scenes
    }

    /// The scene spawned when none is asked for: the file's `scene`, else scene 0 (`None` when there is none).
    pub fn default_scene(&self) -> Option<usize> {
        self.default_scene
            .or(if self.scenes.is_empty() { None } else { Some(0) })
    }

    /// The file's nodes.
    pub fn nodes(&self) -> &[NodeDesc] {
        &self.nodes
    }

    /// The file's materials, converted.
    pub fn materials(&self) -> &[MaterialDesc] {
        &self.materials
    }

    /// The file's images: where each comes from and, for those a base-colour texture uses, the decoded texels
    /// (`None` where decoding failed; there is a warning for it).
    pub fn images(&self) -> &[ImageDesc] {
        &self.images
    }

    /// The file's textures: each one's image index and sampler.
    pub fn textures(&self) -> &[TextureDesc] {
        &self.textures
    }

    /// The decoded image and the sampler of glTF texture `index` (`None` where it does not exist or its image was
    /// not decoded).
    pub fn texture(&self, index: usize) -> Option<(&glint_scene::Texture, glint_scene::Sampler)> {
        let t = self.textures.get(index)?;
        let image = self.images.get(t.image?)?.texture.as_ref()?;
        Some((image, t.sampler))
    }

    /// The file's cameras (`None` where one could not be used; there is a warning for it).
    pub fn cameras(&self) -> &[Option<CameraDesc>] {
        &self.cameras
    }

    /// The file's KHR_lights_punctual lights (`None` where one could not be used).
    pub fn lights(&self) -> &[Option<LightDesc>] {
        &self.lights
    }

    /// The file's skins.
    pub fn skins(&self) -> &[SkinDesc] {
        &self.skins
    }

    /// The default morph-target weights of mesh `index` (empty where it has no morph targets).
    pub fn mesh_weights(&self, index: usize) -> &[f64] {
        self.meshes.get(index).map_or(&[], |m| m.weights.as_slice())
    }

    /// The file's animations.
    pub fn animations(&self) -> &[AnimationDesc] {
        &self.animations
    }

    /// Number of glTF meshes.
    pub fn mesh_count(&self) -> usize {
        self.meshes.len()
    }

    /// Name of mesh `index`, if it has one.
    pub fn mesh_name(&self, index: usize) -> Option<&str> {
        self.meshes.get(index).and_then(|m| m.name.as_deref())
    }

    /// The drawable primitives of mesh `index` as glint meshes, with their material indices.
    pub fn mesh_primitives(&self, index: usize) -> impl Iterator<Item = (&glint_scene::Mesh, Option<usize>)> {
        self.meshes
            .get(index)
            .into_iter()
            .flat_map(|m| m.primitives.iter().map(|p| (&p.mesh, p.material)))
    }

    /// Primitives mesh `index` declares, drawable or not.
    pub fn declared_primitives(&self, index: usize) -> usize {
        self.meshes.get(index).map_or(0, |m| m.declared)
    }

    /// Counts of what the file declares.
    pub fn counts(&self) -> FileCounts {
        self.counts
    }
}

fn load(path: &Path, options: LoadOptions) -> Result<GltfScene, Problem> {
    let mut budget = MemoryBudget::new(options.memory_budget);
    let bytes = source::read_capped(path, &mut budget)?;
    load_bytes(bytes, path, budget)
}

fn load_bytes(bytes: Vec<u8>, path: &Path, mut budget: MemoryBudget) -> Result<GltfScene, Problem> {
    let mut warnings = Warnings::default();
    let container = source::split_container(bytes, &mut warnings)?;
    // serde_json's parse holds about as much again as the text.
    budget.charge(container.json.len() as u64, "the parsed JSON")?;
    let root = Root::from_slice(&container.json).map_err(|e| Problem::Json(e.to_string()))?;
    {
        // A generic JSON value holds about twice the text; it is dropped after its checks.
        let size = 2 * container.json.len() as u64;
        budget.charge(size, "the JSON shape check")?;
        let value: gltf::json::Value =
            gltf::json::deserialize::from_slice(&container.json).map_err(|e| Problem::Json(e.to_string()))?;
        json_shape::check(&value, &mut warnings);
        budget.refund(size);
    }
    check_extensions(&root, &mut warnings)?;
    check_asset(&root, &mut warnings)?;
    validate(&root)?;
    let base = path.parent().unwrap_or(Path::new("."));
    let (buffers, placeholders) = load_buffers(&root, container.bin, base, &mut budget, &mut warnings)?;
    check_views(&root, &buffers, &placeholders, &mut warnings)?;
    check_accessors(&root, &buffers, &placeholders, &mut budget, &mut warnings)?;
    let used_images = texture::used_images(&root);
    let images = image::load(&root, &buffers, base, &used_images, &mut budget, &mut warnings);
    let textures = texture::convert(&root, &mut warnings);
    let input = MeshInput {
        root: &root,
        buffers: &buffers,
    };
    let mut meshes = Vec::with_capacity(root.meshes.len());
    for (i, m) in root.meshes.iter().enumerate() {
        meshes.push(MeshEntry {
            name: m.name.clone(),
            primitives: mesh::convert(&input, i, &mut budget, &mut warnings)?,
            declared: m.primitives.len(),
            weights: mesh::default_weights(&root, i, &mut warnings),
        });
    }
    let texture_input = TextureInput {
        textures: &textures,
        images: &images,
    };
    let materials: Vec<MaterialDesc> = root
        .materials
        .iter()
        .enumerate()
        .map(|(i, m)| material::convert(m, &format!("materials[{i}]"), &texture_input, &mut warnings))
        .collect();
    check_texture_coordinates(&meshes, &materials, &mut warnings);
    let cameras = root
        .cameras
        .iter()
        .enumerate()
        .map(|(i, c)| {
            if c.perspective.is_some() && c.orthographic.is_some() {
                warnings.push(
                    WarningKind::Data,
                    format!("cameras[{i}]"),
                    "has both perspective and orthographic: its type decides",
                );
            }
            camera::convert(c)
                .map_err(|e| {
                    warnings.push(
                        WarningKind::Repaired,
                        format!("cameras[{i}]"),
                        format!("{e}: camera left out"),
                    )
                })
                .ok()
        })
        .collect();
    let light_json = root
        .extensions
        .as_ref()
        .and_then(|e| e.khr_lights_punctual.as_ref())
        .map(|l| l.lights.as_slice())
        .unwrap_or_default();
    let lights = light_json
        .iter()
        .enumerate()
        .map(|(i, l)| {
            light::convert(l)
                .map_err(|e| {
                    warnings.push(
                        WarningKind::Repaired,
                        format!("extensions.KHR_lights_punctual.lights[{i}]"),
                        format!("{e}: light left out"),
                    )
                })
                .ok()
        })
        .collect();
    let nodes = node::convert(&root, &mut warnings)?;
    let skins = skin::convert(&root, &buffers, &mut budget, &mut warnings)?;
    check_skinned_meshes(&nodes, &meshes, &skins, &mut warnings)?;
    check_skin_roots(&root, &nodes, &skins, &mut warnings);
    let mut animations = Vec::with_capacity(root.animations.len());
    for i in 0..root.animations.len() {
        animations.push(animation::convert(&root, &buffers, i, &mut budget, &mut warnings)?);
    }
    let scenes = (0..root.scenes.len())
        .map(|i| SceneDesc {
            name: root.scenes[i].name.clone(),
            roots: node::scene_roots(&root, i, &nodes, &mut warnings),
        })
        .collect();
    let counts = FileCounts {
        skins: root.skins.len(),
        textures: root.textures.len(),
        samplers: root.samplers.len(),
        images: root.images.len(),
        images_decoded: images.iter().filter(|i| i.texture.is_some()).count(),
        accessors: root.accessors.len(),
        buffers: root.buffers.len(),
    };
    let default_scene = root.scene.map(|s| s.value());
    if default_scene.is_some_and(|s| s >= root.scenes.len()) {
        return Err(Problem::Schema(format!("scene {default_scene:?} does not exist")));
    }
    for w in &warnings.0 {
        tracing::warn!("{}: {w}", path.display());
    }
    Ok(GltfScene {
        path: path.to_path_buf(),
        nodes,
        meshes,
        materials,
        images,
        textures,
        cameras,
        lights,
        skins,
        animations,
        scenes,
        default_scene,
        warnings: warnings.0,
        counts,
    })
}

/// Every node that draws a skinned mesh with a skin: each primitive's joint indices inside the skin's joints
/// (an error naming the JOINTS_0 accessor). A skinned mesh without a skin is drawn in its rest pose, a skin on a
/// mesh without joints unskinned, each with a warning.
fn check_skinned_meshes(
    nodes: &[NodeDesc],
    meshes: &[MeshEntry],
    skins: &[SkinDesc],
    warnings: &mut Warnings,
) -> Result<(), Problem> {
    for (n, node) in nodes.iter().enumerate() {
        let Some(mesh) = node.mesh.and_then(|m| meshes.get(m)) else {
            continue;
        };
        let m = node.mesh.unwrap_or_default();
        let skinned: Vec<_> = mesh
            .primitives
            .iter()
            .filter_map(|p| p.deform.influences.as_ref().map(|i| (p.index, i)))
            .collect();
        match node.skin.and_then(|s| skins.get(s).map(|skin| (s, skin))) {
            Some((s, skin)) => {
                if skinned.is_empty() {
                    warnings.push(
                        WarningKind::Repaired,
                        format!("nodes[{n}]"),
                        format!("has skin {s} but mesh {m} has no usable JOINTS_0/WEIGHTS_0: drawn unskinned"),
                    );
                }
                for (p, influences) in skinned {
                    if usize::from(influences.max_joint) >= skin.joints.len() {
                        return Err(Problem::data(
                            format!("meshes[{m}].primitives[{p}].attributes.JOINTS_0"),
                            format!(
                                "accessors[{}] names joint {} but skins[{s}] (of nodes[{n}]) has {} joints",
                                influences.joints_accessor,
                                influences.max_joint,
                                skin.joints.len()
                            ),
                        ));
                    }
                }
            }
            None if !skinned.is_empty() => warnings.push(
                WarningKind::Repaired,
                format!("nodes[{n}]"),
                format!("mesh {m} has JOINTS_0 but the node has no skin: drawn in its rest pose"),
            ),
            None => {}
        }
    }
    Ok(())
}

/// Each skin's joints share one root node, and its `skeleton` (which glint does not need) is an ancestor of
/// every joint: otherwise a warning (the skin is used as it is).
fn check_skin_roots(root: &Root, nodes: &[NodeDesc], skins: &[SkinDesc], warnings: &mut Warnings) {
    let mut parent = vec![None; nodes.len()];
    for (i, n) in nodes.iter().enumerate() {
        for &c in &n.children {
            parent[c] = Some(i);
        }
    }
    // The forest has no cycle (node.rs cut them): every walk up ends.
    let ancestors = |mut n: usize| {
        let mut path = vec![n];
        while let Some(p) = parent[n] {
            path.push(p);
            n = p;
        }
        path
    };
    for (s, skin) in skins.iter().enumerate() {
        let at = format!("skins[{s}]");
        let tops: std::collections::BTreeSet<usize> = skin
            .joints
            .iter()
            .filter_map(|&j| ancestors(j).last().copied())
            .collect();
        if tops.len() > 1 {
            warnings.push(
                WarningKind::Data,
                &at,
                format!("its joints do not have a common root (roots {tops:?})"),
            );
        }
        if let Some(skeleton) = root.skins.get(s).and_then(|k| k.skeleton).map(|k| k.value())
            && skin.joints.iter().any(|&j| !ancestors(j).contains(&skeleton))
        {
            warnings.push(
                WarningKind::Data,
                &at,
                format!("skeleton node {skeleton} is not a common root of its joints: ignored"),
            );
        }
    }
}

fn check_extensions(root: &Root, warnings: &mut Warnings) -> Result<(), Problem> {
    if let Some(ext) = root
        .extensions_required
        .iter()
        .find(|e| !SUPPORTED_EXTENSIONS.contains(&e.as_str()))
    {
        return Err(Problem::UnsupportedExtension(ext.clone()));
    }
    for ext in &root.extensions_required {
        if !root.extensions_used.contains(ext) {
            warnings.push(
                WarningKind::Data,
                "extensionsRequired",
                format!("{ext} is required but not in extensionsUsed"),
            );
        }
    }
    for ext in root
        .extensions_used
        .iter()
        .filter(|e| !SUPPORTED_EXTENSIONS.contains(&e.as_str()))
    {
        let consequence = if ext == "KHR_texture_transform" {
            "textures are drawn without their offset, rotation and scale"
        } else {
            "ignored"
        };
        warnings.push(
            WarningKind::Unsupported,
            "extensionsUsed",
            format!("extension {ext} is not supported: {consequence}"),
        );
    }
    Ok(())
}

/// A primitive whose material has a base-colour texture but which has no TEXCOORD_0 is drawn untextured: say so.
fn check_texture_coordinates(meshes: &[MeshEntry], materials: &[MaterialDesc], warnings: &mut Warnings) {
    for (m, mesh) in meshes.iter().enumerate() {
        for p in &mesh.primitives {
            let textured = p
                .material
                .and_then(|i| materials.get(i))
                .is_some_and(|mat| mat.base_colour_texture.is_some());
            if textured && p.mesh.texture_coordinates().is_none() {
                warnings.push(
                    WarningKind::Repaired,
                    format!("meshes[{m}].primitives[{}]", p.index),
                    format!(
                        "material {} has a base-colour texture but the primitive has no TEXCOORD_0: drawn \
                         without the texture",
                        p.material.unwrap_or_default()
                    ),
                );
            }
        }
    }
}

fn check_asset(root: &Root, warnings: &mut Warnings) -> Result<(), Problem> {
    let major = |v: &str| v.split('.').next().and_then(|m| m.parse::<u32>().ok());
    let version = &root.asset.version;
    match major(version) {
        Some(2) => {}
        _ => {
            return Err(Problem::Schema(format!(
                "asset.version {version:?} is not a glTF 2.x version"
            )));
        }
    }
    let parse = |v: &str| {
        let mut it = v.split('.').map(|p| p.parse::<u32>().ok());
        Some((it.next()??, it.next()??))
    };
    if let Some(min) = &root.asset.min_version {
        match (parse(min), parse(version)) {
            (Some(m), Some(v)) if m <= v => {}
            _ => warnings.push(
                WarningKind::Data,
                "asset.minVersion",
                format!("minVersion {min:?} is not ≤ version {version:?}"),
            ),
        }
    }
    Ok(())
}

/// The gltf crate's schema validation: every index in range, every enum valid, every required value present
/// (POSITION accessors with `min` and `max`, as the specification requires).
fn validate(root: &Root) -> Result<(), Problem> {
    // gltf-json 1.4.1's primitive check indexes the accessor list with the POSITION index before it has checked
    // that index, and panics on an unresolved one: check it first.
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, primitive) in mesh.primitives.iter().enumerate() {
            let position = primitive
                .attributes
                .get(&Checked::Valid(gltf::json::mesh::Semantic::Positions));
            if let Some(a) = position.filter(|a| a.value() >= root.accessors.len()) {
                return Err(Problem::Schema(format!(
                    "meshes[{m}].primitives[{p}].attributes.POSITION: accessor {} does not exist",
                    a.value()
                )));
            }
        }
    }
    let mut errors = Vec::new();
    root.validate(root, gltf::json::Path::new, &mut |path, error| {
        let path = path().to_string();
        if errors.len() < 8 && !is_valid_gltf(&path, error) {
            errors.push(format!("{path}: {error}"));
        }
    });
    if errors.is_empty() {
        Ok(())
    } else {
        Err(Problem::Schema(errors.join("; ")))
    }
}

/// What gltf-json 1.4.1 reports as missing but glTF 2.0 allows: an accessor with neither `bufferView` nor
/// `sparse` (it is all zeros, §3.6.2.2), a texture without `source` (an extension may supply it), a primitive
/// without POSITION (it is not drawn, §3.7.2.1). And the unresolved references glint reports as warnings
/// instead (the material is drawn without its texture): a base-colour texture, a texture's source or sampler,
/// an image's buffer view.
fn is_valid_gltf(path: &str, error: gltf::json::validation::Error) -> bool {
    use gltf::json::validation::Error::{IndexOutOfBounds, Missing};
    let is = |prefix: &str, suffix: &str| {
        path.strip_prefix(prefix)
            .and_then(|rest| rest.strip_suffix(suffix))
            .is_some_and(|index| index.chars().all(|c| c.is_ascii_digit() || c == '[' || c == ']'))
    };
    let no_position = path.starts_with("meshes") && path.ends_with(".attributes[\"POSITION\"]");
    let warned = is("materials", ".pbrMetallicRoughness.baseColorTexture.index")
        || is("textures", ".source")
        || is("textures", ".sampler")
        || is("images", ".bufferView");
    (error == Missing && (is("accessors", ".bufferView") || is("textures", ".source") || no_position))
        || (error == IndexOutOfBounds && warned)
}

fn load_buffers(
    root: &Root,
    mut bin: Option<Vec<u8>>,
    base: &Path,
    budget: &mut MemoryBudget,
    warnings: &mut Warnings,
) -> Result<(Vec<Vec<u8>>, Vec<bool>), Problem> {
    let mut out = Vec::with_capacity(root.buffers.len());
    let mut placeholders = vec![false; root.buffers.len()];
    for (i, buffer) in root.buffers.iter().enumerate() {
        let uri_error = |reason: String| Problem::Uri { buffer: i, reason };
        let data = match source::resolve_uri(buffer.uri.as_deref(), base).map_err(uri_error)? {
            BufferSource::Bin => match bin.take().filter(|_| i == 0) {
                Some(bin) => bin,
                None => {
                    // A buffer with no URI and no BIN chunk for it: glTF's placeholder for data an extension
                    // supplies. It holds nothing, so any view into it is out of range.
                    warnings.push(
                        WarningKind::Unsupported,
                        format!("buffers[{i}]"),
                        "has no URI and no GLB BIN chunk for it: treated as empty",
                    );
                    out.push(Vec::new());
                    placeholders[i] = true;
                    continue;
                }
            },
            BufferSource::Data { mime, payload, base64 } => {
                if !matches!(mime, "application/octet-stream" | "application/gltf-buffer") {
                    warnings.push(
                        WarningKind::Data,
                        format!("buffers[{i}]"),
                        format!("data URI media type {mime:?} is not a buffer type"),
                    );
                }
                source::decode_data(payload, base64, budget, &format!("buffers[{i}]"))?
            }
            BufferSource::File(file) => source::read_capped(&file, budget)?,
        };
        let declared = buffer.byte_length.0;
        let actual = data.len() as u64;
        if actual < declared {
            return Err(Problem::data(
                format!("buffers[{i}]"),
                format!("byteLength {declared} but only {actual} bytes are there"),
            ));
        }
        if actual > declared.saturating_add(3) {
            warnings.push(
                WarningKind::Data,
                format!("buffers[{i}]"),
                format!("byteLength {declared} but {actual} bytes are there"),
            );
        }
        // Only the declared bytes are the buffer's; reading never goes past them.
        let mut data = data;
        data.truncate(usize::try_from(declared).unwrap_or(usize::MAX));
        out.push(data);
    }
    if bin.is_some_and(|b| !b.is_empty()) && root.buffers.first().is_none_or(|b| b.uri.is_some()) {
        warnings.push(
            WarningKind::Data,
            "GLB",
            "the BIN chunk is not used by buffer 0: ignored",
        );
    }
    Ok((out, placeholders))
}

/// Every buffer view inside its buffer (an error), strides in 4..=252 and multiples of 4 (a warning).
fn check_views(
    root: &Root,
    buffers: &[Vec<u8>],
    placeholders: &[bool],
    warnings: &mut Warnings,
) -> Result<(), Problem> {
    for (i, view) in root.buffer_views.iter().enumerate() {
        let at = format!("bufferViews[{i}]");
        if placeholders.get(view.buffer.value()).copied().unwrap_or(false) {
            continue;
        }
        let len = buffers.get(view.buffer.value()).map_or(0, Vec::len) as u64;
        let end = view.byte_offset.map_or(0, |o| o.0).checked_add(view.byte_length.0);
        if end.is_none_or(|e| e > len) {
            return Err(Problem::data(
                at,
                format!("spans past the end of buffer {} ({len} bytes)", view.buffer.value()),
            ));
        }
        if let Some(stride) = view.byte_stride {
            if stride.0 < 4 || stride.0 > 252 || stride.0 % 4 != 0 {
                warnings.push(
                    WarningKind::Data,
                    &at,
                    format!("byteStride {} is not a multiple of 4 in 4..=252", stride.0),
                );
            }
            if stride.0 as u64 > view.byte_length.0 {
                warnings.push(
                    WarningKind::Data,
                    &at,
                    format!("byteStride {} is greater than byteLength", stride.0),
                );
            }
            if view.target == Some(Checked::Valid(gltf::json::buffer::Target::ElementArrayBuffer)) {
                warnings.push(WarningKind::Data, &at, "an index buffer view has a byteStride");
            }
        }
    }
    Ok(())
}

/// Reads every accessor once (ranges are errors, used or not) and compares declared min/max with the data.
fn check_accessors(
    root: &Root,
    buffers: &[Vec<u8>],
    placeholders: &[bool],
    budget: &mut MemoryBudget,
    warnings: &mut Warnings,
) -> Result<(), Problem> {
    let in_placeholder = |view: Option<usize>| {
        view.and_then(|v| root.buffer_views.get(v))
            .is_some_and(|v| placeholders.get(v.buffer.value()).copied().unwrap_or(false))
    };
    let mut animation_inputs = std::collections::HashSet::new();
    for animation in &root.animations {
        animation_inputs.extend(animation.samplers.iter().map(|s| s.input.value()));
    }
    for (i, acc) in root.accessors.iter().enumerate() {
        let at = format!("accessors[{i}]");
        let layout = accessor::layout(acc).map_err(|e| Problem::data(&at, e))?;
        if in_placeholder(acc.buffer_view.map(|v| v.value())) {
            continue;
        }
        if acc.buffer_view.is_none() && acc.byte_offset.is_some() {
            warnings.push(WarningKind::Data, &at, "byteOffset without a bufferView");
        }
        if animation_inputs.contains(&i) && (acc.min.is_none() || acc.max.is_none()) {
            warnings.push(
                WarningKind::Data,
                &at,
                "an animation input accessor without min and max",
            );
        }
        let offset = acc.byte_offset.map_or(0, |o| o.0);
        if offset % layout.component_size as u64 != 0 {
            warnings.push(
                WarningKind::Data,
                &at,
                format!("byteOffset {offset} is not a multiple of the component size"),
            );
        }
        let values = accessor::read(root, buffers, i, budget)?;
        let bytes = values.data.len() as u64 * 8;
        if !values.normalized {
            check_bounds(acc, &values, &at, warnings);
        }
        if values.data.iter().any(|v| !v.is_finite()) {
            warnings.push(WarningKind::Data, &at, "holds NaN or infinity");
        }
        budget.refund(bytes);
    }
    Ok(())
}

fn check_bounds(acc: &gltf::json::Accessor, values: &accessor::Values, at: &str, warnings: &mut Warnings) {
    let n = values.components;
    let float = values.component_type == gltf::json::accessor::ComponentType::F32;
    let as_stored = |v: f64| if float { f64::from(v as f32) } else { v };
    for (name, declared, pick) in [
        ("min", &acc.min, f64::min as fn(f64, f64) -> f64),
        ("max", &acc.max, f64::max),
    ] {
        let Some(declared) = declared else { continue };
        let Some(list) = declared.as_array() else {
            warnings.push(WarningKind::Data, at, format!("{name} is not an array"));
            continue;
        };
        if list.len() != n {
            warnings.push(
                WarningKind::Data,
                at,
                format!("{name} has {} values for {n} components", list.len()),
            );
            continue;
        }
        for (c, d) in list.iter().enumerate() {
            let actual = values.data.iter().skip(c).step_by(n).copied().reduce(pick);
            let (Some(d), Some(actual)) = (d.as_f64(), actual) else {
                continue;
            };
            if as_stored(d) != actual {
                warnings.push(
                    WarningKind::Data,
                    at,
                    format!("declared {name} {d} of component {c} differs from the data's {actual}"),
                );
            }
        }
    }
}
