//! Reading `series.csv`: a header of column names, then rows of numbers. Empty fields and
//! `NaN` stand for "not measured at this step" and read as NaN.

use super::PlotError;
use std::path::{Path, PathBuf};

/// A numeric CSV table, stored by column.
#[derive(Debug, Clone)]
pub struct SeriesTable {
    path: PathBuf,
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
}

impl SeriesTable {
    /// Read and check a CSV file.
    pub fn read(path: &Path) -> Result<Self, PlotError> {
        let text = std::fs::read_to_string(path).map_err(|source| PlotError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, path)
    }

    /// Parse CSV text; `path` is only used in error messages.
    pub fn parse(text: &str, path: &Path) -> Result<Self, PlotError> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
            .filter(|(_, l)| !l.trim().is_empty());
        let Some((_, header)) = lines.next() else {
            return Err(PlotError::Empty {
                path: path.to_path_buf(),
            });
        };
        let names: Vec<String> = header.split(',').map(|s| s.trim().to_string()).collect();
        for (i, n) in names.iter().enumerate() {
            if n.is_empty() {
                return Err(PlotError::BadHeader {
                    path: path.to_path_buf(),
                    message: format!("column {} has an empty name", i + 1),
                });
            }
            if names[..i].contains(n) {
                return Err(PlotError::BadHeader {
                    path: path.to_path_buf(),
                    message: format!("column `{n}` appears twice"),
                });
            }
        }
        let mut columns = vec![Vec::new(); names.len()];
        for (line, row) in lines {
            let fields: Vec<&str> = row.split(',').map(str::trim).collect();
            if fields.len() != names.len() {
                return Err(PlotError::BadRow {
                    path: path.to_path_buf(),
                    line,
                    expected: names.len(),
                    found: fields.len(),
                });
            }
            for (c, field) in fields.iter().enumerate() {
                let v = parse_field(field).ok_or_else(|| PlotError::BadValue {
                    path: path.to_path_buf(),
                    line,
                    column: names[c].clone(),
                    value: (*field).to_string(),
                })?;
                columns[c].push(v);
            }
        }
        Ok(Self {
            path: path.to_path_buf(),
            names,
            columns,
        })
    }

    /// Column names in file order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Number of data rows.
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, Vec::len)
    }

    /// True when there are no data rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// A column's values, if the column exists.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(&self.columns[i])
    }

    /// A column that must exist.
    pub fn require(&self, name: &str) -> Result<&[f64], PlotError> {
        self.column(name).ok_or_else(|| PlotError::MissingColumn {
            path: self.path.clone(),
            column: name.to_string(),
            header: self.names.join(","),
        })
    }

    /// `(x, y)` pairs of two columns (NaN kept, so gaps stay gaps), if `y` exists and has at
    /// least one finite value.
    pub fn pairs(&self, x: &[f64], y: &str) -> Option<Vec<(f64, f64)>> {
        let ys = self.column(y)?;
        if !ys.iter().any(|v| v.is_finite()) {
            return None;
        }
        Some(x.iter().copied().zip(ys.iter().copied()).collect())
    }
}

fn parse_field(s: &str) -> Option<f64> {
    if s.is_empty() || s.eq_ignore_ascii_case("nan") {
        return Some(f64::NAN);
    }
    s.parse::<f64>().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> &'static Path {
        Path::new("run/series.csv")
    }

    #[test]
    fn reads_columns_with_gaps() {
        let t = SeriesTable::parse("step,time_s,a\n0,0.0,\n1,0.5,NaN\n2,1.0,3.5\n", p()).unwrap();
        assert_eq!(t.len(), 3);
        assert_eq!(t.column("time_s").unwrap(), &[0.0, 0.5, 1.0]);
        let a = t.column("a").unwrap();
        assert!(a[0].is_nan() && a[1].is_nan());
        assert_eq!(a[2], 3.5);
        assert!(t.column("b").is_none());
    }

    #[test]
    fn errors_name_the_line_and_column() {
        let e = SeriesTable::parse("step,time_s,ke\n0,0,1\n1,0.1,x7\n", p()).unwrap_err();
        assert_eq!(
            e.to_string(),
            "run/series.csv:3: column `ke`: `x7` is not a number"
        );
        let e = SeriesTable::parse("step,time_s\n0,0,1\n", p()).unwrap_err();
        assert!(e.to_string().contains(":2: 3 fields, but the header has 2"));
        let e = SeriesTable::parse("step,step\n", p()).unwrap_err();
        assert!(e.to_string().contains("`step` appears twice"));
        let e = SeriesTable::parse("", p()).unwrap_err();
        assert!(e.to_string().contains("empty file"));
    }
}
