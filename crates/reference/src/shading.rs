//! The three shading modes as the GPU pipelines compute them, on top of the f64 light model `glint_scene::shade`,
//! with vertex colours and the base-colour texture tinting the lit colour's primary part.
//!
//! Per mode, with vc the vertex colour (1 without), tex the texture sample (1 without), P/S the light model's
//! primary and secondary parts (`glint_scene::LitColour`) and ⌊·⌋ clamping to [0, 1]:
//!
//! ```text
//! Phong:    ⌊(vc·tex).rgb·P + S, α·vc.a·tex.a⌋, lit per fragment with interpolated vc
//! Gouraud:  per vertex  untextured: c = ⌊vc.rgb·P + S, α·vc.a⌋, s = 0;  textured: c = ⌊vc.rgb·P, α·vc.a⌋, s = ⌊S⌋
//!           per fragment ⌊tex.rgb·c.rgb + s, tex.a·c.a⌋ of the interpolated c and s
//! Flat:     the same as Gouraud's, once per triangle at its centroid with the mean vc of its corners
//! ```
//!
//! then a masked material discards fragments whose alpha is below its cut-off and draws the rest with alpha 1.

use glam::{DAffine3, DMat3, DMat4, DVec2, DVec3, DVec4};
use glint_scene::{
    AlphaMode, EyeLight, LitColour, Material, Sampler, ShadingMode, SurfacePoint, Texture, Viewer, shade_parts,
};

use crate::clip::ClipVertex;
use crate::raster::Fragment;

#[cfg(test)]
mod tests;

/// Everything one object's shading needs besides geometry: its material, mode and texture, the camera's eye-space
/// lights and the scene's global ambient term.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ObjectShading<'a> {
    /// The object's material.
    pub material: &'a Material,
    /// Where the light model is evaluated.
    pub mode: ShadingMode,
    /// The lights, in eye space.
    pub lights: &'a [EyeLight],
    /// Global ambient RGBA.
    pub global_ambient: DVec4,
    /// Where the light model's viewer is.
    pub viewer: Viewer,
    /// The base-colour texture and how it is read, if the object has one.
    pub texture: Option<(&'a Texture, Sampler)>,
    /// Phong shading lights each fragment at the object's exact sphere (`glint_motion::ChosenDetail::exact_surface`).
    pub exact_sphere: Option<ExactSphere>,
}

/// An object drawn with its exact surface in Phong shading (`glint_motion::detail::exact_surface`): its unit
/// sphere under the model-view, which each fragment is lit on where the pixel's ray through the fragment's mesh
/// point meets it, as the GPU's `exact_sphere` does.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ExactSphere {
    /// Eye → object: the model-view's inverse.
    pub eye_to_object: DAffine3,
    /// The model-view's normal matrix.
    pub normal_matrix: DMat3,
    /// The camera's projection: rays run from the eye (perspective) or along −Z (orthographic), and the hit's
    /// depth is its NDC z.
    pub projection: DMat4,
}

impl ExactSphere {
    /// The eye-space point and (unnormalised) outward normal where the ray through the eye-space hull point `p`
    /// meets the sphere: the near side for a front face, the far side for a back face; `None` where it misses.
    pub fn at(&self, p: DVec3, front_facing: bool) -> Option<(DVec3, DVec3)> {
        let perspective = self.projection.col(2).w != 0.0;
        let ray = if perspective { p } else { DVec3::NEG_Z };
        let o = self.eye_to_object.transform_point3(p);
        let d = self.eye_to_object.transform_vector3(ray);
        let (a, b, c) = (d.dot(d), o.dot(d), o.dot(o) - 1.0);
        let discriminant = b * b - a * c;
        if discriminant < 0.0 {
            return None;
        }
        let root = discriminant.sqrt();
        let k = -(b + root.copysign(b));
        let (near, far) = if k == 0.0 {
            (0.0, 0.0)
        } else {
            ((c / k).min(k / a), (c / k).max(k / a))
        };
        let t = if front_facing { near } else { far };
        Some((p + t * ray, self.normal_matrix * (o + t * d)))
    }

    /// NDC depth of eye-space point `p`.
    pub fn depth(&self, p: DVec3) -> f64 {
        let clip = self.projection * p.extend(1.0);
        clip.z / clip.w
    }
}

/// What a vertex-lit mode (Gouraud per vertex, flat per triangle) carries to its fragments: the clamped colour
/// and, for a textured object, the clamped secondary (specular) part added after the texture.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct VertexLit {
    /// RGBA: the whole colour untextured, the tinted primary part textured.
    pub colour: DVec4,
    /// The part added after the texture (zero untextured).
    pub secondary: DVec3,
}

/// RGB and alpha clamped to [0, 1], as the classic pipeline clamps per-vertex colours (`clamp_colour` in WGSL).
fn clamp_colour(c: DVec4) -> DVec4 {
    c.clamp(DVec4::ZERO, DVec4::ONE)
}

/// `Σ weights[k] · values[k]`.
fn interpolate<T>(values: [T; 3], weights: [f64; 3]) -> T
where
    T: std::ops::Mul<f64, Output = T> + std::ops::Add<Output = T> + Copy,
{
    values[0] * weights[0] + values[1] * weights[1] + values[2] * weights[2]
}

