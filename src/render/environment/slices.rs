//! A preparation cut into slices (issue 24: long work never freezes the window): every pass is
//! a [`Step`] over the rows of the strip (or table) it draws, and a frame records the rows of
//! the steps in order up to a budget of **samples** (the fragments' inner-loop iterations:
//! texels summed, GGX samples taken, each weighted by what it costs), never a time. A slice draws its rows under a scissor and
//! copies just those rows into the cube: the same fragments as the whole pass, so the maps are
//! the same texel for texel, and nothing is made per slice.
//!
//! The cost of a row is counted from the sizes alone (a lobe's window per fragment as the
//! shader computes it), so the number of frames is known when the preparation starts.

use std::ops::Range;

use super::settings::{DFG_TABLE_SAMPLES, DFG_TABLE_SIZE, LOBE_FIRST_BLOCKS, LOBE_GRID, MapSizes};

/// One pass of a preparation (and the copy of its faces into a cube), in recording order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// The split-sum table (once per [`super::EnvironmentMaps`]).
    Dfg,
    /// The irradiance blocks' moments.
    Moments,
    Irradiance,
    /// The source cube's mip 0 from the equirect.
    ToCube,
    /// Source mip m ≥ 1 from m − 1.
    Downsample(u32),
    /// The prefiltered cube's mip 0: the source's, copied (no draw).
    Mirror,
    /// Prefiltered mip m ≥ 1.
    Prefilter(u32),
    /// Lobe mip m.
    Lobe(u32),
}

/// The rows `rows` of one step.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Slice {
    pub step: Step,
    pub rows: Range<u32>,
    /// Its samples.
    pub cost: u64,
}

/// A step with each of its rows' cost.
#[derive(Clone, Debug)]
struct StepRows {
    step: Step,
    rows: Vec<u64>,
}

/// Where a preparation stands: the next row of the next step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) struct Cursor {
    step: usize,
    row: u32,
}

/// Every step of one preparation and its rows' costs, in order.
#[derive(Clone, Debug)]
pub(super) struct SlicePlan {
    steps: Vec<StepRows>,
    total: u64,
}

/// The steps a preparation at `sizes` records, the DFG table first where it is wanted.
pub fn steps(sizes: &MapSizes, dfg: bool) -> Vec<Step> {
    let mut steps = Vec::new();
    if dfg {
        steps.push(Step::Dfg);
    }
    steps.extend([Step::Moments, Step::Irradiance, Step::ToCube]);
    steps.extend((1..sizes.source_mips).map(Step::Downsample));
    steps.push(Step::Mirror);
    steps.extend((1..sizes.specular_mips).map(Step::Prefilter));
    steps.extend((0..sizes.lobe_mips).map(Step::Lobe));
    steps
}

impl SlicePlan {
    pub fn new(sizes: &MapSizes, dfg: bool) -> Self {
        let steps: Vec<StepRows> = steps(sizes, dfg)
            .into_iter()
            .map(|step| StepRows {
                step,
                rows: row_costs(sizes, step),
            })
            .collect();
        let total = steps.iter().flat_map(|s| &s.rows).sum();
        Self { steps, total }
    }

    /// Every sample of the preparation.
    pub fn total(&self) -> u64 {
        self.total
    }

    /// The samples before `at`.
    pub fn done(&self, at: Cursor) -> u64 {
        let whole: u64 = self.steps[..at.step.min(self.steps.len())]
            .iter()
            .flat_map(|s| &s.rows)
            .sum();
        let part: u64 = self
            .steps
            .get(at.step)
            .map_or(0, |s| s.rows[..at.row as usize].iter().sum::<u64>());
        whole + part
    }

    pub fn is_done(&self, at: Cursor) -> bool {
        at.step >= self.steps.len()
    }

    /// Whether the DFG table's step ends at or before `at`.
    pub fn dfg_done(&self, at: Cursor) -> bool {
        match self.steps.iter().position(|s| s.step == Step::Dfg) {
            Some(i) => at.step > i,
            None => true,
        }
    }

