// throwaway: spectral radius of the closed loop at the equilibrium of given inputs
use nalgebra::DMatrix;
use std::path::Path;
use wishbone::narx::dataset;
use wishbone::narx::weights::load_model;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let model = load_model(Path::new(&args[1])).unwrap();
    let name = &args[2];
    let (data, _) = dataset::load(
        Path::new("target/data"),
        &[name.to_string()],
        &model.input_names,
        &model.output_names,
    )
    .unwrap();
    let a = model.net.arch;
    let (nu, ny) = (a.n_inputs, a.n_outputs);
    let it = a.input_taps();
    let nz = ny * a.n_y;
    let steps = data.u.len() / nu;
    let mut worst: f64 = 0.0;
    let mut cl = model.closed_loop();
    for k in (0..steps).step_by(100) {
        let u = &data.u[k * nu..(k + 1) * nu];
        cl.reset_at_equilibrium(u).unwrap();
        let x0 = cl.state().to_vec();
        let mut y = vec![0.0; ny];
        let mut base = cl.clone();
        base.step(u, &mut y);
        let xb = base.state().to_vec();
        let mut j = DMatrix::zeros(nz, nz);
        for c in 0..nz {
            let mut x = x0.clone();
            x[it + c] += 1e-7;
            let mut p = cl.clone();
            p.set_state(&x).unwrap();
            p.step(u, &mut y);
            let xs = p.state();
            for r in 0..nz {
                j[(r, c)] = (xs[it + r] - xb[it + r]) / 1e-7;
            }
        }
        let rho = j
            .complex_eigenvalues()
            .iter()
            .map(|e| e.norm())
            .fold(0.0, f64::max);
        if rho > worst {
            worst = rho;
            println!("k={k} t={:.2}s rho={rho:.4} u={:?}", k as f64 * 1e-3, u);
        }
    }
    println!("{name}: worst spectral radius {worst:.4}");
}
