//! NARX trainer and stepper speed, the a_wc configuration of the thesis
//! (N = 5 logsig, n_u = 3, n_y = 4, 6 inputs, 3 outputs, P = 203) on a
//! 240 s, 1 kHz synthetic series of the racetrack's shape (168k training
//! steps after the 70/15/15 division).
//!
//! - `epoch/{open,closed}_loop_{f64,f32}`: one trainbr epoch's heavy
//!   part — normal equations (Gram in f64 or f32), eigendecomposition, one
//!   mu trial.
//! - `gram/p203_{f64,f32}_{avx512,avx2}`: the Gram accumulation alone on
//!   each precision and instruction set this CPU has (the portable kernel
//!   is left out: on x86 it only runs without FMA), the closed-loop rows
//!   of the a_wc network (`P = 203`), throughput in elements (`dim^2` per
//!   row: twice the upper triangle's multiply-adds).
//! - `gram_cpu/*`, `epoch_cpu/closed_loop_*`: the same on a one-thread
//!   pool, timed in process CPU time (`CLOCK_PROCESS_CPUTIME_ID`, through
//!   `iter_custom`): the work itself, nearly independent of other
//!   processes on a loaded machine, where the wall-clock groups are not.
//! - `step/closed_loop_*`: one 1 ms closed-loop inference step, the
//!   hand-written loops against the same step through nalgebra `gemv`.
//! - full training (one restart, 100 OL + 100 CL epochs), timed once per
//!   Gram precision after the criterion groups (skip with
//!   `NARX_BENCH_FULL=0`).

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{criterion_group, Criterion, Throughput};
use nalgebra::{DMatrix, DVector, SymmetricEigen};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use wishbone::narx::division::{divideblock, Division};
use wishbone::narx::gram::{gram_on, Isa, Precision};
use wishbone::narx::init::initnw;
use wishbone::narx::jacobian::{closed_loop_normal, open_loop_normal};
use wishbone::narx::mapminmax::MapMinMax;
use wishbone::narx::model::{Envelope, NarxModel};
use wishbone::narx::network::{Activation, Architecture, Narx, Series};
use wishbone::narx::procedure::{run, ProcedureOptions, TrainingData};
use wishbone::narx::synthetic::hub_like;
use wishbone::narx::train::{sse, Loop};

const A_WC: Architecture = Architecture {
    n_inputs: 6,
    n_outputs: 3,
    hidden: 5,
    n_u: 3,
    n_y: 4,
    activation: Activation::Logsig,
};

fn setup() -> (Series, Division, Narx, TrainingData) {
    let (u, y) = hub_like(240.0, 1);
    let s = Series {
        u: MapMinMax::fit(&u, 6).apply_all(&u),
        y: MapMinMax::fit(&y, 3).apply_all(&y),
        n_inputs: 6,
        n_outputs: 3,
    };
    let d = divideblock(s.len(), A_WC.max_delay(), (0.7, 0.15, 0.15));
    let net = initnw(A_WC, &mut ChaCha8Rng::seed_from_u64(1));
    let data = TrainingData::one_recording(
        (0..6).map(|i| format!("u{i}")).collect(),
        (0..3).map(|i| format!("y{i}")).collect(),
        u,
        y,
    );
    (s, d, net, data)
}

fn epochs(c: &mut Criterion) {
    let (s, d, net, _) = setup();
    assert_eq!(net.arch.n_params(), 203);
    assert_eq!(d.train.len(), 167_998);
    let mut g = c.benchmark_group("epoch");
    g.sample_size(10);
    for precision in [Precision::F64, Precision::F32] {
        g.bench_function(format!("open_loop_{}", precision.name()), |b| {
            b.iter(|| {
                let n = open_loop_normal(&net, &s, d.train.clone(), precision);
                let e = SymmetricEigen::new(n.jtj);
                black_box((
                    e.eigenvalues[0],
                    sse(&net, &s, d.start, d.train.clone(), Loop::Open),
                ))
            })
        });
        g.bench_function(format!("closed_loop_{}", precision.name()), |b| {
            b.iter(|| {
                let n = closed_loop_normal(&net, &s, d.start, d.train.clone(), precision);
                let e = SymmetricEigen::new(n.jtj);
                black_box((
                    e.eigenvalues[0],
                    sse(&net, &s, d.start, d.train.clone(), Loop::Closed),
                ))
            })
        });
    }
    g.finish();
}

