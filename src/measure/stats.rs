//! Order statistics of a run's samples. Medians and percentiles, not means, because one frame
//! that a busy machine delayed must not move the number a person compares.

/// The middle value (the mean of the two middle ones for an even count); `None` when empty.
pub fn median(values: &[f64]) -> Option<f64> {
    let v = sorted(values);
    let n = v.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(v[n / 2]),
        _ => Some((v[n / 2 - 1] + v[n / 2]) / 2.0),
    }
}

/// Nearest-rank percentile: the smallest value with at least `p` % of the values at or below
/// it; `None` when empty.
pub fn percentile(values: &[f64], p: f64) -> Option<f64> {
    let v = sorted(values);
    if v.is_empty() {
        return None;
    }
    let rank = ((p / 100.0) * v.len() as f64).ceil() as usize;
    Some(v[rank.clamp(1, v.len()) - 1])
}

/// The median of counts: the upper middle one for an even number, so that the result is a
/// count some frame really had (a mean of two would be a count no frame had).
pub fn median_count(values: impl IntoIterator<Item = u64>) -> Option<u64> {
    let mut v: Vec<u64> = values.into_iter().collect();
    v.sort_unstable();
    v.get(v.len() / 2).copied()
}

fn sorted(values: &[f64]) -> Vec<f64> {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_of_odd_and_even_counts_by_hand() {
        assert_eq!(median(&[]), None);
        assert_eq!(median(&[7.0]), Some(7.0));
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        // Sorted 1, 2, 3, 4: the mean of 2 and 3.
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
        // One slow frame does not move it.
        assert_eq!(median(&[1.0, 1.0, 1.0, 1.0, 90.0]), Some(1.0));
    }

    #[test]
    fn nearest_rank_percentile_by_hand() {
        let v: Vec<f64> = (1..=20).map(f64::from).collect();
        // 95 % of 20 values is rank 19.
        assert_eq!(percentile(&v, 95.0), Some(19.0));
        assert_eq!(percentile(&v, 100.0), Some(20.0));
        // 50 % of 20 is rank 10; 0 % clamps to the first.
        assert_eq!(percentile(&v, 50.0), Some(10.0));
        assert_eq!(percentile(&v, 0.0), Some(1.0));
        // 95 % of 6 values is rank ceil(5.7) = 6: the largest.
        assert_eq!(percentile(&[6.0, 1.0, 5.0, 2.0, 4.0, 3.0], 95.0), Some(6.0));
        assert_eq!(percentile(&[7.0], 95.0), Some(7.0));
        assert_eq!(percentile(&[], 95.0), None);
    }

    #[test]
    fn median_count_is_a_count_that_occurred() {
        assert_eq!(median_count([]), None);
        assert_eq!(median_count([36, 12, 24]), Some(24));
        // Even count: the upper middle, not 30.
        assert_eq!(median_count([40, 20, 10, 30]), Some(30));
    }
}
