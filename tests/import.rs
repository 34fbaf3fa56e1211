//! `wishbone::import` and `wishbone import` / `train --map` on synthetic
//! exports: an ADAMS-like pair through `tests/data/adams_map.json` (other
//! column names and order, kN, N.mm, mm, mm/s2, g, deg, ms, a banner and a
//! units row, tabs) against the analytic signals it was written from;
//! every refusal with its file, line and column; our own layout through
//! an identity map, bit for bit.

use std::f64::consts::TAU;
use std::path::{Path, PathBuf};
use std::process::Command;

use wishbone::data::{
    read_csv, read_csv_any, write_csv, write_table, MANEUVER_HEADER, SAMPLE_TIME,
};
use wishbone::import::map::FileMap;
use wishbone::import::units::si_unit_of;
use wishbone::import::{import, ColumnMap, ImportError};
use wishbone::interface::HUB_INPUT_NAMES;
use wishbone::narx::weights::WeightsFile;
use wishbone::physics::outputs::OUTPUT_NAMES;

const MAP: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/adams_map.json");

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wishbone-import-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// (amplitude, offset) in SI of the test signal of our column `name`.
fn size(name: &str) -> (f64, f64) {
    match (name, si_unit_of(name).unwrap()) {
        ("F_wc_z", _) => (300.0, 700.0),
        (_, "N") => (1000.0, 0.0),
        (_, "N.m") => (100.0, 0.0),
        ("r_wc_z", _) => (0.03, 0.2),
        (_, "m") => (0.01, 0.0),
        (_, "m/s2") => (5.0, 0.0),
        (_, "m/s") => (0.2, 0.0),
        (_, "rad") => (0.02, 0.0),
        (_, si) => panic!("{name}: {si}"),
    }
}

/// The analytic signal of our column `name` [SI]: a 2 Hz and an 11 Hz sine
/// (the band of hub loads and wheel motion), a phase per column.
fn signal(name: &str, t: f64) -> f64 {
    let (amp, offset) = size(name);
    let phase = name.bytes().map(f64::from).sum::<f64>() * 0.1;
    offset + amp * ((TAU * 2.0 * t + phase).sin() + 0.3 * (TAU * 11.0 * t + 2.0 * phase).sin())
}

/// max |x''| of [`signal`].
fn curvature(name: &str) -> f64 {
    size(name).0 * ((TAU * 2.0).powi(2) + 0.3 * (TAU * 11.0).powi(2))
}

/// The lines of a user file for `section` of a map, sampled at `time`
/// [s]: banner lines above the header, a units row up to the first data
/// line, the columns in reverse map order, the time column last and a
/// text column the map does not name. Values printed to 10 significant
/// digits, as an ADAMS export.
fn user_lines(section: &FileMap, time: &[f64], x: impl Fn(&str, f64) -> f64) -> Vec<String> {
    let d = section.delimiter.unwrap_or(',').to_string();
    let mut lines: Vec<String> = (1..section.header_line)
        .map(|i| format!("Exported by a multibody program, banner line {i}, model FL"))
        .collect();
    let cols: Vec<(&String, &wishbone::import::map::Column)> =
        section.columns.iter().rev().collect();
    let mut header = vec!["\"NOTE\"".to_string()];
    header.extend(cols.iter().map(|(_, c)| format!("\"{}\"", c.column)));
    header.push(section.time.column.clone());
    lines.push(header.join(&d));
    let mut units = vec!["-".to_string()];
    units.extend(cols.iter().map(|(_, c)| c.unit.name.to_string()));
    units.push(section.time.unit.name.to_string());
    while lines.len() + 1 < section.first_data_line() {
        lines.push(units.join(&d));
    }
    for &t in time {
        let mut row = vec!["ok".to_string()];
        row.extend(
            cols.iter()
                .map(|(ours, c)| format!("{:.9e}", x(ours, t) / (c.unit.factor * c.scale))),
        );
        row.push(format!("{:.9e}", t / section.time.unit.factor));
        lines.push(row.join(&d));
    }
    lines
}

fn refs(cols: &[Vec<f64>]) -> Vec<&[f64]> {
    cols.iter().map(Vec::as_slice).collect()
}

fn write_lines(path: &Path, lines: &[String]) {
    std::fs::write(path, lines.join("\n") + "\n").unwrap();
}

/// `n` stamps from `t0` every `h` [s].
fn stamps(t0: f64, h: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| t0 + k as f64 * h).collect()
}

