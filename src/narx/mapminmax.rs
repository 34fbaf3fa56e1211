//! MATLAB `mapminmax`: per-channel affine map of `[min, max]` onto `[-1, 1]`.
//!
//! Fitted on all data of a channel before the data division (as MATLAB does
//! in `narxnet`), stored with the weights, and undone on the network output.

use serde::{Deserialize, Serialize};

/// Smallest and largest value of each channel of time-major data
/// (`data[k * channels + c]`).
pub fn channel_range(data: &[f64], channels: usize) -> (Vec<f64>, Vec<f64>) {
    let mut min = vec![f64::INFINITY; channels];
    let mut max = vec![f64::NEG_INFINITY; channels];
    for row in data.chunks_exact(channels) {
        for c in 0..channels {
            min[c] = min[c].min(row[c]);
            max[c] = max[c].max(row[c]);
        }
    }
    (min, max)
}

/// The per-channel ranges of one signal group (inputs or outputs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MapMinMax {
    /// Smallest value per channel (physical units of the channel).
    pub min: Vec<f64>,
    /// Largest value per channel; always `> min`.
    pub max: Vec<f64>,
}

impl MapMinMax {
    /// Fit on time-major data (`data[k * channels + c]`).
    ///
    /// A constant channel gets `max = min + 2`, i.e. gain 1 and every value
    /// mapped to -1: exactly what MATLAB's `mapminmax` does for a constant
    /// row, and it keeps `min < max` for the weights file.
    pub fn fit(data: &[f64], channels: usize) -> Self {
        let (min, mut max) = channel_range(data, channels);
        for c in 0..channels {
            if max[c] - min[c] <= f64::EPSILON * min[c].abs().max(1.0) {
                max[c] = min[c] + 2.0;
            }
        }
        Self { min, max }
    }

    pub fn channels(&self) -> usize {
        self.min.len()
    }

    /// Gain of channel `c`: `2 / (max - min)`.
    #[inline]
    pub fn gain(&self, c: usize) -> f64 {
        2.0 / (self.max[c] - self.min[c])
    }

    /// Physical value of channel `c` to [-1, 1].
    #[inline]
    pub fn apply(&self, c: usize, x: f64) -> f64 {
        (x - self.min[c]) * self.gain(c) - 1.0
    }

    /// [-1, 1] back to the physical value of channel `c`.
    #[inline]
    pub fn reverse(&self, c: usize, y: f64) -> f64 {
        (y + 1.0) / self.gain(c) + self.min[c]
    }

    /// Normalise time-major data.
    pub fn apply_all(&self, data: &[f64]) -> Vec<f64> {
        let n = self.channels();
        data.iter()
            .enumerate()
            .map(|(i, &x)| self.apply(i % n, x))
            .collect()
    }

    /// Undo [`MapMinMax::apply_all`].
    pub fn reverse_all(&self, data: &[f64]) -> Vec<f64> {
        let n = self.channels();
        data.iter()
            .enumerate()
            .map(|(i, &y)| self.reverse(i % n, y))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_maps_onto_unit_interval_and_back() {
        let data = [0.0, 10.0, 5.0, -10.0, 10.0, 0.0];
        let m = MapMinMax::fit(&data, 2);
        assert_eq!(m.min, vec![0.0, -10.0]);
        assert_eq!(m.max, vec![10.0, 10.0]);
        let n = m.apply_all(&data);
        assert_eq!(n, vec![-1.0, 1.0, 0.0, -1.0, 1.0, 0.0]);
        let back = m.reverse_all(&n);
        for (a, b) in back.iter().zip(&data) {
            assert!((a - b).abs() < 1e-12);
        }
    }

    #[test]
    fn constant_channel_maps_to_minus_one_like_matlab() {
        let m = MapMinMax::fit(&[3.0, 3.0, 3.0], 1);
        assert!(m.min[0] < m.max[0]);
        assert_eq!(m.apply(0, 3.0), -1.0);
        assert_eq!(m.gain(0), 1.0);
    }
}
