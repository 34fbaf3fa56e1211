//! The 1 kHz CSV files that connect the stages: maneuver hub loads
//! (`<name>.csv`, optionally with the chassis motion) and physics targets
//! (`<name>.targets.csv`).
//!
//! Plain comma-separated numbers with one header line. Numbers are written in
//! Rust's shortest round-trip form, so a file read back gives the same `f64`
//! bits and the same seed gives byte-identical files. Every read error names
//! the file, the line and the column.

use std::fmt::Write as _;
use std::io::{BufRead, BufReader, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Header of a maneuver file: the FMU input names, so fmpy can feed a file
/// to either FMU as it is.
pub const MANEUVER_HEADER: [&str; 8] = [
    "time", "F_wc_x", "F_wc_y", "F_wc_z", "M_wc_x", "M_wc_y", "M_wc_z", "s_rack",
];

/// The chassis-motion columns a maneuver file may carry after `s_rack`
/// (chassis axes: specific force of the origin [m/s2], angular velocity
/// [rad/s] and acceleration [rad/s2] of the body): the corner FMUs' input
/// names, so fmpy feeds such a file to an FMU as it is.
pub const CHASSIS_MOTION_HEADER: [&str; 9] = [
    "f_ch_x", "f_ch_y", "f_ch_z", "w_ch_x", "w_ch_y", "w_ch_z", "dw_ch_x", "dw_ch_y", "dw_ch_z",
];

/// Write a maneuver file (`<path>`, [`MANEUVER_HEADER`]): time, the six hub
/// loads in frame C and the rack command, as both load generators do;
/// with `chassis`, its nine columns follow ([`CHASSIS_MOTION_HEADER`]).
/// Without it the file is the same, byte for byte, as before the chassis
/// columns existed (trained weights record hashes of these files).
pub fn write_maneuver(
    path: &Path,
    time: &[f64],
    hub: &[Vec<f64>; 6],
    s_rack: &[f64],
    chassis: Option<&[Vec<f64>; 9]>,
) -> Result<(), DataError> {
    let (chassis_header, chassis): (&[&str], &[Vec<f64>]) = match chassis {
        Some(c) => (&CHASSIS_MOTION_HEADER, c),
        None => (&[], &[]),
    };
    let header: Vec<&str> = MANEUVER_HEADER
        .iter()
        .chain(chassis_header)
        .copied()
        .collect();
    let columns: Vec<&[f64]> = std::iter::once(time)
        .chain(hub.iter().map(Vec::as_slice))
        .chain(std::iter::once(s_rack))
        .chain(chassis.iter().map(Vec::as_slice))
        .collect();
    write_csv(path, &header, &columns)
}

/// A maneuver file read back by [`read_maneuver`].
#[derive(Debug, Clone, PartialEq)]
pub struct ManeuverFile {
    /// time, hub loads and rack under [`MANEUVER_HEADER`], as
    /// [`read_csv`] with that header gives them
    pub table: Table,
    /// the [`CHASSIS_MOTION_HEADER`] columns, if the file has them
    pub chassis: Option<[Vec<f64>; 9]>,
}

/// Read a maneuver file with the header [`MANEUVER_HEADER`], or that header
/// followed by [`CHASSIS_MOTION_HEADER`]; any other header is refused
/// naming the file and line 1, and cells as [`read_csv`] does.
pub fn read_maneuver(path: &Path) -> Result<ManeuverFile, DataError> {
    let with_chassis: Vec<&str> = MANEUVER_HEADER
        .iter()
        .chain(&CHASSIS_MOTION_HEADER)
        .copied()
        .collect();
    let mut table = read(path, &[&MANEUVER_HEADER, &with_chassis])?;
    let chassis = (table.columns.len() > MANEUVER_HEADER.len()).then(|| {
        table.header.truncate(MANEUVER_HEADER.len());
        let rest = table.columns.split_off(MANEUVER_HEADER.len());
        <[Vec<f64>; 9]>::try_from(rest).expect("the header check leaves nine chassis columns")
    });
    Ok(ManeuverFile { table, chassis })
}

/// The first non-finite value of a maneuver's hub loads and rack command,
/// as (row, channel name of [`MANEUVER_HEADER`]): what a generator refuses
/// to write.
pub fn first_non_finite(hub: &[Vec<f64>; 6], s_rack: &[f64]) -> Option<(usize, &'static str)> {
    let channels = hub.iter().map(Vec::as_slice).chain(std::iter::once(s_rack));
    channels.enumerate().find_map(|(c, column)| {
        column
            .iter()
            .position(|v| !v.is_finite())
            .map(|i| (i, MANEUVER_HEADER[c + 1]))
    })
}

/// The first non-finite value of a chassis motion (the columns of
/// [`CHASSIS_MOTION_HEADER`]), as (row, channel name): what a generator
/// refuses to write next to the hub loads.
pub fn first_non_finite_chassis(chassis: &[Vec<f64>; 9]) -> Option<(usize, &'static str)> {
    chassis
        .iter()
        .zip(CHASSIS_MOTION_HEADER)
        .find_map(|(column, channel)| {
            column
                .iter()
                .position(|v| !v.is_finite())
                .map(|i| (i, channel))
        })
}

/// Sample time of every data file [s].
pub const SAMPLE_TIME: f64 = 1e-3;

/// A read or write failure, with where it happened.
#[derive(Debug, thiserror::Error)]
pub enum DataError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}:1: header is `{found}`, expected `{expected}`")]
    Header {
        path: PathBuf,
        found: String,
        expected: String,
    },
    #[error("{path}:{line}: column {column} (`{name}`): {fault}")]
    Cell {
        path: PathBuf,
        line: usize,
        column: usize,
        name: String,
        fault: String,
    },
    #[error("{path}:{line}: {fault}")]
    Row {
        path: PathBuf,
        line: usize,
        fault: String,
    },
    #[error("{path}: no data rows")]
    Empty { path: PathBuf },
}