/// The ADAMS-like pair over 0.5 .. 3.5 s: inputs every 2 ms, targets
/// every 0.5 ms.
fn write_adams(dir: &Path, map: &ColumnMap) -> (PathBuf, PathBuf) {
    let (up, tp) = (dir.join("loads.csv"), dir.join("response.tab"));
    write_lines(
        &up,
        &user_lines(&map.inputs, &stamps(0.5, 2e-3, 1501), signal),
    );
    write_lines(
        &tp,
        &user_lines(&map.targets, &stamps(0.5, 0.5e-3, 6001), signal),
    );
    (up, tp)
}

#[test]
fn adams_export_at_2_ms_and_0_5_ms_becomes_the_1_ms_signal() {
    let map = ColumnMap::load(Path::new(MAP)).unwrap();
    let (up, tp) = write_adams(&tmp("adams"), &map);
    let (u, y) = import(&map, &up, &tp).unwrap();
    assert_eq!(u.header, MANEUVER_HEADER);
    assert_eq!(
        y.header,
        ["time", "a_wc_x", "a_wc_y", "a_wc_z", "r_wc_z", "toe", "camber"]
    );
    assert_eq!((u.len(), y.len()), (3001, 3001));
    for (j, t) in u.column("time").unwrap().iter().enumerate() {
        assert_eq!(*t, j as f64 * SAMPLE_TIME);
    }
    // Inputs, 2 ms, linear interpolation: within h^2/8 |x''| of the
    // signal (8.0e-4 of the amplitude: 0.8 N for the 1 kN forces);
    // targets, 0.5 ms, mean over the 1 ms window: within
    // (T^2/24 + h^2/8) |x''|, the window's droop plus the interpolant's
    // error (1.2e-4 of the amplitude). Both plus the 10 printed digits.
    for (table, h, window) in [(&u, 2e-3, 0.0), (&y, 0.5e-3, SAMPLE_TIME)] {
        for (name, column) in table.header.iter().zip(&table.columns).skip(1) {
            let (amp, offset) = size(name);
            let bound =
                curvature(name) * (h * h / 8.0 + window * window / 24.0) + 1e-9 * (amp + offset);
            let worst = column
                .iter()
                .enumerate()
                .map(|(j, x)| (x - signal(name, 0.5 + j as f64 * SAMPLE_TIME)).abs())
                .fold(0.0, f64::max);
            eprintln!(
                "{name}: worst {worst:.3e} bound {bound:.3e} ({:.1e} of amplitude)",
                worst / amp
            );
            assert!(worst <= bound, "{name}: {worst} > {bound}");
            assert!(worst < 1e-3 * amp, "{name}: {worst}");
        }
    }
}

#[test]
fn a_finer_source_is_low_passed_not_aliased() {
    // 900 Hz on a 0.5 ms file: sampling it every 1 ms would fold it to
    // 100 Hz at full amplitude; the 1 ms window mean ([1, 2, 1] / 4 here)
    // leaves cos^2(0.45 pi) = 2.4 % of it.
    let map = ColumnMap::load(Path::new(MAP)).unwrap();
    let dir = tmp("alias");
    let (up, tp) = (dir.join("loads.csv"), dir.join("response.tab"));
    write_lines(
        &up,
        &user_lines(&map.inputs, &stamps(0.0, 2e-3, 501), signal),
    );
    let buzz = |name: &str, t: f64| signal(name, t) + size(name).0 * (TAU * 900.0 * t).sin();
    write_lines(
        &tp,
        &user_lines(&map.targets, &stamps(0.0, 0.5e-3, 2001), buzz),
    );
    let (_, y) = import(&map, &up, &tp).unwrap();
    let name = "a_wc_x";
    let worst = y
        .column(name)
        .unwrap()
        .iter()
        .enumerate()
        .skip(1)
        .map(|(j, x)| (x - signal(name, j as f64 * SAMPLE_TIME)).abs() / size(name).0)
        .fold(0.0, f64::max);
    eprintln!("900 Hz left after import: {worst:.4} of its amplitude");
    assert!(worst < 0.025, "{worst}");
}

