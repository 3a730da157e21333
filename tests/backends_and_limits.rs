//! What the renderer does at the edges of a device: flat shading the same under either provoking-vertex
//! convention, a mesh over the storage-binding limit split into chunks, textures and images over the adapter's or
//! the memory budget's limits refused with their names and numbers, and a lost device replaced without losing
//! anything. Each runs on every GPU backend present.

mod common;

use common::*;
use glam::{DQuat, DVec3};
use glint_reference::Mask;
use glint_scene::mesh::primitives;
use glint_scene::prelude::*;
use glint_scene::{BaseColourTexture, Filter, Sampler, Wrap};

/// A shiny sphere of `sectors`×`stacks` in `mode`, under a point light, seen from the front.
fn sphere_scene(sectors: u32, stacks: u32, mode: ShadingMode) -> (bevy_app::App, bevy_ecs::entity::Entity) {
    let (mut app, camera) = app_with_camera(DVec3::new(0.0, 0.4, 3.2));
    spawn_object(
        &mut app,
        primitives::uv_sphere(sectors, stacks).unwrap(),
        Transform::IDENTITY.with_rotation(DQuat::from_rotation_x(0.4)),
        shiny(SpecularModel::Phong, 20.0),
        mode,
    );
    app.world_mut()
        .spawn((Light::point(), Transform::from_xyz(1.5, 1.0, 2.5)));
    app.update();
    (app, camera)
}

fn assert_within_one_step(label: &str, stats: &glint_reference::DiffStats) {
    assert!(stats.max <= 1.0, "{label}: {stats}");
}

fn flat_spheres_match_the_reference_with_a_constant_colour_per_triangle() {
    let mut renderer = gpu();
    let (app, camera) = sphere_scene(12, 8, ShadingMode::Flat);
    let (image, reference) = render_both(&mut renderer, &app, camera);
    let mask = Mask::triangle_interiors(&reference, 1);
    assert_within_one_step("flat sphere", &compare("flat sphere", &image, &reference, &mask));
}

fn a_mesh_over_the_storage_binding_limit_renders_in_chunks_like_the_reference() {
    // 64 KiB bindings: the 128×64 sphere's 8,385 positions (98 KiB) and 49,152 indices (192 KiB) are over it.
    let mut renderer = gpu_with_limits(|limits| limits.max_storage_buffer_binding_size = 64 << 10);
    for mode in ShadingMode::ALL {
        let (app, camera) = sphere_scene(128, 64, mode);
        let (image, reference) = render_both(&mut renderer, &app, camera);
        let mask = match mode {
            ShadingMode::Flat => Mask::triangle_interiors(&reference, 1),
            _ => Mask::covered(&reference),
        };
        let label = format!("chunked {}", mode.name());
        assert_within_one_step(&label, &compare(&label, &image, &reference, &mask));
    }
}

fn a_texture_over_the_adapters_largest_side_is_refused_naming_it_and_the_limit() {
    let mut renderer = gpu_with_limits(|limits| limits.max_texture_dimension_2d = 256);
    let (mut app, camera) = sphere_scene(16, 8, ShadingMode::Phong);
    let texture = app
        .world_mut()
        .resource_mut::<Textures>()
        .add(Texture::checkerboard(512, 8, [255; 4], [0, 0, 0, 255]).unwrap());
    let sphere = app
        .world_mut()
        .query_filtered::<bevy_ecs::entity::Entity, bevy_ecs::query::With<MeshHandle>>()
        .single(app.world())
        .unwrap();
    let sampler = Sampler::single_level(Wrap::Repeat, Wrap::Repeat, Filter::Linear);
    app.world_mut()
        .entity_mut(sphere)
        .insert(BaseColourTexture { texture, sampler });
    app.update();
    let Err(error) = renderer.render(app.world(), camera) else {
        panic!("a texture over the adapter's limit rendered");
    };
    let error = error.to_string();
    println!("{error}");
    for part in [
        &format!("texture {}", texture.index()),
        "512×512",
        "256",
        "largest texture side",
    ] {
        assert!(error.contains(part), "'{part}' is missing from: {error}");
    }
}

fn an_image_over_the_memory_budget_is_refused_with_its_size_and_the_budget() {
    let mut renderer = gpu();
    // 256 KiB: the 192×192 test image takes 576 KiB.
    renderer.set_image_memory_budget(1 << 18);
    let (app, camera) = sphere_scene(16, 8, ShadingMode::Phong);
    let Err(error) = renderer.render(app.world(), camera) else {
        panic!("an image over the budget rendered");
    };
    let error = error.to_string();
    println!("{error}");
    let bytes = glint_render::limits::image_bytes(WIDTH, HEIGHT, 1);
    for part in [format!("{WIDTH}×{HEIGHT}"), bytes.to_string(), (1u64 << 18).to_string()] {
        assert!(error.contains(&part), "'{part}' is missing from: {error}");
    }
    // Within the budget again, the same renderer draws.
    renderer.set_image_memory_budget(glint_render::limits::IMAGE_MEMORY_BUDGET);
    renderer.render(app.world(), camera).unwrap();
}

fn a_lost_device_is_replaced_and_the_next_frame_is_the_same_image() {
    let mut renderer = gpu();
    let (mut app, camera) = sphere_scene(24, 12, ShadingMode::Gouraud);
    // A textured Phong cube too, so that meshes, textures, samplers and both pipelines are rebuilt.
    let texture = app
        .world_mut()
        .resource_mut::<Textures>()
        .add(Texture::checkerboard(64, 8, [250, 170, 60, 255], [40, 120, 200, 255]).unwrap());
    let cube = spawn_object(
        &mut app,
        primitives::cube(),
        Transform::from_xyz(0.8, -0.5, 0.6).with_scale(DVec3::splat(0.3)),
        shiny(SpecularModel::BlinnPhong, 30.0),
        ShadingMode::Phong,
    );
    let sampler = Sampler::single_level(Wrap::Repeat, Wrap::Repeat, Filter::Linear);
    app.world_mut()
        .entity_mut(cube)
        .insert(BaseColourTexture { texture, sampler });
    app.update();
    let before = renderer.render(app.world(), camera).unwrap();
    renderer.context().device.destroy();
    let after = renderer.render(app.world(), camera).unwrap();
    assert_eq!(renderer.device_losses(), 1, "the renderer noticed the loss once");
    let everywhere = Mask::all(WIDTH, HEIGHT);
    let stats = glint_reference::compare(&after, &before, &everywhere).unwrap();
    println!("after the loss against before: {stats}");
    assert!(stats.max <= 1.0, "{stats}");
    // And it goes on drawing on the new device (the first frame there lit its Gouraud and flat objects in their
    // draws, this one reads them from the 16-bit lighting cache: a pixel may round to the neighbouring level).
    let again = renderer.render(app.world(), camera).unwrap();
    let stats = glint_reference::compare(&again, &after, &everywhere).unwrap();
    assert!(stats.max <= 1.0, "{stats}");
}

on_each_backend!(
    flat_spheres_match_the_reference_with_a_constant_colour_per_triangle,
    a_mesh_over_the_storage_binding_limit_renders_in_chunks_like_the_reference,
    a_texture_over_the_adapters_largest_side_is_refused_naming_it_and_the_limit,
    an_image_over_the_memory_budget_is_refused_with_its_size_and_the_budget,
    a_lost_device_is_replaced_and_the_next_frame_is_the_same_image,
);
