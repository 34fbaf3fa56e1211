//! The files of record: header and 1 ms grid, byte-identical for a seed
//! whatever the thread count, and independent of the integration step.

use wishbone::data::{read_csv, MANEUVER_HEADER};
use wishbone::maneuvers::events::plan;
use wishbone::maneuvers::sim::run;
use wishbone::maneuvers::vehicle::{Vehicle, VehicleParams};
use wishbone::maneuvers::vehicle::{FL, RL};
use wishbone::maneuvers::{generate, generate_scaled, Axle, ManeuverError, EVENTS};

fn tmp_dir(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("wishbone-maneuvers-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn csv_has_the_fmu_input_header_and_a_1_ms_grid() {
    let m = generate("dlc_70", 1).unwrap();
    let dir = tmp_dir("csv");
    let path = m.write_csv(&dir, Axle::Front).unwrap();
    assert_eq!(path.file_name().unwrap(), "dlc_70.csv");
    // read_csv checks the header, finiteness and the uniform 1 ms grid.
    let table = read_csv(&path, &MANEUVER_HEADER).unwrap();
    assert_eq!(table.len(), m.record.time.len());
    assert_eq!(
        table.column("F_wc_z").unwrap(),
        m.record.hub_fl[2].as_slice()
    );
    assert_eq!(table.column("s_rack").unwrap(), m.record.s_rack.as_slice());
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.starts_with("time,F_wc_x,F_wc_y,F_wc_z,M_wc_x,M_wc_y,M_wc_z,s_rack\n0,"));
    assert!(text.contains("\n0.001,"));
}

#[test]
fn same_seed_gives_byte_identical_files_on_one_or_two_threads() {
    let bytes = |threads: usize, seed: u64| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let dir = tmp_dir(&format!("det{threads}-{seed}"));
        pool.install(|| {
            let m = generate_scaled("road_profile", seed, 0.25).unwrap();
            std::fs::read(m.write_csv(&dir, Axle::Front).unwrap()).unwrap()
        })
    };
    let a = bytes(1, 7);
    let b = bytes(2, 7);
    assert!(a == b, "files differ between 1 and 2 threads");
    // Another seed is another road.
    assert!(bytes(1, 8) != a);
}

#[test]
fn unknown_event_is_refused_with_the_list_of_names() {
    let e = generate("dlc_45", 1).unwrap_err();
    assert!(matches!(e, ManeuverError::UnknownEvent(_)));
    let msg = e.to_string();
    assert!(
        msg.contains("dlc_45") && msg.contains("racetrack") && msg.contains("dlc_100"),
        "{msg}"
    );
    assert_eq!(EVENTS.len(), 12);
}

#[test]
fn halving_the_rk4_step_changes_the_hub_loads_by_under_half_a_percent() {
    let vehicle = Vehicle::new(VehicleParams::default());
    // Lane change at 100 km/h (fast transients) and the road profile (road
    // input up to 10 cycles/m at 19 m/s), shortened.
    for name in ["dlc_100", "road_profile"] {
        let coarse = run(plan(name, 3, 0.2).unwrap(), &vehicle);
        let mut fine_plan = plan(name, 3, 0.2).unwrap();
        fine_plan.h *= 0.5;
        let fine = run(fine_plan, &vehicle);
        assert_eq!(coarse.time.len(), fine.time.len());
        for c in 0..6 {
            let (a, b) = (&coarse.hub_fl[c], &fine.hub_fl[c]);
            let range = b.iter().cloned().fold(f64::MIN, f64::max)
                - b.iter().cloned().fold(f64::MAX, f64::min);
            let err = a
                .iter()
                .zip(b)
                .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
            eprintln!("{name} channel {c}: max |h - h/2| = {err:.3e}, range {range:.1}");
            assert!(
                err < 5e-3 * range.max(1.0),
                "{name} channel {c}: {err} of {range}"
            );
        }
    }
}

#[cfg(feature = "cli")]
#[test]
fn plot_is_a_png_when_a_font_is_installed_and_a_clear_error_otherwise() {
    use wishbone::maneuvers::plots::{find_font, plot, PlotError};
    let m = generate_scaled("step_steer_1", 1, 0.5).unwrap();
    let png = tmp_dir("plot").join("step_steer_1.png");
    match find_font() {
        Ok(_) => {
            plot(&m, &png).unwrap();
            let bytes = std::fs::read(&png).unwrap();
            assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
            assert!(bytes.len() > 20_000, "{} bytes", bytes.len());
        }
        Err(e) => {
            assert!(matches!(e, PlotError::NoFont));
            assert!(e.to_string().contains("fonts-dejavu-core"));
            assert!(matches!(plot(&m, &png), Err(PlotError::NoFont)));
        }
    }
}

#[test]
fn a_rear_file_holds_the_rear_left_loads_and_no_steering() {
    let m = generate_scaled("step_steer_1", 1, 0.5).unwrap();
    let dir = tmp_dir("rear");
    let table = read_csv(&m.write_csv(&dir, Axle::Rear).unwrap(), &MANEUVER_HEADER).unwrap();
    assert_eq!(
        table.column("F_wc_z").unwrap(),
        m.record.hub_rl[2].as_slice()
    );
    assert!(table.column("s_rack").unwrap().iter().all(|&s| s == 0.0));
    assert!(
        m.record.s_rack.iter().any(|&s| s != 0.0),
        "the front is steered"
    );
    // After the 1 s ramp-in, still straight ahead: each corner carries its
    // static load plus the downforce at speed (a few per cent).
    let static_loads = Vehicle::new(VehicleParams::default()).static_loads();
    for (hub, corner) in [(&m.record.hub_fl, FL), (&m.record.hub_rl, RL)] {
        let f_z = hub[2][1000];
        let ratio = f_z / static_loads[corner];
        assert!(
            (1.0..1.1).contains(&ratio),
            "corner {corner}: {f_z} N, {ratio}"
        );
    }
}
