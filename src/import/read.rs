//! Reading one of the user's CSV files through its [`FileMap`]: columns
//! found by header name (any order, other columns ignored), every value
//! converted to SI, and every fault reported with its file, line and
//! column.

use std::path::{Path, PathBuf};

use super::map::FileMap;
use super::ImportError;

/// The mapped columns of one file, in SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct Samples {
    pub path: PathBuf,
    /// The user's name of the time column, for error messages.
    pub time_name: String,
    /// [s] as in the file (not yet re-based to 0).
    pub time: Vec<f64>,
    /// The 1-based file line of each row.
    pub lines: Vec<usize>,
    /// Our column names, in the order asked for.
    pub names: Vec<String>,
    pub columns: Vec<Vec<f64>>,
}

/// Read `path`, taking our columns `ours` (each must be in `map.columns`)
/// and the time column.
pub fn read(path: &Path, map: &FileMap, ours: &[&str]) -> Result<Samples, ImportError> {
    let bytes = std::fs::read(path).map_err(|source| ImportError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let structure = |line: usize, fault: String| ImportError::Structure {
        path: path.to_path_buf(),
        line,
        fault,
    };
    // Start the CSV reader at the header line; `skipped` turns its line
    // numbers back into the file's.
    let skipped = map.header_line - 1;
    let start = line_start(&bytes, skipped).ok_or_else(|| {
        structure(
            map.header_line,
            "the file ends before its header line".into(),
        )
    })?;
    let header_text = String::from_utf8_lossy(first_line(&bytes[start..]));
    let delimiter = map.delimiter_for(&header_text).ok_or_else(|| {
        structure(
            map.header_line,
            "no `,`, `;` or tab in the header line".into(),
        )
    })?;
    if map.decimal == ',' && delimiter == b',' {
        return Err(structure(
            map.header_line,
            "a decimal comma needs `;` or tab between fields".into(),
        ));
    }
    let mut reader = csv::ReaderBuilder::new()
        .delimiter(delimiter)
        .trim(csv::Trim::All)
        .flexible(true)
        .from_reader(&bytes[start..]);
    // With byte records and flexible rows, what is left is a read error.
    let csv_fault = |e: csv::Error| {
        let line = e
            .position()
            .map_or(map.header_line, |p| p.line() as usize + skipped);
        structure(line, e.to_string())
    };
    // Bytes, not strings: a Latin-1 comment in a column the map does not
    // name must not stop the import; names and numbers are read as UTF-8.
    let header: Vec<String> = reader
        .byte_headers()
        .map_err(csv_fault)?
        .iter()
        .map(|h| String::from_utf8_lossy(h).into_owned())
        .collect();
    let find = |theirs: &str, ours: &str| -> Result<usize, ImportError> {
        let mut hits = header.iter().enumerate().filter(|(_, h)| *h == theirs);
        match (hits.next(), hits.next()) {
            (Some((i, _)), None) => Ok(i),
            (Some(_), Some(_)) => Err(structure(
                map.header_line,
                format!("column `{theirs}` (for `{ours}`) appears more than once"),
            )),
            (None, _) => Err(ImportError::MissingColumn {
                path: path.to_path_buf(),
                line: map.header_line,
                column: theirs.to_string(),
                ours: ours.to_string(),
                available: header.join(", "),
            }),
        }
    };
    // (field index, user's name, factor to SI) of time, then of `ours`.
    let mut wanted = vec![(
        find(&map.time.column, "time")?,
        map.time.column.clone(),
        map.time.unit.factor,
    )];
    for name in ours {
        let c = &map.columns[*name];
        wanted.push((
            find(&c.column, name)?,
            c.column.clone(),
            c.unit.factor * c.scale,
        ));
    }

    let mut values: Vec<Vec<f64>> = vec![Vec::new(); wanted.len()];
    let mut lines = Vec::new();
    for record in reader.byte_records() {
        let record = record.map_err(csv_fault)?;
        let line = record.position().map_or(0, |p| p.line() as usize) + skipped;
        if line < map.first_data_line() {
            continue;
        }
        // Checked here, not by the reader, so that rows between the header
        // and the data (a units row) may have any shape.
        if record.len() != header.len() {
            return Err(structure(
                line,
                format!("{} fields, the header has {}", record.len(), header.len()),
            ));
        }
        for ((field, name, factor), out) in wanted.iter().zip(&mut values) {
            let text = String::from_utf8_lossy(&record[*field]);
            let cell = |fault: String| ImportError::Cell {
                path: path.to_path_buf(),
                line,
                column: name.clone(),
                fault,
            };
            out.push(parse(&text, map.decimal, *factor).map_err(cell)?);
        }
        lines.push(line);
    }
    if lines.len() < 2 {
        return Err(structure(
            map.first_data_line(),
            format!("{} data rows: a time base needs at least 2", lines.len()),
        ));
    }
    let time = values.remove(0);
    Ok(Samples {
        path: path.to_path_buf(),
        time_name: map.time.column.clone(),
        time,
        lines,
        names: ours.iter().map(|s| s.to_string()).collect(),
        columns: values,
    })
}

/// One field as a finite number times `factor`.
fn parse(text: &str, decimal: char, factor: f64) -> Result<f64, String> {
    if text.is_empty() {
        return Err("empty".into());
    }
    let value: f64 = if decimal == ',' {
        text.replace(',', ".").parse()
    } else {
        text.parse()
    }
    .map_err(|_| format!("`{text}` is not a number"))?;
    if !value.is_finite() {
        return Err(format!("`{text}` is not finite"));
    }
    let si = value * factor;
    if !si.is_finite() {
        return Err(format!("`{text}` overflows when converted to SI"));
    }
    Ok(si)
}

/// Byte offset of the start of 0-based line `n`, if the file has it.
fn line_start(bytes: &[u8], n: usize) -> Option<usize> {
    let mut offset = 0;
    for _ in 0..n {
        offset += bytes[offset..].iter().position(|&b| b == b'\n')? + 1;
    }
    (offset < bytes.len()).then_some(offset)
}

/// The text up to the first line break.
fn first_line(bytes: &[u8]) -> &[u8] {
    let end = bytes
        .iter()
        .position(|&b| b == b'\n' || b == b'\r')
        .unwrap_or(bytes.len());
    &bytes[..end]
}
