//! The serde types of the RON scene format. Each validated type converts through the engine's checked
//! constructor (`try_from`), so a bad value is reported by the parser with its line and column.

use glam::{DQuat, DVec3, DVec4};
use serde::Deserialize;

use crate::{
    AlphaMode, Attenuation, Filter, Light, Material, OutputEncoding, Sampler, ShadingMode, SpecularModel, Spot,
    Transform, Wrap,
};

/// RGBA colour as written in a scene file.
pub type Rgba = (f64, f64, f64, f64);
/// A 3-vector as written in a scene file.
pub type Xyz = (f64, f64, f64);

fn xyz((x, y, z): Xyz) -> DVec3 {
    DVec3::new(x, y, z)
}

fn rgba((r, g, b, a): Rgba) -> DVec4 {
    DVec4::new(r, g, b, a)
}

/// The top level of a scene file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields, rename = "Scene")]
pub struct SceneDesc {
    /// Image size of every camera, pixels.
    #[serde(default)]
    pub image: ImageSize,
    /// Output encoding of every camera.
    #[serde(default)]
    pub encoding: OutputEncoding,
    /// Clear colour, RGBA.
    #[serde(default = "default_background")]
    pub background: Colour,
    /// The global ambient light, RGBA.
    #[serde(default = "default_global_ambient")]
    pub global_ambient: Colour,
    /// The root nodes.
    pub nodes: Vec<NodeDesc>,
}

impl SceneDesc {
    /// Sets every node's shading mode to `mode` (the CLI's `--shading`).
    pub fn override_shading(&mut self, mode: ShadingMode) {
        fn walk(nodes: &mut [NodeDesc], mode: ShadingMode) {
            for node in nodes {
                node.shading = mode;
                walk(&mut node.children, mode);
            }
        }
        walk(&mut self.nodes, mode);
    }
}

fn default_background() -> Colour {
    Colour(DVec4::new(0.0, 0.0, 0.0, 1.0))
}

fn default_global_ambient() -> Colour {
    Colour(DVec4::new(0.2, 0.2, 0.2, 1.0))
}

/// A finite, non-negative RGBA colour.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(try_from = "Rgba")]
pub struct Colour(pub DVec4);

impl TryFrom<Rgba> for Colour {
    type Error = String;
    fn try_from(c: Rgba) -> Result<Self, String> {
        let c = rgba(c);
        if !c.is_finite() || c.min_element() < 0.0 {
            return Err(format!("colour {c} must be finite and non-negative"));
        }
        Ok(Self(c))
    }
}

/// Image width and height in pixels.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(deny_unknown_fields, try_from = "RawImageSize")]
pub struct ImageSize {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawImageSize {
    width: u32,
    height: u32,
}

impl TryFrom<RawImageSize> for ImageSize {
    type Error = String;
    fn try_from(r: RawImageSize) -> Result<Self, String> {
        crate::Camera::perspective(1.0, 1.0, 2.0, r.width, r.height).map_err(|e| format!("image: {e}"))?;
        Ok(Self {
            width: r.width,
            height: r.height,
        })
    }
}

impl Default for ImageSize {
    fn default() -> Self {
        Self {
            width: 512,
            height: 384,
        }
    }
}

/// One entity of the scene graph, with its children.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NodeDesc {
    /// A name, for messages.
    #[serde(default)]
    pub name: Option<String>,
    /// Placement relative to the parent.
    #[serde(default)]
    pub transform: TransformDesc,
    /// A mesh makes the node drawable.
    #[serde(default)]
    pub mesh: Option<MeshDesc>,
    /// The drawable's material (OpenGL's default material when absent).
    #[serde(default)]
    pub material: Option<MaterialDesc>,
    /// The drawable's shading mode.
    #[serde(default)]
    pub shading: ShadingMode,
    /// The drawable's base-colour texture (its mesh needs texture coordinates; every primitive has them).
    #[serde(default)]
    pub texture: Option<TextureDesc>,
    /// A light attached to the node (it moves with the node).
    #[serde(default)]
    pub light: Option<LightDesc>,
    /// A camera attached to the node.
    #[serde(default)]
    pub camera: Option<CameraDesc>,
    /// Child nodes, placed relative to this one.
    #[serde(default)]
    pub children: Vec<NodeDesc>,
}

/// A transform: translation, rotation (axis and degrees, or a look-at target) and scale.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields, try_from = "RawTransform")]
pub struct TransformDesc(pub Transform);

