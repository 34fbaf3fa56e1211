//! The thesis training procedure (chapter 4, steps 1–6; `NARX.md`):
//! normalise on all data, divide each recording block-wise 70/15/15 after
//! its first `max_delay` samples ([`super::division`]), and for each of `R`
//! restarts: Nguyen–Widrow
//! initialisation, open-loop training, close the loop and test,
//! closed-loop training, test; keep the network with the best closed-loop
//! test MSE among those that pass the step-settling check
//! ([`super::settling`]: no spurious limit cycle after input steps between
//! training samples), or the best of all if none does.
//!
//! Restarts run in parallel (rayon), open-loop phase first for all of them,
//! then the closed-loop phase (optionally only for the most promising
//! `cl_candidates`, ranked on the validation block). Restart `r` draws its weights from the
//! ChaCha8 stream `r` of `seed`, so the result does not depend on the
//! thread count. Each phase of a restart is a [`Setup`] method on serialisable
//! inputs and outputs, so that `wishbone train --cluster` runs them as
//! separate tasks and combines them with the same code to the same bits.

use std::time::{Duration, Instant};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::division::{divide_files, Division};
use super::gram::Precision;
use super::init::initnw;
use super::mapminmax::MapMinMax;
use super::metrics::Metrics;
use super::model::{Envelope, NarxModel};
use super::network::{Activation, Architecture, Narx, Series};
use super::settling::{self, Settling};
use super::train::{self, Algorithm, Epoch, Loop, Outcome, Stop, TrainOptions, Window};

/// Physical training signals, time-major.
#[derive(Debug, Clone)]
pub struct TrainingData {
    pub input_names: Vec<String>,
    pub output_names: Vec<String>,
    /// `u[k * N_u + c]`.
    pub u: Vec<f64>,
    /// `y[k * N_y + c]`.
    pub y: Vec<f64>,
    /// Samples of each recording stacked in `u` and `y`, in order: each is
    /// divided on its own and runs its own closed loop.
    pub recordings: Vec<usize>,
}

impl TrainingData {
    /// The signals of one recording.
    pub fn one_recording(
        input_names: Vec<String>,
        output_names: Vec<String>,
        u: Vec<f64>,
        y: Vec<f64>,
    ) -> Self {
        let len = u.len() / input_names.len().max(1);
        Self {
            input_names,
            output_names,
            u,
            y,
            recordings: vec![len],
        }
    }

    pub fn len(&self) -> usize {
        self.u.len() / self.input_names.len().max(1)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Hyperparameters and budget of one procedure run.
#[derive(Debug, Clone, PartialEq)]
pub struct ProcedureOptions {
    pub hidden: usize,
    pub n_u: usize,
    pub n_y: usize,
    pub activation: Activation,
    pub algorithm: Algorithm,
    pub restarts: usize,
    pub epochs_ol: usize,
    pub epochs_cl: usize,
    pub seed: u64,
    /// Per training phase.
    pub time_limit: Option<Duration>,
    /// Closed-loop-train only this many restarts, those with the lowest
    /// closed-loop validation error after open-loop training (`None`: all,
    /// as the thesis). Closed-loop training is 4/5 of the cost.
    pub cl_candidates: Option<usize>,
    /// Arithmetic of the Gram `J^T J` in both phases.
    pub gram: Precision,
}

impl ProcedureOptions {
    /// The thesis a_wc configuration (N = 5 logsig, n_u = 3, n_y = 4,
    /// trainbr, 50 restarts of 100 + 100 epochs).
    pub fn thesis() -> Self {
        Self {
            hidden: 5,
            n_u: 3,
            n_y: 4,
            activation: Activation::Logsig,
            algorithm: Algorithm::Trainbr,
            restarts: 50,
            epochs_ol: 100,
            epochs_cl: 100,
            seed: 1,
            time_limit: None,
            cl_candidates: None,
            gram: Precision::default(),
        }
    }
}

/// Training phase of a progress event.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    OpenLoop,
    ClosedLoop,
}

/// What the progress bar hears.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Event {
    Epoch {
        restart: usize,
        phase: Phase,
        epoch: Epoch,
    },
    /// A phase ended after `epochs` of its `max_epochs`.
    PhaseDone {
        restart: usize,
        phase: Phase,
        epochs: usize,
        max_epochs: usize,
    },
}

