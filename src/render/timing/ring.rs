//! The ring of query slots that carries a measured frame's timestamps and pipeline statistics
//! back to the CPU without stalling a frame. [`MEASUREMENT_RING`] slots are made at start-up;
//! each has its query sets, a resolve buffer and a mappable read-back buffer:
//!
//! 1. `begin` takes a free slot (none free: the frame goes unmeasured, nothing waits);
//! 2. `recorder` hands out the slot's queries by span; `finish` resolves the written ones and
//!    copies them to read-back;
//! 3. `mark_submitted`, once that encoder is submitted, asks for the read-back to be mapped;
//! 4. `collect` (after a non-blocking `device.poll`) reads the mapped slots and frees them.
//!
//! A result therefore arrives a frame or two after its frame.

use std::collections::VecDeque;
use std::sync::Arc;
use std::sync::atomic::{AtomicU8, Ordering};

use super::measurement::{
    MeasurementId, MeasurementSupport, PassMeasurement, PipelineCounts, PipelineStats,
};
use super::spans::{MAX_TIMED_PASSES, SpanLog, SpanRecorder};
use crate::render::core::Creator;
use crate::render::draw_mode::DrawMode;

/// Measured frames that can be in flight (encoded, submitted or being read back) at once.
pub const MEASUREMENT_RING: usize = 4;

/// The statistics the scene pass collects, in the order the GPU writes them (by bit).
const STATISTICS: wgpu::PipelineStatisticsTypes =
    wgpu::PipelineStatisticsTypes::VERTEX_SHADER_INVOCATIONS
        .union(wgpu::PipelineStatisticsTypes::CLIPPER_INVOCATIONS)
        .union(wgpu::PipelineStatisticsTypes::CLIPPER_PRIMITIVES_OUT)
        .union(wgpu::PipelineStatisticsTypes::FRAGMENT_SHADER_INVOCATIONS);
const STATISTICS_COUNT: u64 = 4;
/// A begin and an end per timed pass.
const TIMESTAMP_COUNT: u32 = 2 * MAX_TIMED_PASSES;
/// Where in a slot's buffers each kind of result lies; resolves need 256-byte offsets.
const TIMESTAMPS_OFFSET: u64 = 0;
const STATISTICS_OFFSET: u64 = (TIMESTAMP_COUNT as u64 * 8)
    .div_ceil(wgpu::QUERY_RESOLVE_BUFFER_ALIGNMENT)
    * wgpu::QUERY_RESOLVE_BUFFER_ALIGNMENT;
const SLOT_BYTES: u64 = STATISTICS_OFFSET + STATISTICS_COUNT * 8;
/// Results kept until taken; beyond this the oldest is dropped.
const READY_CAPACITY: usize = 2 * MEASUREMENT_RING;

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
}

/// What a slot in flight was taken for, and what its frame recorded.
#[derive(Clone, Copy, Debug)]
struct Pending {
    id: MeasurementId,
    mode: DrawMode,
    log: SpanLog,
}

/// A frame being measured: from [`GpuMeasurements::begin`] to [`GpuMeasurements::finish`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct Measuring {
    pub id: MeasurementId,
    mode: DrawMode,
    /// `None` on a device that measures nothing: the spans are still named and counted.
    slot: Option<usize>,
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

    /// Takes a slot for one frame. `None`: every slot is in flight, the frame goes unmeasured.
    /// Without any feature no slot is used: the (unsupported) result is ready at `finish`.
    pub fn begin(&mut self, mode: DrawMode) -> Option<Measuring> {
        let slot = if self.support.any() {
            let Some(index) = self.slots.iter().position(|s| s.state == SlotState::Free) else {
                self.skipped += 1;
                return None;
            };
            self.slots[index].state = SlotState::Encoded;
            Some(index)
        } else {
            None
        };
        let id = MeasurementId(self.next_id);
        self.next_id += 1;
        Some(Measuring { id, mode, slot })
    }

    /// The recorder the frame's passes are timed through.
    pub fn recorder(&self, measuring: &Measuring) -> SpanRecorder<'_> {
        match measuring.slot.map(|index| &self.slots[index]) {
            Some(slot) => SpanRecorder::new(slot.timestamps.as_ref(), slot.statistics.as_ref()),
            None => SpanRecorder::new(None, None),
        }
    }

    /// After the frame's passes: resolves the slot's written queries and copies them where
    /// they can be mapped. `log`: what its recorder recorded.
    pub fn finish(
        &mut self,
        encoder: &mut wgpu::CommandEncoder,
        measuring: Measuring,
        log: SpanLog,
    ) {
        let Measuring { id, mode, slot } = measuring;
        let Some(index) = slot else {
            let adapter = self.support.adapter.clone();
            let result = PassMeasurement {
                id,
                mode,
                spans: log.results(None, &adapter),
                skipped: log.skipped(),
                stats: PipelineStats::Unsupported { adapter },
            };
            self.push_ready(result);
            return;
        };
        let slot = &mut self.slots[index];
        slot.pending = Some(Pending { id, mode, log });
        if let Some(set) = &slot.timestamps
            && log.pairs() > 0
        {
            // Only written queries are resolved: the pairs, taken in order from 0.
            encoder.resolve_query_set(set, 0..2 * log.pairs(), &slot.resolve, TIMESTAMPS_OFFSET);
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
    /// oldest frame first.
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

    /// Whether every read-back asked for has been answered (mapped or failed): the next
    /// `collect` takes them all.
    pub fn all_answered(&self) -> bool {
        self.slots.iter().all(|slot| {
            slot.state != SlotState::Mapping || slot.mapped.load(Ordering::Acquire) != MAP_PENDING
        })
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
        let Pending { id, mode, log } = slot.pending?;
        let data = slot.readback.get_mapped_range(..).ok()?;
        let word = |offset: u64| -> u64 {
            let at = offset as usize;
            let mut bytes = [0u8; 8];
            bytes.copy_from_slice(&data[at..at + 8]);
            u64::from_le_bytes(bytes)
        };
        let mut ticks = [0u64; TIMESTAMP_COUNT as usize];
        let written = 2 * log.pairs() as usize;
        for (k, tick) in ticks[..written].iter_mut().enumerate() {
            *tick = word(TIMESTAMPS_OFFSET + 8 * k as u64);
        }
        let timestamps = slot
            .timestamps
            .is_some()
            .then_some((&ticks[..written], self.period_ns));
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
        Some(PassMeasurement {
            id,
            mode,
            spans: log.results(timestamps, &self.support.adapter),
            skipped: log.skipped(),
            stats,
        })
    }

    fn push_ready(&mut self, measurement: PassMeasurement) {
        if self.ready.len() >= READY_CAPACITY {
            self.ready.pop_front();
            self.skipped += 1;
        }
        self.ready.push_back(measurement);
    }
}
