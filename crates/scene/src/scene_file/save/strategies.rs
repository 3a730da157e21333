//! proptest strategies for every scene the format can express: each validated value is generated in its written
//! (raw) form and converted as the reader converts it, so what comes out is exactly what some file reads as.
//! Numbers are often short decimals and sometimes any bit pattern in range (subnormals, huge values, −0).

use std::path::PathBuf;

use proptest::prelude::*;

use crate::scene_file::SceneFile;
use crate::scene_file::desc::{
    CameraDesc, Colour, ImageDesc, ImageSize, LightDesc, LookAt, MaterialDesc, MeshDesc, NodeDesc, RawCamera, RawLight,
    RawMaterial, RawTransform, Rgba, SceneDesc, SpotDesc, TextureDesc, TransformDesc, Xyz,
};
use crate::scene_file::rotation::RawRotation;
use crate::{AlphaMode, Filter, OutputEncoding, ShadingMode, SpecularModel, Viewer, Wrap};

/// Any number in `lo..=hi` (0 ≤ lo ≤ hi, finite), by bit pattern: positive floats order as their bits do.
fn bits_in(lo: f64, hi: f64) -> impl Strategy<Value = f64> + Clone {
    (lo.to_bits()..=hi.to_bits()).prop_map(f64::from_bits)
}

/// A number in `lo..=hi` (0 ≤ lo ≤ hi): a short decimal, one of the ends, any value between, or −0 where 0 is in.
fn within(lo: f64, hi: f64) -> BoxedStrategy<f64> {
    let decimal = (0u32..=10_000).prop_map(move |n| (f64::from(n) / 100.0).clamp(lo, hi));
    let negative_zero = if lo == 0.0 { -0.0 } else { lo };
    prop_oneof![
        4 => decimal,
        2 => lo..=hi,
        2 => bits_in(lo, hi),
        1 => Just(lo),
        1 => Just(hi),
        1 => Just(negative_zero),
    ]
    .boxed()
}

/// Any finite number, either sign.
fn finite() -> BoxedStrategy<f64> {
    (any::<bool>(), within(0.0, f64::MAX))
        .prop_map(|(negative, v)| if negative { -v } else { v })
        .boxed()
}

fn xyz() -> BoxedStrategy<Xyz> {
    (finite(), finite(), finite()).boxed()
}

/// An RGBA colour with components in `0..=max` and alpha in `0..=max_alpha`.
fn rgba(max: f64, max_alpha: f64) -> BoxedStrategy<Rgba> {
    (
        within(0.0, max),
        within(0.0, max),
        within(0.0, max),
        within(0.0, max_alpha),
    )
        .boxed()
}

/// The largest colour component of materials and lights.
const MAX_COLOUR: f64 = crate::light_model::MAX_COLOUR_COMPONENT;

fn rotation() -> BoxedStrategy<RawRotation> {
    let unit = (-1.0..=1.0f64, -1.0..=1.0f64, -1.0..=1.0f64, -1.0..=1.0f64);
    prop_oneof![
        (xyz(), finite()).prop_map(|(axis, degrees)| RawRotation::AxisAngle { axis, degrees }),
        ((-4i32..=4, -4i32..=4, -4i32..=4), -720i32..=720).prop_map(|((x, y, z), d)| RawRotation::AxisAngle {
            axis: (f64::from(x), f64::from(y), f64::from(z)),
            degrees: f64::from(d),
        }),
        unit.prop_map(|(x, y, z, w)| RawRotation::Quaternion(x, y, z, w)),
    ]
    .boxed()
}

fn transform() -> BoxedStrategy<TransformDesc> {
    let look_at = (xyz(), prop::option::of(xyz())).prop_map(|(target, up)| LookAt {
        target,
        up: up.unwrap_or((0.0, 1.0, 0.0)),
    });
    let turn = prop_oneof![
        Just((None, None)),
        rotation().prop_map(|r| (Some(r), None)),
        look_at.prop_map(|l| (None, Some(l))),
    ];
    (prop::option::of(xyz()), turn, prop::option::of(xyz()))
        .prop_filter_map("a valid transform", |(translation, (rotation, look_at), scale)| {
            TransformDesc::try_from(RawTransform {
                translation,
                rotation,
                look_at,
                scale,
            })
            .ok()
        })
        .boxed()
}