/// One restart's figures (MSE in normalised units, test block).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RestartSummary {
    pub restart: usize,
    pub open_loop: Outcome,
    pub closed_loop: Option<Outcome>,
    pub mse_test_ol: f64,
    /// Closed-loop test MSE right after open-loop training.
    pub mse_test_cl_after_ol: f64,
    /// Closed-loop test MSE of the kept network.
    pub mse_test_cl: f64,
    /// Closed-loop test overall nMAE of the kept network (physical units).
    pub nmae_test_cl: f64,
    /// True if the closed-loop-trained network was kept (else the
    /// open-loop one settled where it did not, or tested better in closed
    /// loop).
    pub kept_closed_loop: bool,
    /// Step-settling check of the kept network (absent in files written
    /// before the check existed).
    #[serde(default)]
    pub settling: Option<Settling>,
}

/// Thesis Table 5-1 for the kept network. MSE in normalised units
/// ([-1, 1] per channel), test block; nMAE and R2 on the closed-loop test
/// block in physical units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Report {
    pub outputs: Vec<String>,
    pub hidden: usize,
    pub n_u: usize,
    pub n_y: usize,
    pub activation: Activation,
    pub algorithm: Algorithm,
    pub restarts: usize,
    pub best_restart: usize,
    pub mse_test_ol: f64,
    pub mse_test_cl: f64,
    #[serde(with = "super::metrics::nan_as_null")]
    pub nmae: Vec<f64>,
    pub nmae_overall: f64,
    #[serde(with = "super::metrics::nan_as_null")]
    pub r2: Vec<f64>,
    pub r2_overall: f64,
    pub total_parameters: usize,
    /// gamma of the last trainbr phase of the kept network.
    pub effective_parameters: Option<f64>,
    pub epochs_ol: usize,
    pub epochs_cl: usize,
    pub stop_ol: Stop,
    pub stop_cl: Option<Stop>,
    /// Training time of the kept restart [s].
    pub time_ol_s: f64,
    pub time_cl_s: f64,
    /// Wall time of the whole procedure, all restarts [s].
    pub time_total_s: f64,
    pub train_samples: usize,
    /// Step-settling check of the kept network (absent in files written
    /// before the check existed).
    #[serde(default)]
    pub settling: Option<Settling>,
}

impl Report {
    /// Markdown header matching [`Report::markdown_row`].
    pub fn markdown_header() -> &'static str {
        "| output | N | n_u | n_y | act. | alg. | restarts | MSE test OL | MSE test CL | nMAE per component | overall nMAE | R2 | params total / effective | settled input steps | time OL / CL (best restart) | wall time |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    }

    pub fn markdown_row(&self) -> String {
        let nmae: Vec<String> = self.nmae.iter().map(|v| format!("{v:.4}")).collect();
        let eff = self
            .effective_parameters
            .map_or("-".to_string(), |g| format!("{g:.0}"));
        let settled = self.settling.map_or("-".to_string(), |c| {
            format!("{} / {}", c.steps - c.unsettled, c.steps)
        });
        format!(
            "| {} | {} | {} | {} | {} | {} | {} | {:.3e} | {:.3e} | {} | {:.4} | {:.5} | {} / {} | {} | {:.1} s / {:.1} s | {:.1} s |",
            output_group(&self.outputs),
            self.hidden,
            self.n_u,
            self.n_y,
            self.activation.name(),
            self.algorithm.name(),
            self.restarts,
            self.mse_test_ol,
            self.mse_test_cl,
            nmae.join(", "),
            self.nmae_overall,
            self.r2_overall,
            self.total_parameters,
            eff,
            settled,
            self.time_ol_s,
            self.time_cl_s,
            self.time_total_s
        )
    }
}

/// `a_wc` for `[a_wc_x, a_wc_y, a_wc_z]`: the common prefix before the
/// component suffix; a single output is its own name (`q_lca`); otherwise
/// the names joined.
pub fn output_group(names: &[String]) -> String {
    if let [one] = names {
        return one.clone();
    }
    let stem = |n: &String| n.rsplit_once('_').map(|(s, _)| s.to_string());
    match names.first().and_then(stem) {
        Some(s) if names.iter().all(|n| stem(n).as_deref() == Some(s.as_str())) => s,
        _ => names.join("+"),
    }
}

