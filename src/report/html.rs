//! HTML building blocks for the report: escaping, tables, figures, the page shell and its
//! stylesheet. No JavaScript.

use base64::Engine;

/// Escape text for HTML element content and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// A two-column table of (label, value) text rows, escaped.
pub fn key_value_table(id: &str, rows: &[(String, String)]) -> String {
    let mut s = format!("<table class=\"kv\" id=\"{}\">\n", escape(id));
    for (k, v) in rows {
        s += &format!("<tr><th>{}</th><td>{}</td></tr>\n", escape(k), escape(v));
    }
    s + "</table>\n"
}

/// A table with a header row; every cell escaped. Cells that parse as numbers align right.
pub fn grid_table(id: &str, header: &[&str], rows: &[Vec<String>]) -> String {
    let mut s = format!("<table class=\"grid\" id=\"{}\">\n<tr>", escape(id));
    for h in header {
        s += &format!("<th>{}</th>", escape(h));
    }
    s += "</tr>\n";
    for r in rows {
        s += "<tr>";
        for c in r {
            let class = if c.trim().parse::<f64>().is_ok() {
                " class=\"n\""
            } else {
                ""
            };
            s += &format!("<td{class}>{}</td>", escape(c));
        }
        s += "</tr>\n";
    }
    s + "</table>\n"
}

/// A figure with a PNG inlined as a data URI; `alt` is the image's text alternative and
/// the caption below it unless `captioned` is false (plots carry their own title).
pub fn png_figure(png: &[u8], alt: &str, captioned: bool) -> String {
    let data = base64::engine::general_purpose::STANDARD.encode(png);
    let alt = escape(alt);
    let caption = if captioned {
        format!("<figcaption>{alt}</figcaption>")
    } else {
        String::new()
    };
    format!("<figure><img src=\"data:image/png;base64,{data}\" alt=\"{alt}\">{caption}</figure>\n")
}

/// A section with a heading and already-built HTML content.
pub fn section(id: &str, heading: &str, body: &str) -> String {
    format!(
        "<section id=\"{}\">\n<h2>{}</h2>\n{body}</section>\n",
        escape(id),
        escape(heading)
    )
}

/// The whole page. `title` and `subtitle` are text; `status` picks the badge colour;
/// `body` is HTML.
pub fn page(title: &str, subtitle: &str, status: &str, body: &str, footer: &str) -> String {
    let badge = match status {
        "completed" | "equilibrium" => "ok",
        "interrupted" | "running" => "warn",
        _ => "bad",
    };
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{t}</title>\n<style>{CSS}</style>\n</head>\n<body>\n<main>\n\
         <header>\n<h1>{t} <span class=\"badge {badge}\" id=\"status\">{s}</span></h1>\n\
         <p class=\"sub\">{sub}</p>\n</header>\n{body}<footer>{f}</footer>\n</main>\n</body>\n</html>\n",
        t = escape(title),
        s = escape(status),
        sub = escape(subtitle),
        f = escape(footer),
    )
}

const CSS: &str = "
:root { --ink: #222; --muted: #667; --line: #dde1e6; --bg: #f6f7f9; --accent: #1f77b4; }
* { box-sizing: border-box; }
body { margin: 0; background: var(--bg); color: var(--ink);
  font: 15px/1.5 -apple-system, 'Segoe UI', 'DejaVu Sans', Helvetica, Arial, sans-serif; }
main { max-width: 1120px; margin: 0 auto; padding: 28px 32px 48px; }
header { border-bottom: 3px solid var(--accent); margin-bottom: 18px; }
h1 { font-size: 28px; margin: 0 0 4px; }
h2 { font-size: 19px; margin: 28px 0 10px; padding-bottom: 4px; border-bottom: 1px solid var(--line); }
.sub { color: var(--muted); margin: 0 0 12px; }
.badge { display: inline-block; font-size: 13px; font-weight: 600; vertical-align: middle;
  padding: 2px 10px; border-radius: 10px; color: #fff; }
.badge.ok { background: #2ca02c; } .badge.warn { background: #e08a00; } .badge.bad { background: #d62728; }
.message { background: #fff4e5; border-left: 4px solid #e08a00; padding: 8px 12px; }
section { background: #fff; border: 1px solid var(--line); border-radius: 8px;
  padding: 4px 20px 16px; margin: 16px 0; }
table { border-collapse: collapse; margin: 6px 0; }
th, td { padding: 5px 12px; border-bottom: 1px solid var(--line); text-align: left; vertical-align: top; }
table.kv th { color: var(--muted); font-weight: 600; white-space: nowrap; }
table.grid th { background: var(--bg); }
td.n { text-align: right; font-variant-numeric: tabular-nums; }
.figs { display: grid; grid-template-columns: repeat(auto-fill, minmax(480px, 1fr)); gap: 14px; }
figure { margin: 0; }
figure img { width: 100%; height: auto; border: 1px solid var(--line); border-radius: 4px; background: #fff; }
figcaption { color: var(--muted); font-size: 13px; text-align: center; }
pre { background: #fbfbfc; border: 1px solid var(--line); border-radius: 4px; padding: 10px 12px;
  overflow-x: auto; font: 13px/1.45 'DejaVu Sans Mono', Menlo, Consolas, monospace; }
.note { color: var(--muted); }
footer { color: var(--muted); font-size: 13px; margin-top: 28px; }
";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup_and_quotes() {
        assert_eq!(
            escape(r#"<b a="1">&'x'</b>"#),
            "&lt;b a=&quot;1&quot;&gt;&amp;&#39;x&#39;&lt;/b&gt;"
        );
        let t = key_value_table("t", &[("<k>".into(), "a & b".into())]);
        assert!(t.contains("<th>&lt;k&gt;</th><td>a &amp; b</td>"));
        let g = grid_table("g", &["x"], &[vec!["1.5".into()], vec!["n/a".into()]]);
        assert!(g.contains("<td class=\"n\">1.5</td>") && g.contains("<td>n/a</td>"));
    }

    #[test]
    fn a_run_at_equilibrium_is_a_success_badge() {
        let badge = |status| page("t", "s", status, "", "");
        assert!(badge("equilibrium").contains("class=\"badge ok\""));
        assert!(badge("completed").contains("class=\"badge ok\""));
        assert!(badge("interrupted").contains("class=\"badge warn\""));
        assert!(badge("diverged").contains("class=\"badge bad\""));
    }
}
