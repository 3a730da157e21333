//! Vertex colours and base-colour textures: the GPU against the f64 reference in every shading mode (textured,
//! vertex-coloured, both, masked and blended), the texture's orientation on screen, and vertex colours against
//! their exact interpolation.

mod common;

use bevy_app::App;
use bevy_ecs::entity::Entity;
use common::*;
use glam::{DQuat, DVec3, DVec4, Vec2, Vec3, Vec4};
use glint_reference::Mask;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;
use glint_scene::{AlphaMode, BaseColourTexture, Filter, Sampler, Wrap};

/// A 64×64 texture of 8×8 squares, warm orange and cool blue-green (sRGB), opaque.
fn checker() -> Texture {
    Texture::checkerboard(64, 8, [250, 170, 60, 255], [40, 120, 200, 255]).unwrap()
}

/// The same squares, the second kind transparent (alpha 0) and the first opaque.
fn holes() -> Texture {
    Texture::checkerboard(64, 8, [250, 170, 60, 255], [40, 120, 200, 0]).unwrap()
}

/// A colour per vertex from its position: RGB = (p + 1)/2, alpha 1.
fn with_position_colours(mesh: Mesh) -> Mesh {
    let colours = mesh
        .positions()
        .iter()
        .map(|p| ((*p + Vec3::ONE) * 0.5).extend(1.0))
        .collect();
    mesh.with_colours(colours).unwrap()
}

fn add_texture(app: &mut App, texture: Texture, filter: Filter) -> BaseColourTexture {
    let handle = app.world_mut().resource_mut::<Textures>().add(texture);
    BaseColourTexture {
        texture: handle,
        sampler: Sampler {
            wrap_u: Wrap::Repeat,
            wrap_v: Wrap::ClampToEdge,
            mag_filter: filter,
            min_filter: filter,
            mipmap_filter: Some(Filter::Linear),
        },
    }
}

fn spawn_key_light(app: &mut App) {
    let light = Light::point()
        .with_colours(DVec4::new(0.15, 0.15, 0.15, 1.0), DVec4::ONE, DVec4::ONE)
        .unwrap();
    app.world_mut().spawn((light, Transform::from_xyz(1.5, 2.0, 3.0)));
}

/// What a comparison scene carries.
#[derive(Debug, Clone, Copy)]
struct Case {
    mode: ShadingMode,
    textured: bool,
    coloured: bool,
    alpha: AlphaMode,
}

/// Renders a sphere (tilted, so that the texture's seam and poles show) with the case's texture and colours in
/// front of a plane, on the GPU and in the reference, and compares them over triangle interiors (eroded by 1 px).
fn compare_case(case: Case) -> glint_reference::DiffStats {
    let mut renderer = gpu();
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.8, 4.5));
    let mut mesh = primitives::uv_sphere(32, 16).unwrap();
    if case.coloured {
        mesh = with_position_colours(mesh);
    }
    let material = shiny(SpecularModel::BlinnPhong, 30.0)
        .with_alpha_mode(case.alpha)
        .unwrap();
    let sphere = spawn_object(
        &mut app,
        mesh,
        Transform::IDENTITY.with_rotation(DQuat::from_rotation_x(0.6) * DQuat::from_rotation_y(0.4)),
        material.with_faces(!matches!(case.alpha, AlphaMode::Mask { .. }), false),
        case.mode,
    );
    if case.textured {
        let texture = if matches!(case.alpha, AlphaMode::Auto) {
            checker()
        } else {
            holes()
        };
        let binding = add_texture(&mut app, texture, Filter::Linear);
        app.world_mut().entity_mut(sphere).insert(binding);
    }
    let backdrop = Material::new(
        DVec4::new(0.1, 0.1, 0.1, 1.0),
        DVec4::new(0.5, 0.5, 0.5, 1.0),
        DVec4::ZERO,
        1.0,
        SpecularModel::Phong,
    )
    .unwrap();
    let plane = Transform::from_xyz(0.0, 0.0, -2.0).with_rotation(DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2));
    spawn_object(
        &mut app,
        primitives::plane(8.0, 1).unwrap(),
        plane,
        backdrop,
        ShadingMode::Phong,
    );
    spawn_key_light(&mut app);
    app.update();
    let (gpu_image, reference) = render_both(&mut renderer, &app, camera);
    let stats = compare(
        &format!("{case:?}"),
        &gpu_image,
        &reference,
        &Mask::triangle_interiors(&reference, 1),
    );
    assert!(stats.pixels > 5000, "{case:?}: {} pixels to judge", stats.pixels);
    stats
}