/// A table of equally long columns, column-major.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub header: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

impl Table {
    /// Number of rows.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The column called `name`, if present.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.header
            .iter()
            .position(|h| h == name)
            .map(|i| self.columns[i].as_slice())
    }
}

/// Read a CSV whose header must equal `expected` exactly. If the first
/// column is `time`, it must start at 0 and advance by [`SAMPLE_TIME`]
/// (within 1e-9 s) on every row. Every cell must be a finite number.
pub fn read_csv(path: &Path, expected: &[&str]) -> Result<Table, DataError> {
    read(path, &[expected])
}

/// [`read_csv`] for any header (e.g. a targets file whose columns are
/// picked by name); the same number and `time` checks apply.
pub fn read_csv_any(path: &Path) -> Result<Table, DataError> {
    read(path, &[])
}

/// The reader behind [`read_csv`], [`read_csv_any`] and [`read_maneuver`]:
/// the header must be one of `accepted` (any header if that is empty).
fn read(path: &Path, accepted: &[&[&str]]) -> Result<Table, DataError> {
    let io = |source| DataError::Io {
        path: path.to_path_buf(),
        source,
    };
    let file = std::fs::File::open(path).map_err(io)?;
    let mut lines = BufReader::new(file).lines();
    let header_line = match lines.next() {
        Some(l) => l.map_err(io)?,
        None => {
            return Err(DataError::Empty {
                path: path.to_path_buf(),
            })
        }
    };
    let header: Vec<String> = header_line
        .trim_end_matches('\r')
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    if !accepted.is_empty() && !accepted.iter().any(|a| header == *a) {
        let expected: Vec<String> = accepted.iter().map(|a| a.join(",")).collect();
        return Err(DataError::Header {
            path: path.to_path_buf(),
            found: header.join(","),
            // inside the message's backticks: `a` or `b`
            expected: expected.join("` or `"),
        });
    }
    let timed = header.first().map(String::as_str) == Some("time");
    let mut columns: Vec<Vec<f64>> = vec![Vec::new(); header.len()];
    for (index, line) in lines.enumerate() {
        let line_no = index + 2;
        let line = line.map_err(io)?;
        let line = line.trim_end_matches('\r');
        if line.trim().is_empty() {
            continue;
        }
        let mut count = 0;
        for (c, cell) in line.split(',').enumerate() {
            count = c + 1;
            if c >= header.len() {
                break;
            }
            let value: f64 = cell.trim().parse().map_err(|_| DataError::Cell {
                path: path.to_path_buf(),
                line: line_no,
                column: c + 1,
                name: header[c].clone(),
                fault: format!("`{}` is not a number", cell.trim()),
            })?;
            if !value.is_finite() {
                return Err(DataError::Cell {
                    path: path.to_path_buf(),
                    line: line_no,
                    column: c + 1,
                    name: header[c].clone(),
                    fault: format!("{value} is not finite"),
                });
            }
            columns[c].push(value);
        }
        if count != header.len() {
            return Err(DataError::Row {
                path: path.to_path_buf(),
                line: line_no,
                fault: format!("{count} fields, expected {}", header.len()),
            });
        }
        if timed {
            let row = columns[0].len() - 1;
            let t = columns[0][row];
            let want = row as f64 * SAMPLE_TIME;
            if (t - want).abs() > 1e-9 {
                return Err(DataError::Cell {
                    path: path.to_path_buf(),
                    line: line_no,
                    column: 1,
                    name: "time".into(),
                    fault: format!(
                        "time {t} breaks the uniform {SAMPLE_TIME} s grid (expected {want})"
                    ),
                });
            }
        }
    }
    if columns[0].is_empty() {
        return Err(DataError::Empty {
            path: path.to_path_buf(),
        });
    }
    Ok(Table { header, columns })
}