fn mesh() -> BoxedStrategy<MeshDesc> {
    let count = || prop_oneof![3 => 0u32..64, 1 => any::<u32>()];
    prop_oneof![
        (count(), count()).prop_map(|(sectors, stacks)| MeshDesc::Sphere { sectors, stacks }),
        (finite(), finite(), count(), count()).prop_map(|(major, minor, major_segments, minor_segments)| {
            MeshDesc::Torus {
                major,
                minor,
                major_segments,
                minor_segments,
            }
        }),
        Just(MeshDesc::Cube),
        (finite(), count()).prop_map(|(size, subdivisions)| MeshDesc::Plane { size, subdivisions }),
        text().prop_map(|path| MeshDesc::Gltf { path }),
    ]
    .boxed()
}

/// Any short text: quotes, backslashes, newlines and other characters that need escaping included.
fn text() -> BoxedStrategy<String> {
    prop_oneof!["(?s).{0,12}", "[a-z/._\"\\\\ ]{0,12}"].boxed()
}

fn texture() -> BoxedStrategy<TextureDesc> {
    let image = prop_oneof![
        text().prop_map(|path| ImageDesc::File { path }),
        (
            any::<u32>(),
            any::<u32>(),
            any::<(u8, u8, u8, u8)>(),
            any::<(u8, u8, u8, u8)>()
        )
            .prop_map(|(size, squares, a, b)| ImageDesc::Checkerboard { size, squares, a, b }),
    ];
    let wrap = || prop_oneof![Just(Wrap::Repeat), Just(Wrap::MirroredRepeat), Just(Wrap::ClampToEdge)];
    let filter = || prop_oneof![Just(Filter::Nearest), Just(Filter::Linear)];
    (image, wrap(), wrap(), filter(), filter(), prop::option::of(filter()))
        .prop_map(
            |(image, wrap_u, wrap_v, mag_filter, min_filter, mipmap_filter)| TextureDesc {
                image,
                wrap_u,
                wrap_v,
                mag_filter,
                min_filter,
                mipmap_filter,
            },
        )
        .boxed()
}

fn material() -> BoxedStrategy<MaterialDesc> {
    let colour = || rgba(MAX_COLOUR, MAX_COLOUR);
    let model = prop_oneof![
        Just(SpecularModel::Phong),
        Just(SpecularModel::BlinnPhong),
        Just(SpecularModel::BlinnPhongMatched)
    ];
    let alpha_mode = prop_oneof![
        Just(AlphaMode::Auto),
        Just(AlphaMode::Blend),
        within(0.0, 1.0).prop_map(|cutoff| AlphaMode::Mask { cutoff }),
    ];
    let colours = (colour(), rgba(MAX_COLOUR, 1.0), colour(), colour());
    let flags = (any::<bool>(), any::<bool>(), any::<bool>());
    let params = rgba(MAX_COLOUR, MAX_COLOUR);
    (colours, within(0.0, f64::MAX), (model, params), alpha_mode, flags)
        .prop_filter_map(
            "a valid material",
            |((ambient, diffuse, specular, emission), shininess, (specular_model, model_params), alpha_mode, flags)| {
                let (cull_back_faces, two_sided, tinted_emission) = flags;
                MaterialDesc::try_from(RawMaterial {
                    ambient,
                    diffuse,
                    specular,
                    shininess,
                    specular_model,
                    model_params,
                    cull_back_faces,
                    two_sided,
                    emission,
                    alpha_mode,
                    tinted_emission,
                })
                .ok()
            },
        )
        .boxed()
}

