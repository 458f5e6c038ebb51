//! Measuring the scene pass on the GPU: timestamps at its start and end, and pipeline
//! statistics (vertex and fragment shader invocations, clipper primitives), where the device
//! has the features.
//!
//! Results come back without stalling a frame, through a fixed ring of [`MEASUREMENT_RING`]
//! slots made at start-up. Each slot has its query sets, a resolve buffer and a mappable
//! read-back buffer:
//!
//! 1. `begin` takes a free slot (none free: the frame goes unmeasured, nothing waits);
//! 2. the pass writes the slot's queries, `finish` resolves them and copies them to read-back;
//! 3. `mark_submitted`, once that encoder is submitted, asks for the read-back to be mapped;
//! 4. `collect` (after a non-blocking `device.poll`) reads the mapped slots and frees them.
//!
//! The shadow maps' depth passes of the same frame write their timestamps into the same slot
//! (after the scene pass's two), so a [`PassMeasurement`] carries their summed time too.
//!
//! A result therefore arrives a frame or two after its pass. A missing feature is reported
//! as [`GpuTime::Unsupported`] / [`PipelineStats::Unsupported`], never as zeros.

use std::collections::VecDeque;
use std::sync::Arc;
use std::sync::atomic::{AtomicU8, Ordering};

use super::DrawMode;
use super::resources::Creator;
use super::shadow::MAX_SHADOW_LAYERS;

/// Scene passes that can be in flight (encoded, submitted or being read back) at once.
pub const MEASUREMENT_RING: usize = 4;

/// The statistics the scene pass collects, in the order the GPU writes them (by bit).
const STATISTICS: wgpu::PipelineStatisticsTypes =
    wgpu::PipelineStatisticsTypes::VERTEX_SHADER_INVOCATIONS
        .union(wgpu::PipelineStatisticsTypes::CLIPPER_INVOCATIONS)
        .union(wgpu::PipelineStatisticsTypes::CLIPPER_PRIMITIVES_OUT)
        .union(wgpu::PipelineStatisticsTypes::FRAGMENT_SHADER_INVOCATIONS);
const STATISTICS_COUNT: u64 = 4;
/// Timestamps per slot: the scene pass's begin and end, then each shadow pass's (at most one
/// pass per map layer), then the AO passes' (pre-pass begin, blur end) right after the frame's
/// shadow passes. Written queries stay contiguous, so one resolve from 0 takes exactly them.
const SCENE_TIMESTAMPS: u32 = 2;
pub(crate) const SHADOW_TIMESTAMPS_START: u32 = SCENE_TIMESTAMPS;
const TIMESTAMP_COUNT: u32 = SCENE_TIMESTAMPS + 2 * MAX_SHADOW_LAYERS as u32 + 2;

/// Where a frame's AO timestamps go: after its `shadow_passes` shadow passes.
fn ao_first(shadow_passes: u32) -> u32 {
    SHADOW_TIMESTAMPS_START + 2 * shadow_passes.min(MAX_SHADOW_LAYERS as u32)
}
/// Where in a slot's buffers each kind of result lies; resolves need 256-byte offsets.
const TIMESTAMPS_OFFSET: u64 = 0;
const STATISTICS_OFFSET: u64 = (TIMESTAMP_COUNT as u64 * 8)
    .div_ceil(wgpu::QUERY_RESOLVE_BUFFER_ALIGNMENT)
    * wgpu::QUERY_RESOLVE_BUFFER_ALIGNMENT;
const SLOT_BYTES: u64 = STATISTICS_OFFSET + STATISTICS_COUNT * 8;
/// Results kept until taken; beyond this the oldest is dropped.
const READY_CAPACITY: usize = 2 * MEASUREMENT_RING;

/// Which measurements this device can make.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MeasurementSupport {
    /// `describe_adapter` of the device's adapter, for "not supported by …".
    pub adapter: String,
    pub timestamps: bool,
    pub pipeline_statistics: bool,
}

