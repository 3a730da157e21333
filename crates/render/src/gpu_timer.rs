//! GPU time of the frame's render passes, from timestamp queries, where the adapter has them.

use std::time::Duration;

use crate::RenderError;
use crate::target::map_and_wait;

/// Two timestamps around the render pass, resolved and read back with the frame.
pub struct PassTimer {
    queries: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
    period_ns: f64,
}

impl PassTimer {
    /// A timer, or `None` where the device was not given `TIMESTAMP_QUERY`.
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue) -> Option<Self> {
        if !device.features().contains(wgpu::Features::TIMESTAMP_QUERY) {
            return None;
        }
        let buffer = |label, usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: 16,
                usage,
                mapped_at_creation: false,
            })
        };
        Some(Self {
            queries: device.create_query_set(&wgpu::QuerySetDescriptor {
                label: Some("glint pass timer"),
                ty: wgpu::QueryType::Timestamp,
                count: 2,
            }),
            resolve: buffer(
                "glint timestamps",
                wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
            ),
            readback: buffer(
                "glint timestamps read-back",
                wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            ),
            period_ns: f64::from(queue.get_timestamp_period()),
        })
    }

    /// Where a pass writes the frame's begin timestamp (if it is the frame's `first` pass) and its end timestamp
    /// (if it is the `last`).
    pub fn writes(&self, first: bool, last: bool) -> wgpu::RenderPassTimestampWrites<'_> {
        wgpu::RenderPassTimestampWrites {
            query_set: &self.queries,
            beginning_of_pass_write_index: first.then_some(0),
            end_of_pass_write_index: last.then_some(1),
        }
    }

    /// Records the resolve and the copy to the read-back buffer (after the pass).
    pub fn encode_resolve(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.resolve_query_set(&self.queries, 0..2, &self.resolve, 0);
        encoder.copy_buffer_to_buffer(&self.resolve, 0, &self.readback, 0, 16);
    }

    /// The pass's GPU time, once the frame's submission is done.
    pub fn read(&self, device: &wgpu::Device) -> Result<Duration, RenderError> {
        let slice = self.readback.slice(..);
        map_and_wait(device, &slice, None)?;
        let ticks = {
            let view = slice.get_mapped_range().map_err(|e| RenderError::Gpu {
                during: "reading the timestamps",
                reason: e.to_string(),
            })?;
            let stamp = |k: usize| u64::from_le_bytes(view[8 * k..8 * k + 8].try_into().unwrap_or([0; 8]));
            stamp(1).saturating_sub(stamp(0))
        };
        self.readback.unmap();
        Ok(Duration::from_nanos((ticks as f64 * self.period_ns) as u64))
    }
}
