//! Hyperparameter grid search (thesis section 4.4, Table 4-1), resumable.
//!
//! Every grid point runs the full procedure with its restarts (in
//! parallel) and records the median and best closed-loop test nMAE and MSE
//! over the restarts. Finished points are appended to a JSON-lines cache as
//! they complete; a rerun skips every point already in it.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use serde::{Deserialize, Deserializer, Serialize};

use super::network::Activation;
use super::procedure::{self, Event, ProcedureError, ProcedureOptions, TrainingData};
use super::train::Algorithm;

/// The grid: every combination is one point.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    pub hidden: Vec<usize>,
    pub n_u: Vec<usize>,
    pub n_y: Vec<usize>,
    pub activation: Vec<Activation>,
    pub algorithm: Vec<Algorithm>,
}

impl Grid {
    /// All points with the shared budget of `base`.
    pub fn points(&self, base: &ProcedureOptions) -> Vec<ProcedureOptions> {
        let mut v = Vec::new();
        for &algorithm in &self.algorithm {
            for &activation in &self.activation {
                for &hidden in &self.hidden {
                    for &n_u in &self.n_u {
                        for &n_y in &self.n_y {
                            v.push(ProcedureOptions {
                                hidden,
                                n_u,
                                n_y,
                                activation,
                                algorithm,
                                ..base.clone()
                            });
                        }
                    }
                }
            }
        }
        v
    }
}

/// One finished grid point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SearchRow {
    pub hidden: usize,
    pub n_u: usize,
    pub n_y: usize,
    pub activation: Activation,
    pub algorithm: Algorithm,
    pub restarts: usize,
    pub epochs_ol: usize,
    pub epochs_cl: usize,
    pub seed: u64,
    pub parameters: usize,
    #[serde(deserialize_with = "null_as_inf")]
    pub median_nmae_cl: f64,
    #[serde(deserialize_with = "null_as_inf")]
    pub best_nmae_cl: f64,
    #[serde(deserialize_with = "null_as_inf")]
    pub median_mse_cl: f64,
    #[serde(deserialize_with = "null_as_inf")]
    pub best_mse_cl: f64,
    pub seconds: f64,
}

/// serde_json writes a non-finite `f64` as `null`; a point whose restarts
/// mostly diverged has an infinite median (diverged errors are +inf), and
/// the cache must read it back, or the next run could not resume.
fn null_as_inf<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::INFINITY))
}

impl SearchRow {
    /// Whether this cached row is the result of training with `o` (the
    /// resume key).
    pub fn matches(&self, o: &ProcedureOptions) -> bool {
        (
            self.hidden,
            self.n_u,
            self.n_y,
            self.activation,
            self.algorithm,
            self.restarts,
            self.epochs_ol,
            self.epochs_cl,
            self.seed,
        ) == (
            o.hidden,
            o.n_u,
            o.n_y,
            o.activation,
            o.algorithm,
            o.restarts,
            o.epochs_ol,
            o.epochs_cl,
            o.seed,
        )
    }
}

#[derive(Debug, thiserror::Error)]
pub enum SearchError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}:{line}: not a search result: {source}")]
    Cache {
        path: PathBuf,
        line: usize,
        source: serde_json::Error,
    },
    #[error("N = {hidden}, n_u = {n_u}, n_y = {n_y}: {source}")]
    Point {
        hidden: usize,
        n_u: usize,
        n_y: usize,
        source: ProcedureError,
    },
}

/// Rows already in the cache (none if it does not exist).
pub fn read_cache(path: &Path) -> Result<Vec<SearchRow>, SearchError> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(source) => {
            return Err(SearchError::Io {
                path: path.to_path_buf(),
                source,
            })
        }
    };
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| {
            serde_json::from_str(l).map_err(|source| SearchError::Cache {
                path: path.to_path_buf(),
                line: i + 1,
                source,
            })
        })
        .collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// Run every point of `grid` not yet in `cache`, appending each result as
/// it finishes. Returns all rows of the grid (cached and new), grid order.
pub fn run(
    data: &TrainingData,
    grid: &Grid,
    base: &ProcedureOptions,
    cache: &Path,
    on_event: &(dyn Fn(&ProcedureOptions, &Event) + Sync),
) -> Result<Vec<SearchRow>, SearchError> {
    let io = |source| SearchError::Io {
        path: cache.to_path_buf(),
        source,
    };
    let mut done = read_cache(cache)?;
    if let Some(dir) = cache.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    let mut rows = Vec::new();
    for point in grid.points(base) {
        if let Some(r) = done.iter().find(|r| r.matches(&point)) {
            rows.push(r.clone());
            continue;
        }
        let row = run_point(data, &point, &|e| on_event(&point, e))?;
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(cache)
            .map_err(io)?;
        let line = serde_json::to_string(&row).expect("a row serialises");
        writeln!(f, "{line}").map_err(io)?;
        done.push(row.clone());
        rows.push(row);
    }
    Ok(rows)
}