fn modes() -> [ShadingMode; 3] {
    [ShadingMode::Flat, ShadingMode::Gouraud, ShadingMode::Phong]
}

fn textured_and_vertex_coloured_objects_match_the_reference_in_every_mode() {
    for mode in modes() {
        for (textured, coloured) in [(true, false), (false, true), (true, true)] {
            let stats = compare_case(Case {
                mode,
                textured,
                coloured,
                alpha: AlphaMode::Auto,
            });
            assert!(
                stats.share_within(1.0) >= 0.995,
                "{mode:?} {textured} {coloured}: {stats}"
            );
            assert!(stats.max <= 3.0, "{mode:?} {textured} {coloured}: {stats}");
        }
    }
}

fn alpha_masks_and_blended_textures_match_the_reference() {
    for mode in modes() {
        for alpha in [AlphaMode::Mask { cutoff: 0.5 }, AlphaMode::Blend] {
            let stats = compare_case(Case {
                mode,
                textured: true,
                coloured: true,
                alpha,
            });
            // Where the filtered alpha crosses the cut-off, a pixel may be kept on one side and discarded on the
            // other: a thin line along the holes' edges, so the share is lower than for opaque surfaces.
            let share = if matches!(alpha, AlphaMode::Mask { .. }) {
                0.99
            } else {
                0.995
            };
            assert!(stats.share_within(1.0) >= share, "{mode:?} {alpha:?}: {stats}");
        }
    }
}

/// A plane seen from straight above (orthographic, −Z up on screen) showing a 2×2 texture of four colours with the
/// nearest filter: each quarter of the image shows the texel glTF's convention puts there ((0, 0) top left).
fn the_texture_appears_upright_with_its_first_texel_top_left() {
    let mut renderer = gpu();
    let mut app = App::new();
    app.add_plugins(glint::DefaultPlugins);
    let camera = Camera::orthographic(1.0, 1.0, 0.1, 10.0, WIDTH, HEIGHT).unwrap();
    let pose = Transform::looking_at(DVec3::new(0.0, 5.0, 0.0), DVec3::ZERO, DVec3::NEG_Z).unwrap();
    let camera = app.world_mut().spawn((camera, pose)).id();
    #[rustfmt::skip]
    let texels = vec![
        255, 0, 0, 255,    0, 255, 0, 255,
        0, 0, 255, 255,    255, 255, 255, 255,
    ];
    let binding = add_texture(&mut app, Texture::new(2, 2, texels).unwrap(), Filter::Nearest);
    // Only emission-free ambient light: colour = global ambient · ambient · texel, exactly the texel.
    app.insert_resource(GlobalAmbient(DVec4::ONE));
    let material = Material::new(DVec4::ONE, DVec4::ONE, DVec4::ZERO, 1.0, SpecularModel::Phong).unwrap();
    for mode in modes() {
        let entity = spawn_object(
            &mut app,
            primitives::plane(2.0, 2).unwrap(),
            Transform::IDENTITY,
            material,
            mode,
        );
        app.world_mut().entity_mut(entity).insert(binding);
        app.update();
        let image = renderer.render(app.world(), camera).unwrap();
        let at = |fx: f64, fy: f64| {
            let p = image.get_pixel((fx * f64::from(WIDTH)) as u32, (fy * f64::from(HEIGHT)) as u32);
            [p[0], p[1], p[2]]
        };
        assert_eq!(at(0.25, 0.25), [255, 0, 0], "{mode:?}: top left");
        assert_eq!(at(0.75, 0.25), [0, 255, 0], "{mode:?}: top right");
        assert_eq!(at(0.25, 0.75), [0, 0, 255], "{mode:?}: bottom left");
        assert_eq!(at(0.75, 0.75), [255, 255, 255], "{mode:?}: bottom right");
        app.world_mut().despawn(entity);
    }
}

