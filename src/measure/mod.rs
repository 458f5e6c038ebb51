//! Measuring what each shading model costs: one core for `shadelab bench` and the window's
//! Measure window, so the two can never disagree about what a median or a CSV line is.
//!
//! - [`timed_modes`]: what a run times, the unlit baseline first, then every model.
//! - [`timed_frame`]: one frame, prepare + encode timed on the CPU, then submit and wait.
//! - [`Samples`]: what one mode measured in one case; [`stats`]: medians and percentiles.
//! - [`TimingReport`] and [`TimingRow`]: the result, with its CSV and JSON; a row holds
//!   whatever GPU spans its frames recorded, by name ([`SpanSummary`]).
//! - [`ranking`]: models ranked only where their intervals separate, from round-robin blocks;
//!   [`Blocks`]: the frames kept by block, and the robust figures ([`Robust`]) rows carry.
//! - [`cpu_time`]: the process's user + system CPU time, the figure a software adapter's
//!   frames are least fooled by.
//! - [`RadiosityReport`]: what a radiosity shot costs, per patch count and method.
//!
//! It knows the renderer and the scene, never the window or the command line: both of those
//! schedule the frames their own way and hand the samples here.

mod blocks;
mod case;
mod columns;
pub mod cpu_time;
mod csv;
mod frame;
mod order;
mod radiosity_report;
pub mod ranking;
mod report;
mod samples;
pub mod stats;

pub use blocks::{Blocks, Robust};
pub use frame::{FrameTimes, MeasureError, timed_frame};
pub use order::merge_in_order;
pub use radiosity_report::{RadiosityReport, RadiosityRow, ShotSamples};
/// Rows and reports for other modules' tests (the bench table's).
#[cfg(test)]
pub(crate) use report::tests as fixtures;
pub use report::{
    CaseInfo, CaseLighting, SpanSummary, Support, TimingReport, TimingRow, format_ms, mesh_size,
    msaa_name,
};
pub use samples::{Samples, SpanSamples};

use crate::render::DrawMode;
use crate::shading::ShadingModel;

/// What a run times, in order: the unlit baseline (the rasterisation floor every ratio is
/// taken to) first, then every shading model.
pub fn timed_modes() -> Vec<DrawMode> {
    std::iter::once(DrawMode::UnlitBaseline)
        .chain(ShadingModel::ALL.map(DrawMode::Lit))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn modes_are_the_baseline_then_every_model() {
        let modes = timed_modes();
        assert_eq!(modes.len(), ShadingModel::ALL.len() + 1);
        assert_eq!(modes[0], DrawMode::UnlitBaseline);
        assert_eq!(modes[1..], ShadingModel::ALL.map(DrawMode::Lit));
    }
}
