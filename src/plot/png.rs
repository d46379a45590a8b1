//! PNG output: an SVG of this crate rasterised by resvg (its own text layout over the system's
//! fonts, so the PNG needs no other program and shows the SVG's fonts, dashes and hatches).
//!
//! The generic family `sans-serif` of the SVGs is resolved to the first of [`SANS`] the system
//! has; with none of them, to any sans-serif face it has; a system without fonts is an error
//! (a PNG without its text would be wrong, not merely plain).

use super::PlotError;
use std::sync::{Arc, OnceLock};

/// Sans-serif faces in order of preference (DejaVu Sans and Liberation Sans ship with most
/// Linux systems, Arial and Helvetica with macOS and Windows).
pub const SANS: [&str; 6] = [
    "DejaVu Sans",
    "Liberation Sans",
    "Arial",
    "Helvetica",
    "Noto Sans",
    "FreeSans",
];

fn fonts() -> &'static Arc<resvg::usvg::fontdb::Database> {
    static DB: OnceLock<Arc<resvg::usvg::fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = resvg::usvg::fontdb::Database::new();
        db.load_system_fonts();
        let has = |name: &str| {
            db.faces()
                .any(|f| f.families.iter().any(|(n, _)| n.eq_ignore_ascii_case(name)))
        };
        let family = SANS.iter().find(|n| has(n)).map(|s| s.to_string());
        let fallback = db
            .faces()
            .next()
            .and_then(|f| f.families.first().map(|(n, _)| n.clone()));
        if let Some(name) = family.or(fallback) {
            db.set_sans_serif_family(name);
        }
        Arc::new(db)
    })
}

/// Whether a PNG can be drawn here (a font for its text), asked before a long sweep rather
/// than after it.
pub fn can_rasterise() -> Result<(), PlotError> {
    match fonts().is_empty() {
        true => Err(PlotError::png(
            "no font found on this system: the PNG would have no text",
        )),
        false => Ok(()),
    }
}

/// The SVG text `svg` as PNG bytes, `width` pixels wide (default: twice the SVG's width), the
/// height in proportion.
pub fn svg_to_png(svg: &str, width: Option<u32>) -> Result<Vec<u8>, PlotError> {
    use resvg::{tiny_skia, usvg};
    can_rasterise()?;
    let db = fonts();
    let resolver = usvg::FontdbResolver::new({
        let db = Arc::clone(db);
        move || db
    });
    let resolvers = usvg::Resolvers {
        font: &resolver,
        ..usvg::Resolvers::default()
    };
    let opt = usvg::Options {
        font_family: "sans-serif".into(),
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &opt, &resolvers).map_err(PlotError::png)?;
    let size = tree.size();
    let w = width.unwrap_or((2.0 * size.width()).round() as u32).max(1);
    let scale = w as f32 / size.width();
    let h = (size.height() * scale).round().max(1.0) as u32;
    let mut pixmap = tiny_skia::Pixmap::new(w, h)
        .ok_or_else(|| PlotError::png(format!("cannot allocate a {w} x {h} image")))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    let t = tiny_skia::Transform::from_scale(scale, scale);
    resvg::render(&tree, t, &mut pixmap.as_mut());
    pixmap.encode_png().map_err(PlotError::png)
}