/// The kept network and how it was found.
#[derive(Debug, Clone)]
pub struct Trained {
    pub model: NarxModel,
    pub report: Report,
    pub restarts: Vec<RestartSummary>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ProcedureError {
    #[error("invalid architecture: {0}")]
    Architecture(String),
    #[error(
        "recording {index} has {len} samples, too few: need more than {need} for the delays and a 70/15/15 division"
    )]
    TooShort {
        index: usize,
        len: usize,
        need: usize,
    },
    #[error("the recordings have {sum} samples in all but the data {len}")]
    Recordings { sum: usize, len: usize },
    #[error("inputs have {u} values and outputs {y}, not whole rows of {nu} and {ny} channels of equal length")]
    Shape {
        u: usize,
        y: usize,
        nu: usize,
        ny: usize,
    },
    #[error("restarts must be at least 1")]
    NoRestarts,
    #[error("every restart produced a non-finite closed-loop test error")]
    AllDiverged,
}

/// Error terms in the test blocks of `blocks`.
fn test_len(blocks: &[Division]) -> usize {
    blocks.iter().map(|d| d.test.len()).sum()
}

/// Closed-loop test MSE (normalised) of `net`; non-finite becomes +inf.
fn cl_test_mse(net: &Narx, s: &Series, blocks: &[Division]) -> f64 {
    let v = train::sse_over(net, s, blocks, |d| d.test.clone(), Loop::Closed)
        / (test_len(blocks) * s.n_outputs) as f64;
    if v.is_finite() {
        v
    } else {
        f64::INFINITY
    }
}

/// The closed-loop outputs on the test blocks, each recording's loop
/// running from its own start, and their targets `y`, both stacked over
/// the recordings. `simulate(start, end)` runs the loop from `start`
/// (earlier delay states from the targets) and returns samples `..end`.
fn test_blocks(
    blocks: &[Division],
    y: &[f64],
    ny: usize,
    simulate: impl Fn(usize, usize) -> Vec<f64>,
) -> (Vec<f64>, Vec<f64>) {
    let (mut sim, mut target) = (Vec::new(), Vec::new());
    for d in blocks {
        let out = simulate(d.start, d.test.end);
        sim.extend_from_slice(&out[d.test.start * ny..d.test.end * ny]);
        target.extend_from_slice(&y[d.test.start * ny..d.test.end * ny]);
    }
    (sim, target)
}

/// Closed-loop overall nMAE of `net` on the test blocks, physical units.
fn test_nmae(net: &Narx, output_norm: &MapMinMax, s: &Series, blocks: &[Division]) -> f64 {
    let ny = s.n_outputs;
    let (sim, target) = test_blocks(blocks, &s.y, ny, |start, end| {
        net.simulate_closed_loop_until(s, start, end)
    });
    let (sim, target) = (
        output_norm.reverse_all(&sim),
        output_norm.reverse_all(&target),
    );
    let v = Metrics::of(&sim, &target, ny).nmae_overall();
    if v.is_finite() {
        v
    } else {
        f64::INFINITY
    }
}

/// A restart after phase 1 (open-loop training), as the closed-loop phase
/// and the candidate ranking need it. Serialisable so that a distributed
/// run (`wishbone train --cluster`) can train each restart in its own task
/// and hand the result to the next phase bit for bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Opened {
    pub restart: usize,
    /// Parameter vector after open-loop training (layout of [`Narx`]).
    pub weights: Vec<f64>,
    pub open_loop: Outcome,
    pub mse_test_ol: f64,
    pub mse_test_cl_after_ol: f64,
    /// Closed-loop validation SSE, the candidate ranking (+inf if it
    /// diverged).
    pub val_sse_cl: f64,
}

/// A restart after phase 2: the kept network and its summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Finished {
    pub weights: Vec<f64>,
    pub summary: RestartSummary,
}

