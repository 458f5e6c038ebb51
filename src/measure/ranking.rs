//! Ranking models on a shared, drifting device (llvmpipe on a busy machine), where one run's
//! p95 is often far above its median and two medians taken a minute apart differ by more than
//! the models do.
//!
//! The run interleaves the modes round-robin in blocks of a few frames each (the floor, every
//! model, the floor again, …), so a slowdown that lasts seconds hits every mode alike. Per
//! block, each mode's median frame is divided by the unlit floor's median of the same block:
//! a slowdown that lasts a block raises both and cancels in their ratio. A model's estimate
//! is the median of its block ratios, with a bootstrap 95 % interval (blocks resampled with
//! a fixed seed, so the same samples always give the same interval). Two models are ranked
//! only when their intervals do not overlap.
//!
//! Chosen over "the minimum of repeated blocks": the minimum is the best case a busy machine
//! happened to allow, a tail value that a single lucky block sets; the median of paired ratios
//! uses every block and comes with an interval that says how far to trust it.

use std::cmp::Ordering;

use super::stats::{median, percentile};

/// Blocks below which a median's interval says nothing: the model is not ranked.
pub const MIN_BLOCKS: usize = 5;
/// Bootstrap resamples: enough that the interval's ends move by well under 1 % between seeds.
const RESAMPLES: usize = 2000;
/// The bootstrap's seed: a fixed one, so a result can be reproduced from its samples.
const SEED: u64 = 0x5eed_1ab5;

/// A model's cost over the floor: the median block ratio and its 95 % interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Estimate {
    pub ratio: f64,
    pub low: f64,
    pub high: f64,
    pub blocks: usize,
}

impl Estimate {
    /// "2.13× [2.05, 2.21]": the median ratio and its 95 % interval, as the bench's table and
    /// the window's Measure both write it.
    pub fn label(&self) -> String {
        ratio_label(self.ratio, Some((self.low, self.high)))
    }
}

/// A ratio to the floor with its interval where there is one: "2.13× [2.05, 2.21]", or
/// "2.13×" alone.
pub fn ratio_label(ratio: f64, interval: Option<(f64, f64)>) -> String {
    match interval {
        Some((low, high)) => format!("{ratio:.2}× [{low:.2}, {high:.2}]"),
        None => format!("{ratio:.2}×"),
    }
}

/// The ratio of each block's `model` median to the same block's `floor` median; blocks where
/// either has no time (or the floor measured 0) are left out.
pub fn block_ratios(model: &[Option<f64>], floor: &[Option<f64>]) -> Vec<f64> {
    model
        .iter()
        .zip(floor)
        .filter_map(|(&m, &f)| match (m, f) {
            (Some(m), Some(f)) if f > 0.0 && m.is_finite() => Some(m / f),
            _ => None,
        })
        .collect()
}

/// The median of `ratios` with a bootstrap 95 % interval; `None` with fewer than
/// [`MIN_BLOCKS`] blocks.
pub fn estimate(ratios: &[f64]) -> Option<Estimate> {
    if ratios.len() < MIN_BLOCKS {
        return None;
    }
    let mut random = SplitMix64(SEED);
    let mut resample = vec![0.0; ratios.len()];
    let medians: Vec<f64> = (0..RESAMPLES)
        .filter_map(|_| {
            for value in &mut resample {
                *value = ratios[random.below(ratios.len())];
            }
            median(&resample)
        })
        .collect();
    Some(Estimate {
        ratio: median(ratios)?,
        low: percentile(&medians, 2.5)?,
        high: percentile(&medians, 97.5)?,
        blocks: ratios.len(),
    })
}

/// `a` against `b`: `Less` when `a` is cheaper beyond doubt (its whole interval below
/// `b`'s), `Greater` the other way, `None` when the intervals overlap (not ranked).
pub fn compare(a: &Estimate, b: &Estimate) -> Option<Ordering> {
    if a.high < b.low {
        Some(Ordering::Less)
    } else if b.high < a.low {
        Some(Ordering::Greater)
    } else {
        None
    }
}

/// What a run says about the models, in words: the models cheapest first joined by "<"
/// where their intervals separate and "≈" where they overlap, a sentence for each pair not
/// ranked, and which models had too few blocks to say anything.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Ranking {
    /// "Cheapest first: Flat < Gouraud ≈ Phong"; empty when no model has an estimate.
    pub order: String,
    /// "Gouraud and Phong: within each other's spread, not ranked."
    pub unranked: Vec<String>,
    /// Models without an estimate.
    pub without_estimate: Vec<String>,
}

