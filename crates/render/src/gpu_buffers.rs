//! Buffers kept from frame to frame: rewritten in place, reallocated only when they must grow, or shrink to what
//! the frame needs once that falls to a quarter of their size (so a scene that lost most of its objects gives the
//! memory back, and one that hovers near a size does not reallocate every frame).

use crate::unrolled_lights::FrameLights;

/// A storage or uniform buffer that grows by doubling and shrinks when a quarter would do.
pub struct GrowBuffer {
    label: &'static str,
    usage: wgpu::BufferUsages,
    buffer: wgpu::Buffer,
}

impl GrowBuffer {
    /// An empty buffer of 256 bytes.
    pub fn new(device: &wgpu::Device, label: &'static str, usage: wgpu::BufferUsages) -> Self {
        let usage = usage | wgpu::BufferUsages::COPY_DST;
        Self {
            label,
            usage,
            buffer: Self::allocate(device, label, usage, 256),
        }
    }

    fn allocate(device: &wgpu::Device, label: &str, usage: wgpu::BufferUsages, size: u64) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage,
            mapped_at_creation: false,
        })
    }

    /// Makes room for `bytes` from the start, reallocating (and returning true: what the buffer held is gone) when
    /// they do not fit or fill less than a quarter of the buffer.
    pub fn reserve(&mut self, device: &wgpu::Device, bytes: u64) -> bool {
        let needed = bytes.max(16).next_multiple_of(16);
        let size = needed.next_power_of_two().max(256);
        let reallocated = needed > self.buffer.size() || size * 4 <= self.buffer.size();
        if reallocated {
            self.buffer = Self::allocate(device, self.label, self.usage, size);
        }
        reallocated
    }

    /// Writes `bytes` at the start, reallocating (and returning true) when they do not fit or fill less than a
    /// quarter of the buffer.
    pub fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) -> bool {
        let reallocated = self.reserve(device, bytes.len() as u64);
        if !bytes.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytes);
        }
        reallocated
    }

    /// Writes `bytes` at byte `offset` of the existing buffer (the caller keeps it within what was written).
    pub fn write_at(&self, queue: &wgpu::Queue, offset: u64, bytes: &[u8]) {
        queue.write_buffer(&self.buffer, offset, bytes);
    }

    /// Writes what `upload` says: all records as [`Self::write`] does (true where it reallocated), or the given
    /// slots' records, one write per run of consecutive slots: a frame where everything moved is one copy, not one
    /// per record.
    pub fn write_slots(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, upload: SlotUpload) -> bool {
        let (records, record_size, slots) = match upload {
            SlotUpload::All(bytes) => return self.write(device, queue, bytes),
            SlotUpload::Slots {
                records,
                record_size,
                slots,
            } => (records, record_size, slots),
        };
        let mut sorted = slots.to_vec();
        sorted.sort_unstable();
        sorted.dedup();
        let mut k = 0;
        while k < sorted.len() {
            let mut end = k + 1;
            while end < sorted.len() && sorted[end] == sorted[end - 1] + 1 {
                end += 1;
            }
            let start = sorted[k] as usize * record_size;
            let stop = (sorted[end - 1] as usize + 1) * record_size;
            self.write_at(queue, start as u64, &records[start..stop]);
            k = end;
        }
        false
    }

    /// The buffer.
    pub fn buffer(&self) -> &wgpu::Buffer {
        &self.buffer
    }
}

/// Which records of a buffer of same-sized records (the object records, the light lists) an upload writes.
pub enum SlotUpload<'a> {
    /// All of them, from the start of the buffer.
    All(&'a [u8]),
    /// Records of `record_size` bytes at the given slots (the buffer already holds the others, at its size).
    Slots {
        /// Every record, of which only `slots` are written.
        records: &'a [u8],
        /// Size of one record.
        record_size: usize,
        /// Which records.
        slots: &'a [u32],
    },
}