/// Train grid point `point` (its restarts in parallel) and summarise it.
pub fn run_point(
    data: &TrainingData,
    point: &ProcedureOptions,
    on_event: &(dyn Fn(&Event) + Sync),
) -> Result<SearchRow, SearchError> {
    let clock = Instant::now();
    let trained = procedure::run(data, point, on_event).map_err(|source| SearchError::Point {
        hidden: point.hidden,
        n_u: point.n_u,
        n_y: point.n_y,
        source,
    })?;
    let nmae: Vec<f64> = trained.restarts.iter().map(|r| r.nmae_test_cl).collect();
    let mse: Vec<f64> = trained.restarts.iter().map(|r| r.mse_test_cl).collect();
    Ok(SearchRow {
        hidden: point.hidden,
        n_u: point.n_u,
        n_y: point.n_y,
        activation: point.activation,
        algorithm: point.algorithm,
        restarts: point.restarts,
        epochs_ol: point.epochs_ol,
        epochs_cl: point.epochs_cl,
        seed: point.seed,
        parameters: trained.model.net.arch.n_params(),
        median_nmae_cl: median(nmae.clone()),
        best_nmae_cl: nmae.iter().copied().fold(f64::INFINITY, f64::min),
        median_mse_cl: median(mse.clone()),
        best_mse_cl: mse.iter().copied().fold(f64::INFINITY, f64::min),
        seconds: clock.elapsed().as_secs_f64(),
    })
}

/// Markdown: one pivot table per (N, activation, algorithm) of the median
/// closed-loop test nMAE over `n_u` (rows) and `n_y` (columns) as thesis
/// Table 4-1 (best point starred), then every row in full.
pub fn markdown(rows: &[SearchRow]) -> String {
    let mut out = String::new();
    let mut groups: Vec<(usize, Activation, Algorithm)> = Vec::new();
    for r in rows {
        let g = (r.hidden, r.activation, r.algorithm);
        if !groups.contains(&g) {
            groups.push(g);
        }
    }
    for (hidden, act, alg) in groups {
        let in_group: Vec<&SearchRow> = rows
            .iter()
            .filter(|r| (r.hidden, r.activation, r.algorithm) == (hidden, act, alg))
            .collect();
        let mut nus: Vec<usize> = in_group.iter().map(|r| r.n_u).collect();
        nus.sort_unstable();
        nus.dedup();
        let mut nys: Vec<usize> = in_group.iter().map(|r| r.n_y).collect();
        nys.sort_unstable();
        nys.dedup();
        let best = in_group
            .iter()
            .map(|r| r.median_nmae_cl)
            .fold(f64::INFINITY, f64::min);
        out += &format!(
            "Median closed-loop test nMAE, N = {hidden}, {}, {}, {} restarts\n\n| N = {hidden} |",
            act.name(),
            alg.name(),
            in_group[0].restarts
        );
        for ny in &nys {
            out += &format!(" n_y = {ny} |");
        }
        out += &format!("\n|---|{}\n", "---|".repeat(nys.len()));
        for nu in &nus {
            out += &format!("| n_u = {nu} |");
            for ny in &nys {
                match in_group.iter().find(|r| r.n_u == *nu && r.n_y == *ny) {
                    Some(r) => {
                        let star = if r.median_nmae_cl == best { "*" } else { "" };
                        out += &format!(" {:.4}{star} |", r.median_nmae_cl);
                    }
                    None => out += " |",
                }
            }
            out += "\n";
        }
        out += "\n";
    }
    out += "| N | n_u | n_y | act. | alg. | P | restarts | epochs OL + CL | median nMAE CL | best nMAE CL | median MSE CL | best MSE CL | time |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for r in rows {
        out += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} + {} | {:.4} | {:.4} | {:.3e} | {:.3e} | {:.1} s |\n",
            r.hidden,
            r.n_u,
            r.n_y,
            r.activation.name(),
            r.algorithm.name(),
            r.parameters,
            r.restarts,
            r.epochs_ol,
            r.epochs_cl,
            r.median_nmae_cl,
            r.best_nmae_cl,
            r.median_mse_cl,
            r.best_mse_cl,
            r.seconds
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_diverged_point_reads_back_from_the_cache() {
        let row = SearchRow {
            hidden: 10,
            n_u: 6,
            n_y: 6,
            activation: Activation::Tansig,
            algorithm: Algorithm::Trainlm,
            restarts: 3,
            epochs_ol: 1,
            epochs_cl: 1,
            seed: 1,
            parameters: 500,
            median_nmae_cl: f64::INFINITY,
            best_nmae_cl: 0.5,
            median_mse_cl: f64::INFINITY,
            best_mse_cl: 0.1,
            seconds: 1.0,
        };
        let line = serde_json::to_string(&row).unwrap();
        assert!(line.contains("\"median_nmae_cl\":null"), "{line}");
        assert_eq!(serde_json::from_str::<SearchRow>(&line).unwrap(), row);
    }
}