fn light() -> BoxedStrategy<LightDesc> {
    let colour = || rgba(MAX_COLOUR, MAX_COLOUR);
    let attenuation = (within(0.0, f64::MAX), within(0.0, f64::MAX), within(0.0, f64::MAX));
    let spot =
        (xyz(), within(0.0, 90.0), within(0.0, 128.0)).prop_map(|(direction, cutoff_degrees, exponent)| SpotDesc {
            direction,
            cutoff_degrees,
            exponent,
        });
    let shape = (
        xyz(),
        any::<bool>(),
        prop::option::of(spot),
        prop::option::of(within(0.0, f64::MAX)),
    );
    ((colour(), colour(), colour()), attenuation, shape, any::<bool>())
        .prop_filter_map(
            "a valid light",
            |((ambient, diffuse, specular), attenuation, ((x, y, z), point, spot, range), enabled)| {
                LightDesc::try_from(RawLight {
                    position: (x, y, z, if point { 1.0 } else { 0.0 }),
                    ambient,
                    diffuse,
                    specular,
                    attenuation,
                    spot: spot.filter(|_| point),
                    range,
                    enabled,
                })
                .ok()
            },
        )
        .boxed()
}

fn camera() -> BoxedStrategy<CameraDesc> {
    let viewer = prop_oneof![Just(Viewer::Local), Just(Viewer::Infinite)];
    let msaa = prop_oneof![Just(1u32), Just(4)];
    let detail = prop_oneof![
        Just(crate::Detail::Fixed),
        within(0.0, f64::MAX).prop_map(crate::Detail::MaxError)
    ];
    (
        within(0.0, 180.0),
        within(0.0, f64::MAX),
        within(0.0, f64::MAX),
        viewer,
        msaa,
        detail,
    )
        .prop_filter_map("a valid camera", |(fov_y_degrees, a, b, viewer, msaa, detail)| {
            CameraDesc::try_from(RawCamera {
                fov_y_degrees,
                near: a.min(b),
                far: a.max(b),
                viewer,
                msaa,
                detail,
            })
            .ok()
        })
        .boxed()
}

fn shading() -> BoxedStrategy<ShadingMode> {
    prop_oneof![
        Just(ShadingMode::Flat),
        Just(ShadingMode::Gouraud),
        Just(ShadingMode::Phong)
    ]
    .boxed()
}

/// A node without children.
fn leaf() -> BoxedStrategy<NodeDesc> {
    use prop::option::of;
    let drawable = (of(mesh()), of(material()), shading(), of(texture()));
    (of(text()), transform(), drawable, of(light()), of(camera()))
        .prop_map(
            |(name, transform, (mesh, material, shading, texture), light, camera)| NodeDesc {
                name,
                transform,
                mesh,
                material,
                shading,
                texture,
                light,
                camera,
                children: Vec::new(),
            },
        )
        .boxed()
}

/// A tree of nodes up to three levels below the root, up to three children each.
fn node() -> BoxedStrategy<NodeDesc> {
    leaf()
        .prop_recursive(3, 24, 3, |inner| {
            (leaf(), prop::collection::vec(inner, 0..=3)).prop_map(|(node, children)| NodeDesc { children, ..node })
        })
        .boxed()
}

fn has_camera(nodes: &[NodeDesc]) -> bool {
    nodes.iter().any(|n| n.camera.is_some() || has_camera(&n.children))
}

/// Any valid scene: image size, encoding, background, global ambient and one to three root trees, with a camera
/// put on the first root where none was generated.
pub(super) fn scene() -> impl Strategy<Value = SceneFile> {
    let image = (1u32..=16_384, 1u32..=16_384).prop_map(|(width, height)| ImageSize { width, height });
    let encoding = prop_oneof![Just(OutputEncoding::Classic), Just(OutputEncoding::Srgb)];
    let colour = || rgba(f64::MAX, f64::MAX).prop_map(|c| Colour(c.into()));
    let nodes = prop::collection::vec(node(), 1..=3);
    (image, encoding, colour(), colour(), nodes, camera()).prop_map(
        |(image, encoding, background, global_ambient, mut nodes, camera)| {
            if !has_camera(&nodes) {
                nodes[0].camera = Some(camera);
            }
            SceneFile {
                path: PathBuf::from("generated.ron"),
                desc: SceneDesc {
                    image,
                    encoding,
                    background,
                    global_ambient,
                    nodes,
                },
            }
        },
    )
}
