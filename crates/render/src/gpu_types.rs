//! The Rust mirrors of the WGSL structs in `shaders/`, and their conversion from the f64 scene data.

use bytemuck::{Pod, Zeroable};
use glam::{DMat4, DVec4, Mat3, Mat4};
use glint_motion::ObjectView;
use glint_scene::{AlphaMode, EyeLight, Material, Viewer};

/// Mirrors WGSL `Frame` (frame.inc.wgsl): projection, global ambient and the number of lights.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub struct FrameUniform {
    /// Eye → clip.
    pub projection: [[f32; 4]; 4],
    /// Global ambient RGBA.
    pub global_ambient: [f32; 4],
    /// Number of valid entries in the light buffer.
    pub light_count: u32,
    /// 1 for a viewer at infinity (v = +Z), 0 for a local viewer (v = −p).
    pub viewer_infinite: u32,
    /// Padding to 16 bytes.
    pub pad: [u32; 2],
}

/// Mirrors WGSL `Light` (light_model.inc.wgsl): one eye-space light.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable, PartialEq)]
pub struct LightData {
    /// Ambient RGBA.
    pub ambient: [f32; 4],
    /// Diffuse RGBA.
    pub diffuse: [f32; 4],
    /// Specular RGBA.
    pub specular: [f32; 4],
    /// Eye-space homogeneous position (w = 0: unit direction towards the light).
    pub position: [f32; 4],
    /// (constant, linear, quadratic, range or 0 for none).
    pub attenuation: [f32; 4],
    /// (unit cone axis, cos cut-off).
    pub spot_direction: [f32; 4],
    /// (exponent, 1 with a cone else 0, 0, 0).
    pub spot_params: [f32; 4],
}

/// Mirrors WGSL `Material` (light_model.inc.wgsl).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable, PartialEq)]
pub struct MaterialData {
    /// Ambient RGBA.
    pub ambient: [f32; 4],
    /// Diffuse RGBA (alpha = opacity).
    pub diffuse: [f32; 4],
    /// Specular RGBA.
    pub specular: [f32; 4],
    /// (shininess, the reflection model's id (`SpecularModel::index`, exact as f32); 1 if two-sided else 0;
    /// the object's [`flags`] as an exact small integer).
    pub params: [f32; 4],
    /// The reflection model's own parameters (`Material::model_params`).
    pub model_params: [f32; 4],
    /// Emitted RGB; w: the alpha mask's cut-off, or −1 for none.
    pub emission: [f32; 4],
}

/// Bits of an object's flags (`Material.params.w` in WGSL).
pub mod flags {
    /// The object samples its base-colour texture (group 2).
    pub const TEXTURED: u32 = 1;
    /// The object's mesh has vertex colours (group 1, binding 4).
    pub const VERTEX_COLOURS: u32 = 2;
    /// The material's emission is tinted like its ambient and diffuse terms.
    pub const TINTED_EMISSION: u32 = 4;
}

/// Mirrors WGSL `Object` (frame.inc.wgsl): one drawable as the current camera sees it.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable, PartialEq)]
pub struct ObjectData {
    /// Object → eye, cast from the f64 `V·G`.
    pub model_view: [[f32; 4]; 4],
    /// The normal matrix, columns padded to vec4 as WGSL's mat3x3 is.
    pub normal_matrix: [[f32; 4]; 3],
    /// The object's material.
    pub material: MaterialData,
    /// Cached lighting (`light_cache::CacheSlot`): (first unit, units before the back side's or 0, 1 if cached else
    /// 0, first eye-space position).
    pub cache: [u32; 4],
}

fn v4(v: DVec4) -> [f32; 4] {
    v.as_vec4().to_array()
}

impl FrameUniform {
    /// The frame constants for a camera's projection, the global ambient term, a light count and the viewer.
    pub fn new(projection: DMat4, global_ambient: DVec4, light_count: u32, viewer: Viewer) -> Self {
        Self {
            projection: projection.as_mat4().to_cols_array_2d(),
            global_ambient: v4(global_ambient),
            light_count,
            viewer_infinite: u32::from(viewer == Viewer::Infinite),
            pad: [0; 2],
        }
    }
}

