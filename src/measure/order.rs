//! Keeping names in the order they were met when lists of them differ: the CSV's columns
//! over rows with different spans, the plot's series over frames with different passes.

/// Adds the items of `items` that `order` lacks, each right after the item before it in
/// `items` (or at the front), so a name that appears only in a later list still sits among
/// its neighbours instead of at the end.
pub fn merge_in_order<T: PartialEq>(order: &mut Vec<T>, items: impl IntoIterator<Item = T>) {
    let mut at = 0;
    for item in items {
        match order.iter().position(|known| *known == item) {
            Some(index) => at = index + 1,
            None => {
                order.insert(at, item);
                at += 1;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_new_name_goes_after_its_predecessor() {
        let mut order = vec!["gpu_ms.scene", "gpu_ms_p95.scene"];
        merge_in_order(
            &mut order,
            [
                "gpu_ms.shadow",
                "gpu_ms.scene",
                "gpu_ms.ssao",
                "gpu_ms_p95.scene",
                "passes.ssao",
            ],
        );
        assert_eq!(
            order,
            [
                "gpu_ms.shadow",
                "gpu_ms.scene",
                "gpu_ms.ssao",
                "gpu_ms_p95.scene",
                "passes.ssao"
            ]
        );
        // Nothing new: nothing moves.
        merge_in_order(&mut order, ["gpu_ms.scene"]);
        assert_eq!(order.len(), 5);
    }
}