impl MeasurementSupport {
    pub fn of(device: &wgpu::Device) -> Self {
        let features = device.features();
        Self {
            adapter: super::describe_adapter(&device.adapter_info()),
            timestamps: features.contains(wgpu::Features::TIMESTAMP_QUERY),
            pipeline_statistics: features.contains(wgpu::Features::PIPELINE_STATISTICS_QUERY),
        }
    }

    pub fn any(&self) -> bool {
        self.timestamps || self.pipeline_statistics
    }
}

/// A pass's start and end timestamps, in GPU ticks. For several passes summed (the shadow
/// passes of a frame), `begin` is the first one's and `end − begin` the sum of their durations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PassTimestamps {
    pub begin: u64,
    pub end: u64,
    /// Nanoseconds per tick (`Queue::get_timestamp_period`).
    pub period_ns: f32,
}

impl PassTimestamps {
    pub fn ticks(&self) -> u64 {
        self.end.saturating_sub(self.begin)
    }

    pub fn ms(&self) -> f64 {
        self.ticks() as f64 * f64::from(self.period_ns) / 1.0e6
    }
}

/// How long the scene pass took on the GPU.
#[derive(Clone, Debug, PartialEq)]
pub enum GpuTime {
    Measured(PassTimestamps),
    /// The device has no timestamp queries.
    Unsupported {
        adapter: String,
    },
}

impl GpuTime {
    pub fn ms(&self) -> Option<f64> {
        match self {
            GpuTime::Measured(t) => Some(t.ms()),
            GpuTime::Unsupported { .. } => None,
        }
    }
}

/// Pipeline statistics of the scene pass (all draws in it).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PipelineCounts {
    pub vertex_invocations: u64,
    /// Primitives that reached the clipper (every assembled triangle, before culling).
    pub clipper_invocations: u64,
    /// Primitives the clipper passed on to the rasteriser.
    pub clipper_primitives_out: u64,
    pub fragment_invocations: u64,
}

#[derive(Clone, Debug, PartialEq)]
pub enum PipelineStats {
    Measured(PipelineCounts),
    /// The device has no pipeline-statistics queries.
    Unsupported {
        adapter: String,
    },
}

impl PipelineStats {
    pub fn counts(&self) -> Option<PipelineCounts> {
        match self {
            PipelineStats::Measured(c) => Some(*c),
            PipelineStats::Unsupported { .. } => None,
        }
    }
}

/// Names one measured pass: returned by `Renderer::encode_measured`, repeated in its result.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct MeasurementId(pub u64);

/// What one scene pass cost, and the passes of its frame recorded with it.
#[derive(Clone, Debug, PartialEq)]
pub struct PassMeasurement {
    pub id: MeasurementId,
    pub mode: DrawMode,
    /// The scene pass alone.
    pub gpu_time: GpuTime,
    /// The scene pass alone.
    pub stats: PipelineStats,
    /// All shadow-map depth passes of the frame together; `None` when there were none.
    pub shadow: Option<GpuTime>,
    /// How many depth passes `shadow` sums: one per directional or spot light, six per point.
    pub shadow_passes: u32,
    /// The ambient-occlusion passes (normal/depth pre-pass to blur) recorded before the scene
    /// pass: `None` when AO did not run (or the device measures nothing at all).
    pub ao: Option<GpuTime>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum SlotState {
    Free,
    /// Queries recorded into an encoder that may not have been submitted yet.
    Encoded,
    /// Submitted; the read-back buffer's mapping has been requested.
    Mapping,
}

const MAP_PENDING: u8 = 0;
const MAP_DONE: u8 = 1;
const MAP_FAILED: u8 = 2;

struct Slot {
    timestamps: Option<wgpu::QuerySet>,
    statistics: Option<wgpu::QuerySet>,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
    state: SlotState,
    pending: Option<Pending>,
    mapped: Arc<AtomicU8>,
    /// The AO passes ran in this slot's frame (their timestamps were written where supported).
    ao_ran: bool,
}

/// What a slot in flight was taken for.
#[derive(Clone, Copy, Debug)]
struct Pending {
    id: MeasurementId,
    mode: DrawMode,
    shadow_passes: u32,
}

/// The queries one pass writes into.
pub(crate) struct PassQueries<'a> {
    pub timestamps: Option<wgpu::RenderPassTimestampWrites<'a>>,
    pub statistics: Option<&'a wgpu::QuerySet>,
    /// Shadow pass k writes its begin and end at `SHADOW_TIMESTAMPS_START + 2k` and the next.
    pub shadow_timestamps: Option<&'a wgpu::QuerySet>,
    /// Where the AO passes write their two timestamps: the set and the first index.
    pub ao_timestamps: Option<(&'a wgpu::QuerySet, u32)>,
}

impl PassQueries<'_> {
    /// Shadow pass `k`'s timestamp writes, where the device has timestamps.
    pub fn shadow_writes(&self, k: u32) -> Option<wgpu::RenderPassTimestampWrites<'_>> {
        let first = SHADOW_TIMESTAMPS_START + 2 * k;
        self.shadow_timestamps
            .filter(|_| first + 1 < TIMESTAMP_COUNT)
            .map(|query_set| wgpu::RenderPassTimestampWrites {
                query_set,
                beginning_of_pass_write_index: Some(first),
                end_of_pass_write_index: Some(first + 1),
            })
    }
}

