//! The generalization suite as a whole: a plausible car, friction-limited
//! and enveloped loads, the events it promises, determinism.

use std::f64::consts::PI;
use std::sync::OnceLock;
use wishbone::data::{read_csv, MANEUVER_HEADER};
use wishbone::generalization::vehicle::{VehicleParams, FL, G};
use wishbone::generalization::{generate, Event, SuiteError, DEFAULT_SEED, ENVELOPE, EVENTS};

fn suite() -> &'static [Event] {
    static SUITE: OnceLock<Vec<Event>> = OnceLock::new();
    SUITE.get_or_init(|| {
        EVENTS
            .iter()
            .map(|n| generate(n, DEFAULT_SEED).unwrap())
            .collect()
    })
}

fn event(name: &str) -> &'static Event {
    suite().iter().find(|e| e.name == name).unwrap()
}

fn mean_between(e: &Event, column: &[f64], t0: f64, t1: f64) -> f64 {
    let v: Vec<f64> = e
        .time
        .iter()
        .zip(column)
        .filter(|(t, _)| (t0..t1).contains(*t))
        .map(|(_, v)| *v)
        .collect();
    v.iter().sum::<f64>() / v.len() as f64
}

#[test]
fn static_front_left_load_is_in_the_suspensions_design_range() {
    let p = VehicleParams::default();
    let f = p.static_loads()[FL];
    // 355 kg, 41 % front: 714 N, near the 692 N our suspension is designed for.
    assert!((f - 713.9).abs() < 0.1, "{f}");
    // Cruising at 30 km/h before the first cleat: static plus its downforce share.
    let e = event("cleats_30");
    let v: f64 = 30.0 / 3.6;
    let down = 0.5 * p.rho * p.cl_a * v * v * p.aero_front / 2.0;
    let fz = mean_between(e, &e.hub[2], 0.0, 1.5);
    assert!((fz - (f + down)).abs() < 0.01 * f, "{fz} vs {}", f + down);
    // Equilibrium from t = 0: no start transient.
    assert!((e.hub[2][0] - fz).abs() < 0.01 * f, "{}", e.hub[2][0]);
}

#[test]
fn friction_ellipse_is_never_exceeded_in_any_event() {
    for e in suite() {
        let worst = e.ellipse_fl.iter().copied().fold(0.0, f64::max);
        assert!(worst <= 1.0 + 1e-12, "{}: {worst}", e.name);
    }
    // The limit events do use the grip: the slalom near the ellipse.
    let slalom = event("slalom_60")
        .ellipse_fl
        .iter()
        .copied()
        .fold(0.0, f64::max);
    assert!(slalom > 0.8, "{slalom}");
}

#[test]
fn loads_stay_in_the_envelope_and_the_wheel_lifts_only_briefly_and_rarely() {
    for e in suite() {
        let duration = e.time.last().copied().unwrap();
        assert!((5.0..=20.0).contains(&duration), "{}: {duration} s", e.name);
        let channels = e.hub.iter().chain(std::iter::once(&e.s_rack));
        for (c, column) in channels.enumerate() {
            let (lo, hi) = ENVELOPE[c];
            for v in column {
                assert!(
                    (lo..=hi).contains(v),
                    "{} {}: {v}",
                    e.name,
                    MANEUVER_HEADER[c + 1]
                );
            }
        }
        // Longest run with the front-left tyre off the ground, and the share.
        let (mut run, mut longest, mut lifted) = (0, 0, 0);
        for f in &e.f_z_fl {
            run = if *f <= 0.0 { run + 1 } else { 0 };
            longest = longest.max(run);
            lifted += usize::from(*f <= 0.0);
        }
        assert!(longest < 150, "{}: lifted for {longest} ms", e.name);
        // Class D at 30 km/h lifts the wheel most: about 6 % of the time.
        assert!(
            lifted * 100 < 8 * e.f_z_fl.len(),
            "{}: {lifted} samples",
            e.name
        );
        assert!(
            e.clipped * 100 < e.time.len(),
            "{}: {} clipped",
            e.name,
            e.clipped
        );
    }
}

#[test]
fn slalom_steers_at_half_a_hertz() {
    let e = event("slalom_60");
    // DFT magnitude of the rack travel over the slalom, 0.1 .. 2 Hz.
    let window: Vec<(f64, f64)> = e
        .time
        .iter()
        .zip(&e.s_rack)
        .filter(|(t, _)| (2.0..14.0).contains(*t))
        .map(|(t, s)| (*t, *s))
        .collect();
    let magnitude = |hz: f64| {
        let (re, im) = window.iter().fold((0.0, 0.0), |(re, im), (t, s)| {
            let (sn, cs) = (2.0 * PI * hz * t).sin_cos();
            (re + s * cs, im + s * sn)
        });
        re.hypot(im)
    };
    let peak = (10..=200)
        .map(|k| k as f64 * 0.01)
        .max_by(|a, b| magnitude(*a).total_cmp(&magnitude(*b)))
        .unwrap();
    assert!((peak - 0.5).abs() < 0.011, "{peak} Hz");
    // The wheel alternates: lateral load both ways, and about 1 g.
    let a_peak = e.a_y.iter().map(|a| a.abs()).fold(0.0, f64::max);
    assert!((0.8 * G..1.4 * G).contains(&a_peak), "{}", a_peak / G);
}

#[test]
fn braking_in_a_right_turn_loads_the_outer_front_left_wheel() {
    let e = event("brake_in_turn");
    // Steady circle: 65 km/h on 50 m is 0.65 g to the right.
    let a_y = mean_between(e, &e.a_y, 6.0, 7.0);
    assert!((a_y / G + 0.65).abs() < 0.05, "{}", a_y / G);
    let fz_turn = mean_between(e, &e.hub[2], 6.0, 7.0);
    // Braking at 0.5 g: the front-left tyre brakes, steers and carries more.
    let a_x = mean_between(e, &e.a_x, 7.5, 8.5);
    assert!((a_x / G + 0.5).abs() < 0.05, "{}", a_x / G);
    let fx = mean_between(e, &e.hub[0], 7.5, 8.5);
    let fy = mean_between(e, &e.hub[1], 7.5, 8.5);
    let fz = mean_between(e, &e.hub[2], 7.5, 8.5);
    assert!(
        fx < -300.0 && fy < -200.0 && fz > fz_turn,
        "{fx} {fy} {fz} {fz_turn}"
    );
}

#[test]
fn same_seed_same_loads_other_seed_other_roads() {
    for name in ["iso_c_50", "random_combined", "kerb_strike"] {
        let a = generate(name, 7).unwrap();
        assert_eq!(a, generate(name, 7).unwrap(), "{name}");
        let b = generate(name, 8).unwrap();
        // Random events depend on the seed; the deterministic kerb does not.
        assert_eq!(a.hub == b.hub, name == "kerb_strike", "{name}");
    }
}

#[test]
fn csv_has_the_maneuver_layout() {
    let dir = std::env::temp_dir().join(format!("wishbone-gen-{}", std::process::id()));
    let e = event("potholes_40");
    let path = e.write_csv(&dir).unwrap();
    let t = read_csv(&path, &MANEUVER_HEADER).unwrap();
    assert_eq!(t.len(), e.time.len());
    assert_eq!(t.column("F_wc_z").unwrap(), e.hub[2].as_slice());
    let err = generate("dlc_30", 1).unwrap_err();
    assert!(matches!(err, SuiteError::UnknownEvent(_)));
    assert!(err.to_string().contains("slalom_60"), "{err}");
}