/// CPU time of the whole process so far.
fn cpu_time() -> Duration {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid timespec to write.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut t) };
    assert_eq!(rc, 0, "clock_gettime");
    Duration::new(t.tv_sec as u64, t.tv_nsec as u32)
}

/// `f` on a one-thread pool, `iters` times, in CPU time.
fn cpu_iters(pool: &rayon::ThreadPool, iters: u64, mut f: impl FnMut() + Send) -> Duration {
    pool.install(|| {
        let t0 = cpu_time();
        for _ in 0..iters {
            f();
        }
        cpu_time() - t0
    })
}

fn one_thread() -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("thread pool")
}

fn epochs_cpu(c: &mut Criterion) {
    let (s, d, net, _) = setup();
    let pool = one_thread();
    let mut g = c.benchmark_group("epoch_cpu");
    g.sample_size(10);
    for precision in [Precision::F64, Precision::F32] {
        g.bench_function(format!("closed_loop_{}", precision.name()), |b| {
            b.iter_custom(|iters| {
                cpu_iters(&pool, iters, || {
                    let n = closed_loop_normal(&net, &s, d.start, d.train.clone(), precision);
                    let e = SymmetricEigen::new(n.jtj);
                    black_box((
                        e.eigenvalues[0],
                        sse(&net, &s, d.start, d.train.clone(), Loop::Closed),
                    ));
                })
            })
        });
    }
    g.finish();
}

fn gram_alone(c: &mut Criterion) {
    let (dim, rows) = (203, 49_152);
    // 1024 distinct rows (1.7 MB) reused: the producer stays cheap.
    let rows_pool: Vec<f64> = (0..1024 * dim).map(|i| (i as f64 * 0.37).sin()).collect();
    let run = |isa, precision| {
        let mut r = 0;
        let m = gram_on(isa, dim, precision, |block| {
            while r < rows && block.room() > 0 {
                let o = (r % 1024) * dim;
                block.push(&rows_pool[o..o + dim]);
                r += 1;
            }
        });
        black_box(m[(0, 0)]);
    };
    let paths: Vec<(Isa, Precision)> = [Isa::Avx512, Isa::Avx2]
        .into_iter()
        .filter(|i| i.available())
        .flat_map(|i| [(i, Precision::F64), (i, Precision::F32)])
        .collect();
    let name =
        |(isa, precision): (Isa, Precision)| format!("p203_{}_{}", precision.name(), isa.name());
    let mut g = c.benchmark_group("gram");
    g.sample_size(20);
    g.throughput(Throughput::Elements((rows * dim * dim) as u64));
    for &path in &paths {
        g.bench_function(name(path), |b| b.iter(|| run(path.0, path.1)));
    }
    g.finish();
    let pool = one_thread();
    let mut g = c.benchmark_group("gram_cpu");
    g.sample_size(20);
    g.throughput(Throughput::Elements((rows * dim * dim) as u64));
    for &path in &paths {
        g.bench_function(name(path), |b| {
            b.iter_custom(|iters| cpu_iters(&pool, iters, || run(path.0, path.1)))
        });
    }
    g.finish();
}

/// The same closed-loop step with nalgebra matrices (preallocated, `gemv`).
struct NalgebraStep {
    w1: DMatrix<f64>,
    b1: DVector<f64>,
    w2: DMatrix<f64>,
    b2: DVector<f64>,
    x: DVector<f64>,
    h: DVector<f64>,
    y: DVector<f64>,
    u_min: Vec<f64>,
    u_gain: Vec<f64>,
    y_min: Vec<f64>,
    y_gain: Vec<f64>,
}