/// The ring of query slots and the results read back from it.
pub(crate) struct GpuMeasurements {
    support: MeasurementSupport,
    period_ns: f32,
    slots: Vec<Slot>,
    next_id: u64,
    /// Results not yet taken; bounded: the oldest is dropped when full.
    ready: VecDeque<PassMeasurement>,
    skipped: u64,
}

impl GpuMeasurements {
    /// Makes every slot at once; on a device with neither feature there are none.
    pub fn new(creator: &mut Creator<'_>, queue: &wgpu::Queue) -> Self {
        let support = MeasurementSupport::of(creator.device);
        let mut slots = Vec::new();
        if support.any() {
            for i in 0..MEASUREMENT_RING {
                let timestamps = support.timestamps.then(|| {
                    creator.query_set(&wgpu::QuerySetDescriptor {
                        label: Some(&format!("GpuMeasurements::timestamps[{i}]")),
                        ty: wgpu::QueryType::Timestamp,
                        count: TIMESTAMP_COUNT,
                    })
                });
                let statistics = support.pipeline_statistics.then(|| {
                    creator.query_set(&wgpu::QuerySetDescriptor {
                        label: Some(&format!("GpuMeasurements::statistics[{i}]")),
                        ty: wgpu::QueryType::PipelineStatistics(STATISTICS),
                        count: 1,
                    })
                });
                let resolve = creator.buffer(&wgpu::BufferDescriptor {
                    label: Some(&format!("GpuMeasurements::resolve[{i}]")),
                    size: SLOT_BYTES,
                    usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
                    mapped_at_creation: false,
                });
                let readback = creator.buffer(&wgpu::BufferDescriptor {
                    label: Some(&format!("GpuMeasurements::readback[{i}]")),
                    size: SLOT_BYTES,
                    usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                });
                slots.push(Slot {
                    timestamps,
                    statistics,
                    resolve,
                    readback,
                    state: SlotState::Free,
                    pending: None,
                    mapped: Arc::new(AtomicU8::new(MAP_PENDING)),
                    ao_ran: false,
                });
            }
        }
        Self {
            period_ns: if support.timestamps {
                queue.get_timestamp_period()
            } else {
                0.0
            },
            support,
            slots,
            next_id: 0,
            ready: VecDeque::with_capacity(READY_CAPACITY),
            skipped: 0,
        }
    }

    pub fn support(&self) -> &MeasurementSupport {
        &self.support
    }

    pub fn skipped(&self) -> u64 {
        self.skipped
    }

    /// Takes a slot for one pass. `None`: every slot is in flight, the pass goes unmeasured.
    /// Without any feature the (unsupported) result is ready at once and no slot is used.
    /// `shadow_passes`: the depth passes recorded with it.
    pub fn begin(
        &mut self,
        mode: DrawMode,
        shadow_passes: u32,
    ) -> Option<(MeasurementId, Option<usize>)> {
        if !self.support.any() {
            let id = self.new_id();
            let unsupported = self.unsupported_result(id, mode, shadow_passes);
            self.push_ready(unsupported);
            return Some((id, None));
        }
        let Some(index) = self.slots.iter().position(|s| s.state == SlotState::Free) else {
            self.skipped += 1;
            return None;
        };
        let id = self.new_id();
        let slot = &mut self.slots[index];
        slot.state = SlotState::Encoded;
        slot.pending = Some(Pending {
            id,
            mode,
            shadow_passes,
        });
        slot.ao_ran = false;
        Some((id, Some(index)))
    }