/// Spawns a triangle with red, green and blue corners under ambient light only (colour = vertex colour exactly),
/// seen head-on; returns the app, camera and the corners' screen positions.
fn rgb_triangle(mode: ShadingMode) -> (App, Entity) {
    let mut app = App::new();
    app.add_plugins(glint::DefaultPlugins);
    let camera = Camera::orthographic(1.0, 1.0, 0.1, 10.0, WIDTH, HEIGHT).unwrap();
    let camera = app.world_mut().spawn((camera, Transform::from_xyz(0.0, 0.0, 5.0))).id();
    let positions = vec![
        Vec3::new(-0.9, -0.9, 0.0),
        Vec3::new(0.9, -0.9, 0.0),
        Vec3::new(0.0, 0.9, 0.0),
    ];
    let mesh = Mesh::new(positions, vec![Vec3::Z; 3], vec![0, 1, 2])
        .unwrap()
        .with_colours(vec![
            Vec4::new(1.0, 0.0, 0.0, 1.0),
            Vec4::new(0.0, 1.0, 0.0, 1.0),
            Vec4::new(0.0, 0.0, 1.0, 1.0),
        ])
        .unwrap()
        .with_texture_coordinates(vec![Vec2::ZERO; 3])
        .unwrap();
    app.insert_resource(GlobalAmbient(DVec4::ONE));
    let material = Material::new(DVec4::ONE, DVec4::ONE, DVec4::ZERO, 1.0, SpecularModel::Phong).unwrap();
    spawn_object(&mut app, mesh, Transform::IDENTITY, material, mode);
    app.update();
    (app, camera)
}

/// Barycentric weights of pixel (x, y)'s centre in the triangle of [`rgb_triangle`] (orthographic, so screen
/// weights are the surface's).
fn weights(x: u32, y: u32) -> [f64; 3] {
    let px = (f64::from(x) + 0.5) / f64::from(WIDTH) * 2.0 - 1.0;
    let py = 1.0 - (f64::from(y) + 0.5) / f64::from(HEIGHT) * 2.0;
    let (a, b, c) = ((-0.9, -0.9), (0.9, -0.9), (0.0, 0.9));
    let area = (b.0 - a.0) * (c.1 - a.1) - (c.0 - a.0) * (b.1 - a.1);
    let wa = ((b.0 - px) * (c.1 - py) - (c.0 - px) * (b.1 - py)) / area;
    let wb = ((c.0 - px) * (a.1 - py) - (a.0 - px) * (c.1 - py)) / area;
    [wa, wb, 1.0 - wa - wb]
}

fn vertex_colours_interpolate_exactly_and_flat_shading_takes_their_mean() {
    let mut renderer = gpu();
    for mode in modes() {
        let (app, camera) = rgb_triangle(mode);
        let image = renderer.render(app.world(), camera).unwrap();
        let mut worst: f64 = 0.0;
        let mut inside = 0;
        for (x, y, p) in image.enumerate_pixels() {
            let w = weights(x, y);
            // Well inside the triangle only: its edges belong to the rasteriser's tie rule, not to this test.
            if w.iter().any(|&w| w < 0.02) {
                continue;
            }
            inside += 1;
            let expected = match mode {
                ShadingMode::Flat => [1.0 / 3.0; 3],
                ShadingMode::Gouraud | ShadingMode::Phong => w,
            };
            for k in 0..3 {
                worst = worst.max((f64::from(p[k]) - expected[k] * 255.0).abs());
            }
        }
        println!("{mode:?}: {inside} pixels, worst difference from the exact colour {worst:.2}/255");
        assert!(inside > 5000);
        assert!(worst <= 1.0, "{mode:?}: {worst}/255");
    }
}

