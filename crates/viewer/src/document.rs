//! The opened file: a RON scene or a glTF model spawned into the world. It can be saved (a RON scene, with the
//! viewer's edits captured from the world), is watched for changes on disk and reloaded — a broken edit keeps the
//! last good scene and shows the error with its file:line:column — and another file can be opened by dropping it
//! on the window (or typing its path into the file menu, `ui::file_menu`).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

use bevy_ecs::{entity::Entity, hierarchy::ChildOf, resource::Resource, world::World};
use glam::DVec3;
use glint_scene::{Camera, GlobalAmbient, Light, SceneFile};
use thiserror::Error;

use crate::file_watch::{FileWatch, WakeViewer};
use crate::label::{NodeLabel, label_scene_file};
use crate::state::ViewerState;

/// How often the opened file's modification time is checked where notify cannot watch it.
pub const WATCH_INTERVAL: Duration = Duration::from_millis(250);

/// What went wrong opening, reloading or saving a file.
#[derive(Debug, Error)]
pub enum DocumentError {
    /// A RON scene file could not be read, parsed, spawned or written (the message names file:line:column).
    #[error(transparent)]
    Scene(#[from] glint_scene::SceneError),
    /// A glTF file could not be read or spawned.
    #[error(transparent)]
    Gltf(#[from] glint_gltf::GltfError),
    /// A camera could not be made for a glTF file without one.
    #[error("{path}: {reason}")]
    Other {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// Only RON scenes can be saved.
    #[error("{0}: only a RON scene (.ron) can be saved; this document is a glTF model")]
    NotSavable(PathBuf),
}

/// What kind of file is open.
#[derive(Debug, Clone)]
enum Source {
    /// A RON scene file as last loaded (the last good one).
    Ron(Box<SceneFile>),
    /// A glTF model.
    Gltf,
}

/// The opened file, as a resource: where it is, what it spawned, when it was last seen changed.
#[derive(Resource, Debug)]
pub struct Document {
    path: PathBuf,
    source: Source,
    /// What the file spawned, parents first (for a RON scene: in the order of its nodes, depth first).
    entities: Vec<Entity>,
    modified: Option<SystemTime>,
    last_check: Option<Instant>,
    /// The last reload's error, if it failed (the scene shown is the last good one).
    pub error: Option<String>,
    /// The scene is built into the program (the default scene): not watched, and saved under `out/`.
    embedded: bool,
    /// The watch on the file (made at the first look); `Err` when notify could not watch it, and then the file's
    /// modification time is polled every [`WATCH_INTERVAL`] instead.
    watch: Option<Result<FileWatch, String>>,
}

/// Where an embedded scene is saved.
pub const EMBEDDED_SAVE_DIR: &str = "out";

/// Whether a path names a glTF model (by extension).
pub fn is_gltf(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("gltf") || e.eq_ignore_ascii_case("glb"))
}

fn modified(path: &Path) -> Option<SystemTime> {
    std::fs::metadata(path).and_then(|m| m.modified()).ok()
}

impl Document {
    /// The document of `file`, which spawned `entities` (its `SpawnedScene::entities`); labels them with the
    /// nodes' names.
    pub fn scene_file(world: &mut World, file: SceneFile, entities: Vec<Entity>) -> Self {
        label_scene_file(world, &file, &entities);
        Self {
            path: file.path().to_path_buf(),
            modified: modified(file.path()),
            source: Source::Ron(Box::new(file)),
            entities,
            last_check: None,
            error: None,
            embedded: false,
            watch: None,
        }
    }

    /// The document of a scene built into the program (the default scene), which spawned `entities`: it is not
    /// watched (its path names no file of the user's), and "Save" writes it to `out/<its file name>`.
    pub fn embedded(world: &mut World, file: SceneFile, entities: Vec<Entity>) -> Self {
        Self {
            modified: None,
            embedded: true,
            ..Self::scene_file(world, file, entities)
        }
    }

    /// Whether "Save" can write it: a RON scene (not a glTF model).
    pub fn is_savable(&self) -> bool {
        matches!(self.source, Source::Ron(_))
    }

    /// Whether the scene is built into the program (see [`Document::embedded`]).
    pub fn is_embedded(&self) -> bool {
        self.embedded
    }

    /// The file's path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The scene as it is now in the world, as a scene file: the file's nodes with the transforms, materials,
    /// shading modes, lights and cameras the world holds (a node moved under another parent in the viewer is
    /// written under its file parent, where it is in the world), and the global ambient, encoding and background.
    /// `None` for a glTF document.
    pub fn capture(&self, world: &World) -> Option<SceneFile> {
        let Source::Ron(file) = &self.source else { return None };
        let mut file = (**file).clone();
        let mut entities = self.entities.iter().copied();
        let desc = file.desc_mut();
        crate::scene_capture::capture_nodes(world, &mut desc.nodes, None, &mut entities);
        if let Some(ambient) = world.get_resource::<GlobalAmbient>() {
            desc.global_ambient.0 = ambient.0;
        }
        let camera = self.entities.iter().find_map(|&e| world.get::<Camera>(e));
        if let Some(camera) = camera {
            desc.encoding = camera.encoding();
            desc.background.0 = camera.background();
        }
        Some(file)
    }
}

/// Saves the world's scene as the document's RON file at `path` (the document's own path for `None`); the
/// document then refers to that file and the scene counts as unedited.
pub fn save(world: &mut World, path: Option<&Path>) -> Result<PathBuf, DocumentError> {
    let Some(document) = world.get_resource::<Document>() else {
        return Err(DocumentError::Other {
            path: path.map(Path::to_path_buf).unwrap_or_default(),
            reason: "no scene file is open (the app built its scene itself)".into(),
        });
    };
    let Some(captured) = document.capture(world) else {
        return Err(DocumentError::NotSavable(document.path.clone()));
    };
    let target = match path {
        Some(path) => path.to_path_buf(),
        None if document.embedded => {
            let name = document
                .path
                .file_name()
                .map_or_else(|| "scene.ron".into(), |n| n.to_os_string());
            let dir = Path::new(EMBEDDED_SAVE_DIR);
            std::fs::create_dir_all(dir).map_err(|e| DocumentError::Other {
                path: dir.to_path_buf(),
                reason: format!("cannot create the folder: {e}"),
            })?;
            dir.join(name)
        }
        None => document.path.clone(),
    };
    let text = captured.to_ron()?;
    let reread = SceneFile::parse(&text, &target)?;
    reread.save(&target)?;
    let mut document = world.resource_mut::<Document>();
    document.path = target.clone();
    document.modified = modified(&target);
    document.source = Source::Ron(Box::new(reread));
    document.embedded = false;
    if let Some(mut state) = world.get_resource_mut::<ViewerState>() {
        state.edited = false;
    }
    Ok(target)
}

/// Opens `path` (a RON scene or a glTF model) in place of the open document (or, without one, of every entity
/// with a transform): on failure nothing changes.
pub fn open(world: &mut World, path: &Path) -> Result<(), DocumentError> {
    let (source, entities) = load(world, path)?;
    let old: Vec<Entity> = match world.get_resource::<Document>() {
        Some(d) => d.entities.clone(),
        None => Vec::new(),
    };
    despawn_all(world, &old);
    let document = match source {
        Source::Ron(file) => Document::scene_file(world, *file, entities),
        Source::Gltf => Document {
            path: path.to_path_buf(),
            source: Source::Gltf,
            modified: modified(path),
            entities,
            last_check: None,
            error: None,
            embedded: false,
            watch: None,
        },
    };
    world.insert_resource(document);
    let orbit = {
        let mut state = world.get_resource_or_init::<ViewerState>();
        state.selection = None;
        state.camera = None;
        state.homes.clear();
        state.edited = false;
        state.redraw = true;
        state.orbit
    };
    restore_view(world, orbit);
    Ok(())
}

/// Keeps the user's view over a reload: the new camera takes the old orbit.
fn restore_view(world: &mut World, orbit: Option<crate::orbit::Orbit>) {
    let Some(camera) = crate::state::viewport_camera(world) else {
        return;
    };
    if let Some(orbit) = orbit {
        crate::orbit::apply_orbit(world, camera, &orbit);
        world.resource_mut::<ViewerState>().orbit = Some(orbit);
    }
}

fn despawn_all(world: &mut World, entities: &[Entity]) {
    for &e in entities.iter().rev() {
        if let Ok(entity) = world.get_entity_mut(e) {
            entity.despawn();
        }
    }
}

/// Reads and spawns `path`; spawns nothing on failure.
fn load(world: &mut World, path: &Path) -> Result<(Source, Vec<Entity>), DocumentError> {
    if !is_gltf(path) {
        let file = SceneFile::load(path)?;
        let spawned = file.spawn(world)?;
        return Ok((Source::Ron(Box::new(file)), spawned.entities));
    }
    let scene = glint_gltf::GltfScene::load(path)?;
    let options = glint_gltf::SpawnOptions {
        image_size: (640, 480),
        ..glint_gltf::SpawnOptions::default()
    };
    let spawned = scene.spawn_with(world, &options)?;
    let mut entities: Vec<Entity> = spawned.nodes.iter().map(|&(_, e)| e).collect();
    for &(index, entity) in &spawned.nodes {
        if let Some(name) = scene.nodes().get(index).and_then(|n| n.name.clone()) {
            world.entity_mut(entity).insert(NodeLabel(name));
        }
    }
    let camera = match spawned.cameras.first() {
        Some(&c) => c,
        None => {
            let bounds = scene.bounds(spawned.scene).unwrap_or(glint_gltf::Bounds {
                min: DVec3::splat(-1.0),
                max: DVec3::ONE,
            });
            let (camera, pose) = glint_gltf::framing_camera(&bounds, 640, 480).map_err(|e| DocumentError::Other {
                path: path.to_path_buf(),
                reason: e.to_string(),
            })?;
            let c = world.spawn((camera, pose, NodeLabel("Framing camera".into()))).id();
            entities.push(c);
            c
        }
    };
    if spawned.lights.is_empty() {
        let light = Light::directional(DVec3::new(-0.3, 0.5, 1.0)).map_err(|e| DocumentError::Other {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })?;
        let l = world
            .spawn((light, ChildOf(camera), NodeLabel("Headlight".into())))
            .id();
        entities.push(l);
    }
    Ok((Source::Gltf, entities))
}

/// Checks the open file for a change on disk and reloads it: a broken file keeps the scene shown and puts the
/// error (file:line:column) in the document and the viewer's message. The first call starts watching the file
/// with notify (waking the viewer through its [`WakeViewer`] on a change); where that fails, the modification time
/// is polled every [`WATCH_INTERVAL`]. Returns whether the world changed or a new error is to be shown.
pub fn watch_document(world: &mut World) -> bool {
    let wake = world.get_resource::<WakeViewer>().cloned();
    let Some(mut document) = world.get_resource_mut::<Document>() else {
        return false;
    };
    if document.embedded {
        return false;
    }
    if document.watch.is_none() {
        let watch = FileWatch::new(&document.path, wake).map_err(|e| e.to_string());
        if let Err(e) = &watch {
            tracing::warn!(
                "{}: cannot watch the file ({e}); polling it instead",
                document.path.display()
            );
        }
        document.watch = Some(watch);
        return false;
    }
    let now = Instant::now();
    match &document.watch {
        Some(Ok(watch)) => {
            if !watch.take_changed() {
                return false;
            }
        }
        _ => {
            if document
                .last_check
                .is_some_and(|t| now.duration_since(t) < WATCH_INTERVAL)
            {
                return false;
            }
            document.last_check = Some(now);
        }
    }
    let seen = modified(&document.path);
    if seen.is_none() || seen == document.modified {
        return false;
    }
    document.modified = seen;
    let path = document.path.clone();
    reload(world, &path)
}

impl Document {
    /// Whether notify watches the file (no polling needed).
    pub fn is_watched(&self) -> bool {
        self.embedded || matches!(self.watch, Some(Ok(_)))
    }
}

/// Reloads `path` as the document; on failure keeps the scene and records the error. Returns true either way.
pub fn reload(world: &mut World, path: &Path) -> bool {
    let modified_at = modified(path);
    // The same file stays watched.
    let watch = world.get_resource_mut::<Document>().and_then(|mut d| d.watch.take());
    match open(world, path) {
        Ok(()) => {
            let mut document = world.resource_mut::<Document>();
            document.modified = modified_at;
            document.watch = watch;
            world.resource_mut::<ViewerState>().message = None;
        }
        Err(e) => {
            if let Some(mut d) = world.get_resource_mut::<Document>() {
                d.watch = watch;
            }
            let message = format!("reload failed, showing the last good scene: {e}");
            if let Some(mut d) = world.get_resource_mut::<Document>() {
                d.error = Some(e.to_string());
            }
            world.get_resource_or_init::<ViewerState>().message = Some(message);
        }
    }
    true
}
