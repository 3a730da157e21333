//! The error view: the current frame rendered again by the f64 reference renderer on a background thread, from a
//! snapshot of the world (camera, drawables, lights, their meshes and textures, in world space), and compared with
//! the GPU's frame: a heatmap of |GPU − reference| in 1/255 with its max, p99 and RMSE. The UI stays responsive;
//! the runner (or a test) calls [`serve_error_view`] each frame with the renderer.

use std::collections::HashMap;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use bevy_app::App;
use bevy_ecs::{entity::Entity, world::World};
use glam::DAffine3;
use glint_motion::{ChosenDetail, SceneTime, TimeStep};
use glint_reference::{Mask, ReferenceImage, compare, pixel_difference};
use glint_render::Renderer;
use glint_scene::{
    BaseColourTexture, Camera, GlobalAmbient, GlobalTransform, Light, Material, Mesh, MeshHandle, Meshes, ShadingMode,
    Texture, Textures, Transform,
};
use image::RgbaImage;

use crate::state::{ViewerState, viewport_camera};

/// What the comparison found. The statistics are over the pixels away from edges (whose neighbours all lie on the
/// same triangle of the same object, or all on the background — the triangle interiors the project's
/// GPU-against-reference tests compare, and the background): on a triangle's
/// edge, which of two triangles — or the background — covers a pixel is the rasterisers' tie to break, and the GPU
/// and the reference may break it differently. `max_all` counts every pixel.
#[derive(Debug, Clone)]
pub struct ErrorReport {
    /// |GPU − reference| per pixel (the largest channel's), as colours ([`heat`]), row-major.
    pub heatmap: RgbaImage,
    /// The largest difference inside triangles, 1/255.
    pub max: f64,
    /// The 99th percentile inside triangles, 1/255.
    pub p99: f64,
    /// The root mean square inside triangles, 1/255.
    pub rmse: f64,
    /// The largest difference over every pixel, edges included, 1/255.
    pub max_all: f64,
    /// Pixels compared (inside triangles) and pixels in the image.
    pub pixels: (usize, usize),
    /// Image size, pixels.
    pub size: (u32, u32),
    /// How long the reference took.
    pub elapsed: Duration,
}

/// The error view's state.
#[derive(Default)]
pub struct ErrorView {
    /// The view is shown (and a comparison asked for when there is none).
    pub enabled: bool,
    /// A new comparison is asked for (the toggle, or "Again").
    pub requested: bool,
    job: Option<(JoinHandle<Result<ErrorReport, String>>, Instant)>,
    /// The last comparison's result, or why it failed.
    pub result: Option<Result<ErrorReport, String>>,
    /// The heatmap as an egui texture, made from the result when shown.
    pub texture: Option<egui::TextureHandle>,
}

impl std::fmt::Debug for ErrorView {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ErrorView")
            .field("enabled", &self.enabled)
            .field("running", &self.job.is_some())
            .field(
                "result",
                &self.result.as_ref().map(|r| r.as_ref().map(|e| (e.max, e.p99, e.rmse))),
            )
            .finish()
    }
}

impl ErrorView {
    /// Since when the reference is being rendered, if it is.
    pub fn running_since(&self) -> Option<Instant> {
        self.job.as_ref().map(|(_, t)| *t)
    }
}

/// One drawable of a snapshot, in world space.
struct Drawable {
    mesh: usize,
    texture: Option<(usize, glint_scene::Sampler)>,
    material: Material,
    mode: ShadingMode,
    world: DAffine3,
    /// What error-bounded detail chose for it: the reference shades an exact-surface sphere as the GPU does.
    chosen: Option<ChosenDetail>,
}

/// What the reference renders: everything it reads, copied out of the world so that another thread owns it.
pub struct FrameSnapshot {
    camera: (Camera, DAffine3),
    drawables: Vec<Drawable>,
    lights: Vec<(Light, DAffine3)>,
    meshes: Vec<Mesh>,
    textures: Vec<Texture>,
    ambient: GlobalAmbient,
}

