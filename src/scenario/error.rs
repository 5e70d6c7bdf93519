//! Scenario errors that name the key and the line.

use toml::de::{DeTable, DeValue};

/// Everything that can be wrong with a scenario.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// Syntax error, unknown key or wrong type (from the TOML parser).
    #[error("{origin}:{line}: {key}{message}")]
    Parse {
        /// File or scenario name.
        origin: String,
        /// 1-based line.
        line: usize,
        /// `key `name`: ` prefix when the key could be identified, else empty.
        key: String,
        /// Parser message.
        message: String,
    },
    /// A value that parses but is impossible (l0 ≤ 0, empty fluid, ...).
    #[error("{origin}:{line}: key `{key}`: {message}")]
    Invalid {
        /// File or scenario name.
        origin: String,
        /// 1-based line (of the key, or of its table when the key is missing).
        line: usize,
        /// Dotted key path, e.g. `numerics.l0` or `geometry[1].radius`.
        key: String,
        /// What is wrong.
        message: String,
    },
    /// A `--set key=value` that cannot be applied.
    #[error("--set {setting}: {message}")]
    Override {
        /// The override as given.
        setting: String,
        /// What is wrong.
        message: String,
    },
    /// Unknown built-in scenario name and no such file.
    #[error("no built-in scenario or file named `{0}` (see `nureru scenarios`)")]
    NotFound(String),
    /// File could not be read.
    #[error("cannot read scenario file {path}: {source}")]
    Read {
        /// The path.
        path: String,
        /// OS error.
        source: std::io::Error,
    },
}

impl ScenarioError {
    /// The offending key, when known.
    pub fn key(&self) -> Option<&str> {
        match self {
            ScenarioError::Invalid { key, .. } => Some(key),
            ScenarioError::Parse { key, .. } if !key.is_empty() => Some(
                key.trim_start_matches("key `")
                    .trim_end_matches(": ")
                    .trim_end_matches('`'),
            ),
            _ => None,
        }
    }
    /// The 1-based line, when known.
    pub fn line(&self) -> Option<usize> {
        match self {
            ScenarioError::Parse { line, .. } | ScenarioError::Invalid { line, .. } => Some(*line),
            _ => None,
        }
    }
}

/// 1-based line of a byte offset.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// Dotted key at a line: the last `[table]` header above it plus the key left of `=`.
fn key_at_line(text: &str, line: usize) -> Option<String> {
    let lines: Vec<&str> = text.lines().collect();
    let this = lines.get(line.checked_sub(1)?)?;
    let local = this.split('=').next()?.trim();
    let mut table = String::new();
    for l in lines[..line - 1].iter().rev() {
        let t = l.trim();
        if t.starts_with('[') {
            table = t.trim_matches(|c| c == '[' || c == ']').trim().to_string();
            break;
        }
    }
    if this.contains('=') && !local.is_empty() && !local.starts_with('[') {
        Some(if table.is_empty() {
            local.to_string()
        } else {
            format!("{table}.{local}")
        })
    } else if !table.is_empty() {
        Some(table)
    } else {
        None
    }
}

/// Turn a TOML parser error into one that names line and key.
pub fn from_toml(e: toml::de::Error, text: &str, origin: &str) -> ScenarioError {
    let line = e.span().map(|s| line_of(text, s.start)).unwrap_or(1);
    let message = e.message().trim().to_string();
    let key = if message.contains("unknown field") || message.contains("missing field") {
        match key_at_line(text, line) {
            Some(k) if message.contains("unknown field") => format!("key `{k}`: "),
            Some(k) => format!("in `{k}`: "),
            None => String::new(),
        }
    } else {
        key_at_line(text, line)
            .map(|k| format!("key `{k}`: "))
            .unwrap_or_default()
    };
    ScenarioError::Parse {
        origin: origin.to_string(),
        line,
        key,
        message,
    }
}

/// Split `geometry[2].radius` into path segments.
enum Seg<'a> {
    Key(&'a str),
    Index(usize),
}

fn segments(key: &str) -> Vec<Seg<'_>> {
    let mut out = Vec::new();
    for part in key.split('.') {
        let (name, rest) = part.split_once('[').unwrap_or((part, ""));
        if !name.is_empty() {
            out.push(Seg::Key(name));
        }
        for idx in rest.split('[') {
            if let Ok(i) = idx.trim_end_matches(']').parse() {
                out.push(Seg::Index(i));
            }
        }
    }
    out
}

/// Line of the deepest existing element along a dotted key path.
pub fn line_of_key(text: &str, key: &str) -> usize {
    let Ok(doc) = DeTable::parse(text) else {
        return 1;
    };
    let mut span = doc.span();
    let root = doc.into_inner();
    let mut cur: Option<DeValue> = Some(DeValue::Table(root));
    for seg in segments(key) {
        let next = match (&cur, seg) {
            (Some(v), Seg::Key(k)) => v.get(k).map(|s| (s.span(), s.get_ref().clone())),
            (Some(v), Seg::Index(i)) => v.get(i).map(|s| (s.span(), s.get_ref().clone())),
            _ => None,
        };
        match next {
            Some((s, v)) => {
                span = s;
                cur = Some(v);
            }
            None => break,
        }
    }
    line_of(text, span.start)
}

/// A validation error at a dotted key.
pub fn at_key(text: &str, origin: &str, key: &str, message: String) -> ScenarioError {
    ScenarioError::Invalid {
        origin: origin.to_string(),
        line: line_of_key(text, key),
        key: key.to_string(),
        message,
    }
}

/// Apply one `--set a.b.c=value` to a TOML table (value parsed as TOML, else as a string).
pub fn apply_override(table: &mut toml::Table, setting: &str) -> Result<(), ScenarioError> {
    let err = |m: &str| ScenarioError::Override {
        setting: setting.to_string(),
        message: m.to_string(),
    };
    let (key, raw) = setting
        .split_once('=')
        .ok_or_else(|| err("expected key=value"))?;
    let key = key.trim();
    let raw = raw.trim();
    let value: toml::Value = match toml::from_str::<toml::Table>(&format!("v = {raw}")) {
        Ok(mut t) => t.remove("v").ok_or_else(|| err("empty value"))?,
        Err(_) => toml::Value::String(raw.to_string()),
    };
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(err("empty key segment"));
    }
    let mut cur = table;
    for p in &parts[..parts.len() - 1] {
        let entry = cur
            .entry(p.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        cur = entry
            .as_table_mut()
            .ok_or_else(|| err(&format!("`{p}` is not a table")))?;
    }
    cur.insert(parts[parts.len() - 1].to_string(), value);
    Ok(())
}
