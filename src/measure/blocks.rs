//! Measured frames kept by block, and the robust figures they give: the one statistic that
//! `shadelab bench --repeat` and the window's Measure both report (see [`super::ranking`]).
//!
//! Each mode's frames in each block are a cell. Per block, a mode's GPU figure is the median
//! of its scene-pass times and its CPU figure the process's CPU time over its frames divided
//! by their number; each is divided by the floor's (the unlit baseline's) figure of the same
//! block. A row's ratio is the median of those block ratios, with a bootstrap 95 % interval
//! from [`estimate`] once there are [`super::ranking::MIN_BLOCKS`] blocks.

use serde::Serialize;

use super::FrameTimes;
use super::ranking::{Estimate, block_ratios, estimate};
use super::stats::median;
use crate::render::PassMeasurement;

/// Every mode's measured frames, block by block.
#[derive(Clone, Debug, PartialEq)]
pub struct Blocks {
    /// `[mode][block]`.
    cells: Vec<Vec<Cell>>,
}

/// One mode's measured frames in one block.
#[derive(Clone, Debug, Default, PartialEq)]
struct Cell {
    scene_ms: Vec<f64>,
    process_cpu_ms: Vec<f64>,
}

/// A row's robust figures, from its blocks (written beside `ratio_to_unlit`, which then
/// holds the median block ratio). Each is `None` where it cannot be had: no timestamps, no
/// process clock, or (for an interval) fewer than [`super::ranking::MIN_BLOCKS`] blocks.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Robust {
    /// Blocks the mode's frames were measured in; 0 for a row not measured in blocks.
    pub blocks: usize,
    /// The bootstrap 95 % interval of `ratio_to_unlit`.
    pub ratio_to_unlit_low: Option<f64>,
    pub ratio_to_unlit_high: Option<f64>,
    /// The process's user + system CPU time per frame (every thread: a software adapter's
    /// rasteriser included), ms: the median over blocks of each block's time per frame.
    pub process_cpu_ms: Option<f64>,
    /// `process_cpu_ms` over the floor's, block by block: the median ratio and its interval.
    pub process_cpu_ratio_to_unlit: Option<f64>,
    pub process_cpu_ratio_to_unlit_low: Option<f64>,
    pub process_cpu_ratio_to_unlit_high: Option<f64>,
}

impl Blocks {
    /// Room for `modes` modes in `blocks` blocks (at least one).
    pub fn new(modes: usize, blocks: usize) -> Self {
        Self {
            cells: vec![vec![Cell::default(); blocks.max(1)]; modes],
        }
    }

    /// How many blocks there are.
    pub fn count(&self) -> usize {
        self.cells.first().map_or(0, Vec::len)
    }

    /// A measured frame of `mode` in `block`: its process CPU time, where known.
    pub fn frame(&mut self, mode: usize, block: usize, times: &FrameTimes) {
        if let (Some(cell), Some(ms)) = (self.cell(mode, block), times.process_cpu_ms) {
            cell.process_cpu_ms.push(ms);
        }
    }

    /// A measured frame's read-back: its scene pass's GPU time, where timed.
    pub fn take(&mut self, mode: usize, block: usize, measurement: &PassMeasurement) {
        if let Some(ms) = measurement.scene_time().and_then(|t| t.ms()) {
            self.scene_ms(mode, block, ms);
        }
    }

    fn scene_ms(&mut self, mode: usize, block: usize, ms: f64) {
        if let Some(cell) = self.cell(mode, block) {
            cell.scene_ms.push(ms);
        }
    }

    fn cell(&mut self, mode: usize, block: usize) -> Option<&mut Cell> {
        self.cells.get_mut(mode)?.get_mut(block)
    }

    /// `mode`'s figure per block, by `of` over its cell.
    fn per_block(&self, mode: usize, of: fn(&Cell) -> Option<f64>) -> Vec<Option<f64>> {
        self.cells
            .get(mode)
            .map_or_else(Vec::new, |cells| cells.iter().map(of).collect())
    }

    fn gpu(cell: &Cell) -> Option<f64> {
        median(&cell.scene_ms)
    }

    /// The CPU time per frame: the block's whole CPU time divided by its frames.
    fn cpu(cell: &Cell) -> Option<f64> {
        let frames = cell.process_cpu_ms.len();
        (frames > 0).then(|| cell.process_cpu_ms.iter().sum::<f64>() / frames as f64)
    }

    /// `mode`'s scene-pass GPU time over `floor`'s, block by block: the estimate the window
    /// ranks by; `None` with fewer than [`super::ranking::MIN_BLOCKS`] timed blocks.
    pub fn gpu_estimate(&self, mode: usize, floor: usize) -> Option<Estimate> {
        estimate(&self.ratios(mode, floor, Self::gpu))
    }

    fn ratios(&self, mode: usize, floor: usize, of: fn(&Cell) -> Option<f64>) -> Vec<f64> {
        block_ratios(&self.per_block(mode, of), &self.per_block(floor, of))
    }

