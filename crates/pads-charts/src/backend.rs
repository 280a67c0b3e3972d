//! A plotters drawing backend with fixed text metrics, so that charts are identical natively and
//! in WebAssembly and can be drawn where there is no DOM (a Web Worker).
//!
//! plotters 0.3.7 measures text through its font layer: with `default-features = false` that is a
//! crude estimate natively (`style/font/naive.rs`) but, on `wasm32-unknown-unknown`, a DOM `<span>`
//! measured by the browser (`style/font/web.rs`), which panics without a `window` and gives
//! browser-dependent layouts. Every measurement plotters makes for the elements these charts use
//! (axis labels, captions) goes through [`DrawingBackend::estimate_text_size`]; this wrapper
//! answers it from a fixed width table for a generic sans-serif face, and forwards everything else
//! to the SVG backend (which writes `<text>` elements and never measures).
//!
//! The charts lay themselves out ([`crate::layout`]) with [`text_width_px`] and draw only
//! elements that never measure (paths, circles, rectangles, polygons, `Text` at a position):
//! no plotters `ChartBuilder`, mesh, `MultiLineText` or `configure_series_labels`.

use plotters::prelude::*;
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind,
};

/// plotters writes `font-size = size / 1.24` into the SVG; the metrics use the same size.
const PLOTTERS_FONT_SCALE: f64 = 1.24;

/// Advance width of a character in em, for a typical sans-serif face (Helvetica/Arial/DejaVu
/// widths rounded to 0.05 em). Exactness does not matter — the browser draws the text — only that
/// the layout is the same everywhere.
fn char_width_em(c: char) -> f64 {
    match c {
        'i' | 'j' | 'l' | '.' | ',' | ':' | ';' | '\'' | '!' | '|' | ' ' => 0.3,
        'f' | 't' | 'r' | '(' | ')' | '[' | ']' | '-' | '/' => 0.35,
        'm' | 'w' | 'M' | 'W' | '%' | '@' => 0.85,
        'A'..='Z' => 0.65,
        '0'..='9' => 0.55,
        _ => 0.55,
    }
}

/// Width in pixels of `text` drawn at a plotters font size of `size` (before plotters' 1.24).
pub fn text_width_px(text: &str, size: f64) -> u32 {
    let em = size / PLOTTERS_FONT_SCALE;
    let w: f64 = text.chars().map(char_width_em).sum::<f64>() * em;
    w.ceil() as u32
}

/// Line height in pixels of text at a plotters font size of `size`.
pub fn text_height_px(size: f64) -> u32 {
    (size / PLOTTERS_FONT_SCALE).ceil() as u32
}

/// The SVG backend with fixed text metrics.
pub struct FixedMetricSvg<'a> {
    inner: SVGBackend<'a>,
}

impl<'a> FixedMetricSvg<'a> {
    /// An SVG backend writing into `buf`, `size` = (width, height) in pixels.
    pub fn with_string(buf: &'a mut String, size: (u32, u32)) -> Self {
        Self {
            inner: SVGBackend::with_string(buf, size),
        }
    }
}

type Res = Result<(), DrawingErrorKind<std::io::Error>>;

impl DrawingBackend for FixedMetricSvg<'_> {
    type ErrorType = std::io::Error;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Res {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Res {
        self.inner.present()
    }
    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Res {
        self.inner.draw_pixel(point, color)
    }
    fn draw_line<S: BackendStyle>(&mut self, from: BackendCoord, to: BackendCoord, s: &S) -> Res {
        self.inner.draw_line(from, to, s)
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Res {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Res {
        self.inner.draw_path(path, style)
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Res {
        self.inner.draw_circle(center, radius, style, fill)
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Res {
        self.inner.fill_polygon(vert, style)
    }
    fn draw_text<T: BackendTextStyle>(&mut self, text: &str, style: &T, pos: BackendCoord) -> Res {
        self.inner.draw_text(text, style, pos)
    }
    fn estimate_text_size<T: BackendTextStyle>(
        &self,
        text: &str,
        style: &T,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        Ok((
            text_width_px(text, style.size()),
            text_height_px(style.size()),
        ))
    }
    fn blit_bitmap(&mut self, pos: BackendCoord, size: (u32, u32), src: &[u8]) -> Res {
        self.inner.blit_bitmap(pos, size, src)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widths_are_additive_and_scale_with_size() {
        // 10 digits at 0.55 em, size 12.4 → 10 px per em: 55 px.
        assert_eq!(text_width_px("0123456789", 12.4), 55);
        assert_eq!(text_width_px("", 20.0), 0);
        assert!(text_width_px("WWW", 12.0) > text_width_px("iii", 12.0));
        assert_eq!(text_height_px(12.4), 10);
    }
}