impl FrameSnapshot {
    /// Copies what `camera` sees out of `world` (world transforms must be current).
    pub fn of(world: &mut World, camera: Entity) -> Option<Self> {
        let cam = (*world.get::<Camera>(camera)?, world.get::<GlobalTransform>(camera)?.0);
        let mut mesh_index: HashMap<MeshHandle, usize> = HashMap::new();
        let mut texture_index: HashMap<glint_scene::TextureHandle, usize> = HashMap::new();
        let (mut meshes, mut textures, mut drawables) = (Vec::new(), Vec::new(), Vec::new());
        let found: Vec<_> = world
            .query::<(
                &MeshHandle,
                &Material,
                &ShadingMode,
                &GlobalTransform,
                Option<&BaseColourTexture>,
                Option<&ChosenDetail>,
            )>()
            .iter(world)
            .map(|(h, m, s, g, t, c)| (*h, *m, *s, g.0, t.copied(), c.copied()))
            .collect();
        let mesh_store = world.get_resource::<Meshes>()?;
        let texture_store = world.get_resource::<Textures>();
        for (handle, material, mode, global, texture, chosen) in found {
            let Some(mesh) = mesh_store.get(handle) else { continue };
            let mesh = *mesh_index.entry(handle).or_insert_with(|| {
                meshes.push(mesh.clone());
                meshes.len() - 1
            });
            let texture = texture.and_then(|t| {
                let image = texture_store?.get(t.texture)?;
                let index = *texture_index.entry(t.texture).or_insert_with(|| {
                    textures.push(image.clone());
                    textures.len() - 1
                });
                Some((index, t.sampler))
            });
            drawables.push(Drawable {
                mesh,
                texture,
                material,
                mode,
                world: global,
                chosen,
            });
        }
        let lights = world
            .query::<(&Light, &GlobalTransform)>()
            .iter(world)
            .map(|(l, g)| (*l, g.0))
            .collect();
        Some(Self {
            camera: cam,
            drawables,
            lights,
            meshes,
            textures,
            ambient: world.get_resource::<GlobalAmbient>().copied().unwrap_or_default(),
        })
    }

    /// Renders the snapshot with the f64 reference renderer: spawned into an app of its own, its systems run once.
    pub fn render_reference(self) -> Result<ReferenceImage, String> {
        let mut app = App::new();
        app.add_plugins((glint_scene::ScenePlugin, glint_motion::MotionPlugin));
        app.insert_resource(SceneTime::new(TimeStep::Manual));
        let world = app.world_mut();
        world.insert_resource(self.ambient);
        let meshes: Vec<MeshHandle> = {
            let mut store = world.get_resource_or_init::<Meshes>();
            self.meshes.into_iter().map(|m| store.add(m)).collect()
        };
        let textures: Vec<glint_scene::TextureHandle> = {
            let mut store = world.get_resource_or_init::<Textures>();
            self.textures.into_iter().map(|t| store.add(t)).collect()
        };
        let mut exact = Vec::new();
        for d in self.drawables {
            let mut entity = world.spawn((meshes[d.mesh], d.material, d.mode, trs(&d.world)));
            if let Some((t, sampler)) = d.texture {
                entity.insert(BaseColourTexture {
                    texture: textures[t],
                    sampler,
                });
            }
            if let Some(chosen) = d.chosen {
                entity.insert(chosen);
            }
            exact.push((entity.id(), d.world));
        }
        for (light, global) in self.lights {
            exact.push((world.spawn((light, trs(&global))).id(), global));
        }
        let camera = world.spawn((self.camera.0, trs(&self.camera.1))).id();
        exact.push((camera, self.camera.1));
        app.update();
        // The world transforms exactly as the GPU's frame had them (a TRS round trip moves them by rounding, which
        // can flip a pixel on an edge): set after propagation, which leaves them alone while no `Transform` moves,
        // and the eye-space state derived from them again.
        for (entity, global) in exact {
            app.world_mut().entity_mut(entity).insert(GlobalTransform(global));
        }
        app.update();
        glint_reference::render(app.world(), camera).map_err(|e| e.to_string())
    }
}

/// A world affine as a TRS transform (shear, which no glint transform makes, is dropped).
fn trs(affine: &DAffine3) -> Transform {
    let (scale, rotation, translation) = affine.to_scale_rotation_translation();
    Transform {
        translation,
        rotation,
        scale,
    }
}

