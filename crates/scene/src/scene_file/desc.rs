//! The serde types of the RON scene format. Each validated type converts through the engine's checked
//! constructor (`try_from`), so a bad value is reported by the parser with its line and column; it is written
//! back through the same raw form (the `save` module), leaving out the fields that hold their defaults.

use glam::{DVec3, DVec4};
use serde::{Deserialize, Serialize};

use super::rotation::{RawRotation, radians};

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

/// Whether `a` and `b` hold the same numbers bit for bit (so 0 and −0 differ): the test for leaving a field
/// out when it is written, since leaving it out must read back as exactly its value.
pub(super) fn same_bits<const N: usize>(a: [f64; N], b: [f64; N]) -> bool {
    a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits())
}

fn is_default<T: Default + PartialEq>(value: &T) -> bool {
    *value == T::default()
}

/// The top level of a scene file.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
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
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq)]
#[serde(try_from = "Rgba", into = "Rgba")]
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
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq, Eq)]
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
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct NodeDesc {
    /// A name, for messages.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Placement relative to the parent.
    #[serde(default, skip_serializing_if = "TransformDesc::is_identity")]
    pub transform: TransformDesc,
    /// A mesh makes the node drawable.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mesh: Option<MeshDesc>,
    /// The drawable's material (OpenGL's default material when absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub material: Option<MaterialDesc>,
    /// The drawable's shading mode.
    #[serde(default, skip_serializing_if = "is_default")]
    pub shading: ShadingMode,
    /// The drawable's base-colour texture (its mesh needs texture coordinates; every primitive has them).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub texture: Option<TextureDesc>,
    /// A light attached to the node (it moves with the node).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub light: Option<LightDesc>,
    /// A camera attached to the node.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera: Option<CameraDesc>,
    /// Child nodes, placed relative to this one.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub children: Vec<NodeDesc>,
}

/// A transform: translation, rotation (axis and degrees, a quaternion, or a look-at target) and scale.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, try_from = "RawTransform")]
pub struct TransformDesc(pub Transform);

impl Default for TransformDesc {
    fn default() -> Self {
        Self(Transform::IDENTITY)
    }
}

impl TransformDesc {
    /// Whether this is exactly (bit for bit) the transform of a node that gives none.
    pub fn is_identity(&self) -> bool {
        let (t, identity) = (self.0, Transform::IDENTITY);
        same_bits(t.translation.to_array(), identity.translation.to_array())
            && same_bits(t.rotation.to_array(), identity.rotation.to_array())
            && same_bits(t.scale.to_array(), identity.scale.to_array())
    }
}

/// A transform as written; `look_at` is read only (the writer gives the rotation it made).
#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawTransform {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) translation: Option<Xyz>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) rotation: Option<RawRotation>,
    #[serde(default, skip_serializing)]
    pub(super) look_at: Option<LookAt>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) scale: Option<Xyz>,
}

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct LookAt {
    pub(super) target: Xyz,
    #[serde(default = "default_up")]
    pub(super) up: Xyz,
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
            (Some(r), None) => t.rotation = r.to_quat()?,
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
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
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
    /// The [`AnalyticPrimitive`](crate::AnalyticPrimitive) a `Sphere`, `Torus` or `Plane` mesh is (error-bounded
    /// detail may draw it at another tessellation); `None` for the cube, a glTF mesh, or parameters the primitive
    /// refuses.
    pub fn analytic_primitive(&self) -> Option<crate::AnalyticPrimitive> {
        use crate::AnalyticPrimitive as P;
        match *self {
            Self::Sphere { sectors, stacks } => P::sphere(sectors, stacks).ok(),
            Self::Torus {
                major,
                minor,
                major_segments,
                minor_segments,
            } => P::torus(major, minor, major_segments, minor_segments).ok(),
            Self::Plane { size, subdivisions } => P::plane(size, subdivisions).ok(),
            Self::Cube | Self::Gltf { .. } => None,
        }
    }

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
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TextureDesc {
    /// The texels.
    pub image: ImageDesc,
    /// Wrapping along u.
    #[serde(default, skip_serializing_if = "is_default")]
    pub wrap_u: Wrap,
    /// Wrapping along v.
    #[serde(default, skip_serializing_if = "is_default")]
    pub wrap_v: Wrap,
    /// The filter where the texture is magnified.
    #[serde(default, skip_serializing_if = "is_default")]
    pub mag_filter: Filter,
    /// The filter within a mipmap level where it is minified.
    #[serde(default, skip_serializing_if = "is_default")]
    pub min_filter: Filter,
    /// Between mipmap levels (`None`: level 0 only).
    #[serde(default = "linear_mipmaps", skip_serializing_if = "is_linear_mipmaps")]
    pub mipmap_filter: Option<Filter>,
}

fn linear_mipmaps() -> Option<Filter> {
    Some(Filter::Linear)
}

fn is_linear_mipmaps(filter: &Option<Filter>) -> bool {
    *filter == linear_mipmaps()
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
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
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
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(try_from = "RawMaterial", into = "RawMaterial")]
pub struct MaterialDesc(pub Material);

/// A material as written.
#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawMaterial {
    pub(super) ambient: Rgba,
    pub(super) diffuse: Rgba,
    #[serde(default = "black", skip_serializing_if = "is_black")]
    pub(super) specular: Rgba,
    #[serde(default, skip_serializing_if = "is_zero")]
    pub(super) shininess: f64,
    #[serde(default, skip_serializing_if = "is_default")]
    pub(super) specular_model: SpecularModel,
    /// The reflection model's own parameters (what they mean is the model's).
    #[serde(default = "zero4", skip_serializing_if = "is_zero4")]
    pub(super) model_params: Rgba,
    #[serde(default = "yes", skip_serializing_if = "is_yes")]
    pub(super) cull_back_faces: bool,
    #[serde(default, skip_serializing_if = "is_default")]
    pub(super) two_sided: bool,
    #[serde(default = "black", skip_serializing_if = "is_black")]
    pub(super) emission: Rgba,
    #[serde(default, skip_serializing_if = "is_default")]
    pub(super) alpha_mode: AlphaMode,
    #[serde(default, skip_serializing_if = "is_default")]
    pub(super) tinted_emission: bool,
}

