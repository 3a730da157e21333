//! Textures on the GPU: each `Texture` uploaded once as `Rgba8UnormSrgb` (decoded to linear when sampled, before
//! filtering, as `glint_scene::texture` specifies), one `wgpu::Sampler` per `Sampler`, and one bind group (group 2)
//! per texture and sampler pair; untextured draws bind a 1×1 white placeholder.

use std::collections::HashMap;

use bevy_ecs::world::WorldId;
use glint_scene::{BaseColourTexture, Filter, Sampler, Texture, TextureHandle, Wrap};

/// Every texture uploaded so far, from one world (a `TextureHandle` indexes that world's `Textures`).
pub struct TextureStore {
    views: HashMap<TextureHandle, wgpu::TextureView>,
    samplers: HashMap<Sampler, wgpu::Sampler>,
    groups: HashMap<BaseColourTexture, wgpu::BindGroup>,
    placeholder: wgpu::BindGroup,
    world: Option<WorldId>,
}

fn address_mode(wrap: Wrap) -> wgpu::AddressMode {
    match wrap {
        Wrap::Repeat => wgpu::AddressMode::Repeat,
        Wrap::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
        Wrap::ClampToEdge => wgpu::AddressMode::ClampToEdge,
    }
}

fn create_sampler(device: &wgpu::Device, sampler: Sampler) -> wgpu::Sampler {
    let filter = match sampler.filter {
        Filter::Nearest => wgpu::FilterMode::Nearest,
        Filter::Linear => wgpu::FilterMode::Linear,
    };
    device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("glint base colour"),
        address_mode_u: address_mode(sampler.wrap_u),
        address_mode_v: address_mode(sampler.wrap_v),
        mag_filter: filter,
        min_filter: filter,
        ..Default::default()
    })
}

fn upload(device: &wgpu::Device, queue: &wgpu::Queue, texture: &Texture) -> wgpu::TextureView {
    let size = wgpu::Extent3d {
        width: texture.width(),
        height: texture.height(),
        depth_or_array_layers: 1,
    };
    let gpu = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("glint base colour"),
        size,
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8UnormSrgb,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    queue.write_texture(
        gpu.as_image_copy(),
        texture.rgba8(),
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(4 * texture.width()),
            rows_per_image: Some(texture.height()),
        },
        size,
    );
    gpu.create_view(&Default::default())
}

fn bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    view: &wgpu::TextureView,
    sampler: &wgpu::Sampler,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("glint base colour"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::TextureView(view),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::Sampler(sampler),
            },
        ],
    })
}

impl TextureStore {
    /// An empty store with the white placeholder uploaded.
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue, layout: &wgpu::BindGroupLayout) -> Self {
        let white = Texture::new(1, 1, vec![255; 4]).expect("a 1×1 texture is valid");
        let view = upload(device, queue, &white);
        let sampler = create_sampler(device, Sampler::default());
        Self {
            placeholder: bind_group(device, layout, &view, &sampler),
            views: HashMap::new(),
            samplers: HashMap::new(),
            groups: HashMap::new(),
            world: None,
        }
    }

    /// Makes the store hold textures of `world`: switching worlds drops every texture of the previous one.
    pub fn use_world(&mut self, world: WorldId) {
        if self.world != Some(world) {
            self.views.clear();
            self.groups.clear();
            self.world = Some(world);
        }
    }

    /// Uploads `texture` under `binding.texture` and makes the bind group for `binding`, unless there already.
    pub fn ensure(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        layout: &wgpu::BindGroupLayout,
        binding: BaseColourTexture,
        texture: &Texture,
    ) {
        if self.groups.contains_key(&binding) {
            return;
        }
        let view = self
            .views
            .entry(binding.texture)
            .or_insert_with(|| upload(device, queue, texture));
        let sampler = self
            .samplers
            .entry(binding.sampler)
            .or_insert_with(|| create_sampler(device, binding.sampler));
        let group = bind_group(device, layout, view, sampler);
        self.groups.insert(binding, group);
    }

    /// The bind group for a draw's texture, or the placeholder for an untextured draw.
    pub fn group(&self, binding: Option<BaseColourTexture>) -> &wgpu::BindGroup {
        binding.and_then(|b| self.groups.get(&b)).unwrap_or(&self.placeholder)
    }
}
