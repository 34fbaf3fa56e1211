//! How much training a pipeline run spends: restarts and epochs per
//! network. `thesis` is the thesis procedure (the `wishbone train`
//! defaults); `quick` gives networks that run, not networks that are good,
//! in a minute or two, for trying a geometry and for CI.

use std::str::FromStr;

/// A named budget.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Budget {
    Quick,
    Thesis,
}

/// Restarts and epochs of one training run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Training {
    pub restarts: usize,
    pub epochs_ol: usize,
    pub epochs_cl: usize,
    /// Restarts trained in closed loop, the best on the validation block
    /// after open-loop training (`None`: all).
    pub cl_candidates: Option<usize>,
}

impl Budget {
    /// The budget's figures. Thesis: 50 restarts of 100 open-loop + 100
    /// closed-loop epochs (thesis 4.3), the 10 most promising trained in
    /// closed loop, as our shipped networks (`weights/REPORT.md`: the
    /// closed-loop phase is most of a restart's time). Quick: one restart of 20 + 20,
    /// measured 81 s (a_wc, racetrack) and 66 s (q_lca, + excitation) on
    /// two cores shared with a dozen other jobs; closed-loop test nMAE 0.018
    /// and 0.027.
    pub fn training(self) -> Training {
        match self {
            Budget::Quick => Training {
                restarts: 1,
                epochs_ol: 20,
                epochs_cl: 20,
                cl_candidates: None,
            },
            Budget::Thesis => Training {
                restarts: 50,
                epochs_ol: 100,
                epochs_cl: 100,
                cl_candidates: Some(10),
            },
        }
    }
}

impl FromStr for Budget {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "quick" => Ok(Budget::Quick),
            "thesis" => Ok(Budget::Thesis),
            _ => Err(format!("unknown budget `{s}`: give quick or thesis")),
        }
    }
}

impl Training {
    /// The budget with each figure the user gave explicitly in its place.
    pub fn overridden(
        self,
        restarts: Option<usize>,
        epochs_ol: Option<usize>,
        epochs_cl: Option<usize>,
    ) -> Training {
        Training {
            restarts: restarts.unwrap_or(self.restarts),
            epochs_ol: epochs_ol.unwrap_or(self.epochs_ol),
            epochs_cl: epochs_cl.unwrap_or(self.epochs_cl),
            cl_candidates: self.cl_candidates,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thesis_is_the_train_defaults_and_flags_override() {
        let t = "thesis".parse::<Budget>().unwrap().training();
        assert_eq!((t.restarts, t.epochs_ol, t.epochs_cl), (50, 100, 100));
        assert_eq!(t.cl_candidates, Some(10));
        let q = Budget::Quick.training().overridden(Some(3), None, Some(2));
        assert_eq!((q.restarts, q.epochs_ol, q.epochs_cl), (3, 20, 2));
        assert!("fast"
            .parse::<Budget>()
            .unwrap_err()
            .contains("quick or thesis"));
    }
}
