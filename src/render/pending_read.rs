//! A read-back that arrives later: the copy and the mapping are started now, and later frames
//! poll for the bytes. A browser's WebGPU never answers a mapping within the call (and its one
//! thread cannot wait), so the window's read-backs — the inspector's GPU value, Save image, the
//! difference view's numbers — go through here on every platform; what differs is
//! `platform::gpu::settle`: natively it waits for the answer at the start (so the window
//! behaves as with the blocking read), in a page it only polls.
//!
//! Each read makes one buffer, per request (a click, a save), never per frame; it is dropped
//! with the read. Callers keep at most one read of each kind in flight.

use std::sync::Arc;
use std::sync::atomic::{AtomicU8, Ordering};

use super::error::RenderError;
use super::readback::{Copied, Region, copy_region};

const WAITING: u8 = 0;
const MAPPED: u8 = 1;
const FAILED: u8 = 2;
const TAKEN: u8 = 3;

/// The bytes of a region of a texture, on their way back from the GPU.
struct PendingBytes {
    copied: Copied,
    /// Set by the mapping's callback (`MAPPED` or `FAILED`), then `TAKEN` once read.
    state: Arc<AtomicU8>,
    /// Why waiting for the answer failed (a lost device): the first poll reports it.
    failed: Option<String>,
    /// Polls that found it still on its way: bounded, so a mapping that never comes ends
    /// in an error instead of "waiting" for good.
    polls: u32,
}

/// Polls (about one per frame) before a read-back is given up: some 20 s at 60 frames a second.
const MAX_POLLS: u32 = 1200;

impl PendingBytes {
    fn start(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        texture: &wgpu::Texture,
        region: &Region,
        settle: bool,
    ) -> Self {
        let copied = copy_region(device, queue, texture, region);
        let state = Arc::new(AtomicU8::new(WAITING));
        let answered = Arc::clone(&state);
        copied
            .buffer
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |result| {
                let to = if result.is_ok() { MAPPED } else { FAILED };
                answered.store(to, Ordering::Release);
            });
        let failed = if settle {
            crate::platform::gpu::settle(device, &|| state.load(Ordering::Acquire) != WAITING)
                .err()
                .map(|e| e.to_string())
        } else {
            None
        };
        Self {
            copied,
            state,
            failed,
            polls: 0,
        }
    }

    /// The bytes once mapped (`None` until then), rows unpadded. Polls the device without
    /// waiting (WebGPU's answer comes by itself between frames; WebGL2's and the native
    /// backends' need the poll).
    fn poll(&mut self, device: &wgpu::Device) -> Option<Result<Vec<u8>, RenderError>> {
        if let Some(why) = self.failed.take() {
            self.state.store(TAKEN, Ordering::Release);
            return Some(Err(RenderError::Readback(why)));
        }
        if self.state.load(Ordering::Acquire) == WAITING {
            // A failed non-blocking poll only means nothing new has arrived.
            let _ = device.poll(wgpu::PollType::Poll);
        }
        // The callback stores once, WAITING to an answer; only this read leaves an answer.
        let state = self.state.load(Ordering::Acquire);
        if state == WAITING {
            self.polls += 1;
            return (self.polls > MAX_POLLS).then(|| {
                self.state.store(TAKEN, Ordering::Release);
                Err(RenderError::Readback(format!(
                    "the GPU did not answer the read-back in {MAX_POLLS} polls"
                )))
            });
        }
        self.state.store(TAKEN, Ordering::Release);
        Some(match state {
            MAPPED => self.copied.unpad(),
            FAILED => Err(RenderError::Readback(
                "the GPU could not map the read-back buffer".into(),
            )),
            _ => Err(RenderError::Readback(
                "this read-back was already taken".into(),
            )),
        })
    }
}

/// An RGBA8 image on its way back (Save image, the difference view).
pub struct PendingImage {
    bytes: PendingBytes,
    width: u32,
    height: u32,
}

impl PendingImage {
    /// Starts copying `width`×`height` of an RGBA8 `texture`; the platform then lets it
    /// arrive within the call where it can (natively), else it comes with a later poll.
    pub fn start(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        texture: &wgpu::Texture,
        width: u32,
        height: u32,
    ) -> Self {
        Self::begin(device, queue, texture, [width, height], true)
    }

    /// [`PendingImage::start`] of a whole target's colour.
    pub fn of_target(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        target: &super::RenderTarget,
    ) -> Self {
        Self::start(device, queue, &target.color, target.width, target.height)
    }

    /// As [`PendingImage::start`], never waiting, as in a browser: for tests of the polled
    /// path on a native device.
    pub fn start_unsettled(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        texture: &wgpu::Texture,
        width: u32,
        height: u32,
    ) -> Self {
        Self::begin(device, queue, texture, [width, height], false)
    }

    fn begin(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        texture: &wgpu::Texture,
        [width, height]: [u32; 2],
        settle: bool,
    ) -> Self {
        let region = Region {
            origin: [0, 0, 0],
            aspect: wgpu::TextureAspect::All,
            width,
            height,
            mip_level: 0,
            texel_bytes: 4,
        };
        Self {
            bytes: PendingBytes::start(device, queue, texture, &region, settle),
            width,
            height,
        }
    }

    /// The image once it has arrived (`None`: still on its way; poll again next frame).
    pub fn poll(&mut self, device: &wgpu::Device) -> Option<Result<image::RgbaImage, RenderError>> {
        let (width, height) = (self.width, self.height);
        Some(self.bytes.poll(device)?.and_then(|pixels| {
            image::RgbaImage::from_raw(width, height, pixels)
                .ok_or_else(|| RenderError::Readback("image size mismatch".into()))
        }))
    }
}

/// One texel of an RGBA8 texture on its way back (the pixel inspector's GPU value).
pub struct PendingTexel {
    bytes: PendingBytes,
}

impl PendingTexel {
    /// Starts copying texel (x, y); see [`PendingImage::start`].
    pub fn start(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        texture: &wgpu::Texture,
        x: u32,
        y: u32,
    ) -> Self {
        Self::begin(device, queue, texture, [x, y], true)
    }

    /// As [`PendingTexel::start`], never waiting (tests of the polled path).
    pub fn start_unsettled(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        texture: &wgpu::Texture,
        x: u32,
        y: u32,
    ) -> Self {
        Self::begin(device, queue, texture, [x, y], false)
    }

    fn begin(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        texture: &wgpu::Texture,
        [x, y]: [u32; 2],
        settle: bool,
    ) -> Self {
        let region = Region {
            origin: [x, y, 0],
            aspect: wgpu::TextureAspect::All,
            width: 1,
            height: 1,
            mip_level: 0,
            texel_bytes: 4,
        };
        Self {
            bytes: PendingBytes::start(device, queue, texture, &region, settle),
        }
    }

    /// The texel once it has arrived (`None`: still on its way).
    pub fn poll(&mut self, device: &wgpu::Device) -> Option<Result<[u8; 4], RenderError>> {
        Some(self.bytes.poll(device)?.and_then(|bytes| {
            <[u8; 4]>::try_from(bytes.as_slice())
                .map_err(|_| RenderError::Readback("a texel is not 4 bytes".into()))
        }))
    }
}