    pub fn queries(&self, index: usize) -> PassQueries<'_> {
        let slot = &self.slots[index];
        PassQueries {
            timestamps: slot
                .timestamps
                .as_ref()
                .map(|query_set| wgpu::RenderPassTimestampWrites {
                    query_set,
                    beginning_of_pass_write_index: Some(0),
                    end_of_pass_write_index: Some(1),
                }),
            statistics: slot.statistics.as_ref(),
            shadow_timestamps: slot.timestamps.as_ref(),
            ao_timestamps: slot.timestamps.as_ref().map(|set| {
                let shadow = slot.pending.map_or(0, |p| p.shadow_passes);
                (set, ao_first(shadow))
            }),
        }
    }

    /// The AO passes ran in slot `index`'s frame: [`GpuMeasurements::finish`] resolves their
    /// timestamps too.
    pub fn mark_ao_ran(&mut self, index: usize) {
        self.slots[index].ao_ran = true;
    }

    /// After the pass: resolves the slot's queries and copies them where they can be mapped.
    pub fn finish(&self, encoder: &mut wgpu::CommandEncoder, index: usize) {
        let slot = &self.slots[index];
        if let Some(set) = &slot.timestamps {
            // Only written queries are resolved: the shadow passes', then the AO pair where
            // AO ran.
            let shadow = slot.pending.map_or(0, |p| p.shadow_passes);
            let count = ao_first(shadow) + if slot.ao_ran { 2 } else { 0 };
            encoder.resolve_query_set(set, 0..count, &slot.resolve, TIMESTAMPS_OFFSET);
        }
        if let Some(set) = &slot.statistics {
            encoder.resolve_query_set(set, 0..1, &slot.resolve, STATISTICS_OFFSET);
        }
        encoder.copy_buffer_to_buffer(&slot.resolve, 0, &slot.readback, 0, SLOT_BYTES);
    }

    /// The encoders of every earlier `finish` have been submitted: map their read-backs.
    pub fn mark_submitted(&mut self) {
        for slot in &mut self.slots {
            if slot.state == SlotState::Encoded {
                slot.state = SlotState::Mapping;
                slot.mapped.store(MAP_PENDING, Ordering::Release);
                let mapped = Arc::clone(&slot.mapped);
                slot.readback
                    .map_async(wgpu::MapMode::Read, .., move |result| {
                        let state = if result.is_ok() { MAP_DONE } else { MAP_FAILED };
                        mapped.store(state, Ordering::Release);
                    });
            }
        }
    }

    /// Reads every slot whose mapping has finished (call after a `device.poll`) and frees it,
    /// oldest pass first.
    pub fn collect(&mut self) {
        let mut order: [usize; MEASUREMENT_RING] = std::array::from_fn(|i| i);
        let order = &mut order[..self.slots.len()];
        order.sort_by_key(|&i| self.slots[i].pending.map(|p| p.id));
        for &index in order.iter() {
            let slot = &self.slots[index];
            if slot.state != SlotState::Mapping {
                continue;
            }
            let mapped = slot.mapped.load(Ordering::Acquire);
            let result = match mapped {
                MAP_PENDING => continue,
                MAP_DONE => self.read_slot(index),
                _ => None,
            };
            let slot = &mut self.slots[index];
            if mapped == MAP_DONE {
                slot.readback.unmap();
            }
            slot.state = SlotState::Free;
            slot.pending = None;
            match result {
                Some(measurement) => self.push_ready(measurement),
                None => self.skipped += 1,
            }
        }
    }

    /// Whether a read-back has been asked for and not yet arrived.
    pub fn mapping_in_flight(&self) -> bool {
        self.slots
            .iter()
            .any(|slot| slot.state == SlotState::Mapping)
    }

    /// Results read back so far, oldest first.
    pub fn drain(&mut self) -> std::collections::vec_deque::Drain<'_, PassMeasurement> {
        self.ready.drain(..)
    }

    fn read_slot(&self, index: usize) -> Option<PassMeasurement> {
        let slot = &self.slots[index];
        let Pending {
            id,
            mode,
            shadow_passes,
        } = slot.pending?;
        let data = slot.readback.get_mapped_range(..).ok()?;
        let word = |offset: u64| -> u64 {
            let at = offset as usize;
            let mut bytes = [0u8; 8];
            bytes.copy_from_slice(&data[at..at + 8]);
            u64::from_le_bytes(bytes)
        };
        let gpu_time = if slot.timestamps.is_some() {
            GpuTime::Measured(PassTimestamps {
                begin: word(TIMESTAMPS_OFFSET),
                end: word(TIMESTAMPS_OFFSET + 8),
                period_ns: self.period_ns,
            })
        } else {
            GpuTime::Unsupported {
                adapter: self.support.adapter.clone(),
            }
        };
        let shadow = (shadow_passes > 0).then(|| {
            if slot.timestamps.is_none() {
                return GpuTime::Unsupported {
                    adapter: self.support.adapter.clone(),
                };
            }
            let passes = shadow_passes.min(MAX_SHADOW_LAYERS as u32);
            let at = |k: u32| TIMESTAMPS_OFFSET + u64::from(SHADOW_TIMESTAMPS_START + k) * 8;
            let ticks: u64 = (0..passes)
                .map(|k| word(at(2 * k + 1)).saturating_sub(word(at(2 * k))))
                .sum();
            let begin = word(at(0));
            GpuTime::Measured(PassTimestamps {
                begin,
                end: begin + ticks,
                period_ns: self.period_ns,
            })
        });
        let stats = if slot.statistics.is_some() {
            // Written in the order of the flags' bits, lowest first.
            PipelineStats::Measured(PipelineCounts {
                vertex_invocations: word(STATISTICS_OFFSET),
                clipper_invocations: word(STATISTICS_OFFSET + 8),
                clipper_primitives_out: word(STATISTICS_OFFSET + 16),
                fragment_invocations: word(STATISTICS_OFFSET + 24),
            })
        } else {
            PipelineStats::Unsupported {
                adapter: self.support.adapter.clone(),
            }
        };
        let ao = slot.ao_ran.then(|| {
            if slot.timestamps.is_some() {
                GpuTime::Measured(PassTimestamps {
                    begin: word(TIMESTAMPS_OFFSET + 8 * u64::from(ao_first(shadow_passes))),
                    end: word(TIMESTAMPS_OFFSET + 8 * u64::from(ao_first(shadow_passes) + 1)),
                    period_ns: self.period_ns,
                })
            } else {
                GpuTime::Unsupported {
                    adapter: self.support.adapter.clone(),
                }
            }
        });
        Some(PassMeasurement {
            id,
            mode,
            gpu_time,
            stats,
            shadow,
            shadow_passes,
            ao,
        })
    }

    fn new_id(&mut self) -> MeasurementId {
        let id = MeasurementId(self.next_id);
        self.next_id += 1;
        id
    }

    fn unsupported_result(
        &self,
        id: MeasurementId,
        mode: DrawMode,
        shadow_passes: u32,
    ) -> PassMeasurement {
        let adapter = self.support.adapter.clone();
        PassMeasurement {
            id,
            mode,
            gpu_time: GpuTime::Unsupported {
                adapter: adapter.clone(),
            },
            stats: PipelineStats::Unsupported {
                adapter: adapter.clone(),
            },
            shadow: (shadow_passes > 0).then_some(GpuTime::Unsupported { adapter }),
            shadow_passes,
            ao: None,
        }
    }

    fn push_ready(&mut self, measurement: PassMeasurement) {
        if self.ready.len() >= READY_CAPACITY {
            self.ready.pop_front();
            self.skipped += 1;
        }
        self.ready.push_back(measurement);
    }
}
