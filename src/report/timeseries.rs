//! Reading chosen columns of a run's `timeseries.csv`, streamed line by line so that a two-hour
//! run at 10 Hz with a few hundred channels costs only the columns the report draws. The file is
//! the run folder's own format: a header of channel names, then rows of plain numbers; a last
//! line without its newline (a run killed while writing) is dropped, any other short, long or
//! non-numeric row is an error naming the file and line.

use std::io::BufRead;
use std::path::Path;

use anyhow::{Context, Result, bail};

/// The columns read, in the order asked for.
#[derive(Clone, Debug, Default)]
pub struct Columns {
    /// Channel names.
    pub names: Vec<String>,
    /// One vector of values per name, all of the same length.
    pub values: Vec<Vec<f64>>,
}

impl Columns {
    /// The values of a channel, when read.
    pub fn get(&self, name: &str) -> Option<&[f64]> {
        self.names.iter().position(|n| n == name).map(|i| self.values[i].as_slice())
    }
}

fn open(path: &Path) -> Result<std::io::BufReader<std::fs::File>> {
    crate::files::check_regular(path)?;
    let f = std::fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
    Ok(std::io::BufReader::new(f))
}

fn header_of(path: &Path, line: &str) -> Result<Vec<String>> {
    let names: Vec<String> = line.trim_end_matches(['\n', '\r']).split(',').map(|s| s.trim().to_string()).collect();
    if names.first().map(String::as_str) != Some("t_s") || names.iter().any(String::is_empty) {
        bail!("{}:1: not a tugsim time series (the header must start with t_s and name every column)", path.display());
    }
    Ok(names)
}

/// The channel names of the header row.
pub fn read_header(path: &Path) -> Result<Vec<String>> {
    let mut line = String::new();
    open(path)?.read_line(&mut line).with_context(|| format!("cannot read {}", path.display()))?;
    header_of(path, &line)
}

/// Reads the columns `wanted` (each must be in the header).
pub fn read_columns(path: &Path, wanted: &[String]) -> Result<Columns> {
    let mut reader = open(path)?;
    let mut line = String::new();
    reader.read_line(&mut line).with_context(|| format!("cannot read {}", path.display()))?;
    let header = header_of(path, &line)?;
    let index: Vec<usize> = wanted
        .iter()
        .map(|w| header.iter().position(|h| h == w).with_context(|| format!("{}: no column {w}", path.display())))
        .collect::<Result<_>>()?;
    let mut values: Vec<Vec<f64>> = vec![Vec::new(); wanted.len()];
    let mut number = 1usize;
    loop {
        line.clear();
        let n = reader.read_line(&mut line).with_context(|| format!("cannot read {}", path.display()))?;
        if n == 0 || !line.ends_with('\n') {
            break; // the end, or a last line cut by a kill
        }
        number += 1;
        let text = line.trim_end_matches(['\n', '\r']);
        if text.is_empty() {
            continue;
        }
        let row: Vec<&str> = text.split(',').collect();
        if row.len() != header.len() {
            bail!("{}:{number}: {} fields, the header has {}", path.display(), row.len(), header.len());
        }
        for (column, &i) in values.iter_mut().zip(&index) {
            let field = row[i].trim();
            let v: f64 = field.parse().with_context(|| format!("{}:{number}: {} is not a number: {field:?}", path.display(), header[i]))?;
            column.push(v);
        }
    }
    Ok(Columns { names: wanted.to_vec(), values })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]
    use super::*;

    fn file(name: &str, text: &str) -> std::path::PathBuf {
        let dir = std::env::temp_dir().join(format!("tugsim-report-ts-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn reads_chosen_columns_and_drops_a_cut_last_line() {
        let p = file("a.csv", "t_s,a_x_m,b\n0,1,2\n1,NaN,4\n2,5");
        let c = read_columns(&p, &["b".into(), "t_s".into()]).unwrap();
        assert_eq!(c.get("b").unwrap(), &[2.0, 4.0]);
        assert_eq!(c.get("t_s").unwrap(), &[0.0, 1.0]);
        assert_eq!(read_header(&p).unwrap(), vec!["t_s", "a_x_m", "b"]);
        assert!(read_columns(&p, &["zz".into()]).is_err());
    }

    #[test]
    fn malformed_rows_name_the_file_and_line() {
        let p = file("b.csv", "t_s,a\n0,1\n1\n");
        let e = format!("{:#}", read_columns(&p, &["a".into()]).unwrap_err());
        assert!(e.contains("b.csv:3: 1 fields, the header has 2"), "{e}");
        let p = file("c.csv", "t_s,a\n0,x\n");
        let e = format!("{:#}", read_columns(&p, &["a".into()]).unwrap_err());
        assert!(e.contains("c.csv:2: a is not a number"), "{e}");
        let p = file("d.csv", "time,a\n");
        assert!(read_header(&p).is_err());
    }
}