/// Compares the GPU's frame with the reference: the heatmap and the statistics.
pub fn compare_frames(gpu: &RgbaImage, reference: &ReferenceImage, elapsed: Duration) -> Result<ErrorReport, String> {
    let (w, h) = gpu.dimensions();
    let expected = reference.to_rgba8();
    let all = compare(gpu, &expected, &Mask::all(w, h)).map_err(|e| e.to_string())?;
    let interiors = away_from_edges(reference)?;
    let inside = compare(gpu, &expected, &interiors).map_err(|e| e.to_string())?;
    let heatmap = RgbaImage::from_fn(w, h, |x, y| {
        heat(pixel_difference(gpu.get_pixel(x, y), expected.get_pixel(x, y)))
    });
    Ok(ErrorReport {
        heatmap,
        max: inside.max,
        p99: inside.p99,
        rmse: inside.rmse(),
        max_all: all.max,
        pixels: (inside.pixels, all.pixels),
        size: (w, h),
        elapsed,
    })
}

/// The pixels whose 3×3 neighbourhood lies in the image and on one triangle of one object, or wholly on the
/// background: every pixel but those on an edge, a silhouette or the border.
fn away_from_edges(reference: &ReferenceImage) -> Result<Mask, String> {
    let (w, h) = (reference.width as usize, reference.height as usize);
    let label = |x: usize, y: usize| {
        let i = y * w + x;
        reference.object[i].map(|o| (o, reference.triangle[i]))
    };
    let mut bits = vec![false; w * h];
    for y in 1..h.saturating_sub(1) {
        for x in 1..w.saturating_sub(1) {
            let own = label(x, y);
            bits[y * w + x] = (y - 1..=y + 1).all(|ny| (x - 1..=x + 1).all(|nx| label(nx, ny) == own));
        }
    }
    Mask::new(reference.width, reference.height, bits).map_err(|e| e.to_string())
}

/// The heatmap's colour of a difference in 1/255: black for none, blue up to 1, green up to 2, yellow up to 4,
/// red beyond.
pub fn heat(difference: f64) -> image::Rgba<u8> {
    let c = match difference {
        d if d <= 0.0 => [0, 0, 0],
        d if d <= 1.0 => [40, 60, 200],
        d if d <= 2.0 => [40, 190, 60],
        d if d <= 4.0 => [230, 210, 40],
        _ => [230, 40, 40],
    };
    image::Rgba([c[0], c[1], c[2], 255])
}

/// Starts a comparison when one is asked for (rendering the GPU frame with `renderer` now, the reference on a
/// background thread) and collects a finished one. Returns true when the UI should draw again (a result arrived).
pub fn serve_error_view(world: &mut World, renderer: &mut Renderer) -> bool {
    world.init_resource::<ViewerState>();
    let requested = {
        let view = &mut world.resource_mut::<ViewerState>().error_view;
        let asked = view.enabled && view.requested && view.job.is_none();
        if asked {
            view.requested = false;
        }
        asked
    };
    if requested && let Some(camera) = viewport_camera(world) {
        let started = Instant::now();
        let gpu = renderer.render(world, camera).map_err(|e| e.to_string());
        let snapshot = FrameSnapshot::of(world, camera);
        let spawned = std::thread::Builder::new()
            .name("glint error view".into())
            .spawn(move || match (gpu, snapshot) {
                (Ok(gpu), Some(snapshot)) => snapshot
                    .render_reference()
                    .and_then(|reference| compare_frames(&gpu, &reference, started.elapsed())),
                (Err(e), _) => Err(e),
                (_, None) => Err("the camera has nothing to render".into()),
            });
        let view = &mut world.resource_mut::<ViewerState>().error_view;
        match spawned {
            Ok(handle) => view.job = Some((handle, started)),
            Err(e) => view.result = Some(Err(format!("cannot start the reference renderer's thread: {e}"))),
        }
    }
    let mut state = world.resource_mut::<ViewerState>();
    let view = &mut state.error_view;
    if !view.job.as_ref().is_some_and(|(handle, _)| handle.is_finished()) {
        return false;
    }
    let Some((handle, _)) = view.job.take() else {
        return false;
    };
    view.result = Some(
        handle
            .join()
            .unwrap_or_else(|_| Err("the reference renderer's thread panicked".into())),
    );
    view.texture = None;
    true
}