fn a_texture_without_texture_coordinates_or_missing_from_the_store_is_an_error_not_a_panic() {
    let mut renderer = gpu();
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.0, 4.0));
    let bare = Mesh::new(vec![Vec3::ZERO, Vec3::X, Vec3::Y], vec![Vec3::Z; 3], vec![0, 1, 2]).unwrap();
    let entity = spawn_object(
        &mut app,
        bare,
        Transform::IDENTITY,
        Material::default(),
        ShadingMode::Phong,
    );
    let binding = add_texture(&mut app, checker(), Filter::Linear);
    app.world_mut().entity_mut(entity).insert(binding);
    app.update();
    let gpu_error = renderer.render(app.world(), camera).unwrap_err().to_string();
    assert!(gpu_error.contains("texture coordinates"), "{gpu_error}");
    let reference_error = glint_reference::render(app.world(), camera).unwrap_err().to_string();
    assert!(reference_error.contains("texture coordinates"), "{reference_error}");

    let mesh = primitives::plane(1.0, 1).unwrap();
    let handle = app.world_mut().resource_mut::<Meshes>().add(mesh);
    let mut unknown = binding;
    unknown.texture = {
        let mut other = Textures::default();
        other.add(checker());
        other.add(checker())
    };
    app.world_mut().entity_mut(entity).insert((handle, unknown));
    app.update();
    let gpu_error = renderer.render(app.world(), camera).unwrap_err().to_string();
    assert!(gpu_error.contains("Textures store"), "{gpu_error}");
    let reference_error = glint_reference::render(app.world(), camera).unwrap_err().to_string();
    assert!(reference_error.contains("Textures store"), "{reference_error}");
}

/// A checkerboard floor running to the horizon (a 256×256 texture of 8×8 squares repeated twice across an 8×8
/// floor): near the camera the texture is magnified, far away minified by up to hundreds of texels per pixel,
/// through every mipmap level. The GPU's level of detail (from 2×2-quad differences) and filtering match the
/// reference's for each mipmap mode, the linear blend between levels up to the GPU's precision.
fn minified_textures_match_the_reference_for_every_mipmap_mode() {
    let mut renderer = gpu();
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.6, 4.0));
    let texture = Texture::checkerboard(256, 8, [240, 240, 240, 255], [30, 60, 160, 255]).unwrap();
    let handle = app.world_mut().resource_mut::<Textures>().add(texture);
    let mut floor = primitives::plane(8.0, 1).unwrap();
    let uvs = floor.texture_coordinates().unwrap().iter().map(|t| *t * 2.0).collect();
    floor = floor.with_texture_coordinates(uvs).unwrap();
    app.insert_resource(GlobalAmbient(DVec4::ONE));
    let opaque_black = DVec4::new(0.0, 0.0, 0.0, 1.0);
    let material = Material::new(DVec4::ONE, opaque_black, DVec4::ZERO, 1.0, SpecularModel::Phong).unwrap();
    let entity = spawn_object(
        &mut app,
        floor,
        Transform::from_xyz(0.0, 0.0, -2.0),
        material,
        ShadingMode::Phong,
    );
    for mipmap_filter in [Some(Filter::Linear), Some(Filter::Nearest), None] {
        let sampler = Sampler {
            mipmap_filter,
            ..Sampler::default()
        };
        app.world_mut().entity_mut(entity).insert(BaseColourTexture {
            texture: handle,
            sampler,
        });
        app.update();
        let (gpu_image, reference) = render_both(&mut renderer, &app, camera);
        let stats = compare(
            &format!("floor, mipmaps {mipmap_filter:?}"),
            &gpu_image,
            &reference,
            &Mask::object_interiors(&reference, 1),
        );
        assert!(stats.pixels > 10_000, "{stats}");
        if mipmap_filter == Some(Filter::Linear) {
            // The level choice agrees exactly (nearest-mipmap below); the blend between two levels is off by a
            // few 1/255 where the GPU's λ fraction is approximate (lavapipe: max 3/255, 9% of pixels over 1/255).
            assert!(stats.percentile(0.99) <= 3.0 && stats.max <= 6.0, "trilinear: {stats}");
        } else {
            assert!(stats.share_within(1.0) >= 0.995, "mipmaps {mipmap_filter:?}: {stats}");
        }
    }
}

on_each_backend!(
    textured_and_vertex_coloured_objects_match_the_reference_in_every_mode,
    alpha_masks_and_blended_textures_match_the_reference,
    the_texture_appears_upright_with_its_first_texel_top_left,
    vertex_colours_interpolate_exactly_and_flat_shading_takes_their_mean,
    a_texture_without_texture_coordinates_or_missing_from_the_store_is_an_error_not_a_panic,
    minified_textures_match_the_reference_for_every_mipmap_mode,
);