    /// One frame's slices from `at`: rows in order while their sum stays within `budget`
    /// (`None`: all of them), at least one row; and where the frame ends.
    pub fn frame(&self, mut at: Cursor, budget: Option<u64>) -> (Vec<Slice>, Cursor) {
        let budget = budget.unwrap_or(u64::MAX);
        let mut slices: Vec<Slice> = Vec::new();
        let mut spent = 0u64;
        while let Some(step) = self.steps.get(at.step) {
            let Some(&cost) = step.rows.get(at.row as usize) else {
                at = Cursor {
                    step: at.step + 1,
                    row: 0,
                };
                continue;
            };
            if spent > 0 && spent.saturating_add(cost) > budget {
                break;
            }
            spent = spent.saturating_add(cost);
            match slices.last_mut() {
                Some(last) if last.step == step.step && last.rows.end == at.row => {
                    last.rows.end += 1;
                    last.cost += cost;
                }
                _ => slices.push(Slice {
                    step: step.step,
                    rows: at.row..at.row + 1,
                    cost,
                }),
            }
            at.row += 1;
        }
        (slices, at)
    }

    /// The frames left from `at` at `budget`.
    pub fn frames_left(&self, mut at: Cursor, budget: Option<u64>) -> usize {
        let mut frames = 0;
        while !self.is_done(at) {
            at = self.frame(at, budget).1;
            frames += 1;
            // A step with no rows at the end leaves the cursor done without a slice.
        }
        frames
    }

    /// The most samples one row of the plan takes: the least a frame can record.
    pub fn largest_row(&self) -> u64 {
        self.steps
            .iter()
            .flat_map(|s| &s.rows)
            .copied()
            .max()
            .unwrap_or(0)
    }
}

/// What one sample of `step` costs against a texel summed by the irradiance (measured on
/// llvmpipe, docs/performance.md): a GGX sample is a trilinear cube read, a block of the wide
/// lobes a `pow` and a normalisation.
fn weight(step: Step) -> u64 {
    match step {
        Step::Prefilter(_) => 2,
        Step::Lobe(mip) if mip >= LOBE_FIRST_BLOCKS => 3,
        _ => 1,
    }
}

/// The cost of each row of `step` at `sizes`: fragments × the samples each takes × the
/// sample's [`weight`].
fn row_costs(sizes: &MapSizes, step: Step) -> Vec<u64> {
    let w = weight(step);
    samples(sizes, step).into_iter().map(|c| c * w).collect()
}

/// Each row of `step`'s fragments × the samples each takes.
fn samples(sizes: &MapSizes, step: Step) -> Vec<u64> {
    let s = sizes.specular;
    let uniform = |rows: u32, per_row: u64| vec![per_row; rows as usize];
    match step {
        Step::Dfg => {
            let row: u64 = (0..DFG_TABLE_SIZE).map(|i| u64::from(dfg_samples(i))).sum();
            uniform(DFG_TABLE_SIZE, row)
        }
        Step::Moments => {
            let [bx, by] = sizes.blocks;
            (0..by)
                .map(|j| {
                    let rows =
                        (sizes.height - (j * sizes.block).min(sizes.height)).min(sizes.block);
                    3 * u64::from(bx) * u64::from(rows) * u64::from(sizes.block)
                })
                .collect()
        }
        Step::Irradiance => {
            let blocks = u64::from(sizes.blocks[0] * sizes.blocks[1]);
            uniform(sizes.irradiance, 6 * u64::from(sizes.irradiance) * blocks)
        }
        Step::ToCube | Step::Mirror => uniform(s, 6 * u64::from(s)),
        Step::Downsample(mip) => uniform(s >> mip, 6 * u64::from(s >> mip)),
        Step::Prefilter(mip) => uniform(
            s >> mip,
            6 * u64::from(s >> mip) * u64::from(sizes.specular_samples),
        ),
        Step::Lobe(0) => uniform(
            sizes.lobe,
            6 * u64::from(sizes.lobe) * u64::from(LOBE_GRID * LOBE_GRID),
        ),
        Step::Lobe(mip) => {
            let side = sizes.lobe >> mip;
            let n = super::settings::lobe_exponent(mip);
            let (grid, margin) = if mip < LOBE_FIRST_BLOCKS {
                ([sizes.width, sizes.height], 0.0)
            } else {
                (
                    sizes.blocks,
                    0.75 * std::f32::consts::PI * sizes.block as f32 / sizes.height as f32,
                )
            };
            let reach = lobe_reach(n) + margin;
            (0..side)
                .map(|y| {
                    (0..6)
                        .flat_map(|face| (0..side).map(move |x| (face, x)))
                        .map(|(face, x)| {
                            let uv = [
                                (x as f32 + 0.5) / side as f32,
                                (y as f32 + 0.5) / side as f32,
                            ];
                            window_size(face_direction(face, uv), reach, grid)
                        })
                        .sum()
                })
                .collect()
        }
    }
}

