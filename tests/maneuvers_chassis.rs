//! The chassis motion the maneuver generator records (f_ch, w_ch, dw_ch of
//! the chassis frame, `maneuvers::chassis`) against hand calculations, and
//! its columns in the maneuver files.

use wishbone::data::{read_csv, read_maneuver, MANEUVER_HEADER};
use wishbone::maneuvers::driver::{Driver, Longitudinal, Steering};
use wishbone::maneuvers::road::Road;
use wishbone::maneuvers::sim::{run, Plan, Record, Stop};
use wishbone::maneuvers::track::Path;
use wishbone::maneuvers::vehicle::{Vehicle, VehicleParams, G};
use wishbone::maneuvers::{generate_scaled, Axle, DEFAULT_SEED};

const KMH: f64 = 1.0 / 3.6;
/// [s] sample time of the record
const H: f64 = 1e-3;

fn at(r: &Record, t: f64) -> usize {
    ((t * 1000.0).round() as usize).min(r.time.len() - 1)
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// Largest |value| of chassis column `c` (0..9: f_ch, w_ch, dw_ch) from
/// sample `from` on.
fn peak(r: &Record, c: usize, from: usize) -> f64 {
    r.chassis[c][from..].iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// Straight flat road, locked steering, `longitudinal` from `v0` for 3 s.
fn straight_run(v0: f64, longitudinal: Longitudinal) -> Record {
    let p = VehicleParams::default();
    let plan = Plan {
        path: Path::from_curvature(vec![0.0; 1000]),
        profile: Vec::new(),
        road: Road::flat(),
        v0,
        driver: Driver::new(Steering::Locked, longitudinal, p),
        stop: Stop::Time(3.0),
        h: 0.5e-3,
    };
    run(plan, &Vehicle::new(p))
}

#[test]
fn car_at_rest_reads_plus_g_upward_and_no_rotation() {
    let r = straight_run(
        0.0,
        Longitudinal::Throttle {
            t0: 0.0,
            rise: 0.1,
            level: 0.0,
        },
    );
    // The design state is the static equilibrium: what is left is
    // round-off (about 1e-14), from the first sample on.
    for (c, want) in [0.0, 0.0, G, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
        .iter()
        .enumerate()
    {
        let worst = r.chassis[c]
            .iter()
            .fold(0.0, |m: f64, v| m.max((v - want).abs()));
        assert!(worst < 1e-9, "column {c}: off by {worst:e}");
    }
}

#[test]
fn car_at_constant_speed_reads_g_tilted_by_its_steady_pitch_and_no_rotation() {
    let v = 70.0 * KMH;
    let r = straight_run(v, Longitudinal::Cruise(v));
    let i = at(&r, 1.0);
    // Left-right symmetric: no lateral force, roll or yaw at all.
    for c in [1, 3, 5, 6, 8] {
        assert!(peak(&r, c, 0) < 1e-12, "column {c}: {:e}", peak(&r, c, 0));
    }
    // The origin hardly accelerates (the speed loop's |a_x| < 1.2e-3 m/s2),
    // so |f_ch| = g within 2e-3 m/s2 ...
    for k in i..r.time.len() {
        let f = (r.chassis[0][k].powi(2) + r.chassis[2][k].powi(2)).sqrt();
        assert!((f - G).abs() < 2e-3, "t {}: |f_ch| = {f}", r.time[k]);
    }
    // ... tilted by the steady pitch: the downforce squats the nose
    // (+3.3e-4 rad), the drive force at the ground against the drag lifts
    // it (about -1.3e-3 rad through springs and tyres in series); f_ch_x
    // = -g sin(theta) = 8e-3 m/s2 reads the nose-up remainder.
    let tilt = -mean(&r.chassis[0][i..]) / mean(&r.chassis[2][i..]);
    assert!((-2e-3..-3e-4).contains(&tilt), "pitch {tilt:e} rad");
    eprintln!("cruise at 70 km/h: pitch {tilt:.2e} rad");
    // The pitch settles once the speed loop has taken up the drag: from 1 s
    // on its rate stays below 1e-4 rad/s and its acceleration below 1e-3
    // rad/s2 (8e-6 and 2e-4 here).
    assert!(peak(&r, 4, i) < 1e-4 && peak(&r, 7, i) < 1e-3);
}

#[test]
fn braking_reads_the_deceleration_with_the_nose_down_pitch() {
    let m = generate_scaled("braking_1", DEFAULT_SEED, 1.0).unwrap();
    let r = &m.record;
    // Held 0.4 g from 3 s until 0.3 s before the stop: the origin
    // decelerates with the car (heave and pitch settle), so f_ch is
    // (a_x, 0, g) turned by the pitch theta: its length sqrt(a_x^2 + g^2)
    // and its tilt beyond a_x's direction the nose-down pitch. The length
    // holds to 4e-5: heave and pitch drift a little as drag and downforce
    // fade with the speed.
    let (i, j) = (at(r, 3.0), r.time.len() - 300);
    let (f_x, f_z, a_x) = (
        mean(&r.chassis[0][i..j]),
        mean(&r.chassis[2][i..j]),
        mean(&r.a_x[i..j]),
    );
    let length = (f_x * f_x + f_z * f_z).sqrt();
    assert!(
        (length / (a_x * a_x + G * G).sqrt() - 1.0).abs() < 2e-4,
        "|f_ch| {length} vs a_x {a_x}"
    );
    // theta = atan(-f_x / f_z) - atan(-a_x / g) > 0 (nose down); by hand
    // m a_x h / K_theta = 300 * 3.9 * 0.28 / 77.7e3 = 4.2e-3 rad with the
    // springs and tyres in series, less the drag couple's nose-up part.
    let pitch = (-f_x).atan2(f_z) - (-a_x).atan2(G);
    assert!((2.5e-3..5e-3).contains(&pitch), "pitch {pitch:e} rad");
    eprintln!(
        "braking_1: |f_ch| / sqrt(a_x^2 + g^2) - 1 = {:e}, pitch {pitch:.2e} rad",
        length / (a_x * a_x + G * G).sqrt() - 1.0
    );
    // The onset pitches the nose down: w_ch_y peaks positive.
    let onset = &r.chassis[4][at(r, 2.0)..at(r, 2.6)];
    let (lo, hi) = onset
        .iter()
        .fold((0.0_f64, 0.0_f64), |(lo, hi), v| (lo.min(*v), hi.max(*v)));
    assert!(hi > 0.03 && lo > -0.2 * hi, "w_ch_y in {lo} .. {hi} rad/s");
}

#[test]
fn steady_turn_reads_the_centripetal_acceleration_and_the_yaw_rate() {
    for name in ["step_steer_1", "step_steer_2"] {
        let m = generate_scaled(name, DEFAULT_SEED, 1.0).unwrap();
        let r = &m.record;
        let (i, j) = (at(r, 5.0), at(r, 7.0));
        let yaw_rate = (r.psi[j] - r.psi[i]) / (r.time[j] - r.time[i]);
        let centripetal = mean(&r.speed[i..j]) * yaw_rate;
        let f_y = mean(&r.chassis[1][i..j]);
        let (w_y, w_z) = (mean(&r.chassis[4][i..j]), mean(&r.chassis[5][i..j]));
        // The body rolls out of the (left) turn, left side up, by
        // phi = atan(w_y / w_z) (yaw seen in rolled axes): 7e-3 and
        // 1.2e-2 rad. Its tilt adds g sin(phi) = 1.9 % to the centripetal
        // v r, a few percent at most ...
        let phi = w_y.atan2(w_z);
        let share = f_y / centripetal - 1.0;
        assert!(
            (0.0..0.03).contains(&share),
            "{name}: f_ch_y {f_y} vs v r {centripetal}"
        );
        // ... and with it accounted for, f_ch_y is v r to 1e-4 (the
        // remainder is pitch and the slow speed and yaw drift).
        let tilted = centripetal * phi.cos() + G * phi.sin();
        assert!(
            (f_y / tilted - 1.0).abs() < 1e-4,
            "{name}: f_ch_y {f_y} vs {tilted} (phi {phi:e})"
        );
        // w_ch_z is the yaw rate (times cos(phi) cos(theta) = 1 - 7e-5).
        assert!(
            (w_z / yaw_rate - 1.0).abs() < 2e-4,
            "{name}: w_ch_z {w_z} vs {yaw_rate}"
        );
        eprintln!(
            "{name}: f_ch_y {f_y:.4} = v r {centripetal:.4} + {:.2} %, phi {phi:.4} rad",
            100.0 * share
        );
    }
}

#[test]
fn dw_is_the_time_derivative_of_w_to_second_order() {
    // Central differences of the recorded w_ch against the recorded dw_ch
    // (from the equations of motion): the error is the truncation
    // h^2 / 6 |w'''|, so it grows by 4 when the stencil doubles. The
    // steering step and the road's wheel hop are the sharpest motions.
    for (name, scale) in [("step_steer_1", 0.5), ("road_profile", 0.25)] {
        let m = generate_scaled(name, DEFAULT_SEED, scale).unwrap();
        let r = &m.record;
        let worst = |n: usize| {
            (0..3)
                .flat_map(|c| {
                    (n..r.time.len() - n).map(move |k| {
                        let fd = (r.chassis[3 + c][k + n] - r.chassis[3 + c][k - n])
                            / (2.0 * n as f64 * H);
                        (fd - r.chassis[6 + c][k]).abs()
                    })
                })
                .fold(0.0, f64::max)
        };
        let dw_peak = (6..9).map(|c| peak(r, c, 0)).fold(0.0, f64::max);
        let (e1, e2) = (worst(1), worst(2));
        eprintln!(
            "{name}: |dw - FD| {e1:e} rad/s2 of {dw_peak:.2}; x{:.2} at 2 h",
            e2 / e1
        );
        assert!(e1 < 0.015 * dw_peak, "{name}: {e1:e} of {dw_peak}");
        assert!((3.5..4.5).contains(&(e2 / e1)), "{name}: {e1:e} -> {e2:e}");
    }
}

#[test]
fn chassis_columns_round_trip_bit_for_bit_after_the_hub_columns_of_record() {
    let m = generate_scaled("step_steer_1", DEFAULT_SEED, 0.25).unwrap();
    let dir = std::env::temp_dir().join(format!("wishbone-chassis-{}", std::process::id()));
    for axle in [Axle::Front, Axle::Rear] {
        let plain = m.write_csv(&dir.join("plain"), axle).unwrap();
        let with = m
            .write_csv_with_chassis_motion(&dir.join("with"), axle)
            .unwrap();

        let back = read_maneuver(&with).unwrap();
        let chassis = back.chassis.expect("17 columns");
        for (c, column) in chassis.iter().enumerate() {
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(column), bits(&m.record.chassis[c]), "column {c}");
        }
        // The hub columns read as from the file of record, which the
        // 8-column reader still takes and the chassis reader too.
        let of_record = read_csv(&plain, &MANEUVER_HEADER).unwrap();
        assert_eq!(back.table, of_record);
        let plain_back = read_maneuver(&plain).unwrap();
        assert_eq!(plain_back.table, of_record);
        assert!(plain_back.chassis.is_none());
        // Byte for byte, each row is the row of record and nine more cells.
        let (a, b) = (
            std::fs::read_to_string(&plain).unwrap(),
            std::fs::read_to_string(&with).unwrap(),
        );
        assert_eq!(a.lines().count(), b.lines().count());
        for (x, y) in a.lines().zip(b.lines()) {
            assert!(
                y.starts_with(x) && y[x.len()..].starts_with(','),
                "{x} / {y}"
            );
            assert_eq!(y[x.len()..].matches(',').count(), 9);
        }
        // The strict 8-column reader (training) refuses it.
        let e = read_csv(&with, &MANEUVER_HEADER).unwrap_err().to_string();
        assert!(e.contains("step_steer_1.csv:1: header"), "{e}");
    }
}
