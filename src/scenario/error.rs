//! Scenario errors that name the key and the line.

use toml::de::{DeTable, DeValue};

/// Everything that can be wrong with a scenario.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// Syntax error, unknown key or wrong type (from the TOML parser).
    #[error("{origin}:{line}: {}{message}", key_prefix(.key.as_deref(), .message))]
    Parse {
        /// File or scenario name.
        origin: String,
        /// 1-based line.
        line: usize,
        /// Dotted key path (e.g. `numerics.l0`, `geometry[1].count`, or the table of a
        /// missing key), when it could be identified.
        key: Option<String>,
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
    /// The scenario argument names something that is not a regular file.
    #[error("`{path}` is {what}, not a scenario file (give a built-in name or a TOML file)")]
    NotAFile {
        /// The argument.
        path: String,
        /// What it is: "a directory", "not a regular file", ...
        what: &'static str,
    },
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
            ScenarioError::Parse { key, .. } => key.as_deref(),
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

/// The `key `x`: ` / `in `x`: ` decoration of a parse error (empty without a key): a
/// missing field is reported *in* its table, anything else *at* its key.
fn key_prefix(key: Option<&str>, message: &str) -> String {
    match key {
        None => String::new(),
        Some(k) if message.contains("missing field") && !message.contains("unknown field") => {
            format!("in `{k}`: ")
        }
        Some(k) => format!("key `{k}`: "),
    }
}

/// 1-based line of a byte offset.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The name of a `[table]` or `[[array]]` header line, None for any other line (including
/// lines of a multi-line array such as `  [1, 2],`).
fn header_name(line: &str) -> Option<String> {
    let mut t = line.trim();
    if !t.contains(['"', '\'']) {
        t = t.split('#').next().unwrap_or("").trim();
    }
    let inner = t.strip_prefix('[')?.strip_suffix(']')?;
    let inner = inner
        .strip_prefix('[')
        .and_then(|i| i.strip_suffix(']'))
        .unwrap_or(inner)
        .trim();
    let key_like = inner
        .chars()
        .all(|c| c.is_alphanumeric() || matches!(c, '_' | '-' | '.' | ' ' | '"' | '\''));
    (!inner.is_empty() && key_like && inner.parse::<f64>().is_err()).then(|| inner.to_string())
}

/// Dotted key at a line: the line's own name if it is a `[table]` header, else the last
/// `[table]` header above it plus the key left of `=`.
fn key_at_line(text: &str, line: usize) -> Option<String> {
    let lines: Vec<&str> = text.lines().collect();
    let this = lines.get(line.checked_sub(1)?)?;
    if let Some(own) = header_name(this) {
        return Some(own);
    }
    let local = this.split('=').next()?.trim();
    let table = lines[..line - 1]
        .iter()
        .rev()
        .find_map(|l| header_name(l))
        .unwrap_or_default();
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

/// Smallest byte range holding a value and everything inside it (keys and values of its
/// tables, elements of its arrays). An array of tables' own span is only its first header.
fn extent(v: &toml::Spanned<DeValue<'_>>) -> std::ops::Range<usize> {
    let join = |a: std::ops::Range<usize>, b: std::ops::Range<usize>| {
        a.start.min(b.start)..a.end.max(b.end)
    };
    let mut r = v.span();
    match v.get_ref() {
        DeValue::Table(t) => {
            for (k, x) in t.iter() {
                r = join(r, k.span());
                r = join(r, extent(x));
            }
        }
        DeValue::Array(a) => {
            for x in a.iter() {
                r = join(r, extent(x));
            }
        }
        _ => {}
    }
    r
}

/// Does byte `offset` of `text` lie on or inside the top-level value `name`?
fn in_top_level(text: &str, offset: usize, name: &str) -> bool {
    let Ok(doc) = DeTable::parse(text) else {
        return false;
    };
    DeValue::Table(doc.into_inner())
        .get(name)
        .is_some_and(|g| extent(g).contains(&offset))
}

/// The message of deserializing `v` as a `T` on its own (None if it is valid).
fn element_error<T: serde::de::DeserializeOwned>(v: &toml::Value) -> Option<String> {
    v.clone()
        .try_into::<T>()
        .err()
        .map(|e| e.message().trim().to_string())
}

/// Path (below the element) of the key that makes element `el`, read as a `T` whose
/// variants are told apart by the key `tag`, fail with `message`, descending into tables:
/// the key whose removal removes or changes the error.
/// Serde reports wrong types and unknown keys while it reads the entries, before it looks
/// for missing ones, so removing the faulty key turns its error into another one (often
/// "missing field" for that key) while removing any other key leaves it as it is. For a
/// missing field, removing another required key only reports *that* key missing first, so
/// such a change does not count. The tag is tried last, since without it every
/// element fails. An empty path means the element as a whole (e.g. a missing field).
fn culprit<T: serde::de::DeserializeOwned>(
    el: &toml::Value,
    message: &str,
    tag: &str,
) -> Vec<String> {
    fn table_at<'a>(v: &'a mut toml::Value, path: &[String]) -> Option<&'a mut toml::Table> {
        path.iter()
            .try_fold(v, |v, k| v.as_table_mut()?.get_mut(k))?
            .as_table_mut()
    }
    let missing = message.starts_with("missing field");
    let explains = |k: &str, trial: Option<String>| match trial {
        None => true,
        Some(m) => m != message && !(missing && m == format!("missing field `{k}`")),
    };
    let mut path: Vec<String> = Vec::new();
    loop {
        let mut probe = el.clone();
        let Some(table) = table_at(&mut probe, &path) else {
            break;
        };
        let mut keys: Vec<String> = table.keys().cloned().collect();
        if path.is_empty() {
            keys.sort_by_key(|k| k == tag);
        }
        let found = keys.into_iter().find(|k| {
            let mut trial = el.clone();
            if let Some(t) = table_at(&mut trial, &path) {
                t.remove(k);
            }
            explains(k, element_error::<T>(&trial))
        });
        match found {
            Some(k) => path.push(k),
            None => break,
        }
    }
    path
}

