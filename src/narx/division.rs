//! MATLAB `divideblock` after `preparets`: the first `max_delay` samples
//! become initial delay states, the rest is split into consecutive
//! train / validation / test blocks.
//!
//! Several recordings stacked in time (`wishbone train --files a,b`, a
//! user's pairs) are divided one by one ([`divide_files`]): each gives 70 %
//! to training, 15 % to validation and 15 % to test, and each starts its
//! own closed loop from its own first samples. Dividing the stack as one
//! series would train on the first files only and select on the last, and
//! run the loop across the jump between two recordings.

use std::ops::Range;

/// Time-index ranges of one recording in the stacked series.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Division {
    /// First predicted sample; samples before it (back to the recording's
    /// first) are initial delay states.
    pub start: usize,
    pub train: Range<usize>,
    pub val: Range<usize>,
    pub test: Range<usize>,
}

/// Block division of `len` samples with ratios `(train, val, test)`;
/// validation and test sizes are rounded as MATLAB does, training gets the
/// rest.
pub fn divideblock(len: usize, max_delay: usize, ratios: (f64, f64, f64)) -> Division {
    let q = len.saturating_sub(max_delay);
    let total = ratios.0 + ratios.1 + ratios.2;
    let n_test = (ratios.2 / total * q as f64).round() as usize;
    let n_val = (ratios.1 / total * q as f64).round() as usize;
    let n_train = q - n_test - n_val;
    let s = max_delay;
    Division {
        start: s,
        train: s..s + n_train,
        val: s + n_train..s + n_train + n_val,
        test: s + n_train + n_val..len,
    }
}

/// [`divideblock`] of each recording of `lengths` samples, stacked in this
/// order, in indices of the stack.
pub fn divide_files(lengths: &[usize], max_delay: usize, ratios: (f64, f64, f64)) -> Vec<Division> {
    let mut offset = 0;
    lengths
        .iter()
        .map(|&len| {
            let d = divideblock(len, max_delay, ratios);
            let shift = |r: Range<usize>| r.start + offset..r.end + offset;
            let shifted = Division {
                start: d.start + offset,
                train: shift(d.train),
                val: shift(d.val),
                test: shift(d.test),
            };
            offset += len;
            shifted
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_are_consecutive_and_70_15_15() {
        let d = divideblock(240_004, 4, (0.7, 0.15, 0.15));
        assert_eq!(d.start, 4);
        assert_eq!(d.train, 4..168_004);
        assert_eq!(d.val, 168_004..204_004);
        assert_eq!(d.test, 204_004..240_004);
    }

    #[test]
    fn each_file_is_divided_on_its_own_in_stack_indices() {
        let ds = divide_files(&[240_004, 1_004], 4, (0.7, 0.15, 0.15));
        assert_eq!(ds[0], divideblock(240_004, 4, (0.7, 0.15, 0.15)));
        let o = 240_004;
        assert_eq!(ds[1].start, o + 4);
        assert_eq!(ds[1].train, o + 4..o + 704);
        assert_eq!(ds[1].val, o + 704..o + 854);
        assert_eq!(ds[1].test, o + 854..o + 1_004);
    }
}
