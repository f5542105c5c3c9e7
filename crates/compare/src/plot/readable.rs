//! The rule every figure meets where the pages show it: a figure is shown
//! at most [`MAX_WIDTH_PX`] wide, and on a phone [`PHONE_WIDTH_PX`] wide
//! (a 390 px viewport less the page's margins), so every text's size,
//! scaled from the canvas to that width, must be at least [`MIN_TEXT_PX`]
//! CSS px: `font-size * 368 / width >= 12`.
//!
//! [`problems`] reads an SVG as plotters writes it: the canvas size in the
//! `<svg width=".." height="..">` tag, and each text as a `<text>` element
//! with its `x`, `y`, `font-size`, `text-anchor` and, for a vertical text,
//! a `transform="rotate(..)"`. It also estimates each text's extent, at half
//! its size a character (narrower than any common sans-serif face), and
//! reports a text that runs off the canvas.

/// The widest a figure's canvas may be (px).
pub const MAX_WIDTH_PX: f64 = 600.0;
/// The width a figure is shown at on a phone (CSS px).
pub const PHONE_WIDTH_PX: f64 = 368.0;
/// The smallest text a page may show (CSS px).
pub const MIN_TEXT_PX: f64 = 12.0;

/// The value of attribute `name` in the tag text `tag`.
fn attribute<'t>(tag: &'t str, name: &str) -> Option<&'t str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// A number attribute of `tag`.
fn number(tag: &str, name: &str) -> Option<f64> {
    attribute(tag, name)?.trim().parse().ok()
}

/// The number of characters `content` shows, its entities counted as one.
fn shown_chars(content: &str) -> usize {
    let mut n = 0;
    let mut in_entity = false;
    for c in content.trim().chars() {
        match c {
            '&' => {
                in_entity = true;
                n += 1;
            }
            ';' if in_entity => in_entity = false,
            _ if in_entity => {}
            _ => n += 1,
        }
    }
    n
}

/// One `<text>` element: its opening tag and its content.
struct TextElement<'s> {
    tag: &'s str,
    content: &'s str,
}

/// Every `<text>` element of `svg`.
fn texts(svg: &str) -> Vec<TextElement<'_>> {
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(start) = rest.find("<text") {
        let after = &rest[start..];
        let Some(tag_end) = after.find('>') else {
            break;
        };
        let tag = &after[..tag_end];
        let body = &after[tag_end + 1..];
        let content_end = body.find("</text>").unwrap_or(body.len());
        out.push(TextElement {
            tag,
            content: &body[..content_end],
        });
        rest = &body[content_end..];
    }
    out
}

/// What in `svg` breaks the rule (module docs), one line each: an empty
/// list for a readable figure.
pub fn problems(svg: &str) -> Vec<String> {
    let Some(svg_tag) = svg.find("<svg").map(|i| &svg[i..]) else {
        return vec!["no <svg> tag".to_owned()];
    };
    let svg_tag = &svg_tag[..svg_tag.find('>').unwrap_or(svg_tag.len())];
    let (Some(width), Some(height)) = (number(svg_tag, "width"), number(svg_tag, "height")) else {
        return vec![format!("the <svg> tag has no width and height: {svg_tag}")];
    };
    let mut found = Vec::new();
    if width > MAX_WIDTH_PX {
        found.push(format!(
            "the canvas is {width} px wide, over {MAX_WIDTH_PX}"
        ));
    }
    let smallest = MIN_TEXT_PX * width / PHONE_WIDTH_PX;
    for t in texts(svg) {
        let words = t.content.trim();
        let Some(size) = number(t.tag, "font-size") else {
            found.push(format!("{words:?} has no font-size"));
            continue;
        };
        if size < smallest {
            found.push(format!(
                "{words:?}: font-size {size} is {:.1} CSS px on a phone, under {MIN_TEXT_PX}",
                size * PHONE_WIDTH_PX / width
            ));
        }
        if let Some(problem) = off_canvas(&t, size, width, height) {
            found.push(format!("{words:?}: {problem}"));
        }
    }
    found
}

/// Whether text `t` of `size` runs off a canvas `width` by `height`, by
/// its estimated extent along its direction (module docs).
fn off_canvas(t: &TextElement<'_>, size: f64, width: f64, height: f64) -> Option<String> {
    let (x, y) = (number(t.tag, "x")?, number(t.tag, "y")?);
    let length = 0.5 * size * shown_chars(t.content) as f64;
    let before = match attribute(t.tag, "text-anchor") {
        Some("middle") => length / 2.0,
        Some("end") => length,
        _ => 0.0,
    };
    let vertical = attribute(t.tag, "transform").is_some_and(|r| r.contains("rotate"));
    // A vertical text reads upwards (rotate(270)) from its anchor.
    let (lo, hi, limit) = if vertical {
        (y - (length - before), y + before, height)
    } else {
        (x - before, x + length - before, width)
    };
    (lo < -1.0 || hi > limit + 1.0).then(|| {
        format!(
            "runs off the canvas ({lo:.0} to {hi:.0} px of {limit:.0}, {})",
            if vertical { "vertical" } else { "across" }
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_text_wide_canvases_and_overflow_are_found() {
        let ok = r##"<svg width="600" height="400" viewBox="0 0 600 400">
<text x="300" y="10" dy="0.76em" text-anchor="middle" font-family="sans-serif" font-size="20.000000001" opacity="1" fill="#000000">
a title
</text></svg>"##;
        assert!(problems(ok).is_empty(), "{:?}", problems(ok));
        let small = ok.replace("20.000000001", "16.129");
        assert_eq!(problems(&small).len(), 1, "{:?}", problems(&small));
        let wide = ok.replace("width=\"600\"", "width=\"900\"");
        // Too wide, and its text too small for the width.
        assert_eq!(problems(&wide).len(), 2, "{:?}", problems(&wide));
        let long = ok.replace("a title", &"a very long title ".repeat(6));
        assert_eq!(problems(&long).len(), 1, "{:?}", problems(&long));
    }
}