/// `fs_dfg`'s sample count at column `i` (more towards grazing).
fn dfg_samples(i: u32) -> u32 {
    let n_dot_v = ((i as f32 + 0.5) / DFG_TABLE_SIZE as f32).clamp(1e-4, 1.0);
    let factor = (0.25 / n_dot_v).powi(2).clamp(1.0, 256.0);
    (DFG_TABLE_SAMPLES as f32 * factor) as u32
}

/// `lobe_reach` in lobe.wgsl: where cos^n falls to 10⁻⁴.
fn lobe_reach(n: f32) -> f32 {
    ((1e-4f32).ln() / n).exp().clamp(0.0, 1.0).acos()
}

/// `face_direction` in shared.wgsl.
fn face_direction(face: u32, uv: [f32; 2]) -> glam::Vec3 {
    let (a, b) = (uv[0] * 2.0 - 1.0, uv[1] * 2.0 - 1.0);
    let d = match face {
        0 => glam::Vec3::new(1.0, -b, -a),
        1 => glam::Vec3::new(-1.0, -b, a),
        2 => glam::Vec3::new(a, 1.0, b),
        3 => glam::Vec3::new(a, -1.0, -b),
        4 => glam::Vec3::new(a, -b, 1.0),
        _ => glam::Vec3::new(-a, -b, -1.0),
    };
    d.normalize()
}