/// What every restart shares: architecture, normalisation, division and
/// training options, fitted once on all data. Each phase of a restart is a
/// method, so the in-process procedure ([`run`]) and a distributed one run
/// the same code on the same inputs.
#[derive(Debug, Clone)]
pub struct Setup<'a> {
    data: &'a TrainingData,
    opts: ProcedureOptions,
    arch: Architecture,
    input_norm: MapMinMax,
    output_norm: MapMinMax,
    series: Series,
    /// One division per recording.
    blocks: Vec<Division>,
    /// The inputs of every training block, stacked ([`train_inputs`]):
    /// what the settling check steps between, gathered once.
    train_u: Vec<f64>,
    ol_opts: TrainOptions,
    cl_opts: TrainOptions,
    input_envelope: Envelope,
}

impl<'a> Setup<'a> {
    /// Check the options against the data, normalise and divide.
    pub fn new(data: &'a TrainingData, opts: &ProcedureOptions) -> Result<Self, ProcedureError> {
        let (nu, ny) = (data.input_names.len(), data.output_names.len());
        let arch = Architecture {
            n_inputs: nu,
            n_outputs: ny,
            hidden: opts.hidden,
            n_u: opts.n_u,
            n_y: opts.n_y,
            activation: opts.activation,
        };
        arch.check().map_err(ProcedureError::Architecture)?;
        if opts.restarts == 0 {
            return Err(ProcedureError::NoRestarts);
        }
        if !data.u.len().is_multiple_of(nu)
            || !data.y.len().is_multiple_of(ny)
            || data.u.len() / nu != data.y.len() / ny
        {
            return Err(ProcedureError::Shape {
                u: data.u.len(),
                y: data.y.len(),
                nu,
                ny,
            });
        }
        let len = data.len();
        let sum = data.recordings.iter().sum();
        if sum != len {
            return Err(ProcedureError::Recordings { sum, len });
        }
        let need = arch.max_delay() + 20;
        if let Some((index, &len)) = data.recordings.iter().enumerate().find(|(_, &l)| l <= need) {
            return Err(ProcedureError::TooShort { index, len, need });
        }
        let input_norm = MapMinMax::fit(&data.u, nu);
        let output_norm = MapMinMax::fit(&data.y, ny);
        let series = Series {
            u: input_norm.apply_all(&data.u),
            y: output_norm.apply_all(&data.y),
            n_inputs: nu,
            n_outputs: ny,
        };
        let blocks = divide_files(&data.recordings, arch.max_delay(), (0.7, 0.15, 0.15));
        let mut ol_opts = TrainOptions::new(opts.algorithm, opts.epochs_ol);
        ol_opts.time_limit = opts.time_limit;
        ol_opts.gram = opts.gram;
        let mut cl_opts = TrainOptions::new(opts.algorithm, opts.epochs_cl);
        cl_opts.time_limit = opts.time_limit;
        cl_opts.gram = opts.gram;
        let train_u = train_inputs(data, &blocks);
        let input_envelope = Envelope::of(&train_u, nu);
        Ok(Self {
            data,
            opts: opts.clone(),
            arch,
            input_norm,
            output_norm,
            series,
            blocks,
            train_u,
            ol_opts,
            cl_opts,
            input_envelope,
        })
    }