#[test]
fn our_layout_through_an_identity_map_is_bit_identical() {
    let dir = tmp("identity");
    let n = 2500;
    let time: Vec<f64> = (0..n).map(|k| k as f64 * SAMPLE_TIME).collect();
    let awkward = |c: usize, k: usize| match (c + k) % 97 {
        0 => -0.0,
        1 => 1e-300,
        2 => -2.5e17,
        _ => {
            signal(
                if c < 7 {
                    HUB_INPUT_NAMES[c]
                } else {
                    OUTPUT_NAMES[c - 7]
                },
                time[k],
            ) + 1.0 / 3.0
        }
    };
    let u_cols: Vec<Vec<f64>> = std::iter::once(time.clone())
        .chain((0..7).map(|c| (0..n).map(|k| awkward(c, k)).collect()))
        .collect();
    let y_cols: Vec<Vec<f64>> = std::iter::once(time.clone())
        .chain((7..23).map(|c| (0..n).map(|k| awkward(c, k)).collect()))
        .collect();
    let y_header: Vec<&str> = std::iter::once("time").chain(OUTPUT_NAMES).collect();
    let (up, tp) = (dir.join("ours.csv"), dir.join("ours.targets.csv"));
    write_csv(&up, &MANEUVER_HEADER, &refs(&u_cols)).unwrap();
    write_csv(&tp, &y_header, &refs(&y_cols)).unwrap();

    let section = |names: &[&str]| {
        let cols: Vec<String> = names
            .iter()
            .map(|n| {
                format!(
                    r#""{n}": {{"column": "{n}", "unit": "{}"}}"#,
                    si_unit_of(n).unwrap()
                )
            })
            .collect();
        format!(
            r#"{{"time": {{"column": "time", "unit": "s"}}, "columns": {{{}}}}}"#,
            cols.join(", ")
        )
    };
    let map_path = dir.join("identity.json");
    let json = format!(
        r#"{{"inputs": {}, "targets": {}}}"#,
        section(&HUB_INPUT_NAMES),
        section(&OUTPUT_NAMES)
    );
    std::fs::write(&map_path, json).unwrap();
    let map = ColumnMap::load(&map_path).unwrap();
    let (u, y) = import(&map, &up, &tp).unwrap();
    assert_eq!(u.columns, u_cols);
    assert_eq!(y.columns, y_cols);
    let same_bits = |a: &[Vec<f64>], b: &[Vec<f64>]| {
        a.iter()
            .flatten()
            .zip(b.iter().flatten())
            .all(|(x, y)| x.to_bits() == y.to_bits())
    };
    assert!(same_bits(&u.columns, &u_cols) && same_bits(&y.columns, &y_cols));
    let out = dir.join("back");
    std::fs::create_dir_all(&out).unwrap();
    write_table(&out.join("u.csv"), &u).unwrap();
    write_table(&out.join("y.csv"), &y).unwrap();
    assert_eq!(
        std::fs::read(out.join("u.csv")).unwrap(),
        std::fs::read(&up).unwrap()
    );
    assert_eq!(
        std::fs::read(out.join("y.csv")).unwrap(),
        std::fs::read(&tp).unwrap()
    );
}

#[test]
fn semicolons_decimal_commas_and_a_1_ms_file_off_zero() {
    let dir = tmp("semicolon");
    let map_path = dir.join("rig.json");
    std::fs::write(
        &map_path,
        r#"{
  "inputs": {
    "delimiter": ";", "decimal": ",",
    "time": {"column": "t", "unit": "ms"},
    "columns": {
      "F_wc_x": {"column": "Fx", "unit": "lbf"}, "F_wc_y": {"column": "Fy", "unit": "N"},
      "F_wc_z": {"column": "Fz", "unit": "N"}, "M_wc_x": {"column": "Mx", "unit": "kN.m"},
      "M_wc_y": {"column": "My", "unit": "N.m"}, "M_wc_z": {"column": "Mz", "unit": "N.m"}
    }
  },
  "targets": {
    "decimal": ",", "time": {"column": "t", "unit": "ms"},
    "columns": {"q_lca": {"column": "phi", "unit": "mrad"}}
  }
}"#,
    )
    .unwrap();
    let (up, tp) = (dir.join("rig.csv"), dir.join("rig_out.csv"));
    std::fs::write(
        &up,
        "t;Fx;Fy;Fz;Mx;My;Mz\n100;1,5;2;700;0,001;0;0\n101;2,5;2;700;0;0;0\n102;3;2;700;0;0;0\n",
    )
    .unwrap();
    std::fs::write(&tp, "t\tphi\n100\t1,5\n101\t2\n102\t-2,5\n").unwrap();
    let map = ColumnMap::load(&map_path).unwrap();
    let (u, y) = import(&map, &up, &tp).unwrap();
    assert_eq!(u.column("time").unwrap(), [0.0, 0.001, 0.002]);
    assert_eq!(u.column("F_wc_x").unwrap()[0], 1.5 * 4.4482216152605);
    assert_eq!(u.column("M_wc_x").unwrap()[0], 1.0);
    assert_eq!(u.column("s_rack").unwrap(), [0.0; 3], "no rack: held at 0");
    assert_eq!(y.column("q_lca").unwrap(), [1.5e-3, 2e-3, -2.5e-3]);
}