fn yes() -> bool {
    true
}

fn is_yes(value: &bool) -> bool {
    *value
}

/// Whether `value` is +0, the default of a number field (−0 is written).
fn is_zero(value: &f64) -> bool {
    value.to_bits() == 0.0f64.to_bits()
}

fn zero4() -> Rgba {
    (0.0, 0.0, 0.0, 0.0)
}

fn is_zero4(params: &Rgba) -> bool {
    same_bits(rgba(*params).to_array(), [0.0; 4])
}

fn black() -> Rgba {
    (0.0, 0.0, 0.0, 1.0)
}

fn is_black(colour: &Rgba) -> bool {
    same_bits(rgba(*colour).to_array(), rgba(black()).to_array())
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
        .and_then(|material| material.with_model_params(rgba(m.model_params)))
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
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(try_from = "RawLight")]
pub struct LightDesc(pub Light);

/// A light as written.
#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawLight {
    pub(super) position: Rgba,
    #[serde(default = "black", skip_serializing_if = "is_black")]
    pub(super) ambient: Rgba,
    #[serde(default = "white", skip_serializing_if = "is_white")]
    pub(super) diffuse: Rgba,
    #[serde(default = "white", skip_serializing_if = "is_white")]
    pub(super) specular: Rgba,
    #[serde(default = "no_attenuation", skip_serializing_if = "is_no_attenuation")]
    pub(super) attenuation: Xyz,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) spot: Option<SpotDesc>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) range: Option<f64>,
    #[serde(default = "yes", skip_serializing_if = "is_yes")]
    pub(super) enabled: bool,
}

/// A light's spot cone as written.
#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SpotDesc {
    pub(super) direction: Xyz,
    pub(super) cutoff_degrees: f64,
    #[serde(default, skip_serializing_if = "is_zero")]
    pub(super) exponent: f64,
}

fn white() -> Rgba {
    (1.0, 1.0, 1.0, 1.0)
}

fn is_white(colour: &Rgba) -> bool {
    same_bits(rgba(*colour).to_array(), rgba(white()).to_array())
}

fn no_attenuation() -> Xyz {
    (1.0, 0.0, 0.0)
}

fn is_no_attenuation(attenuation: &Xyz) -> bool {
    same_bits(xyz(*attenuation).to_array(), xyz(no_attenuation()).to_array())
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
            let spot = Spot::new(xyz(s.direction), radians(s.cutoff_degrees), s.exponent).map_err(e)?;
            light = light.with_spot(spot).map_err(e)?;
        }
        Ok(Self(light))
    }
}

/// A perspective camera; its pose is the node's transform (looking along local −Z), its image size the scene's.
///
/// Two are equal when what the format says of a camera is (its projection, clip planes, viewer, MSAA and detail): its
/// image size, background and encoding are the scene's, set when it is spawned.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(try_from = "RawCamera")]
pub struct CameraDesc(pub crate::Camera);

impl PartialEq for CameraDesc {
    fn eq(&self, other: &Self) -> bool {
        let key = |c: &crate::Camera| (c.kind(), c.near(), c.far(), c.viewer(), c.msaa(), c.detail());
        key(&self.0) == key(&other.0)
    }
}

/// A camera as written.
#[derive(Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawCamera {
    pub(super) fov_y_degrees: f64,
    pub(super) near: f64,
    pub(super) far: f64,
    #[serde(default, skip_serializing_if = "is_default")]
    pub(super) viewer: crate::Viewer,
    #[serde(default = "one", skip_serializing_if = "is_one")]
    pub(super) msaa: u32,
    /// How analytic primitives' tessellation is chosen (`Fixed`, or `MaxError(bound)` in colour units).
    #[serde(default, skip_serializing_if = "is_default")]
    pub(super) detail: crate::Detail,
}

fn one() -> u32 {
    1
}

fn is_one(value: &u32) -> bool {
    *value == one()
}

impl TryFrom<RawCamera> for CameraDesc {
    type Error = String;
    fn try_from(c: RawCamera) -> Result<Self, String> {
        crate::Camera::perspective(radians(c.fov_y_degrees), c.near, c.far, 1, 1)
            .and_then(|camera| camera.with_msaa(c.msaa))
            .and_then(|camera| camera.with_detail(c.detail))
            .map(|camera| Self(camera.with_viewer(c.viewer)))
            .map_err(|e| format!("camera: {e}"))
    }
}
