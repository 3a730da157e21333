//! Textures on the GPU: each `Texture` uploaded once with its mipmap levels as `Rgba8UnormSrgb` (decoded to linear
//! when sampled, before filtering, as `glint_scene::texture` specifies), one `wgpu::Sampler` per `Sampler`, and one
//! bind group (group 2) per texture and sampler pair — through a view of level 0 alone for a sampler without
//! mipmaps, so that its minification filter still applies where λ > 0; untextured draws bind a 1×1 white
//! placeholder.

use std::collections::HashMap;

use bevy_ecs::world::WorldId;
use glint_scene::{BaseColourTexture, Filter, Sampler, Texture, TextureHandle, Textures, Wrap};

/// Every texture uploaded so far, from one world (a `TextureHandle` indexes that world's `Textures`).
pub struct TextureStore {
    views: HashMap<TextureHandle, Views>,
    samplers: HashMap<Sampler, wgpu::Sampler>,
    groups: HashMap<BaseColourTexture, wgpu::BindGroup>,
    placeholder: wgpu::BindGroup,
    world: Option<WorldId>,
    /// `Textures::released` when the store last swept itself.
    released_seen: u64,
}

fn address_mode(wrap: Wrap) -> wgpu::AddressMode {
    match wrap {
        Wrap::Repeat => wgpu::AddressMode::Repeat,
        Wrap::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
        Wrap::ClampToEdge => wgpu::AddressMode::ClampToEdge,
    }
}

fn filter_mode(filter: Filter) -> wgpu::FilterMode {
    match filter {
        Filter::Nearest => wgpu::FilterMode::Nearest,
        Filter::Linear => wgpu::FilterMode::Linear,
    }
}

fn create_sampler(device: &wgpu::Device, sampler: Sampler) -> wgpu::Sampler {
    let mipmap_filter = match sampler.mipmap_filter {
        Some(Filter::Linear) => wgpu::MipmapFilterMode::Linear,
        Some(Filter::Nearest) | None => wgpu::MipmapFilterMode::Nearest,
    };
    device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("glint base colour"),
        address_mode_u: address_mode(sampler.wrap_u),
        address_mode_v: address_mode(sampler.wrap_v),
        mag_filter: filter_mode(sampler.mag_filter),
        min_filter: filter_mode(sampler.min_filter),
        mipmap_filter,
        ..Default::default()
    })
}

/// An uploaded texture: a view of every level, and one of level 0 alone (they keep the texture alive).
struct Views {
    all: wgpu::TextureView,
    base: wgpu::TextureView,
    /// Bytes of every level.
    bytes: u64,
}

fn upload(device: &wgpu::Device, queue: &wgpu::Queue, texture: &Texture) -> Views {
    let levels = texture.levels();
    let gpu = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("glint base colour"),
        size: wgpu::Extent3d {
            width: texture.width(),
            height: texture.height(),
            depth_or_array_layers: 1,
        },
        mip_level_count: levels.len() as u32,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8UnormSrgb,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    for (k, level) in levels.iter().enumerate() {
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &gpu,
                mip_level: k as u32,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            level.rgba8(),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * level.width()),
                rows_per_image: Some(level.height()),
            },
            wgpu::Extent3d {
                width: level.width(),
                height: level.height(),
                depth_or_array_layers: 1,
            },
        );
    }
    Views {
        bytes: levels
            .iter()
            .map(|l| 4 * u64::from(l.width()) * u64::from(l.height()))
            .sum(),
        all: gpu.create_view(&Default::default()),
        base: gpu.create_view(&wgpu::TextureViewDescriptor {
            mip_level_count: Some(1),
            ..Default::default()
        }),
    }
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
        let views = upload(device, queue, &white);
        let sampler = create_sampler(device, Sampler::default());
        Self {
            placeholder: bind_group(device, layout, &views.all, &sampler),
            views: HashMap::new(),
            samplers: HashMap::new(),
            groups: HashMap::new(),
            world: None,
            released_seen: 0,
        }
    }

    /// Drops the GPU copies of textures the world's store has freed (and their bind groups). Costs nothing when the
    /// store freed nothing since the last sweep.
    pub fn sweep(&mut self, textures: &Textures) {
        if textures.released() == self.released_seen {
            return;
        }
        self.released_seen = textures.released();
        self.views.retain(|&handle, _| textures.get(handle).is_some());
        self.groups.retain(|binding, _| textures.get(binding.texture).is_some());
    }

    /// Bytes of the textures uploaded.
    pub fn bytes(&self) -> u64 {
        self.views.values().map(|v| v.bytes).sum()
    }

    /// Makes the store hold textures of `world`: switching worlds drops every texture of the previous one.
    pub fn use_world(&mut self, world: WorldId) {
        if self.world != Some(world) {
            self.views.clear();
            self.groups.clear();
            self.world = Some(world);
            self.released_seen = 0;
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
        let views = self
            .views
            .entry(binding.texture)
            .or_insert_with(|| upload(device, queue, texture));
        let view = if binding.sampler.mipmap_filter.is_some() {
            &views.all
        } else {
            &views.base
        };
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