/// Group 0 of every pipeline: the frame uniform, the lights, the object records and the objects' light lists, and
/// their bind group.
pub struct FrameBindings {
    frame: GrowBuffer,
    lights: GrowBuffer,
    objects: GrowBuffer,
    light_lists: GrowBuffer,
    /// The lights' uniform copy (binding 5, `unrolled_lights`).
    frame_lights: FrameLights,
    group: Option<wgpu::BindGroup>,
    /// The same buffers but the lighting cache, for the cache pass (`light_cache`).
    compute_group: Option<wgpu::BindGroup>,
    /// The lighting cache's generation the groups were made with.
    cache_generation: Option<u64>,
}

/// The lighting cache's buffers the render group binds (bindings 4, 6 and 7), with their generation, and the cache
/// pass's group 0 layout where the device has the pass.
pub struct CacheBinding<'a> {
    /// The cache.
    pub buffer: &'a wgpu::Buffer,
    /// The cached objects' eye-space positions.
    pub eyes: &'a wgpu::Buffer,
    /// The cached Phong objects' eye-space normals.
    pub normals: &'a wgpu::Buffer,
    /// Moves whenever a buffer is replaced.
    pub generation: u64,
    /// The cache pass's group 0 layout.
    pub compute_layout: Option<&'a wgpu::BindGroupLayout>,
}

impl FrameBindings {
    /// Bytes of the four buffers.
    pub fn bytes(&self) -> u64 {
        [&self.frame, &self.lights, &self.objects, &self.light_lists]
            .iter()
            .map(|b| b.buffer.size())
            .sum()
    }

    /// Empty buffers; the bind group is made on the first upload.
    pub fn new(device: &wgpu::Device) -> Self {
        Self {
            frame: GrowBuffer::new(device, "glint frame", wgpu::BufferUsages::UNIFORM),
            lights: GrowBuffer::new(device, "glint lights", wgpu::BufferUsages::STORAGE),
            objects: GrowBuffer::new(device, "glint objects", wgpu::BufferUsages::STORAGE),
            light_lists: GrowBuffer::new(device, "glint light lists", wgpu::BufferUsages::STORAGE),
            frame_lights: FrameLights::new(device, "glint frame lights"),
            group: None,
            compute_group: None,
            cache_generation: None,
        }
    }

    /// Uploads the frame's data (the light lists only where given: `None` keeps those uploaded), rebuilding the bind
    /// group when a buffer was reallocated.
    #[allow(clippy::too_many_arguments)]
    pub fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        layout: &wgpu::BindGroupLayout,
        frame: &[u8],
        lights: &[u8],
        objects: SlotUpload,
        light_lists: Option<SlotUpload>,
        cache: CacheBinding,
    ) {
        let mut grown = self.frame.write(device, queue, frame) | self.lights.write(device, queue, lights);
        self.frame_lights.write(queue, lights);
        if let Some(lists) = light_lists {
            grown |= self.light_lists.write_slots(device, queue, lists);
        }
        grown |= self.objects.write_slots(device, queue, objects);
        if grown || self.group.is_none() || self.cache_generation != Some(cache.generation) {
            self.cache_generation = Some(cache.generation);
            let shared = [
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: self.frame.buffer().as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: self.lights.buffer().as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: self.objects.buffer().as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 3,
                    resource: self.light_lists.buffer().as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 5,
                    resource: self.frame_lights.buffer().as_entire_binding(),
                },
            ];
            let mut entries = shared.to_vec();
            entries.push(wgpu::BindGroupEntry {
                binding: 4,
                resource: cache.buffer.as_entire_binding(),
            });
            entries.push(wgpu::BindGroupEntry {
                binding: 6,
                resource: cache.eyes.as_entire_binding(),
            });
            entries.push(wgpu::BindGroupEntry {
                binding: 7,
                resource: cache.normals.as_entire_binding(),
            });
            self.group = Some(device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("glint frame"),
                layout,
                entries: &entries,
            }));
            self.compute_group = cache.compute_layout.map(|layout| {
                device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("glint light cache frame"),
                    layout,
                    entries: &shared,
                })
            });
        }
    }

    /// The render pipelines' group 0 (after an [`Self::upload`]).
    pub fn group(&self) -> Option<&wgpu::BindGroup> {
        self.group.as_ref()
    }

    /// The cache pass's group 0, where the device has the pass (after an [`Self::upload`]).
    pub fn compute_group(&self) -> Option<&wgpu::BindGroup> {
        self.compute_group.as_ref()
    }
}
