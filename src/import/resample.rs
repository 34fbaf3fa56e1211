//! The time base of a user's file: the regularity check, and the
//! resampling onto our 1 ms grid.
//!
//! Three cases, by the file's step h against our T = 1 ms:
//! - on the grid already (every stamp within the tolerance of
//!   t_0 + k T): the samples are taken as they are, so our own layout
//!   goes through bit for bit;
//! - coarser (h > T): linear interpolation. Upsampling adds no
//!   information: the signal above 1/(2h) is gone either way. Linear
//!   interpolation is exact at the samples, cannot overshoot past a
//!   neighbouring sample (a cleat or a stop contact stays inside the range
//!   the file has, unlike a spline or sinc interpolation), and errs by at
//!   most h^2/8 |x''| between them;
//! - finer (h < T): the mean, over the window [t - T/2, t + T/2], of the
//!   file's linear interpolant. Plain sampling would fold everything
//!   between 500 Hz and 1/(2h) into 0..500 Hz at full amplitude; the
//!   window mean is an anti-alias filter (a 1 ms boxcar on the
//!   interpolant: gain 0 at 1 kHz, 0.5 to 0.64 at 500 Hz, above 0.99 up to
//!   50 Hz; [1, 2, 1] / 4 from 0.5 ms) that works for any ratio and for
//!   the small jitter the tolerance admits. Hub loads and suspension
//!   responses of interest lie below 50 Hz, where it takes less than 1 %.

use crate::data::SAMPLE_TIME;

/// A row that breaks the regular time base: its index and the fault.
#[derive(Debug, Clone, PartialEq)]
pub struct Irregular {
    pub row: usize,
    pub fault: String,
}

/// The file's step, the median of its steps, if every step is positive
/// and within `tol` (a fraction) of it.
pub fn regular_step(time: &[f64], tol: f64) -> Result<f64, Irregular> {
    let steps: Vec<f64> = time.windows(2).map(|w| w[1] - w[0]).collect();
    if let Some(k) = steps.iter().position(|&d| d <= 0.0) {
        let fault = if steps[k] == 0.0 {
            format!("time {} repeats the previous row's", time[k + 1])
        } else {
            format!("time {} goes back from {}", time[k + 1], time[k])
        };
        return Err(Irregular { row: k + 1, fault });
    }
    let step = median(&mut steps.clone());
    if let Some(k) = steps.iter().position(|&d| (d - step).abs() > tol * step) {
        return Err(Irregular {
            row: k + 1,
            fault: format!(
                "step {:e} s from the previous row differs from the file's step {step:e} s by more than {tol} of it (a gap, jitter or a change of rate)",
                steps[k]
            ),
        });
    }
    Ok(step)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Whether every stamp lies within `tol` of a step of t_0 + k T.
pub fn on_grid(time: &[f64], tol: f64) -> bool {
    time.iter()
        .enumerate()
        .all(|(k, &t)| (t - time[0] - k as f64 * SAMPLE_TIME).abs() <= tol * SAMPLE_TIME)
}

/// For a file [`on_grid`]: the row nearest the grid point `start`.
pub fn first_on_grid(time: &[f64], start: f64) -> usize {
    ((start - time[0]) / SAMPLE_TIME).round() as usize
}

/// `x` (sampled at `time`, regular with step `step`) at the `rows` grid
/// points `start + j T`, by the method of the module documentation.
/// `passthrough` is [`on_grid`] of `time`.
pub fn resample(
    time: &[f64],
    x: &[f64],
    step: f64,
    passthrough: bool,
    start: f64,
    rows: usize,
) -> Vec<f64> {
    if passthrough {
        let first = first_on_grid(time, start);
        return x[first..first + rows].to_vec();
    }
    let grid = (0..rows).map(|j| start + j as f64 * SAMPLE_TIME);
    if step > SAMPLE_TIME {
        grid.map(|t| interpolate(time, x, t)).collect()
    } else {
        let (first, last) = (time[0], time[time.len() - 1]);
        grid.map(|t| {
            // Centred on t, narrowed near the ends rather than cut: a cut
            // window would shift the mean by x' T / 4 at the first row.
            let half = (0.5 * SAMPLE_TIME).min(t - first).min(last - t);
            if half > 0.0 {
                window_mean(time, x, t - half, t + half)
            } else {
                interpolate(time, x, t)
            }
        })
        .collect()
    }
}

/// Index k of the segment [t_k, t_k+1] that holds `t` (clamped to the
/// first and last segment).
fn segment(time: &[f64], t: f64) -> usize {
    time.partition_point(|&s| s <= t)
        .saturating_sub(1)
        .min(time.len() - 2)
}

/// The linear interpolant at `t`, clamped to the file's span; exactly the
/// sample where `t` is a sample time.
fn interpolate(time: &[f64], x: &[f64], t: f64) -> f64 {
    let k = segment(time, t);
    let w = ((t - time[k]) / (time[k + 1] - time[k])).clamp(0.0, 1.0);
    if w == 0.0 {
        x[k]
    } else if w == 1.0 {
        x[k + 1]
    } else {
        x[k] + w * (x[k + 1] - x[k])
    }
}

/// Mean of the linear interpolant over [a, b] (inside the file's span):
/// the trapezoids of the segments inside, and the cut pieces at both ends.
fn window_mean(time: &[f64], x: &[f64], a: f64, b: f64) -> f64 {
    let mut area = 0.0;
    let mut k = segment(time, a);
    let mut left = a;
    while k + 1 < time.len() && time[k] < b {
        let right = time[k + 1].min(b);
        if right > left {
            area +=
                0.5 * (right - left) * (interpolate(time, x, left) + interpolate(time, x, right));
        }
        left = right;
        k += 1;
    }
    area / (b - a)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn irregular_rows_are_found() {
        let t = [0.0, 0.002, 0.004, 0.004, 0.008];
        assert_eq!(regular_step(&t, 1e-3).unwrap_err().row, 3);
        let t = [0.0, 0.002, 0.004, 0.003];
        let e = regular_step(&t, 1e-3).unwrap_err();
        assert_eq!(e.row, 3);
        assert!(e.fault.contains("goes back"), "{}", e.fault);
        // A dropped sample: the gap row, not a row before it.
        let t = [0.0, 0.002, 0.004, 0.008, 0.010, 0.012];
        assert_eq!(regular_step(&t, 1e-3).unwrap_err().row, 3);
        let t = [0.0, 0.002, 0.004_000_001, 0.006];
        assert_eq!(regular_step(&t, 1e-3).unwrap(), 0.002);
    }

    #[test]
    fn window_mean_of_a_line_is_its_centre_value() {
        let t: Vec<f64> = (0..11).map(|k| k as f64 * 0.3e-3).collect();
        let x: Vec<f64> = t.iter().map(|t| 2.0 + 5e3 * t).collect();
        let m = window_mean(&t, &x, 0.7e-3, 1.7e-3);
        assert!((m - (2.0 + 5e3 * 1.2e-3)).abs() < 1e-12, "{m}");
        // Near the start the window narrows, centred: still the line.
        let y = resample(&t, &x, 0.3e-3, false, 0.0, 3);
        for (j, y) in y.iter().enumerate() {
            assert!((y - (2.0 + 5.0 * j as f64)).abs() < 1e-12, "{j}: {y}");
        }
    }
}
