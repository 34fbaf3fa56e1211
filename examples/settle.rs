// throwaway: step-settling check of a CL network over racetrack input pairs
use std::path::Path;
use wishbone::narx::dataset;
use wishbone::narx::weights::load_model;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let model = load_model(Path::new(&args[1])).unwrap();
    let (data, _) = dataset::load(
        Path::new("target/data"),
        &["racetrack".to_string()],
        &model.input_names,
        &model.output_names,
    )
    .unwrap();
    let (nu, ny) = (model.input_names.len(), model.output_names.len());
    let steps = data.u.len() / nu;
    let range: Vec<f64> = (0..ny)
        .map(|c| model.output_norm.max[c] - model.output_norm.min[c])
        .collect();
    let mut fails = 0;
    let mut worst: f64 = 0.0;
    let pairs = 200;
    let mut y = vec![0.0; ny];
    for p in 0..pairs {
        let ka = (p * 7919 * 13) % steps;
        let kb = (p * 104729 + 5000) % steps;
        let (ua, ub) = (
            &data.u[ka * nu..(ka + 1) * nu],
            &data.u[kb * nu..(kb + 1) * nu],
        );
        let mut cl = model.closed_loop();
        cl.reset_at_equilibrium(ua).unwrap();
        let mut lo = vec![f64::INFINITY; ny];
        let mut hi = vec![f64::NEG_INFINITY; ny];
        for k in 0..3000 {
            cl.step(ub, &mut y);
            if k >= 2000 {
                for c in 0..ny {
                    lo[c] = lo[c].min(y[c]);
                    hi[c] = hi[c].max(y[c]);
                }
            }
        }
        let osc = (0..ny)
            .map(|c| (hi[c] - lo[c]) / range[c])
            .fold(0.0, f64::max);
        worst = worst.max(osc);
        if osc > 1e-3 {
            fails += 1;
        }
    }
    println!(
        "{}: {fails}/{pairs} steps not settled after 2 s, worst swing {worst:.4} of range",
        args[1]
    );
}