/// The error of importing the ADAMS pair after `edit` changed its lines
/// (index 0 = line 1).
fn refusal(name: &str, edit: impl Fn(&mut Vec<String>, &mut Vec<String>)) -> String {
    let map = ColumnMap::load(Path::new(MAP)).unwrap();
    let dir = tmp(name);
    let (up, tp) = (dir.join("loads.csv"), dir.join("response.tab"));
    let mut u = user_lines(&map.inputs, &stamps(0.0, 2e-3, 101), signal);
    let mut y = user_lines(&map.targets, &stamps(0.0, 0.5e-3, 401), signal);
    edit(&mut u, &mut y);
    write_lines(&up, &u);
    write_lines(&tp, &y);
    let e = import(&map, &up, &tp).unwrap_err();
    assert!(!matches!(e, ImportError::Io { .. }), "{e}");
    e.to_string()
}

/// Replace field `column` (by header name) of 1-based `line`.
fn set_field(lines: &mut [String], header_line: usize, line: usize, column: &str, value: &str) {
    let d = if lines[header_line - 1].contains('\t') {
        '\t'
    } else {
        ','
    };
    let header: Vec<String> = lines[header_line - 1]
        .split(d)
        .map(|h| h.trim_matches('"').to_string())
        .collect();
    let c = header.iter().position(|h| h == column).unwrap();
    let mut fields: Vec<String> = lines[line - 1].split(d).map(String::from).collect();
    fields[c] = value.to_string();
    lines[line - 1] = fields.join(&d.to_string());
}

#[test]
fn irregular_time_is_refused_at_its_line() {
    // Data start at line 4 (banner, header, units): drop the row of
    // line 10, and the row now there steps 4 ms.
    let e = refusal("gap", |u, _| {
        u.remove(9);
    });
    assert!(
        e.contains("loads.csv:10: column `TIME`: step 4e-3 s"),
        "{e}"
    );
    let e = refusal("repeat", |u, _| {
        let t = u[10].rsplit(',').next().unwrap().to_string();
        set_field(u, 2, 12, "TIME", &t);
    });
    assert!(
        e.contains("loads.csv:12: column `TIME`: time 0.014 repeats"),
        "{e}"
    );
    let e = refusal("back", |_, y| set_field(y, 1, 30, "Time", "1"));
    assert!(
        e.contains("response.tab:30: column `Time`: time 0.001 goes back"),
        "{e}"
    );
    let e = refusal("jitter", |_, y| set_field(y, 1, 50, "Time", "24.1"));
    assert!(e.contains("response.tab:50: column `Time`: step"), "{e}");
}

#[test]
fn missing_column_is_refused_with_the_header_line() {
    let e = refusal("missing", |u, _| {
        u[1] = u[1].replace("FL_HUB_FORCE.FZ", "FZ")
    });
    assert!(
        e.contains("loads.csv:2: no column `FL_HUB_FORCE.FZ` (mapped to `F_wc_z`)")
            && e.contains("the header has: NOTE, ")
            && e.contains(", FZ, "),
        "{e}"
    );
}

#[test]
fn non_finite_unparsable_and_empty_values_are_refused_at_line_and_column() {
    let e = refusal("nan", |u, _| set_field(u, 2, 20, "FL_HUB_FORCE.FX", "NaN"));
    assert!(
        e.contains("loads.csv:20: column `FL_HUB_FORCE.FX`: `NaN` is not finite"),
        "{e}"
    );
    let e = refusal("inf", |_, y| set_field(y, 1, 7, "CAMBER_ANGLE", "-inf"));
    assert!(
        e.contains("response.tab:7: column `CAMBER_ANGLE`: `-inf` is not finite"),
        "{e}"
    );
    let e = refusal("garbage", |_, y| set_field(y, 1, 7, "WC_ACC.Z", "1.2.3"));
    assert!(
        e.contains("response.tab:7: column `WC_ACC.Z`: `1.2.3` is not a number"),
        "{e}"
    );
    let e = refusal("empty", |u, _| set_field(u, 2, 33, "RACK_TRAVEL", ""));
    assert!(
        e.contains("loads.csv:33: column `RACK_TRAVEL`: empty"),
        "{e}"
    );
    // A torn row is a structural fault of its line.
    let e = refusal("torn", |u, _| {
        let cut = u[40].rfind(',').unwrap();
        u[40].truncate(cut);
    });
    assert!(
        e.contains("loads.csv:41: 8 fields, the header has 9"),
        "{e}"
    );
}