/// The ranking of `models` (each a name and its estimate, if any).
pub fn rank(models: &[(&str, Option<Estimate>)]) -> Ranking {
    let mut known: Vec<(&str, Estimate)> = models
        .iter()
        .filter_map(|&(name, e)| Some((name, e?)))
        .collect();
    known.sort_by(|a, b| a.1.ratio.total_cmp(&b.1.ratio));
    let mut ranking = Ranking {
        without_estimate: models
            .iter()
            .filter(|(_, e)| e.is_none())
            .map(|(name, _)| (*name).to_owned())
            .collect(),
        ..Ranking::default()
    };
    let Some((first, _)) = known.first() else {
        return ranking;
    };
    ranking.order = format!("Cheapest first: {first}");
    // Neighbours whose intervals overlap, gathered into runs: one sentence per run.
    let mut run: Vec<&str> = vec![first];
    for pair in known.windows(2) {
        let ((_, ea), (b, eb)) = (pair[0], pair[1]);
        if compare(&ea, &eb).is_some() {
            ranking.order += &format!(" < {b}");
            ranking.unranked.extend(not_ranked(&run));
            run.clear();
        } else {
            ranking.order += &format!(" ≈ {b}");
        }
        run.push(b);
    }
    ranking.unranked.extend(not_ranked(&run));
    ranking
}

/// The sentence for a run of neighbours by cost whose intervals overlap: "Phong and
/// Blinn-Phong: within each other's spread, not ranked."; a longer run, each with the next;
/// `None` for a model alone.
fn not_ranked(run: &[&str]) -> Option<String> {
    match run {
        [] | [_] => None,
        [a, b] => Some(format!(
            "{a} and {b}: within each other's spread, not ranked."
        )),
        [rest @ .., last] => Some(format!(
            "{} and {last}: each within the next one's spread, not ranked.",
            rest.join(", ")
        )),
    }
}

