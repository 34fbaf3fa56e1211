// throwaway: evaluate a weights file on every maneuver from equilibrium (not committed)
use std::path::Path;
use wishbone::narx::dataset;
use wishbone::narx::metrics::Metrics;
use wishbone::narx::weights::load_model;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let model = load_model(Path::new(&args[1])).unwrap();
    let skip: usize = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(0);
    let names = [
        "road_profile",
        "acceleration_1",
        "acceleration_2",
        "braking_1",
        "braking_2",
        "step_steer_1",
        "step_steer_2",
        "dlc_30",
        "dlc_50",
        "dlc_70",
        "dlc_100",
    ];
    let (nu, ny) = (model.input_names.len(), model.output_names.len());
    for n in names {
        let (data, _) = dataset::load(
            Path::new("target/data"),
            &[n.to_string()],
            &model.input_names,
            &model.output_names,
        )
        .unwrap();
        let mut cl = model.closed_loop();
        cl.reset_at_equilibrium(&data.u[..nu]).unwrap();
        let steps = data.u.len() / nu;
        let mut raw = vec![0.0; steps * ny];
        let mut cor = vec![0.0; steps * ny];
        let mut rest = vec![0.0; ny];
        for k in 0..steps {
            let u = &data.u[k * nu..(k + 1) * nu];
            cl.step(u, &mut raw[k * ny..(k + 1) * ny]);
            cl.track_equilibrium(u, 1, &mut rest);
            for c in 0..ny {
                cor[k * ny + c] = raw[k * ny + c] - rest[c];
            }
        }
        if std::env::var("TRACE").as_deref() == Ok(n) {
            for k in (0..steps).step_by(250) {
                println!(
                    "{k} u6={:.4} y={:?} t={:?}",
                    data.u[k * nu + 6],
                    &cor[k * ny..(k + 1) * ny],
                    &data.y[k * ny..(k + 1) * ny]
                );
            }
        }
        let s = skip * ny;
        let m1 = Metrics::of(&raw[s..], &data.y[s..], ny);
        let m2 = Metrics::of(&cor[s..], &data.y[s..], ny);
        println!(
            "{n:16} raw nMAE {:.4} R2 {:8.4} | rest-corrected nMAE {:.4} R2 {:8.4}",
            m1.nmae_overall(),
            m1.r2_overall(),
            m2.nmae_overall(),
            m2.r2_overall()
        );
    }
}
#[allow(dead_code)]
fn unused() {}
