//! The chassis motion the generalization suite records (f_ch, w_ch, dw_ch
//! of the chassis frame, `generalization::chassis`) against hand
//! calculations, and its columns in the suite's files.

use wishbone::data::{read_csv, read_maneuver, MANEUVER_HEADER};
use wishbone::generalization::chassis::chassis_motion;
use wishbone::generalization::road::Road;
use wishbone::generalization::vehicle::{Inputs, Vehicle, VehicleParams, G};
use wishbone::generalization::{generate, Event, DEFAULT_SEED};

/// [s] sample time of the record
const H: f64 = 1e-3;

fn car() -> Vehicle {
    Vehicle {
        p: VehicleParams::default(),
    }
}

fn level_road() -> Road {
    Road::new(100.0, None, 0, &[], &[])
}

/// The sample at `t` [s].
fn at(t: f64) -> usize {
    (t * 1000.0).round() as usize
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// Largest |value| in `v`.
fn peak(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m, x| m.max(x.abs()))
}

/// Worst |central difference of w_ch over +-n samples - dw_ch| of axis `c`
/// (0..3) from sample `from` on, for a motion `m` sampled every `H`.
fn worst_difference(m: &[[f64; 9]], c: usize, n: usize, from: usize) -> f64 {
    (from.max(n)..m.len() - n)
        .map(|k| ((m[k + n][3 + c] - m[k - n][3 + c]) / (2.0 * n as f64 * H) - m[k][6 + c]).abs())
        .fold(0.0, f64::max)
}

/// The chassis motion of an event, one sample per row.
fn rows(e: &Event) -> Vec<[f64; 9]> {
    (0..e.time.len())
        .map(|k| std::array::from_fn(|c| e.chassis[c][k]))
        .collect()
}