impl ObjectShading<'_> {
    /// The light model's parts at an eye-space point and (unnormalised) normal, seen by the camera's viewer.
    fn lit(&self, position: DVec3, normal: DVec3) -> LitColour {
        shade_parts(
            &SurfacePoint {
                position,
                normal,
                view: self.viewer.direction(position),
            },
            self.material,
            self.lights,
            self.global_ambient,
        )
    }

    /// The clamped colour parts of a vertex-lit mode, lit at `position` with `normal` and tinted by `tint`.
    fn vertex_lit(&self, position: DVec3, normal: DVec3, tint: DVec4) -> VertexLit {
        let lit = self.lit(position, normal);
        if self.texture.is_some() {
            VertexLit {
                colour: clamp_colour((tint.truncate() * lit.primary).extend(tint.w * lit.alpha)),
                secondary: lit.secondary.clamp(DVec3::ZERO, DVec3::ONE),
            }
        } else {
            VertexLit {
                colour: clamp_colour(lit.tinted(tint)),
                secondary: DVec3::ZERO,
            }
        }
    }

    /// Gouraud's vertex colour parts (lit at the vertex with its colour `tint`); zero for the other modes, which
    /// do not use them.
    pub fn vertex_colour(&self, eye: DVec3, normal: DVec3, tint: DVec4) -> VertexLit {
        match self.mode {
            ShadingMode::Gouraud => self.vertex_lit(eye, normal, tint),
            ShadingMode::Flat | ShadingMode::Phong => VertexLit::default(),
        }
    }

    /// The normal a fragment is lit with: flipped on the back faces of a two-sided material.
    fn sided(&self, normal: DVec3, front_facing: bool) -> DVec3 {
        if self.material.two_sided() && !front_facing {
            -normal
        } else {
            normal
        }
    }

    /// Flat shading's triangle colour parts: lit once at the eye-space centroid of the (unclipped) triangle with
    /// its eye-space face normal (flipped for the back side of a two-sided material) and the mean of its corners'
    /// colours.
    pub fn flat_colour(&self, eye: [DVec3; 3], tints: [DVec4; 3], face_normal: DVec3, front_facing: bool) -> VertexLit {
        let centroid = (eye[0] + eye[1] + eye[2]) / 3.0;
        let tint = (tints[0] + tints[1] + tints[2]) / 3.0;
        self.vertex_lit(centroid, self.sided(face_normal, front_facing), tint)
    }

    /// The texture's sample at the fragment's interpolated texture coordinates, its level of detail from their
    /// differences across the fragment's quad; 1 without a texture.
    fn texel(&self, vertices: &[ClipVertex; 3], fragment: &Fragment) -> DVec4 {
        let Some((texture, sampler)) = self.texture else {
            return DVec4::ONE;
        };
        let uvs = vertices.map(|v| v.uv);
        let uv = interpolate(uvs, fragment.weights);
        let (dx, dy) = fragment.quad_differences();
        let size = DVec2::new(f64::from(texture.width()), f64::from(texture.height()));
        let lambda = Sampler::level_of_detail(size, interpolate(uvs, dx), interpolate(uvs, dy));
        sampler.sample(texture, uv, lambda)
    }

    /// A fragment's colour from the three (clipped) vertices of its screen triangle and the fragment (weights,
    /// side, quad differences); `flat` gives the triangle's colour parts for a side. `None`: discarded by the
    /// material's alpha mask, or on an exact sphere where the pixel's ray misses it. With the colour, the depth
    /// the fragment writes: the exact sphere's, else `None` (the interpolated one).
    pub fn fragment_colour(
        &self,
        vertices: &[ClipVertex; 3],
        fragment: &Fragment,
        flat: &mut impl FnMut(bool) -> VertexLit,
    ) -> Option<(DVec4, Option<f64>)> {
        let (weights, front_facing) = (fragment.weights, fragment.front_facing);
        let tex = self.texel(vertices, fragment);
        let textured = |lit: VertexLit| {
            clamp_colour((tex.truncate() * lit.colour.truncate() + lit.secondary).extend(tex.w * lit.colour.w))
        };
        let back = self.material.two_sided() && !front_facing;
        let mut depth = None;
        let colour = match self.mode {
            ShadingMode::Flat => textured(flat(front_facing)),
            ShadingMode::Gouraud => textured(VertexLit {
                colour: interpolate(vertices.map(|v| if back { v.back_colour } else { v.colour }), weights),
                secondary: interpolate(
                    vertices.map(|v| if back { v.back_secondary } else { v.secondary }),
                    weights,
                ),
            }),
            ShadingMode::Phong => {
                let mut eye = interpolate(vertices.map(|v| v.eye), weights);
                let mut normal = interpolate(vertices.map(|v| v.normal), weights);
                if let Some(sphere) = &self.exact_sphere {
                    (eye, normal) = sphere.at(eye, front_facing)?;
                    depth = Some(sphere.depth(eye));
                }
                let lit = self.lit(eye, self.sided(normal, front_facing));
                clamp_colour(lit.tinted(interpolate(vertices.map(|v| v.tint), weights) * tex))
            }
        };
        let colour = match self.material.alpha_mode() {
            AlphaMode::Mask { cutoff } => (colour.w >= cutoff).then(|| colour.truncate().extend(1.0)),
            AlphaMode::Auto | AlphaMode::Blend => Some(colour),
        }?;
        Some((colour, depth))
    }
}