/// Dotted key (`geometry[i]` or `geometry[i].field...`) of the first `[[geometry]]` element
/// that does not deserialize on its own. The parser cannot point inside the elements of the
/// internally tagged [`crate::scenario::Geometry`] enum, so each is tried separately.
fn geometry_key(text: &str) -> Option<String> {
    let doc: toml::Table = toml::from_str(text).ok()?;
    let items = doc.get("geometry")?.as_array()?;
    items.iter().enumerate().find_map(|(i, el)| {
        let message = element_error::<crate::scenario::Geometry>(el)?;
        let mut key = format!("geometry[{i}]");
        for k in culprit::<crate::scenario::Geometry>(el, &message, "type") {
            key.push('.');
            key.push_str(&k);
        }
        Some(key)
    })
}

/// Dotted key (`wetting.field`, or `wetting` itself) of what makes the `[wetting]` table
/// fail on its own: like the geometry, the table is read through the internally tagged
/// [`crate::scenario::WettingModel`], inside which the parser cannot point.
fn wetting_key(text: &str) -> Option<String> {
    let doc: toml::Table = toml::from_str(text).ok()?;
    let table = doc.get("wetting")?;
    let message = element_error::<crate::scenario::WettingSpec>(table)?;
    let mut key = "wetting".to_string();
    for k in culprit::<crate::scenario::WettingSpec>(table, &message, "model") {
        key.push('.');
        key.push_str(&k);
    }
    Some(key)
}

/// An unknown `[wetting]` key that another model reads: the message says which, so that a
/// key left over from a model switch reads as such and not as a typo.
fn wetting_hint(key: &str, message: &str) -> String {
    let Some(k) = key.strip_prefix("wetting.") else {
        return message.to_string();
    };
    let readers = crate::scenario::WettingModel::readers_of(k);
    if !message.starts_with("unknown field") || readers.is_empty() {
        return message.to_string();
    }
    let names: Vec<String> = readers.iter().map(|r| format!("`{r}`")).collect();
    format!(
        "{message}: `{k}` is a key of the {} model, which `model` does not select",
        names.join(" and ")
    )
}

/// Turn a TOML parser error into one that names line and key.
pub fn from_toml(e: toml::de::Error, text: &str, origin: &str) -> ScenarioError {
    let message = e.message().trim().to_string();
    // A missing top-level key or table has the empty span 0..0: it belongs to no line's key.
    if message.starts_with("missing field") && e.span() == Some(0..0) {
        return ScenarioError::Parse {
            origin: origin.to_string(),
            line: 1,
            key: None,
            message: format!("{message} at the top level of the scenario"),
        };
    }
    let start = e.span().map(|s| s.start);
    if let Some(key) = start
        .filter(|&s| in_top_level(text, s, "wetting"))
        .and_then(|_| wetting_key(text))
    {
        return ScenarioError::Parse {
            origin: origin.to_string(),
            line: line_of_key(text, &key),
            message: wetting_hint(&key, &message),
            key: Some(key),
        };
    }
    if let Some(key) = start
        .filter(|&s| in_top_level(text, s, "geometry"))
        .and_then(|_| geometry_key(text))
    {
        return ScenarioError::Parse {
            origin: origin.to_string(),
            line: line_of_key(text, &key),
            key: Some(key),
            message,
        };
    }
    let line = start.map(|s| line_of(text, s)).unwrap_or(1);
    ScenarioError::Parse {
        origin: origin.to_string(),
        line,
        key: key_at_line(text, line),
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
        // More than `v` in the table: the value went on with more TOML (a newline and
        // further keys), which would otherwise be dropped silently.
        Ok(t) if t.len() > 1 => {
            return Err(err(
                "the value must be one TOML value; it holds more TOML after it (a newline?)",
            ));
        }
        Ok(mut t) => t.remove("v").ok_or_else(|| err("empty value"))?,
        Err(_) if raw.contains(['\n', '\r']) => {
            return Err(err("the value must be one TOML value on one line"));
        }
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