/// Write equally long columns under `header`, numbers in shortest
/// round-trip form. Creates parent directories.
pub fn write_csv(path: &Path, header: &[&str], columns: &[&[f64]]) -> Result<(), DataError> {
    let io = |source| DataError::Io {
        path: path.to_path_buf(),
        source,
    };
    assert_eq!(header.len(), columns.len(), "one header name per column");
    let rows = columns.first().map_or(0, |c| c.len());
    assert!(
        columns.iter().all(|c| c.len() == rows),
        "columns of equal length"
    );
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    let mut out = BufWriter::new(std::fs::File::create(path).map_err(io)?);
    writeln!(out, "{}", header.join(",")).map_err(io)?;
    let mut line = String::with_capacity(32 * header.len());
    for r in 0..rows {
        line.clear();
        for (c, col) in columns.iter().enumerate() {
            if c > 0 {
                line.push(',');
            }
            write_number(&mut line, col[r]);
        }
        line.push('\n');
        out.write_all(line.as_bytes()).map_err(io)?;
    }
    out.flush().map_err(io)
}

/// [`write_csv`] of a whole [`Table`] (e.g. one from `crate::import`).
pub fn write_table(path: &Path, table: &Table) -> Result<(), DataError> {
    let header: Vec<&str> = table.header.iter().map(String::as_str).collect();
    let columns: Vec<&[f64]> = table.columns.iter().map(Vec::as_slice).collect();
    write_csv(path, &header, &columns)
}

/// Shortest round-trip form: positional for ordinary magnitudes, scientific
/// for very small or large ones (`1.6889e-16`, not 16 zeros and digits).
fn write_number(line: &mut String, x: f64) {
    let a = x.abs();
    let result = if a == 0.0 || (1e-4..1e15).contains(&a) {
        write!(line, "{x}")
    } else {
        write!(line, "{x:e}")
    };
    result.expect("writing to a String cannot fail");
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("wishbone-data-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir.join(name)
    }

    #[test]
    fn round_trip_preserves_bits() {
        let p = tmp("rt.csv");
        let t: Vec<f64> = (0..5).map(|i| i as f64 * SAMPLE_TIME).collect();
        let x = vec![0.1, -1e-300, 123456.789, 1.0 / 3.0, 7.0];
        let t = [t.clone(), vec![0.005, 0.006]].concat();
        let x = [x, vec![1.6889e-16, -2.5e17]].concat();
        write_csv(&p, &["time", "x"], &[&t, &x]).unwrap();
        let back = read_csv(&p, &["time", "x"]).unwrap();
        assert_eq!(back.column("x").unwrap(), x.as_slice());
        assert_eq!(back.len(), 7);
    }

    #[test]
    fn errors_name_file_line_and_column() {
        let p = tmp("bad.csv");
        std::fs::write(&p, "time,x\n0,1\n0.001,abc\n").unwrap();
        let e = read_csv(&p, &["time", "x"]).unwrap_err().to_string();
        assert!(e.contains("bad.csv:3: column 2 (`x`)"), "{e}");

        std::fs::write(&p, "time,y\n0,1\n").unwrap();
        let e = read_csv(&p, &["time", "x"]).unwrap_err().to_string();
        assert!(e.contains(":1: header"), "{e}");

        std::fs::write(&p, "time,x\n0,1\n0.002,1\n").unwrap();
        let e = read_csv(&p, &["time", "x"]).unwrap_err().to_string();
        assert!(e.contains(":3: column 1 (`time`)"), "{e}");

        std::fs::write(&p, "time,x\n0,1,2\n").unwrap();
        let e = read_csv(&p, &["time", "x"]).unwrap_err().to_string();
        assert!(e.contains(":2: 3 fields"), "{e}");
    }

    #[test]
    fn maneuver_reader_takes_either_header_and_names_faults_in_chassis_columns() {
        let p = tmp("chassis.csv");
        let t = [0.0, SAMPLE_TIME];
        let hub: [Vec<f64>; 6] = std::array::from_fn(|c| vec![c as f64, 0.5]);
        let chassis: [Vec<f64>; 9] = std::array::from_fn(|c| vec![-(c as f64), 1e-7]);
        write_maneuver(&p, &t, &hub, &[0.0, 1e-3], Some(&chassis)).unwrap();
        let back = read_maneuver(&p).unwrap();
        assert_eq!(back.table.header, MANEUVER_HEADER);
        assert_eq!(back.table.column("F_wc_z").unwrap(), [2.0, 0.5]);
        assert_eq!(back.chassis, Some(chassis));

        // A misspelt, a missing and a surplus chassis column: refused at
        // line 1, naming both headers it would take.
        let text = std::fs::read_to_string(&p).unwrap();
        let rows = &text[text.find('\n').unwrap()..];
        let good = MANEUVER_HEADER.join(",") + "," + &CHASSIS_MOTION_HEADER.join(",");
        for header in [
            good.replace("dw_ch_y", "dw_ch_Y"),
            good.replace(",dw_ch_z", ""),
            good.clone() + ",extra",
        ] {
            std::fs::write(&p, header.clone() + rows).unwrap();
            let e = read_maneuver(&p).unwrap_err().to_string();
            assert!(
                e.contains("chassis.csv:1: header") && e.contains(&format!("`{good}`")),
                "{e}"
            );
        }

        std::fs::write(
            &p,
            good.clone() + rows.replacen("1e-7\n", "x\n", 1).as_str(),
        )
        .unwrap();
        let e = read_maneuver(&p).unwrap_err().to_string();
        assert!(e.contains("chassis.csv:3: column 17 (`dw_ch_z`)"), "{e}");
    }
}