    fn window(&self) -> Window<'_> {
        Window {
            series: &self.series,
            blocks: &self.blocks,
        }
    }

    fn model_of(&self, net: Narx) -> NarxModel {
        NarxModel {
            net,
            input_names: self.data.input_names.clone(),
            output_names: self.data.output_names.clone(),
            input_norm: self.input_norm.clone(),
            output_norm: self.output_norm.clone(),
            input_envelope: self.input_envelope.clone(),
        }
    }

    fn settling_of(&self, net: &Narx) -> Settling {
        settling::check(&self.model_of(net.clone()), &self.train_u)
    }

    /// Phase 1 of `restart`: Nguyen–Widrow weights from ChaCha8 stream
    /// `restart` of the seed, open-loop training, close the loop and test.
    pub fn open_loop(&self, restart: usize, on_event: &(dyn Fn(&Event) + Sync)) -> Opened {
        let (series, blocks) = (&self.series, &self.blocks[..]);
        let mut rng = ChaCha8Rng::seed_from_u64(self.opts.seed);
        rng.set_stream(restart as u64);
        let mut net = initnw(self.arch, &mut rng);
        let ol = train::train(
            &mut net,
            &self.window(),
            Loop::Open,
            &self.ol_opts,
            &mut |e| {
                on_event(&Event::Epoch {
                    restart,
                    phase: Phase::OpenLoop,
                    epoch: *e,
                })
            },
        );
        on_event(&Event::PhaseDone {
            restart,
            phase: Phase::OpenLoop,
            epochs: ol.epochs,
            max_epochs: self.opts.epochs_ol,
        });
        let n_test = (test_len(blocks) * self.arch.n_outputs) as f64;
        let mse_test_ol =
            train::sse_over(&net, series, blocks, |d| d.test.clone(), Loop::Open) / n_test;
        let mse_after_ol = cl_test_mse(&net, series, blocks);
        let val = train::sse_over(&net, series, blocks, |d| d.val.clone(), Loop::Closed);
        Opened {
            restart,
            weights: net.w,
            open_loop: ol,
            mse_test_ol,
            mse_test_cl_after_ol: mse_after_ol,
            val_sse_cl: if val.is_finite() { val } else { f64::INFINITY },
        }
    }

    /// Phase 2 of a restart: closed-loop training if it is `selected`
    /// (see [`cl_selection`]) and test; keep whichever of the open- and
    /// closed-loop-trained networks settles, and of those (or of both)
    /// whichever tests better in closed loop.
    pub fn closed_loop(
        &self,
        opened: Opened,
        selected: bool,
        on_event: &(dyn Fn(&Event) + Sync),
    ) -> Finished {
        let (series, blocks) = (&self.series, &self.blocks[..]);
        let restart = opened.restart;
        let mse_after_ol = opened.mse_test_cl_after_ol;
        let net = Narx::new(self.arch, opened.weights);
        let (kept, cl, mse_cl, kept_cl, settling) = if self.opts.epochs_cl > 0 && selected {
            let mut cl_net = net.clone();
            let cl = train::train(
                &mut cl_net,
                &self.window(),
                Loop::Closed,
                &self.cl_opts,
                &mut |e| {
                    on_event(&Event::Epoch {
                        restart,
                        phase: Phase::ClosedLoop,
                        epoch: *e,
                    })
                },
            );
            on_event(&Event::PhaseDone {
                restart,
                phase: Phase::ClosedLoop,
                epochs: cl.epochs,
                max_epochs: self.opts.epochs_cl,
            });
            let mse_cl = cl_test_mse(&cl_net, series, blocks);
            let (s_cl, s_ol) = (self.settling_of(&cl_net), self.settling_of(&net));
            let keep_cl = match (s_cl.settled(), s_ol.settled()) {
                (true, false) => true,
                (false, true) => false,
                _ => mse_cl <= mse_after_ol,
            };
            if keep_cl {
                (cl_net, Some(cl), mse_cl, true, s_cl)
            } else {
                (net, Some(cl), mse_after_ol, false, s_ol)
            }
        } else {
            on_event(&Event::PhaseDone {
                restart,
                phase: Phase::ClosedLoop,
                epochs: 0,
                max_epochs: self.opts.epochs_cl,
            });
            let s_ol = self.settling_of(&net);
            (net, None, mse_after_ol, false, s_ol)
        };
        let nmae_test_cl = test_nmae(&kept, &self.output_norm, series, blocks);
        Finished {
            weights: kept.w,
            summary: RestartSummary {
                restart,
                open_loop: opened.open_loop,
                closed_loop: cl,
                mse_test_ol: opened.mse_test_ol,
                mse_test_cl_after_ol: mse_after_ol,
                mse_test_cl: mse_cl,
                nmae_test_cl,
                kept_closed_loop: kept_cl,
                settling: Some(settling),
            },
        }
    }

    /// Keep the best of all restarts (`finished`, restart order): settled
    /// networks first, then the closed-loop test error. `wall` is the wall
    /// time of the whole procedure for the report [s].
    pub fn finish(&self, finished: Vec<Finished>, wall: f64) -> Result<Trained, ProcedureError> {
        let unsettled = |s: &RestartSummary| !s.settling.is_some_and(|c| c.settled());
        let best = finished
            .iter()
            .enumerate()
            .filter(|(_, f)| f.summary.mse_test_cl.is_finite())
            .min_by(|a, b| {
                let (a, b) = (&a.1.summary, &b.1.summary);
                unsettled(a)
                    .cmp(&unsettled(b))
                    .then(a.mse_test_cl.total_cmp(&b.mse_test_cl))
            })
            .map(|(i, _)| i)
            .ok_or(ProcedureError::AllDiverged)?;
        let summary = finished[best].summary.clone();
        let model = self.model_of(Narx::new(self.arch, finished[best].weights.clone()));
        let report = report(&model, self.data, &self.blocks, &self.opts, &summary, wall);
        Ok(Trained {
            model,
            report,
            restarts: finished.into_iter().map(|f| f.summary).collect(),
        })
    }
}