impl From<&EyeLight> for LightData {
    fn from(light: &EyeLight) -> Self {
        let a = light.attenuation;
        let (spot_direction, spot_params) = match light.spot {
            Some(s) => (s.direction.extend(s.cos_cutoff), [s.exponent as f32, 1.0, 0.0, 0.0]),
            None => (DVec4::ZERO, [0.0; 4]),
        };
        Self {
            ambient: v4(light.ambient),
            diffuse: v4(light.diffuse),
            specular: v4(light.specular),
            position: v4(light.position),
            attenuation: [
                a.constant as f32,
                a.linear as f32,
                a.quadratic as f32,
                light.range.unwrap_or(0.0) as f32,
            ],
            spot_direction: v4(spot_direction),
            spot_params,
        }
    }
}

impl MaterialData {
    /// A material's GPU record, for an object with the given [`flags`] (`TEXTURED` and `VERTEX_COLOURS`; the
    /// material adds `TINTED_EMISSION`).
    pub fn new(m: &Material, object_flags: u32) -> Self {
        let model = m.specular_model().index() as f32;
        let bits = object_flags | if m.tinted_emission() { flags::TINTED_EMISSION } else { 0 };
        let cutoff = match m.alpha_mode() {
            AlphaMode::Mask { cutoff } => cutoff as f32,
            AlphaMode::Auto | AlphaMode::Blend => -1.0,
        };
        let e = m.emission().as_vec4();
        Self {
            ambient: v4(m.ambient()),
            diffuse: v4(m.diffuse()),
            specular: v4(m.specular()),
            params: [
                m.shininess() as f32,
                model,
                if m.two_sided() { 1.0 } else { 0.0 },
                bits as f32,
            ],
            model_params: v4(m.model_params()),
            emission: [e.x, e.y, e.z, cutoff],
        }
    }
}

impl ObjectData {
    /// A drawable's GPU record: its f64 model-view and normal matrix cast to f32, and its material with the
    /// object's [`flags`].
    pub fn new(view: &ObjectView, material: &Material, object_flags: u32) -> Self {
        let n: Mat3 = view.normal_matrix.as_mat3();
        Self {
            model_view: Mat4::from(view.model_view.as_affine3a()).to_cols_array_2d(),
            normal_matrix: [n.x_axis.extend(0.0), n.y_axis.extend(0.0), n.z_axis.extend(0.0)].map(|c| c.to_array()),
            material: MaterialData::new(material, object_flags),
            cache: [0; 4],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Size and alignment of each WGSL struct as naga lays it out, against the Rust mirror.
    #[test]
    fn rust_mirrors_match_the_wgsl_struct_layouts() {
        let text = crate::shader::compose("shade_phong.wgsl").unwrap();
        let module = naga::front::wgsl::parse_str(&text).unwrap();
        let mut layouter = naga::proc::Layouter::default();
        layouter.update(module.to_ctx()).unwrap();
        let expected = [
            ("Frame", size_of::<FrameUniform>()),
            ("Light", size_of::<LightData>()),
            ("Material", size_of::<MaterialData>()),
            ("Object", size_of::<ObjectData>()),
        ];
        for (name, rust_size) in expected {
            let (handle, _) = module
                .types
                .iter()
                .find(|(_, t)| t.name.as_deref() == Some(name))
                .unwrap();
            let layout = layouter[handle];
            assert_eq!(layout.size as usize, rust_size, "size of {name}");
            assert!(layout.alignment.is_aligned(rust_size as u32), "{name} alignment");
        }
        // Member offsets of the struct with a matrix of padded columns.
        let (_, object) = module
            .types
            .iter()
            .find(|(_, t)| t.name.as_deref() == Some("Object"))
            .unwrap();
        let naga::TypeInner::Struct { members, .. } = &object.inner else {
            panic!("Object is a struct")
        };
        let offsets: Vec<u32> = members.iter().map(|m| m.offset).collect();
        let rust = [
            std::mem::offset_of!(ObjectData, model_view),
            std::mem::offset_of!(ObjectData, normal_matrix),
            std::mem::offset_of!(ObjectData, material),
            std::mem::offset_of!(ObjectData, cache),
        ];
        assert_eq!(offsets, rust.map(|o| o as u32));
    }
}
