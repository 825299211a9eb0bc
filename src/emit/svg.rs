//! A tiny SVG writer: elements with escaped attributes and text, numbers
//! with fixed decimals, so that the same drawing is always the same bytes.

use std::fmt::Write;

/// Text escaped for XML content and attribute values (double-quoted).
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            // Characters XML 1.0 does not allow at all.
            c if (c as u32) < 0x20 && !matches!(c, '\t' | '\n' | '\r') => {}
            c => out.push(c),
        }
    }
    out
}

/// A number with two decimals; never `-0.00`, `NaN` or `inf`.
pub fn num(x: f64) -> String {
    if !x.is_finite() {
        return "0.00".into();
    }
    let text = format!("{x:.2}");
    if text == "-0.00" { "0.00".into() } else { text }
}

/// An attribute value.
pub trait Value {
    fn write(&self, out: &mut String);
}

impl Value for f64 {
    fn write(&self, out: &mut String) {
        out.push_str(&num(*self));
    }
}

impl Value for usize {
    fn write(&self, out: &mut String) {
        write!(out, "{self}").ok();
    }
}

impl Value for str {
    fn write(&self, out: &mut String) {
        out.push_str(&escape(self));
    }
}

impl Value for &str {
    fn write(&self, out: &mut String) {
        out.push_str(&escape(self));
    }
}

impl Value for String {
    fn write(&self, out: &mut String) {
        out.push_str(&escape(self));
    }
}

/// Attributes: `(name, value)`, written in the order given.
pub type Attrs<'a> = [(&'a str, &'a dyn Value)];

/// An SVG document being written; elements left open are closed by [`Svg::finish`].
pub struct Svg {
    out: String,
    open: Vec<&'static str>,
}

impl Svg {
    /// A document of `width` × `height` pixels, with a white background.
    pub fn new(width: f64, height: f64) -> Svg {
        let mut svg = Svg {
            out: String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"),
            open: Vec::new(),
        };
        let view = format!("0 0 {} {}", num(width), num(height));
        svg.open(
            "svg",
            &[
                ("xmlns", &"http://www.w3.org/2000/svg"),
                ("width", &width),
                ("height", &height),
                ("viewBox", &view),
                ("font-family", &"Helvetica, Arial, sans-serif"),
                ("font-size", &12usize),
            ],
        );
        svg.leaf(
            "rect",
            &[("width", &width), ("height", &height), ("fill", &"white")],
        );
        svg
    }

    fn indent(&mut self) {
        for _ in 0..self.open.len() {
            self.out.push_str("  ");
        }
    }

    fn start(&mut self, tag: &str, attrs: &Attrs) {
        self.indent();
        self.out.push('<');
        self.out.push_str(tag);
        for (name, value) in attrs {
            self.out.push(' ');
            self.out.push_str(name);
            self.out.push_str("=\"");
            value.write(&mut self.out);
            self.out.push('"');
        }
    }

    /// Open an element; it stays open until [`Svg::close`].
    pub fn open(&mut self, tag: &'static str, attrs: &Attrs) {
        self.start(tag, attrs);
        self.out.push_str(">\n");
        self.open.push(tag);
    }

    /// Close the element opened last.
    pub fn close(&mut self) {
        if let Some(tag) = self.open.pop() {
            self.indent();
            writeln!(self.out, "</{tag}>").ok();
        }
    }

    /// An element without content: `<tag …/>`.
    pub fn leaf(&mut self, tag: &str, attrs: &Attrs) {
        self.start(tag, attrs);
        self.out.push_str("/>\n");
    }

    /// An element holding text, escaped: `<tag …>text</tag>`.
    pub fn text(&mut self, tag: &str, attrs: &Attrs, text: &str) {
        self.start(tag, attrs);
        writeln!(self.out, ">{}</{tag}>", escape(text)).ok();
    }

    /// The document, every open element closed.
    pub fn finish(mut self) -> String {
        while !self.open.is_empty() {
            self.close();
        }
        self.out
    }
}

/// Path data of closed rings (`M … L … Z` each), in pixels.
pub fn rings_path(rings: &[Vec<[f64; 2]>]) -> String {
    let mut d = String::new();
    for ring in rings {
        // Rings repeat their first point at the end; `Z` closes them.
        let points = match ring.split_last() {
            Some((last, rest)) if !rest.is_empty() && *last == ring[0] => rest,
            _ => ring.as_slice(),
        };
        for (k, p) in points.iter().enumerate() {
            if !d.is_empty() {
                d.push(' ');
            }
            d.push(if k == 0 { 'M' } else { 'L' });
            write!(d, "{} {}", num(p[0]), num(p[1])).ok();
        }
        if !points.is_empty() {
            d.push_str(" Z");
        }
    }
    d
}

/// Points of a polyline, `x,y x,y …`.
pub fn points(points: &[[f64; 2]]) -> String {
    let mut out = String::new();
    for (k, p) in points.iter().enumerate() {
        if k > 0 {
            out.push(' ');
        }
        write!(out, "{},{}", num(p[0]), num(p[1])).ok();
    }
    out
}

/// A round step for an axis of `span` with about `target` intervals: 1, 2 or 5 × 10^k.
pub fn nice_step(span: f64, target: f64) -> f64 {
    if !(span.is_finite() && span > 0.0) {
        return 1.0;
    }
    let raw = span / target.max(1.0);
    let power = 10f64.powi(raw.log10().floor() as i32);
    let fraction = raw / power;
    let nice = if fraction <= 1.0 {
        1.0
    } else if fraction <= 2.0 {
        2.0
    } else if fraction <= 5.0 {
        5.0
    } else {
        10.0
    };
    nice * power
}

/// A tick value as text: as few decimals as the step needs.
pub fn tick_label(value: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        (-step.log10().floor()) as usize
    };
    let text = format!("{value:.decimals$}");
    if text.starts_with('-') && text.trim_start_matches(['-', '0', '.']).is_empty() {
        text[1..].to_string()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_and_attributes_are_escaped() {
        let mut svg = Svg::new(10.0, 10.0);
        svg.text("text", &[("data-name", &"a\"<b>&'")], "x < y & z");
        let out = svg.finish();
        assert!(out.contains("data-name=\"a&quot;&lt;b&gt;&amp;&apos;\""));
        assert!(out.contains(">x &lt; y &amp; z</text>"));
        assert!(out.trim_end().ends_with("</svg>"));
    }

    #[test]
    fn numbers_have_fixed_decimals() {
        assert_eq!(num(1.0), "1.00");
        assert_eq!(num(-0.001), "0.00");
        assert_eq!(num(f64::NAN), "0.00");
        assert_eq!(num(2.345_678), "2.35");
    }

    #[test]
    fn steps_are_round() {
        assert_eq!(nice_step(10.0, 5.0), 2.0);
        assert_eq!(nice_step(340.0, 5.0), 100.0);
        assert_eq!(nice_step(0.7, 5.0), 0.2);
        assert_eq!(tick_label(-0.0, 0.5), "0.0");
        assert_eq!(tick_label(1.5, 0.5), "1.5");
        assert_eq!(tick_label(120.0, 20.0), "120");
    }

    #[test]
    fn rings_are_closed_subpaths() {
        let square = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 0.0]];
        assert_eq!(
            rings_path(&[square.clone(), square]),
            "M0.00 0.00 L1.00 0.00 L1.00 1.00 Z M0.00 0.00 L1.00 0.00 L1.00 1.00 Z"
        );
    }
}