/// A small, well-mixed generator (Steele, Lea and Flood's SplitMix64): the bootstrap needs
/// reproducible indices, not cryptographic ones.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// An index below `n` (the modulo's bias is below 2⁻⁵⁰ for the counts used here).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(ratio: f64, low: f64, high: f64) -> Estimate {
        Estimate {
            ratio,
            low,
            high,
            blocks: 10,
        }
    }

    #[test]
    fn ratios_pair_each_block_with_the_floor_of_the_same_block() {
        // The machine slowed down in block 1: both doubled, the ratio did not move.
        let floor = [Some(10.0), Some(20.0), Some(10.0), None, Some(0.0)];
        let model = [Some(15.0), Some(30.0), None, Some(9.0), Some(4.0)];
        assert_eq!(block_ratios(&model, &floor), [1.5, 1.5]);
    }

    #[test]
    fn the_estimate_is_the_median_with_an_interval_around_it() {
        let ratios = [1.5, 1.4, 1.6, 1.5, 1.45, 1.55, 1.5, 9.0, 1.52, 1.48];
        let e = estimate(&ratios).expect("ten blocks");
        // Sorted: 1.4 1.45 1.48 1.5 1.5 | 1.5 1.52 1.55 1.6 9.0 → median 1.5; the one block
        // a busy machine spoilt (9.0) moves neither it nor the interval far.
        assert_eq!(e.ratio, 1.5);
        assert_eq!(e.blocks, 10);
        assert!(e.low <= 1.5 && e.high >= 1.5, "{e:?}");
        assert!(e.low >= 1.4 && e.high <= 1.6, "{e:?}");
        // A resampled median is a value of the samples or the mean of two: the interval's
        // ends lie within the samples' range.
        assert!(e.low >= 1.4 && e.high < 9.0);
        // The fixed seed: the same samples give the same interval.
        assert_eq!(estimate(&ratios), Some(e));
    }

    #[test]
    fn identical_blocks_give_an_interval_of_width_zero() {
        let e = estimate(&[2.0; 6]).expect("six blocks");
        assert_eq!((e.ratio, e.low, e.high), (2.0, 2.0, 2.0));
    }

    #[test]
    fn a_constant_sample_has_an_interval_of_width_zero_at_its_value() {
        // Not only at a round value: any constant, however many blocks.
        for (value, blocks) in [(1.0, 5), (1.618_034, 9), (0.37, 40)] {
            let e = estimate(&vec![value; blocks]).expect("enough blocks");
            assert_eq!(
                (e.ratio, e.low, e.high, e.blocks),
                (value, value, value, blocks)
            );
        }
    }

    #[test]
    fn two_well_separated_groups_are_ranked_and_overlapping_ones_are_not() {
        // Blocks of a model near 1.2 and of one near 2.0, each within ±0.05: every resampled
        // median of the first lies in 1.15..=1.25, of the second in 1.95..=2.05.
        let spread = [-0.05, 0.0, 0.05, -0.02, 0.02, 0.01, -0.01, 0.03];
        let cheap: Vec<f64> = spread.iter().map(|d| 1.2 + d).collect();
        let dear: Vec<f64> = spread.iter().map(|d| 2.0 + d).collect();
        let (a, b) = (
            estimate(&cheap).expect("8 blocks"),
            estimate(&dear).expect("8 blocks"),
        );
        assert!(a.low >= 1.15 && a.high <= 1.25, "{a:?}");
        assert!(b.low >= 1.95 && b.high <= 2.05, "{b:?}");
        assert_eq!(compare(&a, &b), Some(Ordering::Less));
        let ranking = rank(&[("Dear", Some(b)), ("Cheap", Some(a))]);
        assert_eq!(ranking.order, "Cheapest first: Cheap < Dear");
        assert!(ranking.unranked.is_empty());
        // The same spread around 1.2 and 1.21: the intervals overlap, no rank.
        let close: Vec<f64> = spread.iter().map(|d| 1.21 + d).collect();
        let c = estimate(&close).expect("8 blocks");
        assert_eq!(compare(&a, &c), None);
    }

    #[test]
    fn an_estimate_reads_as_its_ratio_and_interval() {
        assert_eq!(at(2.134, 2.051, 2.2149).label(), "2.13× [2.05, 2.21]");
        assert_eq!(ratio_label(1.0, None), "1.00×");
        assert_eq!(ratio_label(1.0, Some((1.0, 1.0))), "1.00× [1.00, 1.00]");
    }

    #[test]
    fn too_few_blocks_give_no_estimate() {
        assert_eq!(estimate(&[1.0, 1.1, 1.2, 1.3]), None);
        assert_eq!(estimate(&[]), None);
    }

    #[test]
    fn models_are_ranked_only_when_their_intervals_separate() {
        let flat = at(1.1, 1.05, 1.15);
        let phong = at(1.6, 1.5, 1.7);
        let blinn = at(1.65, 1.55, 1.75);
        assert_eq!(compare(&flat, &phong), Some(Ordering::Less));
        assert_eq!(compare(&phong, &flat), Some(Ordering::Greater));
        assert_eq!(compare(&phong, &blinn), None);
        // Touching ends overlap.
        assert_eq!(compare(&at(1.0, 0.9, 1.5), &at(2.0, 1.5, 2.5)), None);
    }

    #[test]
    fn the_ranking_says_plainly_which_pairs_overlap() {
        let ranking = rank(&[
            ("Phong", Some(at(1.6, 1.5, 1.7))),
            ("Flat", Some(at(1.1, 1.05, 1.15))),
            ("Blinn-Phong", Some(at(1.65, 1.55, 1.75))),
            ("Toon", None),
        ]);
        assert_eq!(ranking.order, "Cheapest first: Flat < Phong ≈ Blinn-Phong");
        assert_eq!(
            ranking.unranked,
            ["Phong and Blinn-Phong: within each other's spread, not ranked."]
        );
        assert_eq!(ranking.without_estimate, ["Toon"]);
        // A run of three that overlap in turn is one sentence; a model apart is ranked.
        let ranking = rank(&[
            ("Flat", Some(at(1.0, 0.9, 1.1))),
            ("Gouraud", Some(at(1.15, 1.05, 1.25))),
            ("Lambert", Some(at(1.3, 1.2, 1.4))),
            ("Phong", Some(at(2.0, 1.9, 2.1))),
        ]);
        assert_eq!(
            ranking.order,
            "Cheapest first: Flat ≈ Gouraud ≈ Lambert < Phong"
        );
        assert_eq!(
            ranking.unranked,
            ["Flat, Gouraud and Lambert: each within the next one's spread, not ranked."]
        );
        assert_eq!(rank(&[("Toon", None)]).order, "");
    }
}