impl NalgebraStep {
    fn new(m: &NarxModel) -> Self {
        let a = m.net.arch;
        let r = a.regressor_len();
        Self {
            w1: DMatrix::from_fn(a.hidden, r, |i, j| m.net.hidden_row(i)[j]),
            b1: DVector::from_fn(a.hidden, |i, _| m.net.hidden_row(i)[r]),
            w2: DMatrix::from_fn(a.n_outputs, a.hidden, |i, j| m.net.output_row(i)[j]),
            b2: DVector::from_fn(a.n_outputs, |i, _| m.net.output_row(i)[a.hidden]),
            x: DVector::zeros(r),
            h: DVector::zeros(a.hidden),
            y: DVector::zeros(a.n_outputs),
            u_min: m.input_norm.min.clone(),
            u_gain: (0..a.n_inputs).map(|c| m.input_norm.gain(c)).collect(),
            y_min: m.output_norm.min.clone(),
            y_gain: (0..a.n_outputs).map(|c| m.output_norm.gain(c)).collect(),
        }
    }

    fn step(&mut self, u: &[f64], y: &mut [f64]) {
        let (nu, ny, it, r) = (6, 3, 24, 36);
        let x = self.x.as_mut_slice();
        x.copy_within(0..it - nu, nu);
        for c in 0..nu {
            x[c] = (u[c] - self.u_min[c]) * self.u_gain[c] - 1.0;
        }
        self.h.copy_from(&self.b1);
        self.h.gemv(1.0, &self.w1, &self.x, 1.0);
        self.h.apply(|v| *v = 1.0 / (1.0 + (-*v).exp()));
        self.y.copy_from(&self.b2);
        self.y.gemv(1.0, &self.w2, &self.h, 1.0);
        let x = self.x.as_mut_slice();
        x.copy_within(it..r - ny, it + ny);
        x[it..it + ny].copy_from_slice(self.y.as_slice());
        for (c, yc) in y.iter_mut().enumerate().take(ny) {
            *yc = (self.y[c] + 1.0) / self.y_gain[c] + self.y_min[c];
        }
    }
}

fn step(c: &mut Criterion) {
    let (_, _, net, data) = setup();
    let model = NarxModel {
        net,
        input_names: data.input_names.clone(),
        output_names: data.output_names.clone(),
        input_norm: MapMinMax::fit(&data.u, 6),
        output_norm: MapMinMax::fit(&data.y, 3),
        input_envelope: Envelope::of(&data.u, 6),
    };
    let u = &data.u[..6000 * 6];
    let mut g = c.benchmark_group("step");
    let mut cl = model.closed_loop();
    cl.reset_at_equilibrium(&u[..6]).expect("equilibrium");
    let mut y = [0.0; 3];
    let mut k = 0;
    g.bench_function("closed_loop_hand_loops", |b| {
        b.iter(|| {
            k = (k + 1) % 6000;
            cl.step(black_box(&u[k * 6..k * 6 + 6]), &mut y);
            black_box(y[0])
        })
    });
    let mut na = NalgebraStep::new(&model);
    g.bench_function("closed_loop_nalgebra_gemv", |b| {
        b.iter(|| {
            k = (k + 1) % 6000;
            na.step(black_box(&u[k * 6..k * 6 + 6]), &mut y);
            black_box(y[0])
        })
    });
    g.finish();
}

fn full_training(gram: Precision) {
    let (_, _, _, data) = setup();
    let opts = ProcedureOptions {
        restarts: 1,
        gram,
        ..ProcedureOptions::thesis()
    };
    let clock = Instant::now();
    let t = run(&data, &opts, &|_| {}).expect("training");
    let r = &t.report;
    println!(
        "full training a_wc, {} Gram (1 restart, {} OL + {} CL epochs, {} threads): {:.1} s wall (OL {:.1} s, CL {:.1} s; stops {:?} / {:?}); CL test MSE {:.4e}, nMAE {:.4}, gamma {:?}",
        gram.name(),
        r.epochs_ol,
        r.epochs_cl,
        rayon::current_num_threads(),
        clock.elapsed().as_secs_f64(),
        r.time_ol_s,
        r.time_cl_s,
        r.stop_ol,
        r.stop_cl,
        r.mse_test_cl,
        r.nmae_overall,
        r.effective_parameters
    );
}

criterion_group!(benches, step, gram_alone, epochs, epochs_cpu);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    if std::env::var("NARX_BENCH_FULL").as_deref() != Ok("0") {
        full_training(Precision::F64);
        full_training(Precision::F32);
    }
}