/// Which restarts go on to closed-loop training, from their closed-loop
/// validation errors (restart order): all (thesis, `cl_candidates` `None`),
/// or the `cl_candidates` lowest, ties to the lower restart.
pub fn cl_selection(val_sse_cl: &[f64], cl_candidates: Option<usize>) -> Vec<bool> {
    let n = val_sse_cl.len();
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&a, &b| val_sse_cl[a].total_cmp(&val_sse_cl[b]).then(a.cmp(&b)));
    let chosen = cl_candidates.unwrap_or(n).min(n);
    let mut selected = vec![false; n];
    for &r in &order[..chosen] {
        selected[r] = true;
    }
    selected
}

/// Run the procedure. `on_event` is called from worker threads.
pub fn run(
    data: &TrainingData,
    opts: &ProcedureOptions,
    on_event: &(dyn Fn(&Event) + Sync),
) -> Result<Trained, ProcedureError> {
    let clock = Instant::now();
    let setup = Setup::new(data, opts)?;
    let opened: Vec<Opened> = (0..opts.restarts)
        .into_par_iter()
        .map(|restart| setup.open_loop(restart, on_event))
        .collect();
    let vals: Vec<f64> = opened.iter().map(|o| o.val_sse_cl).collect();
    let selected = cl_selection(&vals, opts.cl_candidates);
    let finished: Vec<Finished> = opened
        .into_par_iter()
        .map(|o| {
            let chosen = selected[o.restart];
            setup.closed_loop(o, chosen, on_event)
        })
        .collect();
    setup.finish(finished, clock.elapsed().as_secs_f64())
}

/// The inputs of every recording's training block, stacked: the settling
/// check steps between them and the envelope spans them.
pub fn train_inputs(data: &TrainingData, blocks: &[Division]) -> Vec<f64> {
    let nu = data.input_names.len();
    blocks
        .iter()
        .flat_map(|d| &data.u[d.train.start * nu..d.train.end * nu])
        .copied()
        .collect()
}

fn report(
    model: &NarxModel,
    data: &TrainingData,
    blocks: &[Division],
    opts: &ProcedureOptions,
    s: &RestartSummary,
    wall: f64,
) -> Report {
    let (nu, ny) = (model.net.arch.n_inputs, model.net.arch.n_outputs);
    let (sim, target) = test_blocks(blocks, &data.y, ny, |start, end| {
        model.simulate_from_targets(&data.u[..end * nu], &data.y[..end * ny], start)
    });
    let m = Metrics::of(&sim, &target, ny);
    let phase_cl = s.closed_loop.as_ref().filter(|_| s.kept_closed_loop);
    Report {
        outputs: model.output_names.clone(),
        hidden: opts.hidden,
        n_u: opts.n_u,
        n_y: opts.n_y,
        activation: opts.activation,
        algorithm: opts.algorithm,
        restarts: opts.restarts,
        best_restart: s.restart,
        mse_test_ol: s.mse_test_ol,
        mse_test_cl: s.mse_test_cl,
        nmae_overall: m.nmae_overall(),
        r2_overall: m.r2_overall(),
        nmae: m.nmae,
        r2: m.r2,
        total_parameters: model.net.arch.n_params(),
        effective_parameters: phase_cl.map_or(s.open_loop.gamma, |c| c.gamma),
        epochs_ol: s.open_loop.epochs,
        epochs_cl: s.closed_loop.as_ref().map_or(0, |c| c.epochs),
        stop_ol: s.open_loop.stop,
        stop_cl: s.closed_loop.as_ref().map(|c| c.stop),
        time_ol_s: s.open_loop.seconds,
        time_cl_s: s.closed_loop.as_ref().map_or(0.0, |c| c.seconds),
        time_total_s: wall,
        train_samples: blocks.iter().map(|d| d.train.len()).sum(),
        settling: s.settling,
    }
}