#[test]
fn different_spans_are_refused_naming_both_files() {
    let e = refusal("span", |_, y| y.truncate(y.len() - 10));
    assert!(
        e.contains("loads.csv spans 0 s .. 0.2 s")
            && e.contains("response.tab spans 0 s .. 0.195 s"),
        "{e}"
    );
}

#[test]
fn unknown_and_mismatched_units_are_refused_in_the_map() {
    let text = std::fs::read_to_string(MAP).unwrap();
    let dir = tmp("units");
    let path = dir.join("map.json");
    let line_of = |needle: &str| text.lines().position(|l| l.contains(needle)).unwrap() + 1;

    std::fs::write(&path, text.replacen("\"N.mm\"", "\"Nmm\"", 1)).unwrap();
    let e = ColumnMap::load(&path).unwrap_err().to_string();
    let line = line_of("FL_HUB_TORQUE.TX");
    assert!(
        e.contains("map.json: unknown unit `Nmm`")
            && e.contains("N.mm")
            && e.contains(&format!("at line {line} column")),
        "{e}"
    );

    let mismatched = text.replacen(
        r#""FL_HUB_FORCE.FZ", "unit": "kN""#,
        r#""FL_HUB_FORCE.FZ", "unit": "mm""#,
        1,
    );
    std::fs::write(&path, mismatched).unwrap();
    let e = ColumnMap::load(&path).unwrap_err().to_string();
    assert!(
        e.contains("map.json: inputs.columns.F_wc_z.unit: `mm` is a unit of m, `F_wc_z` is in N (use one of: N, kN, lbf)"),
        "{e}"
    );

    std::fs::write(&path, text.replacen("\"camber\"", "\"kamber\"", 1)).unwrap();
    let e = ColumnMap::load(&path).unwrap_err().to_string();
    assert!(e.contains("targets.columns.kamber: not one of ours"), "{e}");

    std::fs::write(&path, text.replacen("\"scale\"", "\"scael\"", 1)).unwrap();
    let e = ColumnMap::load(&path).unwrap_err().to_string();
    assert!(e.contains("unknown field `scael`"), "{e}");
}

#[test]
fn train_with_map_runs_and_import_writes_our_layout() {
    let map = ColumnMap::load(Path::new(MAP)).unwrap();
    let dir = tmp("cli");
    let (up, tp) = write_adams(&dir, &map);
    let out = dir.join("a_wc.json");
    let run = Command::new(env!("CARGO_BIN_EXE_wishbone"))
        .args([
            "train",
            "--output",
            "a_wc",
            "--with-s-rack",
            "--hidden",
            "2",
        ])
        .args([
            "--n-u",
            "1",
            "--n-y",
            "1",
            "--restarts",
            "1",
            "--epochs-ol",
            "3",
        ])
        .args([
            "--epochs-cl",
            "2",
            "--threads",
            "2",
            "--map",
            MAP,
            "--inputs",
        ])
        .arg(&up)
        .arg("--targets")
        .arg(&tp)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let record = WeightsFile::load(&out).unwrap().training;
    let hashed: Vec<&str> = record.data_files.iter().map(|f| f.path.as_str()).collect();
    assert_eq!(hashed, [MAP, up.to_str().unwrap(), tp.to_str().unwrap()]);

    let stem = dir.join("data").join("adams");
    let run = Command::new(env!("CARGO_BIN_EXE_wishbone"))
        .args(["import", "--map", MAP, "--inputs"])
        .arg(&up)
        .arg("--targets")
        .arg(&tp)
        .arg("--out")
        .arg(&stem)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let (u, y) = import(&map, &up, &tp).unwrap();
    let written_u = read_csv(&dir.join("data/adams.csv"), &MANEUVER_HEADER).unwrap();
    let written_y = read_csv_any(&dir.join("data/adams.targets.csv")).unwrap();
    assert_eq!((written_u, written_y), (u, y));
}
