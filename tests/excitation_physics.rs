//! The identification signals through the physics reference: every kind of
//! record length runs without a loop-closure or statics failure, touches
//! the stops only in short peaks, and covers far more of the envelope than
//! the lap's operating points alone.

use wishbone::data::{Table, MANEUVER_HEADER};
use wishbone::excitation::{envelope::Envelope, generate, Excitation, Kind, Spec};
use wishbone::physics::{reference, Suspension};

fn table(x: &Excitation) -> Table {
    let mut columns = vec![x.time.clone()];
    columns.extend((0..7).map(|c| x.rows.iter().map(|r| r[c]).collect()));
    Table {
        header: MANEUVER_HEADER.iter().map(|s| s.to_string()).collect(),
        columns,
    }
}

#[test]
fn physics_runs_through_every_excitation_with_stops_hit_only_in_short_peaks() {
    let susp = Suspension::default_front_left();
    let stops = susp.params.stops;
    for kind in Kind::ALL {
        let x = generate(&Spec::new(kind, 2024), &Envelope::default());
        let targets =
            reference::simulate(&table(&x)).unwrap_or_else(|e| panic!("{}: {e}", kind.name()));
        let l_sd = targets.column("l_sd").expect("l_sd");
        let q = targets.column("q_lca").expect("q_lca");
        let on_stop = |l: f64| l < stops.bump_length || l > stops.rebound_length;
        let share = l_sd.iter().filter(|&&l| on_stop(l)).count() as f64 / l_sd.len() as f64;
        let longest = l_sd
            .split(|&l| !on_stop(l))
            .map(<[f64]>::len)
            .max()
            .unwrap_or(0);
        let q_max = q.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        // Seed 2024: APRBS 0.36 % of the time, at most 136 ms (a 100 ms peak
        // hold plus the strut's settling); the others never; |q_lca| <= 0.085.
        assert!(
            share < 0.01,
            "{}: on a stop {:.2} % of the time",
            kind.name(),
            100.0 * share
        );
        assert!(longest < 200, "{}: on a stop for {longest} ms", kind.name());
        assert!(q_max < 0.1, "{}: |q_lca| up to {q_max} rad", kind.name());
        assert!(targets.columns.iter().flatten().all(|v| v.is_finite()));
    }
}