impl Default for TransformDesc {
    fn default() -> Self {
        Self(Transform::IDENTITY)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTransform {
    #[serde(default)]
    translation: Option<Xyz>,
    #[serde(default)]
    rotation: Option<AxisAngle>,
    #[serde(default)]
    look_at: Option<LookAt>,
    #[serde(default)]
    scale: Option<Xyz>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AxisAngle {
    axis: Xyz,
    degrees: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LookAt {
    target: Xyz,
    #[serde(default = "default_up")]
    up: Xyz,
}

fn default_up() -> Xyz {
    (0.0, 1.0, 0.0)
}

impl TryFrom<RawTransform> for TransformDesc {
    type Error = String;
    fn try_from(raw: RawTransform) -> Result<Self, String> {
        let translation = raw.translation.map(xyz).unwrap_or(DVec3::ZERO);
        let mut t = Transform::from_translation(translation);
        match (raw.rotation, raw.look_at) {
            (Some(_), Some(_)) => {
                return Err("transform: give rotation or look_at, not both".into());
            }
            (Some(r), None) => {
                let axis = xyz(r.axis);
                if !(axis.is_finite() && axis.length_squared() > 0.0 && r.degrees.is_finite()) {
                    return Err("transform.rotation: axis must be finite and non-zero, degrees finite".into());
                }
                t.rotation = DQuat::from_axis_angle(axis.normalize(), r.degrees.to_radians());
            }
            (None, Some(l)) => {
                t = Transform::looking_at(translation, xyz(l.target), xyz(l.up))
                    .map_err(|e| format!("transform.look_at: {e}"))?;
            }
            (None, None) => {}
        }
        if let Some(s) = raw.scale {
            t.scale = xyz(s);
        }
        t.validate().map_err(|e| format!("transform: {e}"))?;
        Ok(Self(t))
    }
}

/// Where a node's mesh comes from.
#[derive(Debug, Clone, Deserialize, PartialEq)]
pub enum MeshDesc {
    /// `uv_sphere(sectors, stacks)`: the unit sphere with analytic normals.
    Sphere {
        /// Segments around the axis.
        sectors: u32,
        /// Segments from pole to pole.
        stacks: u32,
    },
    /// `torus(major, minor, major_segments, minor_segments)` with analytic normals.
    Torus {
        /// Ring radius.
        major: f64,
        /// Tube radius.
        minor: f64,
        /// Segments around the ring.
        major_segments: u32,
        /// Segments around the tube.
        minor_segments: u32,
    },
    /// The cube from −1 to 1.
    Cube,
    /// A square in the XZ plane facing +Y.
    Plane {
        /// Side length.
        size: f64,
        /// Cells per side.
        subdivisions: u32,
    },
    /// The first mesh of a .gltf/.glb file, relative to the scene file's folder.
    Gltf {
        /// The file.
        path: String,
    },
}

impl MeshDesc {
    /// The vertices the primitive will have (its (rows + 1) × (cols + 1) grid; 24 for the cube), known before it
    /// is built; `None` for a glTF mesh, which the importer's budget bounds.
    pub fn vertex_count(&self) -> Option<u64> {
        let grid = |rows: u32, cols: u32| (u64::from(rows) + 1) * (u64::from(cols) + 1);
        match *self {
            Self::Sphere { sectors, stacks } => Some(grid(stacks, sectors)),
            Self::Torus {
                major_segments,
                minor_segments,
                ..
            } => Some(grid(minor_segments, major_segments)),
            Self::Cube => Some(24),
            Self::Plane { subdivisions, .. } => Some(grid(subdivisions, subdivisions)),
            Self::Gltf { .. } => None,
        }
    }
}

/// A base-colour texture: where its texels come from and how they are read.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TextureDesc {
    /// The texels.
    pub image: ImageDesc,
    /// Wrapping along u.
    #[serde(default)]
    pub wrap_u: Wrap,
    /// Wrapping along v.
    #[serde(default)]
    pub wrap_v: Wrap,
    /// The filter where the texture is magnified.
    #[serde(default)]
    pub mag_filter: Filter,
    /// The filter within a mipmap level where it is minified.
    #[serde(default)]
    pub min_filter: Filter,
    /// Between mipmap levels (`None`: level 0 only).
    #[serde(default = "linear_mipmaps")]
    pub mipmap_filter: Option<Filter>,
}

fn linear_mipmaps() -> Option<Filter> {
    Some(Filter::Linear)
}

impl TextureDesc {
    /// The sampler the description asks for.
    pub fn sampler(&self) -> Sampler {
        Sampler {
            wrap_u: self.wrap_u,
            wrap_v: self.wrap_v,
            mag_filter: self.mag_filter,
            min_filter: self.min_filter,
            mipmap_filter: self.mipmap_filter,
        }
    }
}

/// Where a texture's texels come from.
#[derive(Debug, Clone, Deserialize, PartialEq)]
pub enum ImageDesc {
    /// An image file (PNG or JPEG), relative to the scene file's folder, read by the world's
    /// `TextureFileReader` (`DefaultPlugins` registers one).
    File {
        /// The file.
        path: String,
    },
    /// A `size`×`size` checkerboard of `squares`×`squares` squares of colours `a` (top left) and `b`, sRGB RGBA8.
    Checkerboard {
        /// Texels per side.
        size: u32,
        /// Squares per side.
        squares: u32,
        /// The top-left square's colour.
        a: (u8, u8, u8, u8),
        /// The other squares' colour.
        b: (u8, u8, u8, u8),
    },
}

/// A material; colours RGBA.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(try_from = "RawMaterial")]
pub struct MaterialDesc(pub Material);

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMaterial {
    ambient: Rgba,
    diffuse: Rgba,
    #[serde(default = "black")]
    specular: Rgba,
    #[serde(default)]
    shininess: f64,
    #[serde(default)]
    specular_model: SpecularModel,
    #[serde(default = "yes")]
    cull_back_faces: bool,
    #[serde(default)]
    two_sided: bool,
    #[serde(default = "black")]
    emission: Rgba,
    #[serde(default)]
    alpha_mode: AlphaMode,
    #[serde(default)]
    tinted_emission: bool,
}

fn yes() -> bool {
    true
}

fn black() -> Rgba {
    (0.0, 0.0, 0.0, 1.0)
}

impl TryFrom<RawMaterial> for MaterialDesc {
    type Error = String;
    fn try_from(m: RawMaterial) -> Result<Self, String> {
        Material::new(
            rgba(m.ambient),
            rgba(m.diffuse),
            rgba(m.specular),
            m.shininess,
            m.specular_model,
        )
        .and_then(|material| material.with_emission(rgba(m.emission)))
        .and_then(|material| material.with_alpha_mode(m.alpha_mode))
        .map(|material| {
            Self(
                material
                    .with_faces(m.cull_back_faces, m.two_sided)
                    .with_tinted_emission(m.tinted_emission),
            )
        })
        .map_err(|e| format!("material: {e}"))
    }
}

/// A light: homogeneous position (w = 1 point, w = 0 direction towards the light), colours, attenuation, spot.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(try_from = "RawLight")]
pub struct LightDesc(pub Light);

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLight {
    position: Rgba,
    #[serde(default = "black")]
    ambient: Rgba,
    #[serde(default = "white")]
    diffuse: Rgba,
    #[serde(default = "white")]
    specular: Rgba,
    #[serde(default = "no_attenuation")]
    attenuation: Xyz,
    #[serde(default)]
    spot: Option<SpotDesc>,
    #[serde(default)]
    range: Option<f64>,
    #[serde(default = "yes")]
    enabled: bool,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SpotDesc {
    direction: Xyz,
    cutoff_degrees: f64,
    #[serde(default)]
    exponent: f64,
}

fn white() -> Rgba {
    (1.0, 1.0, 1.0, 1.0)
}

fn no_attenuation() -> Xyz {
    (1.0, 0.0, 0.0)
}

impl TryFrom<RawLight> for LightDesc {
    type Error = String;
    fn try_from(l: RawLight) -> Result<Self, String> {
        let e = |e: crate::LightError| format!("light: {e}");
        let (a, b, c) = l.attenuation;
        let mut light = Light::point()
            .with_position(rgba(l.position))
            .map_err(e)?
            .with_colours(rgba(l.ambient), rgba(l.diffuse), rgba(l.specular))
            .map_err(e)?
            .with_attenuation(Attenuation::new(a, b, c).map_err(e)?)
            .with_range(l.range)
            .map_err(e)?
            .with_enabled(l.enabled);
        if let Some(s) = l.spot {
            let spot = Spot::new(xyz(s.direction), s.cutoff_degrees.to_radians(), s.exponent).map_err(e)?;
            light = light.with_spot(spot).map_err(e)?;
        }
        Ok(Self(light))
    }
}

/// A perspective camera; its pose is the node's transform (looking along local −Z), its image size the scene's.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(try_from = "RawCamera")]
pub struct CameraDesc(pub crate::Camera);

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawCamera {
    fov_y_degrees: f64,
    near: f64,
    far: f64,
    #[serde(default)]
    viewer: crate::Viewer,
    #[serde(default = "one")]
    msaa: u32,
}

fn one() -> u32 {
    1
}

impl TryFrom<RawCamera> for CameraDesc {
    type Error = String;
    fn try_from(c: RawCamera) -> Result<Self, String> {
        crate::Camera::perspective(c.fov_y_degrees.to_radians(), c.near, c.far, 1, 1)
            .and_then(|camera| camera.with_msaa(c.msaa))
            .map(|camera| Self(camera.with_viewer(c.viewer)))
            .map_err(|e| format!("camera: {e}"))
    }
}