#[test]
fn car_at_rest_reads_plus_g_upward_and_no_rotation() {
    // At rest on level ground the state is the static equilibrium: every
    // derivative is zero, so the reading is exact, for as long as it stands.
    let (car, road) = (car(), level_road());
    let mut st = car.initial_state(0.0);
    for _ in 0..1000 {
        let d = car.derivatives(&st, &Inputs::default(), &road).0;
        let m = chassis_motion(&car, &st, &d);
        assert_eq!(m, [0.0, 0.0, G, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        car.rk4(&mut st, &Inputs::default(), &road, H);
    }
}

#[test]
fn straight_at_constant_speed_reads_g_tilted_by_the_downforce_pitch() {
    // cleats_30 cruises at 30 km/h until the front wheel's footprint meets
    // the first cleat (1.67 s). The driver holds the speed exactly (it
    // knows drag and rolling resistance), so f_ch is gravity's reaction
    // turned by the steady pitch: the downforce presses the rear (60 %)
    // down more than the front, through tyre and spring in series:
    // z_F = -18.3 N * 35.8e-6 m/N, z_R = -27.5 N * 31.3e-6 m/N,
    // theta = (z_R - z_F) / l = -1.21e-4 rad (nose up), f_ch_x = -g sin(theta).
    let e = generate("cleats_30", DEFAULT_SEED).unwrap();
    let p = VehicleParams::default();
    let v: f64 = 30.0 / 3.6;
    let down = 0.5 * p.rho * p.cl_a * v * v;
    let z_f = -p.aero_front / 2.0 * down * (1.0 / p.tyre.k_t + 1.0 / p.k_f);
    let z_r = -(1.0 - p.aero_front) / 2.0 * down * (1.0 / p.tyre.k_t + 1.0 / p.k_r);
    let theta = (z_r - z_f) / p.wheelbase;
    let want = [-G * theta.sin(), 0.0, G * theta.cos()];
    for k in 0..at(1.6) {
        for (c, want) in want.iter().enumerate() {
            let got = e.chassis[c][k];
            assert!(
                (got - want).abs() < 1e-9,
                "t {}: f_ch[{c}] {got} vs {want}",
                e.time[k]
            );
        }
        // Left-right symmetric and settled: no rotation at all (round-off
        // of 1e-16 in the pitch channels).
        for c in 3..9 {
            assert!(e.chassis[c][k].abs() < 1e-12, "t {}: column {c}", e.time[k]);
        }
    }
    // f_ch = (0, 0, g) to 1.2e-3 m/s2.
    let off = (want[0].powi(2) + want[1].powi(2) + (want[2] - G).powi(2)).sqrt();
    assert!(off < 1.2e-3, "{off}");
    eprintln!(
        "cruise at 30 km/h: pitch {theta:.3e} rad, f_ch_x {:.3e} m/s2",
        want[0]
    );
}

#[test]
fn steady_right_turn_reads_the_centripetal_acceleration_the_yaw_rate_and_the_roll() {
    // brake_in_turn holds the 50 m right-hand circle at 65 km/h from 6 s to
    // 7 s (the braking starts at 7 s).
    let e = generate("brake_in_turn", DEFAULT_SEED).unwrap();
    let (i, j) = (at(6.0), at(7.0));
    let yaw_rate = (e.psi[j] - e.psi[i]) / (e.time[j] - e.time[i]);
    let centripetal = mean(&e.speed[i..j]) * yaw_rate;
    let f_y = mean(&e.chassis[1][i..j]);
    let (w_y, w_z) = (mean(&e.chassis[4][i..j]), mean(&e.chassis[5][i..j]));
    // The body rolls out of the turn, left (outer) side down, by
    // phi = atan(w_y / w_z) (yaw seen in rolled axes): -0.0151 rad. By
    // hand, the front pair's spring share of the lateral transfer,
    // roll_front m a_y h_cg / t_f (1 - h_rc_f / h_cg) per wheel, through
    // tyre and spring in series: phi = -2 * 266 N * 35.8e-6 m/N / 1.26 m.
    let p = VehicleParams::default();
    let phi = (w_y / w_z).atan();
    let a_y = mean(&e.a_y[i..j]);
    let elastic = p.roll_front * p.m * a_y * p.h_cg / p.track_f * (1.0 - p.h_rc_f / p.h_cg);
    let phi_hand = 2.0 * elastic * (1.0 / p.tyre.k_t + 1.0 / p.k_f) / p.track_f;
    assert!(
        (phi / phi_hand - 1.0).abs() < 5e-3,
        "roll {phi} vs {phi_hand} rad"
    );
    // The roll tilts g into f_ch_y: g sin(phi) adds 2.3 % to v r ...
    let share = f_y / centripetal - 1.0;
    assert!(
        (0.015..0.03).contains(&share),
        "f_ch_y {f_y} vs v r {centripetal}"
    );
    // ... and with it accounted for, f_ch_y is v r to 2e-4 (1.1e-4: the
    // slow drift of the lateral speed and the yaw rate is what is left).
    let tilted = centripetal * phi.cos() + G * phi.sin();
    assert!(
        (f_y / tilted - 1.0).abs() < 2e-4,
        "f_ch_y {f_y} vs {tilted} (phi {phi:e})"
    );
    // w_ch_z is the yaw rate to 2e-4, and to 2e-5 with the roll's
    // cos(phi) = 1 - 1.14e-4 (the pitch's cos(theta) is 1 - 2e-7).
    assert!(
        (w_z / yaw_rate - 1.0).abs() < 2e-4,
        "w_ch_z {w_z} vs {yaw_rate}"
    );
    assert!(
        (w_z / yaw_rate - phi.cos()).abs() < 2e-5,
        "w_ch_z {w_z} vs {yaw_rate} cos(phi)"
    );
    eprintln!(
        "brake_in_turn: f_ch_y {f_y:.4} = v r {centripetal:.4} + {:.2} %, phi {phi:.5} rad (hand {phi_hand:.5}), w_ch_z / r - 1 = {:.3e}, tilted f_ch_y to {:.2e}",
        100.0 * share,
        w_z / yaw_rate - 1.0,
        f_y / tilted - 1.0
    );
}

#[test]
fn dw_is_the_time_derivative_of_w_to_second_order() {
    // Central differences of w_ch against dw_ch (from the equations of
    // motion): the error is the truncation h^2 / 6 |w'''|, so it grows by 4
    // when the stencil doubles, wherever the motion is smooth. The suite's
    // events are smooth only between samples: the driver's inputs are held
    // for one, and each change steps dw_ch (the steer turns the front tyre
    // forces at once); a difference across such a step misses half of it,
    // however short the stencil.
    //
    // So first a run with the inputs held throughout: a rack step of 4 mm
    // and 0.3 g braking from 72 km/h on level road, sampled as the event
    // loop does. Roll, pitch and yaw all move, and every axis shows the
    // factor 4 once the fastest modes (slip relaxation 80 1/s, the load
    // transfer's 10 ms lag), kicked at t = 0, have decayed (10 ms).
    let (car, road) = (car(), level_road());
    let inputs = Inputs {
        s_rack: 0.004,
        f_long: -0.3 * G * car.p.m,
    };
    let mut st = car.initial_state(20.0);
    let mut m = Vec::new();
    for _ in 0..1500 {
        let d = car.derivatives(&st, &inputs, &road).0;
        m.push(chassis_motion(&car, &st, &d));
        for _ in 0..2 {
            car.rk4(&mut st, &inputs, &road, 0.5 * H);
        }
    }
    for c in 0..3 {
        let dw: Vec<f64> = m.iter().map(|r| r[6 + c]).collect();
        let (e1, e2) = (
            worst_difference(&m, c, 1, 10),
            worst_difference(&m, c, 2, 10),
        );
        eprintln!(
            "held inputs, axis {c}: |dw - FD| {e1:.2e} rad/s2 of {:.2}; x{:.3} at 2 h",
            peak(&dw),
            e2 / e1
        );
        assert!(e1 < 2e-3 * peak(&dw), "axis {c}: {e1:e} of {}", peak(&dw));
        assert!(
            (3.9..4.1).contains(&(e2 / e1)),
            "axis {c}: {e1:e} -> {e2:e}"
        );
    }

    // Then the slalom as recorded (level road, the rack moving every
    // sample): the roll, the largest motion, still shows the factor 4; on
    // pitch and yaw the held rack's steps (about 2e-3 rad/s2 in yaw) are
    // what is left. All three agree to 2e-4 of their peaks.
    let e = generate("slalom_60", DEFAULT_SEED).unwrap();
    let m = rows(&e);
    for c in 0..3 {
        let dw_peak = peak(&e.chassis[6 + c]);
        let (e1, e2) = (worst_difference(&m, c, 1, 0), worst_difference(&m, c, 2, 0));
        eprintln!(
            "slalom_60, axis {c}: |dw - FD| {e1:.2e} rad/s2 of {dw_peak:.2}; x{:.2} at 2 h",
            e2 / e1
        );
        assert!(e1 < 2e-4 * dw_peak, "axis {c}: {e1:e} of {dw_peak}");
        if c == 0 {
            assert!((3.9..4.1).contains(&(e2 / e1)), "roll: {e1:e} -> {e2:e}");
        }
    }
}

#[test]
fn chassis_columns_round_trip_bit_for_bit_after_the_hub_columns_of_record() {
    let e = generate("kerb_strike", DEFAULT_SEED).unwrap();
    let dir = std::env::temp_dir().join(format!("wishbone-gen-chassis-{}", std::process::id()));
    let plain = e.write_csv(&dir.join("plain")).unwrap();
    let with = e.write_csv_with_chassis_motion(&dir.join("with")).unwrap();

    let back = read_maneuver(&with).unwrap();
    let chassis = back.chassis.expect("17 columns");
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for (c, column) in chassis.iter().enumerate() {
        assert_eq!(bits(column), bits(&e.chassis[c]), "column {c}");
    }
    // The hub columns read as from the file of record, which both readers
    // take.
    let of_record = read_csv(&plain, &MANEUVER_HEADER).unwrap();
    assert_eq!(back.table, of_record);
    assert_eq!(of_record.column("F_wc_z").unwrap(), e.hub[2].as_slice());
    let plain_back = read_maneuver(&plain).unwrap();
    assert_eq!(plain_back.table, of_record);
    assert!(plain_back.chassis.is_none());
    // Byte for byte, each row is the row of record and nine more cells.
    let (a, b) = (
        std::fs::read_to_string(&plain).unwrap(),
        std::fs::read_to_string(&with).unwrap(),
    );
    assert_eq!(a.lines().count(), e.time.len() + 1);
    assert_eq!(a.lines().count(), b.lines().count());
    for (x, y) in a.lines().zip(b.lines()) {
        assert!(
            y.starts_with(x) && y[x.len()..].starts_with(','),
            "{x} / {y}"
        );
        assert_eq!(y[x.len()..].matches(',').count(), 9);
    }
    // The strict 8-column reader (training, reference) refuses it.
    let err = read_csv(&with, &MANEUVER_HEADER).unwrap_err().to_string();
    assert!(err.contains("kerb_strike.csv:1: header"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