    /// `mode`'s median GPU block ratio to `floor` (`None` where no block was timed) and its
    /// robust figures.
    pub fn robust(&self, mode: usize, floor: usize) -> (Option<f64>, Robust) {
        let gpu = self.ratios(mode, floor, Self::gpu);
        let cpu = self.ratios(mode, floor, Self::cpu);
        let (gpu_interval, cpu_interval) = (estimate(&gpu), estimate(&cpu));
        let cpu_per_block: Vec<f64> = self
            .per_block(mode, Self::cpu)
            .into_iter()
            .flatten()
            .collect();
        let robust = Robust {
            blocks: self.count(),
            ratio_to_unlit_low: gpu_interval.map(|e| e.low),
            ratio_to_unlit_high: gpu_interval.map(|e| e.high),
            process_cpu_ms: median(&cpu_per_block),
            process_cpu_ratio_to_unlit: median(&cpu),
            process_cpu_ratio_to_unlit_low: cpu_interval.map(|e| e.low),
            process_cpu_ratio_to_unlit_high: cpu_interval.map(|e| e.high),
        };
        (median(&gpu), robust)
    }
}

impl Robust {
    /// The GPU ratio's estimate, from the row's `ratio` and these bounds; `None` without an
    /// interval.
    pub fn gpu_estimate(&self, ratio: Option<f64>) -> Option<Estimate> {
        Some(Estimate {
            ratio: ratio?,
            low: self.ratio_to_unlit_low?,
            high: self.ratio_to_unlit_high?,
            blocks: self.blocks,
        })
    }

    /// The process CPU ratio's estimate; `None` without an interval.
    pub fn cpu_estimate(&self) -> Option<Estimate> {
        Some(Estimate {
            ratio: self.process_cpu_ratio_to_unlit?,
            low: self.process_cpu_ratio_to_unlit_low?,
            high: self.process_cpu_ratio_to_unlit_high?,
            blocks: self.blocks,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(cpu: f64) -> FrameTimes {
        FrameTimes {
            cpu_ms: 0.1,
            wall_ms: 1.0,
            process_cpu_ms: Some(cpu),
            id: None,
        }
    }

    #[test]
    fn each_model_is_divided_by_the_floor_of_the_same_block() {
        // Five blocks; the machine was twice as slow in the third. The model takes 1.5 times
        // the floor in every block; a third mode's blocks went untimed but for two.
        let mut blocks = Blocks::new(3, 5);
        for (block, ms) in [2.0, 2.0, 4.0, 2.0, 2.0].into_iter().enumerate() {
            for floor in [ms, ms + 0.1, ms - 0.1] {
                blocks.scene_ms(0, block, floor);
            }
            blocks.scene_ms(1, block, 1.5 * ms);
        }
        blocks.scene_ms(2, 0, 2.2);
        blocks.scene_ms(2, 4, 2.2);
        let model = blocks.gpu_estimate(1, 0).expect("five blocks");
        assert!((model.ratio - 1.5).abs() < 1e-12, "{model:?}");
        assert!((model.low - 1.5).abs() < 1e-12 && (model.high - 1.5).abs() < 1e-12);
        assert_eq!(blocks.gpu_estimate(2, 0), None, "two blocks: too few");
        let (ratio, robust) = blocks.robust(2, 0);
        assert_eq!(ratio, Some(1.1), "the median of two block ratios");
        assert_eq!((robust.ratio_to_unlit_low, robust.blocks), (None, 5));
    }

    #[test]
    fn the_floor_over_itself_is_one_exactly_with_a_zero_width_interval() {
        let mut blocks = Blocks::new(2, 6);
        for block in 0..6 {
            let slow = 1.0 + block as f64 * 0.37;
            blocks.scene_ms(0, block, 3.3 * slow);
            blocks.frame(0, block, &frame(7.1 * slow));
            blocks.frame(0, block, &frame(7.3 * slow));
        }
        let (ratio, robust) = blocks.robust(0, 0);
        assert_eq!(ratio, Some(1.0));
        assert_eq!(robust.ratio_to_unlit_low, Some(1.0));
        assert_eq!(robust.ratio_to_unlit_high, Some(1.0));
        assert_eq!(robust.process_cpu_ratio_to_unlit, Some(1.0));
        assert_eq!(robust.process_cpu_ratio_to_unlit_low, Some(1.0));
        assert_eq!(robust.process_cpu_ratio_to_unlit_high, Some(1.0));
    }

    #[test]
    fn cpu_time_per_frame_is_each_blocks_total_over_its_frames() {
        let mut blocks = Blocks::new(2, 5);
        for block in 0..5 {
            // The floor: 4 ms a frame; the model 10 ms in its first frame, 14 ms in its
            // second: 12 ms a frame, three times the floor.
            blocks.frame(0, block, &frame(4.0));
            blocks.frame(1, block, &frame(10.0));
            blocks.frame(1, block, &frame(14.0));
        }
        let (gpu, robust) = blocks.robust(1, 0);
        assert_eq!(gpu, None, "no scene pass was timed");
        assert_eq!(robust.process_cpu_ms, Some(12.0));
        assert_eq!(robust.process_cpu_ratio_to_unlit, Some(3.0));
        let e = robust.cpu_estimate().expect("five blocks");
        assert_eq!((e.low, e.high), (3.0, 3.0));
        assert_eq!(robust.gpu_estimate(gpu), None);
        // A platform without the clock: no figure, never 0.
        let mut none = Blocks::new(1, 5);
        none.frame(
            0,
            0,
            &FrameTimes {
                process_cpu_ms: None,
                ..frame(0.0)
            },
        );
        assert_eq!(none.robust(0, 0).1.process_cpu_ms, None);
    }
}