/// The cells `lobe_window` (lobe.wgsl) visits around `r` in a `grid` of equirect cells: rows
/// × columns (an estimate of its cost: its rounding is not the shader's to the last cell).
fn window_size(r: glam::Vec3, reach: f32, grid: [u32; 2]) -> u64 {
    use std::f32::consts::PI;
    let [width, height] = grid;
    let theta = (r.x * r.x + r.z * r.z).sqrt().atan2(r.y);
    let (lo, hi) = (theta - reach, theta + reach);
    let row0 = (lo / PI * height as f32).floor().clamp(0.0, height as f32);
    let row1 = (hi / PI * height as f32).ceil().clamp(0.0, height as f32);
    let mut count = width;
    if lo > 0.0 && hi < PI {
        let dphi = (reach.sin() / theta.sin()).clamp(0.0, 1.0).asin();
        let half = (dphi / (2.0 * PI) * width as f32).ceil() as i64 + 1;
        if 2 * half + 1 < i64::from(width) {
            count = (2 * half + 1) as u32;
        }
    }
    (row1 - row0).max(0.0) as u64 * u64::from(count)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::environment::EnvironmentMapSettings;

    fn shipped() -> MapSizes {
        MapSizes::of(512, 256, &EnvironmentMapSettings::default())
    }

    #[test]
    fn all_at_once_is_one_frame_of_every_row_of_every_step_in_order() {
        let sizes = shipped();
        let plan = SlicePlan::new(&sizes, true);
        let (slices, end) = plan.frame(Cursor::default(), None);
        assert!(plan.is_done(end));
        assert_eq!(plan.frames_left(Cursor::default(), None), 1);
        let order: Vec<Step> = slices.iter().map(|s| s.step).collect();
        assert_eq!(order, steps(&sizes, true));
        // Each step whole: its rows are its target's (the strip's side at its mip).
        for slice in &slices {
            let rows = match slice.step {
                Step::Dfg => DFG_TABLE_SIZE,
                Step::Moments => sizes.blocks[1],
                Step::Irradiance => sizes.irradiance,
                Step::ToCube | Step::Mirror => sizes.specular,
                Step::Downsample(m) | Step::Prefilter(m) => sizes.specular >> m,
                Step::Lobe(m) => sizes.lobe >> m,
            };
            assert_eq!(slice.rows, 0..rows, "{:?}", slice.step);
        }
        assert_eq!(slices.iter().map(|s| s.cost).sum::<u64>(), plan.total());
    }

    #[test]
    fn a_budget_cuts_every_row_once_in_order_and_no_frame_over_it() {
        let sizes = shipped();
        let plan = SlicePlan::new(&sizes, true);
        // The irradiance's rows, analytically: 6 faces × 32 texels × 128·64 blocks each.
        let irradiance_row = 6 * 32 * 128 * 64;
        assert_eq!(
            row_costs(&sizes, Step::Irradiance),
            vec![irradiance_row; 32]
        );
        // GGX at mip 1: 6 × 64 texels × 512 samples, each weighing two.
        assert_eq!(row_costs(&sizes, Step::Prefilter(1))[0], 2 * 6 * 64 * 512);
        let budget = 4 * irradiance_row;
        assert!(plan.largest_row() <= budget, "{}", plan.largest_row());
        let mut at = Cursor::default();
        let mut frames = 0;
        let mut covered: Vec<(Step, Range<u32>)> = Vec::new();
        while !plan.is_done(at) {
            let (slices, next) = plan.frame(at, Some(budget));
            let cost: u64 = slices.iter().map(|s| s.cost).sum();
            assert!(cost <= budget && cost > 0, "frame {frames}: {cost}");
            assert!((plan.done(next) - plan.done(at)) == cost);
            for s in slices {
                match covered.last_mut() {
                    Some((step, rows)) if *step == s.step => {
                        assert_eq!(rows.end, s.rows.start, "{step:?} in order");
                        rows.end = s.rows.end;
                    }
                    _ => {
                        assert_eq!(s.rows.start, 0, "{:?} from its first row", s.step);
                        covered.push((s.step, s.rows));
                    }
                }
            }
            at = next;
            frames += 1;
        }
        assert_eq!(frames, plan.frames_left(Cursor::default(), Some(budget)));
        let whole = plan.frame(Cursor::default(), None).0;
        let whole: Vec<(Step, Range<u32>)> = whole.into_iter().map(|s| (s.step, s.rows)).collect();
        assert_eq!(covered, whole);
        // No frame could have held the next row too: at least total / budget frames, and a
        // greedy cut wastes less than a row a frame.
        assert!(frames as u64 >= plan.total().div_ceil(budget));
        assert!((frames as u64 - 1) * (budget - plan.largest_row()) < plan.total());
        // The irradiance alone: 32 rows, 4 a frame.
        let irradiance = SlicePlan {
            steps: vec![StepRows {
                step: Step::Irradiance,
                rows: row_costs(&sizes, Step::Irradiance),
            }],
            total: 32 * irradiance_row,
        };
        assert_eq!(irradiance.frames_left(Cursor::default(), Some(budget)), 8);
        assert_eq!(
            irradiance.frames_left(Cursor::default(), Some(budget + 1)),
            8
        );
        assert_eq!(
            irradiance.frames_left(Cursor::default(), Some(budget - 1)),
            11
        );
    }

    #[test]
    fn a_lobe_window_is_the_cap_at_the_equator_and_whole_rows_at_a_pole() {
        // Straight up: every column of the rows within reach.
        let reach = 0.1;
        let grid = [512, 256];
        let rows = (reach / std::f32::consts::PI * 256.0).ceil() as u64;
        assert_eq!(window_size(glam::Vec3::Y, reach, grid), rows * 512);
        // On the equator: about 2·reach across in both directions.
        let across = window_size(glam::Vec3::Z, reach, grid);
        let cells = (2.0 * reach / std::f32::consts::PI * 256.0) as u64;
        assert!(
            across >= cells * cells && across <= (cells + 4) * (cells + 6),
            "{across}"
        );
    }
}
