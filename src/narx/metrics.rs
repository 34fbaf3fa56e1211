//! Quality measures of thesis section 4.4, one definition for the trainer,
//! the training report and the maneuver comparison.
//!
//! All functions take time-major signals (`y[k * channels + c]`) of equal
//! length and return one value per channel; "overall" is the mean over the
//! channels (thesis Table 5-1).
//!
//! - MSE: mean of squared errors.
//! - nMAE = MAE / |t_max - t_min| (eq. 4-6). The thesis text divides by the
//!   range "of estimated values"; we divide by the range of the *target*,
//!   so a network cannot lower its score by producing a wider output.
//! - R2 = 1 - sum (t - y)^2 / sum (t - mean t)^2.
//!
//! A channel whose target is constant (e.g. `F_lcas_x`: the strut and the
//! LCA axis lie in planes that keep its force free of x) has no range and
//! no variance: its nMAE and R2 are NaN (`null` in JSON) and the overall
//! figures average the channels that have them.

/// Per-channel errors of a prediction `y` against a target `t`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Metrics {
    pub mse: Vec<f64>,
    #[serde(with = "nan_as_null")]
    pub nmae: Vec<f64>,
    #[serde(with = "nan_as_null")]
    pub r2: Vec<f64>,
}

impl Metrics {
    pub fn of(y: &[f64], t: &[f64], channels: usize) -> Self {
        Self {
            mse: mse(y, t, channels),
            nmae: nmae(y, t, channels),
            r2: r2(y, t, channels),
        }
    }

    pub fn mse_overall(&self) -> f64 {
        mean(&self.mse)
    }

    pub fn nmae_overall(&self) -> f64 {
        mean(&self.nmae)
    }

    pub fn r2_overall(&self) -> f64 {
        mean(&self.r2)
    }
}

/// Mean of the defined (non-NaN) values of a slice (NaN if there are none).
pub fn mean(v: &[f64]) -> f64 {
    let (sum, n) = v
        .iter()
        .filter(|x| !x.is_nan())
        .fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    sum / n as f64
}

/// Serde for metric vectors: NaN (undefined) as JSON `null`.
pub mod nan_as_null {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(v.iter().map(|x| (!x.is_nan()).then_some(*x)))
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
        let v: Vec<Option<f64>> = Vec::deserialize(d)?;
        Ok(v.into_iter().map(|x| x.unwrap_or(f64::NAN)).collect())
    }
}

fn check(y: &[f64], t: &[f64], channels: usize) -> usize {
    assert_eq!(y.len(), t.len(), "prediction and target of equal length");
    assert!(channels > 0 && t.len().is_multiple_of(channels) && !t.is_empty());
    t.len() / channels
}

/// Mean squared error per channel.
pub fn mse(y: &[f64], t: &[f64], channels: usize) -> Vec<f64> {
    let n = check(y, t, channels);
    (0..channels)
        .map(|c| {
            (0..n)
                .map(|k| (t[k * channels + c] - y[k * channels + c]).powi(2))
                .sum::<f64>()
                / n as f64
        })
        .collect()
}

/// Mean absolute error per channel divided by the target's range.
pub fn nmae(y: &[f64], t: &[f64], channels: usize) -> Vec<f64> {
    let n = check(y, t, channels);
    (0..channels)
        .map(|c| {
            let (mut lo, mut hi, mut sum) = (f64::INFINITY, f64::NEG_INFINITY, 0.0);
            for k in 0..n {
                let tk = t[k * channels + c];
                lo = lo.min(tk);
                hi = hi.max(tk);
                sum += (tk - y[k * channels + c]).abs();
            }
            if hi > lo {
                sum / n as f64 / (hi - lo)
            } else {
                f64::NAN
            }
        })
        .collect()
}

/// Coefficient of determination per channel.
pub fn r2(y: &[f64], t: &[f64], channels: usize) -> Vec<f64> {
    let n = check(y, t, channels);
    (0..channels)
        .map(|c| {
            let mean_t = (0..n).map(|k| t[k * channels + c]).sum::<f64>() / n as f64;
            let (mut res, mut tot) = (0.0, 0.0);
            for k in 0..n {
                let tk = t[k * channels + c];
                res += (tk - y[k * channels + c]).powi(2);
                tot += (tk - mean_t).powi(2);
            }
            if tot > 0.0 {
                1.0 - res / tot
            } else {
                f64::NAN
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_values() {
        // channel 0: t = 0,1,2,3 ; y = t + 0.5 ; channel 1: perfect.
        let t = [0.0, 5.0, 1.0, 6.0, 2.0, 7.0, 3.0, 8.0];
        let y = [0.5, 5.0, 1.5, 6.0, 2.5, 7.0, 3.5, 8.0];
        let m = Metrics::of(&y, &t, 2);
        assert_eq!(m.mse, vec![0.25, 0.0]);
        assert!((m.nmae[0] - 0.5 / 3.0).abs() < 1e-15);
        assert_eq!(m.nmae[1], 0.0);
        // R2 = 1 - 4*0.25 / 5 = 0.8
        assert!((m.r2[0] - 0.8).abs() < 1e-15);
        assert_eq!(m.r2[1], 1.0);
        assert!((m.nmae_overall() - 0.5 / 6.0).abs() < 1e-15);
    }

    #[test]
    fn a_constant_target_channel_is_left_out_of_the_overall_figures() {
        // channel 1 is constant (like F_lcas_x of our geometry).
        let t = [0.0, 2.0, 1.0, 2.0, 2.0, 2.0];
        let y = [0.5, 2.0, 1.5, 2.0, 2.5, 2.0];
        let m = Metrics::of(&y, &t, 2);
        assert!(m.nmae[1].is_nan() && m.r2[1].is_nan());
        assert!((m.nmae_overall() - 0.25).abs() < 1e-15);
        let json = serde_json::to_string(&m).unwrap();
        assert!(json.contains("null"), "{json}");
        let back: Metrics = serde_json::from_str(&json).unwrap();
        assert!(back.nmae[1].is_nan() && back.nmae[0] == m.nmae[0]);
    }
}
